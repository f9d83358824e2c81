"""The one checker every front end calls: notebook, static site (through its sample data),
terminal and grading.

An expression is decided *exactly* (:mod:`.exact`: rational arithmetic at random rational
points, bounded by counting, with no time limit): correct, wrong, or undecided when exact
arithmetic cannot follow it (then the student is asked to simplify; it never counts as
correct).  A number is accepted within its tolerance, a vector component by component, a
choice by its key.  A wrong answer is matched by its values at fixed sample points (floats, the
same points the static page holds) against the known mistakes of the exercise, and failing
that, diagnosed (wrong sign, a constant factor, a missing variable).  Every text comes from
:mod:`.messages`.
"""

import hashlib
import math
import random
from dataclasses import dataclass, field

from . import exact
from .answers import written_instance
from .bank import exercise, instance
from .messages import MESSAGES, components, say
from .parsing import AnswerError, read_expression, symbol
from .quantities import read_number, read_vector, split_unit, vector_parts

POINTS = 8
#: Relative agreement that counts as "equal" at a sample point (floats, not the tolerance of
#: a numeric answer).
POINT_AGREEMENT = 1e-7

#: Where each kind of symbol is sampled: angles all round, rates and parameters of a
#: laboratory arm's size (never zero, so a missing factor always shows).
_RANGES = {
    "theta": (-math.pi, math.pi), "thetadot": (-2.0, 2.0), "thetaddot": (-3.0, 3.0),
    "m": (0.5, 3.0), "M": (0.2, 2.0), "l": (0.2, 1.0), "R": (0.05, 0.3), "H": (0.3, 1.0),
    "delta": (0.05, 0.3), "g": (5.0, 15.0),
}


@dataclass(frozen=True)
class Result:
    """The verdict on one answer: ``status`` is correct, wrong, invalid (unreadable) or
    undecided (the exact check could not follow it: never counted correct).

    Student ``ada``'s torques on the memo's first device with its load (N m), computed
    without the offsets: the verdict names the mistake.

    >>> r = evaluate_answer("torques-vector", "[2.63, -41.73, -13.96]", seed="ada")
    >>> r, r.correct
    (<Result torques-vector: wrong>, False)
    >>> print(r.message)
    ✗ The offsets are missing: this arm has $\\delta_2 = 0.12$ m and $\\delta_3 = 0.06$ m.
    """

    exercise_id: str
    answer: str
    status: str
    feedback: tuple = ()
    seed: object = None
    hints: tuple = field(default=(), repr=False)

    @property
    def correct(self):
        return self.status == "correct"

    @property
    def message(self):
        """One line: the verdict and the most specific feedback."""
        if self.correct:
            return MESSAGES["correct"]
        mark = MESSAGES[self.status]
        return f"{mark} {self.feedback[0]}" if self.feedback else mark

    def __repr__(self):
        return f"<Result {self.exercise_id}: {self.status}>"

    def __str__(self):
        # a correct answer's feedback is a note (what was read)
        lines = [self.message, *(self.feedback if self.correct else self.feedback[1:])]
        lines += [say("hint", hint=h) for h in self.hints]
        return "\n".join(lines)


def symbol_kind(name):
    """The range a symbol is sampled in (a key of ``_RANGES``), by its name's prefix.

    >>> [symbol_kind(n) for n in ("thetadot2", "theta3", "delta2", "M3", "l3", "g3")]
    ['thetadot', 'theta', 'delta', 'M', 'l', 'g']
    """
    for prefix in ("thetaddot", "thetadot", "theta", "delta"):
        if name.startswith(prefix):
            return prefix
    return name[0] if name[0] in "mMlRHg" else "m"


def sample_points(inst, names, count=POINTS):
    """``count`` points (canonical name -> float), fixed by the exercise id: the same points
    in the terminal, the notebook and the static page.

    >>> from chain3dof_cli.exercises.bank import instance
    >>> point = sample_points(instance("link2-gravity-torque"), {"m2", "l2", "g", "theta2"})[0]
    >>> {name: round(value, 4) for name, value in point.items()}    # kg, m, m/s^2, rad
    {'g': 12.1108, 'l2': 0.5758, 'm2': 1.535, 'theta2': 0.3217}
    """
    digest = hashlib.sha256(f"{inst.exercise.id}\x00points".encode()).digest()
    rng = random.Random(digest)
    low_high = {n: _RANGES[symbol_kind(n)] if n not in ("g1", "g2", "g3") else (-10, 10)
                for n in sorted(names)}
    return [{n: rng.uniform(*low_high[n]) for n in sorted(names)} for _ in range(count)]


def expression_names(expr):
    """Canonical names of the free symbols of a library expression (sympy or
    :class:`.exact.Written`).

    The gravity torque of link 2 at joint 2 (memo, "Gravitational torque components in simple
    case"):

    >>> from chain3dof_cli.exercises.bank import instance
    >>> expected = instance("link2-gravity-torque").expected
    >>> expected, sorted(expression_names(expected))
    (-g*l2*m2*sin(theta2)/2, ['g', 'l2', 'm2', 'theta2'])
    """
    if isinstance(expr, exact.Written):
        return expr.names
    return {s.name for s in expr.free_symbols}


def values_at(expr, points):
    """A library expression's float values at the points (canonical names).

    Link 2's gravity torque, -m2 g l2 s2 / 2, for 2 kg, 0.5 m, 9.81 m/s^2, straight out (N m):

    >>> from chain3dof_cli.exercises.bank import instance
    >>> expected = instance("link2-gravity-torque").expected
    >>> values_at(expected, [{"m2": 2.0, "l2": 0.5, "g": 9.81, "theta2": math.pi / 2}])
    [-4.905]
    """
    if isinstance(expr, exact.Written):
        return expr.values(points)
    import sympy as sp

    names = sorted(expression_names(expr))
    fn = sp.lambdify([symbol(n) for n in names], expr, modules="math")
    return [float(fn(*(p[n] for n in names))) for p in points]


def agree(mine, theirs):
    """Whether two lists of values agree at every sample point, to ``POINT_AGREEMENT`` of
    the largest expected value.

    >>> agree([1.0, -4.905], [1.0, -4.905 + 1e-12]), agree([1.0, -4.905], [1.0, -9.81])
    (True, False)
    """
    scale = max((abs(v) for v in theirs), default=0.0)
    return all(a == a and abs(a - b) <= POINT_AGREEMENT * scale + 1e-12
               for a, b in zip(mine, theirs))


def _mistake_feedback(inst, matches):
    for feedback, wrong in inst.mistakes:
        if matches(wrong):
            return feedback
    return None


def _diagnosis(verdict, my_names, expected_names):
    """A specific hint for an unknown wrong expression: names missing or extra, else the
    exact constant factor it is off by (from :func:`.exact.decide`)."""
    missing = sorted(expected_names - my_names)
    extra = sorted(my_names - expected_names)
    if missing:
        return say("missing", names=", ".join(missing))
    if extra:
        return say("extra", names=", ".join(extra))
    return ratio_message(verdict.ratio)


def ratio_message(ratio):
    """The feedback for an answer ``ratio`` times the right one (None: not a constant).

    >>> from fractions import Fraction
    >>> ratio_message(Fraction(1, 2))
    'your answer is 1/2 times the right one: check the constant factor'
    >>> ratio_message(Fraction(-1)), ratio_message(None)
    ('the sign is wrong', 'your answer is not equal to the expected one')
    """
    if ratio is None:
        return say("not_equal")
    if ratio == -1:
        return say("sign")
    if ratio.denominator <= 48 and abs(ratio.numerator) <= 48 * 48:
        return say("ratio", ratio=ratio)
    return say("multiple")


def exact_verdicts(inst, trees, expected, text):
    """The exact verdict (:func:`.exact.decide`) on each component, at points drawn from the
    exercise, the seed and the answer itself (a crafted answer cannot aim at them).

    Link 2's gravity torque without its one half is twice the right one:

    >>> from chain3dof_cli.exercises.bank import instance
    >>> from chain3dof_cli.exercises.parsing import read_expression
    >>> inst = instance("link2-gravity-torque")
    >>> mine = read_expression("-m2*g*l2*s2", inst.exercise.symbols)
    >>> exact_verdicts(inst, [mine.tree], [inst.expected], "-m2*g*l2*s2")
    [Verdict(status='wrong', reason='', ratio=Fraction(2, 1))]
    """
    key = f"{inst.exercise.id}\x00{inst.seed}\x00{text.strip()}"
    return [exact.decide(tree, exact.expected_tree(e), f"{key}\x00{i}")
            for i, (tree, e) in enumerate(zip(trees, expected))]


def settled(verdict, mine, theirs):
    """A component's status: the exact verdict, except that an undecided answer whose values
    already disagree at the sample points is wrong.

    >>> from chain3dof_cli.exercises.exact import Verdict
    >>> settled(Verdict("undecided", "too deep"), [-4.905], [-9.81])
    'wrong'
    >>> settled(Verdict("undecided", "too deep"), [-4.905], [-4.905])
    'undecided'
    """
    if verdict.status == "undecided" and not agree(mine, theirs):
        return "wrong"
    return verdict.status


def _has_decimals(tree):
    import ast

    return any(isinstance(n, ast.Constant) and isinstance(n.value, float)
               for n in ast.walk(tree))


def _check_expression(inst, text):
    ex = inst.exercise
    expected = inst.expected
    mine = read_expression(text, ex.symbols)
    names = set(ex.symbols) | expression_names(expected)
    points = sample_points(inst, names)
    theirs = values_at(expected, points)
    values = [mine.value(p) for p in points]
    (verdict,) = exact_verdicts(inst, [mine.tree], [expected], text)
    status = settled(verdict, values, theirs)
    if status == "correct":
        return "correct", ()
    if status == "undecided":
        return "undecided", (f"({verdict.reason})",)
    if agree(values, theirs):
        return "wrong", (say("decimals" if _has_decimals(mine.tree) else "near"),)
    found = _mistake_feedback(inst, lambda wrong: agree(values, values_at(wrong, points)))
    if found:
        return "wrong", (found,)
    return "wrong", (_diagnosis(verdict, set(mine.names), expression_names(expected)),)


def within(value, target, ex):
    """Whether ``value`` is within the exercise's tolerance of ``target``: its absolute one
    or its relative one times ``target``, whichever is larger.

    ``torques-vector`` allows 0.5 % of the torque at joint 2 (-33.687 N m for ``ada``):

    >>> from chain3dof_cli.exercises.bank import exercise
    >>> ex = exercise("torques-vector")
    >>> within(-33.6, -33.687, ex), within(-33.0, -33.687, ex)
    (True, False)
    """
    return abs(value - target) <= max(ex.absolute, ex.relative * abs(target))


def _number_diagnosis(value, target, ex):
    if within(-value, target, ex):
        return say("sign")
    for ratio, key in ((math.pi / 180, "degrees"), (180 / math.pi, "degrees"),
                       (2.0, "factor2"), (0.5, "factor2")):
        if within(value, target * ratio, ex):
            return say(key)
    return say("tolerance")


def echo(text, values, unit):
    """What was read, when it is not what was typed: "read 0.25 m from 250 mm" (a unit
    converted or arithmetic done); else None.

    >>> echo("250 mm", [0.25], "m")
    'read 0.25 m from 250 mm'
    >>> echo("0.25", [0.25], "m") is None
    True
    """
    import re

    body, factor = split_unit(text, unit)
    if factor == 1 and re.fullmatch(r"[\s\[\](),]*([+-]?[\d.]+(e[+-]?\d+)?[\s\[\](),]*)*",
                                    body, re.IGNORECASE):
        return None
    shown = ", ".join(f"{v:.6g}" for v in values)
    shown = f"[{shown}]" if len(values) > 1 else shown
    return say("read", value=shown, unit=unit, typed=text.strip()).replace("  ", " ")


def _with_echo(status, feedback, text, values, unit):
    note = echo(text, values, unit)
    return status, tuple(feedback) + ((note,) if note else ())


def _check_number(inst, text):
    ex = inst.exercise
    value = read_number(text, ex.unit)
    if within(value, inst.expected, ex):
        return _with_echo("correct", (), text, [value], ex.unit)
    found = _mistake_feedback(inst, lambda wrong: within(value, wrong, ex))
    return _with_echo("wrong", (found or _number_diagnosis(value, inst.expected, ex),),
                      text, [value], ex.unit)


def _check_vector(inst, text):
    ex = inst.exercise
    expected = inst.expected
    if expected and not isinstance(expected[0], float):
        return _check_expression_vector(inst, text)
    values = read_vector(text, ex.unit, len(expected))
    wrong = [i + 1 for i, (v, t) in enumerate(zip(values, expected)) if not within(v, t, ex)]
    if not wrong:
        return _with_echo("correct", (), text, values, ex.unit)
    found = _mistake_feedback(
        inst, lambda w: all(within(v, t, ex) for v, t in zip(values, w)))
    return _with_echo("wrong", (found or components("components_tolerance", wrong),),
                      text, values, ex.unit)


def _check_expression_vector(inst, text):
    import ast

    ex = inst.exercise
    body, _factor = split_unit(text, "")
    parts = vector_parts(body, len(inst.expected))
    parts = [read_expression(ast.unparse(p), ex.symbols) for p in parts]
    names = set(ex.symbols).union(*(expression_names(e) for e in inst.expected))
    points = sample_points(inst, names)
    mine = [[c.value(p) for p in points] for c in parts]
    theirs = [values_at(e, points) for e in inst.expected]
    verdicts = exact_verdicts(inst, [c.tree for c in parts], inst.expected, text)
    statuses = [settled(v, m, t) for v, m, t in zip(verdicts, mine, theirs)]
    if all(s == "correct" for s in statuses):
        return "correct", ()
    bad = [i + 1 for i, s in enumerate(statuses) if s == "wrong"]
    if not bad:
        reason = next(v.reason for v in verdicts if v.status == "undecided")
        return "undecided", (f"({reason})",)
    found = _mistake_feedback(inst, lambda wrong: all(
        agree(m, values_at(w, points)) for m, w in zip(mine, wrong)))
    return "wrong", (found or components("components", bad),)


def choice_key(inst, text):
    """The option a student's text names: its key, its letter, or its text.

    ``dominant-term-fast`` (the column at 720 deg/s) asks which term dominates:

    >>> from chain3dof_cli.exercises.bank import instance
    >>> inst = instance("dominant-term-fast")
    >>> choice_key(inst, "b"), choice_key(inst, "Coriolis"), inst.expected
    ('centrifugal', 'coriolis', 'centrifugal')
    """
    typed = text.strip().strip("().").strip().lower()
    for index, (key, label) in enumerate(inst.options):
        if typed in (key.lower(), chr(ord("a") + index), label.strip().lower()):
            return key
    keys = ", ".join(key for key, _ in inst.options)
    raise AnswerError(f"answer with one of the options: {keys}")


def _check_choice(inst, text):
    key = choice_key(inst, text)
    if key == inst.expected:
        return "correct", ()
    found = _mistake_feedback(inst, lambda wrong: wrong == key)
    return "wrong", (found or say("not_that_one"),)


_CHECKERS = {"expression": _check_expression, "number": _check_number,
             "vector": _check_vector, "choice": _check_choice}


def evaluate_answer(exercise_id, answer, seed=None):
    """The :class:`Result` for ``answer`` (text) to an exercise, without printing.
    Unknown exercises raise :class:`KeyError`; unreadable answers give status invalid.

    Student ``ada``'s torques on the memo's first device with its load are
    (2.698, -41.732, -13.958) N m; a sign error at joint 2 is wrong, with a hint, and two
    components are unreadable as a vector of three:

    >>> print(evaluate_answer("torques-vector", "[2.70, -41.73, -13.96] N m", "ada"))
    ✓ correct
    >>> print(evaluate_answer("torques-vector", "[2.70, 41.73, -13.96]", "ada"))   # doctest: +ELLIPSIS
    ✗ component 2 not within the tolerance
    hint: `chain3dof torques --preset offsets-loaded ...` prints them; check each term by hand.
    >>> evaluate_answer("torques-vector", "[2.70, -41.73]", "ada").message
    '⚠ could not read the answer: give 3 components, not 2'
    """
    text = "" if answer is None else str(answer)
    ex = exercise(exercise_id)
    if ex.kind == "expression":
        # Read first: a refused answer costs no derivation (and no sympy import).
        try:
            read_expression(text, ex.symbols)
        except AnswerError as error:
            return Result(ex.id, text, "invalid", (str(error),), seed)
    seed = None if seed is None else str(seed)
    # An expression's expected answers were written by `make generate`: no derivation, no sympy.
    inst = written_instance(ex, seed) or instance(exercise_id, seed)
    try:
        status, feedback = _CHECKERS[ex.kind](inst, text)
    except AnswerError as error:
        return Result(ex.id, text, "invalid", (str(error),), inst.seed)
    known = any(feedback[:1] == (fb,) for fb, _wrong in inst.mistakes)
    hints = ex.hints if status == "wrong" and not known else ()
    return Result(ex.id, text, status, tuple(feedback), inst.seed, tuple(hints))


#: The mime type of a notebook check's record: what was checked, which ``grade`` re-checks.
RECORD = "application/vnd.chain3dof.check+json"


def as_answer_text(answer):
    """A value a notebook computed, as the text the checker reads (and ``grade`` re-reads):
    text as it is, a number by ``repr``, a sympy expression as sympy prints it, a list, tuple
    or array as ``[a, b, c]``.

    >>> as_answer_text((0.5, 2, "l2/2"))
    '[0.5, 2, l2/2]'
    """
    if isinstance(answer, str):
        return answer
    if hasattr(answer, "tolist"):          # a numpy array or scalar
        answer = answer.tolist()
    if isinstance(answer, (list, tuple)):
        return "[" + ", ".join(as_answer_text(a) for a in answer) + "]"
    if isinstance(answer, float):
        return repr(answer)
    return "" if answer is None else str(answer)


def _notebook_name(frame, name):
    """The caller's top-level ``seed = ...`` or ``student = ...``, read as ``grade`` reads it."""
    value = frame.f_locals.get(name, frame.f_globals.get(name)) if frame is not None else None
    return str(value) if isinstance(value, (str, int)) and not isinstance(value, bool) \
        else None


def check(exercise_id, answer, seed=None):
    """Check an answer in a notebook: shows ✓ or the feedback and returns the
    :class:`Result`.  Without ``seed=``, the notebook's own ``seed = "..."`` is used, as
    ``chain3dof grade`` uses it; the answer is checked as text (a computed value is
    written out first), and in a notebook the output records that text and the seed
    (``RECORD``), so ``grade`` re-checks exactly what the student saw checked.

    >>> r = check("counterbalanced-link2-kinetic-energy",
    ...           "7*m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/96")
    ✓ correct
    >>> r.correct
    True
    """
    import sys

    from .render import plain

    caller = sys._getframe(1)
    if seed is None:
        seed = _notebook_name(caller, "seed")
    text = as_answer_text(answer)
    result = evaluate_answer(exercise_id, text, seed)
    shown = plain(str(result))
    record = {"exercise": str(exercise_id), "answer": text, "seed": result.seed,
              "status": result.status, "student": _notebook_name(caller, "student")}
    if not _display(shown, record):
        print(shown)
    return result


def _display(shown, record):
    """Show the verdict with its record in a running IPython kernel; False elsewhere."""
    try:
        from IPython import get_ipython
        from IPython.display import display
    except ImportError:
        return False
    shell = get_ipython()
    if shell is None or not hasattr(shell, "kernel"):
        return False
    display({"text/plain": shown, RECORD: record}, raw=True)
    return True


def answer_text(value, kind, unit="", memo=False):
    """A value of an exercise's answer written as a student would type it (``memo``: with the
    memo's shorthands s2, c23, thetadot1): what the tests and the teacher's key submit.

    >>> answer_text((1.5, -2.0), "vector", "N m"), answer_text(-13.2, "number", "N m")
    ('[1.5, -2.0] N m', '-13.2 N m')
    """
    if kind == "choice":
        return str(value)
    if isinstance(value, tuple):
        return "[" + ", ".join(answer_text(v, "expression", memo=memo) for v in value) + "]" \
            + (f" {unit}" if unit and isinstance(value[0], float) else "")
    if isinstance(value, float):
        return f"{value!r}" + (f" {unit}" if unit else "")
    if memo:
        from ..symbolic.notation import text

        return text(value)
    import sympy as sp

    return sp.sstr(value)


def reference_text(inst, memo=False):
    """The right answer of an instance, typed out (for tests and answer keys, never shown on
    the static page).

    >>> from chain3dof_cli.exercises.bank import instance
    >>> reference_text(instance("torques-vector", "ada"))
    '[2.6982927416980944, -41.73161370769589, -13.957807236473476] N m'
    >>> reference_text(instance("link2-gravity-torque"), memo=True)
    '-g*l2*m2*s2/2'
    """
    return answer_text(inst.expected, inst.exercise.kind, inst.exercise.unit, memo)
