"""``chain3dof animate``: write an animation of the arm, with its torques, as one HTML file."""

import click

from .main import arm_from, arm_options, command_doctests
from ..motion.demos import DEMOS, demo_preset
from ..motion.trajectory import TRAJECTORY_COLUMNS


DEMO_LIST = "\b\nDemos (and the preset each is made for; * one way, not a loop):\n" + "\n".join(
    f"  {name:12} {demo.title} ({demo.preset}){'' if demo.returns else ' *'}"
    for name, demo in DEMOS.items())


@click.command(epilog=DEMO_LIST)
@click.option("--demo", "demo_name", type=click.Choice(list(DEMOS)), default=None,
              metavar="NAME", help="A named motion with exact rates (listed below); the same "
                                   "names as `chain3dof simulate --demo`.")
@click.option("--input", "input_file", type=click.Path(dir_okay=False), default=None,
              help="A trajectory file (as `chain3dof simulate` writes): CSV with columns "
                   + ",".join(TRAJECTORY_COLUMNS) + " (s, rad, rad/s, rad/s^2), times "
                   "increasing.")
@click.option("--output", "output_file", type=click.Path(dir_okay=False), required=True,
              help="The HTML file to write (self-contained: it plays offline, no server).")
@click.option("--title", default=None, help="Title shown above the torque chart.")
@arm_options
def animate(demo_name, input_file, output_file, title, preset, arm_file, overrides, gravity):
    """The arm moving in 3D with each joint's torque, term by term, charted in step.

    A demo uses the arm it was made for (see `chain3dof params --preset ...`) unless
    --preset or --arm is given; --param and --gravity change it either way.

    \b
    Examples:
      chain3dof animate --demo ice-skater --output skater.html
      chain3dof animate --input simulated.csv --preset offsets --output run.html
    \f
    A 1 s turn-and-reach of ``offsets-loaded`` read from a trajectory file (s, rad, rad/s,
    rad/s^2), written as one offline page that replays the recorded scene, the motion last:

    >>> import pathlib, tempfile
    >>> from click.testing import CliRunner
    >>> from chain3dof_cli.scene.recording import recorded_commands
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     move, page = pathlib.Path(folder, "reach.csv"), pathlib.Path(folder, "reach.html")
    ...     _ = move.write_text("t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\\n"
    ...                         "0,0,0.5,1.0,0,0,0,0,0,0\\n"
    ...                         "0.5,0.75,0.75,0.75,2.25,0.75,-0.75,0,0,0\\n"
    ...                         "1,1.5,1.0,0.5,0,0,0,0,0,0\\n")
    ...     result = CliRunner().invoke(animate, ["--input", str(move), "--preset",
    ...                                           "offsets-loaded", "--output", str(page)])
    ...     text = page.read_text()
    >>> result.exit_code, result.output.startswith("wrote "), result.output.endswith(" MB)\\n")
    (0, True, True)
    >>> [command["type"] for command in recorded_commands(text)][-1]
    'set_animation'
    """
    if (demo_name is None) == (input_file is None):
        raise click.UsageError("give exactly one of --demo NAME or --input trajectory.csv")
    arm = arm_from(demo_preset(demo_name, preset, arm_file), arm_file, overrides, gravity)
    from ..scene.animation import write_animation
    from ..motion.trajectory import read_trajectory

    motion = read_trajectory(input_file) if input_file is not None else demo_name
    path = write_animation(output_file, arm, motion, title=title)
    click.echo(f"wrote {path} ({path.stat().st_size / 1e6:.1f} MB)")


__test__ = command_doctests(globals())
