"""Grading a class: one answers file per student, read within bounds, never executed, and no
student lost.

Answer files (documented in ``chain3dof grade --help``):

* TOML or JSON: optional ``student`` and ``seed``, and a table ``answers`` of id -> answer::

      student = "Ada Lovelace"
      seed = "ada42"
      [answers]
      counterbalanced-link2-kinetic-energy = "7*m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/96"
      column-torque-number = "0.0098 N m"

  The static site's "Download my answers" button writes exactly this, as JSON, with a
  table ``seeds`` of id -> the seed that answer was given under: null where the page kept
  the book's numbers (no seed typed, or an exercise the page cannot compute), so each
  answer is graded against the numbers the student saw.

* a saved notebook (``.ipynb``): each ``check(...)`` that ran recorded what it checked in its
  cell's output (:data:`RECORD`: the exercise, the answer as text, the seed), and ``grade``
  re-checks exactly that, computed answers included; the last run of an id wins.  Calls that
  never ran are read from the code (never run): ``check("ID", ANSWER)`` with ANSWER a literal
  or a name assigned one; a computed answer that never ran is an error for that exercise.

Every file that cannot be read (missing, not a regular file, too large, too deep, a number of
too many digits, not UTF-8, not TOML/JSON), every answer or cell that cannot be read, becomes a
row that says so; the others are graded.  Totals are out of an :class:`Assignment` (a TOML of
exercises and their points), so a student's total depends on nothing but their own file.
"""

import ast
import os
from dataclasses import dataclass, field
from pathlib import Path

from .. import files
from ..errors import UserError
from .bank import exercise as find_exercise
from .checking import RECORD, evaluate_answer

SUFFIXES = (".toml", ".json", ".ipynb")
MAX_NOTEBOOK = 32 * files.MIB
#: Brackets counted in a notebook's text, strings included (the format itself nests ~7 deep).
NOTEBOOK_DEPTH = 100
MAX_CELL = 20_000          # characters of one code cell read for check() calls
SEED_MODES = ("file", "student", "none")


class AnswersError(UserError):
    """An answers file that cannot be read (reported as that student's error row).

    >>> import tempfile, pathlib
    >>> answers = pathlib.Path(tempfile.mkdtemp()) / "cy.json"
    >>> _ = answers.write_text('{"answers": ["[2.70, -41.73, -13.96]"]}')
    >>> print(read_answers(answers).error)
    cy.json needs a table 'answers' of exercise id -> answer
    """


class AssignmentError(UserError):
    """An assignment file that does not describe an assignment (the teacher's file).

    >>> import tempfile, pathlib
    >>> hw = pathlib.Path(tempfile.mkdtemp()) / "hw.toml"
    >>> _ = hw.write_text("[exercises]\\ntorque-vector = 2\\n")
    >>> read_assignment(hw)     # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.grading.AssignmentError: assignment file .../hw.toml: no exercise 'torque-vector'; did you mean torques-vector?
    """


@dataclass
class Submission:
    """One student's answers file as read: who, their seed, id -> answer text, and what
    could not be read (the whole file: ``error``; one answer: ``unreadable``).

    >>> import tempfile, pathlib
    >>> ada = pathlib.Path(tempfile.mkdtemp()) / "ada.toml"
    >>> _ = ada.write_text('student = "Ada"\\nseed = "ada"\\n[answers]\\n'
    ...                    'torques-vector = "[2.70, -41.73, -13.96] N m"\\n')
    >>> s = read_answers(ada)
    >>> s.student, s.seed, s.answers, s.error
    ('Ada', 'ada', {'torques-vector': '[2.70, -41.73, -13.96] N m'}, '')
    """
    path: str
    student: str
    seed: object = None
    answers: dict = field(default_factory=dict)   # id -> answer text
    error: str = ""                               # the whole file could not be read
    seeds: dict = field(default_factory=dict)     # per exercise, as check() recorded
    book_numbers: set = field(default_factory=set)  # ids answered with the book's numbers
    unreadable: dict = field(default_factory=dict)  # id -> why its answer cannot be read
    problems: list = field(default_factory=list)  # notes: cells, never run, duplicates


@dataclass(frozen=True)
class Assignment:
    """What totals are out of: exercise id -> points, and where seeds come from
    (``file``: each file's ``seed``; ``student``: the student's name; ``none``).

    >>> Assignment({"torques-vector": 2, "load3-torque-number": 1}, "Homework 10").maximum
    3
    """

    points: dict
    title: str = ""
    seeds: str = "file"

    @property
    def maximum(self):
        return sum(self.points.values())


def exercise_points(exercise_id):
    """The points the bank gives an exercise (an assignment may give others).

    >>> exercise_points("torques-vector")
    1
    """
    return find_exercise(exercise_id).points


def read_assignment(path):
    """An :class:`Assignment` from a TOML file::

        title = "Homework 3"
        seeds = "file"                 # optional: file (default), student or none
        [exercises]                    # id = points (or a list of ids: the bank's points)
        counterbalanced-link2-kinetic-energy = 2
        column-torque-number = 1

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> read_assignment(hw)
    Assignment(points={'torques-vector': 2, 'load3-torque-number': 1}, title='Homework 10', seeds='file')
    """
    data = files.load_toml(path, "assignment file")
    listed = data.get("exercises")
    if isinstance(listed, list):
        listed = {str(i): None for i in listed}
    if not isinstance(listed, dict) or not listed:
        raise AssignmentError(f"assignment file {path} needs a table [exercises] of id = points")
    points = {}
    for exercise_id, value in listed.items():
        try:
            default = exercise_points(exercise_id)
        except KeyError as error:
            raise AssignmentError(f"assignment file {path}: {error.args[0]}") from None
        value = default if value is None else value
        if isinstance(value, bool) or not isinstance(value, (int, float)) or value < 0:
            raise AssignmentError(f"assignment file {path}: the points of {exercise_id} must "
                                  "be a number >= 0")
        points[exercise_id] = value
    seeds = str(data.get("seeds", "file"))
    if seeds not in SEED_MODES:
        raise AssignmentError(f"assignment file {path}: seeds must be one of "
                              f"{', '.join(SEED_MODES)}, not {seeds!r}")
    return Assignment(points, str(data.get("title", "")), seeds)


def answer_files(paths):
    """The files to grade: files as given (even missing ones: they become error rows),
    folders walked recursively for answer files (hidden folders skipped, links not
    followed), in a stable order.

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> [p.name for p in answer_files([folder, folder / "missing.toml"])]
    ['ada.toml', 'bob.json', 'hw.toml', 'missing.toml']
    """
    found = []
    for item in paths:
        p = Path(item)
        if not p.is_dir():
            found.append(p)
            continue
        for folder, subfolders, names in os.walk(p):
            subfolders[:] = sorted(d for d in subfolders if not d.startswith("."))
            found += [Path(folder) / n for n in sorted(names)
                      if Path(n).suffix in SUFFIXES and not n.startswith(".")]
    return found


def _answer_text(value, nested=False):
    """An answer as text: a string, a number, or a list of them (a vector); else None."""
    if isinstance(value, str):
        return value
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return repr(value)
    if isinstance(value, list) and value and not nested:
        parts = [_answer_text(v, nested=True) for v in value]
        return None if None in parts else "[" + ", ".join(parts) + "]"
    return None


def _table(data, path):
    if not isinstance(data, dict) or not isinstance(data.get("answers"), dict):
        raise AnswersError("needs a table 'answers' of exercise id -> answer")
    s = Submission(str(path), _name(data.get("student"), path), _seed(data.get("seed")))
    seeds = data.get("seeds") if isinstance(data.get("seeds"), dict) else {}
    for key, value in seeds.items():
        if value is None:
            s.book_numbers.add(str(key))
        elif _seed(value) is not None:
            s.seeds[str(key)] = _seed(value)
    for key, value in data["answers"].items():
        text = _answer_text(value)
        if text is None:
            s.unreadable[str(key)] = "the answer must be text, a number or a list of them"
        else:
            s.answers[str(key)] = text
    return s


def _name(value, path):
    return value.strip() if isinstance(value, str) and value.strip() else path.stem


def _seed(value):
    if value is None or isinstance(value, (dict, list, bool)):
        return None
    return str(value)


def _literal(node, names):
    if isinstance(node, ast.Constant) and isinstance(node.value, (str, int, float)) \
            and not isinstance(node.value, bool):
        return str(node.value)
    if isinstance(node, ast.Name) and node.id in names:
        return names[node.id]
    return None


def _cell_source(cell):
    source = cell.get("source", "")
    if isinstance(source, list) and all(isinstance(line, str) for line in source):
        source = "".join(source)
    if not isinstance(source, str):
        raise AnswersError("its source is not text")
    if len(source) > MAX_CELL:
        raise AnswersError(f"it is longer than {MAX_CELL} characters")
    try:
        return ast.parse(source)
    except SyntaxError:
        return None  # magics or a broken cell: nothing to read in it
    except (RecursionError, MemoryError, ValueError):
        raise AnswersError("it is nested too deeply to read") from None


def _is_check(node):
    return isinstance(node, ast.Call) and (getattr(node.func, "id", None) == "check"
                                           or getattr(node.func, "attr", None) == "check")


def _from_source(tree, names, calls):
    """Top-level literal assignments into ``names``; check(...) calls into ``calls``
    (id -> (answer text, or None when the answer is computed; the seed= given, if any))."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign) and len(node.targets) == 1 \
                and isinstance(node.targets[0], ast.Name):
            value = _literal(node.value, names)
            if value is not None:
                names[node.targets[0].id] = value
        if _is_check(node) and node.args:
            exercise_id = _literal(node.args[0], names)
            if exercise_id is not None:
                answer = _literal(node.args[1], names) if len(node.args) > 1 else None
                seed = [_literal(k.value, names) for k in node.keywords if k.arg == "seed"]
                calls[exercise_id] = (answer, seed[0] if seed else None)


def _records(cell, number, problems):
    """The check records in a cell's outputs: dicts with exercise, answer, seed; a record
    that cannot be read is noted in ``problems``."""
    outputs = cell.get("outputs")
    found = []
    for output in outputs if isinstance(outputs, list) else ():
        data = output.get("data") if isinstance(output, dict) else None
        if not isinstance(data, dict) or RECORD not in data:
            continue
        record = data[RECORD]
        if isinstance(record, dict) and isinstance(record.get("exercise"), str) \
                and isinstance(record.get("answer"), str):
            found.append(record)
        else:
            problems.append(f"cell {number}: a check record that cannot be read")
    return found


def _notebook(data, path):
    if not isinstance(data, dict) or not isinstance(data.get("cells"), list):
        raise AnswersError("is not a Jupyter notebook (no cells)")
    names, calls, recorded, problems = {}, {}, [], []
    for number, cell in enumerate(data["cells"], 1):
        if not isinstance(cell, dict) or cell.get("cell_type") != "code":
            continue
        try:
            tree = _cell_source(cell)
        except AnswersError as error:
            problems.append(f"cell {number} not read: {error}")
            continue
        if tree is not None:
            _from_source(tree, names, calls)
        count = cell.get("execution_count")
        order = count if isinstance(count, int) and not isinstance(count, bool) else 0
        recorded += [(order, number, r) for r in _records(cell, number, problems)]
    s = Submission(str(path), names.get("student") or path.stem, names.get("seed"),
                   problems=problems)
    for _order, _number, record in sorted(recorded, key=lambda r: (r[0], r[1])):
        s.answers[record["exercise"]] = record["answer"]
        s.seeds[record["exercise"]] = _seed(record.get("seed"))
        if isinstance(record.get("student"), str) and record["student"].strip():
            s.student = record["student"].strip()
    if not recorded and calls:
        problems.append("the notebook was never run (no recorded checks): graded from its code")
    for exercise_id, (answer, seed) in calls.items():
        if exercise_id in s.answers:
            continue
        if answer is None:
            s.unreadable[exercise_id] = ("the answer is computed in the notebook but its "
                                         "check never ran: run the notebook and save it")
        else:
            s.answers[exercise_id] = answer
            s.seeds[exercise_id] = seed
    if not s.answers and not s.unreadable:
        raise AnswersError("has no check(\"ID\", answer) calls"
                           + "".join(f"; {p}" for p in problems))
    return s


def read_answers(path):
    """A :class:`Submission` from one answers file, or one with ``error`` set.

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> bob = read_answers(folder / "bob.json")
    >>> bob.student, bob.answers
    ('Bob', {'torques-vector': '[2.63, -41.73, -13.96]'})
    >>> print(read_answers(folder / "cy.toml").error)     # doctest: +ELLIPSIS
    answers file not found: .../cy.toml

    The static site's download says which seed each answer was given under (null: the
    book's numbers), and grading uses it:

    >>> site = folder / "dee.json"
    >>> _ = site.write_text('{"student": "Dee", "seed": "dee", "answers": {"torques-vector": '
    ...                     '"[1, 2, 3]", "column-torque-number": "0.157"}, "seeds": '
    ...                     '{"torques-vector": "dee", "column-torque-number": null}}')
    >>> dee = read_answers(site)
    >>> dee.seeds, dee.book_numbers
    ({'torques-vector': 'dee'}, {'column-torque-number'})
    >>> _seed_for(dee, "column-torque-number", Assignment({})), _seed_for(dee, "torques-vector", Assignment({}))
    (None, 'dee')
    """
    path = Path(path)
    try:
        if path.suffix == ".toml":
            return _table(files.load_toml(path, "answers file"), path)
        if path.suffix == ".ipynb":
            return _notebook(files.load_json(path, "notebook", limit=MAX_NOTEBOOK,
                                             depth=NOTEBOOK_DEPTH), path)
        return _table(files.load_json(path, "answers file"), path)
    except files.FileError as error:
        return Submission(str(path), path.stem, error=str(error))
    except AnswersError as error:
        return Submission(str(path), path.stem, error=f"{path.name} {error}")


@dataclass
class Graded:
    """One student's grades: id -> (status, feedback) and id -> points earned, out of
    ``maximum``; ``score`` counts the correct answers.

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> assignment, graded = grade([folder / "ada.toml", folder / "bob.json"],
    ...                            assignment=read_assignment(hw))
    >>> ada, bob = graded
    >>> ada.results["torques-vector"], ada.total, ada.maximum, round(ada.percent, 1)
    (('correct', ''), 2, 3, 66.7)
    >>> print(bob.results["torques-vector"][1])
    The offsets are missing: this arm has $\\delta_2 = 0.12$ m and $\\delta_3 = 0.06$ m.
    """
    submission: Submission
    results: dict          # exercise id -> (status, feedback)
    points: dict           # exercise id -> points earned
    maximum: float
    unknown: tuple = ()    # ids answered that the bank does not know (reported, not counted)

    @property
    def score(self):
        return sum(status == "correct" for status, _ in self.results.values())

    @property
    def total(self):
        return sum(self.points.values())

    @property
    def percent(self):
        return 100.0 * self.total / self.maximum if self.maximum else 0.0


def default_assignment(submissions, exercise_ids=None):
    """Without an assignment file: the given ids (bank points), else every id of the bank
    that some student answered (a total then depends on what the class answered: give an
    assignment to fix it).

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> default_assignment([read_answers(folder / "ada.toml")])
    Assignment(points={'torques-vector': 1}, title='', seeds='file')
    """
    if exercise_ids is None:
        from .bank import exercises

        answered = {i for s in submissions for i in s.answers}
        exercise_ids = [e.id for e in exercises() if e.id in answered]
    return Assignment({i: exercise_points(i) for i in exercise_ids})


def _known(exercise_id):
    try:
        find_exercise(exercise_id)
        return True
    except KeyError:
        return False


def grade(paths, exercise_ids=None, assignment=None):
    """(assignment, [Graded]) for the answer files at ``paths``.

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> assignment, graded = grade([folder / "ada.toml", folder / "bob.json"],
    ...                            assignment=read_assignment(hw))
    >>> [(g.submission.student, g.results["torques-vector"][0], g.total) for g in graded]
    [('Ada', 'correct', 2), ('Bob', 'wrong', 0)]
    """
    submissions = [read_answers(p) for p in answer_files(paths)]
    flag_duplicates(submissions)
    if assignment is None:
        assignment = default_assignment(submissions, exercise_ids)
    graded = []
    for s in submissions:
        results = {} if s.error else {i: _one(s, i, assignment) for i in assignment.points}
        earned = {i: assignment.points[i] if results[i][0] == "correct" else 0
                  for i in results}
        unknown = tuple(sorted(i for i in {*s.answers, *s.unreadable} if not _known(i)))
        if unknown:
            s.problems.append("unknown exercise ids, not counted: " + ", ".join(unknown))
        graded.append(Graded(s, results, earned, assignment.maximum, unknown))
    return assignment, graded


def flag_duplicates(submissions):
    """Two files for one student (the same name, case aside): each is flagged.

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> twice = [read_answers(folder / "ada.toml"), read_answers(folder / "ada.toml")]
    >>> flag_duplicates(twice)
    >>> twice[0].problems     # doctest: +ELLIPSIS
    ['duplicate student: also in .../ada.toml']
    """
    by_name = {}
    for s in submissions:
        if not s.error:   # an unreadable file names no student, only itself
            by_name.setdefault(s.student.casefold(), []).append(s)
    for same in by_name.values():
        for s in same if len(same) > 1 else ():
            others = ", ".join(o.path for o in same if o is not s)
            s.problems.append(f"duplicate student: also in {others}")


def _seed_for(submission, exercise_id, assignment):
    if assignment.seeds == "none":
        return None
    if assignment.seeds == "student":
        return submission.student
    if exercise_id in submission.book_numbers:
        return None
    return submission.seeds.get(exercise_id) or submission.seed


def _one(submission, exercise_id, assignment):
    if exercise_id in submission.unreadable:
        return "error", submission.unreadable[exercise_id]
    if exercise_id not in submission.answers:
        return "missing", ""
    result = evaluate_answer(exercise_id, submission.answers[exercise_id],
                             _seed_for(submission, exercise_id, assignment))
    return result.status, result.feedback[0] if result.feedback else ""


MARKS = {"correct": "✓", "wrong": "✗", "invalid": "?", "undecided": "~", "missing": "·",
         "error": "!"}
LEGEND = ("  ✓ correct  ✗ wrong  ? unreadable answer  ~ could not decide (not counted)  "
          "· not answered  ! answer not read")


def _number(x):
    return f"{x:g}"


def printable(text):
    """``text`` with control characters shown as ``?`` (a name cannot drive the terminal).

    >>> printable("Ada\\x1b[31m")
    'Ada?[31m'
    """
    return "".join("?" if ord(c) < 32 or 127 <= ord(c) < 160 else c for c in text)


def score_table(assignment, graded):
    """The teacher's table: one line per student, one mark per exercise, the points out of
    the assignment's maximum; notes under the student they concern.

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> assignment, graded = grade([folder / "ada.toml", folder / "bob.json"],
    ...                            assignment=read_assignment(hw))
    >>> print(score_table(assignment, graded))     # doctest: +ELLIPSIS
    student  points   1  2
    Ada      2/3      ✓  ·
    Bob      0/3      ✗  ·
    <BLANKLINE>
      1  torques-vector (2 points)
      2  load3-torque-number (1 point)
      ✓ correct  ✗ wrong  ? unreadable answer  ~ could not decide (not counted)  · ...
    <BLANKLINE>
    """
    ids = list(assignment.points)
    width = max([len("student"), *(len(g.submission.student) for g in graded)])
    lines = [f"{'student':<{width}}  points  " + " ".join(f"{i + 1:>2}" for i in
                                                       range(len(ids)))]
    for g in graded:
        s = g.submission
        name = printable(s.student)
        if s.error:
            lines.append(f"{name:<{width}}  error   {printable(s.error)}")
            continue
        marks = " ".join(f"{MARKS[g.results[i][0]]:>2}" for i in ids)
        score = f"{_number(g.total)}/{_number(g.maximum)}"
        lines.append(f"{name:<{width}}  {score:<6}  {marks}")
        lines += [f"{'':<{width}}    note: {printable(p)}" for p in s.problems]
    lines.append("")
    lines += [f"{n:>3}  {i} ({_number(assignment.points[i])} point"
              f"{'' if assignment.points[i] == 1 else 's'})" for n, i in enumerate(ids, 1)]
    lines.append(LEGEND)
    return "\n".join(lines) + "\n"


#: A cell starting with one of these would be run as a formula by a spreadsheet.
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def cell(value):
    """A CSV cell a spreadsheet shows as text, never runs: a leading ``'`` before what would
    start a formula.

    >>> cell('=HYPERLINK("http://x", "y")'), cell("Ada"), cell(3)
    ('\\'=HYPERLINK("http://x", "y")', 'Ada', 3)
    """
    if isinstance(value, str) and value.startswith(FORMULA_STARTS):
        return "'" + value
    return value


def report_rows(assignment, graded):
    """One row per (student, exercise), and one error row per unreadable file.

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> assignment, graded = grade([folder / "ada.toml", folder / "bob.json"],
    ...                            assignment=read_assignment(hw))
    >>> [(r["student"], r["exercise"], r["status"], r["points"]) for r in report_rows(assignment, graded)]
    [('Ada', 'torques-vector', 'correct', 2), ('Ada', 'load3-torque-number', 'missing', 0), ('Bob', 'torques-vector', 'wrong', 0), ('Bob', 'load3-torque-number', 'missing', 0)]
    """
    rows = []
    for g in graded:
        s = g.submission
        base = {"student": s.student, "file": s.path, "seed": s.seed or "",
                "notes": "; ".join(s.problems)}
        if s.error:
            rows.append({**base, "exercise": "", "status": "error", "feedback": s.error,
                         "points": "", "total": "", "maximum": assignment.maximum})
            continue
        for exercise_id, (status, feedback) in g.results.items():
            rows.append({**base, "exercise": exercise_id, "status": status,
                         "feedback": feedback, "points": g.points[exercise_id],
                         "total": g.total, "maximum": g.maximum})
    return rows


REPORT_COLUMNS = ["student", "file", "seed", "exercise", "status", "feedback", "points",
                  "total", "maximum", "notes"]


def _write_csv(path, columns, rows, what):
    import csv

    with files.atomic_write(path, what, newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns)
        writer.writeheader()
        writer.writerows({k: cell(v) for k, v in row.items()} for row in rows)


def write_report(path, assignment, graded):
    """CSV (one row per student and exercise) or JSON (per student), by the file's suffix,
    written atomically.

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> assignment, graded = grade([folder / "ada.toml", folder / "bob.json"],
    ...                            assignment=read_assignment(hw))
    >>> write_report(folder / "report.csv", assignment, graded)
    >>> print((folder / "report.csv").read_text().splitlines()[0])
    student,file,seed,exercise,status,feedback,points,total,maximum,notes
    >>> write_report(folder / "report.json", assignment, graded)
    >>> import json; json.loads((folder / "report.json").read_text())["maximum"]
    3
    """
    import json

    if Path(path).suffix == ".json":
        data = {"title": assignment.title, "points": assignment.points,
                "maximum": assignment.maximum, "students": [
                    {"student": g.submission.student, "file": g.submission.path,
                     "seed": g.submission.seed, "error": g.submission.error or None,
                     "notes": g.submission.problems,
                     "total": None if g.submission.error else g.total,
                     "maximum": g.maximum, "results": [
                         {"exercise": i, "status": st, "feedback": fb, "points": g.points[i]}
                         for i, (st, fb) in g.results.items()]}
                    for g in graded]}
        files.write_text(path, json.dumps(data, indent=2, ensure_ascii=False) + "\n",
                         "report")
        return
    _write_csv(path, REPORT_COLUMNS, report_rows(assignment, graded), "report")


def gradebook_rows(assignment, graded):
    """One row per student: name, seed, the points of each exercise, total, maximum,
    percent, and what went wrong reading the file.

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> assignment, graded = grade([folder / "ada.toml", folder / "bob.json"],
    ...                            assignment=read_assignment(hw))
    >>> [(r["student"], r["torques-vector"], r["total"], r["percent"])
    ...  for r in gradebook_rows(assignment, graded)]
    [('Ada', '2', '2', '66.7'), ('Bob', '0', '0', '0.0')]
    """
    rows = []
    for g in graded:
        s = g.submission
        row = {"student": s.student, "seed": s.seed or "", "file": s.path}
        row.update({i: "" if s.error else _number(g.points[i]) for i in assignment.points})
        row.update(total="" if s.error else _number(g.total), maximum=_number(g.maximum),
                   percent="" if s.error else f"{g.percent:.1f}",
                   notes="; ".join(([s.error] if s.error else []) + s.problems))
        rows.append(row)
    return rows


def write_gradebook(path, assignment, graded):
    """The gradebook CSV, one row per student (see :func:`gradebook_rows`), atomically.

    With the class of :func:`_example_class` (Ada right, Bob without the offsets, a homework
    out of 3):

    >>> folder, hw = _example_class()
    >>> assignment, graded = grade([folder / "ada.toml", folder / "bob.json"],
    ...                            assignment=read_assignment(hw))
    >>> write_gradebook(folder / "gradebook.csv", assignment, graded)
    >>> print((folder / "gradebook.csv").read_text().splitlines()[0])
    student,seed,file,torques-vector,load3-torque-number,total,maximum,percent,notes
    """
    columns = ["student", "seed", "file", *assignment.points, "total", "maximum", "percent",
               "notes"]
    _write_csv(path, columns, gradebook_rows(assignment, graded), "gradebook")


def _example_class():
    """A folder holding the class this module's examples grade, and its homework file.

    Two students answer ``torques-vector`` (the arm with offsets and loads, seed ``ada``:
    (2.698, -41.732, -13.958) N m): Ada rightly, Bob with the offsets forgotten.  The homework
    counts ``torques-vector`` 2 points and ``load3-torque-number`` 1, so it is out of 3.

    >>> folder, hw = _example_class()
    >>> sorted(p.name for p in folder.iterdir()), hw.name
    (['ada.toml', 'bob.json', 'hw.toml'], 'hw.toml')
    """
    import tempfile

    folder = Path(tempfile.mkdtemp())
    (folder / "ada.toml").write_text('student = "Ada"\nseed = "ada"\n[answers]\n'
                                     'torques-vector = "[2.70, -41.73, -13.96] N m"\n')
    (folder / "bob.json").write_text('{"student": "Bob", "seed": "ada", "answers": '
                                     '{"torques-vector": "[2.63, -41.73, -13.96]"}}')
    hw = folder / "hw.toml"
    hw.write_text('title = "Homework 10"\n[exercises]\n'
                  'torques-vector = 2\nload3-torque-number = 1\n')
    return folder, hw
