"""The terminal front end of the exercises: ``chain3dof exercises list|show|solution``,
``chain3dof check`` and ``chain3dof grade``.  Each parses, calls the checker, and formats."""

from contextlib import contextmanager

import click

from .main import command_doctests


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
    """The exercise bank: list the exercises, show one.
    \f
    >>> from click.testing import CliRunner
    >>> print(CliRunner().invoke(exercises, ["list", "--chapter", "4"]).output, end="")
     4  column-kinetic-energy  expression  Kinetic energy of a wider column
     4  column-T11             expression  Spinning up the wider column
     4  column-torque-number   number      Spinning up the column
     4  column-energy-height   choice      Does the height matter?
    """


@exercises.command("list")
@click.option("--chapter", type=click.IntRange(1, 99), default=None,
              help="Only the exercises of this chapter.")
def list_exercises(chapter):
    """Every exercise's id, chapter, kind and title.
    \f
    The second link's chapter (5); a chapter without exercises is a usage error:

    >>> from click.testing import CliRunner
    >>> print(CliRunner().invoke(list_exercises, ["--chapter", "5"]).output, end="")
     5  counterbalanced-link2-kinetic-energy  expression  Kinetic energy of a counterbalanced link 2
     5  link2-center-of-mass                  vector      Where the centre of link 2 is
     5  link2-tip-mass-T12                    expression  τ₁₂ with link 2's mass at its tip
     5  link2-share-number                    number      Link 2's share of actuator 2, in numbers
    >>> CliRunner().invoke(list_exercises, ["--chapter", "99"]).output.splitlines()[-1]
    'Error: no exercises in chapter 99'
    """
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
    """The prompt of one exercise (with the numbers of your seed).
    \f
    The column's torque with the book's numbers, and with the numbers of seed ``ada42``:

    >>> from click.testing import CliRunner
    >>> print(CliRunner().invoke(show, ["column-torque-number"]).output, end="")
    column-torque-number (chapter 4, number): Spinning up the column
    <BLANKLINE>
    The column has m₁ = 10 kg and R = 0.1 m. What torque (N m) does the column
    alone ask of actuator 1 to accelerate at θ̈₁ = 180°/s²?
    <BLANKLINE>
    unit: N m
    <BLANKLINE>
    answer with: chain3dof check column-torque-number "ANSWER"
    >>> seeded = CliRunner().invoke(show, ["column-torque-number", "--seed", "ada42"]).output
    >>> lines = seeded.splitlines()
    >>> print(lines[2], lines[3], lines[-1], sep="\\n")
    The column has m₁ = 10 kg and R = 0.1 m. What torque (N m) does the column
    alone ask of actuator 1 to accelerate at θ̈₁ = 90°/s²?
    answer with: chain3dof check column-torque-number "ANSWER" --seed ada42
    """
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


@exercises.command("solution")
@click.argument("exercise_id", metavar="ID")
@click.option("--seed", default=None, help="Your seed (e.g. student id): your own numbers.")
def solution(exercise_id, seed):
    """The answer to one exercise and its worked solution (with the numbers of your seed).
    \f
    The column's torque for seed ``ada42``: the memo's tau_11, then that student's numbers
    (the same as ``show --seed ada42`` prints) and value:

    >>> from click.testing import CliRunner
    >>> out = CliRunner().invoke(solution, ["column-torque-number", "--seed", "ada42"]).output
    >>> lines = out.splitlines()
    >>> print(*lines[:3], lines[10], lines[11], sep="\\n")
    column-torque-number (chapter 4, number): Spinning up the column
    <BLANKLINE>
    answer: 0.07854 N m
    Put in your numbers in SI units: m₁ = 10 kg, R = 0.1 m and the acceleration in
    rad/s², θ̈₁ = 90·π/180 rad/s². The torque, in N m, is the value
    """
    # not exercises.web: the page's module needs markdown-it, which a plain install lacks
    from ..exercises.render import answer_text, plain
    from ..exercises.solutions import solution_markdown

    inst = _instance(exercise_id, seed)
    ex = inst.exercise
    with _bank_errors():
        text = solution_markdown(ex.id, inst.seed)
    click.echo(f"{ex.id} (chapter {ex.chapter}, {ex.kind}): {ex.title}\n")
    answer = answer_text(inst)   # first, as on the page: the solutions say "the value above"
    if answer is not None:
        click.echo(f"answer: {plain(answer)}\n")
    click.echo(plain(text))


#: ``chain3dof check``'s exit status for each verdict (an unreadable answer is a usage error).
CHECK_STATUS = {"correct": 0, "wrong": 1, "undecided": 3}


class AnswerCommand(click.Command):
    """A command whose words after the options are all positional: ``-14.30``,
    ``-m2*g*l2*s2/2`` or ``-(thetadot1 ...)`` is an answer, never a bundle of short options
    (click would read the ``h`` of ``-thetadot1`` as ``-h``).

    ``chain3dof check gravity-torque-number -14.30 --seed ada``: the negative number is the
    answer, and ``--seed`` is still an option wherever it stands:

    >>> ctx = click.Context(check)
    >>> _ = check.parse_args(ctx, ["gravity-torque-number", "-14.30", "--seed", "ada"])
    >>> ctx.params["answer"], ctx.params["seed"]
    (('-14.30',), 'ada')
    """

    OPTIONS_WITH_VALUE = ("--seed",)
    FLAGS = ("-h", "--help")

    def parse_args(self, ctx, args):
        options, positional = [], []
        words = iter(args)
        for word in words:
            if word == "--":
                positional += list(words)
            elif word in self.OPTIONS_WITH_VALUE:
                options += [word, next(words, "")]
            elif word in self.FLAGS or word.startswith(tuple(f"{o}=" for o in
                                                             self.OPTIONS_WITH_VALUE)):
                options.append(word)
            else:
                positional.append(word)
        return super().parse_args(ctx, [*options, "--", *positional])


@click.command("check", cls=AnswerCommand)
@click.argument("exercise_id", metavar="ID")
@click.argument("answer", nargs=-1, type=click.UNPROCESSED, metavar="ANSWER")
@click.option("--seed", default=None, help="The seed your numbers were drawn with.")
def check(exercise_id, answer, seed):
    """Check ANSWER to exercise ID: exit 0 if right, 1 if wrong, 2 if it cannot be read,
    3 if the exact check cannot decide (simplify the answer and try again).

    A negative answer needs no "--": chain3dof check gravity-torque-number -14.30.

    \b
    Example:
      chain3dof check counterbalanced-link2-kinetic-energy \
          "7*m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/96"
    \f
    The column (10 kg, R = 0.1 m) spun up at 180 deg/s^2 needs m1 R^2/2 * pi = 0.157 N m;
    twice that is the thin shell's inertia, and the feedback says so (exit status 1):

    >>> from click.testing import CliRunner
    >>> def run(*args):
    ...     return CliRunner().invoke(check, list(args), standalone_mode=False)
    >>> right = run("column-torque-number", "0.157")
    >>> right.return_value, right.output
    (0, '✓ correct\\n')
    >>> wrong = run("column-torque-number", "0.314")
    >>> wrong.return_value, wrong.output
    (1, "✗ That uses a thin shell's inertia m₁ R²; the solid cylinder's is m₁ R²/2.\\n")
    """
    from ..exercises.checking import evaluate_answer
    from ..exercises.render import plain

    if not answer:
        raise click.UsageError("give an answer after the exercise id")
    with _bank_errors():
        result = evaluate_answer(exercise_id, " ".join(answer), seed)
    if result.status == "invalid":
        raise click.UsageError(f"could not read the answer: {result.feedback[0]}")
    click.echo(plain(str(result)))
    return CHECK_STATUS[result.status]


@click.command("grade")
@click.argument("paths", nargs=-1, required=True, type=click.Path())
@click.option("--assignment", "assignment_file", type=click.Path(dir_okay=False),
              default=None, help="A TOML of the exercises and their points: what totals "
              "are out of.")
@click.option("--report", "report_file", type=click.Path(dir_okay=False), default=None,
              help="Also write a report: .csv (a row per student and exercise) or .json.")
@click.option("--gradebook", "gradebook_file", type=click.Path(dir_okay=False), default=None,
              help="Also write a gradebook .csv: a row per student, points per exercise, "
              "total, maximum, percent.")
@click.option("--exercise", "exercise_ids", multiple=True, metavar="ID",
              help="Grade these exercises (repeatable); default: every one answered.")
@click.option("--chapter", type=click.IntRange(1, 99), default=None,
              help="Grade every exercise of this chapter.")
def grade(paths, assignment_file, report_file, gradebook_file, exercise_ids, chapter):
    """Grade answer files (or folders of them, walked recursively): a score table, and
    optionally a report and a gradebook.  Exit 0 when every file was read, 2 when one was
    missing or unreadable (its row says why; the others are graded).

    \b
    An assignment (--assignment hw3.toml) fixes what totals are out of:
      title = "Homework 3"
      seeds = "file"      # file (each file's seed, default), student (the name) or none
      [exercises]         # id = points
      counterbalanced-link2-kinetic-energy = 2
      column-torque-number = 1

    \b
    An answers file, TOML (or the same keys in JSON; the book's "Download my answers"
    button writes one):
      student = "Ada Lovelace"     # optional, default: the file's name
      seed = "ada42"               # optional: the seed the student's numbers used
      [answers]
      counterbalanced-link2-kinetic-energy = "7*m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/96"
      column-torque-number = "0.0098 N m"

    \b
    A saved notebook (.ipynb) is never run: grade re-checks what each check(...)
    recorded in its output (computed answers too, with the seed it used); checks
    that never ran are read from the code when their answer is a literal.
    \f
    Ada and Bob answer the column chapter (4) in a folder; Ada is right twice, Bob's torque
    is the thin shell's.  The gradebook has a row per student:

    >>> import pathlib, tempfile
    >>> from click.testing import CliRunner
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     answers = pathlib.Path(folder, "answers")
    ...     answers.mkdir()
    ...     _ = (answers / "ada.toml").write_text('student = "Ada"\\n[answers]\\n'
    ...         'column-torque-number = "0.157 N m"\\ncolumn-energy-height = "b"\\n')
    ...     _ = (answers / "bob.toml").write_text('student = "Bob"\\n[answers]\\n'
    ...         'column-torque-number = "0.314 N m"\\n')
    ...     book = pathlib.Path(folder, "gradebook.csv")
    ...     result = CliRunner().invoke(grade, [str(answers), "--chapter", "4",
    ...                                         "--gradebook", str(book)])
    ...     rows = [line.split(",") for line in book.read_text().splitlines()]
    >>> print("\\n".join(result.output.splitlines()[:3]))
    student  points   1  2  3  4
    Ada      2/4      ·  ·  ✓  ✓
    Bob      0/4      ·  ·  ✗  ·
    >>> [(row[0], row[-4], row[-3], row[-2]) for row in rows]
    [('student', 'total', 'maximum', 'percent'), ('Ada', '2', '4', '50.0'), ('Bob', '0', '4', '0.0')]
    """
    from ..exercises.bank import exercises as bank
    from ..exercises.grading import (answer_files, grade as grade_files, read_assignment,
                                     score_table, write_gradebook, write_report)

    if report_file is not None and not report_file.endswith((".csv", ".json")):
        raise click.BadParameter("the report must end in .csv or .json", param_hint="--report")
    if gradebook_file is not None and not gradebook_file.endswith(".csv"):
        raise click.BadParameter("the gradebook must end in .csv", param_hint="--gradebook")
    if not answer_files(paths):
        raise click.UsageError("no answer files (.toml, .json, .ipynb) found")
    ids = list(exercise_ids) or None
    if chapter is not None:
        ids = (ids or []) + [e.id for e in bank(chapter)]
    for exercise_id in ids or ():
        _instance(exercise_id, None)
    with _bank_errors():
        assignment = read_assignment(assignment_file) if assignment_file else None
    assignment, graded = grade_files(paths, ids, assignment)
    click.echo(score_table(assignment, graded), nl=False)
    if assignment_file is None and ids is None:
        click.echo("(out of the exercises anyone answered: give --assignment to fix the "
                   "maximum)")
    if report_file is not None:
        write_report(report_file, assignment, graded)
    if gradebook_file is not None:
        write_gradebook(gradebook_file, assignment, graded)
    errors = sum(bool(g.submission.error) for g in graded)
    if errors:
        click.echo(f"chain3dof: error: {errors} file{'s' if errors > 1 else ''} could not be read "
                   "(error rows above)", err=True)
        return 2
    return 0


__test__ = command_doctests(globals())
