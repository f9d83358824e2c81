// The torque chart under an animation (chain3dof_cli/scene/torque_panel.py): draws the
// plots, then follows meshcat's animation clock (its first action's time) on every frame; a
// click on a plot seeks there.  window.armAnimation lets tests read the clock.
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
        cell.textContent = v.toFixed(3).replace(/^-(0\.0+)$/, "$1");   // no -0.000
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
