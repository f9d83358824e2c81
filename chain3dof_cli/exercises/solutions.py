r"""Worked solutions: the bank's prose steps, with every equation computed by the package.

An exercise's ``solution`` (Markdown, written from the memo's method) names the quantities
it shows as placeholders, never typing them: ``{{ NAME }}``, optionally ``{{ NAME@BODY }}``
(another body than the answer's) and ``{{ NAME#J }}`` (another joint), each filled with the
LaTeX (memo notation: s_i, c_ij, dotted thetas) of that quantity of the derivation
(:mod:`chain3dof_cli.symbolic.derivation`) on the exercise's device, at render time:

* ``answer``: the expected answer itself (with the exercise's modifiers);
* a body's steps: ``position``, ``velocity``, ``com`` (centre of mass), ``v2`` (squared
  speed), ``K``, ``P``, ``dK_dtheta``, ``dK_dthetadot``, ``ddt`` (d/dt of dK/dthetadot),
  ``tau`` (its torque at the joint, T_ij), ``gravity`` (its gravity torque), ``share`` (its
  whole share), ``a``, ``b``, ``c`` (v^2 = a + b s + c s^2);
* coefficients, of the body named with ``@`` or else of the whole device: ``I12``,
  ``C211``, ``D112`` (the whole coefficient of thetadot_1 thetadot_2 in T_1), ``G1``.

Gravity follows the exercise's ``gravity = "simple"``; an exercise on a numeric arm (a
number, a vector, a dominant term) takes that arm's device (``offsets`` presets: the device
with offsets; a load in the arm or its variants: the loads) and its gravity, straight down the
column.  A placeholder that names one of the prompt's values and no quantity (``{{ m1 }}``, ``{{ q2 }}``,
:func:`~chain3dof_cli.exercises.bank.placeholders`) is left for the same filling as the
prompt's, :func:`~chain3dof_cli.exercises.bank.fill` here and ``fillIn`` on the page, so a
student with a seed reads their own numbers in the solution as in the prompt.  A placeholder
that names nothing is a :class:`~chain3dof_cli.exercises.bank.BankError`, and a test fails
if an exercise has no solution.

>>> fill_solution(exercise("link2-own-inertia"), "$I_{22} = {{ answer }}$")  # m2 l2^2 / 3
'$I_{22} = \\frac{m_{2} \\ell_{2}^{2}}{3}$'
"""

import re
from functools import lru_cache

from .bank import BankError, exercise, instance

PLACEHOLDER = re.compile(r"\{\{\s*(\w+)(?:@(\w+))?(?:#(\d))?\s*\}\}")
STEPS = {"position": "position", "velocity": "velocity", "com": "center_of_mass",
         "v2": "speed_squared", "K": "kinetic_energy", "P": "potential_energy",
         "dK_dtheta": "dK_dtheta", "dK_dthetadot": "dK_dthetadot",
         "ddt": "ddt_dK_dthetadot", "tau": "motion", "gravity": "gravity", "share": "share"}
COEFFICIENTS = {"I": "inertia", "C": "C", "D": "velocity", "G": "gravity"}
_COEFFICIENT = re.compile(r"([ICDG])(\d+)$")
#: Torques and their parts are shown gathered by accelerations and rate products.
_GATHERED = {"tau", "ddt", "gravity", "share", "answer"}


def quantity(ex, name, body=None, joint=None):
    """The sympy expression (or tuple, for vectors) a placeholder names, on the exercise's
    device; None when it names nothing.

    Link 2's squared speed, for chapter 5's kinetic-energy exercise:

    >>> quantity(exercise("counterbalanced-link2-kinetic-energy"), "v2")
    s**2*thetadot1**2*sin(theta2)**2 + s**2*thetadot2**2
    >>> quantity(exercise("counterbalanced-link2-kinetic-energy"), "K2") is None
    True
    """
    from .sources import SourceError, derivation_quantity, modified

    if name == "answer":
        return instance(ex.id).expected
    base = {**_arm_device(ex),
            **{k: v for k, v in ex.answer.items() if k in ("device", "loads", "body", "joint")}}
    if joint:
        base["joint"] = int(joint)
    spec = _spec(name, base, body)
    if spec is None:
        return None
    try:
        expr = derivation_quantity(spec)
    except (SourceError, KeyError, IndexError, TypeError, ValueError):
        return None
    return modified(expr, {"gravity": ex.answer.get("gravity", "simple" if ex.arm else None)})


def _arm_device(ex):
    """The device and loads of a numeric exercise's arm (its preset, its load masses), for a
    placeholder of an answer that names none (a torque query).

    >>> _arm_device(exercise("torques-vector")), _arm_device(exercise("link2-own-inertia"))
    ({'device': 'offsets', 'loads': True}, {})
    """
    if not ex.arm:
        return {}
    loads = {"M2", "M3"} & {*ex.arm, *ex.variants} or "loaded" in ex.arm.get("preset", "")
    return {"device": "offsets" if ex.arm.get("preset", "").startswith("offsets")
            else "no-offsets", "loads": bool(loads)}


def _spec(name, base, body):
    """The answer table of a placeholder: a body step (of ``body``, else the answer's body),
    or a coefficient (of ``body``, else of the whole device)."""
    if name in STEPS or name in ("a", "b", "c"):
        spec = {**base, "body": body or base.get("body")}
        return {**spec, "step": "quadratic", "term": name} if name in ("a", "b", "c") \
            else {**spec, "step": STEPS[name]}
    match = _COEFFICIENT.match(name)
    if match:
        spec = {k: v for k, v in base.items() if k in ("device", "loads")}
        if body:
            spec["body"] = body
        return {**spec, "coefficient": COEFFICIENTS[match.group(1)],
                "index": [int(i) for i in match.group(2)]}
    return None


def tex(expr, name):
    r"""LaTeX of a quantity: a vector as a column, a torque gathered as the memo prints it.

    >>> import sympy as sp
    >>> from chain3dof_cli.symbolic.kinematics import l2, theta
    >>> print(tex((l2 * sp.sin(theta[1]), 0, l2 * sp.cos(theta[1])), "position"))
    \begin{pmatrix} s_{2} \ell_{2} \\ 0 \\ c_{2} \ell_{2} \end{pmatrix}
    """
    from ..symbolic.notation import latex

    if isinstance(expr, tuple) or hasattr(expr, "shape"):
        parts = [latex(e) for e in expr]
        return r"\begin{pmatrix} " + r" \\ ".join(parts) + r" \end{pmatrix}"
    return latex(expr, gather=name in _GATHERED and not isinstance(expr, str))


def fill_solution(ex, text):
    r"""``text`` with each placeholder replaced by the LaTeX of the quantity it names; a
    placeholder that names nothing is a :class:`~chain3dof_cli.exercises.bank.BankError`.

    Link 2's own inertia at joint 2, m2 l2^2 / 3, and a misspelt quantity:

    >>> print(fill_solution(exercise("link2-own-inertia"), "$I_{22} = {{ answer }}$"))
    $I_{22} = \frac{m_{2} \ell_{2}^{2}}{3}$
    >>> fill_solution(exercise("link2-own-inertia"), "{{ K9 }}")
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.bank.BankError: link2-own-inertia: the solution names {{ K9 }}, which is no quantity of the derivation
    """
    values = _value_names(ex)

    def one(match):
        name, body, joint = match.groups()
        if name in values and not (body or joint) and _spec(name, {}, None) is None:
            return match.group(0)  # the prompt's number: filled as the prompt is
        value = quantity(ex, name, body, joint)
        if value is None:
            raise BankError(f"{ex.id}: the solution names {match.group(0)}, which is no "
                            "quantity of the derivation")
        return tex(value, name)

    return PLACEHOLDER.sub(one, text)


def _value_names(ex):
    """The names of the numbers the exercise's prompt may show (its arm's parameters, the
    state's entries, its variants)."""
    from .bank import drawn

    return set(drawn(ex, None)[4])


@lru_cache(maxsize=128)
def solution_template(exercise_id):
    r"""An exercise's worked solution as Markdown with its equations computed and the
    prompt's values still placeholders (the page fills them with a student's numbers), or
    "" when the bank gives none.

    Chapter 4's column torque: the memo's tau_11, and the numbers left to fill:

    >>> text = solution_template("column-torque-number")
    >>> "\\tau_{11} = \\frac{\\ddot{\\theta}_{1} m_{1} R^{2}}{2}" in text, "{{ m1 }}" in text
    (True, True)
    """
    ex = exercise(exercise_id)
    return fill_solution(ex, ex.solution) if ex.solution else ""


def solution_markdown(exercise_id, seed=None):
    r"""An exercise's worked solution as Markdown, with its equations computed and the
    numbers of ``seed`` (None: the book's) where it quotes the prompt's; "" when the bank
    gives none.

    >>> text = solution_markdown("column-T11")
    >>> text.startswith("The first column's kinetic energy is $K_1 = "), "{{" in text
    (True, False)
    >>> "$m_1 = 10$ kg" in solution_markdown("column-torque-number")
    True
    """
    from .bank import drawn, fill

    ex = exercise(exercise_id)
    return fill(solution_template(exercise_id), drawn(ex, seed)[4], ex.id)
