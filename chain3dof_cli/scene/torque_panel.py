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
    """Per joint (a list of three), each series name -> the torque (N m) at every sample."""
    t = joint_torques(arm, trajectory.q, trajectory.qd, trajectory.qdd)
    finite_or_error(torque_quantities(t),
                    lambda n: f"for this arm at t = {plain(trajectory.t[n])} s of the motion")
    return [{name: getattr(t, name)[:, j] for name in SERIES} for j in range(3)]


def _rounded(values):
    return [float(f"{v:.6g}") for v in np.asarray(values, dtype=np.float64)]


def panel_data(arm, trajectory):
    """What the page's script plots: times from 0 (s), the first time, and the series."""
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
    """The panel's elements and its data, for :func:`chain3dof_cli.scene.recording.scene_page`."""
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
