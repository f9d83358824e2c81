"""Batch torques: a CSV of states in, a CSV of torques out, evaluated vectorised.

A header row naming the columns q1 q2 q3 qd1 qd2 qd3 qdd1 qdd2 qdd3 (in any order; other
columns are ignored) is optional; without one, each row holds those nine numbers in order.
"""

import csv
import math
import sys

import numpy as np

from .numerics import joint_torques
from .torques import BODIES, STATE_COLUMNS, TERMS


class BatchError(ValueError):
    """A states file that cannot be read as states (one line, for the user)."""


def read_rows(path, what, error=None):
    """The non-blank rows of CSV file ``path``; ``what`` names the file in messages, and
    every failure is an ``error`` (default :class:`BatchError`)."""
    error = error or BatchError
    try:
        with open(path, newline="") as handle:
            return [row for row in csv.reader(handle) if any(cell.strip() for cell in row)]
    except FileNotFoundError:
        raise error(f"{what} not found: {path}") from None
    except (OSError, UnicodeDecodeError, csv.Error) as problem:
        raise error(f"cannot read {what} {path}: {problem}") from None


def number_table(rows, index, names, path, first_line, error=None):
    """A ``(len(rows), len(names))`` float array of the cells ``row[index[k]]``, each finite;
    a bad cell is an ``error`` (default :class:`BatchError`) naming ``path``, its line (the
    rows start at line ``first_line``) and its column ``names[k]``."""
    error = error or BatchError
    table = np.empty((len(rows), len(names)))
    for n, row in enumerate(rows):
        for k, column in enumerate(index):
            cell = row[column].strip()
            try:
                value = float(cell)
            except ValueError:
                raise error(f"{path}, line {n + first_line}: {names[k]} is not a number: "
                            f"{cell!r}") from None
            if not math.isfinite(value):
                raise error(f"{path}, line {n + first_line}: {names[k]} is not finite")
            table[n, k] = value
    return table


def read_states(path):
    """An (N, 9) float array of states from a CSV file."""
    rows = read_rows(path, "states file")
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
    states = read_states(input_path)
    table = np.hstack([states, torques_table(arm, states, rad)])
    header = ",".join((*STATE_COLUMNS, *torque_columns()))
    if output_path is None:
        np.savetxt(sys.stdout, table, delimiter=",", header=header, comments="", fmt="%.17g")
        return
    try:
        np.savetxt(output_path, table, delimiter=",", header=header, comments="", fmt="%.17g")
    except OSError as error:
        raise BatchError(f"cannot write {output_path}: {error.strerror}") from None
