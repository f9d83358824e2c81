"""Batch torques: a CSV of states in, a CSV of torques out, evaluated vectorised.

A header row naming the columns q1 q2 q3 qd1 qd2 qd3 qdd1 qdd2 qdd3 (in any order; other
columns are ignored) is optional; without one, each row holds those nine numbers in order.
A file whose name ends in ``.npy`` is read (or written) as numpy's own format instead: an
N x 9 array of the states in that order in, an N x 39 float64 array out, its columns those of
the CSV's header (the state, then :func:`torque_columns`).  Parquet is not read.
A long batch shows its progress on stderr when stderr is a terminal; Ctrl-C stops it and, the
output being written atomically, leaves no partial file.
"""

import sys

import numpy as np

from ..numerics import joint_torques
from ..torques import BODIES, STATE_COLUMNS, TERMS, in_radians
from ..errors import NUMBER_CHARACTERS, UserError, finite_or_error, torque_quantities
from ..files import (MAX_TABLE_FILE, load_npy_table, number_table, read_bytes, read_csv_rows,
                     write_npy, write_table)

#: A batch of this many rows or more shows progress bars (on a terminal only).
PROGRESS_ROWS = 100_000


class BatchError(UserError):
    """A states file that cannot be read as states (one line, for the user).

    >>> import tempfile
    >>> from pathlib import Path
    >>> path = Path(tempfile.mkdtemp(), "angles-only.csv")
    >>> _ = path.write_text("q1,q2,q3\\n0,60,-30\\n")
    >>> read_states(path)
    Traceback (most recent call last):
    ...
    chain3dof_cli.cli.states_file.BatchError: states file .../angles-only.csv: header lacks column(s) qd1, qd2, qd3, qdd1, qdd2, qdd3
    """


def read_states(path, rad=False, progress=None):
    """An (N, 9) float array of states from a CSV file (degrees unless ``rad``);
    ``progress(count, total)`` is called as its lines are read (see
    :func:`chain3dof_cli.files.read_csv_rows`).  A plain file goes through
    :func:`plain_states` at numpy's speed; anything else (or any fault) is read here cell by
    cell, which names the line and column of the first bad value.

    Two states, in degrees, under a header: link 2 at 60 degrees and link 3 30 back with the
    column turning at 30 deg/s, then the arm held horizontal:

    >>> import tempfile
    >>> from pathlib import Path
    >>> path = Path(tempfile.mkdtemp(), "states.csv")
    >>> _ = path.write_text("q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\\n"
    ...                     "0,60,-30,30,0,0,0,0,0\\n0,90,0,0,0,0,0,0,0\\n")
    >>> read_states(path).tolist()
    [[0.0, 60.0, -30.0, 30.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0, 90.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]]
    """
    fast = plain_states(path, progress)
    if fast is not None:
        return fast
    rows = refuse_trajectory(path, read_csv_rows(path, "states file", progress=progress), rad)
    if not rows:
        raise BatchError(f"states file {path} has no rows")
    first = [cell.strip().lstrip("\ufeff").strip() for cell in rows[0]]
    if set(STATE_COLUMNS) <= set(first):
        index = [first.index(name) for name in STATE_COLUMNS]
        rows, start, width = rows[1:], 2, len(first)
    elif any(cell in STATE_COLUMNS for cell in first):
        missing = [c for c in STATE_COLUMNS if c not in first]
        raise BatchError(f"states file {path}: header lacks column(s) {', '.join(missing)}")
    else:
        index, start, width = list(range(len(STATE_COLUMNS))), 1, len(STATE_COLUMNS)
    if not rows:
        raise BatchError(f"states file {path} has a header but no states")
    wrong = next((n for n, row in enumerate(rows) if len(row) != width), None)
    if wrong is not None:
        raise BatchError(f"{path}, line {wrong + start}: expected {width} values"
                         f"{' (as the header has)' if start == 2 else ''}, "
                         f"found {len(rows[wrong])}")
    return number_table(rows, index, STATE_COLUMNS, path, start)


#: The bytes a plain states file is made of: a number's characters, the comma and the newline.
PLAIN_BYTES = np.zeros(256, dtype=bool)
PLAIN_BYTES[np.frombuffer("".join(sorted(NUMBER_CHARACTERS)).encode("ascii") + b",\n",
                          dtype=np.uint8)] = True


def plain_states(path, progress=None):
    """The (N, 9) states of a plain states file read by ``numpy.loadtxt`` (a block of some
    8 MB at a time, calling ``progress(count, total)`` with its lines), or ``None`` for
    :func:`read_states` to read it cell by cell.  Plain: a regular file within the size bound,
    an optional header of plain names with every state column and no ``t``, then only ASCII
    digits, signs, points, exponents, blanks, commas and newlines (``\\n`` or ``\\r\\n``),
    every row as wide as the header (or 9 wide), every value finite.  No ``#`` line, quote,
    letter or other byte: such files take the careful path, and so does any row numpy
    refuses.

    >>> import tempfile, pathlib
    >>> states = pathlib.Path(tempfile.mkdtemp()) / "states.csv"
    >>> _ = states.write_text("qdd1,qdd2,qdd3,qd1,qd2,qd3,q1,q2,q3,x\\n0,0,0,0,0,0,0,90,0,7\\n")
    >>> plain_states(states).tolist()
    [[0.0, 90.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]]
    >>> _ = states.write_text("q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\\n0,1e999,0,0,0,0,0,0,0\\n")
    >>> plain_states(states) is None      # not finite: read_states names the cell
    True
    """
    import io
    import warnings

    data = read_bytes(path, "states file", MAX_TABLE_FILE).removeprefix(b"\xef\xbb\xbf")
    data = data.replace(b"\r\n", b"\n")
    first, _, body = data.partition(b"\n")
    index, width = list(range(len(STATE_COLUMNS))), len(STATE_COLUMNS)
    if not PLAIN_BYTES[np.frombuffer(first, dtype=np.uint8)].all():
        names = [cell.strip() for cell in first.decode("ascii", "replace").split(",")]
        if not set(STATE_COLUMNS) <= set(names) or "t" in names \
                or not all(name.isidentifier() for name in names):
            return None
        index, width = [names.index(name) for name in STATE_COLUMNS], len(names)
    else:
        body = data
    if not body.strip() or not PLAIN_BYTES[np.frombuffer(body, dtype=np.uint8)].all():
        return None
    blocks, total = [], body.count(b"\n") + 1
    for block in _line_blocks(body):
        try:
            with warnings.catch_warnings():  # a block of blank lines: "no data", and no rows
                warnings.simplefilter("ignore", UserWarning)
                table = np.loadtxt(io.StringIO(block.decode("ascii")), delimiter=",",
                                   comments=None, ndmin=2, dtype=np.float64)
        except ValueError:
            return None
        if table.size and (table.shape[1] != width or not np.isfinite(table).all()):
            return None
        if table.size:
            blocks.append(table[:, index])
        if progress is not None:
            progress(block.count(b"\n"), total)
    return np.ascontiguousarray(np.concatenate(blocks)) if blocks else None


def _line_blocks(data, size=8 * 1024 * 1024):
    """``data`` in pieces of about ``size`` bytes, each ending at a newline (or the end)."""
    start = 0
    while start < len(data):
        end = data.find(b"\n", start + size)
        end = len(data) if end < 0 else end + 1
        yield data[start:end]
        start = end


def refuse_trajectory(path, rows, rad):
    """The rows after any leading ``#`` lines, unless the file is a trajectory file read as
    degrees: a trajectory (:mod:`chain3dof_cli.motion.trajectory`) holds radians, so it is a
    states file only with ``--rad``.

    >>> rows = [["# chain3dof trajectory: t in s; q1-q3 in rad"],
    ...         ["t", *STATE_COLUMNS], ["0", "0", "1.0", "0", "0", "0", "0", "0", "0", "0"]]
    >>> refuse_trajectory("move.csv", rows, rad=True)[0][:3]
    ['t', 'q1', 'q2']
    >>> refuse_trajectory("move.csv", rows, rad=False)
    Traceback (most recent call last):
    ...
    chain3dof_cli.cli.states_file.BatchError: move.csv is a trajectory file (has a t column, radians); torques --input reads a states file in degrees, or this one with --rad
    """
    from ..motion.trajectory import is_trajectory, split_comments

    comments, rows = split_comments(rows)
    if not rad and rows and is_trajectory(comments, rows[0]):
        raise BatchError(f"{path} is a trajectory file (has a t column, radians); torques "
                         f"--input reads a states file in degrees, or this one with --rad")
    return rows


def torque_columns():
    """Names of the output columns after the state: per joint, each term, total, each body.

    >>> columns = torque_columns()
    >>> len(columns), columns[:5], columns[5:10]
    (30, ['tau1_inertial', 'tau1_centrifugal', 'tau1_coriolis', 'tau1_gravity', 'tau1_total'], ['tau1_column', 'tau1_link2', 'tau1_link3', 'tau1_load2', 'tau1_load3'])
    """
    return [f"tau{j}_{name}" for j in (1, 2, 3) for name in (*TERMS, "total", *BODIES)]


def torques_table(arm, states, rad, where="the states"):
    """(N, 30) torques for (N, 9) states given in degrees (or radians with ``rad``); a torque
    that overflows is a :class:`~chain3dof_cli.errors.NotFiniteError` naming the quantity and
    the state (its row among the states of ``where``).

    ``offsets-loaded`` at the two states of :func:`read_states`: joint 2's total (N m) is
    -30.52 (gravity -30.11 and the column's spin -0.42), then -40.47 held horizontal:

    >>> from chain3dof_cli.parameters import preset
    >>> states = np.array([[0, 60, -30, 30, 0, 0, 0, 0, 0], [0, 90, 0, 0, 0, 0, 0, 0, 0]])
    >>> table = torques_table(preset("offsets-loaded"), states, rad=False)
    >>> columns = torque_columns()
    >>> table.shape, table[:, columns.index("tau2_total")].round(3).tolist()
    ((2, 30), [-30.524, -40.466])
    >>> table[0, columns.index("tau2_centrifugal")].round(4)
    np.float64(-0.416)
    """
    radians = in_radians(states, rad)
    t = joint_torques(arm, radians[:, 0:3], radians[:, 3:6], radians[:, 6:9])
    finite_or_error(torque_quantities(t),
                    lambda n: f"for this arm at state {n + 1} of {where}")
    per_joint = [getattr(t, name) for name in (*TERMS, "total")] + [t.bodies[b] for b in BODIES]
    return np.stack([column[:, j] for j in range(3) for column in per_joint], axis=1)


def torques_csv(arm, input_path, output_path, rad):
    """Read states, compute torques, write state and torque columns: as CSV (``output_path``
    ``None`` or ``"-"``: standard output), or as .npy for a path ending in ``.npy`` (either
    side).

    ``chain3dof torques --input states.csv --output torques.csv --preset offsets-loaded``:

    >>> import tempfile
    >>> from pathlib import Path
    >>> from chain3dof_cli.parameters import preset
    >>> folder = Path(tempfile.mkdtemp())
    >>> _ = (folder / "states.csv").write_text("0,90,0,0,0,0,0,0,0\\n")    # no header: in order
    >>> torques_csv(preset("offsets-loaded"), folder / "states.csv", folder / "torques.csv", False)
    >>> header, row = (folder / "torques.csv").read_text().splitlines()
    >>> dict(zip(header.split(","), row.split(",")))["tau2_total"]
    '-40.466250000000002'
    """
    if is_npy(input_path):
        states = load_npy_table(input_path, "states file", STATE_COLUMNS)
    else:
        with Progress("reading states ") as progress:
            states = read_states(input_path, rad, progress)
    table = np.hstack([states, torques_table(arm, states, rad, input_path)])
    to_file = output_path not in (None, "-")
    if to_file and is_npy(output_path):
        write_npy(output_path, table, "torques file")
        return
    with Progress("writing torques") as progress:
        write_table(output_path, table, (*STATE_COLUMNS, *torque_columns()), "torques file",
                    progress if to_file else None)


def is_npy(path):
    """Whether ``path`` names a .npy file (by its extension, in any case).

    >>> is_npy("states.NPY"), is_npy("states.csv"), is_npy("-")
    (True, False, False)
    """
    return str(path).lower().endswith(".npy")


class Progress:
    """A progress bar on stderr for a long batch, shown only when stderr is a terminal (a
    pipe or a log gets nothing); called as ``progress(count, total)``, it starts on the
    first call that says the work is long.

    Here stderr is not a terminal, so even a million rows draw no bar:

    >>> with Progress("reading states ") as progress:
    ...     progress(10_000, 1_000_000)
    >>> progress.bar is None
    True
    """

    def __init__(self, label):
        self.label, self.bar = label, None

    def __enter__(self):
        return self

    def __call__(self, count, total):
        if self.bar is None:
            if total < PROGRESS_ROWS or not sys.stderr.isatty():
                return
            import click

            self.bar = click.progressbar(length=total, label=self.label, file=sys.stderr)
            self.bar.__enter__()
        self.bar.update(count)

    def __exit__(self, *exc):
        if self.bar is not None:
            self.bar.__exit__(*exc)
