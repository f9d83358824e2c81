"""Grading a class as a teacher meets it: hostile files never lose a good student, totals are
out of an assignment and depend on nothing but the student's own file, the gradebook
round-trips through csv, and a notebook is graded as it showed its checks."""

import csv
import json
import os

import pytest

from chain3dof_cli.exercises import instance
from chain3dof_cli.exercises.checking import reference_text

from expression_answers import RIGHT_K2


def _notebook(cells, outputs=None):
    return json.dumps({"nbformat": 4, "nbformat_minor": 5, "metadata": {}, "cells": [
        {"cell_type": "code", "id": f"c{n}", "metadata": {}, "outputs": (outputs or {}).get(n, []),
         "execution_count": None, "source": source} for n, source in enumerate(cells)]})


def _good_students(folder):
    ada = instance("column-torque-number", "ada")
    (folder / "ada.toml").write_text(
        'student = "Ada"\nseed = "ada"\n[answers]\n'
        f'counterbalanced-link2-kinetic-energy = "{RIGHT_K2}"\n'
        f'column-torque-number = "{reference_text(ada)}"\n')
    (folder / "nested" / "deeper").mkdir(parents=True)
    (folder / "nested" / "deeper" / "bob.json").write_text(json.dumps(
        {"student": "Bob", "answers": {"counterbalanced-link2-kinetic-energy": RIGHT_K2,
                                       "column-torque-number": "1 N m"}}))


def _hostile(folder):
    (folder / "deep.json").write_text("[" * 100_000 + "]" * 100_000)
    (folder / "digits.json").write_text('{"answers": {"a": 1' + "1" * 5000 + "}}")
    (folder / "digits.toml").write_text("[answers]\na = 1" + "1" * 5000 + "\n")
    (folder / "deep.toml").write_text("a = " + "[" * 1000 + "]" * 1000 + "\n")
    (folder / "dotted.toml").write_text("[" + ".".join(["a"] * 1000) + "]\nb = 1\n")
    (folder / "ints.ipynb").write_text(_notebook([[1, 2, 3]]))
    (folder / "minus.ipynb").write_text(_notebook(["-" * 100_000 + "1"]))
    (folder / "adds.ipynb").write_text(_notebook(["+".join(["1"] * 200_000)]))
    (folder / "short-deep.ipynb").write_text(_notebook(["-" * 19_000 + "1"]))
    (folder / "notjson.json").write_text("{nope")
    (folder / "latin1.toml").write_bytes("student = 'Zoë'\n".encode("latin-1"))
    (folder / "big.json").write_text(" " * (2 * 1024 * 1024))
    os.mkfifo(folder / "fifo.json")
    os.symlink("/dev/zero", folder / "zero.toml")
    (folder / "notes.txt").write_text("not an answers file")
    (folder / ".hidden").mkdir()
    (folder / ".hidden" / "x.toml").write_text("[answers]\n")


def test_hostile_files_never_lose_a_good_student(cli, tmp_path):
    _good_students(tmp_path)
    _hostile(tmp_path)
    gradebook = tmp_path / "out" / "book.csv"
    gradebook.parent.mkdir()
    run = cli("grade", tmp_path, "/dev/zero", tmp_path / "absent.toml",
              "--gradebook", gradebook)
    assert run.returncode == 2 and "Traceback" not in run.stderr, run.stderr
    lines = {line.split()[0]: line for line in run.stdout.splitlines() if line.strip()}
    assert " 2/2 " in lines["Ada"] and " 1/2 " in lines["Bob"], run.stdout
    for name in ("deep", "digits", "dotted", "notjson", "latin1", "big", "fifo", "zero",
                 "absent"):
        assert "error" in lines[name], (name, run.stdout)
    for name in ("ints", "minus", "adds", "short-deep"):   # notebooks with one bad cell
        assert "error" in lines[name] or "not read" in run.stdout, (name, run.stdout)
    assert "x" not in lines and "notes.txt" not in run.stdout
    rows = {r["student"]: r for r in csv.DictReader(gradebook.open(newline=""))}
    assert rows["Ada"]["total"] == "2" and rows["Bob"]["total"] == "1"
    assert rows["fifo"]["total"] == "" and "not a regular file" in rows["fifo"]["notes"]


def test_a_path_that_does_not_exist_or_nothing_readable_exits_2(cli, tmp_path):
    (tmp_path / "broken.toml").write_text("answers = [unclosed\n")
    run = cli("grade", tmp_path)
    assert run.returncode == 2 and "broken" in run.stdout
    missing = cli("grade", tmp_path / "broken.toml", tmp_path / "nobody.toml")
    assert missing.returncode == 2 and "not found" in missing.stdout


ASSIGNMENT = """title = "Homework 3"
[exercises]
counterbalanced-link2-kinetic-energy = 2
column-torque-number = 1
link2-own-inertia = 1
"""


def _totals(cli, folder, *extra):
    run = cli("grade", "--assignment", folder / "hw3.toml", folder / "class",
              "--gradebook", folder / "book.csv", *extra)
    return run, {r["student"]: r for r in csv.DictReader((folder / "book.csv").open())}


def test_totals_are_out_of_the_assignment_and_independent_of_other_files(cli, tmp_path):
    (tmp_path / "hw3.toml").write_text(ASSIGNMENT)
    (tmp_path / "class").mkdir()
    _good_students(tmp_path / "class")
    run, before = _totals(cli, tmp_path)
    assert run.returncode == 0, run.stderr
    assert before["Ada"]["total"] == "3" and before["Ada"]["maximum"] == "4"
    assert before["Ada"]["percent"] == "75.0"
    assert before["Ada"]["counterbalanced-link2-kinetic-energy"] == "2"
    (tmp_path / "class" / "cleo.toml").write_text(
        'student = "Cleo"\n[answers]\nlink2-kinetc-energy = "1"\nlink2-own-inertia = "m2*l2^2/3"'
        '\ntorques-vector = "[1, 2, 3]"\n')
    run, after = _totals(cli, tmp_path)
    for name in ("Ada", "Bob"):
        assert {k: v for k, v in after[name].items()} == before[name], name
    assert after["Cleo"]["total"] == "1" and "link2-kinetc-energy" in after["Cleo"]["notes"]
    assert "unknown exercise ids, not counted: link2-kinetc-energy" in run.stdout


def test_the_gradebook_round_trips_and_neutralises_formulas(cli, tmp_path):
    (tmp_path / "hw3.toml").write_text(ASSIGNMENT)
    (tmp_path / "class").mkdir()
    names = ['=HYPERLINK("http://evil", "x")', "+1", "-2", "@SUM(A1)", "\tTab", "\rCR",
             'Zoë "quoted", with comma']
    for n, name in enumerate(names):
        (tmp_path / "class" / f"s{n}.json").write_text(json.dumps(
            {"student": name, "seed": "=1+1", "answers": {"link2-own-inertia": "m2*l2^2/3"}}))
    run, rows = _totals(cli, tmp_path, "--report", tmp_path / "long.csv")
    assert run.returncode == 0, run.stderr
    read = list(csv.DictReader((tmp_path / "book.csv").open(newline="")))
    assert len(read) == len(names)
    for row, name in zip(read, names):
        shown = row["student"]
        assert shown.lstrip("'") == name.strip() and not shown.startswith(("=", "+", "-", "@", "\t",
                                                                   "\r")), shown
        assert row["seed"] == "'=1+1" and row["total"] == "1" and row["maximum"] == "4"
    for row in csv.DictReader((tmp_path / "long.csv").open(newline="")):
        assert not row["student"].startswith(("=", "+", "-", "@", "\t", "\r"))
    assert not list(tmp_path.glob("*.part")) and not list(tmp_path.glob(".*.part"))


def test_an_assignment_with_an_unknown_id_is_refused(cli, tmp_path):
    (tmp_path / "hw.toml").write_text("[exercises]\nnot-an-exercise = 1\n")
    (tmp_path / "a.toml").write_text("[answers]\n")
    run = cli("grade", "--assignment", tmp_path / "hw.toml", tmp_path / "a.toml")
    assert run.returncode == 2 and "not-an-exercise" in run.stderr


NOTEBOOK_CELLS = [
    "from chain3dof_cli.exercises import check\nstudent = 'Nia'\nseed = 'nia'",
    # a computed answer: the notebook's own sympy expression, and a number it computed
    "import sympy as sp\nfrom chain3dof_cli.symbolic.kinematics import m2, l2, theta, "
    "theta_dot\nk2 = 7*m2*l2**2*(theta_dot[0]**2*sp.sin(theta[1])**2 + theta_dot[1]**2)/96\n"
    "check('counterbalanced-link2-kinetic-energy', k2)",
    "from chain3dof_cli.exercises import instance\n"
    "tau = instance('column-torque-number', seed).expected * 1.0\n"
    "check('column-torque-number', tau)",
    "check('link2-own-inertia', m2*l2**2/12)",   # a wrong computed answer
]


def test_a_notebook_is_graded_as_it_showed_its_checks(cli, tmp_path):
    import nbformat
    from nbclient import NotebookClient

    notebook = nbformat.reads(_notebook(NOTEBOOK_CELLS), as_version=4)
    NotebookClient(notebook, timeout=300, kernel_name="python3").execute()
    path = tmp_path / "nia.ipynb"
    nbformat.write(notebook, path)
    shown = [o["data"]["text/plain"] for c in notebook.cells for o in c.get("outputs", [])
             if "data" in o and "application/vnd.chain3dof.check+json" in o["data"]]
    assert [s[0] for s in shown] == ["✓", "✓", "✗"], shown
    (tmp_path / "hw.toml").write_text(ASSIGNMENT)
    run = cli("grade", "--assignment", tmp_path / "hw.toml", path)
    line = next(l for l in run.stdout.splitlines() if l.startswith("Nia"))
    assert " 3/4 " in line and line.split()[-3:] == ["✓", "✓", "✗"], run.stdout
    # the same notebook never run: literal answers graded from the code, computed ones named
    (tmp_path / "never.ipynb").write_text(_notebook(NOTEBOOK_CELLS))
    never = cli("grade", "--assignment", tmp_path / "hw.toml", tmp_path / "never.ipynb")
    assert "never run" in never.stdout and "computed in the notebook" not in never.stdout
    report = tmp_path / "r.csv"
    cli("grade", "--assignment", tmp_path / "hw.toml", tmp_path / "never.ipynb",
        "--report", report)
    status = {r["exercise"]: (r["status"], r["feedback"]) for r in csv.DictReader(report.open())}
    assert status["counterbalanced-link2-kinetic-energy"][0] == "error"
    assert "run the notebook" in status["counterbalanced-link2-kinetic-energy"][1]


def test_notebook_check_reads_the_notebooks_seed_like_grade():
    from chain3dof_cli.exercises import check

    seed = "ada"  # noqa: F841 - read by check() from this frame, as grade reads a notebook
    ada = instance("column-torque-number", "ada")
    assert check("column-torque-number", reference_text(ada)).correct
    assert check("column-torque-number", reference_text(ada)).seed == "ada"


def test_an_assignment_listing_ids_takes_the_banks_points(tmp_path):
    from chain3dof_cli.exercises import exercise
    from chain3dof_cli.exercises.grading import read_assignment

    (tmp_path / "hw.toml").write_text('exercises = ["offset-I11", "link2-own-inertia"]\n'
                                      'seeds = "student"\n')
    hw = read_assignment(tmp_path / "hw.toml")
    assert exercise("offset-I11").points == 2 and hw.maximum == 3 and hw.seeds == "student"
    (tmp_path / "bad.toml").write_text('seeds = "sometimes"\n[exercises]\noffset-I11 = 1\n')
    with pytest.raises(Exception, match="seeds must be one of"):
        read_assignment(tmp_path / "bad.toml")


def test_unreadable_answers_and_records_are_rows_not_silence(cli, tmp_path):
    (tmp_path / "vec.json").write_text(json.dumps({"student": "Vi", "answers": {
        "link2-center-of-mass": ["l2*s2*c1/2", "l2*s2*s1/2", "l2*c2/2"],
        "counterbalanced-link2-kinetic-energy": {"not": "an answer"}}}))
    record = {"application/vnd.chain3dof.check+json": {"exercise": 3, "answer": None},
              "text/plain": "✓ correct"}
    (tmp_path / "odd.ipynb").write_text(_notebook(
        ["check('link2-own-inertia', 'm2*l2^2/3')", "check('x', y)"],
        outputs={1: [{"output_type": "display_data", "metadata": {}, "data": record}]}))
    report = tmp_path / "r.csv"
    run = cli("grade", tmp_path, "--exercise", "link2-center-of-mass", "--exercise",
              "counterbalanced-link2-kinetic-energy", "--exercise", "link2-own-inertia",
              "--report", report)
    assert run.returncode == 0, run.stderr
    rows = {(r["student"], r["exercise"]): r for r in csv.DictReader(report.open())}
    assert rows[("Vi", "link2-center-of-mass")]["status"] == "correct"
    assert rows[("Vi", "counterbalanced-link2-kinetic-energy")]["status"] == "error"
    assert rows[("odd", "link2-own-inertia")]["status"] == "correct"
    assert "check record that cannot be read" in rows[("odd", "link2-own-inertia")]["notes"]
