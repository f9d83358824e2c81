"""The whole device in perspective: memo figure 1 (no offsets) and figure 9 (with offsets)."""

import numpy as np
from matplotlib.ticker import MultipleLocator

from .style import COLOURS, PHONE_WIDTH, POSE, figure, skeleton

#: The 3-D axes' tick labels (pt), smaller than the drawing's names so that the three axes'
#: numbers do not run into each other at the box's corners; 12 px on a phone.
TICK_TYPE = 9


def _column(ax, arm):
    angle, height = np.meshgrid(np.linspace(0, 2 * np.pi, 40), np.linspace(-arm.H, 0, 2))
    ax.plot_surface(arm.R * np.cos(angle), arm.R * np.sin(angle), height,
                    color=COLOURS["column"], alpha=0.3, linewidth=0, zorder=1)
    # on two lines, so that it ends before the z axis's numbers
    ax.text(arm.R * 1.2, 0, -arm.H / 2, "column\n(link 1)", color=COLOURS["column"],
            va="center")


def _fit(ax, points, margin=0.04):
    r"""Axes limits just around ``points`` (m), each axis as long on the page as it is in
    metres (so the device keeps its shape), and the box zoomed to fill the figure.

    >>> fig, ax = figure(three_d=True)
    >>> _fit(ax, np.array([[0, 0, -0.5], [1.0, 0.2, 0.3]]), margin=0)
    >>> aspect = ax.get_box_aspect()
    >>> [tuple(float(v) for v in ax.get_xlim()), (aspect / aspect[0]).round(2).tolist()]
    [(0.0, 1.0), [1.0, 0.2, 0.8]]
    >>> import matplotlib.pyplot as plt; plt.close(fig)
    """
    lows, highs = points.min(axis=0), points.max(axis=0)
    pad = margin * (highs - lows).max()
    lows, highs = lows - pad, highs + pad
    ax.set_xlim(lows[0], highs[0])
    ax.set_ylim(lows[1], highs[1])
    ax.set_zlim(lows[2], highs[2])
    ax.set_box_aspect(highs - lows, zoom=1.0)


def _view(offsets_view, upright):
    """(elevation, azimuth) in degrees: offsets are sideways of the arm's plane, and a view
    from higher up shows them; an upright arm is seen from lower down and across its offsets
    (along y), where a view from above would stack its names on one another."""
    if upright:
        return (20, -30)
    return (40, -75) if offsets_view else (18, -60)


def _beside(a, b, view, towards, distance, across=True):
    r"""Where to write the name of the member from ``a`` to ``b`` (m) so that it sits beside
    the member on the screen, not on it: ``distance`` (m) from its middle, as seen from
    ``view`` (elevation, azimuth in degrees), across the member on the side nearer the screen
    direction ``towards`` (right, up), or, for a member too short to write beside
    (``across=False``), in that direction itself; returns the point and the text's alignment.

    Link 2 of the first device at theta = (0, 0, 0) stands upright; seen from the side, its
    name goes to its right:

    >>> point, ha, va = _beside(np.zeros(3), np.array([0, 0, 0.5]), (0, -90), (1, 0), 0.1)
    >>> point.round(3).tolist(), ha, va
    ([0.1, 0.0, 0.25], 'left', 'center')
    """
    elevation, azimuth = np.radians(view)
    toward_viewer = np.array([np.cos(elevation) * np.cos(azimuth),
                              np.cos(elevation) * np.sin(azimuth), np.sin(elevation)])
    right = np.array([-np.sin(azimuth), np.cos(azimuth), 0.0])
    up = np.cross(toward_viewer, right)
    if across:
        offset = np.cross(toward_viewer, b - a)
        offset *= np.sign(np.dot([offset @ right, offset @ up], towards))
    else:
        offset = towards[0] * right + towards[1] * up
    offset /= np.linalg.norm(offset)
    on_screen = np.array([offset @ right, offset @ up])
    ha = "left" if on_screen[0] > 0.3 else "right" if on_screen[0] < -0.3 else "center"
    va = "bottom" if on_screen[1] > 0.3 else "top" if on_screen[1] < -0.3 else "center"
    return 0.5 * (a + b) + distance * offset + 0.0, ha, va   # + 0.0: no -0.0 coordinates


def draw(arm, q=POSE):
    r"""The column, link 2, link 3, any offset members and loads, with the x, y, z axes at
    joint 2 (the origin).

    With offsets the members and the loads are drawn and named, seen from higher up:

    >>> from chain3dof_cli.parameters import preset
    >>> ax = draw(preset("offsets-loaded")).axes[0]
    >>> [text.get_text() for text in ax.texts], (ax.elev, ax.azim)
    (['column\n(link 1)', '$\\delta_2$', 'link 2', '$\\delta_3 - \\delta_2$', 'link 3', '  $M_2$', '  $M_3$', 'x', 'y', 'z'], (40, -75))
    >>> ax = draw(preset("no-offsets")).axes[0]
    >>> [text.get_text() for text in ax.texts], (ax.elev, ax.azim)
    (['column\n(link 1)', 'link 2', 'link 3', 'x', 'y', 'z'], (18, -60))

    Drawn for the phone's column, the device's box fitted to it (m):

    >>> fig = ax.figure
    >>> fig.get_size_inches().tolist(), [round(float(v), 2) for v in ax.get_zlim()]
    ([3.6, 3.6], [-0.54, 0.44])

    The upright zero pose of the frames appendix is seen from lower down, across its offsets:

    >>> ax = draw(preset("offsets-loaded"), q=np.zeros(3)).axes[0]
    >>> ax.elev, ax.azim
    (20, -30)
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    fig, ax = figure(PHONE_WIDTH, PHONE_WIDTH, three_d=True)
    reach = arm.l2 + arm.l3
    offsets_view = bool(arm.delta2 or arm.delta3)
    view = _view(offsets_view, upright=bool(np.allclose(np.sin([q[1], q[1] + q[2]]), 0)))
    ax.computed_zorder = False  # draw the arm over the translucent column, as listed
    _column(ax, arm)
    points = skeleton(arm, q)
    joint2, link2_start, link2_end, link3_start, link3_end = points
    # each piece, its width and where its name goes on the screen (right, up): the offsets'
    # names (the members are short) below left of joint 2's, clear of the column's name, and
    # above left of the elbow's, clear of M2's;
    # link 2's to the upper left, or in the higher view of a device with offsets (where the z
    # axis's name is) below it, or to its left when it stands upright (the y axis's name is
    # on its right); link 3's below, clear of the loads' names, or to its right when upright
    pieces = [(joint2, link2_start, "offset", 3, r"$\delta_2$", (-1, -1)),
              (link2_start, link2_end, "link2", 5, "link 2",
               (-0.2, -1) if offsets_view else (-1, 1)),
              # the elbow's member is the step from link 2's offset to link 3's
              (link2_end, link3_start, "offset", 3, r"$\delta_3 - \delta_2$", (-1, 1)),
              (link3_start, link3_end, "link3", 5, "link 3", (1, -1))]
    for a, b, body, width, name, towards in pieces:
        if np.linalg.norm(b - a) > 1e-12:
            ax.plot(*np.transpose([a, b]), color=COLOURS[body], lw=width,
                    solid_capstyle="round", zorder=5)
            point, ha, va = _beside(a, b, view, towards, 0.07 * reach,
                                    across=body != "offset")
            ax.text(*point, name, color=COLOURS[body], zorder=6, ha=ha, va=va)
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
    # the device and the axes' names: the column's ends, the arm, the x, y, z labels
    _fit(ax, np.vstack([points, 0.4 * reach * np.eye(3),
                        [[0, 0, -arm.H], [arm.R, arm.R, 0], [-arm.R, -arm.R, 0]]]))
    ax.view_init(*view)
    for axis, name in zip((ax.xaxis, ax.yaxis, ax.zaxis), "xyz"):
        axis.set_major_locator(MultipleLocator(0.5))  # few numbers, clear of each other
        axis.set_label_text(f"{name} (m)")
        axis.labelpad = 0
    ax.tick_params(pad=0, labelsize=TICK_TYPE)
    fig.tight_layout()
    return fig
