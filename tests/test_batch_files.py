"""The files of a batch (``chain3dof torques --input/--output``): .npy in and out, hostile
.npy files each refused in one line, and the fast reading of a plain CSV file giving what the
careful cell-by-cell reading gives."""

import io
import os

import numpy as np
import pytest

from contract import error_line, holds, run
from chain3dof_cli.cli import states_file
from chain3dof_cli.cli.states_file import plain_states, read_states, torque_columns
from chain3dof_cli.torques import STATE_COLUMNS

STATES = np.random.default_rng(15).uniform(-90, 90, (40, 9))


def _written_npy(path, array, **kwargs):
    with open(path, "wb") as handle:    # numpy.save(path) would add .npy to a .NPY name
        np.save(handle, array, **kwargs)
    return path


# --- .npy in and out --------------------------------------------------------------------------

def test_npy_in_and_out_give_the_numbers_of_the_csv_batch(tmp_path):
    source = _written_npy(tmp_path / "states.npy", STATES)
    csv_source = tmp_path / "states.csv"
    np.savetxt(csv_source, STATES, delimiter=",", fmt="%.17g", header=",".join(STATE_COLUMNS),
               comments="")
    holds(run("torques", "--input", source, "--output", tmp_path / "t.npy"))
    holds(run("torques", "--input", csv_source, "--output", tmp_path / "t.csv"))
    written = np.load(tmp_path / "t.npy", allow_pickle=False)
    with open(tmp_path / "t.csv") as handle:
        header = handle.readline().strip().split(",")
        table = np.loadtxt(handle, delimiter=",")
    assert header == [*STATE_COLUMNS, *torque_columns()]
    assert written.shape == (40, 39) and written.dtype == np.float64
    assert np.array_equal(written, table)             # %.17g reads back the same float64
    assert sorted(p.name for p in tmp_path.iterdir()) == ["states.csv", "states.npy",
                                                          "t.csv", "t.npy"]


def test_npy_of_integers_and_npy_to_standard_output(tmp_path):
    source = _written_npy(tmp_path / "states.NPY", np.array([[0, 90, 0, 0, 0, 0, 0, 0, 0]]))
    out = holds(run("torques", "--input", source)).stdout.splitlines()
    assert out[0].startswith("q1,q2,q3,") and out[1].startswith("0,90,0,")


def _huge_header(path):
    """A .npy file whose header is 20,000 bytes long (numpy's own bound is 10,000)."""
    header = "{'descr': '<f8', 'fortran_order': False, 'shape': (1, 9), }"
    header = header + " " * (20_000 - len(header) - 1) + "\n"
    path.write_bytes(b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little")
                     + header.encode() + np.zeros(9).tobytes())
    return path


def _bytes(data):
    """A maker of a file holding ``data``."""
    def make(path):
        path.write_bytes(data)
        return path
    return make


def _longer(path):
    path.write_bytes(_written_npy(path, STATES).read_bytes() + b"\0")
    return path


def _fifo(path):
    os.mkfifo(path)
    return path


def _truncated(path):
    _written_npy(path, STATES)
    path.write_bytes(path.read_bytes()[:-5])
    return path


HOSTILE_NPY = [
    ("truncated", _truncated, "is truncated: its header says 40 x 9 float64"),
    ("too long", _longer, "is too long"),
    ("complex", lambda p: _written_npy(p, STATES.astype(complex)), "not real numbers"),
    ("strings", lambda p: _written_npy(p, STATES.astype(str)), "not real numbers"),
    ("structured", lambda p: _written_npy(p, np.zeros(3, dtype=[("q1", float)])),
     "not real numbers"),
    ("object array", lambda p: _written_npy(p, np.array([[None] * 9], dtype=object),
                                            allow_pickle=True), "holds Python objects"),
    ("huge header", _huge_header, "its header is longer than 10000 bytes"),
    ("fortran order", lambda p: _written_npy(p, np.asfortranarray(STATES)), "Fortran order"),
    ("zero rows", lambda p: _written_npy(p, np.zeros((0, 9))), "has no rows"),
    ("one-dimensional", lambda p: _written_npy(p, np.zeros(9)), "shape (9,); expected (N, 9)"),
    ("eight columns", lambda p: _written_npy(p, np.zeros((3, 8))), "shape (3, 8)"),
    ("NaN", lambda p: _written_npy(p, np.where(np.arange(9) == 4, np.nan, STATES)),
     "row 1: qd2 is not finite: nan"),
    ("infinity", lambda p: _written_npy(p, np.vstack([STATES[:2], [[np.inf] + [0] * 8]])),
     "row 3: q1 is not finite: inf"),
    ("a CSV named .npy", _bytes(b"0,0,0,0,0,0,0,0,0\n"),
     "is not a .npy file numpy can read safely"),
    ("empty", _bytes(b""), "is not a .npy file numpy can read safely"),
    ("a FIFO", _fifo, "is not a regular file"),
]


@pytest.mark.parametrize("name, make, needle", HOSTILE_NPY, ids=[c[0] for c in HOSTILE_NPY])
def test_a_hostile_npy_input_is_one_line_and_leaves_the_output_alone(tmp_path, name, make,
                                                                     needle):
    source = make(tmp_path / "states.npy")
    target = tmp_path / "torques.npy"
    target.write_bytes(b"the old output")
    line = error_line(run("torques", "--input", source, "--output", target))
    assert needle in line and "states file" in line, line
    assert target.read_bytes() == b"the old output"


def test_an_npy_output_that_cannot_be_written_is_one_line(tmp_path):
    source = _written_npy(tmp_path / "states.npy", STATES)
    line = error_line(run("torques", "--input", source, "--output",
                          tmp_path / "missing" / "t.npy"))
    assert "cannot write torques file" in line


# --- the fast reading of a plain CSV file -----------------------------------------------------

def _careful(path, monkeypatch):
    """What read_states gives when the fast path declines."""
    with monkeypatch.context() as patch:
        patch.setattr(states_file, "plain_states", lambda path, progress=None: None)
        return read_states(path)


PLAIN = [
    ("no header", "", lambda text: text),
    ("header", ",".join(STATE_COLUMNS) + "\n", lambda text: text),
    ("header reordered, extra column, BOM, CRLF, blank lines",
     "\ufeffextra , " + ",".join(reversed(STATE_COLUMNS)) + "\r\n",
     lambda text: text.replace("\n", "\r\n\r\n")),
]


@pytest.mark.parametrize("name, header, dress", PLAIN, ids=[c[0] for c in PLAIN])
def test_a_plain_csv_reads_fast_as_it_reads_carefully(tmp_path, monkeypatch, name, header,
                                                      dress):
    values = np.round(STATES, 6)
    columns = values[:, ::-1] if "reordered" in name else values
    body = io.StringIO()
    extra = np.arange(len(values))[:, None] if "extra" in name else np.empty((len(values), 0))
    np.savetxt(body, np.hstack([extra, columns]), delimiter=",", fmt="%.10g")
    path = tmp_path / "states.csv"
    path.write_bytes((header + dress(body.getvalue())).encode())
    fast = plain_states(path)
    assert fast is not None
    assert np.array_equal(fast, values) and np.array_equal(_careful(path, monkeypatch), values)


NOT_PLAIN = [
    ("a comment line", "# a note\n0,0,0,0,0,0,0,0,0\n"),
    ("a quoted cell", '"0",0,0,0,0,0,0,0,0\n'),
    ("a blank-only line", "0,0,0,0,0,0,0,0,0\n   \n0,0,0,0,0,0,0,0,0\n"),
    ("an underscore", "1_0,0,0,0,0,0,0,0,0\n"),
    ("nan", "nan,0,0,0,0,0,0,0,0\n"),
    ("an overflow", "1e999,0,0,0,0,0,0,0,0\n"),
    ("a short row", "0,0,0,0,0,0,0,0,0\n0,0,0\n"),
    ("a bare CR", "0,0,0,0,0,0,0,0,0\r0,0,0,0,0,0,0,0,0\n"),
    ("a trajectory header", "t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n0,0,0,0,0,0,0,0,0,0\n"),
    ("a header without qdd3", "q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2\n0,0,0,0,0,0,0,0\n"),
]


@pytest.mark.parametrize("name, text", NOT_PLAIN, ids=[c[0] for c in NOT_PLAIN])
def test_a_file_that_is_not_plain_takes_the_careful_path(tmp_path, monkeypatch, name, text):
    """The fast path declines, and the careful path reads the file or names its fault in one
    line, as it always did."""
    path = tmp_path / "states.csv"
    path.write_text(text, newline="")
    assert plain_states(path) is None
    result = run("torques", "--input", path)
    rows = {"a comment line": 1, "a quoted cell": 1, "a blank-only line": 2, "a bare CR": 2}
    if name in rows:
        assert holds(result).stdout.count("\n") == 1 + rows[name]
    else:
        error_line(result)
