"""``chain3dof``: the terminal face of the model.  Each command parses, calls one library
function, and formats; no physics lives here.

Every error a user can cause is reported as one line on stderr with exit status 2.
"""

import math
import sys

import click

from .. import __version__
from ..errors import UserError
from ..parameters import PARAMETERS, PRESETS, build_arm
from ..torques import STATE_COLUMNS


class FiniteFloat(click.ParamType):
    """A float that is neither NaN nor infinite."""

    name = "number"

    def convert(self, value, param, ctx):
        try:
            number = float(value)
        except (TypeError, ValueError):
            self.fail(f"{value!r} is not a number", param, ctx)
        if not math.isfinite(number):
            self.fail(f"{value!r} is not a finite number", param, ctx)
        return number


FINITE = FiniteFloat()


def arm_options(command):
    """The options every command that needs an arm takes, in one place."""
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
    """The arm the options of :func:`arm_options` describe."""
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
}


class LazyGroup(click.Group):
    """A group that imports a command's module only when that command is asked for."""

    def list_commands(self, ctx):
        return sorted([*super().list_commands(ctx), *LAZY_COMMANDS])

    def get_command(self, ctx, name):
        if name in LAZY_COMMANDS:
            import importlib

            module, attribute = LAZY_COMMANDS[name].split(":")
            return getattr(importlib.import_module(module), attribute)
        return super().get_command(ctx, name)


@click.group(cls=LazyGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="chain3dof")
def cli():
    """Dynamics of the three-joint arm of MIT AI Memo 478 (Horn, Hirokawa, Vazirani 1977)."""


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
@click.option("--format", "fmt", type=click.Choice(["table", "json", "csv"]), default="table",
              help="Output format.")
@click.option("--input", "input_file", type=click.Path(dir_okay=False), default=None,
              help="Batch: CSV of states, columns " + " ".join(STATE_COLUMNS) + ".")
@click.option("--output", "output_file", type=click.Path(dir_okay=False), default=None,
              help="Batch: write the torques CSV here instead of standard output.")
def torques(q, qd, qdd, rad, preset, arm_file, overrides, gravity, fmt, input_file,
            output_file):
    """The torque each actuator must supply, term by term and body by body.

    \b
    Example:
      chain3dof torques --q 0 90 0 --qd 30 0 0 --preset offsets
    """
    arm = arm_from(preset, arm_file, overrides, gravity)
    if input_file is not None:
        if q is not None:
            raise click.UsageError("give either --input or --q, not both")
        from .states_file import torques_csv

        torques_csv(arm, input_file, output_file, rad)
        return
    if output_file is not None:
        raise click.UsageError("--output goes with --input")
    if q is None:
        raise click.UsageError("give the joint angles with --q Q1 Q2 Q3 (or a batch with --input)")
    from .report import render_torques

    click.echo(render_torques(arm, preset, q, qd, qdd, rad, fmt), nl=False)


@cli.command()
@click.option("--device", type=click.Choice(["no-offsets", "offsets"]), default="no-offsets",
              help="The memo's first device or the one with offsets.")
@click.option("--loads", is_flag=True, help="Include the point loads M2 and M3.")
@click.option("--bodies", is_flag=True, help="Also print T_ij, each body's share.")
@click.option("--format", "fmt", type=click.Choice(["text", "latex"]), default="text",
              help="Plain text or LaTeX.")
def equations(device, loads, bodies, fmt):
    """The coefficients G_i, I_ij and C_ijk of the memo's T_i, derived and simplified."""
    from .report import render_equations

    click.echo(render_equations(device == "offsets", loads, bodies, fmt), nl=False)


@cli.command()
@arm_options
def params(preset, arm_file, overrides, gravity):
    """The parameters in use, with units; the presets are illustrative numbers."""
    from .report import render_params

    arm = arm_from(preset, arm_file, overrides, gravity)
    click.echo(render_params(arm, preset), nl=False)


def main(argv=None):
    """Run the CLI; every user error becomes one line on stderr and exit status 2."""
    try:
        # A command may return its exit status (``chain3dof check``: 1 for a wrong answer).
        status = cli.main(args=argv, prog_name="chain3dof", standalone_mode=False)
    except click.exceptions.Exit as done:
        return done.exit_code
    except click.Abort:
        click.echo("chain3dof: aborted", err=True)
        return 1
    except click.ClickException as error:
        click.echo(f"chain3dof: error: {one_line(error.format_message())}", err=True)
        return 2
    except (UserError, OSError) as error:
        click.echo(f"chain3dof: error: {one_line(str(error))}", err=True)
        return 2
    return status if isinstance(status, int) else 0


def one_line(message):
    return " ".join(str(message).split())


if __name__ == "__main__":
    sys.exit(main())
