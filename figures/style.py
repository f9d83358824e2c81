"""What every figure shares: the pose it is drawn in, the colours of the bodies, and the
small drawing pieces (angle arcs, labels) the views have in common."""

import matplotlib.pyplot as plt
import numpy as np

from chain3dof_cli.geometry import joint_positions
from chain3dof_cli.labels import BODY_COLOURS

#: The pose the figures are drawn in (rad): column turned, link 2 leaning out, link 3 bent.
POSE = np.radians([35.0, 50.0, 65.0])

#: Each body as in every chart (:mod:`chain3dof_cli.labels`; "load" where both loads are drawn
#: alike), then the drawing's own pieces: offsets, axes, angles, the particle followed.
COLOURS = {**BODY_COLOURS, "load": BODY_COLOURS["load3"], "offset": "#9467bd",
           "axis": "#444444", "angle": "#2ca02c", "particle": "#ff7f0e"}

#: The widest a figure is drawn (in) so that a phone does not shrink it: the book's SVG is 72
#: units per inch, drawn at 96 px per inch, and a phone's 342 px column is 3.56 in.  Chapter
#: 10's stacked plots (4.5 in) are the exception, shrunk to 0.77 and sized for it.
PHONE_WIDTH = 3.6
#: Type and tick sizes (pt = SVG units).  A sub- or superscript is 0.7 of its text, so 11.5 pt
#: type has 8 pt subscripts: 10.7 px on a screen, and still over 10 px in a phone's column.
#: Ticks of 5 pt (minor 4 pt) are drawn 5.3-6.7 px.
TYPE = 11.5
TICK = {"major": 5.0, "minor": 4.0}

plt.rcParams.update({"font.size": TYPE, "svg.fonttype": "none", "figure.dpi": 100,
                     **{f"{axis}tick.{which}.size": length for axis in "xy"
                        for which, length in TICK.items()}})


def legend_above(fig, handles, columns=3, **style):
    r"""One legend for the whole figure, above its axes and outside every one of them (so that
    it never covers a curve), without a frame, in rows of ``columns`` entries; ``style`` goes
    to :meth:`~matplotlib.figure.Figure.legend` (a ``fontsize``, say).

    >>> fig, ax = plt.subplots(layout="constrained")
    >>> handles = ax.plot([0, 1], label="one") + ax.plot([1, 0], label="two")
    >>> legend = legend_above(fig, handles, columns=2)
    >>> [text.get_text() for text in legend.get_texts()], legend.get_frame_on()
    (['one', 'two'], False)
    >>> plt.close(fig)
    """
    return fig.legend(handles=handles, loc="outside upper center", ncol=columns,
                      frameon=False, handlelength=1.8, columnspacing=1.2, **style)


def figure(width=5.0, height=4.0, three_d=False):
    r"""A new figure and its axes; 3-D axes when the view is a perspective one.

    >>> fig, ax = figure()
    >>> fig.get_size_inches().tolist(), ax.get_aspect(), ax.axison     # inches, square, bare
    ([5.0, 4.0], 1.0, False)
    >>> figure(three_d=True)[1].name
    '3d'
    >>> plt.close("all")
    """
    fig = plt.figure(figsize=(width, height))
    if three_d:
        ax = fig.add_subplot(projection="3d")
    else:
        ax = fig.add_subplot()
        ax.set_aspect("equal")
        ax.axis("off")
    return fig, ax


def arc(ax, centre, radius, start, end, label, colour=COLOURS["angle"], offset=1.25):
    r"""An angle from direction ``start`` to ``end`` (rad, measured in the axes' plane) with
    its label beyond the arc's middle.

    A right angle from x to y on a unit arc, its label 1.25 out at 45 degrees:

    >>> fig, ax = figure()
    >>> arc(ax, (0, 0), 1.0, 0, np.pi / 2, r"$\theta_1$")
    >>> ax.lines[0].get_xydata()[[0, -1]].round(3).tolist()
    [[1.0, 0.0], [0.0, 1.0]]
    >>> label = ax.texts[-1]
    >>> label.get_text(), np.round(label.get_position(), 3).tolist()
    ('$\\theta_1$', [0.884, 0.884])
    >>> plt.close(fig)
    """
    angles = np.linspace(start, end, 40)
    ax.plot(centre[0] + radius * np.cos(angles), centre[1] + radius * np.sin(angles),
            color=colour, lw=1.2)
    tip = angles[-1]
    ax.annotate("", xy=(centre[0] + radius * np.cos(tip), centre[1] + radius * np.sin(tip)),
                xytext=(centre[0] + radius * np.cos(angles[-3]),
                        centre[1] + radius * np.sin(angles[-3])),
                arrowprops={"arrowstyle": "-|>", "color": colour, "lw": 1.2})
    middle = (start + end) / 2
    ax.text(centre[0] + offset * radius * np.cos(middle),
            centre[1] + offset * radius * np.sin(middle), label, color=colour,
            ha="center", va="center")


def dashed(ax, a, b, colour=COLOURS["axis"]):
    r"""A construction line between two 2-D points.

    >>> fig, ax = figure()
    >>> dashed(ax, (0, 0), (0, 0.55))           # the vertical that theta2 is measured from
    >>> ax.lines[0].get_linestyle(), ax.lines[0].get_xydata().tolist()
    ('--', [[0.0, 0.0], [0.0, 0.55]])
    >>> plt.close(fig)
    """
    ax.plot([a[0], b[0]], [a[1], b[1]], ls="--", lw=0.8, color=colour)


def arrow(ax, a, b, label=None, colour=COLOURS["axis"], where=1.08):
    r"""An axis or a vector from ``a`` to ``b`` with an optional label past its head.

    The x axis, 1 m long, labelled just past its head:

    >>> fig, ax = figure()
    >>> arrow(ax, (0, 0), (1.0, 0), "x")
    >>> label = ax.texts[-1]
    >>> label.get_text(), tuple(float(v) for v in label.get_position())
    ('x', (1.08, 0.0))
    >>> plt.close(fig)
    """
    ax.annotate("", xy=b, xytext=a, arrowprops={"arrowstyle": "-|>", "color": colour,
                                                "lw": 1.0})
    if label:
        ax.text(a[0] + where * (b[0] - a[0]), a[1] + where * (b[1] - a[1]), label,
                color=colour, ha="center", va="center")


def skeleton(arm, q):
    r"""The arm's polyline from joint 2 to the tip, shape (5, 3): joint 2 (the origin), the
    start of link 2, its end, the start of link 3, its end (offset members join them).

    ``offsets-loaded`` with link 2 horizontal along x and link 3 straight on (m): link 2 runs
    0.12 m sideways of the column's axis, link 3 0.06 m:

    >>> from chain3dof_cli.parameters import preset
    >>> (skeleton(preset("offsets-loaded"), [0, np.pi / 2, 0]).round(3) + 0.0).tolist()
    [[0.0, 0.0, 0.0], [0.0, 0.12, 0.0], [0.5, 0.12, 0.0], [0.5, 0.06, 0.0], [1.0, 0.06, 0.0]]
    """
    p = joint_positions(arm, q)
    return np.array([np.zeros(3), p.shoulder, p.elbow, p.forearm, p.tip])


def point_on(arm, q, link, along):
    r"""The particle of ``link`` ("link2" or "link3") a distance ``along`` from its start:
    the links are straight, so it lies on the segment between the link's end points.

    >>> from chain3dof_cli.parameters import preset
    >>> arm, q = preset("offsets-loaded"), [0, np.pi / 2, 0]
    >>> point_on(arm, q, "link2", 0.25).round(3).tolist()      # link 2's centre
    [0.25, 0.12, 0.0]
    >>> point_on(arm, q, "link3", 0.5).round(3).tolist()       # link 3's end, where M3 is
    [1.0, 0.06, 0.0]
    """
    p = joint_positions(arm, q)
    start, end, length = ((p.shoulder, p.elbow, arm.l2) if link == "link2"
                          else (p.forearm, p.tip, arm.l3))
    return start + (along / length) * (end - start)
