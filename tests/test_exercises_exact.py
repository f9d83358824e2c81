"""The exact decision: identities of the memo's trigonometry hold exactly, near misses and
crafted answers are refused or undecided, on an idle or a saturated machine, and the verdict
never depends on a clock."""

import os
import subprocess
import sys
from contextlib import contextmanager

import pytest

from chain3dof_cli.exercises import evaluate_answer, exercises, instance
from chain3dof_cli.exercises.checking import reference_text
from chain3dof_cli.exercises.exact import MAX_BITS, decide
from chain3dof_cli.exercises.parsing import read_expression

from expression_answers import RIGHT_K2
SLOW = "(1/10000000000)^12*(s2+c2+m2+l2+thetadot1+thetadot2)^12"
NAMES = ["theta1", "theta2", "theta3", "m2", "l2", "thetadot1", "thetadot2"]


def _verdict(mine, expected):
    return decide(read_expression(mine, NAMES).tree, read_expression(expected, NAMES).tree,
                  "test").status


@pytest.mark.parametrize("mine,expected", [
    ("s23", "s2*c3 + c2*s3"), ("c23", "c2*c3 - s2*s3"), ("sin(2*theta2)", "2*s2*c2"),
    ("cos(3*theta2)", "4*c2^3 - 3*c2"), ("tan(theta2)", "s2/c2"), ("s2^2 + c2^2", "1"),
    ("sin(theta2 + pi/2)", "c2"), ("cos(pi - theta2)", "-c2"), ("sin(-theta2)", "-s2"),
    ("sqrt(l2^2*m2^2)", "l2*m2"), ("(m2^2)^(1/2)", "m2"), ("0.5*m2", "m2/2"),
    ("theta2*m2 - theta2*m2 + l2", "l2"), ("pi*m2/pi", "m2"),
    ("sin(theta2 + theta3 - theta3)", "s2"), ("(10^12*10^8 + m2) - 10^12*10^8", "m2"),
])
def test_identities_are_decided_correct(mine, expected):
    assert _verdict(mine, expected) == "correct"


@pytest.mark.parametrize("mine,expected", [
    ("s2", "c2"), ("s23", "s2 + s3"), ("0.333333333333*m2", "m2/3"),
    (f"{RIGHT_K2} + {SLOW}", RIGHT_K2), ("theta2", "s2"), ("1/(s2 - s2)", "s2"),
    ("m2*(1 + 10^-12*10^-8)", "m2"),
])
def test_near_misses_are_decided_wrong(mine, expected):
    assert _verdict(mine, expected) == "wrong"


@pytest.mark.parametrize("mine", [
    "sin(m2)", "sqrt(m2)", "sin(theta2/2)*0 + s2", "sin(pi/3)*0 + s2",
    "s2 + sin(48*theta2)^12*cos(48*theta3)^12 - sin(48*theta2)^12*cos(48*theta3)^12",
])
def test_what_exact_arithmetic_cannot_follow_is_undecided(mine):
    assert _verdict(mine, "s2") == "undecided"


def test_growth_is_bounded_by_bits_not_by_time():
    from chain3dof_cli.exercises import exact

    tree = read_expression("sin(48*theta2)^12*cos(48*theta3)^12", NAMES).tree
    verdict = decide(tree, tree, "bits")
    assert verdict.status == "undecided" and str(MAX_BITS) in verdict.reason
    assert exact.MAX_BITS == MAX_BITS


def _adversarial():
    """28 answers: each expression exercise's right answer plus a term too small for floats
    to see, and the vector exercises' right answers with such a term in each component."""
    answers = {}
    for ex in exercises():
        inst = instance(ex.id)
        if ex.kind == "expression":
            names = [n for n in ex.symbols if not n.startswith("theta") or "dot" in n]
            term = "(1/10000000000)^12*(" + "+".join(names[:5] or ["1"]) + " + 1)^12"
            answers[ex.id] = f"{reference_text(inst)} + {term}"
        elif ex.kind == "vector" and not isinstance(inst.expected[0], float):
            parts = reference_text(inst).strip("[]").split(", ")
            answers[ex.id] = "[" + ", ".join(f"{p} + (1/10000000000)^12*(l2 + 1)^12"
                                             for p in parts) + "]"
    return dict(list(answers.items())[:28])


@contextmanager
def saturated():
    """Every core busy with a spinning process for the duration (ended by their own ids);
    niced, so they take every idle cycle without starving the machine's other work."""
    spin = "import os\nos.nice(19)\nwhile True: pass"
    spinners = [subprocess.Popen([sys.executable, "-c", spin])
                for _ in range(os.cpu_count() or 2)]
    try:
        yield
    finally:
        for spinner in spinners:
            spinner.kill()
            spinner.wait()


def test_adversarial_answers_are_never_correct_under_load(cli, tmp_path):
    answers = _adversarial()
    assert len(answers) == 28
    k2 = f"{RIGHT_K2} + {SLOW}"
    vector = instance("link2-center-of-mass")
    vector_text = "[" + ", ".join(f"{p} + (1/10000000000)^12*(s2+c2+l2)^12" for p in
                                  reference_text(vector).strip("[]").split(", ")) + "]"
    toml = "[answers]\n" + "".join(f'{i} = "{a}"\n' for i, a in answers.items())
    (tmp_path / "crafty.toml").write_text(toml)
    with saturated():
        for exercise_id, text in [*answers.items(), ("counterbalanced-link2-kinetic-energy", k2),
                                  ("link2-center-of-mass", vector_text)]:
            result = evaluate_answer(exercise_id, text)
            assert result.status in ("wrong", "undecided"), (exercise_id, text, result)
        run = cli("check", "counterbalanced-link2-kinetic-energy", k2)
        assert run.returncode == 1 and run.stdout.startswith("✗"), run
        graded = cli("grade", tmp_path)
    line = next(l for l in graded.stdout.splitlines() if l.startswith("crafty")).split()
    assert line[1].startswith("0/") and len(line[2:]) == 28 and "✓" not in line, graded.stdout


def test_the_same_answer_gets_the_same_verdict_in_every_run():
    code = ("from chain3dof_cli.exercises import evaluate_answer as e;"
            f"r = e('counterbalanced-link2-kinetic-energy', {RIGHT_K2 + ' + ' + SLOW!r});"
            "print(r.status, r.feedback)")
    runs = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           env={**os.environ, "PYTHONHASHSEED": seed}).stdout
            for seed in ("1", "2", "3")}
    assert len(runs) == 1 and runs.pop().startswith("wrong")


def test_undecided_has_its_own_exit_code_and_is_never_counted(cli, tmp_path):
    undecided = f"{RIGHT_K2} + sqrt(m2) - sqrt(m2)"
    result = evaluate_answer("counterbalanced-link2-kinetic-energy", undecided)
    assert result.status == "undecided" and not result.correct
    assert str(result).startswith("⚠ could not decide: simplify your answer")
    run = cli("check", "counterbalanced-link2-kinetic-energy", undecided)
    assert run.returncode == 3 and "could not decide" in run.stdout
    (tmp_path / "u.toml").write_text(
        f'[answers]\ncounterbalanced-link2-kinetic-energy = "{undecided}"\n')
    graded = cli("grade", tmp_path)
    assert " 0/1 " in graded.stdout and " ~" in graded.stdout, graded.stdout
