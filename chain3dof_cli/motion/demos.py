"""The registry of named motions: :data:`DEMOS`, the one list ``chain3dof animate --demo``,
``chain3dof simulate --demo`` and the book's ``embed`` take their names from.

Each is a :class:`~chain3dof_cli.motion.model.Motion` with exact rates and accelerations
(smooth quintic moves and sinusoids), so the torques drawn beside an animation are the model's
exact torques and a controller can track it.  Most show an effect the memo describes and end
where they began (the column a whole number of turns on), so that an animation looping over
them never jumps; ``reach``, ``swing`` and ``lift`` are the one-way moves the chapter on control
tracks.
"""

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..errors import UserError
from ..numerics import joint_torques, mass_matrix
from ..parameters import DEFAULT_PRESET, preset
from .model import Motion, constant, moves, point_to_point, sinusoid, spin
from .trajectory import Trajectory

RATE = 60.0   # samples per second of an animation
FINE = 16     # ice-skater: its angle is integrated on a grid this many times finer than RATE


class UnknownDemo(UserError):
    """A demo name that is not in :data:`DEMOS`; a :class:`UserError`, so the CLI prints it
    in one line.

    >>> try:
    ...     demo("wave")
    ... except UnknownDemo as e:
    ...     print(str(e)[:40])
    unknown demo 'wave'; demos: column-turn,
    """


@dataclass(frozen=True)
class Demo:
    """A named motion: ``build(arm)`` gives its :class:`Motion`; ``preset`` names the arm it
    is made for (used when the user names none); ``returns`` says it ends where it began, so
    an animation can loop it.

    >>> reach = DEMOS["reach"]
    >>> reach.motion(speed=2).duration, reach.trajectory(rate=2.0).t.tolist()
    (1.0, [0.0, 0.5, 1.0, 1.5, 2.0])
    """

    name: str
    title: str
    preset: str
    build: Callable
    returns: bool = True

    def arm(self):
        return preset(self.preset)

    def motion(self, arm=None, speed=1.0):
        """The motion for ``arm`` (default: :meth:`arm`), ``speed`` times as fast."""
        return self.build(self.arm() if arm is None else arm).faster(speed)

    def trajectory(self, arm=None, rate=RATE):
        """The motion sampled at ``rate`` Hz, for an animation."""
        return self.motion(arm).sample(rate)


def column_turn(arm, duration=4.0):
    """The column making one turn from rest to rest with links 2 and 3 held still (memo, "The
    upright column"): joint 1 supplies an inertial torque only, the arm's inertia about the
    vertical axis times the column's acceleration; joints 2 and 3 hold their links against
    gravity and, while the column turns, against the centrifugal pull outwards.

    On the memo's device without offsets, 1 s in (q in rad, torques in N m): joint 1's torque
    is inertial only, gravity's share there is zero.

    >>> from chain3dof_cli.numerics import joint_torques
    >>> arm = preset("no-offsets")
    >>> t = joint_torques(arm, *column_turn(arm).at(1.0))
    >>> t.total.round(3).tolist(), (t.gravity + 0.0).round(3).tolist()
    ([3.439, -14.543, -3.446], [0.0, -14.173, -3.553])
    """
    q1 = moves(0.0, (0.5, 3.5, 2 * math.pi))
    return Motion.of_joints((q1, constant(math.radians(60.0)), constant(math.radians(45.0))),
                            duration)


def ice_skater(arm, duration=8.0, turns=5):
    """The column free (memo, "Analysis of torque components": the term "which speeds up a
    spinning ice skater when (s)he pulls in his(her) arms"): links 2 and 3 are pulled in
    towards the column's axis and stretched out again while the column's actuator supplies
    nothing but gravity's share, so the column's angular momentum about its axis,
    p1 = sum_j I_1j theta_j-dot, is constant and the column spins faster when the arm is in.

    theta1-dot = (p1 - I_12 theta2-dot - I_13 theta3-dot) / I_11 exactly; theta1-ddot makes the
    motion part of the joint-1 torque zero (I_11 theta1-ddot = -(I_12 theta2-ddot +
    I_13 theta3-ddot + centrifugal + Coriolis)); theta1 itself is the integral of its rate
    (Simpson's rule on a grid :data:`FINE` times finer than an animation's samples), and the
    motion is the smooth curve through that grid.  p1 is chosen so the column makes ``turns``
    whole turns in ``duration``.

    With the arm stretched out (0.5 s) the column turns at 1.416 rad/s; pulled in (4 s) at
    9.568 rad/s, and joint 1 still supplies no torque at all (N m):

    >>> from chain3dof_cli.numerics import joint_torques
    >>> arm = preset("no-offsets")
    >>> m = ice_skater(arm)
    >>> round(float(m.at(0.5)[1][0]), 3), round(float(m.at(4.0)[1][0]), 3)
    (1.416, 9.568)
    >>> (joint_torques(arm, *m.at(2.0)).total + 0.0).round(3).tolist()
    [0.0, -15.284, -2.819]
    """
    from scipy.integrate import cumulative_simpson

    out, inside = math.radians(90.0), (math.radians(25.0), math.radians(150.0))
    q2 = moves(out, (1.0, 3.5, inside[0]), (4.5, 7.0, out))
    q3 = moves(0.0, (1.0, 3.5, inside[1]), (4.5, 7.0, 0.0))
    fine = Motion.of_joints((constant(0.0), q2, q3), duration).sample(RATE * FINE)
    inertia = mass_matrix(arm, fine.q)
    # Rate for unit momentum; the momentum then scales it to whole turns.
    unit_rate = 1.0 / inertia[:, 0, 0]
    coupling = (inertia[:, 0, 1] * fine.qd[:, 1] + inertia[:, 0, 2] * fine.qd[:, 2]) / inertia[:, 0, 0]
    unit_angle = cumulative_simpson(unit_rate, x=fine.t, initial=0.0)
    coupling_angle = cumulative_simpson(coupling, x=fine.t, initial=0.0)
    momentum = (2 * math.pi * turns + coupling_angle[-1]) / unit_angle[-1]
    spin_rate = momentum * unit_rate - coupling
    angle = momentum * unit_angle - coupling_angle
    qd = fine.qd.copy()
    qd[:, 0] = spin_rate
    # The joint-1 torque of the motion without theta1-ddot, then theta1-ddot that cancels it.
    free = joint_torques(arm, np.column_stack([angle, fine.q[:, 1:]]), qd,
                         np.column_stack([np.zeros_like(spin_rate), fine.qdd[:, 1:]]))
    qdd = fine.qdd.copy()
    qdd[:, 0] = -(free.inertial[:, 0] + free.centrifugal[:, 0] + free.coriolis[:, 0]) \
        / inertia[:, 0, 0]
    q = np.column_stack([angle, fine.q[:, 1:]])
    return Motion.through(Trajectory(fine.t, q, qd, qdd))


def centrifugal(arm, duration=8.0, turns=8):
    """Link 2 raised from near the vertical to near the horizontal and back while the column
    spins steadily (memo, "Analysis of torque components": the centrifugal term of T_22
    "represents the tendency for the second link to become horizontal as a result of
    rotation about the vertical axis"); link 3 straight on.  The joint-2 actuator holds the
    link back against that tendency, most at 45 degrees.

    At 1 s (link 2 at 20 degrees, the column at 2 pi rad/s) joint 2 holds -18.669 N m, of
    which gravity is only -5.452 N m:

    >>> from chain3dof_cli.numerics import joint_torques
    >>> arm = preset("no-offsets")
    >>> t = joint_torques(arm, *centrifugal(arm).at(1.0))
    >>> round(float(t.total[1]), 3), round(float(t.gravity[1]), 3)
    (-18.669, -5.452)
    """
    low, high = math.radians(20.0), math.radians(85.0)
    q2 = moves(low, (1.0, 3.5, high), (4.5, 7.0, low))
    return Motion.of_joints((spin(turns, duration), q2, constant(0.0)), duration)


def elbow_swing(arm, duration=6.0, period=1.5):
    """Link 3 swinging about the elbow while the column and link 2 are held (memo, "The third
    and last link"): the swing needs torque at joint 2 as well as at joint 3, through the
    coupling inertia I_23 (with its l2 l3 c3 term) and the centrifugal term in theta3-dot^2.

    At 1 s, in N m: joint 2's torque differs from its gravity torque by the swing's share.

    >>> from chain3dof_cli.numerics import joint_torques
    >>> arm = preset("no-offsets")
    >>> t = joint_torques(arm, *elbow_swing(arm).at(1.0))
    >>> (t.total + 0.0).round(3).tolist(), (t.gravity + 0.0).round(3).tolist()
    ([0.0, -7.437, -1.275], [0.0, -11.769, -3.098])
    """
    q3 = sinusoid(math.radians(60.0), math.radians(55.0), period)
    return Motion.of_joints((constant(0.0), constant(math.radians(45.0)), q3), duration)


def offsets(arm, duration=6.0, period=2.0):
    """The column held still while links 2 and 3 swing up and down (memo, "Three degree of
    freedom device with offsets"): with offsets the column's actuator must still push,
    because the swinging links' mass is off the column's axis; without them it would not.

    At 1 s on the memo's device with offsets, the column's actuator pushes 0.336 N m:

    >>> from chain3dof_cli.numerics import joint_torques
    >>> arm = preset("offsets")
    >>> joint_torques(arm, *offsets(arm).at(1.0)).total.round(3).tolist()
    [0.336, -13.806, -3.186]
    """
    q2 = sinusoid(math.radians(60.0), math.radians(35.0), period)
    q3 = sinusoid(0.0, math.radians(-40.0), period)
    return Motion.of_joints((constant(0.0), q2, q3), duration)


def load_swing(arm, duration=6.0, period=1.5):
    """A load at the tip swung up and down by joint 3 while the column turns once (memo,
    "Mass concentration at the end of link 3"): the load's inertia and weight dominate the
    torques at joints 2 and 3.

    At 1 s with the memo's load at the tip (N m): gravity alone would need -36.624 at joint 2.

    >>> from chain3dof_cli.numerics import joint_torques
    >>> arm = preset("offsets-loaded")
    >>> t = joint_torques(arm, *load_swing(arm).at(1.0))
    >>> t.total.round(3).tolist(), round(float(t.gravity[1]), 3)
    ([-2.826, -20.311, -3.69], -36.624)
    """
    q3 = sinusoid(math.radians(30.0), math.radians(50.0), period)
    return Motion.of_joints((spin(1, duration), constant(math.radians(70.0)), q3), duration)


#: fast-move: each of its two moves (there, and back) takes this long from rest to rest (s);
#: the whole-arm chapter states it from here.
FAST_MOVE_TIME = 0.7
#: ... and they start at these times (s), the arm standing still in between.
_FAST_MOVE_STARTS = (0.4, 1.9)


def fast_move(arm, duration=3.0):
    """The whole arm from one pose to another and back, each move in :data:`FAST_MOVE_TIME`
    from rest to rest: inertial torques dominate while it speeds up and slows down,
    centrifugal and Coriolis torques at full speed, gravity when it stands.

    At 1 s, at full speed, the torques (N m) are far above gravity's share:

    >>> from chain3dof_cli.numerics import joint_torques
    >>> arm = preset("offsets-loaded")
    >>> t = joint_torques(arm, *fast_move(arm).at(1.0))
    >>> t.total.round(3).tolist(), (t.gravity + 0.0).round(3).tolist()
    ([-73.18, -60.204, -18.674], [0.0, -39.402, -12.712])
    """
    a = [math.radians(x) for x in (-60.0, 30.0, 60.0)]
    b = [math.radians(x) for x in (60.0, 100.0, -30.0)]
    there, back = ((t0, t0 + FAST_MOVE_TIME) for t0 in _FAST_MOVE_STARTS)
    joints = [moves(a[j], (*there, b[j]), (*back, a[j])) for j in range(3)]
    return Motion.of_joints(joints, duration)


def reach(arm):
    """All three joints at once, in 2 s from rest to rest: the column turns and the arm
    stretches out and down.

    Halfway, at 1 s, the joints are halfway (rad):

    >>> reach(preset("offsets-loaded")).at(1.0)[0].round(3).tolist()
    [0.75, 0.9, 0.1]
    """
    return point_to_point((0.0, 0.4, 0.8), (1.5, 1.4, -0.6), 2.0)


def swing(arm):
    """The column turning through 2.4 rad in 2 s with the arm held out: the centrifugal and
    Coriolis terms.

    Halfway, at 1 s, the column passes 0 rad at its fastest (rad/s):

    >>> q, qd, qdd = swing(preset("offsets-loaded")).at(1.0)
    >>> (q + 0.0).round(3).tolist(), qd.round(3).tolist()
    ([0.0, 1.2, 0.6], [2.25, 0.0, 0.0])
    """
    return point_to_point((-1.2, 1.2, 0.6), (1.2, 1.2, 0.6), 2.0)


def lift(arm):
    """In the arm's vertical plane, in 2 s: from hanging down to raised up.

    Halfway, at 1 s (rad):

    >>> lift(preset("offsets-loaded")).at(1.0)[0].round(3).tolist()
    [0.0, 1.55, 0.65]
    """
    return point_to_point((0.0, 2.6, 0.3), (0.0, 0.5, 1.0), 2.0)


DEMOS = {demo.name: demo for demo in (
    Demo("column-turn", "The column turns once; the links are held", "no-offsets",
         column_turn),
    Demo("ice-skater", "The ice skater: the column speeds up as the arm pulls in",
         "no-offsets", ice_skater),
    Demo("centrifugal", "Rotation lifts link 2 towards the horizontal", "no-offsets",
         centrifugal),
    Demo("elbow-swing", "Link 3 swings; joint 2 feels it", "no-offsets", elbow_swing),
    Demo("offsets", "With offsets, swinging links twist the column", "offsets", offsets),
    Demo("load-swing", "A load swinging at the tip", "offsets-loaded", load_swing),
    Demo("fast-move", "A fast move of the whole arm", "offsets-loaded", fast_move),
    # The controllers' moves (round 1's `simulate --demo` names), on the command's default arm.
    Demo("reach", "Reach: turn the column and stretch the arm out and down", DEFAULT_PRESET,
         reach, returns=False),
    Demo("swing", "Swing: turn the column with the arm held out", DEFAULT_PRESET, swing,
         returns=False),
    Demo("lift", "Lift: from hanging down to raised up", DEFAULT_PRESET, lift, returns=False),
)}


def demo(name):
    """The demo of that name, or an :class:`UnknownDemo` whose message lists the names.

    >>> demo("reach").title
    'Reach: turn the column and stretch the arm out and down'
    """
    try:
        return DEMOS[name]
    except KeyError:
        raise UnknownDemo(f"unknown demo {name!r}; demos: {', '.join(DEMOS)}") from None


def demo_preset(name, preset_name=None, arm_file=None):
    """The preset a command on demo ``name`` starts from: the one the user gave, else (unless
    an arm file gives the arm) the demo's own.

    >>> demo_preset("load-swing"), demo_preset("load-swing", "offsets"), demo_preset(None)
    ('offsets-loaded', 'offsets', None)
    """
    if name is None or preset_name is not None or arm_file is not None:
        return preset_name
    return demo(name).preset
