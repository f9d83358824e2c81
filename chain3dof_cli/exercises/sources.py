"""Expected answers, computed by the library from an exercise's description — never typed in.

An exercise's ``answer`` table names a quantity of the derivation or a numeric query:

* ``step = "kinetic_energy"`` (with ``device``, ``loads``, ``body``, and ``joint`` or
  ``component`` where the step has several): a step of the memo's method for one body
  (:class:`chain3dof_cli.symbolic.derivation.BodyDerivation`), or ``step = "torque"`` for T_i of the
  whole device;
* ``coefficient = "inertia" | "C" | "velocity" | "gravity"`` with ``index = [i, j, k]``
  (1-based, as the memo counts): I_ij, C_ijk, the whole coefficient of thetadot_j thetadot_k,
  G_i ("Calculation of actuator torques"), of the device or of one ``body``;
* ``torques = "total" | "inertial" | "centrifugal" | "coriolis" | "gravity" | BODY`` with
  ``joint`` (or none: the three joints as a vector): :func:`chain3dof_cli.torques.state_torques`
  at the exercise's ``arm`` and ``state`` (degrees, as ``chain3dof torques`` takes them);
* ``dominant = "terms" | "bodies"`` with ``joint``: which term (or body) needs the largest
  torque at that joint, at that state;
* ``depends_on = NAME`` beside a symbolic quantity: "yes" or "no".

Modifiers: ``gravity = "simple"`` (g straight down the column, symbol ``g``),
``substitute = {NAME = "expression"}``, ``evaluate = true`` (the symbolic quantity at the
exercise's arm and state, a number).
"""

import math

from .parsing import AnswerError, read_expression, symbol
from ..errors import UserError

DEVICES = {"no-offsets": False, "offsets": True}
STEPS_PER_JOINT = ("dK_dtheta", "dK_dthetadot", "ddt_dK_dthetadot", "motion", "gravity",
                   "share")
STEPS_VECTOR = ("position", "velocity", "center_of_mass")
STEPS_SCALAR = ("speed_squared", "kinetic_energy", "potential_energy")
STATE_KEYS = ("q", "qd", "qdd")


class SourceError(UserError):
    """An exercise whose answer description the library cannot compute (a bank error).

    >>> exercise_arm({"preset": "offsets-loaded", "M3": -2.0})
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.sources.SourceError: M3 is a mass and cannot be negative (-2.0)
    """


def derivation_quantity(spec):
    """The sympy expression (or tuple of three, for vectors) an answer table names.

    Link 2's gravity torque at joint 2, for gravity in any direction (memo, "Gravity
    compensation in general case"):

    >>> derivation_quantity({"body": "link2", "step": "gravity", "joint": 2})
    -g1*l2*m2*cos(theta1)*cos(theta2)/2 - g2*l2*m2*sin(theta1)*cos(theta2)/2 + g3*l2*m2*sin(theta2)/2
    """
    from ..symbolic.derivation import body_assembled, derive

    device = spec.get("device", "no-offsets")
    if device not in DEVICES:
        raise SourceError(f"device must be one of {', '.join(DEVICES)}, not {device!r}")
    offsets, loads = DEVICES[device], bool(spec.get("loads", False))
    d = derive(offsets=offsets, loads=loads)
    if "coefficient" in spec:
        body = spec.get("body")
        c = body_assembled(offsets, loads, body) if body else d.assembled
        index = [int(i) - 1 for i in spec.get("index", ())]
        kind = spec["coefficient"]
        if kind == "inertia":
            return c.inertia[index[0]][index[1]]
        if kind == "C":
            return c.C(*index)
        if kind == "velocity":
            return c.rate_products[index[0]][tuple(sorted(index[1:]))]
        if kind == "gravity":
            return c.gravity[index[0]]
        raise SourceError(f"unknown coefficient {kind!r}")
    step = spec.get("step")
    if step == "torque":
        return d.torques[int(spec["joint"]) - 1]
    body = spec.get("body")
    if body not in d.bodies:
        raise SourceError(f"body must be one of {', '.join(d.bodies)}, not {body!r}")
    b = d.bodies[body]
    if step in STEPS_PER_JOINT:
        values = getattr(b, step) if step in ("motion", "gravity", "share") \
            else getattr(b.euler_lagrange, step)
        return values[int(spec["joint"]) - 1]
    if step in STEPS_VECTOR:
        vector = tuple(getattr(b, step))
        if "component" in spec:
            return vector[int(spec["component"]) - 1]
        return vector
    if step in STEPS_SCALAR:
        return getattr(b, step)
    if step == "quadratic":
        return b.quadratic["abc".index(spec["term"])]
    raise SourceError(f"unknown step {step!r}")


def modified(expr, spec):
    """Apply the answer table's modifiers (simple gravity, substitutions) to an expression.

    With gravity straight down the column (memo, "Gravitational torque components in simple
    case"):

    >>> general = derivation_quantity({"body": "link2", "step": "gravity", "joint": 2})
    >>> modified(general, {"gravity": "simple"})
    -g*l2*m2*sin(theta2)/2
    """
    import sympy as sp

    from ..symbolic.derivation import simple_gravity

    if isinstance(expr, tuple):
        return tuple(modified(e, spec) for e in expr)
    expr = sp.sympify(expr)
    if spec.get("gravity") == "simple":
        expr = simple_gravity(expr)
    for name, value in spec.get("substitute", {}).items():
        expr = expr.subs(symbol(name), expression(value))
    return sp.expand(expr)


def expression(text, symbols=None):
    """A bank-written expression, read by the same safe parser as a student's answer.

    >>> expression("m2*l2^2/3")            # a rod's inertia about its end, kg m^2
    l2**2*m2/3
    >>> expression("m2 l2")
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.sources.SourceError: bad expression 'm2 l2' in the bank: write * between factors (2*l2, not 2 l2)
    """
    from .parsing import ALIASES

    if isinstance(text, (int, float)):
        text = repr(text)
    try:
        return read_expression(str(text), symbols or set(ALIASES.values())).sympy
    except AnswerError as error:
        raise SourceError(f"bad expression {text!r} in the bank: {error}") from None


def radians_state(state):
    """(q, qd, qdd) in radians from a state table in degrees (the CLI's units).

    >>> q, qd, qdd = radians_state({"q": [0, 90, 60], "qd": [60, 20, -10]})
    >>> [round(x, 4) for x in q], [round(x, 4) for x in qd], qdd
    ([0.0, 1.5708, 1.0472], [1.0472, 0.3491, -0.1745], (0.0, 0.0, 0.0))
    """
    from ..torques import in_radians

    out = []
    for key in STATE_KEYS:
        values = state.get(key, (0.0, 0.0, 0.0))
        if len(values) != 3:
            raise SourceError(f"state {key} needs three values")
        out.append(in_radians(tuple(float(v) for v in values)))
    return tuple(out)


def exercise_arm(spec):
    """An :class:`~chain3dof_cli.parameters.Arm` from an exercise's arm table.

    >>> exercise_arm({"preset": "offsets-loaded", "M3": 3.0})
    Arm(m1=10.0, R=0.1, H=0.5, m2=2.0, l2=0.5, m3=1.5, l3=0.5, delta2=0.12, delta3=0.06, M2=1.0, M3=3.0, gravity=(0.0, 0.0, -9.81))
    """
    from ..parameters import ArmError, preset

    spec = dict(spec)
    try:
        arm = preset(spec.pop("preset", "no-offsets"))
        if "gravity" in spec:
            spec["gravity"] = tuple(float(g) for g in spec["gravity"])
        return arm.with_values(spec)
    except ArmError as error:
        raise SourceError(str(error)) from None


def numeric_values(arm, state):
    """Canonical name -> float for every symbol, at an arm and a state (radians).

    >>> values = numeric_values(exercise_arm({"preset": "offsets-loaded"}), {"q": [0, 90, 0]})
    >>> {name: values[name] for name in ("m2", "l2", "g", "theta2")}
    {'m2': 2.0, 'l2': 0.5, 'g': 9.81, 'theta2': 1.5707963267948966}
    """
    from ..parameters import symbol_values

    values = symbol_values(arm)
    q, qd, qdd = radians_state(state)
    for i in range(3):
        values[f"theta{i + 1}"] = q[i]
        values[f"thetadot{i + 1}"] = qd[i]
        values[f"thetaddot{i + 1}"] = qdd[i]
    return values


def evaluate(expr, values):
    """A float: the expression at the canonical-name values.

    Link 2's gravity torque (N m) on the memo's first device, held straight out:

    >>> values = numeric_values(exercise_arm({"preset": "offsets-loaded"}), {"q": [0, 90, 0]})
    >>> evaluate(expression("-m2*g*l2*s2/2"), values)
    -4.905
    """
    if isinstance(expr, tuple):
        return tuple(evaluate(e, values) for e in expr)
    substitutions = {symbol(name): value for name, value in values.items()}
    return float(expr.subs(substitutions).evalf())


def torques_query(spec, arm, state):
    """A number (or three) from ``state_torques``: a term, a body's share, or the total.

    The memo's first device with its load, at the book's state of ``torques-vector`` (N m):

    >>> arm = exercise_arm({"preset": "offsets-loaded"})
    >>> state = {"q": [0, 60, 30], "qd": [30, 20, -10], "qdd": [45, -30, 20]}
    >>> [round(t, 3) for t in torques_query({"torques": "total"}, arm, state)]
    [2.685, -38.358, -13.868]
    >>> round(torques_query({"torques": "gravity", "joint": 2}, arm, state), 3)
    -36.852
    """
    from ..torques import BODIES, TERMS, state_torques

    which = spec["torques"]
    result = state_torques(arm, *radians_state(state))
    if which == "total":
        values = result.total
    elif which in TERMS:
        values = result.terms[which]
    elif which in BODIES:
        values = result.bodies[which]
    else:
        raise SourceError(f"torques must be total, a term ({', '.join(TERMS)}) or a body")
    if "joint" in spec:
        return values[int(spec["joint"]) - 1]
    return tuple(values)


def dominant(spec, arm, state):
    """The key of the term (or body) with the largest |torque| at one joint.

    At joint 2 of the memo's first device, slowly moving, gravity dominates, and of the
    bodies the load at the tip:

    >>> arm = exercise_arm({"preset": "offsets-loaded"})
    >>> state = {"q": [0, 60, 30], "qd": [30, 20, -10], "qdd": [45, -30, 20]}
    >>> dominant({"dominant": "terms", "joint": 2}, arm, state), dominant({"dominant": "bodies", "joint": 2}, arm, state)
    ('gravity', 'load3')
    """
    from ..torques import state_torques

    result = state_torques(arm, *radians_state(state))
    table = {"terms": result.terms, "bodies": result.bodies}.get(spec["dominant"])
    if table is None:
        raise SourceError("dominant must be 'terms' or 'bodies'")
    joint = int(spec["joint"]) - 1
    return max(table, key=lambda name: abs(table[name][joint]))


def compute(spec, arm_spec, state):
    """The expected answer an answer table describes: a sympy expression, a tuple of them,
    a float, a tuple of floats, or an option key.

    >>> compute({"body": "link2", "step": "gravity", "joint": 2, "gravity": "simple"}, {}, {})
    -g*l2*m2*sin(theta2)/2
    >>> state = {"q": [0, 60, 30], "qd": [30, 20, -10], "qdd": [45, -30, 20]}
    >>> [round(t, 3) for t in compute({"torques": "total"}, {"preset": "offsets-loaded"}, state)]
    [2.685, -38.358, -13.868]
    """
    if "torques" in spec:
        value = torques_query(spec, exercise_arm(arm_spec), state)
        return _numeric_modifiers(value, spec)
    if "dominant" in spec:
        return dominant(spec, exercise_arm(arm_spec), state)
    expr = modified(derivation_quantity(spec), spec)
    if "depends_on" in spec:
        exprs = expr if isinstance(expr, tuple) else (expr,)
        target = symbol(spec["depends_on"])
        return "yes" if any(e.has(target) for e in exprs) else "no"
    if spec.get("evaluate"):
        value = evaluate(expr, numeric_values(exercise_arm(arm_spec), state))
        return _numeric_modifiers(value, spec)
    return expr


def _numeric_modifiers(value, spec):
    factor = float(spec.get("scale", 1.0))
    if isinstance(value, tuple):
        return tuple(v * factor for v in value)
    return value * factor
