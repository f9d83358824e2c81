"""The motion model: what the arm is asked to do, as exact functions of time.

A :class:`Profile` is one joint's angle with its exact rate and acceleration; a
:class:`Motion` is the three joints' desired motion over a span of time, built from three
profiles or as the smooth curve through the samples of a trajectory.  The same Motion is
sampled for an animation (:meth:`Motion.sample`, a
:class:`~chain3dof_cli.motion.trajectory.Trajectory`) and asked one instant at a time by a
controller (:meth:`Motion.at`), so a named motion (:mod:`chain3dof_cli.motion.demos`) can be
watched with ``chain3dof animate`` and tracked with ``chain3dof simulate``.

Each profile evaluates with plain arithmetic, so it takes a float time (the integrator's
single-instant calls, without numpy's per-call overhead) or an array of times (sampling) alike.
Times in s, angles in rad, rates in rad/s, accelerations in rad/s^2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from .trajectory import Trajectory, TrajectoryError


@dataclass(frozen=True)
class Profile:
    """One joint's motion: ``state(t)`` gives ``(angle, rate, acceleration)`` at time ``t``,
    a float or an array (then three values shaped like it).

    >>> p = constant(0.5) + smooth_move(0.0, 1.0, 0.0, 2.0)
    >>> p.state(1.0)   # halfway through the move, at its fastest
    (1.0, 0.9375, 0.0)
    """

    state: Callable

    def angle(self, t):
        return self.state(t)[0]

    def rate(self, t):
        return self.state(t)[1]

    def acceleration(self, t):
        return self.state(t)[2]

    def __add__(self, other):
        return Profile(lambda t: tuple(a + b for a, b in zip(self.state(t), other.state(t))))


def constant(value):
    """A joint held at ``value`` rad.

    >>> constant(2.0).state(np.array([0.0, 1.0]))[0].tolist()
    [2.0, 2.0]
    """
    return Profile(lambda t: (value + 0.0 * t, 0.0 * t, 0.0 * t))


def minimum_jerk(u):
    """The minimum-jerk blend s(u) = 10u^3 - 15u^4 + 6u^5 from 0 to 1 over u in [0, 1], with
    ds/du and d^2s/du^2, both zero at each end: the one quintic that starts and ends at rest.

    >>> minimum_jerk(0.5)
    (0.5, 1.875, 0.0)
    """
    return (u ** 3 * (10 - 15 * u + 6 * u ** 2), 30 * u ** 2 * (1 - u) ** 2,
            60 * u * (1 - u) * (1 - 2 * u))


def _unit_interval(x):
    if isinstance(x, float):            # one instant: no numpy call
        return min(max(x, 0.0), 1.0)
    return np.clip(x, 0.0, 1.0)


def smooth_move(start, end, t0, t1):
    """From rest at ``start`` (rad) at ``t0`` to rest at ``end`` at ``t1`` (s) along
    :func:`minimum_jerk`; held still outside [t0, t1].

    >>> p = smooth_move(0.0, 1.0, 0.0, 2.0)
    >>> p.angle(1.0), p.rate(1.0), p.rate(5.0)
    (0.5, 0.9375, 0.0)
    """
    span, change = t1 - t0, end - start

    def state(t):
        s, ds, dds = minimum_jerk(_unit_interval((t - t0) / span))
        # the angle as a blend of both ends, so that it is exactly ``end`` at the end
        return start * (1 - s) + end * s, change / span * ds, change / span ** 2 * dds

    return Profile(state)


def moves(start, *steps):
    """A joint starting at rest at ``start`` (rad) and making rest-to-rest
    :func:`smooth_move` steps ``(t0, t1, target)`` in time order.

    >>> p = moves(0.0, (0.0, 1.0, 2.0), (2.0, 3.0, -1.0))
    >>> p.angle(np.array([0.0, 1.5, 3.0, 9.0])).tolist()
    [0.0, 2.0, -1.0, -1.0]
    """
    profile, here = constant(start), start
    for t0, t1, target in steps:
        profile, here = profile + smooth_move(0.0, target - here, t0, t1), target
    return profile


def sinusoid(mean, amplitude, period, phase=0.0):
    """``mean + amplitude * sin(2 pi t / period + phase)`` (rad, s).

    >>> round(float(sinusoid(1.0, 0.5, 4.0).angle(1.0)), 12)
    1.5
    """
    w = 2 * math.pi / period
    return Profile(lambda t: (mean + amplitude * np.sin(w * t + phase),
                              amplitude * w * np.cos(w * t + phase),
                              -amplitude * w * w * np.sin(w * t + phase)))


def spin(turns, duration):
    """The column turning at a steady rate, ``turns`` whole turns in ``duration`` s.

    >>> spin(1, 2.0).rate(0.3) == math.pi
    True
    """
    rate = 2 * math.pi * turns / duration
    return Profile(lambda t: (rate * t, rate + 0.0 * t, 0.0 * t))


class Motion:
    """The desired motion of the three joints from ``start`` to ``end`` (s).

    ``state(t)`` gives the angles, rates and accelerations at a float time (three (3,)
    arrays) or at an (N,) array of times (three (N, 3) arrays).  :meth:`at` asks one instant
    and holds still outside [start, end], at the first or last angles with zero rates, which is
    what a controller tracks before a move and after it; :meth:`sample` gives a
    :class:`Trajectory` over [start, end] for an animation.

    >>> move = point_to_point((0, 0, 0), (1, 2, 3), 2.0)
    >>> move.at(1.0)[0].tolist(), move.at(5.0)[1].tolist()
    ([0.5, 1.0, 1.5], [0.0, 0.0, 0.0])
    >>> move.sample(rate=2.0).t.tolist()
    [0.0, 0.5, 1.0, 1.5, 2.0]
    """

    def __init__(self, state, start, end):
        if not (math.isfinite(start) and math.isfinite(end) and end > start):
            raise TrajectoryError(f"a motion needs a finite span of time, not [{start}, {end}] s")
        self.state, self.start, self.end = state, float(start), float(end)

    @classmethod
    def of_joints(cls, joints, duration):
        """Three :class:`Profile` objects, joint 1 to 3, over [0, ``duration``] s.

        >>> m = Motion.of_joints((constant(1.0), spin(1, 2.0), constant(0.0)), 2.0)
        >>> m.at(0.5)[0].tolist(), m.at(0.5)[1].tolist()
        ([1.0, 1.5707963267948966, 0.0], [0.0, 3.141592653589793, 0.0])
        """
        def state(t):
            parts = zip(*(p.state(t) for p in joints))
            if isinstance(t, float):
                return tuple(np.array(part, dtype=float) for part in parts)
            return tuple(np.stack(np.broadcast_arrays(*part), axis=-1) for part in parts)

        return cls(state, 0.0, duration)

    @classmethod
    def through(cls, trajectory):
        """The smooth curve through a :class:`Trajectory`'s samples: between two samples the
        quintic that matches angle, rate and acceleration at both (scipy's
        ``BPoly.from_derivatives``), so the desired angles, rates and accelerations agree with
        one another and are smooth enough for a tight integrator.

        >>> curve = Motion.through(point_to_point((0, 0, 0), (1, 2, 3), 2.0).sample(rate=1.0))
        >>> [round(float(x), 12) for x in curve.at(1.0)[0]]   # the same quintic, through 3 samples
        [0.5, 1.0, 1.5]
        """
        return cls(_SampledCurve(trajectory), trajectory.t[0], trajectory.t[-1])

    @property
    def duration(self):
        return self.end - self.start

    def at(self, t):
        """The desired angles, rates and accelerations at time ``t`` (s), each (3,)."""
        if self.start <= t <= self.end:
            return self.state(float(t))
        angles = self.state(self.start if t < self.start else self.end)[0]
        return angles, np.zeros(3), np.zeros(3)

    def sample(self, rate):
        """The motion sampled at ``rate`` Hz from its start to its end, both included."""
        t = np.linspace(self.start, self.end, int(round(self.duration * rate)) + 1)
        return Trajectory(t, *self.state(t))

    def faster(self, speed):
        """The same path taken ``speed`` times as fast, from the same start time.

        >>> point_to_point((0, 0, 0), (1, 1, 1), 2.0).faster(4).at(0.25)[1].tolist()
        [3.75, 3.75, 3.75]
        """
        if not (math.isfinite(speed) and speed > 0):
            raise TrajectoryError(f"speed must be a positive number, not {speed}")
        if not math.isfinite(speed * speed):
            raise TrajectoryError(f"speed {speed:g} is too large: the accelerations overflow")
        if speed == 1:
            return self
        start = self.start

        def state(t):
            q, qd, qdd = self.state(start + (t - start) * speed)
            return q, qd * speed, qdd * speed ** 2

        return Motion(state, start, start + self.duration / speed)


class _SampledCurve:
    """The piecewise quintic of :meth:`Motion.through`, kept as power-series coefficients so
    that one instant costs a few numpy operations (scipy's own evaluation costs about 30 us a
    call, and an integrator asks one instant at a time)."""

    def __init__(self, trajectory):
        from scipy.interpolate import BPoly, PPoly

        self.times, self.samples = trajectory.t, (trajectory.q, trajectory.qd, trajectory.qdd)
        derivatives = np.stack([trajectory.q, trajectory.qd, trajectory.qdd], axis=1)
        curve = PPoly.from_bernstein_basis(BPoly.from_derivatives(self.times, derivatives))
        self.curves = (curve, curve.derivative(), curve.derivative(2))
        # (pieces, order, joints) coefficients of angle, rate and acceleration, highest first
        self._polynomials = [np.ascontiguousarray(np.moveaxis(c.c, 1, 0))
                              for c in self.curves]
        self._exponents = np.arange(self._polynomials[0].shape[1] - 1, -1, -1)

    def __call__(self, t):
        if not isinstance(t, float):
            return self._at_times(np.asarray(t, dtype=float))
        piece = min(int(np.searchsorted(self.times, t, side="right")) - 1,
                    len(self.times) - 2)
        powers = (t - self.times[piece]) ** self._exponents
        return tuple(powers[len(powers) - c.shape[1]:] @ c[piece] for c in self._polynomials)

    def _at_times(self, t):
        """At an array of times; at a sample's own time (to within a millionth of the
        shortest step), the sample itself: the power series lose digits of the rate and
        acceleration there, about 1e-8 of them on a 1 ms grid."""
        values = [c(t) for c in self.curves]
        nearest = np.clip(np.searchsorted(self.times, t), 1, self.times.size - 1)
        nearest -= (t - self.times[nearest - 1]) < (self.times[nearest] - t)
        hit = np.abs(t - self.times[nearest]) <= 1e-6 * np.min(np.diff(self.times))
        for value, sample in zip(values, self.samples):
            value[hit] = sample[nearest[hit]]
        return tuple(values)


def point_to_point(start, goal, duration):
    """All three joints from rest at angles ``start`` to rest at ``goal`` (rad) in
    ``duration`` s, each along :func:`smooth_move`.

    >>> point_to_point((0, 0, 0), (1, 2, 3), 2.0).at(2.0)[0].tolist()
    [1.0, 2.0, 3.0]
    """
    return Motion.of_joints([smooth_move(float(a), float(b), 0.0, duration)
                             for a, b in zip(start, goal)], duration)


def rest_to_rest(start, end, duration, samples=400):
    """:func:`point_to_point` sampled at ``samples`` evenly spaced times.

    >>> move = rest_to_rest([0, 0, 0], [1, 2, 3], 2.0, samples=5)
    >>> move.q[2].tolist(), move.qd[0].tolist()
    ([0.5, 1.0, 1.5], [0.0, 0.0, 0.0])
    """
    return point_to_point(start, end, duration).sample((samples - 1) / duration)
