"""Batch torques: a CSV of states in, a CSV of torques out, evaluated vectorised.

A header row naming the columns q1 q2 q3 qd1 qd2 qd3 qdd1 qdd2 qdd3 (in any order; other
columns are ignored) is optional; without one, each row holds those nine numbers in order.
"""

import numpy as np

from ..numerics import joint_torques
from ..torques import BODIES, STATE_COLUMNS, TERMS
from ..errors import UserError
from ..files import number_table, read_csv_rows, write_table


class BatchError(UserError):
    """A states file that cannot be read as states (one line, for the user)."""


def read_states(path, rad=False):
    """An (N, 9) float array of states from a CSV file (degrees unless ``rad``)."""
    rows = refuse_trajectory(path, read_csv_rows(path, "states file"), rad)
    if not rows:
        raise BatchError(f"states file {path} has no rows")
    first = [cell.strip() for cell in rows[0]]
    if set(STATE_COLUMNS) <= set(first):
        index = [first.index(name) for name in STATE_COLUMNS]
        rows = rows[1:]
        start = 2
    elif any(cell in STATE_COLUMNS for cell in first):
        missing = [c for c in STATE_COLUMNS if c not in first]
        raise BatchError(f"states file {path}: header lacks column(s) {', '.join(missing)}")
    else:
        index = list(range(len(STATE_COLUMNS)))
        start = 1
    if not rows:
        raise BatchError(f"states file {path} has a header but no states")
    for n, row in enumerate(rows):
        if len(row) < len(STATE_COLUMNS) or (index == list(range(9)) and len(row) != 9):
            raise BatchError(f"{path}, line {n + start}: expected 9 values, found {len(row)}")
    return number_table(rows, index, STATE_COLUMNS, path, start)


def refuse_trajectory(path, rows, rad):
    """The rows after any leading ``#`` lines, unless the file is a trajectory file read as
    degrees: a trajectory (:mod:`chain3dof_cli.motion.trajectory`) holds radians, so it is a
    states file only with ``--rad``."""
    from ..motion.trajectory import is_trajectory, split_comments

    comments, rows = split_comments(rows)
    if not rad and rows and is_trajectory(comments, rows[0]):
        raise BatchError(f"{path} is a trajectory file (has a t column, radians); torques "
                         f"--input reads a states file in degrees, or this one with --rad")
    return rows


def torque_columns():
    """Names of the output columns after the state: per joint, each term, total, each body."""
    return [f"tau{j}_{name}" for j in (1, 2, 3) for name in (*TERMS, "total", *BODIES)]


def torques_table(arm, states, rad):
    """(N, 30) torques for (N, 9) states given in degrees (or radians with ``rad``)."""
    radians = states if rad else np.radians(states)
    t = joint_torques(arm, radians[:, 0:3], radians[:, 3:6], radians[:, 6:9])
    per_joint = [getattr(t, name) for name in (*TERMS, "total")] + [t.bodies[b] for b in BODIES]
    return np.stack([column[:, j] for j in range(3) for column in per_joint], axis=1)


def torques_csv(arm, input_path, output_path, rad):
    """Read states, compute torques, write state and torque columns as CSV."""
    states = read_states(input_path, rad)
    table = np.hstack([states, torques_table(arm, states, rad)])
    write_table(output_path, table, (*STATE_COLUMNS, *torque_columns()), "torques file")
