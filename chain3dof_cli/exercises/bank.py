"""The exercise bank: data files in ``exercises/`` (one TOML per chapter), read and resolved.

A file holds ``chapter``, ``title`` and a list of ``[[exercise]]`` tables::

    [[exercise]]
    id = "counterbalanced-link2-kinetic-energy"   # unique; used by check(), the CLI, the book
    title = "Kinetic energy of a counterbalanced link 2"
    kind = "expression"                  # expression | number | vector | choice
    prompt = '''Markdown with $math$ and {{ m2 }} placeholders (variants)'''
    symbols = ["m2", "l2", "theta2", "thetadot1", "thetadot2"]   # canonical names allowed
    unit = "N m"                         # numbers and vectors
    tolerance = { relative = 0.01, absolute = 0.001 }
    hints = ["shown when an answer is wrong and no known mistake matches"]
    points = 2                           # what it counts in a total (default 1)
    answer = { device = "no-offsets", body = "link2", step = "kinetic_energy" }
    arm = { preset = "no-offsets", m2 = 2.0 }            # numeric answers
    state = { q = [0, 90, 0], qd = [0, 0, 0] }            # degrees, as the CLI takes them
    variants = { m2 = { from = 1.0, to = 3.0, step = 0.5 }, q2 = [30, 45, 60] }
    options = [{ key = "gravity", text = "gravity" }]    # choice (else generated)
    solution = '''worked steps: $K_2 = {{ K }}$ ... (see :mod:`.solutions`)'''

    [[exercise.mistake]]
    feedback = "That is the inertia about the rod's centre; link 2 turns about its end."
    scale = { match = "m2*l2**2", factor = "1/4" }

The expected answer is computed by :mod:`.sources`; mistakes by :mod:`.mistakes`.  With a
``seed`` an exercise draws its variant values from SHA-256 of (id, seed), so each student gets
their own numbers and grading is deterministic.
"""

import hashlib
import os
import random
import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from .mistakes import wrong_answer
from .sources import SourceError, compute
from ..errors import UserError

KINDS = ("expression", "number", "vector", "choice")
STATE_NAMES = {f"{key}{i}": (key, i - 1) for key in ("q", "qd", "qdd") for i in (1, 2, 3)}
_PLACEHOLDER = re.compile(r"\{\{\s*(\w+)\s*\}\}")


class BankError(UserError):
    """A bank file that does not describe exercises (for the bank's authors).

    >>> fill("a load of {{m9}} kg", {"M3": "2"}, "torques-vector")
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.bank.BankError: torques-vector: the prompt names {{m9}}, which is not a value
    """


def bank_directory():
    """Where the bank's TOML files are: ``$CHAIN3DOF_EXERCISES`` if set (a folder of one's own
    exercises, for a course), else the package's own copy, :mod:`chain3dof_cli.exercise_bank`
    (the repository's ``exercises/`` folder, shipped in the wheel as package data and found
    through the package, so an installed ``chain3dof`` needs no source tree).

    >>> sorted(p.name for p in bank_directory().glob("*.toml"))[0]
    'ch02-review-of-mechanics.toml'
    """
    chosen = os.environ.get("CHAIN3DOF_EXERCISES")
    if chosen:
        directory = Path(chosen)
    else:
        from importlib.resources import files

        directory = Path(str(files("chain3dof_cli.exercise_bank")))
    if not any(directory.glob("*.toml")):
        where = "$CHAIN3DOF_EXERCISES" if chosen else "the installed package"
        raise BankError(f"no exercise files (*.toml) in {directory} ({where})")
    return directory


@dataclass(frozen=True)
class Exercise:
    """One exercise as the bank states it (nothing computed yet).

    Chapter 10's exercise on the memo's first device with its load (``offsets-loaded``):
    the three torques in N m, to 0.5 % or 0.002 N m, with four values drawn per student.

    >>> ex = exercise("torques-vector")
    >>> ex.chapter, ex.kind, ex.unit, ex.answer, ex.arm
    (10, 'vector', 'N m', {'torques': 'total'}, {'preset': 'offsets-loaded'})
    >>> ex.relative, ex.absolute, sorted(ex.variants)
    (0.005, 0.002, ['M3', 'q2', 'q3', 'qd1'])
    """

    id: str
    chapter: int
    title: str
    kind: str
    prompt: str
    answer: dict
    symbols: tuple = ()
    unit: str = ""
    tolerance: dict = field(default_factory=dict)
    hints: tuple = ()
    arm: dict = field(default_factory=dict)
    state: dict = field(default_factory=dict)
    variants: dict = field(default_factory=dict)
    options: tuple = ()
    mistakes: tuple = ()
    source: str = ""
    points: float = 1
    solution: str = ""       # worked steps, Markdown with {{ quantity }} placeholders

    @property
    def relative(self):
        return float(self.tolerance.get("relative", 0.01))

    @property
    def absolute(self):
        return float(self.tolerance.get("absolute", 1e-9))


@dataclass(frozen=True)
class Instance:
    """An exercise with its variant drawn: the numbers, the prompt, the computed answers.

    The book's own numbers (no seed) for ``torques-vector``: the memo's first device with
    its load at theta = (0, 60, 30) deg needs these torques (N m):

    >>> book = instance("torques-vector")
    >>> book.seed, book.state["q"], [round(t, 3) for t in book.expected]
    (None, [0, 60, 30], [2.685, -38.358, -13.868])
    >>> print(book.mistakes[0][0])     # the feedback for one known wrong answer
    Gravity has the wrong sign: the actuators supply $+\\partial P/\\partial\\theta$.
    """

    exercise: Exercise
    seed: object
    values: dict
    arm: dict
    state: dict
    prompt: str
    expected: object
    mistakes: tuple          # (feedback, wrong answer) pairs
    options: tuple           # (key, Markdown text) for choices


def _read_toml(path):
    try:
        import tomllib
    except ModuleNotFoundError:  # Python 3.10
        import tomli as tomllib
    with open(path, "rb") as handle:
        return tomllib.load(handle)


def _exercise(table, chapter, source):
    try:
        kind = table["kind"]
        if kind not in KINDS:
            raise BankError(f"{source}: kind must be one of {', '.join(KINDS)}, not {kind!r}")
        return Exercise(
            id=str(table["id"]), chapter=int(table.get("chapter", chapter)),
            title=str(table["title"]), kind=kind, prompt=str(table["prompt"]).strip(),
            answer=dict(table["answer"]), symbols=tuple(table.get("symbols", ())),
            unit=str(table.get("unit", "")), tolerance=dict(table.get("tolerance", {})),
            hints=tuple(table.get("hints", ())), arm=dict(table.get("arm", {})),
            state=dict(table.get("state", {})), variants=dict(table.get("variants", {})),
            options=tuple((str(o["key"]), str(o["text"])) for o in table.get("options", ())),
            mistakes=tuple(dict(m) for m in table.get("mistake", ())), source=source,
            points=_points(table.get("points", 1), source, table["id"]),
            solution=str(table.get("solution", "")).strip())
    except KeyError as missing:
        raise BankError(f"{source}: exercise {table.get('id', '?')} lacks {missing}") from None


def _points(value, source, exercise_id):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value < 0:
        raise BankError(f"{source}: exercise {exercise_id}: points must be a number >= 0")
    return value


@lru_cache(maxsize=4)
def _load(directory):
    exercises = {}
    for path in sorted(Path(directory).glob("*.toml")):
        data = _read_toml(path)
        for table in data.get("exercise", ()):
            ex = _exercise(table, data.get("chapter"), path.name)
            if ex.id in exercises:
                raise BankError(f"{path.name}: exercise id {ex.id!r} is used twice")
            exercises[ex.id] = ex
    return exercises


def exercises(chapter=None):
    """The bank's exercises (by chapter, then file order), optionally of one chapter.

    >>> [ex.id for ex in exercises(8)]     # chapter 8: a load at the end of link 3
    ['load3-kinetic-energy', 'load2-share-T2', 'load3-torque-number', 'load3-I22']
    """
    found = _load(str(bank_directory())).values()
    chosen = [e for e in found if chapter is None or e.chapter == int(chapter)]
    return sorted(chosen, key=lambda e: e.chapter)


def exercise(exercise_id):
    """One exercise by id, or a :class:`KeyError` naming the nearest ids.

    >>> exercise("torques-vector").title
    'All three torques'
    >>> exercise("torque-vector")
    Traceback (most recent call last):
    ...
    KeyError: "no exercise 'torque-vector'; did you mean torques-vector?"
    """
    bank = _load(str(bank_directory()))
    if exercise_id not in bank:
        import difflib

        near = difflib.get_close_matches(str(exercise_id), bank, n=3)
        hint = f"; did you mean {', '.join(near)}?" if near else \
            "; `chain3dof exercises list` shows them"
        raise KeyError(f"no exercise {exercise_id!r}{hint}")
    return bank[exercise_id]


def pick(exercise_id, seed, name, count):
    """The index (0 .. count-1) of variant ``name``'s value for ``seed``: the first 64 bits of
    SHA-256 of "id NUL seed NUL name" (UTF-8), big-endian, modulo ``count``.  One digest per
    variant and nothing else, so the static page (exercises.js) draws exactly the same values
    as Python with nothing but SHA-256 and a 64-bit remainder.

    >>> import hashlib
    >>> digest = hashlib.sha256("torques-vector\\x00ada\\x00M3".encode()).digest()
    >>> int.from_bytes(digest[:8], "big") % 5 == pick("torques-vector", "ada", "M3", 5)
    True
    >>> pick("torques-vector", "ada", "M3", 5), pick("torques-vector", "bob", "M3", 5)
    (2, 2)
    """
    digest = hashlib.sha256(f"{exercise_id}\x00{seed}\x00{name}".encode()).digest()
    return int.from_bytes(digest[:8], "big") % count


def variant_choices(ex, name):
    """The values variant ``name`` of an exercise draws from, in order: a list as the bank
    writes it, or a range ``{from, to, step}`` written out (each rounded to 10 decimals).

    >>> variant_choices(exercise("column-torque-number"), "m1")
    [5.0, 7.5, 10.0, 12.5, 15.0, 17.5, 20.0]
    """
    choices = ex.variants[name]
    if isinstance(choices, dict):
        start, stop, step = (float(choices[k]) for k in ("from", "to", "step"))
        count = int(round((stop - start) / step)) + 1
        choices = [round(start + i * step, 10) for i in range(count)]
    if not choices:
        raise BankError(f"{ex.id}: variant {name} has no values")
    return list(choices)


def draw(ex, seed):
    """The variant values for ``seed``, each chosen by :func:`pick` (SHA-256, so the same
    student always gets the same numbers, in Python and on the page; Python's ``hash`` is
    salted per run).  Without a seed, none: the exercise's own arm and state.

    Student ``ada``'s load, angles and column rate on ``torques-vector``:

    >>> draw(exercise("torques-vector"), "ada")
    {'M3': 2.0, 'q2': 90, 'q3': 0, 'qd1': 20}
    >>> draw(exercise("torques-vector"), None)
    {}
    """
    if seed is None:
        return {}  # the book's numbers: the arm and state as the bank writes them
    values = {}
    for name in ex.variants:
        choices = variant_choices(ex, name)
        values[name] = choices[pick(ex.id, seed, name, len(choices))]
    return values


def _laid_over(ex, values):
    arm = dict(ex.arm)
    state = {key: list(ex.state.get(key, (0, 0, 0))) for key in ("q", "qd", "qdd")}
    for name, value in values.items():
        if name in STATE_NAMES:
            key, index = STATE_NAMES[name]
            state[key][index] = value
        else:
            arm[name] = value
    return arm, state


def placeholders(ex, arm, state, values):
    """Every number a prompt may name: the arm's parameters and the state's entries.

    >>> ex = exercise("torques-vector")
    >>> shown = placeholders(ex, {"preset": "offsets-loaded"}, ex.state, {})
    >>> shown["m3"], shown["delta2"], shown["q2"], shown["qd1"]
    ('1.5', '0.12', '60', '30')
    """
    from .sources import exercise_arm

    shown = dict(exercise_arm(arm).values()) if (arm or ex.variants) else {}
    for name, (key, index) in STATE_NAMES.items():
        shown[name] = state[key][index]
    shown.update(values)
    return {k: _format(v) for k, v in shown.items()}


def _format(value):
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def fill(text, shown, ex_id):
    """``text`` with each ``{{name}}`` replaced by ``shown[name]``; a name that is not a value
    is a :class:`BankError`.

    >>> fill("theta2 = {{q2}} deg, M3 = {{ M3 }} kg", {"q2": "60", "M3": "2"}, "torques-vector")
    'theta2 = 60 deg, M3 = 2 kg'
    """
    def one(match):
        name = match.group(1)
        if name not in shown:
            raise BankError(f"{ex_id}: the prompt names {{{{{name}}}}}, which is not a value")
        return shown[name]

    return _PLACEHOLDER.sub(one, text)


def drawn(ex, seed):
    """An exercise's variant for ``seed``, before any answer is computed: the seed (text or
    None), the drawn values, the arm and state tables, the prompt's placeholders and the
    filled prompt.

    >>> seed, values, arm, state, shown, prompt = drawn(exercise("torques-vector"), "ada")
    >>> arm, state["q"], state["qd"]
    ({'preset': 'offsets-loaded', 'M3': 2.0}, [0, 90, 0], [20, 20, -10])
    >>> print(prompt.splitlines()[0])
    The `offsets-loaded` arm ($M_3 = 2$ kg) is at $\\theta = (0, 90, 0)°$,
    """
    seed = None if seed in (None, "") else str(seed)
    values = draw(ex, seed)
    arm, state = _laid_over(ex, values)
    shown = placeholders(ex, arm, state, values)
    return seed, values, arm, state, shown, fill(ex.prompt, shown, ex.id)


@lru_cache(maxsize=512)
def instance(exercise_id, seed=None):
    """The exercise with its variant for ``seed`` and every answer computed.

    Student ``ada``'s torques on ``torques-vector`` (N m), and the answer the bank expects
    from a student who forgot the offsets:

    >>> mine = instance("torques-vector", "ada")
    >>> [round(t, 3) for t in mine.expected]
    [2.698, -41.732, -13.958]
    >>> feedback, wrong = mine.mistakes[1]
    >>> print(feedback); [round(t, 3) for t in wrong]
    The offsets are missing: this arm has $\\delta_2 = 0.12$ m and $\\delta_3 = 0.06$ m.
    [2.625, -41.732, -13.958]
    """
    ex = exercise(exercise_id)
    seed, values, arm, state, shown, prompt = drawn(ex, seed)
    try:
        expected = compute(ex.answer, arm, state)
        mistakes = []
        for m in ex.mistakes:
            wrong = m["option"] if "option" in m else wrong_answer(m, ex.answer, arm, state)
            mistakes.append((fill(str(m["feedback"]), shown, ex.id), wrong))
    except SourceError as error:
        raise BankError(f"{ex.id}: {error}") from None
    options = ex.options
    if ex.kind == "choice" and not options:
        options = _generated_options(ex, seed, expected, mistakes)
        # Generated options stand for expressions: the answer becomes the right option's key.
        expected = _key_of(options, expected)
        mistakes = [(fb, _key_of(options, value)) for fb, value in mistakes]
        options = tuple((key, text) for key, text, _value in options)
    return Instance(ex, seed, values, arm, state, prompt, expected, tuple(mistakes), options)


def _generated_options(ex, seed, expected, mistakes):
    """Options made of the right expression and the known wrong ones, in an order fixed by
    the id, each shown in the memo's notation."""
    from ..symbolic.notation import latex

    if expected in ("yes", "no"):
        values = ["yes", "no"]
        return tuple((v, v.capitalize(), v) for v in values)
    values = [expected, *(value for _fb, value in mistakes)]
    # fixed by the id alone: a key typed on the page (the book's order) means the same
    # option whatever seed grades it
    digest = hashlib.sha256(f"{ex.id}\x00options".encode()).digest()
    random.Random(digest).shuffle(values)
    return tuple((chr(ord("a") + i), f"${latex(v)}$", v) for i, v in enumerate(values))


def _key_of(options, value):
    """The key of the generated option that holds ``value`` (the object itself: two options
    may print alike, and a yes/no answer is a plain string)."""
    for key, _text, held in options:
        if (held == value) if isinstance(value, str) else (held is value):
            return key
    raise BankError(f"no option holds {value!r}")
