"""Hostile input and faults (issue 14), case by case: every case the issue lists is a row of a
table here, run the way a user meets it (the CLI in-process, or a real process where a pipe, a
signal, a terminal or a full disk is the point).

Each failing case must print one error line (a usage error adds click's hint line) and exit
2; each succeeding one prints finite numbers only.
"""

import csv
import errno
import glob
import io
import json
import math
import os
import pty
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from contract import error_line, holds, run
from chain3dof_cli import files
from chain3dof_cli.parameters import Arm, ArmError

CHAIN3DOF = Path(sys.executable).with_name("chain3dof")
STATES_HEADER = "q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3"

# --- results that overflow ------------------------------------------------------------------

OVERFLOWS = [
    (("--q", 0, 0, 0, "--qd", 1e200, 0, 0), "torque at joint 2 overflows"),
    (("--q", 0, 1e308, 1e308, "--rad"), "torques overflow"),
    (("--q", 0, 1, 2, "--param", "m2=1e308", "--format", "json"), "torque at joint 2 overflows"),
    (("--q", 0, 1, 2, "--param", "m2=1e308", "--format", "csv"), "torque at joint 2 overflows"),
    (("--q", 0, 1, 2, "--param", "m2=1e308"), "torque at joint 2 overflows"),
    (("--q", 10, 20, 30, "--qd", 1e150, 1e150, 1e150, "--param", "m2=1e308", "--param",
      "m3=1e308"), "overflows (not finite) for this arm and state"),
    (("--q", 0, 0, 0, "--gravity", 0, 0, 1e308, "--param", "m2=1e308"), "overflows"),
]


@pytest.mark.parametrize("args, needle", OVERFLOWS,
                         ids=[" ".join(map(str, a)) for a, _ in OVERFLOWS])
def test_a_torque_that_overflows_is_named_not_printed(args, needle):
    r = run("torques", *args)
    assert r.stdout == ""
    assert needle in error_line(r)


def test_huge_but_finite_torques_print_in_the_table():
    r = holds(run("torques", "--q", 0, 90, 0, "--param", "m2=1e300"))
    total = next(line for line in r.stdout.splitlines() if line.strip().startswith("total"))
    assert float(total.split()[2]) == pytest.approx(-9.81 * (1e300 * 0.25), rel=1e-3)


def test_a_batch_that_overflows_names_the_state(tmp_path):
    states = tmp_path / "states.csv"
    states.write_text("0,0,0,0,0,0,0,0,0\n0,0,0,1e200,0,0,0,0,0\n")
    line = error_line(run("torques", "--input", states))
    assert "torque at joint 2 overflows" in line and "state 2 of" in line


def test_an_animation_whose_torques_overflow_is_refused(tmp_path):
    page = tmp_path / "a.html"
    error_line(run("animate", "--demo", "ice-skater", "--output", page, "--param", "M3=1e308"))
    trajectory = tmp_path / "t.csv"
    trajectory.write_text("t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n0,0,1,0,0,0,0,0,0,0\n"
                          "1,0,1,0,1e200,0,0,0,0,0\n")
    line = error_line(run("animate", "--input", trajectory, "--output", page))
    assert "overflows (not finite) for this arm at t = 1.0 s" in line
    assert not page.exists()


# --- arm files -------------------------------------------------------------------------------

ARM_FILES = [
    ("binary", bytes(range(256)) * 4, "not UTF-8 text"),
    ("latin-1", "m2 = 3  # café\n".encode("latin-1"), "not UTF-8 text"),
    ("utf-16", "m2 = 3\n".encode("utf-16"), "not UTF-8 text"),
    ("gravity = 5", b"gravity = 5\n", "gravity must be three finite numbers"),
    ("gravity = true", b"gravity = true\n", "gravity must be three finite numbers"),
    ("gravity = a date", b"gravity = 1979-05-27\n", "gravity must be three finite numbers"),
    ("gravity = a string", b"gravity = 'down'\n", "gravity must be three finite numbers"),
    ("gravity of two", b"gravity = [0, -9.81]\n", "gravity must be three finite numbers"),
    ("gravity inf", b"gravity = [0, 0, -inf]\n", "gravity must be three finite numbers"),
    ("5,000 digits", b"m2 = " + b"1" * 5000 + b"\n", "more than 40 digits"),
    ("41 digits", b"m2 = " + b"1" * 41 + b"\n", "more than 40 digits"),
    ("arrays 1,000 deep", b"x = " + b"[" * 1000 + b"]" * 1000 + b"\n", "nested too deeply"),
    ("tables 1,000 deep", b"x = " + b"{a = " * 1000 + b"1" + b"}" * 1000 + b"\n",
     "nested too deeply"),
    ("10^5 dotted keys", "\n".join(f"a.k{i} = 1" for i in range(100_000)).encode(),
     "too large"),
    ("10^4 dotted keys", "\n".join(f"k{i} = 1" for i in range(5_000)).encode(), "too long"),
    ("a text with 1_0", b"m2 = '1_0'\n", "must be a number"),
    ("a text in Arabic digits", "m2 = '١٢'\n".encode(), "must be a number"),
    ("an array for a mass", b"m2 = [1]\n", "must be a number"),
]


@pytest.mark.parametrize("content, needle", [c[1:] for c in ARM_FILES],
                         ids=[c[0] for c in ARM_FILES])
def test_hostile_arm_files_are_one_line(tmp_path, content, needle):
    arm = tmp_path / "arm.toml"
    arm.write_bytes(content)
    assert needle in error_line(run("torques", "--q", 0, 1, 2, "--arm", arm))


def test_an_arm_file_with_a_byte_order_mark_is_read(tmp_path):
    arm = tmp_path / "arm.toml"
    arm.write_bytes(b"\xef\xbb\xbfm2 = 3.5\ngravity = [0, 0, -9]\n")
    out = json.loads(holds(run("torques", "--q", 0, 1, 2, "--arm", arm, "--format", "json")).stdout)
    assert out["arm"]["m2"] == 3.5 and out["arm"]["gravity"] == [0.0, 0.0, -9.0]


# --- special files ---------------------------------------------------------------------------

def _special(kind, tmp_path):
    if kind == "fifo":
        path = tmp_path / "fifo"
        os.mkfifo(path)
        return path
    return {"/dev/zero": "/dev/zero", "folder": tmp_path}[kind]


SPECIAL_USES = [
    ("torques --arm", lambda p, out: ("torques", "--q", 0, 0, 0, "--arm", p)),
    ("torques --input", lambda p, out: ("torques", "--input", p)),
    ("params --arm", lambda p, out: ("params", "--arm", p)),
    ("animate --input", lambda p, out: ("animate", "--input", p, "--output", out / "a.html")),
    ("simulate --target", lambda p, out: ("simulate", "--target", p, "--output", out / "s.csv")),
    ("simulate --arm", lambda p, out: ("simulate", "--q0", 0, 0, 0, "--duration", 1, "--arm", p,
                                       "--output", out / "s.csv")),
]


@pytest.mark.parametrize("kind", ["/dev/zero", "fifo", "folder"])
@pytest.mark.parametrize("use", [u[1] for u in SPECIAL_USES], ids=[u[0] for u in SPECIAL_USES])
def test_special_files_are_refused_without_reading(tmp_path, kind, use):
    """/dev/zero would grow memory without bound and a FIFO would block forever: a reader
    takes regular files only, and says so before it opens one."""
    line = error_line(run(*use(_special(kind, tmp_path), tmp_path)))
    assert "not a regular file" in line or "is a folder" in line or "is a directory" in line


# --- CSV states ------------------------------------------------------------------------------

def _batch(tmp_path, text, *options):
    path = tmp_path / "states.csv"
    path.write_bytes(text.encode() if isinstance(text, str) else text)
    return run("torques", "--input", path, *options)


def test_extra_leading_columns_are_ignored(tmp_path):
    r = holds(_batch(tmp_path, f"label,run,{STATES_HEADER}\nfirst,0.5,0,90,0,0,0,0,0,0,0\n"))
    row = next(csv.DictReader(io.StringIO(r.stdout)))
    assert float(row["q2"]) == 90 and float(row["tau2_gravity"]) == pytest.approx(
        -9.81 * (2.0 * 0.25 + 1.5 * 0.75))


def test_rows_shorter_than_the_header_say_so(tmp_path):
    line = error_line(_batch(tmp_path, f"a,b,{STATES_HEADER}\n0,0,0,0,0,0,0,0,0\n"))
    assert "line 2: expected 11 values (as the header has), found 9" in line


def test_a_byte_order_mark_before_the_header(tmp_path):
    r = holds(_batch(tmp_path, b"\xef\xbb\xbf" + f"{STATES_HEADER}\n0,90,0,0,0,0,0,0,0\n".encode()))
    assert len(r.stdout.splitlines()) == 2


BAD_CELLS = [("1_0", "not a number"), ("١٢", "not a number"), ("0x10", "not a number"),
             ("inf", "not finite"), ("1e400", "not finite"),
             ("", "not a number"), ("1,5", "expected 9 values")]


@pytest.mark.parametrize("cell, needle", BAD_CELLS, ids=[c for c, _ in BAD_CELLS])
def test_csv_cells_are_read_strictly(tmp_path, cell, needle):
    text = f"{STATES_HEADER}\n0,0,0,0,0,0,0,0,0\n0,0,{cell},0,0,0,0,0,0\n"
    line = error_line(_batch(tmp_path, text))
    assert needle in line and (needle.startswith("expected") or "line 3: q3" in line)


def test_a_batch_is_csv_only(tmp_path):
    line = error_line(_batch(tmp_path, "0,0,0,0,0,0,0,0,0\n", "--format", "json"))
    assert "--format json goes with one state" in line
    csv_out = holds(_batch(tmp_path, "0,0,0,0,0,0,0,0,0\n", "--format", "csv")).stdout
    assert csv_out.startswith("q1,")


# --- smaller things --------------------------------------------------------------------------

def test_messages_show_numbers_plainly():
    with pytest.raises(ArmError) as caught:
        Arm(m2=np.float64(-1.0))
    assert str(caught.value) == "m2 is a mass and cannot be negative (-1.0)"
    with pytest.raises(ArmError) as caught:
        Arm(gravity=(np.float64(0.0), np.float64(-9.81)))
    assert "np." not in str(caught.value) and "(0.0, -9.81)" in str(caught.value)


STRICT_NUMBERS = [("--q", "١٢"), ("--q", "1_0"), ("--q", "0x1"), ("--q", " "), ("--qd", "nan"),
                  ("--gravity", "−9.81")]   # the last is a Unicode minus sign


@pytest.mark.parametrize("option, text", STRICT_NUMBERS, ids=[t for _, t in STRICT_NUMBERS])
def test_numbers_on_the_command_line_are_ascii(option, text):
    args = ["torques", "--q", 0, 0, 0]
    args += [option, text, 0, 0] if option != "--q" else []
    if option == "--q":
        args[2] = text
    assert "--" + option.lstrip("-") in error_line(run(*args))


def test_a_repeated_param_is_fine_a_repeated_preset_is_not():
    out = json.loads(holds(run("torques", "--q", 0, 0, 0, "--param", "m2=3", "--param", "m3=4",
                               "--format", "json")).stdout)
    assert (out["arm"]["m2"], out["arm"]["m3"]) == (3.0, 4.0)
    for option, value in [("--preset", "offsets"), ("--format", "csv"), ("--arm", "a.toml"),
                          ("--gravity", "0 0 -9")]:
        twice = [option, *value.split()] * 2
        assert "given more than once" in error_line(run("torques", "--q", 0, 0, 0, *twice))


@pytest.mark.parametrize("group", [(), ("exercises",)])
def test_a_bare_group_shows_its_help(group):
    r = run(*group)
    assert r.returncode == 2 and r.stderr.startswith("Usage: chain3dof")
    assert len(r.stderr.splitlines()) > 5 and "Commands:" in r.stderr


def test_usage_errors_keep_the_hint():
    r = run("torques", "--bogus")
    assert error_line(r) == "chain3dof: error: No such option '--bogus'."
    assert r.stderr.splitlines()[1] == "Try 'chain3dof torques --help' for help."


def test_a_closed_stdout_exits_141_quietly(tmp_path):
    states = tmp_path / "states.csv"
    np.savetxt(states, np.zeros((3000, 9)), delimiter=",")
    process = subprocess.Popen([CHAIN3DOF, "torques", "--input", states],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    process.stdout.readline()
    process.stdout.close()
    assert process.wait(timeout=60) == 141
    assert process.stderr.read() == b""


# --- no half-written files -------------------------------------------------------------------

@pytest.fixture(params=["tmpfs", "simulated"])
def full_disk(request, tmp_path, monkeypatch):
    """A folder whose disk is full: a 64 KiB tmpfs (mounted if this process may), or a folder
    where every fsync of a file in it fails with ENOSPC (what a full disk says when the data
    reach it)."""
    folder = tmp_path / "full"
    folder.mkdir()
    if request.param == "tmpfs":
        mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", folder],
                                 capture_output=True)
        if mounted.returncode != 0:
            pytest.skip(f"cannot mount a tmpfs here: {mounted.stderr.decode().strip()}")
        request.addfinalizer(lambda: subprocess.run(["umount", "-l", folder]))
    else:
        real_fsync = os.fsync

        def fsync(fd):
            if Path(os.readlink(f"/proc/self/fd/{fd}")).parent == folder:
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
            real_fsync(fd)
        monkeypatch.setattr(files.os, "fsync", fsync)
    return folder


def _outputs(tmp_path):
    states = tmp_path / "states.csv"
    np.savetxt(states, np.random.default_rng(3).uniform(-90, 90, (400, 9)), delimiter=",",
               header=STATES_HEADER, comments="")
    return {
        "torques --output": lambda out: ("torques", "--input", states, "--output", out),
        "animate --output": lambda out: ("animate", "--demo", "ice-skater", "--output", out),
        "simulate --animate": lambda out: ("simulate", "--q0", 0, 60, 30, "--duration", 0.5,
                                           "--output", tmp_path / "sim.csv", "--animate", out),
    }


@pytest.mark.parametrize("command", ["torques --output", "animate --output", "simulate --animate"])
def test_a_full_disk_leaves_the_old_file_and_no_partial_one(tmp_path, full_disk, command):
    old = full_disk / "out.file"
    old.write_text("the old output\n")
    line = error_line(run(*_outputs(tmp_path)[command](old)))
    assert "cannot write" in line and str(old) in line and "No space left" in line
    assert old.read_text() == "the old output\n"
    assert sorted(p.name for p in full_disk.iterdir()) == ["out.file"]


def test_ctrl_c_during_a_large_write_leaves_no_partial_file(big_batch, tmp_path):
    out = tmp_path / "torques.csv"
    out.write_text("the old output\n")
    process = subprocess.Popen([CHAIN3DOF, "torques", "--input", big_batch, "--output", out],
                               stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not glob.glob(str(tmp_path / ".torques.csv.*.part")):
        assert process.poll() is None and time.monotonic() < deadline, "never started writing"
        time.sleep(0.02)
    process.send_signal(signal.SIGINT)
    stderr = process.stderr.read()
    assert process.wait(timeout=60) == 130
    assert stderr.strip().splitlines() == [
        "chain3dof: interrupted; no output file was left half-written"]
    assert out.read_text() == "the old output\n"
    assert [p.name for p in tmp_path.iterdir()] == ["torques.csv"]


@pytest.fixture(scope="module")
def big_batch(tmp_path_factory):
    """A batch long enough to show progress (chain3dof_cli.cli.states_file.PROGRESS_ROWS)."""
    from chain3dof_cli.cli.states_file import PROGRESS_ROWS

    path = tmp_path_factory.mktemp("big") / "states.csv"
    states = np.random.default_rng(5).uniform(-90, 90, (PROGRESS_ROWS + 1000, 9))
    np.savetxt(path, states, delimiter=",", fmt="%.6g", header=STATES_HEADER, comments="")
    return path


def test_a_long_batch_shows_progress_on_a_terminal(big_batch, tmp_path):
    out = tmp_path / "torques.csv"
    master, slave = pty.openpty()
    process = subprocess.Popen([CHAIN3DOF, "torques", "--input", big_batch, "--output", out],
                               stderr=slave)
    os.close(slave)
    shown = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:  # the terminal closed with the process
            break
        if not chunk:
            break
        shown += chunk
    assert process.wait(timeout=120) == 0
    assert b"reading states" in shown and b"writing torques" in shown and b"100%" in shown
    with open(out) as written, open(big_batch) as read:
        assert sum(1 for _ in written) == sum(1 for _ in read)
    # Without a terminal nothing is shown: the Ctrl-C test above reads stderr from a pipe.


def test_writes_leave_no_temporary_file_and_keep_permissions(tmp_path):
    out = tmp_path / "torques.csv"
    states = tmp_path / "states.csv"
    states.write_text("0,0,0,0,0,0,0,0,0\n")
    holds(run("torques", "--input", states, "--output", out))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["states.csv", "torques.csv"]
    assert out.stat().st_mode & 0o777 == 0o666 & ~_umask()
    assert all(math.isfinite(float(x)) for x in out.read_text().splitlines()[1].split(","))


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def test_running_out_of_memory_is_one_line(monkeypatch):
    """A request too big for this machine (the last resort behind every bound above)."""
    from chain3dof_cli.cli import report

    def exhausted(*args):
        raise MemoryError()
    monkeypatch.setattr(report, "render_params", exhausted)
    assert error_line(run("params")) == "chain3dof: error: not enough memory for this request"


def test_an_output_that_is_a_stream_is_written_not_replaced(tmp_path):
    """A FIFO (like /dev/null or /dev/stdout, which the test leaves alone) cannot be renamed
    over: it is written to, and stays a FIFO."""
    import stat
    import threading

    states = tmp_path / "states.csv"
    states.write_text("0,90,0,0,0,0,0,0,0\n")
    fifo = tmp_path / "out.fifo"
    os.mkfifo(fifo)
    received = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_text()))
    reader.start()
    holds(run("torques", "--input", states, "--output", fifo))
    reader.join(timeout=60)
    assert received[0].startswith("q1,q2") and len(received[0].splitlines()) == 2
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)


def test_a_linked_output_keeps_its_link_and_an_old_file_its_permissions(tmp_path):
    states = tmp_path / "states.csv"
    states.write_text("0,90,0,0,0,0,0,0,0\n")
    target = tmp_path / "real.csv"
    target.write_text("old\n")
    target.chmod(0o600)
    link = tmp_path / "link.csv"
    link.symlink_to(target)
    holds(run("torques", "--input", states, "--output", link))
    assert link.is_symlink() and target.read_text().startswith("q1,")
    assert target.stat().st_mode & 0o777 == 0o600
    with pytest.raises(files.FileError, match="is a folder"):
        files.write_text(tmp_path, "text")


@pytest.mark.parametrize("args", [("--param", "m2=" + "9" * 100_000 + "x"),
                                  ("--preset", "p" * 100_000), ("--qd", "7" * 100_000 + "_", 0, 0)],
                         ids=["param", "preset", "qd"])
def test_a_long_text_is_not_repeated_whole(args):
    line = error_line(run("torques", "--q", 0, 0, 0, *args))
    assert len(line) <= 400 + len("chain3dof: error: ") and "characters" in line
