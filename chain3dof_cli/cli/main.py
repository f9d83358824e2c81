"""``chain3dof``: the terminal face of the model.  Each command parses, calls one library
function, and formats; no physics lives here.

Every error a user can cause is reported as one line on stderr with exit status 2 (a usage
error adds click's second line, "Try 'chain3dof COMMAND --help' for help.").  The exit
statuses, in one place (:func:`main`):

- 0: done; 1: ``chain3dof check``'s answer is wrong (the only use of 1);
- 2: a user error, one line on stderr; a group called bare prints its help on stderr;
- 3: ``chain3dof check`` could not decide (the exercises' own status);
- 130: interrupted (Ctrl-C), one line on stderr, and no output file is left half-written;
- 141: standard output was closed early (``chain3dof ... | head``): quietly, as a program
  killed by SIGPIPE is reported by the shell.
"""

import math
import os
import sys

import click

from .. import __version__
from ..errors import UserError, expected_number, plain, read_float
from ..parameters import PARAMETERS, PRESETS, build_arm
from ..torques import STATE_COLUMNS


class FiniteFloat(click.ParamType):
    """A float that is neither NaN nor infinite: what ``--q 0 60 -30`` and ``--gravity``
    take (one shared instance, :data:`FINITE`).  A number that overflows is refused too.

    >>> FINITE.convert("60", None, None), FINITE.convert(-9.81, None, None)
    (60.0, -9.81)
    >>> FINITE.convert("1e999", None, None)
    Traceback (most recent call last):
    ...
    click.exceptions.BadParameter: '1e999' is not a finite number
    """

    name = "number"

    def convert(self, value, param, ctx):
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            number = float(value)  # a default, or a caller's number
        else:
            number = read_float(value)
        if number is None or not math.isfinite(number):
            self.fail(f"{plain(value)} is not {expected_number(value)}", param, ctx)
        return number


FINITE = FiniteFloat()


def arm_options(command):
    """The options every command that needs an arm takes, in one place: ``--preset``,
    ``--arm FILE``, ``--param NAME=VALUE`` (repeatable) and ``--gravity GX GY GZ`` (m/s^2),
    passed to the command as ``preset, arm_file, overrides, gravity``.

    A command that prints link 2's mass (kg) of the arm it is given:

    >>> from click.testing import CliRunner
    >>> @click.command()
    ... @arm_options
    ... def link2_mass(preset, arm_file, overrides, gravity):
    ...     click.echo(arm_from(preset, arm_file, overrides, gravity).m2)
    >>> CliRunner().invoke(link2_mass, ["--preset", "offsets-loaded"]).output
    '2.0\\n'
    >>> CliRunner().invoke(link2_mass, ["--preset", "offsets-loaded", "--param", "m2=3"]).output
    '3.0\\n'
    """
    options = [
        click.option("--preset", type=click.Choice(list(PRESETS)), default=None,
                     help="Start from a named arm (see `chain3dof params`)."),
        click.option("--arm", "arm_file", type=click.Path(dir_okay=False), default=None,
                     help="TOML file of NAME = VALUE parameters laid over the preset."),
        click.option("--param", "overrides", multiple=True, metavar="NAME=VALUE",
                     help=f"Set one parameter (repeatable): {', '.join(PARAMETERS)}."),
        click.option("--gravity", nargs=3, type=FINITE, default=None,
                     metavar="GX GY GZ", help="Gravity vector in m/s^2 (default 0 0 -9.81)."),
    ]
    for option in reversed(options):
        command = option(command)
    return command


def arm_from(preset, arm_file, overrides, gravity):
    """The arm the options of :func:`arm_options` describe: the preset (default
    ``no-offsets``), then the TOML file, then each ``NAME=VALUE``, then the gravity vector.

    ``offsets-loaded`` carrying 2.5 kg at the tip, on the Moon:

    >>> arm = arm_from("offsets-loaded", None, ["M3=2.5"], (0.0, 0.0, -1.62))
    >>> arm.M3, arm.delta2, arm.gravity
    (2.5, 0.12, (0.0, 0.0, -1.62))
    """
    return build_arm(preset, arm_file, overrides, gravity)


#: Commands whose modules are imported only when they run, so that ``chain3dof torques``
#: never pays for numpy, meshcat or scipy: name -> "module:attribute".
LAZY_COMMANDS = {
    "animate": "chain3dof_cli.cli.animate:animate",
    "explore": "chain3dof_cli.cli.explore:explore",
    "simulate": "chain3dof_cli.cli.simulate:simulate_command",
    "exercises": "chain3dof_cli.cli.exercise_commands:exercises",
    "check": "chain3dof_cli.cli.exercise_commands:check",
    "grade": "chain3dof_cli.cli.exercise_commands:grade",
    "export": "chain3dof_cli.cli.export:export",
    "notebooks": "chain3dof_cli.cli.notebooks:notebooks",
}


class LazyGroup(click.Group):
    """A group that imports a command's module only when that command is asked for, and
    refuses an option given twice that takes one value (see :func:`refuse_repeated`).

    The commands of :data:`LAZY_COMMANDS` are listed without being imported; ``export`` is
    imported when it is asked for:

    >>> ctx = click.Context(cli)
    >>> cli.list_commands(ctx)
    ['animate', 'check', 'equations', 'exercises', 'explore', 'export', 'grade', 'notebooks', 'params', 'simulate', 'torques']
    >>> command = cli.get_command(ctx, "export")
    >>> command.name, command.callback.__module__
    ('export', 'chain3dof_cli.cli.export')
    """

    def list_commands(self, ctx):
        return sorted([*super().list_commands(ctx), *LAZY_COMMANDS])

    def get_command(self, ctx, name):
        if name in LAZY_COMMANDS:
            import importlib

            module, attribute = LAZY_COMMANDS[name].split(":")
            return getattr(importlib.import_module(module), attribute)
        return super().get_command(ctx, name)

    def invoke(self, ctx):
        # Caught here, before click's own handler turns it into exit status 1.
        try:
            return super().invoke(ctx)
        except BrokenPipeError:
            raise click.exceptions.Exit(_stdout_closed()) from None

    def resolve_command(self, ctx, args):
        name, command, rest = super().resolve_command(ctx, args)
        if command is not None:
            refuse_repeated(ctx, command, name, rest)
        return name, command, rest


def refuse_repeated(parent, command, name, args):
    """A :class:`click.UsageError` if ``args`` give ``command`` an option twice that takes a
    single value (``--preset a --preset b``: which one did the user mean?).  Options
    declared repeatable (``--param``) and flags may repeat.  Subcommands of a group are
    checked too.  Anything else wrong with ``args`` is left to click's own parse.

    >>> main(["params", "--param", "m2=3", "--param", "m3=1"])  # doctest: +ELLIPSIS
    Preset 'no-offsets': ...
    0
    >>> main(["params", "--preset", "offsets", "--preset", "no-offsets"])  # one line on stderr
    2
    """
    ctx = click.Context(command, info_name=name, parent=parent, resilient_parsing=True,
                        **command.context_settings)
    try:
        _values, rest, order = command.make_parser(ctx).parse_args(args=list(args))
    except click.UsageError:
        return
    seen = set()
    for param in order:
        if isinstance(param, click.Option) and not (param.multiple or param.count
                                                     or param.is_flag):
            if param.name in seen:
                raise click.UsageError(f"option {max(param.opts, key=len)} is given more than "
                                       "once; give it once", ctx=ctx)
            seen.add(param.name)
    if isinstance(command, click.Group) and rest:
        try:
            sub_name, sub, sub_args = command.resolve_command(ctx, rest)
        except click.UsageError:
            return
        if sub is not None:
            refuse_repeated(ctx, sub, sub_name, sub_args)


@click.group(cls=LazyGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="chain3dof")
def cli():
    """Dynamics of the three-joint arm of MIT AI Memo 478 (Horn, Hirokawa, Vazirani 1977).
    \f
    The group every command hangs on; ``chain3dof`` runs it through :func:`main`.  A usage
    error, seen through click's test runner (status 2, click's own message; :func:`main`
    makes it the one line ``chain3dof: error: ...``):

    >>> from click.testing import CliRunner
    >>> result = CliRunner().invoke(cli, ["torques", "--q", "0", "60"])
    >>> result.exit_code, result.output
    (2, "Error: Option '--q' requires 3 arguments.\\n")
    """


@cli.command()
@click.option("--q", nargs=3, type=FINITE, default=None, metavar="Q1 Q2 Q3",
              help="Joint angles (degrees, or radians with --rad).")
@click.option("--qd", nargs=3, type=FINITE, default=(0.0, 0.0, 0.0), metavar="QD1 QD2 QD3",
              help="Joint rates (deg/s, or rad/s with --rad); default 0.")
@click.option("--qdd", nargs=3, type=FINITE, default=(0.0, 0.0, 0.0),
              metavar="QDD1 QDD2 QDD3",
              help="Joint accelerations (deg/s^2, or rad/s^2 with --rad); default 0.")
@click.option("--rad", is_flag=True, help="States are in radians, not degrees.")
@arm_options
@click.option("--format", "fmt", type=click.Choice(["table", "json", "csv"]), default=None,
              help="Output format of one state (default: table); a batch is always CSV.")
@click.option("--input", "input_file", type=click.Path(dir_okay=False), default=None,
              help="Batch: CSV of states, columns " + " ".join(STATE_COLUMNS) + " (or a .npy "
              "file of N x 9 numbers in that order).")
@click.option("--output", "output_file", type=click.Path(dir_okay=False), default=None,
              help="Batch: write the torques here instead of standard output (CSV; .npy: "
              "N x 39 float64, the CSV's columns in order).")
def torques(q, qd, qdd, rad, preset, arm_file, overrides, gravity, fmt, input_file,
            output_file):
    """The torque each actuator must supply, term by term and body by body.

    \b
    Example:
      chain3dof torques --q 0 90 0 --qd 30 0 0 --preset offsets
    \f
    ``offsets-loaded`` with link 2 up 60 degrees and link 3 folded back 30, the column turning
    at 30 deg/s: gravity dominates joint 2 (N m), and the spin adds a little centrifugal torque.

    >>> from click.testing import CliRunner
    >>> result = CliRunner().invoke(torques, ["--q", "0", "60", "-30", "--qd", "30", "0", "0",
    ...                                       "--preset", "offsets-loaded"])
    >>> print("\\n".join(result.output.splitlines()[3:10]))
    Torque the actuators must supply, N m         joint 1     joint 2     joint 3
      inertial                      0.0000      0.0000      0.0000
      centrifugal                   0.0000     -0.4160     -0.2156
      Coriolis                      0.0000      0.0000      0.0000
      gravity                       0.0000    -30.1076     -6.7444
      ------------------------------------------------------------
      total                         0.0000    -30.5236     -6.9599
    """
    arm = arm_from(preset, arm_file, overrides, gravity)
    if input_file is not None:
        if q is not None:
            raise click.UsageError("give either --input or --q, not both")
        if fmt not in (None, "csv"):
            raise click.UsageError(f"a batch (--input) is written as CSV; --format {fmt} "
                                   "goes with one state (--q)")
        from .states_file import torques_csv

        torques_csv(arm, input_file, output_file, rad)
        return
    if output_file is not None:
        raise click.UsageError("--output goes with --input")
    if q is None:
        raise click.UsageError("give the joint angles with --q Q1 Q2 Q3 (or a batch with --input)")
    from .report import render_torques

    click.echo(render_torques(arm, preset, q, qd, qdd, rad, fmt or "table"), nl=False)


@cli.command()
@click.option("--device", type=click.Choice(["no-offsets", "offsets"]), default="no-offsets",
              help="The memo's first device or the one with offsets.")
@click.option("--loads", is_flag=True, help="Include the point loads M2 and M3.")
@click.option("--bodies", is_flag=True, help="Also print T_ij, each body's share.")
@click.option("--format", "fmt", type=click.Choice(["text", "latex"]), default="text",
              help="Plain text or LaTeX.")
def equations(device, loads, bodies, fmt):
    """The coefficients G_i, I_ij and V_ijk of the memo's T_i, derived and simplified (V_ijk is
    the whole coefficient of qd_j qd_k: the memo's C_ijk + C_ikj).
    \f
    The memo's first device: link 3's gravity coefficient and the inertia coupling of links
    2 and 3 (``s23 = sin(theta2 + theta3)``, ``c3 = cos(theta3)``).

    >>> from click.testing import CliRunner
    >>> lines = CliRunner().invoke(equations, ["--device", "no-offsets"]).output.splitlines()
    >>> print("\\n".join(line for line in lines if line.startswith(("G_3 ", "I_23 "))))
    G_3 = l3*m3*(-c1*c23*g1 - c23*g2*s1 + g3*s23)/2
    I_23 = l3*m3*(3*c3*l2 + 2*l3)/6
    """
    # Generated from the derivation by `make generate` (kernels/equations.py): no sympy here.
    from ..kernels.equations import printed

    click.echo(printed(device == "offsets", loads, bodies, fmt), nl=False)


@cli.command()
@arm_options
def params(preset, arm_file, overrides, gravity):
    """The parameters in use, with units; the presets are illustrative numbers.
    \f
    ``offsets-loaded`` with the tip load raised to 2.5 kg:

    >>> from click.testing import CliRunner
    >>> result = CliRunner().invoke(params, ["--preset", "offsets-loaded", "--param", "M3=2.5"])
    >>> print("\\n".join(line for line in result.output.splitlines() if "M" in line[:4]))
      M2               1 kg   point load at the end of link 2
      M3             2.5 kg   point load at the end of link 3 (the load carried)
    """
    from .report import render_params

    arm = arm_from(preset, arm_file, overrides, gravity)
    click.echo(render_params(arm, preset), nl=False)


def main(argv=None):
    """Run the CLI; every user error becomes one line on stderr and exit status 2 (the exit
    statuses are listed in this module's docstring).

    A mistyped angle: status 2, one line and click's hint on stderr, no traceback.

    >>> import contextlib, io
    >>> stderr = io.StringIO()
    >>> with contextlib.redirect_stderr(stderr):
    ...     main(["torques", "--q", "0", "90", "x"])
    2
    >>> print(stderr.getvalue(), end="")
    chain3dof: error: Invalid value for '--q': 'x' is not a number
    Try 'chain3dof torques --help' for help.
    """
    try:
        # A command may return its exit status (``chain3dof check``: 1 for a wrong answer).
        status = cli.main(args=argv, prog_name="chain3dof", standalone_mode=False)
    except click.exceptions.Exit as done:
        return done.exit_code
    except click.Abort as abort:
        if isinstance(abort.__context__, KeyboardInterrupt):
            click.echo("chain3dof: interrupted; no output file was left half-written", err=True)
            return 130
        click.echo("chain3dof: error: aborted (end of input)", err=True)
        return 2
    except NO_ARGS_IS_HELP as bare:  # a group called bare: its help, readable
        click.echo(bare.ctx.get_help(), err=True)
        return 2
    except click.ClickException as error:
        click.echo(f"chain3dof: error: {one_line(error.format_message())}", err=True)
        hint = _help_hint(error)
        if hint:
            click.echo(hint, err=True)
        return 2
    except BrokenPipeError:  # while click itself printed (help, version)
        return _stdout_closed()
    except (UserError, OSError) as error:
        click.echo(f"chain3dof: error: {one_line(str(error))}", err=True)
        return 2
    except MemoryError:
        click.echo("chain3dof: error: not enough memory for this request", err=True)
        return 2
    return status if isinstance(status, int) else 0


#: click >= 8.2 raises this for a group called with no command (8.1 printed help and exited).
NO_ARGS_IS_HELP = getattr(click.exceptions, "NoArgsIsHelpError", ())


def _help_hint(error):
    """Click's "Try 'chain3dof torques --help' for help." for a usage error, else None."""
    ctx = getattr(error, "ctx", None)
    if not isinstance(error, click.UsageError) or ctx is None:
        return None
    names = ctx.command.get_help_option_names(ctx)
    return f"Try '{ctx.command_path} {max(names, key=len)}' for help." if names else None


def _stdout_closed():
    """Standard output was closed by its reader: stop quietly with 141 (128 + SIGPIPE), and
    point stdout at /dev/null so Python's final flush does not complain."""
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):
        pass  # not a real file descriptor (captured in-process): nothing to silence
    return 141


def one_line(message, longest=400):
    """``message`` on one line, at most ``longest`` characters (a value the user typed may be
    long: click repeats it whole).

    >>> one_line("a\\n  b"), len(one_line("x" * 10_000))
    ('a b', 400)
    """
    line = " ".join(str(message).split())
    if len(line) <= longest:
        return line
    cut = f" ... ({len(line)} characters) ... "
    keep = (longest - len(cut)) // 2
    return line[:keep] + cut + line[len(line) - (longest - len(cut) - keep):]


def command_doctests(namespace):
    """The ``__test__`` table of a module of click commands (``namespace`` is its
    ``globals()``): each command defined there, by name, as its callback.  doctest does not look
    inside a click command, so the worked example in a command's docstring (after ``\\f``,
    where ``--help`` stops reading) runs only when the module lists it this way.

    >>> sorted(command_doctests(globals()))   # this module's commands
    ['cli', 'equations', 'params', 'torques']
    """
    return {name: value.callback for name, value in namespace.items()
            if isinstance(value, click.Command) and not name.startswith("_")
            and value.callback.__module__ == namespace["__name__"]}


__test__ = command_doctests(globals())

if __name__ == "__main__":
    sys.exit(main())
