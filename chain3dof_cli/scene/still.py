"""A still of an animation, for paper: the arm at a few poses along its motion, drawn from
the 3-D view's direction (an orthographic projection), the latest pose darkest.

A printed page cannot play a meshcat scene, and prints its ``<iframe>`` as an empty box; the
book's print style shows this picture in its place.
"""

import io

import numpy as np

from .animation import COLOURS, body_points, view_axes

#: How many poses a still shows, evenly spaced in time.
POSES = 5


def _hex(colour):
    return f"#{colour:06x}"


def write_still(path, arm, q):
    """Write an SVG still of ``arm`` along joint angles ``q`` (rad, ``(N, 3)``) to ``path``.

    >>> import math, tempfile, pathlib
    >>> from chain3dof_cli.parameters import Arm
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "still.svg"
    >>> write_still(out, Arm(), [[0.0, 0.0, 0.0], [math.pi / 2, math.pi / 2, 0.0]])
    >>> out.read_text().startswith("<?xml")
    True
    """
    # a Figure of its own, not pyplot's: switching pyplot to Agg here (as this did) left a
    # chapter that embeds an animation with no figures after it (Jupyter's inline backend gone)
    from matplotlib.figure import Figure

    from ..files import write_text

    q = np.atleast_2d(np.asarray(q, dtype=np.float64))
    chosen = q[np.linspace(0, len(q) - 1, min(POSES, len(q))).round().astype(int)]
    right, up, _forward = view_axes(arm)
    flat = body_points(arm, chosen) @ np.stack([right, up], axis=1)   # (poses, 8, 2)
    figure = Figure(figsize=(5.0, 3.6))
    axes = figure.subplots()
    for k, pose in enumerate(flat):
        alpha = 0.25 + 0.75 * (k + 1) / len(flat)
        foot, top, shoulder, elbow, offset2, forearm, tip, offset3 = pose
        axes.plot(*zip(foot, top), color=_hex(COLOURS["column"]), lw=10, alpha=alpha,
                  solid_capstyle="butt")
        axes.plot(*zip(offset2, shoulder), color=_hex(COLOURS["offset"]), lw=3, alpha=alpha)
        axes.plot(*zip(shoulder, elbow), color=_hex(COLOURS["link2"]), lw=4, alpha=alpha)
        axes.plot(*zip(offset3, forearm), color=_hex(COLOURS["offset"]), lw=3, alpha=alpha)
        axes.plot(*zip(forearm, tip), color=_hex(COLOURS["link3"]), lw=4, alpha=alpha)
        for body, point, mass in (("load2", elbow, arm.M2), ("load3", tip, arm.M3)):
            if mass > 0:
                axes.plot(*point, "o", color=_hex(COLOURS[body]), ms=4 + 3 * mass ** (1 / 3),
                          alpha=alpha)
    axes.set_aspect("equal")
    axes.axis("off")
    figure.tight_layout()
    buffer = io.StringIO()
    figure.savefig(buffer, format="svg")
    write_text(path, buffer.getvalue())
