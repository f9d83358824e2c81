"""The torque chart under an animation: per joint, the actuator torque and its four terms
(memo, "Calculation of actuator torques": inertial, centrifugal, Coriolis, gravity) against
time, with a cursor and a table of the values now, driven by the animation's own clock.

The numbers are :func:`chain3dof_cli.numerics.joint_torques` at the animated states; the page
only draws them.
"""

import html
import json
from importlib import resources

import numpy as np

from ..labels import series_colours, series_labels
from ..errors import finite_or_error, plain, torque_quantities
from ..numerics import joint_torques
from ..torques import TERMS

#: Colour and label of each plotted series: the four terms and the total (drawn thicker).
COLOURS = series_colours()
LABELS = series_labels()
SERIES = (*TERMS, "total")


def torque_series(arm, trajectory):
    """Per joint (a list of three), each series name -> the torque (N m) at every sample.

    Joint 2 of the memo's first device with its load through the reach, at 0, 1 and 2 s:
    at rest at either end, gravity's share is the whole torque.

    >>> from chain3dof_cli.parameters import preset
    >>> from chain3dof_cli.motion.demos import DEMOS
    >>> arm, reach = preset("offsets-loaded"), DEMOS["reach"].trajectory(rate=1.0)
    >>> joint2 = torque_series(arm, reach)[1]
    >>> joint2["total"].round(3).tolist(), joint2["gravity"].round(3).tolist()
    ([-23.078, -35.524, -36.261], [-23.078, -32.483, -36.261])

    A rate that overflows is refused with the time it happens:

    >>> from chain3dof_cli.motion.trajectory import Trajectory
    >>> still, spun = np.zeros((2, 3)), np.array([[0.0, 0, 0], [1e200, 0, 0]])
    >>> torque_series(arm, Trajectory([0.0, 0.5], still, spun, still))
    Traceback (most recent call last):
    ...
    chain3dof_cli.errors.NotFiniteError: the torque at joint 2 overflows (not finite) for this arm at t = 0.5 s of the motion
    """
    t = joint_torques(arm, trajectory.q, trajectory.qd, trajectory.qdd)
    finite_or_error(torque_quantities(t),
                    lambda n: f"for this arm at t = {plain(trajectory.t[n])} s of the motion")
    return [{name: getattr(t, name)[:, j] for name in SERIES} for j in range(3)]


def _rounded(values):
    return [float(f"{v:.6g}") for v in np.asarray(values, dtype=np.float64)]


def panel_data(arm, trajectory):
    """What the page's script plots: times from 0 (s), the first time, and the series.

    >>> from chain3dof_cli.parameters import preset
    >>> from chain3dof_cli.motion.demos import DEMOS
    >>> arm, reach = preset("offsets-loaded"), DEMOS["reach"].trajectory(rate=1.0)
    >>> data = panel_data(arm, reach)
    >>> data["t"], data["series"], data["joints"][1]["total"]       # s; N m to 6 digits
    ([0.0, 1.0, 2.0], ('inertial', 'centrifugal', 'coriolis', 'gravity', 'total'), [-23.0776, -35.5242, -36.2612])
    """
    return {
        "t": _rounded(trajectory.t - trajectory.t[0]),
        "t0": float(trajectory.t[0]),
        "series": SERIES,
        "colours": COLOURS,
        "labels": LABELS,
        "joints": [{name: _rounded(values) for name, values in joint.items()}
                   for joint in torque_series(arm, trajectory)],
    }


def _asset(name):
    """The text of one of the panel's files in ``scene/assets`` (package data)."""
    return resources.files(__package__).joinpath("assets", name).read_text(encoding="utf-8")


#: The panel's style sheet, for the page's head.
PANEL_STYLE = "<style>\n" + _asset("torque_panel.css") + "</style>"


def panel_body(title, data):
    """The panel's elements and its data, for :func:`chain3dof_cli.scene.recording.scene_page`.

    >>> from chain3dof_cli.parameters import preset
    >>> from chain3dof_cli.motion.demos import DEMOS
    >>> arm, reach = preset("offsets-loaded"), DEMOS["reach"].trajectory(rate=1.0)
    >>> body = panel_body("Reach", panel_data(arm, reach))
    >>> body.count("<svg"), '<span class="title">Reach</span>' in body, '"t": [0.0, 1.0, 2.0]' in body
    (3, True, True)
    """
    plots = "".join(
        f'<div class="plot"><div class="head"><span>joint {j + 1} torque (N·m)</span>'
        f'<span class="range" id="range{j}"></span></div>'
        f'<svg id="plot{j}" viewBox="0 0 1000 100" preserveAspectRatio="none"></svg></div>'
        for j in range(3))
    rows = "".join(
        f'<tr><td><span class="swatch" style="background:{COLOURS[name]}"></span>'
        f'{LABELS[name]}</td>' + "".join(f'<td id="v{j}-{name}"></td>' for j in range(3))
        + "</tr>"
        for name in SERIES)
    return (f'<div id="torques"><div class="bar"><span class="title">{html.escape(title)}'
            f'</span><span id="clock"></span><button id="playpause" type="button">pause'
            f'</button></div><div class="plots">{plots}</div>'
            f'<table><tr><th>actuator torque now (N·m); the largest term underlined</th>'
            f'<th>joint 1</th><th>joint 2</th><th>joint 3</th></tr>{rows}</table></div>'
            f'<script type="application/json" id="torque-data">{json.dumps(data)}</script>')


#: Draws the plots and follows the animation's clock (``assets/torque_panel.js``).
PANEL_SCRIPT = _asset("torque_panel.js")
