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
  data.joints.forEach(function (joint, j) {
    var svg = document.getElementById("plot" + j), lo = 0, hi = 0;
    data.series.forEach(function (name) {
      joint[name].forEach(function (v) { lo = Math.min(lo, v); hi = Math.max(hi, v); });
    });
    if (hi - lo < 1e-9) { hi += 1; lo -= 1; }
    var pad = 0.06 * (hi - lo); lo -= pad; hi += pad;
    function y(v) { return (100 * (hi - v) / (hi - lo)).toFixed(2); }
    function x(s) { return (1000 * s / duration).toFixed(1); }
    el("line", {x1: 0, x2: 1000, y1: y(0), y2: y(0), stroke: "#bbb",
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
