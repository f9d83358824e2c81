"""The weights the actuators hold up (chapters "Gravity" and "Loads"): the arm's plane seen
square on, with each body's weight drawn at its centre of mass, its length proportional to
the weight, from the arm's own masses and the model's centres of mass."""

import numpy as np
from matplotlib.patches import Rectangle

from .style import COLOURS, POSE, arc, arrow, figure, point_on, skeleton


def _weights(arm, q):
    """(point, weight in N, label, colour) of every body with mass beyond the column."""
    g = float(np.linalg.norm(arm.gravity))
    bodies = [(point_on(arm, q, "link2", arm.l2 / 2), arm.m2, "$m_2 g$", COLOURS["link2"]),
              (point_on(arm, q, "link3", arm.l3 / 2), arm.m3, "$m_3 g$", COLOURS["link3"]),
              (point_on(arm, q, "link2", arm.l2), arm.M2, "$M_2 g$", COLOURS["load"]),
              (point_on(arm, q, "link3", arm.l3), arm.M3, "$M_3 g$", COLOURS["load"])]
    return [(p, mass * g, label, colour) for p, mass, label, colour in bodies if mass > 0]


def draw(arm, q=POSE):
    r"""Links 2 and 3 in the arm's plane, each weight an arrow straight down from its centre
    of mass (a load's from the end of its link), the longest a third of the arm's reach.

    ``offsets-loaded``: each weight in newtons (m2 = 2 kg, m3 = 1.5 kg, M2 = 1 kg, M3 = 2 kg),
    the longest arrows a third of the 1 m reach:

    >>> from chain3dof_cli.parameters import preset
    >>> ax = draw(preset("offsets-loaded")).axes[0]
    >>> [text.get_text() for text in ax.texts if " N" in text.get_text()]
    ['$m_2 g$\n19.6 N', '$m_3 g$\n14.7 N', '$M_2 g$\n9.81 N', '$M_3 g$\n19.6 N']
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    fig, ax = figure(4.4, 4.2)
    radial = np.array([np.cos(q[0]), np.sin(q[0]), 0.0])
    flat = lambda p: np.array([np.asarray(p) @ radial, p[2]])
    points = [flat(p) for p in skeleton(arm, q)]
    ax.add_patch(Rectangle((-arm.R, -arm.H), 2 * arm.R, arm.H, color=COLOURS["column"],
                           alpha=0.25))
    ax.plot(*np.transpose(points[1:3]), color=COLOURS["link2"], lw=5, solid_capstyle="round")
    ax.plot(*np.transpose(points[3:5]), color=COLOURS["link3"], lw=5, solid_capstyle="round")
    reach = arm.l2 + arm.l3
    weights = _weights(arm, q)
    scale = reach / 3 / max(w for _, w, _, _ in weights)
    for point, weight, label, colour in weights:
        start = flat(point)
        if label.startswith("$M"):
            ax.plot(*start, "o", color=colour, ms=4 + 3 * (weight / 9.81) ** (1 / 3))
        end = start - [0, scale * weight]
        arrow(ax, start, end, colour=colour)
        # on two lines, narrow enough to stay clear of the neighbouring arrows
        ax.annotate(f"{label}\n{weight:.3g} N", xy=end, xytext=(0, -4),
                    textcoords="offset points", ha="center", va="top", color=colour)
    arc(ax, (0, 0), 0.18 * reach, np.pi / 2, np.pi / 2 - q[1], r"$\theta_2$")
    every = np.vstack(points + [flat(p) - [0, scale * w] for p, w, _, _ in weights])
    lows, highs = every.min(axis=0) - 0.2 * reach, every.max(axis=0) + 0.2 * reach
    ax.set_xlim(min(lows[0], -arm.R - 0.05), highs[0])
    ax.set_ylim(min(lows[1], -arm.H - 0.05), highs[1])
    ax.set_title("weights, side view", fontsize=9)
    return fig
