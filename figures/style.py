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

plt.rcParams.update({"font.size": 10, "svg.fonttype": "none", "figure.dpi": 100})


def figure(width=5.0, height=4.0, three_d=False):
    """A new figure and its axes; 3-D axes when the view is a perspective one."""
    fig = plt.figure(figsize=(width, height))
    if three_d:
        ax = fig.add_subplot(projection="3d")
    else:
        ax = fig.add_subplot()
        ax.set_aspect("equal")
        ax.axis("off")
    return fig, ax


def arc(ax, centre, radius, start, end, label, colour=COLOURS["angle"], offset=1.25):
    """An angle from direction ``start`` to ``end`` (rad, measured in the axes' plane) with
    its label beyond the arc's middle."""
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
    """A construction line between two 2-D points."""
    ax.plot([a[0], b[0]], [a[1], b[1]], ls="--", lw=0.8, color=colour)


def arrow(ax, a, b, label=None, colour=COLOURS["axis"], where=1.08):
    """An axis or a vector from ``a`` to ``b`` with an optional label past its head."""
    ax.annotate("", xy=b, xytext=a, arrowprops={"arrowstyle": "-|>", "color": colour,
                                                "lw": 1.0})
    if label:
        ax.text(a[0] + where * (b[0] - a[0]), a[1] + where * (b[1] - a[1]), label,
                color=colour, ha="center", va="center")


def skeleton(arm, q):
    """The arm's polyline from joint 2 to the tip, shape (5, 3): joint 2 (the origin), the
    start of link 2, its end, the start of link 3, its end (offset members join them)."""
    p = joint_positions(arm, q)
    return np.array([np.zeros(3), p.shoulder, p.elbow, p.forearm, p.tip])


def point_on(arm, q, link, along):
    """The particle of ``link`` ("link2" or "link3") a distance ``along`` from its start:
    the links are straight, so it lies on the segment between the link's end points."""
    p = joint_positions(arm, q)
    start, end, length = ((p.shoulder, p.elbow, arm.l2) if link == "link2"
                          else (p.forearm, p.tip, arm.l3))
    return start + (along / length) * (end - start)
