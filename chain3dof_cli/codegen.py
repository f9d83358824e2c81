"""Step 5: turn the derivation into straight-line numeric code (``make generate``).

The derived torques of the device with offsets and loads, split the memo's way, become one
function of plain arithmetic with common subexpressions eliminated.  It takes the sines and
cosines of the joint angles as arguments, so the same code runs on Python floats (the
terminal query, no numpy) and on numpy arrays (batches).

For batches the same outputs are also written in the form the memo's T_i already has, a sum
of products of an arm coefficient and a state monomial: output = sum_k W_k(arm) F_k(state).
Only the few distinct monomials F_k are computed per state; the weights W_k are computed once
per arm, and the sums become one matrix product.

``python -m chain3dof_cli.codegen`` rewrites ``generated_kernel.py``; a test regenerates it in
memory and fails if the committed file is stale.
"""

import sys
from pathlib import Path

import sympy as sp

from . import kinematics as kin
from .derivation import derive
from .energy import BODY_NAMES

TARGET = Path(__file__).with_name("generated_kernel.py")

TERMS = ("inertial", "centrifugal", "coriolis", "gravity")
PARAMETER_ORDER = ("m1", "R", "m2", "l2", "m3", "l3", "delta2", "delta3", "M2", "M3",
                   "g1", "g2", "g3")
TRIG_ARGUMENTS = ("s1", "c1", "s2", "c2", "s3", "c3", "s23", "c23")

_TRIG = {
    sp.sin(kin.theta[1] + kin.theta[2]): sp.Symbol("s23"),
    sp.cos(kin.theta[1] + kin.theta[2]): sp.Symbol("c23"),
    **{sp.sin(q): sp.Symbol(f"s{i}") for i, q in enumerate(kin.theta, 1)},
    **{sp.cos(q): sp.Symbol(f"c{i}") for i, q in enumerate(kin.theta, 1)},
}
_RATES = {**{qd: sp.Symbol(f"qd{i}") for i, qd in enumerate(kin.theta_dot, 1)},
          **{qdd: sp.Symbol(f"qdd{i}") for i, qdd in enumerate(kin.theta_ddot, 1)}}


def _split(torque):
    """A motion torque as (inertial, centrifugal, coriolis) parts."""
    torque = sp.expand(torque)
    inertial = sum((torque.coeff(qdd) * qdd for qdd in kin.theta_ddot), sp.S.Zero)
    rates = sp.Poly(sp.expand(torque - inertial), *kin.theta_dot)
    centrifugal = coriolis = sp.S.Zero
    for monomial, coeff in zip(rates.monoms(), rates.coeffs()):
        term = coeff * sp.Mul(*(qd ** n for qd, n in zip(kin.theta_dot, monomial)))
        if max(monomial) == 2:
            centrifugal += term
        else:
            coriolis += term
    return inertial, centrifugal, coriolis


def kernel_outputs():
    """The 27 expressions the kernel returns: for each term in TERMS the three joints, then for
    each body in BODY_NAMES its share at the three joints."""
    d = derive(offsets=True, loads=True)
    motion = [sum((b.motion[i] for b in d.bodies.values()), sp.S.Zero) for i in range(3)]
    gravity = [sum((b.gravity[i] for b in d.bodies.values()), sp.S.Zero) for i in range(3)]
    parts = [_split(m) for m in motion]
    terms = [[parts[i][k] for i in range(3)] for k in range(3)] + [gravity]
    bodies = [list(d.bodies[name].share) for name in BODY_NAMES]
    return [e for row in terms + bodies for e in row]


def mass_matrix_outputs():
    """The six distinct entries I_11, I_12, I_13, I_22, I_23, I_33 of the mass matrix."""
    c = derive(offsets=True, loads=True).coefficients
    return [c.inertia[i][j] for i in range(3) for j in range(i, 3)]


def _numeric(expr):
    return sp.expand(expr).subs(_TRIG).subs(_RATES)


def _function(name, arguments, outputs, doc):
    replacements, reduced = sp.cse(outputs, order="none")
    lines = [f"def {name}({', '.join(arguments)}):", f'    """{doc}"""']
    lines += [f"    {symbol} = {sp.pycode(value)}" for symbol, value in replacements]
    lines.append("    return (")
    lines += [f"        {sp.pycode(e)}," for e in reduced]
    lines.append("    )")
    return "\n".join(lines), sum(sp.count_ops(v) for _, v in replacements) + sum(
        sp.count_ops(e) for e in reduced)


STATE_ARGUMENTS = TRIG_ARGUMENTS + tuple(f"qd{i}" for i in (1, 2, 3)) + tuple(
    f"qdd{i}" for i in (1, 2, 3))


def monomial_split(outputs):
    """(monomials, weights): the distinct products of state symbols F_k in ``outputs`` and
    the nonzero coefficients {(output i, monomial k): W_ik}, expressions in the arm's
    parameters, so that output_i = sum_k W_ik F_k exactly."""
    state = [sp.Symbol(name) for name in STATE_ARGUMENTS]
    polys = [sp.Poly(e, *state) for e in outputs]
    terms = [dict(p.terms()) if not p.is_zero else {} for p in polys]
    exponents = sorted(set().union(*terms), reverse=True)
    monomials = [sp.Mul(*(x ** n for x, n in zip(state, m))) for m in exponents]
    weights = {(i, k): row[m] for i, row in enumerate(terms)
               for k, m in enumerate(exponents) if m in row}
    return monomials, weights


def source():
    """The text of ``generated_kernel.py``."""
    outputs = [_numeric(e) for e in kernel_outputs()]
    torque_fn, torque_ops = _function(
        "torque_terms", list(STATE_ARGUMENTS) + list(PARAMETER_ORDER), outputs,
        "Torque terms by kind (TERMS x joints), then body shares (BODIES x joints).")
    mass_fn, mass_ops = _function(
        "mass_matrix_entries", list(TRIG_ARGUMENTS) + list(PARAMETER_ORDER),
        [_numeric(e) for e in mass_matrix_outputs()], "I_11, I_12, I_13, I_22, I_23, I_33.")
    monomials, weights = monomial_split(outputs)
    monomial_fn, monomial_ops = _function(
        "state_monomials", list(STATE_ARGUMENTS), monomials,
        "The state monomials F_k of torque_terms' outputs (MONOMIALS of them).")
    weight_fn, weight_ops = _function(
        "monomial_weights", list(PARAMETER_ORDER), list(weights.values()),
        "The nonzero W_ik: output i of torque_terms is sum_k W_ik F_k (WEIGHTS lists i, k).")
    header = [
        "# Generated by `make generate` from chain3dof_cli/derivation.py -- do not edit.",
        '"""Straight-line arithmetic for the torques of AI Memo 478\'s arm (offsets and loads',
        "included), generated from the symbolic derivation with common subexpressions",
        "eliminated.  Works on floats and on numpy arrays alike.",
        '"""',
        "",
        f"TERMS = {TERMS!r}",
        f"BODIES = {tuple(BODY_NAMES)!r}",
        f"PARAMETERS = {PARAMETER_ORDER!r}",
        f"OPERATIONS = {{'torque_terms': {torque_ops}, 'mass_matrix_entries': {mass_ops}, "
        f"'state_monomials': {monomial_ops}, 'monomial_weights': {weight_ops}}}",
        f"MONOMIALS = {len(monomials)}",
        f"WEIGHTS = {tuple(weights)!r}",
        "",
        "",
    ]
    return "\n".join(header) + "\n\n\n".join(
        [torque_fn, mass_fn, monomial_fn, weight_fn]) + "\n"


def main():
    TARGET.write_text(source())
    print(f"wrote {TARGET}", file=sys.stderr)


if __name__ == "__main__":
    main()
