"""The coordinate system and the joint angles: memo figures 2 (perspective) and 3 (top view).

The origin is joint 2 at the top of the column, z points up the column's axis; theta1 turns
the arm's plane about z from the x axis, theta2 is link 2's angle from the vertical and
theta3 link 3's angle from link 2's direction.
"""

import numpy as np

from .style import COLOURS, PHONE_WIDTH, POSE, arc, arrow, dashed, figure, skeleton


def draw(arm, q=POSE):
    r"""Perspective: the axes, the arm's plane and the three angles.

    >>> from chain3dof_cli.parameters import preset
    >>> ax = draw(preset("no-offsets")).axes[0]
    >>> [text.get_text() for text in ax.texts], (ax.elev, ax.azim)
    (['x', 'y', 'z', '$\\theta_1$', '$\\theta_2$', '$\\theta_3$'], (20, -50))
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    fig, ax = figure(PHONE_WIDTH, 3.4, three_d=True)
    joint2, _, elbow, _, tip = skeleton(arm.with_values({"delta2": 0, "delta3": 0}), q)
    reach = arm.l2 + arm.l3
    for direction, name in zip(np.eye(3), "xyz"):
        ax.quiver(0, 0, 0, *(0.8 * reach * direction), color=COLOURS["axis"], lw=1,
                  arrow_length_ratio=0.08)
        ax.text(*(0.86 * reach * direction), name, color=COLOURS["axis"])
    ax.plot(*np.transpose([joint2, elbow]), color=COLOURS["link2"], lw=4)
    ax.plot(*np.transpose([elbow, tip]), color=COLOURS["link3"], lw=4)
    radial = np.array([np.cos(q[0]), np.sin(q[0]), 0.0])
    ground = [np.zeros(3), 0.8 * reach * radial]
    ax.plot(*np.transpose(ground), ls="--", color=COLOURS["axis"], lw=0.8)
    ax.plot(*np.transpose([elbow, [elbow[0], elbow[1], 0]]), ls=":", color=COLOURS["axis"])
    r = 0.3 * reach
    a = np.linspace(0, q[0], 30)
    ax.plot(r * np.cos(a), r * np.sin(a), 0 * a, color=COLOURS["angle"])
    ax.text(1.15 * r * np.cos(q[0] / 2), 1.15 * r * np.sin(q[0] / 2), 0, r"$\theta_1$",
            color=COLOURS["angle"])
    b = np.linspace(0, q[1], 30)
    ax.plot(*np.transpose([0.45 * r * (np.sin(t) * radial + np.cos(t) * np.eye(3)[2])
                           for t in b]), color=COLOURS["angle"])
    ax.text(*(0.6 * r * (np.sin(q[1] / 2) * radial + np.cos(q[1] / 2) * np.eye(3)[2])),
            r"$\theta_2$", color=COLOURS["angle"])
    link2_direction = (elbow - joint2) / arm.l2
    ax.plot(*np.transpose([elbow, elbow + 0.5 * arm.l3 * link2_direction]), ls="--",
            color=COLOURS["link2"], lw=0.8)
    c = np.linspace(0, q[2], 30)
    up = np.eye(3)[2]
    ax.plot(*np.transpose([elbow + 0.3 * arm.l3 * (np.sin(q[1] + t) * radial
                                                   + np.cos(q[1] + t) * up) for t in c]),
            color=COLOURS["angle"])
    ax.text(*(elbow + 0.42 * arm.l3 * (np.sin(q[1] + q[2] / 2) * radial
                                        + np.cos(q[1] + q[2] / 2) * up)),
            r"$\theta_3$", color=COLOURS["angle"])
    ax.set_box_aspect((1, 1, 1), zoom=1.3)
    lim = 0.9 * reach
    ax.set_xlim(-0.1 * lim, lim)
    ax.set_ylim(-0.1 * lim, lim)
    ax.set_zlim(-0.1 * lim, lim)
    ax.view_init(elev=20, azim=-50)
    ax.set_axis_off()
    fig.subplots_adjust(0, 0, 1, 1)
    return fig


def draw_top(arm, q=POSE):
    r"""Top view: looking down the z axis, theta1 is the angle of the arm's plane from x.

    The first device (1 m reach), theta1 = 35 degrees (:data:`~figures.style.POSE`):

    >>> from chain3dof_cli.parameters import preset
    >>> ax = draw_top(preset("no-offsets")).axes[0]
    >>> [text.get_text() for text in ax.texts if text.get_text()]
    ['x', 'y', '$\\theta_1$', 'z (out of the page)']
    >>> ax.lines[0].get_xydata()[-1].round(3).tolist()     # the arm's plane, 1.05 m out
    [0.86, 0.602]
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    fig, ax = figure(4.2, 4.0)
    reach = arm.l2 + arm.l3
    arrow(ax, (0, 0), (reach, 0), "x")
    arrow(ax, (0, 0), (0, reach), "y")
    points = skeleton(arm.with_values({"delta2": 0, "delta3": 0}), q)
    radial = np.array([np.cos(q[0]), np.sin(q[0])])
    dashed(ax, (0, 0), 1.05 * reach * radial)
    ax.plot(*points[1:3, :2].T, color=COLOURS["link2"], lw=4, solid_capstyle="round")
    ax.plot(*points[3:5, :2].T, color=COLOURS["link3"], lw=4, solid_capstyle="round")
    arc(ax, (0, 0), 0.3 * reach, 0, q[0], r"$\theta_1$")
    ax.plot(0, 0, "o", color=COLOURS["column"], ms=12, alpha=0.6)
    ax.text(0.02 * reach, -0.08 * reach, "z (out of the page)", color=COLOURS["axis"],
            fontsize=8)
    ax.set_xlim(-0.15 * reach, 1.15 * reach)
    ax.set_ylim(-0.15 * reach, 1.15 * reach)
    return fig
