"""The exercise bank and its checker: every computed answer passes, every known mistake gets
its own feedback, and hostile input is refused before anything is evaluated."""

import collections
import os
import re
import time

import pytest

from chain3dof_cli.exercises import AnswerError, check, evaluate_answer, exercises, instance
from chain3dof_cli.exercises.checking import answer_text, reference_text
from chain3dof_cli.exercises.parsing import read_expression
from chain3dof_cli.exercises.quantities import read_number

from expression_answers import CENTRE_ONLY_K2, RIGHT_K2

ALL = [e.id for e in exercises()]
SEEDS = (None, "ada", "s1234567")


def test_bank_covers_every_derivation_chapter():
    per_chapter = collections.Counter(e.chapter for e in exercises())
    assert all(per_chapter[c] >= 3 for c in range(2, 11)), per_chapter
    assert sum(per_chapter.values()) >= 30
    assert {e.kind for e in exercises()} == {"expression", "number", "vector", "choice"}


@pytest.mark.parametrize("exercise_id", ALL)
@pytest.mark.parametrize("seed", SEEDS)
def test_reference_answer_passes(exercise_id, seed):
    inst = instance(exercise_id, seed)
    assert evaluate_answer(exercise_id, reference_text(inst), seed).correct
    if inst.exercise.kind == "expression":
        # the memo's shorthands (s2, c23, thetadot1) are read too
        assert evaluate_answer(exercise_id, reference_text(inst, memo=True), seed).correct


@pytest.mark.parametrize("exercise_id", ALL)
def test_each_known_mistake_gets_its_feedback(exercise_id):
    inst = instance(exercise_id)
    assert inst.mistakes, f"{exercise_id} lists no known mistakes"
    ex = inst.exercise
    for feedback, wrong in inst.mistakes:
        result = evaluate_answer(exercise_id, answer_text(wrong, ex.kind, ex.unit))
        assert result.status == "wrong", (feedback, result)
        assert result.feedback == (feedback,), (feedback, result)


def test_variants_differ_between_students_and_repeat_for_one():
    ids = [e.id for e in exercises() if e.variants]
    assert len(ids) >= 8
    changed = 0
    for exercise_id in ids:
        ada, ada_again, bob = (instance(exercise_id, s) for s in ("ada", "ada", "bob"))
        assert ada.values == ada_again.values and ada.expected == ada_again.expected
        changed += ada.values != bob.values
    assert changed >= len(ids) - 1


def test_variant_numbers_are_stable_across_runs():
    """SHA-256 of (id, seed), not Python's salted hash(): fixed for ever."""
    import subprocess
    import sys

    code = ("from chain3dof_cli.exercises import instance;"
            "print(instance('column-torque-number', 'ada').values)")
    runs = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           env={**os.environ, "PYTHONHASHSEED": seed}).stdout
            for seed in ("1", "2")}
    assert len(runs) == 1 and "m1" in runs.pop()


def test_notebook_check_prints_and_returns(capsys):
    result = check("counterbalanced-link2-kinetic-energy",
                   "7*m2*l2^2*(thetadot1^2*sin(theta2)^2 + thetadot2^2)/96")
    assert result.correct and capsys.readouterr().out.startswith("✓")
    result = check("counterbalanced-link2-kinetic-energy", CENTRE_ONLY_K2)
    out = capsys.readouterr().out
    assert not result.correct and "centre" in out and out.startswith("✗")


def test_notebook_show_gives_the_students_numbers():
    from chain3dof_cli.exercises import show

    text = show("column-torque-number", seed="ada").data
    values = instance("column-torque-number", "ada").values
    assert f"R = {values['R']:g}" in text and 'seed=\'ada\'' in text


def test_unknown_wrong_answers_are_diagnosed():
    right = RIGHT_K2
    assert evaluate_answer("counterbalanced-link2-kinetic-energy", f"-({right})").feedback == \
        ("the sign is wrong",)
    assert "3 times" in evaluate_answer("counterbalanced-link2-kinetic-energy",
                                        f"3*{right}").feedback[0]
    missing = evaluate_answer("counterbalanced-link2-kinetic-energy", "m2*l2^2*thetadot1^2*s2^2/7")
    assert "thetadot2" in missing.feedback[0] and missing.hints
    degrees = instance("column-torque-number").expected * 180 / 3.141592653589793
    in_degrees = evaluate_answer("column-torque-number", repr(degrees))
    assert in_degrees.status == "wrong" and "degrees" in in_degrees.feedback[0]


def test_decimals_for_fractions_are_told_apart():
    result = evaluate_answer("link2-own-inertia", "0.3333333333*m2*l2^2")
    assert result.status == "wrong" and "fractions" in result.feedback[0]


def test_numbers_take_units_and_arithmetic():
    value = instance("column-torque-number").expected
    for typed in (f"{value!r}", f"{value!r} N m", f"{value!r} N*m", f"{value!r}Nm",
                  f"{value * 1000!r}/1000"):
        assert evaluate_answer("column-torque-number", typed).correct, typed
    bad = evaluate_answer("column-torque-number", f"{value!r} kg")
    assert bad.status == "invalid" and "unit" in bad.feedback[0]
    assert read_number("250 mm", "m") == 0.25


def test_choices_by_key_letter_or_text():
    inst = instance("dominant-term-fast")
    assert inst.expected == "centrifugal"
    for typed in ("centrifugal", "Centrifugal", "b", "(b)"):
        assert evaluate_answer("dominant-term-fast", typed).correct, typed
    assert evaluate_answer("dominant-term-fast", "spin").status == "invalid"


def test_symbols_outside_the_exercise_are_refused_with_the_list():
    result = evaluate_answer("counterbalanced-link2-kinetic-energy", "m2*l3")
    assert result.status == "invalid"
    assert "l3" in result.feedback[0] and "thetadot1" in result.feedback[0]


INJECTIONS = [
    "__import__('os').system('touch {marker}')",
    "().__class__.__bases__[0].__subclasses__()",
    "(lambda: __import__('os').system('touch {marker}'))()",
    "[x for x in ().__class__.__mro__]",
    "m2.__class__",
    "theta2[0]",
    "open('{marker}', 'w')",
    "exec('import os')",
    "eval('1')",
    "sin(theta2, key=1)",
    "'text'",
    "theta2 if m2 else l2",
    "(m2 := 3)",
    "m2 < l2",
    "{{1: 2}}",
]
BOMBS = [
    "9**9**9**9",
    "9^9^9^9",
    "(" * 5000 + "1" + ")" * 5000,
    "theta2**" * 300 + "2",
    "((((m2**12)**12)**12)**12)",
    "99999999999999999999999999999999999",
    "(l2+m2)**12*(l2+m2)**12*(l2+m2)**12*(l2+m2)**12",
    "1" * 10000,
    "1e308*1e308*1e308*1e308",
    "+".join(["m2"] * 1000),
]


@pytest.mark.parametrize("text", INJECTIONS + BOMBS)
def test_hostile_input_is_refused_quickly_and_nothing_runs(text, tmp_path, monkeypatch):
    marker = tmp_path / "executed"
    text = text.format(marker=marker)
    import chain3dof_cli.exercises.exact as exact

    def never(*args, **kwargs):
        raise AssertionError("a refused answer reached evaluation")

    monkeypatch.setattr(exact, "decide", never)
    start = time.process_time()
    result = evaluate_answer("counterbalanced-link2-kinetic-energy", text)
    elapsed = time.process_time() - start
    assert result.status == "invalid", result
    assert result.feedback and "\n" not in result.feedback[0]
    assert not marker.exists()
    assert elapsed < 1.0, f"refusal took {elapsed:.2f} s of CPU"


def test_a_refused_answer_builds_nothing():
    """Refusal happens on the text and its syntax tree alone: sympy is not even imported."""
    import subprocess
    import sys

    code = ("import sys; from chain3dof_cli.exercises import evaluate_answer;"
            "r = evaluate_answer('counterbalanced-link2-kinetic-energy', '9**9**9**9');"
            "print(r.status, 'sympy' in sys.modules)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.stdout.split() == ["invalid", "False"], run.stderr


@pytest.mark.parametrize("text,expected", [
    ("l2^2", "l2**2"), ("s23", "sin(theta2 + theta3)"), ("c2*qd1", "thetadot1*cos(theta2)"),
    ("ell2*thetaddot1", "l2*thetaddot1"), ("theta2**(1/2)", "sqrt(theta2)"),
])
def test_students_notation(text, expected):
    import sympy as sp

    symbols = ["l2", "theta2", "theta3", "thetadot1", "thetaddot1"]
    assert sp.sstr(read_expression(text, symbols).sympy) == expected


@pytest.mark.parametrize("text", ["2 l2", "2l2", "2(l2 + 1)", "l2(l2)", "(l2)(l2)"])
def test_implicit_multiplication_is_refused_with_advice(text):
    with pytest.raises(AnswerError, match=r"write \*"):
        read_expression(text, ["l2"])


def test_bank_texts_have_no_escape_accidents():
    """A TeX command in a TOML basic string needs a doubled backslash (\\tau, not \tau, which
    TOML reads as a tab): every text the bank shows is free of control characters."""
    for ex in exercises():
        inst = instance(ex.id)
        texts = [inst.prompt, ex.title, *ex.hints, *(fb for fb, _ in inst.mistakes),
                 *(t for _, t in inst.options)]
        for text in texts:
            assert not any(ord(c) < 32 and c != "\n" for c in text), (ex.id, text)


def test_choice_feedback_holds_for_every_students_numbers():
    """The feedback of a choice names *why* an option is wrong, so the right option must be
    the same whatever numbers a seed draws."""
    for ex in exercises():
        if ex.kind == "choice" and ex.variants:
            answers = {instance(ex.id, f"student{n}").expected for n in range(60)}
            assert answers == {instance(ex.id).expected}, (ex.id, answers)


@pytest.mark.parametrize("text, advice", [
    ("sin^2(theta2)", "write sin(theta2)^2, not sin^2(theta2)"),
    ("m2*cos**2(theta2 + theta3)/2", "write cos(theta2 + theta3)^2, not cos^2(theta2 + theta3)"),
    ("sin^2(theta2 + (theta3)^2)", "write sin(theta2 + (theta3)^2)^2"),
])
def test_a_power_of_a_function_gets_the_right_advice(text, advice):
    """The textbook's sin^2(x) is not a missing *: the advice says how to write it."""
    with pytest.raises(AnswerError, match=r"^" + advice.replace("(", r"\(").replace(")", r"\)")
                       .replace("^", r"\^").replace("+", r"\+")):
        read_expression(text, ["theta2", "theta3", "m2"])


@pytest.mark.parametrize("exercise_id, text", [
    ("column-torque-number", "0,0098"), ("column-torque-number", "0,0098 N m"),
    ("column-torque-number", "(0.0098"), ("torques-vector", "(1, 2, 3"),
    ("torques-vector", "(1,5, 2, 3)"), ("counterbalanced-link2-kinetic-energy", "m2*(l2"),
    ("counterbalanced-link2-kinetic-energy", "m2 +* l2"),
])
def test_an_unreadable_answer_says_could_not_read_once(exercise_id, text):
    from chain3dof_cli.exercises.messages import say

    result = evaluate_answer(exercise_id, text)
    assert result.status == "invalid", result
    line = say("invalid") + " " + result.feedback[0]
    assert line.count("could not read") == 1, line


def test_every_exercise_has_a_worked_solution_computed_by_the_package():
    """Each exercise has prose steps whose equations are placeholders filled from the
    derivation (an expression's answer among them) and whose numbers are the prompt's; none
    is left unfilled, with the book's numbers or a student's."""
    from chain3dof_cli.exercises.solutions import PLACEHOLDER, solution_markdown, tex

    for ex in exercises():
        assert ex.solution, f"{ex.id} has no worked solution"
        if ex.kind == "expression":
            assert "{{ answer }}" in ex.solution, ex.id
        for seed in SEEDS:
            text = solution_markdown(ex.id, seed)
            assert not PLACEHOLDER.search(text) and "{{" not in text, (ex.id, seed)
            if ex.kind == "expression":
                assert tex(instance(ex.id).expected, "answer") in text, ex.id


def _quoting(template, shown, name):
    """A pattern of ``template`` filled with ``shown[name]`` where it names ``name``, and
    anything where it names another value."""
    import re

    parts = re.split(r"(\{\{\s*\w+\s*\}\})", template)
    return "".join((re.escape(shown[name]) if p.strip("{} ") == name else ".*?")
                   if p.startswith("{{") else re.escape(p) for p in parts)


def test_a_solution_quotes_the_students_own_numbers():
    """A solution that quotes a number that varies quotes the seed's, where the prompt does:
    every variant it names is filled with that student's value (the prompt's text for it)."""
    import re

    from chain3dof_cli.exercises.bank import drawn
    from chain3dof_cli.exercises.solutions import solution_markdown, solution_template

    differ = 0
    for ex in exercises():
        if not ex.variants:
            continue
        template = solution_template(ex.id)
        named = [n for n in ex.variants if "{{ %s }}" % n in template]
        assert named, f"{ex.id}: the solution quotes none of the numbers that vary"
        book = drawn(ex, None)[4]
        for seed in ("ada", "bob", "s1234567"):
            shown, mine = drawn(ex, seed)[4], solution_markdown(ex.id, seed)
            for name in named:
                assert re.fullmatch(_quoting(template, shown, name), mine, re.S), (ex.id, name)
                differ += shown[name] != book[name]
    assert differ > 20                   # the seeds' numbers are mostly not the book's


@pytest.mark.parametrize("placeholder", ["{{ gravity }}", "{{ m2@link2 }}", "{{ q2#2 }}"])
def test_a_value_placeholder_is_left_for_the_prompts_filling_and_a_quantity_wins(placeholder):
    """``{{ m2 }}`` is a value, filled as the prompt is; ``{{ gravity }}`` names a quantity
    (a body's gravity torque), never the arm's gravity vector, so without a body it is an
    error here (the answer names no body); a value name with a body or joint is no quantity."""
    from chain3dof_cli.exercises.bank import BankError, exercise
    from chain3dof_cli.exercises.solutions import fill_solution

    ex = exercise("link2-share-number")
    assert fill_solution(ex, "$m_2 = {{ m2 }}$") == "$m_2 = {{ m2 }}$"
    assert fill_solution(ex, "${{ gravity@link2 }}$") == r"$- \frac{s_{2} g \ell_{2} m_{2}}{2}$"
    with pytest.raises(BankError, match="no quantity of the derivation"):
        fill_solution(ex, placeholder)


@pytest.mark.parametrize("placeholder", ["{{ K9 }}", "{{ v2@nobody }}", "{{ tau#7 }}",
                                         "{{ Q12 }}", "{{ I9 }}"])
def test_a_solution_placeholder_that_names_nothing_is_a_bank_error(placeholder):
    from chain3dof_cli.exercises.bank import BankError, exercise
    from chain3dof_cli.exercises.solutions import fill_solution

    with pytest.raises(BankError, match="no quantity of the derivation"):
        fill_solution(exercise("link3-tip-mass-T23"), f"$x = {placeholder}$")


def test_the_terminal_writes_every_formula_of_the_bank_as_text():
    """Every TeX command in a prompt, title, hint, feedback or worked solution is one the
    terminal's renderer knows, so `chain3dof exercises show/solution` never prints a command
    by its name (a matrix came out as "beginpmatrix c₁ s₂ s \\ ...", \\rho as "rho")."""
    from chain3dof_cli.exercises.render import KNOWN_COMMANDS, plain
    from chain3dof_cli.exercises.solutions import solution_markdown

    unknown = collections.defaultdict(set)
    for ex in exercises():
        inst = instance(ex.id)
        texts = [inst.prompt, ex.title, *ex.hints, *(fb for fb, _ in inst.mistakes),
                 solution_markdown(ex.id)]
        for text in texts:
            for formula in re.findall(r"\$\$.+?\$\$|\$[^$]+\$", text, re.S):
                unknown[ex.id] |= set(re.findall(r"\\([A-Za-z]+)", formula)) - KNOWN_COMMANDS
            assert "\\" not in plain(text), (ex.id, plain(text))
    assert not any(unknown.values()), {k: v for k, v in unknown.items() if v}
