"""``chain3dof simulate``: the arm moved by its actuators, written as a trajectory file.

Parses, calls :mod:`chain3dof_cli.motion.simulation`, writes; no physics lives here.
"""

import math
import sys
from contextlib import contextmanager

import click

from .main import FINITE, arm_from, arm_options, command_doctests
from ..parameters import ArmError, build_arm
from ..motion.demos import DEMOS, demo, demo_preset
from ..motion.model import Motion
from ..motion.simulation import (CONTROLLERS, DEFAULT_KD, DEFAULT_KP, ROW_BYTES, Budget,
                                 controller, simulate)
from ..motion.trajectory import TORQUE_COLUMNS, TRAJECTORY_COLUMNS, read_trajectory

BUDGET = Budget()


def _radians(values, rad):
    return [float(v) if rad else math.radians(v) for v in values]


@click.command()
@click.option("--q0", nargs=3, type=FINITE, default=None, metavar="Q1 Q2 Q3",
              help="Initial joint angles (degrees, or radians with --rad); default: the "
                   "target's first state.")
@click.option("--qd0", nargs=3, type=FINITE, default=None, metavar="QD1 QD2 QD3",
              help="Initial joint rates (deg/s, or rad/s with --rad); default: the target's, "
                   "else 0.")
@click.option("--duration", type=FINITE, default=None,
              help="Seconds to simulate; default with a target: until 0.5 s after it ends.")
@click.option("--control", type=click.Choice(CONTROLLERS), default="none", show_default=True,
              help="none: free motion; hold: gravity hold; pd: feedback only; "
                   "computed-torque: model torques of the target plus feedback.")
@click.option("--target", "target_file", type=click.Path(dir_okay=False), default=None,
              help="Trajectory to track: CSV with columns " + ",".join(TRAJECTORY_COLUMNS)
                   + " (radians).")
@click.option("--demo", "demo_name", type=click.Choice(list(DEMOS)), default=None,
              metavar="NAME", help="A named motion to track, one of those "
                                   "`chain3dof animate --help` lists: " + ", ".join(DEMOS) + ".")
@click.option("--speed", type=FINITE, default=1.0, show_default=True,
              help="Speed-up of the demo move (2 = twice as fast).")
@click.option("--kp", nargs=3, type=FINITE, default=DEFAULT_KP, show_default=True,
              metavar="K1 K2 K3", help="Proportional gains per joint, N m/rad.")
@click.option("--kd", nargs=3, type=FINITE, default=DEFAULT_KD, show_default=True,
              metavar="K1 K2 K3", help="Derivative gains per joint, N m s/rad.")
@click.option("--model-param", "model_overrides", multiple=True, metavar="NAME=VALUE",
              help="Change the controller's model of the arm (repeatable), e.g. M3=0 for a "
                   "load it does not know about.")
@click.option("--rate", type=FINITE, default=100.0, show_default=True,
              help="Samples per second in the output.")
@click.option("--rad", is_flag=True, help="--q0 and --qd0 are in radians, not degrees.")
@click.option("--max-steps", type=click.IntRange(min=1), default=BUDGET.steps,
              show_default=True, help="Refuse runs that need more integrator steps.")
@click.option("--max-rows", type=click.IntRange(min=2), default=BUDGET.rows, show_default=True,
              help=f"Refuse runs that would write more rows (each about {ROW_BYTES} bytes of "
                   "memory).")
@arm_options
@click.option("--output", "output_file", type=click.Path(dir_okay=False), required=True,
              help="Trajectory file to write: a units line, then CSV with columns "
                   + ",".join((*TRAJECTORY_COLUMNS, *TORQUE_COLUMNS)) + " (s, rad, N m).")
@click.option("--animate", "animation_file", type=click.Path(dir_okay=False), default=None,
              help="Also write the motion as an animation: one HTML page that plays offline.")
def simulate_command(q0, qd0, duration, control, target_file, demo_name, speed, kp, kd,
                     model_overrides, rate, rad, max_steps, max_rows, preset, arm_file,
                     overrides, gravity, output_file, animation_file):
    """Simulate the arm under a controller and write its trajectory.

    A demo uses the arm it was made for unless --preset or --arm is given, as in
    `chain3dof animate`.  Runs beyond --max-steps or --max-rows are refused before they
    start (or, for steps the start cannot foresee, when the budget runs out); on a terminal
    a progress bar shows a long run, and Ctrl-C stops it, writing nothing.

    \b
    Examples:
      chain3dof simulate --q0 0 60 30 --duration 3 --output free.csv
      chain3dof simulate --control computed-torque --demo reach --speed 4 \\
          --param M3=2 --model-param M3=0 --output wrong-model.csv
    \f
    The memo's first device let go from rest with link 2 at 60 degrees and link 3 at 30: it
    falls, so 0.3 s later link 2 has swung down past 90 degrees (angles in rad):

    >>> import pathlib, tempfile
    >>> from click.testing import CliRunner
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = pathlib.Path(folder, "free.csv")
    ...     result = CliRunner().invoke(simulate_command, ["--q0", "0", "60", "30", "--duration",
    ...                                 "0.3", "--rate", "10", "--output", str(path)])
    ...     lines = path.read_text().splitlines()
    >>> result.exit_code, lines[0][:30], lines[1][:18]
    (0, '# chain3dof trajectory: t in s', 't,q1,q2,q3,qd1,qd2')
    >>> [[round(float(x), 4) for x in line.split(",")[:4]] for line in lines[2::3]]
    [[0.0, 0.0, 1.0472, 0.5236], [0.3, 0.0, 1.9962, -0.4681]]

    Feedback (pd, computed-torque) needs a target to track; without one the run is refused
    before it starts:

    >>> refused = CliRunner().invoke(simulate_command, ["--control", "pd", "--duration", "1",
    ...                              "--q0", "0", "0", "0", "--output", "never-written.csv"])
    >>> refused.exit_code, refused.output.splitlines()[-1]
    (2, 'Error: --control pd needs --target FILE or --demo NAME')
    """
    preset = demo_preset(demo_name, preset, arm_file)
    arm = arm_from(preset, arm_file, overrides, gravity)
    try:
        # The model is the simulated arm with the --model-param values laid over it.
        model = build_arm(preset, arm_file, (*overrides, *model_overrides), gravity)
    except ArmError as error:
        raise click.BadParameter(str(error), param_hint="--model-param") from None
    target = _target(target_file, demo_name, speed)
    if control in ("pd", "computed-torque") and target is None:
        raise click.UsageError(f"--control {control} needs --target FILE or --demo NAME")
    if target is not None:
        start_q, start_qd, _ = target.at(target.start)
    if q0 is None:
        if target is None:
            raise click.UsageError("give the initial angles with --q0 Q1 Q2 Q3 "
                                   "(or a target to start on)")
        q0 = start_q
    else:
        q0 = _radians(q0, rad)
    if qd0 is None:
        qd0 = start_qd if target is not None else [0.0] * 3
    else:
        qd0 = _radians(qd0, rad)
    if duration is None:
        if target is None:
            raise click.UsageError("give --duration SECONDS")
        duration = target.end + 0.5
    law = controller(control, model, target, kp, kd)
    with _progress_bar() as progress:
        motion = simulate(arm, q0, qd0, duration, law, rate=rate,
                          budget=Budget(max_steps, max_rows), progress=progress)
    motion.write_csv(output_file)
    if animation_file is not None:
        _animate(arm, motion, animation_file)


def _target(target_file, demo_name, speed):
    if target_file is not None and demo_name is not None:
        raise click.UsageError("give either --target or --demo, not both")
    if target_file is not None:
        return Motion.through(read_trajectory(target_file)).faster(speed)
    if demo_name is not None:
        return demo(demo_name).motion(speed=speed)
    return None


@contextmanager
def _progress_bar(steps=1000):
    """A progress callback (fraction done) drawing a bar on a terminal's stderr; None
    elsewhere, so logs and pipes stay clean."""
    if not sys.stderr.isatty():
        yield None
        return
    with click.progressbar(length=steps, label="simulating", file=sys.stderr) as bar:
        def progress(fraction):
            bar.update(int(fraction * steps) - bar.pos)

        yield progress


def _animate(arm, motion, path):
    from ..scene.animation import write_animation

    write_animation(path, arm, motion.trajectory(), title="Simulated motion")


__test__ = command_doctests(globals())
