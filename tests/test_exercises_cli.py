"""The exercises' terminal front end: list, show, check's exit codes, and grading a class."""

import csv
import json

from chain3dof_cli.exercises import instance
from chain3dof_cli.exercises.checking import reference_text

from expression_answers import CENTRE_ONLY_K2, RIGHT_K2


def test_list_and_show(cli):
    listed = cli("exercises", "list", "--chapter", 5)
    assert listed.returncode == 0 and "counterbalanced-link2-kinetic-energy" in listed.stdout
    assert "column" not in listed.stdout
    mine = cli("exercises", "show", "column-torque-number", "--seed", "ada")
    values = instance("column-torque-number", "ada").values
    assert mine.returncode == 0 and f"R = {values['R']:g} m" in mine.stdout
    assert "\\" not in mine.stdout and "$" not in mine.stdout  # TeX made plain


def test_a_solution_in_the_terminal_has_the_students_numbers_and_value(cli):
    """``exercises solution ID --seed S``: the answer ``check`` accepts for that seed, then the
    worked solution, whose numbers are the ones ``show --seed S`` prints; TeX made plain."""
    from chain3dof_cli.exercises.render import answer_text

    for exercise_id in ("gravity-torque-number", "link2-kinetic-energy-number"):
        inst = instance(exercise_id, "ada")
        mine = cli("exercises", "solution", exercise_id, "--seed", "ada")
        assert mine.returncode == 0, mine.stderr
        assert f"answer: {answer_text(inst)}" in mine.stdout
        assert "\\" not in mine.stdout and "$" not in mine.stdout and "{{" not in mine.stdout
        shown = cli("exercises", "show", exercise_id, "--seed", "ada").stdout
        for name in ("m2", "l2"):
            quoted = f"{name[0].replace('l', 'ℓ')}₂ = {inst.values[name]:g}"
            assert quoted in shown and quoted in mine.stdout, (exercise_id, name)
    worked = cli("exercises", "solution", "counterbalanced-link2-kinetic-energy").stdout
    assert "answer:" not in worked and "K₂ = " in worked     # an expression: in its steps
    unknown = cli("exercises", "solution", "counterbalanced-link2-kinetc-energy")
    assert unknown.returncode == 2 and "Traceback" not in unknown.stderr


def test_the_terminal_needs_nothing_of_the_books_extra():
    """A plain ``pip install`` has no markdown-it (it comes with the ``book`` extra, for the
    pages' HTML): the terminal's exercise commands run without it."""
    import subprocess
    import sys

    blocked = ("import sys; sys.modules['markdown_it'] = None; "
               "from chain3dof_cli.cli.main import main; sys.argv[1:] = {!r}; main()")
    for args in (["exercises", "solution", "column-torque-number", "--seed", "ada"],
                 ["exercises", "show", "column-torque-number"],
                 ["check", "column-torque-number", "0.1571"]):
        run = subprocess.run([sys.executable, "-c", blocked.format(args)], capture_output=True,
                             text=True, timeout=120)
        assert run.returncode == 0 and "Traceback" not in run.stderr, (args, run.stderr[-300:])


def test_check_exit_codes(cli):
    right = cli("check", "counterbalanced-link2-kinetic-energy", RIGHT_K2)
    assert (right.returncode, right.stdout.strip()) == (0, "✓ correct")
    wrong = cli("check", "counterbalanced-link2-kinetic-energy", CENTRE_ONLY_K2)
    assert wrong.returncode == 1 and "centre" in wrong.stdout
    for bad in ("9**9**9**9", "__import__('os').system('true')", "m2 +"):
        invalid = cli("check", "counterbalanced-link2-kinetic-energy", bad)
        assert invalid.returncode == 2, bad
        assert invalid.stderr.startswith("chain3dof: error: could not read the answer")
        # One error line; a usage error adds click's "Try 'chain3dof check --help'" line.
        lines = [x for x in invalid.stderr.splitlines() if not x.startswith("Try 'chain3dof")]
        assert len(lines) == 1 and "Traceback" not in invalid.stderr
    unknown = cli("check", "counterbalanced-link2-kinetc-energy", "1")
    assert unknown.returncode == 2
    assert "did you mean counterbalanced-link2-kinetic-energy" in unknown.stderr


def test_check_with_a_seed_uses_that_students_numbers(cli):
    ada = instance("column-torque-number", "ada")
    assert cli("check", "column-torque-number", reference_text(ada), "--seed", "ada"
               ).returncode == 0
    bob = instance("column-torque-number", "bob")
    assert bob.expected != ada.expected
    assert cli("check", "column-torque-number", reference_text(ada), "--seed", "bob"
               ).returncode == 1


def _notebook(cells):
    return json.dumps({"nbformat": 4, "nbformat_minor": 5, "metadata": {}, "cells": [
        {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": 1,
         "source": source} for source in cells]})


def test_grade_a_directory_with_one_broken_file(cli, tmp_path):
    ada = instance("column-torque-number", "ada")
    (tmp_path / "ada.toml").write_text(
        'student = "Ada"\nseed = "ada"\n[answers]\n'
        f'counterbalanced-link2-kinetic-energy = "{RIGHT_K2}"\n'
        f'column-torque-number = "{reference_text(ada)}"\n')
    (tmp_path / "bob.json").write_text(json.dumps(
        {"student": "Bob", "answers": {"counterbalanced-link2-kinetic-energy": "m2*l2^2/3",
                                       "column-torque-number": "9**9**9**9"}}))
    (tmp_path / "broken.toml").write_text("answers = [unclosed\n")
    (tmp_path / "cleo.ipynb").write_text(_notebook([
        "from chain3dof_cli.exercises import check\nstudent = 'Cleo'",
        "%matplotlib inline",
        f"k2 = '{CENTRE_ONLY_K2}'\ncheck('counterbalanced-link2-kinetic-energy', k2)",
        f"k2 = '{RIGHT_K2}'\ncheck('counterbalanced-link2-kinetic-energy', k2)   # second try wins",
    ]))
    (tmp_path / "notes.txt").write_text("not an answers file")
    report = tmp_path / "report.csv"
    run = cli("grade", tmp_path, "--report", report)
    assert run.returncode == 2, run.stderr      # one file unreadable; the table is printed
    lines = {line.split()[0]: line for line in run.stdout.splitlines() if line.strip()}
    assert " 2/2 " in lines["Ada"] and " 0/2 " in lines["Bob"] and " 1/2 " in lines["Cleo"]
    assert "error" in lines["broken"] and "not valid TOML" in lines["broken"]
    assert "1 file could not be read" in run.stderr
    rows = list(csv.DictReader(report.open()))
    status = {(r["student"], r["exercise"]): r["status"] for r in rows}
    assert status[("Bob", "column-torque-number")] == "invalid"
    assert status[("Cleo", "column-torque-number")] == "missing"
    assert status[("broken", "")] == "error"
    as_json = tmp_path / "report.json"
    assert cli("grade", tmp_path / "ada.toml", "--report", as_json).returncode == 0
    data = json.loads(as_json.read_text())
    assert data["students"][0]["total"] == 2 and data["students"][0]["seed"] == "ada"


def test_grade_bad_arguments(cli, tmp_path):
    assert cli("grade", tmp_path).returncode == 2            # empty directory
    (tmp_path / "a.toml").write_text("[answers]\n")
    assert cli("grade", tmp_path, "--report", tmp_path / "r.txt").returncode == 2
    assert cli("grade", tmp_path, "--exercise", "nope").returncode == 2


def test_show_renders_tex_as_readable_unicode(cli):
    shown = cli("exercises", "show", "link2-dK-dtheta2-choice").stdout
    assert "(c₂ s₂ m₂ θ̇₁² ℓ₂²)/6" in shown and "frac" not in shown, shown
    hint = cli("check", "counterbalanced-link2-kinetic-energy", "m2*l2^2*thetadot2^2/7").stdout
    assert "ω_(⊥)² = s₂²θ̇₁² + θ̇₂²" in hint and "frac" not in hint, hint
    load = cli("exercises", "show", "unmodelled-load-torque").stdout
    assert "by how much" not in load and "with its sign" in load


def test_negative_answers_need_no_double_dash(cli):
    value = instance("gravity-torque-number").expected
    assert value < 0
    assert cli("check", "gravity-torque-number", f"{value:.4f}").returncode == 0
    assert cli("check", "link2-gravity-torque", "-m2*g*l2*s2/2").returncode == 0
    # a leading minus with an h in it is still an answer, not -h (help)
    negated = cli("check", "counterbalanced-link2-kinetic-energy",
                  "-" + RIGHT_K2.replace("m2*", "m2*(", 1) + ")")
    assert negated.returncode == 1 and "the sign is wrong" in negated.stdout
    seeded = instance("gravity-torque-number", "ada").expected
    assert cli("check", "gravity-torque-number", f"{seeded:.4f}", "--seed", "ada"
               ).returncode == 0


def test_feedback_echoes_what_was_read(cli):
    run = cli("check", "link2-kinetic-energy-number", "1 kJ")
    assert "read 1000 J from 1 kJ" in run.stdout
