"""Grading a class: one answers file per student, read without executing anything.

Answer files (documented in ``chain3dof grade --help``):

* TOML or JSON: optional ``student`` and ``seed``, and a table ``answers`` of id -> answer::

      student = "Ada Lovelace"
      seed = "ada42"
      [answers]
      link2-kinetic-energy = "m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/6"
      column-torque-number = "0.0098 N m"

* an executed notebook (``.ipynb``): its code cells are *parsed* (never run) for the calls the
  notebook front end uses, ``check("ID", ANSWER)`` or ``check("ID", ANSWER, seed="S")``, where
  ANSWER is a string (or number) literal or a name assigned a literal earlier in the notebook;
  a top-level ``student = "..."`` or ``seed = "..."`` is read too.  The last check of an id wins.

A file that cannot be read becomes an error row; the others are graded.
"""

import ast
import json
from dataclasses import dataclass, field
from pathlib import Path

from .bank import exercise as find_exercise
from .checking import evaluate_answer
from ..errors import UserError

SUFFIXES = (".toml", ".json", ".ipynb")


class AnswersError(UserError):
    """An answers file that cannot be read (reported as that student's error row)."""


@dataclass
class Submission:
    path: str
    student: str
    seed: object = None
    answers: dict = field(default_factory=dict)
    error: str = ""
    seeds: dict = field(default_factory=dict)   # per exercise, from check(..., seed=...)


def answer_files(paths):
    """The files to grade: files as given, directories expanded to their answer files."""
    found = []
    for item in paths:
        p = Path(item)
        if p.is_dir():
            found += sorted(f for f in p.iterdir() if f.suffix in SUFFIXES and f.is_file())
        else:
            found.append(p)
    return found


def _table(data, path):
    if not isinstance(data, dict) or not isinstance(data.get("answers"), dict):
        raise AnswersError("needs a table 'answers' of exercise id -> answer")
    answers = {}
    for key, value in data["answers"].items():
        if not isinstance(value, (str, int, float)) or isinstance(value, bool):
            raise AnswersError(f"the answer to {key} must be text or a number")
        answers[str(key)] = str(value)
    seed = data.get("seed")
    return Submission(str(path), str(data.get("student") or path.stem),
                      None if seed is None else str(seed), answers)


def _literal(node, names):
    if isinstance(node, ast.Constant) and isinstance(node.value, (str, int, float)) \
            and not isinstance(node.value, bool):
        return str(node.value)
    if isinstance(node, ast.Name) and node.id in names:
        return names[node.id]
    return None


def _notebook(data, path):
    if not isinstance(data, dict) or not isinstance(data.get("cells"), list):
        raise AnswersError("is not a Jupyter notebook (no cells)")
    names, answers, seeds = {}, {}, {}
    for cell in data["cells"]:
        if not isinstance(cell, dict) or cell.get("cell_type") != "code":
            continue
        source = cell.get("source", "")
        source = "".join(source) if isinstance(source, list) else str(source)
        try:
            tree = ast.parse(source)
        except SyntaxError:
            continue  # magics or a broken cell: nothing to read in it
        for node in ast.walk(tree):
            if isinstance(node, ast.Assign) and len(node.targets) == 1 \
                    and isinstance(node.targets[0], ast.Name):
                value = _literal(node.value, names)
                if value is not None:
                    names[node.targets[0].id] = value
            if isinstance(node, ast.Call) and len(node.args) >= 2 and (
                    getattr(node.func, "id", None) == "check"
                    or getattr(node.func, "attr", None) == "check"):
                exercise_id, answer = (_literal(a, names) for a in node.args[:2])
                if exercise_id is None or answer is None:
                    continue
                answers[exercise_id] = answer
                for kw in node.keywords:
                    if kw.arg == "seed":
                        seeds[exercise_id] = _literal(kw.value, names)
    if not answers:
        raise AnswersError('has no check("ID", answer) calls with literal answers')
    return Submission(str(path), names.get("student", path.stem), names.get("seed"), answers,
                      seeds=seeds)


def read_answers(path):
    """A :class:`Submission` from one answers file, or one with ``error`` set."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        return Submission(str(path), path.stem, error=f"cannot read: {error}")
    try:
        if path.suffix == ".toml":
            try:
                import tomllib
            except ModuleNotFoundError:  # Python 3.10
                import tomli as tomllib
            try:
                return _table(tomllib.loads(text), path)
            except tomllib.TOMLDecodeError as error:
                raise AnswersError(f"is not valid TOML: {error}") from None
        try:
            data = json.loads(text)
        except json.JSONDecodeError as error:
            raise AnswersError(f"is not valid JSON: {error}") from None
        if path.suffix == ".ipynb":
            return _notebook(data, path)
        return _table(data, path)
    except AnswersError as error:
        return Submission(str(path), path.stem, error=f"{path.name} {error}")


@dataclass
class Graded:
    submission: Submission
    results: dict          # exercise id -> (status, feedback)

    @property
    def score(self):
        return sum(status == "correct" for status, _ in self.results.values())


def grade(paths, exercise_ids=None):
    """(exercise ids, [Graded]) for the answer files at ``paths``; the ids are those given,
    else every id some student answered (in the bank's order)."""
    submissions = [read_answers(p) for p in answer_files(paths)]
    if exercise_ids is None:
        from .bank import exercises

        answered = {i for s in submissions for i in s.answers}
        known = [e.id for e in exercises() if e.id in answered]
        exercise_ids = known + sorted(answered - set(known))
    graded = []
    for s in submissions:
        results = {}
        if not s.error:
            for exercise_id in exercise_ids:
                results[exercise_id] = _one(s, exercise_id)
        graded.append(Graded(s, results))
    return list(exercise_ids), graded


def _one(submission, exercise_id):
    if exercise_id not in submission.answers:
        return "missing", ""
    try:
        find_exercise(exercise_id)
    except KeyError as error:
        return "error", str(error.args[0])
    seed = submission.seeds.get(exercise_id) or submission.seed
    result = evaluate_answer(exercise_id, submission.answers[exercise_id], seed)
    return result.status, result.feedback[0] if result.feedback else ""


MARKS = {"correct": "✓", "wrong": "✗", "invalid": "?", "missing": "·", "error": "!"}


def score_table(exercise_ids, graded):
    """The teacher's table: one line per student, one mark per exercise."""
    width = max([len("student"), *(len(g.submission.student) for g in graded)])
    lines = [f"{'student':<{width}}  score  " + " ".join(f"{i + 1:>2}" for i in
                                                      range(len(exercise_ids)))]
    for g in graded:
        s = g.submission
        if s.error:
            lines.append(f"{s.student:<{width}}  error  {s.error}")
            continue
        marks = " ".join(f"{MARKS[g.results[i][0]]:>2}" for i in exercise_ids)
        lines.append(f"{s.student:<{width}}  {g.score:>2}/{len(exercise_ids):<2}  {marks}")
    lines.append("")
    lines += [f"{i + 1:>3}  {e}" for i, e in enumerate(exercise_ids)]
    lines.append("  ✓ correct  ✗ wrong  ? unreadable answer  · not answered  ! unknown exercise")
    return "\n".join(lines) + "\n"


def report_rows(exercise_ids, graded):
    """One row per (student, exercise), and one error row per unreadable file."""
    rows = []
    for g in graded:
        s = g.submission
        base = {"student": s.student, "file": s.path, "seed": s.seed or ""}
        if s.error:
            rows.append({**base, "exercise": "", "status": "error", "feedback": s.error,
                         "score": "", "total": len(exercise_ids)})
            continue
        for exercise_id in exercise_ids:
            status, feedback = g.results[exercise_id]
            rows.append({**base, "exercise": exercise_id, "status": status,
                         "feedback": feedback, "score": g.score, "total": len(exercise_ids)})
    return rows


def write_report(path, exercise_ids, graded):
    """CSV (one row per student and exercise) or JSON (per student), by the file's suffix."""
    path = Path(path)
    if path.suffix == ".json":
        data = {"exercises": exercise_ids, "students": [
            {"student": g.submission.student, "file": g.submission.path,
             "seed": g.submission.seed, "error": g.submission.error or None,
             "score": None if g.submission.error else g.score, "total": len(exercise_ids),
             "results": [{"exercise": i, "status": st, "feedback": fb}
                         for i, (st, fb) in g.results.items()]}
            for g in graded]}
        path.write_text(json.dumps(data, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
        return
    import csv

    rows = report_rows(exercise_ids, graded)
    with open(path, "w", newline="", encoding="utf-8") as handle:
        writer = csv.DictWriter(handle, fieldnames=["student", "file", "seed", "exercise",
                                                    "status", "feedback", "score", "total"])
        writer.writeheader()
        writer.writerows(rows)
