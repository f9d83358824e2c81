"""The terminal front end of the exercises: ``chain3dof exercises list|show``,
``chain3dof check`` and ``chain3dof grade``.  Each parses, calls the checker, and formats."""

from contextlib import contextmanager

import click


@contextmanager
def _bank_errors():
    """An unknown id or a broken bank as one line and exit 2."""
    from ..exercises.bank import BankError

    try:
        yield
    except KeyError as error:
        raise click.BadParameter(str(error.args[0]), param_hint="ID") from None
    except BankError as error:
        raise click.UsageError(f"the exercise bank is broken: {error}") from None


def _instance(exercise_id, seed):
    from ..exercises.bank import instance

    with _bank_errors():
        return instance(exercise_id, seed)


@click.group("exercises")
def exercises():
    """The exercise bank: list the exercises, show one."""


@exercises.command("list")
@click.option("--chapter", type=click.IntRange(1, 99), default=None,
              help="Only the exercises of this chapter.")
def list_exercises(chapter):
    """Every exercise's id, chapter, kind and title."""
    from ..exercises.bank import exercises as bank

    chosen = bank(chapter)
    if not chosen:
        raise click.UsageError(f"no exercises in chapter {chapter}")
    width = max(len(e.id) for e in chosen)
    for e in chosen:
        click.echo(f"{e.chapter:>2}  {e.id:<{width}}  {e.kind:<10}  {e.title}")


@exercises.command("show")
@click.argument("exercise_id", metavar="ID")
@click.option("--seed", default=None, help="Your seed (e.g. student id): your own numbers.")
def show(exercise_id, seed):
    """The prompt of one exercise (with the numbers of your seed)."""
    from ..exercises.render import plain

    inst = _instance(exercise_id, seed)
    ex = inst.exercise
    click.echo(f"{ex.id} (chapter {ex.chapter}, {ex.kind}): {ex.title}\n")
    click.echo(plain(inst.prompt))
    for index, (_key, text) in enumerate(inst.options):
        click.echo(f"  ({chr(ord('a') + index)}) {plain(text)}")
    if ex.unit:
        click.echo(f"\nunit: {ex.unit}")
    click.echo(f'\nanswer with: chain3dof check {ex.id} "ANSWER"'
               + (f" --seed {seed}" if seed else ""))


@click.command("check")
@click.argument("exercise_id", metavar="ID")
@click.argument("answer")
@click.option("--seed", default=None, help="The seed your numbers were drawn with.")
def check(exercise_id, answer, seed):
    """Check ANSWER to exercise ID: exit 0 if right, 1 if wrong, 2 if it cannot be read.

    \b
    Example:
      chain3dof check link2-kinetic-energy "m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/6"
    """
    from ..exercises.checking import evaluate_answer
    from ..exercises.render import plain

    with _bank_errors():
        result = evaluate_answer(exercise_id, answer, seed)
    if result.status == "invalid":
        raise click.UsageError(f"could not read the answer: {result.feedback[0]}")
    click.echo(plain(str(result)))
    return 0 if result.correct else 1


@click.command("grade")
@click.argument("paths", nargs=-1, required=True, type=click.Path())
@click.option("--report", "report_file", type=click.Path(dir_okay=False), default=None,
              help="Also write a report: .csv (a row per student and exercise) or .json.")
@click.option("--exercise", "exercise_ids", multiple=True, metavar="ID",
              help="Grade these exercises (repeatable); default: every one answered.")
@click.option("--chapter", type=click.IntRange(1, 99), default=None,
              help="Grade every exercise of this chapter.")
def grade(paths, report_file, exercise_ids, chapter):
    """Grade answer files (or directories of them): a score table, and a report.

    One file per student; a file that cannot be read is an error row, the rest are graded.

    \b
    TOML (or the same keys in JSON):
      student = "Ada Lovelace"     # optional, default: the file's name
      seed = "ada42"               # optional: the seed the student's numbers used
      [answers]
      link2-kinetic-energy = "m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/6"
      column-torque-number = "0.0098 N m"

    \b
    An executed notebook (.ipynb) is parsed, never run: its answers are the
    calls check("ID", ANSWER) or check("ID", ANSWER, seed="S") in code cells,
    ANSWER a literal or a name assigned a literal earlier; student = "..." and
    seed = "..." assignments are read too. The last check of an id wins.
    """
    from ..exercises.bank import exercises as bank
    from ..exercises.grading import answer_files, grade as grade_files, score_table, write_report

    if report_file is not None and not report_file.endswith((".csv", ".json")):
        raise click.BadParameter("the report must end in .csv or .json", param_hint="--report")
    if not answer_files(paths):
        raise click.UsageError("no answer files (.toml, .json, .ipynb) found")
    ids = list(exercise_ids) or None
    if chapter is not None:
        ids = (ids or []) + [e.id for e in bank(chapter)]
    for exercise_id in ids or ():
        _instance(exercise_id, None)
    ids, graded = grade_files(paths, ids)
    click.echo(score_table(ids, graded), nl=False)
    if report_file is not None:
        write_report(report_file, ids, graded)
    errors = sum(bool(g.submission.error) for g in graded)
    if errors:
        click.echo(f"chain3dof: {errors} file{'s' if errors > 1 else ''} could not be read "
                   "(error rows above)", err=True)

