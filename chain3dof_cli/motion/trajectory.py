"""Joint trajectories: sampled states in time, read from CSV or built from smooth profiles.

A trajectory file is a CSV with the columns ``t`` and the state columns of
:data:`chain3dof_cli.torques.STATE_COLUMNS` (``q1 q2 q3 qd1 qd2 qd3 qdd1 qdd2 qdd3``), in
seconds and radians, one row per sample, times strictly increasing.  The simulation writes
this format and the animation reads it.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..files import number_table, read_csv_rows, write_table
from ..torques import STATE_COLUMNS
from ..errors import UserError

#: The columns of a trajectory file, in order.
TRAJECTORY_COLUMNS = ("t", *STATE_COLUMNS)


class TrajectoryError(UserError):
    """A trajectory that cannot be animated (one line, for the user)."""


@dataclass(frozen=True)
class Trajectory:
    """Joint states at times ``t`` (s, shape ``(N,)``): angles ``q`` (rad), rates ``qd``
    (rad/s) and accelerations ``qdd`` (rad/s^2), each ``(N, 3)``, all float64."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray

    def __post_init__(self):
        t = np.asarray(self.t, dtype=np.float64)
        if t.ndim != 1 or t.size < 2:
            raise TrajectoryError("a trajectory needs at least two samples")
        for name in ("q", "qd", "qdd"):
            value = np.asarray(getattr(self, name), dtype=np.float64)
            if value.shape != (t.size, 3):
                raise TrajectoryError(f"{name} must be shaped ({t.size}, 3), not {value.shape}")
            if not np.all(np.isfinite(value)):
                raise TrajectoryError(f"{name} holds a value that is not finite")
            object.__setattr__(self, name, value)
        if not np.all(np.isfinite(t)):
            raise TrajectoryError("a time is not finite")
        if np.any(np.diff(t) <= 0):
            k = int(np.argmax(np.diff(t) <= 0))
            raise TrajectoryError(f"times must increase: t = {t[k + 1]!r} follows {t[k]!r}")
        object.__setattr__(self, "t", t)

    @property
    def duration(self):
        return float(self.t[-1] - self.t[0])

    def states(self):
        """The samples as an ``(N, 9)`` array in the order of ``STATE_COLUMNS``."""
        return np.hstack([self.q, self.qd, self.qdd])

    def every(self, interval):
        """The samples nearest to a grid of spacing ``interval`` seconds (a subset of the
        samples themselves, never interpolated, so each is a state of the original).

        >>> tr = sample((constant(0.0),) * 3, 1.0, rate=100.0).every(0.25)
        >>> tr.t.tolist()
        [0.0, 0.25, 0.5, 0.75, 1.0]
        """
        if interval <= 0:
            raise ValueError("interval must be positive")
        grid = np.arange(self.t[0], self.t[-1] + 0.5 * interval, interval)
        after = np.clip(np.searchsorted(self.t, grid), 1, self.t.size - 1)
        nearer_before = grid - self.t[after - 1] < self.t[after] - grid
        index = np.union1d(np.where(nearer_before, after - 1, after), [0, self.t.size - 1])
        if index.size == self.t.size:
            return self
        return Trajectory(self.t[index], self.q[index], self.qd[index], self.qdd[index])


def read_trajectory(path) -> Trajectory:
    """A trajectory from a CSV file with a header naming ``t`` and the nine state columns
    (in any order; other columns are ignored).

    Every problem is a :class:`TrajectoryError` whose message names the file and line.
    """
    rows = read_csv_rows(path, "trajectory file")
    if not rows:
        raise TrajectoryError(f"trajectory file {path} is empty")
    header = [cell.strip() for cell in rows[0]]
    missing = [name for name in TRAJECTORY_COLUMNS if name not in header]
    if missing:
        raise TrajectoryError(f"trajectory file {path}: the header lacks column(s) "
                              f"{', '.join(missing)} (expected {','.join(TRAJECTORY_COLUMNS)})")
    for n, row in enumerate(rows[1:]):
        if len(row) < len(header):
            raise TrajectoryError(f"{path}, line {n + 2}: expected {len(header)} values, "
                                  f"found {len(row)}")
    index = [header.index(name) for name in TRAJECTORY_COLUMNS]
    data = number_table(rows[1:], index, TRAJECTORY_COLUMNS, path, 2)
    if data.shape[0] < 2:
        raise TrajectoryError(f"trajectory file {path} needs at least two samples")
    steps = np.diff(data[:, 0])
    if np.any(steps <= 0):
        k = int(np.argmax(steps <= 0))
        raise TrajectoryError(f"{path}, line {k + 3}: times must increase "
                              f"(t = {data[k + 1, 0]!r} after {data[k, 0]!r})")
    return Trajectory(data[:, 0], data[:, 1:4], data[:, 4:7], data[:, 7:10])


def write_trajectory(trajectory, path):
    """Write a trajectory as CSV in the format :func:`read_trajectory` reads."""
    table = np.column_stack([trajectory.t, trajectory.states()])
    write_table(path, table, TRAJECTORY_COLUMNS, "trajectory file")


@dataclass(frozen=True)
class Profile:
    """One joint's angle as a function of time, with its exact first and second derivatives:
    three vectorised functions of ``t`` (s) giving rad, rad/s, rad/s^2."""

    angle: object
    rate: object
    acceleration: object

    def __add__(self, other):
        return Profile(lambda t: self.angle(t) + other.angle(t),
                       lambda t: self.rate(t) + other.rate(t),
                       lambda t: self.acceleration(t) + other.acceleration(t))


def constant(value):
    """A joint held at ``value`` rad."""
    return Profile(lambda t: np.full_like(t, value), np.zeros_like, np.zeros_like)


def smooth_move(start, end, t0, t1):
    """From rest at ``start`` (rad) at ``t0`` to rest at ``end`` at ``t1`` (s) along the quintic
    10u^3 - 15u^4 + 6u^5 (zero rate and acceleration at both ends); held outside [t0, t1].

    >>> p = smooth_move(0.0, 1.0, 0.0, 2.0)
    >>> float(p.angle(np.array(1.0))), float(p.rate(np.array(1.0)))   # halfway, fastest
    (0.5, 0.9375)
    """
    span = t1 - t0
    change = end - start

    def u(t):
        return np.clip((np.asarray(t, dtype=np.float64) - t0) / span, 0.0, 1.0)

    def inside(t):
        t = np.asarray(t, dtype=np.float64)
        return (t > t0) & (t < t1)

    return Profile(
        lambda t: start + change * u(t) ** 3 * (10 - 15 * u(t) + 6 * u(t) ** 2),
        lambda t: np.where(inside(t), change / span * 30 * u(t) ** 2 * (1 - u(t)) ** 2, 0.0),
        lambda t: np.where(inside(t), change / span ** 2 * 60 * u(t) * (1 - u(t))
                           * (1 - 2 * u(t)), 0.0),
    )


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
    """``mean + amplitude * sin(2 pi t / period + phase)`` (rad, s)."""
    w = 2 * math.pi / period
    return Profile(lambda t: mean + amplitude * np.sin(w * t + phase),
                   lambda t: amplitude * w * np.cos(w * t + phase),
                   lambda t: -amplitude * w * w * np.sin(w * t + phase))


def rest_to_rest(start, end, duration, samples=400):
    """All three joints from rest at ``start`` to rest at ``end`` (rad) in ``duration`` s, each
    along :func:`smooth_move`, sampled at ``samples`` evenly spaced times.

    >>> move = rest_to_rest([0, 0, 0], [1, 2, 3], 2.0, samples=5)
    >>> move.q[2].tolist(), move.qd[0].tolist()
    ([0.5, 1.0, 1.5], [0.0, 0.0, 0.0])
    """
    profiles = [smooth_move(a, b, 0.0, duration) for a, b in zip(start, end)]
    return sample(profiles, duration, rate=(samples - 1) / duration)


def sample(profiles, duration, rate=60.0):
    """A :class:`Trajectory` of three joint profiles sampled at ``rate`` Hz over ``duration``."""
    t = np.linspace(0.0, duration, int(round(duration * rate)) + 1)
    columns = [[np.broadcast_to(getattr(p, part)(t), t.shape) for p in profiles]
               for part in ("angle", "rate", "acceleration")]
    return Trajectory(t, *(np.stack(c, axis=1) for c in columns))
