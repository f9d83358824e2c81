"""Side and top views of link 2 and link 3, with or without offsets: memo figures 5-8
(no offsets) and 10-13 (offsets).

The side view looks at the arm's plane square on (horizontal axis: distance from the
column's axis along the arm's plane; vertical: z), so offsets point out of the page; the top
view looks down the z axis.  The particle the memo follows is marked a distance s along the
link, and every point comes from :func:`chain3dof_cli.geometry.joint_positions`.
"""

import numpy as np
from matplotlib.patches import Circle, Rectangle

from .style import COLOURS, POSE, arc, dashed, figure, point_on, skeleton

LINKS = ("link2", "link3")


def _faded(link, which):
    return 1.0 if link == which else 0.3


def _particle(arm, q, link, fraction):
    length = arm.l2 if link == "link2" else arm.l3
    return point_on(arm, q, link, fraction * length)


def side(arm, link, q=POSE, fraction=0.6):
    r"""The arm's plane seen square on, with the particle of ``link`` at s = fraction * l.

    ``offsets-loaded`` with the particle of link 2 marked; the offsets, out of the page, are
    named beside the column:

    >>> from chain3dof_cli.parameters import preset
    >>> ax = side(preset("offsets-loaded"), "link2").axes[0]
    >>> [text.get_text() for text in ax.texts if text.get_text()]
    ['$\\theta_2$', '$\\theta_3$', '$s$', '$dm$', 'offsets $\\delta_2=0.12$ m\nand $\\delta_3=0.06$ m\npoint out of\nthe page', 'z']
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    fig, ax = figure(4.4, 4.4)
    radial = np.array([np.cos(q[0]), np.sin(q[0]), 0.0])
    points = skeleton(arm, q)
    flat = np.column_stack([points @ radial, points[:, 2]])
    ax.add_patch(Rectangle((-arm.R, -arm.H), 2 * arm.R, arm.H, color=COLOURS["column"],
                           alpha=0.25))
    ax.plot(*flat[1:3].T, color=COLOURS["link2"], lw=5, alpha=_faded(link, "link2"),
            solid_capstyle="round")
    ax.plot(*flat[3:5].T, color=COLOURS["link3"], lw=5, alpha=_faded(link, "link3"),
            solid_capstyle="round")
    reach = arm.l2 + arm.l3
    dashed(ax, (0, 0), (0, 0.55 * reach))
    arc(ax, (0, 0), 0.18 * reach, np.pi / 2, np.pi / 2 - q[1], r"$\theta_2$")
    elbow = flat[2]
    along2 = (flat[2] - flat[1]) / arm.l2
    dashed(ax, elbow, elbow + 0.4 * reach * along2)
    start = np.arctan2(along2[1], along2[0])
    arc(ax, elbow, 0.14 * reach, start, start - q[2], r"$\theta_3$")
    particle = _particle(arm, q, link, fraction)
    p = np.array([particle @ radial, particle[2]])
    base = flat[1] if link == "link2" else flat[3]
    ax.plot(*p, "o", color=COLOURS["particle"], ms=7)
    # "s" on one side of the link and "dm" on the other, both clear of the line
    along = (p - base) / max(np.linalg.norm(p - base), 1e-12)
    normal = 14 * np.array([-along[1], along[0]])
    ax.annotate("$s$", xy=(base + p) / 2, xytext=-normal, textcoords="offset points",
                ha="center", va="center")
    ax.annotate("$dm$", xy=p, xytext=normal, textcoords="offset points",
                ha="center", va="center", color=COLOURS["particle"])
    if arm.delta2 or arm.delta3:
        # beside the column, not over it
        ax.text(arm.R + 0.03 * reach, -0.7 * arm.H,
                rf"offsets $\delta_2={arm.delta2:g}$ m" "\n" rf"and $\delta_3={arm.delta3:g}$ m"
                "\npoint out of\nthe page", va="center")
    ax.text(0.02 * reach, 0.57 * reach, "z", color=COLOURS["axis"])
    lows = flat.min(axis=0) - 0.15 * reach
    highs = flat.max(axis=0) + 0.15 * reach
    ax.set_xlim(min(lows[0], -arm.R - 0.05), highs[0])
    ax.set_ylim(min(lows[1], -arm.H - 0.05), max(highs[1], 0.62 * reach))
    ax.set_title("side view", fontsize=9)
    return fig


def top(arm, link, q=POSE, fraction=0.6):
    r"""Looking down z: theta1, the offsets sideways of the arm's plane, the particle.

    >>> from chain3dof_cli.parameters import preset
    >>> ax = top(preset("offsets-loaded"), "link3").axes[0]
    >>> [text.get_text() for text in ax.texts if text.get_text()], ax.get_title()
    (['x', 'y', '$\\theta_1$', '$\\delta_2$', '$\\delta_3 - \\delta_2$', '$dm$'], 'top view')
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    fig, ax = figure(4.4, 4.4)
    points = skeleton(arm, q)[:, :2]
    reach = arm.l2 + arm.l3
    ax.add_patch(Circle((0, 0), arm.R, color=COLOURS["column"], alpha=0.25))
    ax.annotate("", xy=(0.9 * reach, 0), xytext=(0, 0), arrowprops={"arrowstyle": "-|>"})
    ax.text(0.93 * reach, 0, "x", va="center")
    ax.annotate("", xy=(0, 0.9 * reach), xytext=(0, 0), arrowprops={"arrowstyle": "-|>"})
    ax.text(0, 0.93 * reach, "y", ha="center")
    radial = np.array([np.cos(q[0]), np.sin(q[0])])
    dashed(ax, (0, 0), reach * radial)
    arc(ax, (0, 0), 0.12 * reach, 0, q[0], r"$\theta_1$", offset=1.45)
    # the offsets' names clear of the links that meet them: joint 2's towards the column
    # (inwards along the arm's plane), the elbow's out to the side the offsets step to, where
    # nothing else is drawn
    sideways = np.array([-radial[1], radial[0]])
    pieces = [(0, 1, "offset", r"$\delta_2$", -radial), (1, 2, "link2", None, None),
              (2, 3, "offset", r"$\delta_3 - \delta_2$", sideways),
              (3, 4, "link3", None, None)]
    for a, b, body, label, away in pieces:
        if np.linalg.norm(points[b] - points[a]) < 1e-12:
            continue
        alpha = 1.0 if body == "offset" else _faded(link, body)
        ax.plot(*points[[a, b]].T, color=COLOURS[body], lw=5 if body != "offset" else 3,
                alpha=alpha, solid_capstyle="round")
        if label:
            ax.annotate(label, xy=points[[a, b]].mean(axis=0), xytext=14 * away,
                        textcoords="offset points", color=COLOURS["offset"],
                        ha="right" if away[0] < 0 else "left",
                        va="bottom" if away[1] > 0 else "top")
    particle = _particle(arm, q, link, fraction)[:2]
    ax.plot(*particle, "o", color=COLOURS["particle"], ms=7)
    ax.annotate("$dm$", xy=particle, xytext=(-22, 6), textcoords="offset points",
                color=COLOURS["particle"])
    everything = np.vstack([points, [[0, 0], [0.95 * reach, 0], [0, 0.95 * reach]]])
    lows, highs = everything.min(axis=0) - 0.1 * reach, everything.max(axis=0) + 0.1 * reach
    ax.set_xlim(lows[0], highs[0])
    ax.set_ylim(lows[1], highs[1])
    ax.set_title("top view", fontsize=9)
    return fig
