/* The arm explorer (chain3dof_cli/scene/explorer.py): sliders -> window.chain3dof (the
   generated kernel, kernels/generated.js) -> the torques as signed bars by term and by body,
   and the arm's pose in meshcat's viewer (main.min.js), with the state kept in the URL.

   Every number shown is computed by window.chain3dof.torques and every point of the pose by
   window.chain3dof.positions; this file only lays them out.  Each element
   <div class="arm-explorer"> holds its configuration in a JSON <script> child. */
(function () {
  "use strict";

  /* The names and colours of the terms and bodies: chain3dof_cli.labels, as every explorer's
     configuration carries them (filled in by start(), before any explorer is drawn). */
  const COLOURS = {};
  const TERM_NAMES = {};
  const BODY_NAMES = {};
  const TERMS = ["inertial", "centrifugal", "coriolis", "gravity", "total"];
  const BODIES = ["column", "link2", "link3", "load2", "load3"];

  function learn(vocabulary) {
    Object.assign(COLOURS, vocabulary.colours);
    for (const t of TERMS) TERM_NAMES[t] = vocabulary.names[t];
    for (const b of BODIES) BODY_NAMES[b] = vocabulary.names[b];
  }
  const GROUP_NAMES = {angles: "Angles", rates: "Rates", accelerations: "Accelerations",
                       parameters: "Parameters"};
  const STATE_KEYS = ["q1", "q2", "q3", "qd1", "qd2", "qd3", "qdd1", "qdd2", "qdd3"];
  const SUBSCRIPTS = "₁₂₃";
  const MINUS = "\u2212";
  let counter = 0;

  function element(tag, attributes, parent, text) {
    const e = document.createElement(tag);
    for (const name in attributes || {}) e.setAttribute(name, attributes[name]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }

  /* A positive number to three significant figures as a reader reads it: 0.152, 12.3,
     or 3.41 × 10⁻⁵ when it is too small for decimals. */
  function readable(v) {
    if (v === 0 || v >= 1e-3) return String(Number(v.toPrecision(3)));
    const [mantissa, exponent] = v.toExponential(2).split("e");
    const superscript = exponent.replace(/^\+/, "").replace(/[-0-9]/g,
      (c) => "⁻⁰¹²³⁴⁵⁶⁷⁸⁹"["-0123456789".indexOf(c)]);
    return mantissa + " × 10" + superscript;
  }

  function signed(v, digits) {
    const text = Math.abs(v).toFixed(digits);
    if (Number(text) === 0) return text;        // zero has no sign: 0.000, not +0.000
    return (v < 0 ? MINUS : "+") + text;
  }

  /* --- vectors and the placing of unit pieces (column-major 4x4, as three.js reads) --- */
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                           a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => Math.hypot(a[0], a[1], a[2]);
  const times = (a, s) => [a[0] * s, a[1] * s, a[2] * s];

  function frame(x, y, z, origin) {
    return [...x, 0, ...y, 0, ...z, 0, ...origin, 1];
  }

  /* A unit cylinder (three.js: along y, centred) as a rod of radius r from a to b. */
  function rod(a, b, r) {
    const d = sub(b, a), length = norm(d);
    if (!(length > 1e-9) || !(r > 0)) return null;
    const y = times(d, 1 / length);
    const helper = Math.abs(y[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0];
    const cx = cross(y, helper), x = times(cx, 1 / norm(cx)), z = cross(x, y);
    return frame(times(x, r), d, times(z, r), times([a[0] + b[0], a[1] + b[1], a[2] + b[2]], 0.5));
  }

  function sphere(centre, r) {
    return r > 0 ? frame([r, 0, 0], [0, r, 0], [0, 0, r], centre) : null;
  }

  /* Where each piece of the recorded scene goes for arm a with joint points p, at the sizes of
     config.drawing (animation.py's density, thinnest rod and SCENE_SIZES; the formulas are
     animation.drawn_sizes', and tests/test_explorer.py compares what this draws with it). */
  function placements(a, p, drawing) {
    const rodRadius = (m, l) => Math.max(drawing.thinnest,
                                         Math.sqrt(m / (drawing.density * Math.PI * l)));
    const loadRadius = (m) => Math.cbrt(3 * m / (4 * Math.PI * drawing.density));
    const r2 = rodRadius(a.m2, a.l2), r3 = rodRadius(a.m3, a.l3);
    const reach = a.l2 + a.l3 + Math.abs(a.delta2) + Math.abs(a.delta3);
    const up = [0, 0, 1], out = drawing.stripe_out * a.R, floor = drawing.floor_thickness;
    return {
      column: rod([0, 0, -a.H], [0, 0, 0], a.R),
      stripe: frame(times(p.radial, drawing.stripe_width * a.R),
                    times(p.sideways, drawing.stripe_depth * a.R), times(up, a.H),
                    [out * p.radial[0], out * p.radial[1], -a.H / 2]),
      offset2: rod([0, 0, 0], p.shoulder, r2),
      link2: rod(p.shoulder, p.elbow, r2),
      offset3: rod(p.elbow, p.forearm, r3),
      link3: rod(p.forearm, p.tip, r3),
      load2: sphere(p.elbow, loadRadius(a.M2)),
      load3: sphere(p.tip, loadRadius(a.M3)),
      floor: rod([0, 0, -a.H - floor], [0, 0, -a.H], drawing.floor_reach * reach),
    };
  }

  /* --- the state in the URL: #q1=0&q2=60&M3=2 (a query string is read too) --- */
  function urlValues() {
    const out = {};
    const parts = [location.search.slice(1), location.hash.slice(1)];
    for (const part of parts) {
      if (part.indexOf("=") < 0) continue;
      new URLSearchParams(part).forEach(function (value, key) {
        const v = Number(value);
        if (value.trim() !== "" && Number.isFinite(v)) out[key] = v;
      });
    }
    return out;
  }

  function Explorer(root, config) {
    this.root = root;
    this.config = config;
    this.id = "arm-explorer-" + (++counter);
    this.values = Object.assign({}, config.state);
    for (const s of config.sliders) this.values[s.key] = s.value;
    this.keys = STATE_KEYS.concat(config.sliders.map((s) => s.key)
                                  .filter((k) => STATE_KEYS.indexOf(k) < 0));
    const fromUrl = urlValues();
    for (const key of this.keys) if (key in fromUrl) this.values[key] = fromUrl[key];
    this.inputs = {};
    this.build();
    this.startViewer();
    this.update();
  }

  Explorer.prototype.build = function () {
    const root = this.root, config = this.config;
    element("p", {class: "ax-title"}, root, config.title);
    const body = element("div", {class: "ax-body"}, root);
    const controls = element("div", {class: "ax-controls"}, body);
    const groups = {};
    for (const s of config.sliders) {
      if (!groups[s.group]) {
        groups[s.group] = element("fieldset", {class: "ax-group"}, controls);
        element("legend", {}, groups[s.group], GROUP_NAMES[s.group]);
      }
      this.slider(groups[s.group], s);
    }
    this.view = element("div", {class: "ax-view", role: "img",
                                "aria-label": "The arm in 3-D at the chosen angles; drag to turn the view"}, body);
    this.status = element("p", {class: "ax-status", "aria-live": "polite"}, root);
    const bars = element("div", {class: "ax-bars"}, root);
    this.bars = [];
    for (let i = 0; i < 3; i++) {
      const joint = element("section", {class: "ax-joint", "aria-label": "joint " + (i + 1)}, bars);
      const heading = element("p", {class: "ax-joint-title"}, joint);
      const rows = {};
      element("p", {class: "ax-kind"}, joint, "by term");
      for (const term in TERM_NAMES) rows[term] = this.bar(joint, TERM_NAMES[term], COLOURS[term]);
      element("p", {class: "ax-kind"}, joint, "by body");
      for (const b in BODY_NAMES) rows["body:" + b] = this.bar(joint, BODY_NAMES[b], COLOURS[b]);
      this.bars.push({heading: heading, rows: rows});
    }
  };

  Explorer.prototype.slider = function (parent, s) {
    const id = this.id + "-" + s.key;
    const row = element("div", {class: "ax-row"}, parent);
    const label = element("label", {for: id}, row, s.label + " (" + s.unit + ")");
    const range = element("input", {type: "range", id: id, min: s.min, max: s.max, step: s.step,
                                    "data-key": s.key}, row);
    const number = element("input", {type: "number", step: "any", "data-key": s.key,
                                     "aria-label": label.textContent + ", typed", class: "ax-number"}, row);
    range.value = number.value = String(this.values[s.key]);
    const self = this;
    range.addEventListener("input", function () {
      number.value = range.value;
      number.removeAttribute("aria-invalid");
      self.set(s.key, Number(range.value));
    });
    number.addEventListener("input", function () {
      const v = Number(number.value);
      if (number.value.trim() === "" || !Number.isFinite(v)) {
        number.setAttribute("aria-invalid", "true");
        return;
      }
      number.removeAttribute("aria-invalid");
      range.value = String(v);
      self.set(s.key, v);
    });
    this.inputs[s.key] = {range: range, number: number, slider: s};
  };

  Explorer.prototype.bar = function (parent, name, colour) {
    const row = element("div", {class: "ax-bar"}, parent);
    element("span", {class: "ax-bar-name"}, row, name);
    const track = element("span", {class: "ax-track", "aria-hidden": "true"}, row);
    const fill = element("span", {class: "ax-fill"}, track);
    fill.style.background = colour;
    const value = element("span", {class: "ax-value"}, row);
    return {fill: fill, value: value};
  };

  /* meshcat's viewer script.  A standalone page inlines it; on a book page explorer.py leaves
     its address in a script.arm-explorer-viewer tag, and it is fetched once the chapter has
     loaded and the reader comes within half a screen of an explorer, so that 0.9 MB of
     script never keeps the text and its formulas from the reader (issue 15).  One load for
     every explorer of the page. */
  let viewerLoading = null;
  function viewerScript() {
    if (typeof MeshCat !== "undefined") return Promise.resolve();
    const tag = document.querySelector("script.arm-explorer-viewer[data-src]");
    if (!tag) return Promise.reject(new Error("no viewer script"));
    viewerLoading = viewerLoading || new Promise(function (resolve, reject) {
      const load = function () {
        const script = document.createElement("script");
        script.src = tag.dataset.src;
        script.onload = resolve;
        script.onerror = reject;
        document.head.appendChild(script);
      };
      const whenNear = function () {
        if (!("IntersectionObserver" in window)) { load(); return; }
        const near = new IntersectionObserver(function (entries) {
          if (entries.some((entry) => entry.isIntersecting)) { near.disconnect(); load(); }
        }, {rootMargin: "50% 0px"});
        document.querySelectorAll(".arm-explorer").forEach((root) => near.observe(root));
      };
      if (document.readyState === "complete") whenNear();
      else window.addEventListener("load", whenNear);
    });
    return viewerLoading;
  }

  Explorer.prototype.startViewer = function () {
    const self = this;
    viewerScript().then(function () { self.makeViewer(); self.update(); }, function () {
      self.status.textContent = "The 3-D view needs meshcat's viewer script, which did not load.";
    });
  };

  Explorer.prototype.makeViewer = function () {
    const onload = window.onload, pane = this.view;
    const viewer = new MeshCat.Viewer(pane);
    window.onload = onload;   // meshcat sets window.onload; the page's own stays
    /* meshcat sizes its canvas to the window's height; the explorer's pane is smaller. */
    const resize = viewer.set_3d_pane_size.bind(viewer);
    viewer.set_3d_pane_size = function (w, h) {
      resize(w === undefined ? pane.clientWidth : w, h === undefined ? pane.clientHeight : h);
    };
    viewer.set_3d_pane_size();
    const self = this;
    if (typeof ResizeObserver !== "undefined") {
      new ResizeObserver(function () {
        viewer.set_3d_pane_size();
        if (self.framed) self.frame(self.framed.arm);   // the aspect may have changed
        viewer.render();
      }).observe(pane);
    }
    for (const text of this.config.scene) {
      viewer.handle_command_bytearray(Uint8Array.from(atob(text), (c) => c.charCodeAt(0)));
    }
    this.viewer = viewer;
    this.shown = {};
  };

  /* Stand the camera where the arm is in view at every pose the angle sliders reach
     (framing.js): that is inside the ball about joint 2 that the links reach, each link's and
     load's drawn radius on top, with the column and its stripe below.  Again when a parameter
     or the view's aspect changes; not as an angle moves, so the view stays still under the
     reader's hand. */
  Explorer.prototype.frame = function (arm) {
    const yUp = (p) => [p[0], p[2], -p[1]];   // meshcat's camera frame is y-up
    const camera = this.config.camera, d = this.config.drawing;
    const placed = placements(arm, window.chain3dof.positions(arm, [0, 0, 0]), d);
    const radius = (name) => placed[name] ? Math.hypot(placed[name][0], placed[name][1],
                                                       placed[name][2]) : 0;
    // every point of the links is its offset along the joint axes (at most the larger of
    // delta2, delta3) plus a length across them (at most l2 + l3) from joint 2
    const chain = Math.hypot(Math.max(Math.abs(arm.delta2), Math.abs(arm.delta3)), arm.l2 + arm.l3);
    const thickest = Math.max(radius("link2"), radius("link3"), radius("load2"), radius("load3"));
    const column = d.column_out * arm.R;
    const spheres = [{centre: [0, 0, 0], radius: chain + thickest},
                     {centre: [0, 0, -arm.H], radius: column}, {centre: [0, 0, 0], radius: column}]
      .map((s) => ({centre: yUp(s.centre), radius: s.radius}));
    const view = {centre: [0, 0, 0], right: yUp(camera.right), up: yUp(camera.up),
                  forward: yUp(camera.forward)};
    const framing = window.chain3dofFraming;
    framing.fit(this.viewer, view, framing.fromSpheres(view, spheres), camera.margin, camera.fov);
    this.framed = {arm: arm, key: JSON.stringify(arm)};
  };

  /* The arm the sliders describe, as window.chain3dof.arm takes it. */
  Explorer.prototype.arm = function () {
    const a = Object.assign({}, this.config.arm);
    a.gravity = a.gravity.slice();
    for (const s of this.config.sliders) {
      if (s.group !== "parameters") continue;
      if (s.key === "gz") a.gravity[2] = this.values.gz;
      else a[s.key] = this.values[s.key] * s.factor;
    }
    return a;
  };

  /* q, qd, qdd in SI units from the values shown (degrees). */
  Explorer.prototype.state = function () {
    const factor = Math.PI / 180, v = this.values;
    const three = (kind) => [1, 2, 3].map((i) => v[kind + i] * factor);
    return {q: three("q"), qd: three("qd"), qdd: three("qdd")};
  };

  Explorer.prototype.set = function (key, value) {
    this.values[key] = value;
    this.update();
    this.remember();
  };

  Explorer.prototype.update = function () {
    let arm, result, points;
    const s = this.state();
    try {
      arm = window.chain3dof.arm(this.arm());
      result = window.chain3dof.torques(arm, s.q, s.qd, s.qdd);
      points = window.chain3dof.positions(arm, s.q);
    } catch (error) {
      this.status.textContent = "Not an arm: " + error.message + ".";
      return;
    }
    this.status.textContent = "";
    this.last = {arm: arm, state: s, torques: result, positions: points};
    if (this.viewer && (!this.framed || this.framed.key !== JSON.stringify(arm))) this.frame(arm);
    this.drawBars(result.joints);
    this.pose(arm, points);
  };

  Explorer.prototype.drawBars = function (joints) {
    let largest = 1e-12;
    for (const j of joints) {
      for (const term in TERM_NAMES) largest = Math.max(largest, Math.abs(j[term]));
      for (const b in BODY_NAMES) largest = Math.max(largest, Math.abs(j.bodies[b]));
    }
    joints.forEach((j, i) => {
      const shown = this.bars[i];
      shown.heading.textContent = "Joint " + (i + 1) + ": τ" + SUBSCRIPTS[i] + " = " +
                                  signed(j.total, 3) + " N·m";
      for (const term in TERM_NAMES) this.setBar(shown.rows[term], j[term], largest);
      for (const b in BODY_NAMES) this.setBar(shown.rows["body:" + b], j.bodies[b], largest);
    });
  };

  Explorer.prototype.setBar = function (row, v, largest) {
    const width = 50 * Math.abs(v) / largest;
    row.fill.style.width = width + "%";
    row.fill.style.left = (v < 0 ? 50 - width : 50) + "%";
    row.value.textContent = signed(v, 3);
    row.value.setAttribute("data-value", String(v));
  };

  Explorer.prototype.pose = function (arm, points) {
    if (!this.viewer) return;
    const placed = placements(arm, points, this.config.drawing);
    for (const name in placed) {
      const path = "/meshcat/explorer/" + name, matrix = placed[name], visible = matrix !== null;
      if (this.shown[name] !== visible) {
        this.viewer.handle_command({type: "set_property", path: path, property: "visible",
                                    value: visible});
        this.shown[name] = visible;
      }
      if (visible) this.viewer.handle_command({type: "set_transform", path: path, matrix: matrix});
    }
    this.viewer.render();   // this frame, not the next one: the numbers and the pose together
  };

  /* Keep the state in the address (debounced: browsers throttle rapid history updates). */
  Explorer.prototype.remember = function () {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      // the other explorers' keys on the page stay as they are
      const params = new URLSearchParams(location.hash.indexOf("=") >= 0 ? location.hash.slice(1) : "");
      for (const key of this.keys) params.set(key, String(this.values[key]));
      try {
        history.replaceState(history.state, "", "#" + params.toString());
      } catch (error) {   // some browsers refuse history updates on file:// pages
        location.replace("#" + params.toString());
      }
    }, 150);
  };

  /* --- the move-duration slider: one rest-to-rest move, its torques for any duration T --- */
  const SVG = "http://www.w3.org/2000/svg";
  const CURVES = ["inertial", "centrifugal", "coriolis", "gravity", "total"];

  function MoveExplorer(root, config) {
    this.root = root;
    this.config = config;
    this.id = "arm-explorer-" + (++counter);
    const s = config.sliders[0];
    this.keys = [s.key];
    this.values = {};
    this.values[s.key] = s.value;
    const fromUrl = urlValues();
    if (s.key in fromUrl) this.values[s.key] = fromUrl[s.key];
    this.inputs = {};
    this.buildMove();
    this.update();
  }
  MoveExplorer.prototype.slider = Explorer.prototype.slider;
  MoveExplorer.prototype.set = Explorer.prototype.set;
  MoveExplorer.prototype.remember = Explorer.prototype.remember;

  MoveExplorer.prototype.buildMove = function () {
    const root = this.root;
    element("p", {class: "ax-title"}, root, this.config.title);
    const group = element("fieldset", {class: "ax-group"}, root);
    element("legend", {}, group, "Duration of the move");
    this.slider(group, this.config.sliders[0]);
    this.status = element("p", {class: "ax-readout", "aria-live": "polite"}, root);
    const legend = element("p", {class: "ax-legend"}, root);
    for (const term of CURVES) {
      const item = element("span", {class: "ax-key"}, legend);
      element("span", {class: "ax-swatch"}, item).style.background = COLOURS[term];
      item.appendChild(document.createTextNode(TERM_NAMES[term]));
    }
    const charts = element("div", {class: "ax-bars"}, root);
    this.charts = [0, 1, 2].map((i) => chart(charts, "Joint " + (i + 1) + ": torque (N·m) over the move",
                                             "torques of joint " + (i + 1) + " against time", CURVES));
  };

  MoveExplorer.prototype.update = function () {
    const c = this.config, T = this.values[c.sliders[0].key];
    if (!(T > 0)) { this.status.textContent = "The duration must be positive."; return; }
    const series = [0, 1, 2].map(() => { const o = {}; for (const k of CURVES) o[k] = []; return o; });
    const api = window.chain3dof, arm = api.arm(c.arm);
    for (let k = 0; k < c.u.length; k++) {
      const qd = c.qd[k].map((x) => x / T), qdd = c.qdd[k].map((x) => x / (T * T));
      api.torques(arm, c.q[k], qd, qdd).joints.forEach((j, i) => {
        for (const term of CURVES) series[i][term].push(j[term]);
      });
    }
    const peak = (values) => values.reduce((m, v) => Math.max(m, Math.abs(v)), 0);
    const peaks = series.map((s) => { const o = {}; for (const k of CURVES) o[k] = peak(s[k]); return o; });
    /* The dynamic terms scale as 1/T^2 and gravity not at all, so the crossing is exact. */
    const crossing = peaks.map((p) => {
      const dynamic = Math.max(p.inertial, p.centrifugal, p.coriolis);
      return p.gravity > 1e-9 * Math.max(1, dynamic) ? T * Math.sqrt(dynamic / p.gravity) : null;
    });
    this.last = {T: T, peaks: peaks, crossing: crossing, series: series};
    this.status.textContent = peaks.map((p, i) => {
      const dynamic = Math.max(p.inertial, p.centrifugal, p.coriolis);
      return "Joint " + (i + 1) + ": largest dynamic term " + dynamic.toFixed(2) + " N·m, gravity " +
             p.gravity.toFixed(2) + " N·m" + (crossing[i] === null ? " (gravity does not load it)."
             : "; the dynamics overtake gravity for moves faster than " + crossing[i].toFixed(2) + " s.");
    }).join("\n");
    series.forEach((s, i) => plot(this.charts[i], s, c.u, "t = " + T.toFixed(2) + " s", 1));
  };

  /* A chart: an SVG with a zero line, one polyline per curve and three labels. */
  function chart(parent, caption, description, names) {
    const box = element("figure", {class: "ax-chart"}, parent);
    element("figcaption", {}, box, caption);
    const svg = document.createElementNS(SVG, "svg");
    svg.setAttribute("viewBox", "0 0 300 150");
    svg.setAttribute("role", "img");
    svg.setAttribute("aria-label", description);
    box.appendChild(svg);
    const add = (tag, attrs) => {
      const e = document.createElementNS(SVG, tag);
      for (const k in attrs) e.setAttribute(k, attrs[k]);
      svg.appendChild(e);
      return e;
    };
    const zero = add("line", {x1: 0, x2: 300, stroke: "#808080", "stroke-width": 0.5});
    const curves = {};
    for (const name of names) {
      curves[name] = add("polyline", {fill: "none", stroke: COLOURS[name],
                                      "stroke-width": name === "total" ? 2 : 1.3});
    }
    const labels = [[2, 10, "start"], [2, 148, "start"], [298, 148, "end"]].map(
      ([x, y, anchor]) => add("text", {x: x, y: y, "text-anchor": anchor, "font-size": 10}));
    return {zero: zero, curves: curves, labels: labels};
  }

  /* Draw curves (name -> values at the fractions xs of the chart's width). */
  function plot(c, curves, xs, end, digits) {
    let low = 0, high = 0;
    for (const k in curves) for (const v of curves[k]) { low = Math.min(low, v); high = Math.max(high, v); }
    if (high - low < 1e-12) { high += 1; low -= 1; }
    const y = (v) => 8 + 130 * (high - v) / (high - low);
    for (const k in curves) {
      c.curves[k].setAttribute("points", curves[k].map((v, n) =>
        (300 * xs[n]).toFixed(1) + "," + y(v).toFixed(1)).join(" "));
    }
    c.zero.setAttribute("y1", y(0));
    c.zero.setAttribute("y2", y(0));
    c.labels[0].textContent = signed(high, digits);
    c.labels[1].textContent = signed(low, digits);
    c.labels[2].textContent = end;
  }

  /* --- the control chapter: simulate a controller tracking a demo move (dynamics.js) --- */
  const CHOICES = {demo: "demos", control: "controllers", model: "models"};
  const CHOICE_LABELS = {demo: "Move", control: "Controller", model: "Its model"};

  function ControlExplorer(root, config) {
    this.root = root;
    this.config = config;
    this.id = "arm-explorer-" + (++counter);
    const s = config.sliders[0];
    this.keys = [s.key].concat(Object.keys(CHOICES));
    this.values = Object.assign({}, config.choices);
    this.values[s.key] = s.value;
    const fromUrl = urlValues();
    if (s.key in fromUrl) this.values[s.key] = fromUrl[s.key];
    const words = new URLSearchParams(location.hash.slice(1));
    for (const key in CHOICES) {
      const v = words.get(key);
      if (v !== null && v in config[CHOICES[key]]) this.values[key] = v;
    }
    this.inputs = {};
    this.buildControl();
    this.update();
  }
  ControlExplorer.prototype.slider = Explorer.prototype.slider;
  ControlExplorer.prototype.remember = Explorer.prototype.remember;
  /* A run takes tens of milliseconds: while a slider is dragged, run once per frame. */
  ControlExplorer.prototype.set = function (key, value) {
    this.values[key] = value;
    if (!this.pending) {
      this.pending = requestAnimationFrame(() => { this.pending = 0; this.update(); });
    }
    this.remember();
  };

  ControlExplorer.prototype.buildControl = function () {
    const root = this.root, config = this.config, self = this;
    element("p", {class: "ax-title"}, root, config.title);
    const group = element("fieldset", {class: "ax-group"}, root);
    element("legend", {}, group, "Move and controller");
    for (const key in CHOICES) {
      const row = element("div", {class: "ax-row ax-choice"}, group);
      const id = this.id + "-" + key;
      element("label", {for: id}, row, CHOICE_LABELS[key]);
      const select = element("select", {id: id, "data-key": key}, row);
      const options = config[CHOICES[key]];
      for (const name in options) {
        const text = typeof options[name] === "string" ? options[name]
                     : (options[name].label || name + ": " + options[name].text);
        element("option", {value: name}, select, text);
      }
      select.value = this.values[key];
      select.addEventListener("change", function () { self.set(key, select.value); });
      this.inputs[key] = {select: select};
    }
    this.slider(group, config.sliders[0]);
    this.status = element("p", {class: "ax-readout", "aria-live": "polite"}, root);
    const charts = element("div", {class: "ax-bars"}, root);
    this.charts = [0, 1, 2].map((i) => chart(charts, "Joint " + (i + 1) + ": tracking error (rad)",
                                             "tracking error of joint " + (i + 1) + " against time",
                                             ["total"]));
  };

  /* The run `chain3dof simulate --demo D --speed S --control C [--model-param M3=0]` makes. */
  ControlExplorer.prototype.spec = function () {
    const c = this.config, v = this.values, d = c.demos[v.demo];
    const model = Object.assign({}, c.arm);
    for (const name of c.models[v.model].zero) model[name] = 0;
    const duration = d.duration / v.speed;
    return {arm: c.arm, model: model, control: v.control, kp: c.kp, kd: c.kd,
            target: {start: d.start, goal: d.goal, duration: duration},
            q0: d.start.slice(), qd0: [0, 0, 0], rate: 100,
            duration: Math.max(c.least, duration + c.settle)};
  };

  ControlExplorer.prototype.update = function () {
    const v = this.values;
    if (!(v.speed > 0)) { this.status.textContent = "The speed must be positive."; return; }
    let run;
    const spec = this.spec();
    try {
      run = window.chain3dof.simulate(spec);
    } catch (error) {
      this.status.textContent = "The simulation stopped: " + error.message + ".";
      return;
    }
    const errors = [0, 1, 2].map((i) => run.desired.map((d, n) => d[i] - run.q[n][i]));
    let worst = 0, joint = 0;
    errors.forEach((e, i) => e.forEach((x) => { if (Math.abs(x) > worst) { worst = Math.abs(x); joint = i + 1; } }));
    this.last = {values: Object.assign({}, v), spec: spec, run: run, worst: worst};
    this.status.textContent = "Largest tracking error " + readable(worst) + " rad (" +
      readable(worst * 180 / Math.PI) + "°), at joint " + joint + ", over a " +
      spec.target.duration.toFixed(2) + " s move and " +
      (spec.duration - spec.target.duration).toFixed(2) + " s after it.";
    const xs = run.t.map((t) => t / spec.duration);
    errors.forEach((e, i) => plot(this.charts[i], {total: e}, xs,
                                  "t = " + spec.duration.toFixed(2) + " s", 3));
  };

  function start() {
    const api = window.chain3dof;
    if (!api || !api.torques) return;
    api.explorers = api.explorers || [];
    for (const root of document.querySelectorAll(".arm-explorer")) {
      if (root.explorer) continue;
      const source = root.querySelector("script.arm-explorer-config");
      const config = JSON.parse(source.textContent);
      learn(config.vocabulary);
      const kind = {move: MoveExplorer, control: ControlExplorer}[config.kind] || Explorer;
      root.explorer = new kind(root, config);
      api.explorers.push(root.explorer);
    }
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
