"""The torque chart under an animation: per joint, the actuator torque and its four terms
(memo, "Calculation of actuator torques": inertial, centrifugal, Coriolis, gravity) against
time, with a cursor and a table of the values now, driven by the animation's own clock.

The numbers are :func:`chain3dof_cli.numerics.joint_torques` at the animated states; the page
only draws them.
"""

import html
import json

import numpy as np

from ..numerics import joint_torques
from ..torques import TERMS

#: Colour of each plotted series (the total in black).
COLOURS = {"inertial": "#1f77b4", "centrifugal": "#e6820e", "coriolis": "#2a9d3a",
           "gravity": "#8e44ad", "total": "#111111"}
LABELS = {"inertial": "inertial", "centrifugal": "centrifugal", "coriolis": "Coriolis",
          "gravity": "gravity", "total": "total"}
SERIES = (*TERMS, "total")


def torque_series(arm, trajectory):
    """Per joint (a list of three), each series name -> the torque (N m) at every sample."""
    t = joint_torques(arm, trajectory.q, trajectory.qd, trajectory.qdd)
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


PANEL_STYLE = """<style>
#torques { flex: 0 0 auto; padding: 4px 8px 6px; border-top: 1px solid #ccc; background: #fafafa; }
#torques .bar { display: flex; gap: 10px; align-items: center; margin-bottom: 2px; }
#torques .title { font-weight: 600; flex: 1 1 auto; }
#torques button { font: inherit; padding: 0 8px; }
#torques .plots { display: flex; gap: 8px; }
#torques .plot { flex: 1 1 0; min-width: 0; }
#torques .plot svg { width: 100%; height: 110px; display: block; background: #fff;
  border: 1px solid #ddd; cursor: pointer; }
#torques .head { display: flex; justify-content: space-between; font-size: 12px; }
#torques table { border-collapse: collapse; font-size: 12px; margin-top: 3px; width: 100%; }
#torques td, #torques th { padding: 0 6px; text-align: right; font-variant-numeric: tabular-nums; }
#torques td:first-child, #torques th:first-child { text-align: left; }
#torques .swatch { display: inline-block; width: 10px; height: 10px; margin-right: 4px; }
#torques td.dominant { font-weight: 700; text-decoration: underline; }
</style>"""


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


#: Draws the plots, then follows meshcat's animation clock (its first action's time) on
#: every frame; a click on a plot seeks there.  ``window.armAnimation`` lets tests read the
#: clock.
PANEL_SCRIPT = """
(function () {
  var data = JSON.parse(document.getElementById("torque-data").textContent);
  var t = data.t, duration = t[t.length - 1], svgns = "http://www.w3.org/2000/svg";
  var animator = viewer.animator;
  function now() { return animator.actions.length ? animator.actions[0].time : 0; }
  function el(name, attrs, parent) {
    var e = document.createElementNS(svgns, name);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    parent.appendChild(e);
    return e;
  }
  var cursors = [];
  // A time axis under each chart: "nice" ticks (1, 2 or 5 times a power of ten, about four
  // of them), each a faint line on the chart and its value in seconds below it; the zero
  // line drawn darker.
  document.head.insertAdjacentHTML("beforeend", "<style>" +
    "#torques .taxis { position: relative; height: 13px; font-size: 10px; color: #555; } " +
    "#torques .taxis span { position: absolute; transform: translateX(-50%); " +
    "white-space: nowrap; } #torques .taxis span:first-child { transform: none; } " +
    "#torques .taxis span.last { transform: translateX(-100%); }</style>");
  var raw = duration / 4, power = Math.pow(10, Math.floor(Math.log10(raw)));
  var tick = [1, 2, 5, 10].map(function (m) { return m * power; })
                          .filter(function (m) { return m >= raw; })[0];
  function timeAxis(svg, x) {
    var axis = document.createElement("div");
    axis.className = "taxis";
    for (var s = 0; s <= duration + 1e-9; s += tick) {
      el("line", {x1: x(s), x2: x(s), y1: 0, y2: 100, stroke: "#e2e2e2",
                  "vector-effect": "non-scaling-stroke"}, svg);
      var label = document.createElement("span");
      label.style.left = (100 * s / duration) + "%";
      var last = s + tick > duration + 1e-9;
      label.textContent = +(data.t0 + s).toFixed(3) + (last ? " s" : "");
      if (last && s > 0.8 * duration) label.className = "last";
      axis.appendChild(label);
    }
    svg.parentNode.insertBefore(axis, svg.nextSibling);
  }
  data.joints.forEach(function (joint, j) {
    var svg = document.getElementById("plot" + j), lo = 0, hi = 0;
    data.series.forEach(function (name) {
      joint[name].forEach(function (v) { lo = Math.min(lo, v); hi = Math.max(hi, v); });
    });
    if (hi - lo < 1e-9) { hi += 1; lo -= 1; }
    var pad = 0.06 * (hi - lo); lo -= pad; hi += pad;
    function y(v) { return (100 * (hi - v) / (hi - lo)).toFixed(2); }
    function x(s) { return (1000 * s / duration).toFixed(1); }
    timeAxis(svg, x);
    el("line", {x1: 0, x2: 1000, y1: y(0), y2: y(0), stroke: "#888",
                "vector-effect": "non-scaling-stroke"}, svg);

    data.series.forEach(function (name) {
      var points = joint[name].map(function (v, k) { return x(t[k]) + "," + y(v); });
      el("polyline", {points: points.join(" "), fill: "none", stroke: data.colours[name],
                      "stroke-width": name === "total" ? 2.2 : 1.4,
                      "vector-effect": "non-scaling-stroke"}, svg);
    });
    cursors.push(el("line", {x1: 0, x2: 0, y1: 0, y2: 100, stroke: "#c00",
                             "stroke-width": 1.5, "vector-effect": "non-scaling-stroke"}, svg));
    document.getElementById("range" + j).textContent =
      (lo + pad).toPrecision(3) + " … " + (hi - pad).toPrecision(3);
    svg.addEventListener("click", function (event) {
      var box = svg.getBoundingClientRect();
      animator.seek(duration * (event.clientX - box.left) / box.width);
    });
  });
  var button = document.getElementById("playpause");
  button.addEventListener("click", function () {
    if (animator.playing) { animator.pause(); } else { animator.play(); }
  });
  function index(s) {
    var a = 0, b = t.length - 1;
    while (b - a > 1) { var m = (a + b) >> 1; if (t[m] <= s) a = m; else b = m; }
    return (s - t[a] <= t[b] - s) ? a : b;
  }
  function update() {
    var s = now(), k = index(s);
    document.getElementById("clock").textContent = "t = " + (data.t0 + s).toFixed(2) + " s";
    button.textContent = animator.playing ? "pause" : "play";
    data.joints.forEach(function (joint, j) {
      var xs = (1000 * s / duration).toFixed(1), best = null, bestSize = -1;
      cursors[j].setAttribute("x1", xs); cursors[j].setAttribute("x2", xs);
      data.series.forEach(function (name) {
        var cell = document.getElementById("v" + j + "-" + name), v = joint[name][k];
        cell.textContent = v.toFixed(3);
        cell.classList.remove("dominant");
        if (name !== "total" && Math.abs(v) > bestSize) { best = cell; bestSize = Math.abs(v); }
      });
      if (best && bestSize > 1e-9) best.classList.add("dominant");
    });
    requestAnimationFrame(update);
  }
  window.armAnimation = {time: now, duration: duration, data: data};
  requestAnimationFrame(update);
})();
"""
