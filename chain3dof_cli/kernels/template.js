/* GENERATED */
/* The template is chain3dof_cli/kernels/template.js; the arithmetic is that of
   chain3dof_cli/kernels/generated.py (torque_terms, mass_matrix_entries), with the same common
   subexpressions, plus the energies and the joint positions of the same derivation.

   The page API, on window.chain3dof (SI units, radians):
     torques(arm, q, qd, qdd)  -> {joints: [{joint, inertial, centrifugal, coriolis, gravity,
                                   total, bodies: {column, link2, link3, load2, load3}}, x3]}
                                  (the `joints` array of the CLI's JSON contract)
     massMatrix(arm, q)        -> [[I11, I12, I13], [I12, I22, I23], [I13, I23, I33]]
     energy(arm, q, qd)        -> {kinetic, potential}
     positions(arm, q)         -> {shoulder, elbow, forearm, tip, radial, sideways} ([x, y, z])
     arm(values)               -> the full arm: every parameter, a missing one the preset's
     prepare(arm)              -> {terms(q, qd, qdd), massEntries(q)}: the raw kernels for one
                                  arm checked once (for integrators; outputs as generated.py's)
   `arm` takes the CLI's parameter names and `gravity: [gx, gy, gz]`; a missing key takes the
   value of the DEFAULT_PRESET preset. */
(function (root) {
  "use strict";

  const TERMS = /* TERMS */;
  const BODIES = /* BODIES */;
  /* Parameter name -> [unit, kind]; kind: mass >= 0, length > 0, offset any finite number. */
  const PARAMETERS = /* PARAMETERS */;
  const DEFAULT_PRESET = /* DEFAULT PRESET NAME */;
  const PRESET = Object.freeze(/* DEFAULT PRESET */);

  /* FUNCTIONS */

  function finite(name, value) {
    if (typeof value !== "number" || !Number.isFinite(value)) {
      throw new TypeError(name + " must be a finite number, not " + String(value));
    }
    return value;
  }

  function arm(values) {
    const given = values || {};
    for (const name of Object.keys(given)) {
      if (name !== "gravity" && !(name in PARAMETERS)) {
        throw new TypeError("unknown parameter " + JSON.stringify(name) + "; known parameters: " +
                            Object.keys(PARAMETERS).join(", "));
      }
    }
    const out = {};
    for (const name of Object.keys(PARAMETERS)) {
      const value = finite(name, name in given ? given[name] : PRESET[name]);
      const kind = PARAMETERS[name][1];
      if (kind === "mass" && value < 0) throw new RangeError(name + " is a mass and cannot be negative");
      if (kind === "length" && value <= 0) throw new RangeError(name + " is a length and must be positive");
      out[name] = value;
    }
    const gravity = "gravity" in given ? given.gravity : PRESET.gravity;
    if (!gravity || gravity.length !== 3) throw new TypeError("gravity must be three numbers");
    out.gravity = [0, 1, 2].map(function (i) { return finite("gravity", gravity[i]); });
    return out;
  }

  function kernelParameters(a) {
    return [a.m1, a.R, a.m2, a.l2, a.m3, a.l3, a.delta2, a.delta3, a.M2, a.M3,
            a.gravity[0], a.gravity[1], a.gravity[2]];
  }

  function state(name, v) {
    if (!v || v.length !== 3) throw new TypeError(name + " must be three numbers");
    return [finite(name, v[0]), finite(name, v[1]), finite(name, v[2])];
  }

  function trig(q) {
    const [q1, q2, q3] = state("q", q);
    return [Math.sin(q1), Math.cos(q1), Math.sin(q2), Math.cos(q2), Math.sin(q3), Math.cos(q3),
            Math.sin(q2 + q3), Math.cos(q2 + q3)];
  }

  function torques(armValues, q, qd, qdd) {
    const out = torque_terms(...trig(q), ...state("qd", qd), ...state("qdd", qdd),
                             ...kernelParameters(arm(armValues)));
    const joints = [];
    for (let i = 0; i < 3; i++) {
      const joint = {joint: i + 1};
      TERMS.forEach(function (term, k) { joint[term] = out[3 * k + i]; });
      joint.total = joint.inertial + joint.centrifugal + joint.coriolis + joint.gravity;
      joint.bodies = {};
      BODIES.forEach(function (body, k) { joint.bodies[body] = out[3 * (TERMS.length + k) + i]; });
      joints.push(joint);
    }
    return {joints: joints};
  }

  function massMatrix(armValues, q) {
    const [i11, i12, i13, i22, i23, i33] = mass_matrix_entries(
      ...trig(q), ...kernelParameters(arm(armValues)));
    return [[i11, i12, i13], [i12, i22, i23], [i13, i23, i33]];
  }

  function energy(armValues, q, qd) {
    const a = arm(armValues);
    const [kinetic, potential] = energies(...trig(q), ...state("qd", qd), ...kernelParameters(a), a.H);
    return {kinetic: kinetic, potential: potential};
  }

  function positions(armValues, q) {
    const a = arm(armValues);
    const p = joint_positions(...trig(q), a.l2, a.l3, a.delta2, a.delta3);
    const out = {};
    POINTS.forEach(function (name, k) { out[name] = p.slice(3 * k, 3 * k + 3); });
    return out;
  }

  function prepare(armValues) {
    const p = kernelParameters(arm(armValues));
    return {
      terms: function (q, qd, qdd) {
        return torque_terms(...trig(q), qd[0], qd[1], qd[2], qdd[0], qdd[1], qdd[2], ...p);
      },
      massEntries: function (q) { return mass_matrix_entries(...trig(q), ...p); },
    };
  }

  root.chain3dof = Object.assign(root.chain3dof || {}, {
    TERMS: TERMS, BODIES: BODIES, PARAMETERS: PARAMETERS, DEFAULT_PRESET: DEFAULT_PRESET,
    PRESET: PRESET, OPERATIONS: OPERATIONS, arm: arm, torques: torques, massMatrix: massMatrix,
    energy: energy, positions: positions, prepare: prepare,
  });
})(typeof window !== "undefined" ? window : globalThis);
