"""The whole device in perspective: memo figure 1 (no offsets) and figure 9 (with offsets)."""

import numpy as np

from .style import COLOURS, POSE, figure, skeleton


def _column(ax, arm):
    angle, height = np.meshgrid(np.linspace(0, 2 * np.pi, 40), np.linspace(-arm.H, 0, 2))
    ax.plot_surface(arm.R * np.cos(angle), arm.R * np.sin(angle), height,
                    color=COLOURS["column"], alpha=0.3, linewidth=0, zorder=1)
    ax.text(arm.R * 1.2, 0, -arm.H / 2, "column (link 1)", color=COLOURS["column"])


def draw(arm, q=POSE):
    r"""The column, link 2, link 3, any offset members and loads, with the x, y, z axes at
    joint 2 (the origin).

    With offsets the members and the loads are drawn and named, seen from higher up:

    >>> from chain3dof_cli.parameters import preset
    >>> ax = draw(preset("offsets-loaded")).axes[0]
    >>> [text.get_text() for text in ax.texts], (ax.elev, ax.azim)
    (['column (link 1)', '$\\delta_2$', '$\\delta_3 - \\delta_2$', 'link 2', 'link 3', '  $M_2$', '  $M_3$', 'x', 'y', 'z'], (40, -75))
    >>> ax = draw(preset("no-offsets")).axes[0]
    >>> [text.get_text() for text in ax.texts], (ax.elev, ax.azim)
    (['column (link 1)', 'link 2', 'link 3', 'x', 'y', 'z'], (18, -60))
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    fig, ax = figure(5.5, 5.0, three_d=True)
    reach = arm.l2 + arm.l3
    ax.computed_zorder = False  # draw the arm over the translucent column, as listed
    _column(ax, arm)
    points = skeleton(arm, q)
    joint2, link2_start, link2_end, link3_start, link3_end = points
    pieces = [(joint2, link2_start, "offset", 3), (link2_start, link2_end, "link2", 5),
              (link2_end, link3_start, "offset", 3), (link3_start, link3_end, "link3", 5)]
    # the elbow's member is the step from link 2's offset to link 3's: delta3 - delta2 long
    offsets = iter([r"$\delta_2$", r"$\delta_3 - \delta_2$"])
    for a, b, body, width in pieces:
        name = next(offsets) if body == "offset" else None
        if np.linalg.norm(b - a) > 1e-12:
            ax.plot(*np.transpose([a, b]), color=COLOURS[body], lw=width,
                    solid_capstyle="round", zorder=5)
            if name:
                # below the member, clear of the loads and joints at its ends
                ax.text(*(0.5 * (a + b) + [0, 0, -0.08 * reach]), name,
                        color=COLOURS["offset"], zorder=6, ha="center", va="top")
    # the links' names beside them, not on them: link 3's above; link 2's to its upper left,
    # or, in the higher view of a device with offsets (where the z axis's name is there), to
    # its lower right
    offsets_view = bool(arm.delta2 or arm.delta3)
    beside, ha, va = (([0.06, 0, -0.05], "left", "top") if offsets_view
                      else ([-0.06, 0, 0.04], "right", "bottom"))
    ax.text(*(0.5 * (link2_start + link2_end) + np.multiply(beside, reach)), "link 2",
            color=COLOURS["link2"], ha=ha, va=va)
    ax.text(*(0.5 * (link3_start + link3_end) + [0, 0, 0.05 * reach]), "link 3",
            color=COLOURS["link3"], ha="center", va="bottom")
    for point, mass, name in ((link2_end, arm.M2, "$M_2$"), (link3_end, arm.M3, "$M_3$")):
        if mass > 0:
            ax.scatter(*point, s=60, color=COLOURS["load"])
            ax.text(*point, f"  {name}", color=COLOURS["load"])
    ax.scatter(*np.transpose([joint2, link2_end]), s=25, color="black")
    for direction, name in zip(np.eye(3), "xyz"):
        ax.quiver(0, 0, 0, *(0.35 * reach * direction), color=COLOURS["axis"], lw=1,
                  arrow_length_ratio=0.15)
        # in the offsets' view link 2 passes just right of the y axis's tip: name it on the left
        ax.text(*(0.4 * reach * direction), name, color=COLOURS["axis"],
                ha="right" if offsets_view and name == "y" else "left")
    every = np.vstack([points, [[0, 0, -arm.H], [arm.R, arm.R, 0], [-arm.R, -arm.R, 0]]])
    centre = 0.5 * (every.min(axis=0) + every.max(axis=0))
    half = 0.55 * (every.max(axis=0) - every.min(axis=0)).max()
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    # offsets are sideways of the arm's plane: a view from higher up shows them
    ax.view_init(*((40, -75) if offsets_view else (18, -60)))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    fig.tight_layout()
    return fig
