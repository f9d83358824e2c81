"""A second physics engine: links 2 and 3 as a double pendulum of rods in pymunk.

Hold joint 1 still (theta1 = 0, theta1_dot = 0), take an arm without offsets and gravity in
the arm's vertical plane: then links 2 and 3 swing as a planar double pendulum of thin rods,
with the point loads M2 and M3 at their ends ("The second link", "The third and last link",
"Mass concentration at the end of link 2 / link 3").  pymunk (Chipmunk2D) knows nothing of
the memo's equations: it is given rigid bodies whose mass, centre of gravity and moment it
works out from their shapes (a rod is m l^2 / 12 about its centre), pin joints, and gravity,
and steps them with its own first-order integrator.  Agreement with
:func:`chain3dof_cli.motion.simulation.simulate` from the same start, improving as pymunk's step
shrinks, is evidence for the derived M(theta), Coriolis and gravity terms that does not go
through sympy.

The arm's plane at theta1 = 0 is the x-z plane; pymunk's 2D plane is mapped x -> x (radial,
horizontal) and z -> y (up).  Link 2 points along (sin theta2, cos theta2) there, so a body whose
local x axis runs along the link has pymunk angle pi/2 - theta2; link 3's is
pi/2 - theta2 - theta3.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .simulation import simulate
from ..errors import UserError


class PlanarArmError(UserError):
    """A comparison that cannot be made: the arm is not a planar double pendulum when joint 1
    is held, or pymunk's time step does not divide the sample interval.  A user error: the
    CLI reports it as one line.

    >>> from chain3dof_cli.parameters import Arm
    >>> pymunk_pendulum(Arm(), (1.0, 0.5), (0.0, 0.0), 0.1, dt=4e-3)   # 4 ms into 10 ms?
    Traceback (most recent call last):
    ...
    chain3dof_cli.motion.pymunk_check.PlanarArmError: time step 0.004 s does not divide the sample interval 0.01 s
    >>> issubclass(PlanarArmError, UserError)
    True
    """


@dataclass(frozen=True)
class PendulumComparison:
    """Links 2 and 3 simulated twice from one start: sample times ``t`` (N,), and (N, 2)
    arrays of (theta2, theta3) in radians from our forward dynamics and from pymunk stepped
    with time step ``dt``.

    The memo's first device with 1 kg at the tip, released from rest at theta2 = 2, theta3 =
    0.5 rad: after 0.5 s link 2 has swung past straight down (pi), and pymunk, stepped every
    millisecond, agrees to 0.007 rad:

    >>> from chain3dof_cli.parameters import Arm
    >>> run = compare(Arm(M3=1.0), (2.0, 0.5), duration=0.5, dt=1e-3)
    >>> float(run.t[-1]), run.ours[-1].round(3).tolist(), run.pymunk[-1].round(3).tolist()
    (0.5, [3.172, 0.232], [3.172, 0.226])
    >>> round(run.max_error, 4), run.dt
    (0.0066, 0.001)
    """

    t: np.ndarray
    ours: np.ndarray
    pymunk: np.ndarray
    dt: float

    @property
    def max_error(self):
        """The largest |theta_pymunk - theta_ours| of either joint at any sample, radians."""
        return float(np.max(np.abs(self.pymunk - self.ours)))


def check_planar(arm):
    """Raise :class:`PlanarArmError` unless ``arm`` is a double pendulum with joint 1 held at
    theta1 = 0: no offsets, and gravity in the x-z plane.

    >>> from chain3dof_cli.parameters import preset
    >>> check_planar(preset("no-offsets"))                     # a double pendulum: no error
    >>> check_planar(preset("offsets"))
    Traceback (most recent call last):
    ...
    chain3dof_cli.motion.pymunk_check.PlanarArmError: the pymunk check needs an arm without offsets (delta2 = delta3 = 0)
    >>> check_planar(preset("no-offsets").with_values({"gravity": (0.0, 1.0, -9.81)}))
    Traceback (most recent call last):
    ...
    chain3dof_cli.motion.pymunk_check.PlanarArmError: the pymunk check needs gravity in the arm's x-z plane (gy = 0)
    """
    if arm.delta2 != 0 or arm.delta3 != 0:
        raise PlanarArmError("the pymunk check needs an arm without offsets (delta2 = delta3 = 0)")
    if arm.gravity[1] != 0:
        raise PlanarArmError("the pymunk check needs gravity in the arm's x-z plane (gy = 0)")


def _rod(space, length, mass, load, angle, joint, filter_):
    """One link as a pymunk body: a rod of ``mass`` along its local x axis from its origin (the
    joint) and, if ``load`` > 0, a point mass at its far end."""
    import pymunk

    body = pymunk.Body()
    rod = pymunk.Segment(body, (0.0, 0.0), (length, 0.0), 0.0)
    rod.mass = mass
    shapes = [rod]
    if load > 0:
        end = pymunk.Circle(body, 0.0, (length, 0.0))
        end.mass = load
        shapes.append(end)
    for shape in shapes:
        shape.filter = filter_
    space.add(body, *shapes)
    # Angle first: pymunk turns a body about its centre of gravity, then places its origin.
    body.angle = angle
    body.position = joint
    return body


def _set_velocity(body, joint_velocity, omega):
    """Rigid motion turning at ``omega`` about the body's origin, which moves at
    ``joint_velocity``: pymunk wants the centre of gravity's velocity."""
    cx, cy = body.local_to_world(body.center_of_gravity) - body.position
    body.angular_velocity = omega
    body.velocity = (joint_velocity[0] - omega * cy, joint_velocity[1] + omega * cx)


def pymunk_pendulum(arm, start, rates, duration, dt, rate=100.0, iterations=50):
    """(times (N,), (N, 2) theta2 and theta3) of the double pendulum stepped in pymunk with
    time step ``dt`` from angles ``start`` = (theta2, theta3) and ``rates`` (rad, rad/s), sampled
    ``rate`` times a second (a whole number of steps per sample).

    >>> from chain3dof_cli.parameters import Arm
    >>> t, angles = pymunk_pendulum(Arm(), (math.pi / 2, 0.0), (0.0, 0.0), 0.1, 1e-3)
    >>> bool(angles[-1, 0] > math.pi / 2)   # released horizontal, link 2 falls
    True
    """
    import pymunk

    check_planar(arm)
    per_sample = round(1.0 / (rate * dt))
    if per_sample < 1 or abs(per_sample * dt * rate - 1.0) > 1e-9:
        raise PlanarArmError(f"time step {dt} s does not divide the sample interval {1 / rate} s")
    space = pymunk.Space()
    space.iterations = iterations
    space.gravity = (arm.gravity[0], arm.gravity[2])
    same_arm = pymunk.ShapeFilter(group=1)   # the links pass through each other
    q2, q3 = start
    qd2, qd3 = rates
    link2 = _rod(space, arm.l2, arm.m2, arm.M2, math.pi / 2 - q2, (0.0, 0.0), same_arm)
    elbow = (arm.l2 * math.sin(q2), arm.l2 * math.cos(q2))
    link3 = _rod(space, arm.l3, arm.m3, arm.M3, math.pi / 2 - q2 - q3, elbow, same_arm)
    omega2, omega3 = -qd2, -(qd2 + qd3)
    _set_velocity(link2, (0.0, 0.0), omega2)
    _set_velocity(link3, (-omega2 * elbow[1], omega2 * elbow[0]), omega3)
    space.add(pymunk.PivotJoint(space.static_body, link2, (0.0, 0.0)),
              pymunk.PivotJoint(link2, link3, elbow))
    samples = int(round(duration * rate)) + 1
    angles = np.empty((samples, 2))
    for n in range(samples):
        if n:
            for _ in range(per_sample):
                space.step(dt)
        angles[n] = (math.pi / 2 - link2.angle, link2.angle - link3.angle)
    return np.arange(samples) / rate, angles


def compare(arm, start, rates=(0.0, 0.0), duration=1.0, dt=1e-3, rate=100.0):
    """Our forward dynamics and pymunk's double pendulum from the same start.

    >>> from chain3dof_cli.parameters import Arm
    >>> run = compare(Arm(M3=1.0), (2.0, 0.5), duration=0.5, dt=2.5e-4)
    >>> run.max_error < 0.01
    True
    """
    check_planar(arm)
    times, theirs = pymunk_pendulum(arm, start, rates, duration, dt, rate)
    ours = simulate(arm, (0.0, *start), (0.0, *rates), duration, rate=rate,
                    rtol=1e-11, atol=1e-11)
    moved = float(np.max(np.abs(ours.q[:, 0])))
    if moved > 1e-9:
        raise PlanarArmError(f"joint 1 moved by {moved:.3g} rad: this arm is not a planar "
                             f"double pendulum with joint 1 held")
    return PendulumComparison(times, ours.q[:, 1:], theirs, dt)


def error_against_step(arm, start, rates=(0.0, 0.0), duration=1.0, steps=None, rate=100.0,
                       model_arm=None):
    """``[(dt, max error in rad)]`` as pymunk's time step is halved; a first-order
    integrator's error roughly halves with it.  ``model_arm`` (default ``arm``) is the arm our
    forward dynamics simulates: a different one shows what a wrong model looks like, a
    difference that stops shrinking.

    The memo's first device with 1 kg at the tip, from theta2 = 2, theta3 = 0.5 rad for 0.5 s:
    the error halves with the step.  Against a model that forgot the load it stays at 0.17 rad:

    >>> from chain3dof_cli.parameters import Arm
    >>> steps = (2e-3, 1e-3, 5e-4)
    >>> [round(e, 3) for _, e in error_against_step(Arm(M3=1.0), (2.0, 0.5), duration=0.5,
    ...                                             steps=steps)]
    [0.013, 0.007, 0.003]
    >>> [round(e, 2) for _, e in error_against_step(Arm(M3=1.0), (2.0, 0.5), duration=0.5,
    ...                                             steps=steps, model_arm=Arm(M3=0.0))]
    [0.17, 0.17, 0.17]
    """
    steps = steps or [1.0 / (rate * 2 ** k) for k in range(1, 7)]
    model_arm = arm if model_arm is None else model_arm
    check_planar(model_arm)
    reference = simulate(model_arm, (0.0, *start), (0.0, *rates), duration, rate=rate,
                         rtol=1e-11, atol=1e-11).q[:, 1:]
    return [(dt, float(np.max(np.abs(pymunk_pendulum(arm, start, rates, duration, dt,
                                                       rate)[1] - reference))))
            for dt in steps]
