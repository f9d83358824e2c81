"""Prescribed motions that show the effects the memo describes, each with exact rates and
accelerations (smooth quintic moves and sinusoids, see :mod:`chain3dof_cli.motion.trajectory`), so the
torques drawn beside them are the model's exact torques.

Every demo returns to its starting pose (the column to a whole number of turns), so that an
animation looping over it never jumps.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..numerics import joint_torques, mass_matrix
from ..parameters import preset
from .trajectory import Profile, Trajectory, constant, moves, sample, sinusoid

RATE = 60.0   # samples per second


@dataclass(frozen=True)
class Demo:
    """A named motion: ``build(arm, rate=RATE)`` gives its :class:`Trajectory` sampled at
    ``rate`` Hz; ``preset`` names the arm it is meant for (used when the user names none)."""

    name: str
    title: str
    description: str
    preset: str
    build: object

    def arm(self):
        return preset(self.preset)


def spin(turns, duration):
    """The column turning at a steady rate, ``turns`` whole turns in ``duration`` s."""
    rate = 2 * math.pi * turns / duration
    return Profile(lambda t: rate * np.asarray(t, dtype=np.float64),
                   lambda t: np.full_like(np.asarray(t, dtype=np.float64), rate),
                   lambda t: np.zeros_like(np.asarray(t, dtype=np.float64)))


def column_turn(arm, duration=4.0, rate=RATE):
    """The column making one turn from rest to rest with links 2 and 3 held still (memo, "The
    upright column"): joint 1 supplies an inertial torque only, the arm's inertia about the
    vertical axis times the column's acceleration; joints 2 and 3 hold their links against
    gravity and, while the column turns, against the centrifugal pull outwards."""
    q1 = moves(0.0, (0.5, 3.5, 2 * math.pi))
    return sample((q1, constant(math.radians(60.0)), constant(math.radians(45.0))), duration,
                  rate)


def ice_skater(arm, duration=8.0, turns=5, rate=RATE):
    """The column free (memo, "Analysis of torque components": the term "which speeds up a
    spinning ice skater when (s)he pulls in his(her) arms"): links 2 and 3 are pulled in
    towards the column's axis and stretched out again while the column's actuator supplies
    nothing but gravity's share, so the column's angular momentum about its axis,
    p1 = sum_j I_1j theta_j-dot, is constant and the column spins faster when the arm is in.

    theta1-dot = (p1 - I_12 theta2-dot - I_13 theta3-dot) / I_11 exactly; theta1-ddot makes the
    motion part of the joint-1 torque zero (I_11 theta1-ddot = -(I_12 theta2-ddot +
    I_13 theta3-ddot + centrifugal + Coriolis)); theta1 itself is the integral of its rate
    (Simpson's rule on a grid 16 times finer than the samples).  p1 is chosen so the column
    makes ``turns`` whole turns in ``duration``.
    """
    from scipy.integrate import cumulative_simpson

    out, inside = math.radians(90.0), (math.radians(25.0), math.radians(150.0))
    q2 = moves(out, (1.0, 3.5, inside[0]), (4.5, 7.0, out))
    q3 = moves(0.0, (1.0, 3.5, inside[1]), (4.5, 7.0, 0.0))
    fine = sample((constant(0.0), q2, q3), duration, rate * 16)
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
    keep = slice(None, None, 16)
    return Trajectory(fine.t[keep], q[keep], qd[keep], qdd[keep])


def centrifugal(arm, duration=8.0, turns=8, rate=RATE):
    """Link 2 raised from near the vertical to near the horizontal and back while the column
    spins steadily (memo, "Analysis of torque components": the centrifugal term of T_22
    "represents the tendency for the second link to become horizontal as a result of
    rotation about the vertical axis"); link 3 straight on.  The joint-2 actuator holds the
    link back against that tendency, most at 45 degrees."""
    low, high = math.radians(20.0), math.radians(85.0)
    q2 = moves(low, (1.0, 3.5, high), (4.5, 7.0, low))
    return sample((spin(turns, duration), q2, constant(0.0)), duration, rate)


def elbow_swing(arm, duration=6.0, period=1.5, rate=RATE):
    """Link 3 swinging about the elbow while the column and link 2 are held (memo, "The third
    and last link"): the swing needs torque at joint 2 as well as at joint 3, through the
    coupling inertia I_23 (with its l2 l3 c3 term) and the centrifugal term in theta3-dot^2."""
    q3 = sinusoid(math.radians(60.0), math.radians(55.0), period)
    return sample((constant(0.0), constant(math.radians(45.0)), q3), duration, rate)


def offsets(arm, duration=6.0, period=2.0, rate=RATE):
    """The column held still while links 2 and 3 swing up and down (memo, "Three degree of
    freedom device with offsets"): with offsets the column's actuator must still push,
    because the swinging links' mass is off the column's axis; without them it would not."""
    q2 = sinusoid(math.radians(60.0), math.radians(35.0), period)
    q3 = sinusoid(0.0, math.radians(-40.0), period)
    return sample((constant(0.0), q2, q3), duration, rate)


def load_swing(arm, duration=6.0, period=1.5, rate=RATE):
    """A load at the tip swung up and down by joint 3 while the column turns once (memo,
    "Mass concentration at the end of link 3"): the load's inertia and weight dominate the
    torques at joints 2 and 3."""
    q3 = sinusoid(math.radians(30.0), math.radians(50.0), period)
    return sample((spin(1, duration), constant(math.radians(70.0)), q3), duration, rate)


def fast_move(arm, duration=3.0, rate=RATE):
    """The whole arm from one pose to another and back, each move in 0.7 s from rest to rest:
    inertial torques dominate while it speeds up and slows down, centrifugal and Coriolis
    torques at full speed, gravity when it stands."""
    a = [math.radians(x) for x in (-60.0, 30.0, 60.0)]
    b = [math.radians(x) for x in (60.0, 100.0, -30.0)]
    joints = [moves(a[j], (0.4, 1.1, b[j]), (1.9, 2.6, a[j])) for j in range(3)]
    return sample(joints, duration, rate)


DEMOS = {demo.name: demo for demo in (
    Demo("column-turn", "The column turns once; the links are held",
         column_turn.__doc__, "no-offsets", column_turn),
    Demo("ice-skater", "The ice skater: the column speeds up as the arm pulls in",
         ice_skater.__doc__, "no-offsets", ice_skater),
    Demo("centrifugal", "Rotation lifts link 2 towards the horizontal",
         centrifugal.__doc__, "no-offsets", centrifugal),
    Demo("elbow-swing", "Link 3 swings; joint 2 feels it",
         elbow_swing.__doc__, "no-offsets", elbow_swing),
    Demo("offsets", "With offsets, swinging links twist the column",
         offsets.__doc__, "offsets", offsets),
    Demo("load-swing", "A load swinging at the tip",
         load_swing.__doc__, "offsets-loaded", load_swing),
    Demo("fast-move", "A fast move of the whole arm",
         fast_move.__doc__, "offsets-loaded", fast_move),
)}


def demo(name):
    """The demo of that name, or a ``KeyError`` whose message lists the names."""
    try:
        return DEMOS[name]
    except KeyError:
        raise KeyError(f"unknown demo {name!r}; demos: {', '.join(DEMOS)}") from None
