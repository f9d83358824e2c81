"""The upright column divided into cylindrical shells: memo figure 4."""

import numpy as np
from matplotlib.patches import Annulus, Circle

from .style import COLOURS, arrow, figure


def draw(arm, shell=0.6, thickness=0.08):
    r"""Top view of the column of radius R with one shell of radius s = ``shell`` R and
    thickness ds = ``thickness`` R; its particles move at s theta1-dot.

    The column of ``offsets-loaded`` (R = 0.1 m): the solid disc, its outline, the shell, and
    the labels of the drawing:

    >>> from chain3dof_cli.parameters import preset
    >>> ax = draw(preset("offsets-loaded")).axes[0]
    >>> [type(patch).__name__ for patch in ax.patches], ax.patches[0].get_radius()
    (['Circle', 'Circle', 'Annulus'], 0.1)
    >>> [text.get_text() for text in ax.texts if text.get_text()]
    ['$s$', '$s\\,\\dot\\theta_1$', '$ds$', '$R$', 'top view']
    >>> import matplotlib.pyplot as plt; plt.close("all")
    """
    fig, ax = figure(4.2, 4.0)
    R = arm.R
    ax.add_patch(Circle((0, 0), R, color=COLOURS["column"], alpha=0.25))
    ax.add_patch(Circle((0, 0), R, fill=False, color=COLOURS["column"], lw=1.5))
    s, ds = shell * R, thickness * R
    ax.add_patch(Annulus((0, 0), s + ds, ds, color=COLOURS["particle"], alpha=0.8))
    arrow(ax, (0, 0), (s, 0))
    ax.text(s / 2, -0.08 * R, "$s$", ha="center")
    angle = np.radians(55)
    point = (s + ds / 2) * np.array([np.cos(angle), np.sin(angle)])
    tangent = np.array([-np.sin(angle), np.cos(angle)])
    arrow(ax, point, point + 0.45 * R * tangent, r"$s\,\dot\theta_1$",
          colour=COLOURS["particle"], where=1.25)
    ax.annotate("$ds$", xy=((s + ds) * np.cos(-0.6), (s + ds) * np.sin(-0.6)),
                xytext=(0.95 * R, -0.85 * R), arrowprops={"arrowstyle": "->", "lw": 0.8})
    arrow(ax, (0, 0), (-R * np.cos(0.8), -R * np.sin(0.8)))
    ax.text(-0.62 * R * np.cos(0.8), -0.62 * R * np.sin(0.8) + 0.08 * R, "$R$")
    ax.set_xlim(-1.2 * R, 1.3 * R)
    ax.set_ylim(-1.2 * R, 1.3 * R)
    ax.text(-1.15 * R, 1.15 * R, "top view", fontsize=9)
    return fig
