"""``chain3dof simulate``: the arm moved by its actuators, written as a trajectory file.

Parses, calls :mod:`chain3dof_cli.motion.simulation`, writes; no physics lives here.
"""

import math

import click

from .main import FINITE, arm_from, arm_options
from ..parameters import ArmError, build_arm
from ..motion.simulation import (CONTROLLERS, DEFAULT_KD, DEFAULT_KP, DEMOS, TORQUE_COLUMNS,
                         TRAJECTORY_COLUMNS, controller, demo,
                         read_target, simulate)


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
              help="A named smooth point-to-point move to track.")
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
@arm_options
@click.option("--output", "output_file", type=click.Path(dir_okay=False), required=True,
              help="Trajectory CSV to write: " + ",".join((*TRAJECTORY_COLUMNS, *TORQUE_COLUMNS))
                   + " (radians, N m).")
@click.option("--animate", "animation_file", type=click.Path(dir_okay=False), default=None,
              help="Also write the motion as an animation: one HTML page that plays offline.")
def simulate_command(q0, qd0, duration, control, target_file, demo_name, speed, kp, kd,
                     model_overrides, rate, rad, preset, arm_file, overrides, gravity,
                     output_file, animation_file):
    """Simulate the arm under a controller and write its trajectory.

    \b
    Examples:
      chain3dof simulate --q0 0 60 30 --duration 3 --output free.csv
      chain3dof simulate --control computed-torque --demo reach --speed 4 \\
          --param M3=2 --model-param M3=0 --output wrong-model.csv
    """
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
    motion = simulate(arm, q0, qd0, duration, law, rate=rate)
    motion.write_csv(output_file)
    if animation_file is not None:
        _animate(arm, motion, animation_file)


def _target(target_file, demo_name, speed):
    if target_file is not None and demo_name is not None:
        raise click.UsageError("give either --target or --demo, not both")
    if target_file is not None:
        return read_target(target_file)
    if demo_name is not None:
        return demo(demo_name, speed)
    return None


def _animate(arm, motion, path):
    from ..scene.animation import write_animation

    write_animation(path, arm, motion.trajectory(), title="Simulated motion")
