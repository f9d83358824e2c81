/* Forward dynamics in the page, for the control chapter's explorer: the laws of
   chain3dof_cli/motion/simulation.py (free motion, gravity hold, PD, computed torque on a model
   that may be wrong) integrated with a fixed-step classical Runge-Kutta method.

   The arm's dynamics are the generated kernel's (window.chain3dof, kernels/generated.js):
   theta_ddot = M(theta)^-1 (tau - bias), M from massMatrix, bias = the torques at zero
   acceleration.  The target is the minimum-jerk move of point_to_point (simulation.py), the one
   quintic from rest to rest.

   window.chain3dof.simulate({arm, model, control, target: {start, goal, duration}, q0, qd0,
                              duration, rate, step, kp, kd})
     -> {t, q, qd, desired}   (angles in rad, rates rad/s, times s; one row per sample) */
(function (root) {
  "use strict";
  const api = root.chain3dof;

  /* simulation.point_to_point: rest at start until t = 0, rest at goal from t = duration. */
  function minimumJerk(start, goal, duration) {
    return function (t) {
      if (t <= 0) return [start.slice(), [0, 0, 0], [0, 0, 0]];
      if (t >= duration) return [goal.slice(), [0, 0, 0], [0, 0, 0]];
      const u = t / duration;
      const shape = u * u * u * (10 - 15 * u + 6 * u * u);
      const rate = 30 * u * u * (1 - u) * (1 - u) / duration;
      const acceleration = 60 * u * (1 - u) * (1 - 2 * u) / (duration * duration);
      const change = [0, 1, 2].map((i) => goal[i] - start[i]);
      return [change.map((c, i) => start[i] + c * shape), change.map((c) => c * rate),
              change.map((c) => c * acceleration)];
    };
  }

  const ZERO = [0, 0, 0];
  /* From the kernel's outputs (terms x joints, as generated.py): the totals, the gravity. */
  const totals = (o) => [0, 1, 2].map((i) => o[i] + o[3 + i] + o[6 + i] + o[9 + i]);
  const gravity = (o) => [o[9], o[10], o[11]];

  /* simulation.Controller: tau(t, q, qd). */
  function controller(kind, model, target, kp, kd) {
    if (kind === "none") return () => ZERO;
    if (kind === "hold") return (t, q) => gravity(model.terms(q, ZERO, ZERO));
    const [want, wantRate, wantAcceleration] = [0, 1, 2];
    return function (t, q, qd) {
      const d = target(t);
      const feedback = [0, 1, 2].map((i) => kp[i] * (d[want][i] - q[i]) + kd[i] * (d[wantRate][i] - qd[i]));
      if (kind === "pd") return feedback;
      const model_torque = totals(model.terms(d[want], d[wantRate], d[wantAcceleration]));
      return model_torque.map((x, i) => x + feedback[i]);
    };
  }

  /* M x = b for a symmetric positive definite 3 x 3 M (Cholesky). */
  function solve(M, b) {
    const l11 = Math.sqrt(M[0][0]), l21 = M[1][0] / l11, l31 = M[2][0] / l11;
    const l22 = Math.sqrt(M[1][1] - l21 * l21), l32 = (M[2][1] - l31 * l21) / l22;
    const l33 = Math.sqrt(M[2][2] - l31 * l31 - l32 * l32);
    if (!(l33 > 0 && l22 > 0 && l11 > 0)) throw new RangeError("singular mass matrix");
    const y1 = b[0] / l11, y2 = (b[1] - l21 * y1) / l22, y3 = (b[2] - l31 * y1 - l32 * y2) / l33;
    const x3 = y3 / l33, x2 = (y2 - l32 * x3) / l22, x1 = (y1 - l21 * x2 - l31 * x3) / l11;
    return [x1, x2, x3];
  }

  function acceleration(arm, q, qd, tau) {
    const bias = totals(arm.terms(q, qd, ZERO));
    const [i11, i12, i13, i22, i23, i33] = arm.massEntries(q);
    return solve([[i11, i12, i13], [i12, i22, i23], [i13, i23, i33]], tau.map((x, i) => x - bias[i]));
  }

  /* One classical Runge-Kutta step of y = (q, qd) from t to t + h. */
  function step(f, t, q, qd, h) {
    const a1 = f(t, q, qd);
    const mid = (x, dx, s) => x.map((v, i) => v + s * dx[i]);
    const q2 = mid(q, qd, h / 2), qd2 = mid(qd, a1, h / 2), a2 = f(t + h / 2, q2, qd2);
    const q3 = mid(q, qd2, h / 2), qd3 = mid(qd, a2, h / 2), a3 = f(t + h / 2, q3, qd3);
    const q4 = mid(q, qd3, h), qd4 = mid(qd, a3, h), a4 = f(t + h, q4, qd4);
    return [q.map((v, i) => v + h / 6 * (qd[i] + 2 * qd2[i] + 2 * qd3[i] + qd4[i])),
            qd.map((v, i) => v + h / 6 * (a1[i] + 2 * a2[i] + 2 * a3[i] + a4[i]))];
  }

  function simulate(spec) {
    const arm = api.prepare(spec.arm), model = api.prepare(spec.model || spec.arm);
    const target = spec.target ? minimumJerk(spec.target.start, spec.target.goal,
                                             spec.target.duration) : null;
    const law = controller(spec.control || "none", model, target, spec.kp, spec.kd);
    const f = (t, q, qd) => acceleration(arm, q, qd, law(t, q, qd));
    const rate = spec.rate || 100, samples = Math.max(Math.round(spec.duration * rate), 1);
    const interval = spec.duration / samples;
    const substeps = Math.max(1, Math.ceil(interval / (spec.step || 1e-3)));
    let q = spec.q0.slice(), qd = spec.qd0.slice();
    const out = {t: [0], q: [q], qd: [qd], desired: target ? [target(0)[0]] : null};
    for (let n = 1; n <= samples; n++) {
      const t0 = (n - 1) * interval, h = interval / substeps;
      for (let k = 0; k < substeps; k++) [q, qd] = step(f, t0 + k * h, q, qd, h);
      const t = n * interval;
      out.t.push(t); out.q.push(q); out.qd.push(qd);
      if (target) out.desired.push(target(t)[0]);
    }
    return out;
  }

  api.simulate = simulate;
  api.minimumJerk = minimumJerk;
})(typeof window !== "undefined" ? window : globalThis);
