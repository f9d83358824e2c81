"""Known wrong answers, described as what a student did to the right one.

Each ``[[exercise.mistake]]`` of the bank carries its ``feedback`` and one description:

* ``scale = {match = "m2*l2**2", factor = "1/4"}``: the terms of the expanded answer that
  contain ``match`` multiplied by ``factor`` (a rod's inertia about its centre, m l^2/12,
  instead of about its end, m l^2/3; a missing factor 2 on a Coriolis term ...);
* ``substitute = {g = "-g"}``: names replaced by expressions (a sign error on gravity);
* ``negate = true``: the whole answer's sign flipped (the memo's printed -dP/dtheta);
* ``answer = {...}``: the same quantity with some of the answer table changed — computed by
  the library again (the device without offsets, the body's T_ij instead of the total ...);
* ``arm = {...}`` / ``state = {...}``: a numeric answer at a changed arm or state;
* ``factor = 0.5``: a numeric answer multiplied by a number;
* ``expression = "..."``: a wrong expression written out, read by the safe parser.

The student's answer is matched against the *values* these produce; the text is never
compared.
"""

from .sources import SourceError, compute, expression, symbol


def wrong_answer(mistake, exercise_answer, arm_spec, state):
    """The wrong answer a mistake table describes, in the form of the right one.

    Link 2's gravity torque (chapter 7), -m2 g l2 s2 / 2, and three ways to get it wrong:
    the memo's printed sign, the weight at the rod's end, theta2 taken from the horizontal:

    >>> gravity = {"device": "no-offsets", "body": "link2", "step": "gravity", "joint": 2,
    ...            "gravity": "simple"}
    >>> wrong_answer({"negate": True}, gravity, {}, {})
    g*l2*m2*sin(theta2)/2
    >>> wrong_answer({"scale": {"match": "l2", "factor": "2"}}, gravity, {}, {})
    -g*l2*m2*sin(theta2)
    >>> wrong_answer({"substitute": {"theta2": "pi/2 - theta2"}}, gravity, {}, {})
    -g*l2*m2*cos(theta2)/2

    The column's torque (chapter 4: 10 kg, R = 0.1 m, 180 deg/s^2; right: 0.1571 N m) with a
    thin shell's inertia, and on a 20 kg column, both 0.3142 N m:

    >>> column, arm = {"torques": "column", "joint": 1}, {"preset": "no-offsets"}
    >>> state = {"q": [0, 0, 0], "qdd": [180, 0, 0]}
    >>> round(wrong_answer({"factor": 2.0}, column, arm, state), 4)
    0.3142
    >>> round(wrong_answer({"arm": {"m1": 20.0}}, column, arm, state), 4)
    0.3142
    """
    if "answer" in mistake or "arm" in mistake or "state" in mistake:
        spec = {**exercise_answer, **mistake.get("answer", {})}
        arm = {**arm_spec, **mistake.get("arm", {})}
        st = {**state, **mistake.get("state", {})}
        return compute(spec, arm, st)
    import sympy as sp

    right = compute(exercise_answer, arm_spec, state)
    if "expression" in mistake:
        return expression(mistake["expression"])
    if "factor" in mistake:
        return _map(right, lambda v: v * float(mistake["factor"]))
    if mistake.get("negate"):
        return _map(right, lambda v: -v)
    if "substitute" in mistake:
        subs = {symbol(k): expression(v) for k, v in mistake["substitute"].items()}
        return _map(right, lambda e: sp.expand(e.subs(subs, simultaneous=True)))
    if "scale" in mistake:
        match = expression(mistake["scale"]["match"])
        factor = expression(mistake["scale"].get("factor", 0))
        return _map(right, lambda e: scale_terms(e, match, factor))
    raise SourceError(f"a mistake needs a description: {sorted(mistake)}")


def _map(value, fn):
    return tuple(fn(v) for v in value) if isinstance(value, tuple) else fn(value)


def scale_terms(expr, match, factor):
    """``expr`` with each term that contains the factors of ``match`` multiplied by ``factor``.

    >>> import sympy as sp
    >>> from chain3dof_cli.symbolic.kinematics import m2, l2, theta_dot
    >>> scale_terms(m2*l2**2*theta_dot[1]**2/6 + m2*theta_dot[0], m2*l2**2, sp.Rational(1, 4))
    l2**2*m2*thetadot2**2/24 + m2*thetadot1
    """
    import sympy as sp

    wanted = sp.Mul.make_args(match)
    powers = {}
    for f in wanted:
        base, exp = f.as_base_exp()
        powers[base] = powers.get(base, 0) + exp

    def contains(term):
        have = {}
        for f in sp.Mul.make_args(term):
            base, exp = f.as_base_exp()
            have[base] = have.get(base, 0) + exp
        return all(base in have and have[base] >= exp for base, exp in powers.items()
                   if not base.is_number)

    terms = sp.Add.make_args(sp.expand(expr))
    changed = [t * factor if contains(t) else t for t in terms]
    if changed == list(terms):
        raise SourceError(f"no term of the answer contains {match}")
    return sp.expand(sp.Add(*changed))
