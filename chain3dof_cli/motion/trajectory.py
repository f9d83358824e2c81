"""Joint trajectories: sampled states in time, and the trajectory file.

A trajectory file is a CSV whose first line says what it is and its units,

    # chain3dof trajectory: t in s; q1-q3 in rad; qd1-qd3 in rad/s; qdd1-qdd3 in rad/s^2 ...

then a header naming ``t`` and the state columns of
:data:`chain3dof_cli.torques.STATE_COLUMNS` (``q1 q2 q3 qd1 qd2 qd3 qdd1 qdd2 qdd3``; other
columns, such as the torques ``simulate`` adds, are ignored), one row per sample, times
strictly increasing.  ``chain3dof simulate`` and :func:`write_trajectory` write it and
``chain3dof animate --input`` and ``simulate --target`` read it; a file without the first line
(as round 1 wrote them) still reads, since its ``t`` column says it is a trajectory.  A states
file (``torques --input``: no ``t``, degrees unless ``--rad``) is refused with one line.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..files import number_table, read_csv_rows, write_table
from ..torques import STATE_COLUMNS
from ..errors import UserError

#: The columns of a trajectory file, in order.
TRAJECTORY_COLUMNS = ("t", *STATE_COLUMNS)
#: How a trajectory file's first line begins, and the whole line (it names the torque columns
#: ``chain3dof simulate`` adds).
TRAJECTORY_MARK = "chain3dof trajectory"
UNITS_LINE = (f"{TRAJECTORY_MARK}: t in s; q1-q3 in rad; qd1-qd3 in rad/s; "
              "qdd1-qdd3 in rad/s^2; tau1-tau3 (if any) in N m")
#: Angles beyond this (rad, 1.6e8 turns) keep too few digits for their sine and cosine.
ANGLE_LIMIT = 1e9


def split_comments(rows):
    """``(comments, rows)``: the leading rows of a CSV file that begin with ``#``, as text
    without the ``#``, and the rest.

    >>> split_comments([["# chain3dof trajectory: t in s; q1"], ["t", "q1"]])
    (['chain3dof trajectory: t in s; q1'], [['t', 'q1']])
    """
    n = 0
    while n < len(rows) and rows[n] and rows[n][0].lstrip().startswith("#"):
        n += 1
    return [",".join(row).lstrip()[1:].strip() for row in rows[:n]], rows[n:]


def is_trajectory(comments, header):
    """Whether a CSV file is a trajectory: its first line says so, or its header has a ``t``
    column (a states file has none).

    >>> is_trajectory([], ["t", "q1"]), is_trajectory([], ["q1", "q2"])
    (True, False)
    """
    return any(c.startswith(TRAJECTORY_MARK) for c in comments) or \
        "t" in (cell.strip() for cell in header)


class TrajectoryError(UserError):
    """A trajectory that cannot be animated (one line, for the user).

    >>> still = np.zeros((2, 3))
    >>> Trajectory([1.0, 1.0], still, still, still)
    Traceback (most recent call last):
    ...
    chain3dof_cli.motion.trajectory.TrajectoryError: times must increase: t = 1.0 follows 1.0
    """


@dataclass(frozen=True)
class Trajectory:
    """Joint states at times ``t`` (s, shape ``(N,)``): angles ``q`` (rad), rates ``qd``
    (rad/s) and accelerations ``qdd`` (rad/s^2), each ``(N, 3)``, all float64.

    The 2 s reach from rest to rest sampled at 1 Hz, and the torques (N m) that carry the
    memo's first device, with its load, through its middle sample (t = 1 s):

    >>> from chain3dof_cli.motion.model import point_to_point
    >>> from chain3dof_cli.numerics import joint_torques
    >>> from chain3dof_cli.parameters import preset
    >>> tr = point_to_point((0.0, 0.4, 0.8), (1.5, 1.4, -0.6), 2.0).sample(rate=1.0)
    >>> tr.t.tolist(), tr.duration, tr.states().shape
    ([0.0, 1.0, 2.0], 2.0, (3, 9))
    >>> joint_torques(preset("offsets-loaded"), tr.q, tr.qd, tr.qdd).total[1].round(3).tolist()
    [2.165, -35.524, -12.427]
    """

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
        check_span(t)
        if np.max(np.abs(self.q)) > ANGLE_LIMIT:
            raise TrajectoryError(f"an angle is beyond {ANGLE_LIMIT:g} rad, too large for its "
                                  f"sine and cosine to keep any digits")
        if np.any(np.diff(t) <= 0):
            k = int(np.argmax(np.diff(t) <= 0))
            raise TrajectoryError(f"times must increase: t = {float(t[k + 1])!r} follows "
                                  f"{float(t[k])!r}")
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

        >>> still = np.zeros((101, 3))
        >>> tr = Trajectory(np.linspace(0.0, 1.0, 101), still, still, still).every(0.25)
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


def check_span(t):
    """Refuse times whose span overflows (from -1e308 to 1e308 s, say).

    >>> check_span(np.array([-1e308, 1e308]))   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    chain3dof_cli.motion.trajectory.TrajectoryError: the times span more than a double ...
    """
    first, last = float(t[0]), float(t[-1])
    if not math.isfinite(last - first):
        raise TrajectoryError(f"the times span more than a double can hold "
                              f"({first:g} to {last:g} s)")


def read_trajectory(path) -> Trajectory:
    """A trajectory from a CSV file: an optional first line saying what it is (see the module's
    docstring), then a header naming ``t`` and the nine state columns (in any order; other
    columns are ignored).

    Every problem is a :class:`TrajectoryError` whose message names the file and line; a
    states file is refused as one.

    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> path = folder / "turn.csv"
    >>> _ = path.write_text("t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\\n"
    ...                     "0.0,0,1.0,0.5,0,0,0,0,0,0\\n"
    ...                     "0.5,0.25,1.0,0.5,1,0,0,0,0,0\\n")
    >>> tr = read_trajectory(path)
    >>> tr.t.tolist(), tr.q[1].tolist(), tr.qd[1].tolist()
    ([0.0, 0.5], [0.25, 1.0, 0.5], [1.0, 0.0, 0.0])
    >>> states = folder / "states.csv"
    >>> _ = states.write_text("q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\\n0,90,0,0,0,0,0,0,0\\n")
    >>> read_trajectory(states)   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    chain3dof_cli.motion.trajectory.TrajectoryError: .../states.csv is not a trajectory file (no t column): ...
    """
    comments, rows = split_comments(read_csv_rows(path, "trajectory file"))
    if not rows:
        raise TrajectoryError(f"trajectory file {path} is empty")
    start = len(comments) + 1          # the header's line number
    header = [cell.strip() for cell in rows[0]]
    if not is_trajectory(comments, header):
        raise TrajectoryError(
            f"{path} is not a trajectory file (no t column): a states file for torques --input "
            f"is not a motion; a trajectory has the header {','.join(TRAJECTORY_COLUMNS)} "
            f"(s, rad, rad/s, rad/s^2)")
    missing = [name for name in TRAJECTORY_COLUMNS if name not in header]
    if missing:
        raise TrajectoryError(f"trajectory file {path}: the header lacks column(s) "
                              f"{', '.join(missing)} (expected {','.join(TRAJECTORY_COLUMNS)})")
    for n, row in enumerate(rows[1:]):
        if len(row) < len(header):
            raise TrajectoryError(f"{path}, line {n + start + 1}: expected {len(header)} "
                                  f"values, found {len(row)}")
    index = [header.index(name) for name in TRAJECTORY_COLUMNS]
    data = number_table(rows[1:], index, TRAJECTORY_COLUMNS, path, start + 1)
    if data.shape[0] < 2:
        raise TrajectoryError(f"trajectory file {path} needs at least two samples")
    try:
        check_span(data[:, 0])
        steps = np.diff(data[:, 0])
        if np.any(steps <= 0):
            k = int(np.argmax(steps <= 0))
            raise TrajectoryError(f"line {k + start + 2}: times must increase "
                                  f"(t = {float(data[k + 1, 0])!r} after {float(data[k, 0])!r})")
        return Trajectory(data[:, 0], data[:, 1:4], data[:, 4:7], data[:, 7:10])
    except TrajectoryError as error:
        raise TrajectoryError(f"trajectory file {path}: {error}") from None


def write_trajectory(trajectory, path, torques=None):
    """Write a trajectory as CSV in the format :func:`read_trajectory` reads, with the applied
    torques ``torques`` ((N, 3), N m) as columns tau1-tau3 if given.

    >>> import tempfile, pathlib
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "still.csv"
    >>> write_trajectory(Trajectory([0.0, 1.0], np.zeros((2, 3)), np.zeros((2, 3)),
    ...                             np.zeros((2, 3))), path)
    >>> print(path.read_text().splitlines()[0])   # doctest: +ELLIPSIS
    # chain3dof trajectory: t in s; q1-q3 in rad; qd1-qd3 in rad/s; qdd1-qdd3 in rad/s^2; ...
    >>> read_trajectory(path).t.tolist()
    [0.0, 1.0]
    """
    columns, parts = TRAJECTORY_COLUMNS, [trajectory.t, trajectory.states()]
    if torques is not None:
        columns, parts = (*columns, *TORQUE_COLUMNS), [*parts, torques]
    write_table(path, np.column_stack(parts), columns, "trajectory file", comment=UNITS_LINE)


#: The columns ``chain3dof simulate`` adds after the state: the torque applied at each joint.
TORQUE_COLUMNS = ("tau1", "tau2", "tau3")
