"""Bounded work and the one-line contract for motions (issue 14): every hostile request to
`chain3dof simulate` or a hostile trajectory file is refused with one line and exit 2 before
(or, where the start cannot foresee it, soon after) it costs much; the refusal says how to ask
for more; a file of the wrong kind is refused; a long run shows progress on a terminal and
stops cleanly on Ctrl-C."""

import os
import pty
import select
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from chain3dof_cli.motion.demos import DEMOS
from chain3dof_cli.motion.simulation import (STABLE_STEP, Budget, StateDynamics, controller,
                                             fewest_steps, simulate, track)
from chain3dof_cli.motion.trajectory import TRAJECTORY_COLUMNS, write_trajectory
from chain3dof_cli.parameters import preset
from contract import error_line

FREE = ["--q0", "0", "30", "0", "--duration", "1"]
REACH = ["--control", "pd", "--demo", "reach"]


def refused(done, *words):
    """Exit 2 with one line on stderr that holds ``words``, and no traceback."""
    error_line(done)
    for word in words:
        assert word in done.stderr, done.stderr
    return done.stderr


# Each case of issue 14, with what the refusal must say.  "budget of 100000 rows" and
# "budget of 10000" are refusals before any step is taken; the qd0 = 1e6 deg/s case is
# foreseen only once running, and must stop at a tenth of the step budget.
CASES = [
    (["--q0", "0", "30", "0", "--duration", "1e9"], ["budget of 100000 rows", "--max-rows"]),
    ([*FREE, "--rate", "1e300"], ["more than 1e18 rows", "--max-rows"]),
    ([*REACH, "--speed", "1e-300"], ["budget of 100000 rows", "--max-rows"]),
    ([*REACH, "--kp", "1e12", "1e12", "1e12"], ["budget of 10000", "--max-steps"]),
    ([*FREE, "--qd0", "1e300", "0", "0"], ["theta_ddot is not finite"]),
    ([*FREE, "--param", "m3=1e308", "--param", "l3=1e3"], ["mass matrix overflows"]),
    ([*FREE, "--param", "m2=1e308"], ["singular mass matrix"]),
    ([*FREE, "--gravity", "0", "0", "-1e300"], ["budget of 10000", "--max-steps"]),
    (["--q0", "0", "30", "0", "--duration", "1e3"], ["100001 rows", "--max-rows"]),
    ([*FREE, "--rate", "1e7"], ["budget of 100000 rows", "--max-rows"]),
    ([*FREE, "--qd0", "1e6", "1e6", "1e6"], ["took 1000 steps", "--max-steps"]),
    ([*REACH, "--kd", "1e300", "1e300", "1e300"], ["budget of 10000", "--max-steps"]),
    ([*REACH, "--speed", "1e300"], ["too large"]),
    (["--q0", "1e308", "0", "0", "--duration", "1"], ["beyond 1e+09 rad"]),
    ([*REACH, "--max-steps", "50"], ["budget of 50", "--max-steps"]),
    (["--control", "computed-torque", "--demo", "ice-skater", "--max-rows", "100"],
     ["beyond the budget of 100 rows"]),
]


@pytest.mark.parametrize("args, words", CASES, ids=[" ".join(c[0]) for c in CASES])
def test_simulate_refuses_unbounded_work_in_one_line(cli, tmp_path, args, words):
    out = tmp_path / "out.csv"
    refused(cli("simulate", *args, "--output", out), *words)
    assert not out.exists()


def test_asking_for_more_is_granted(cli, tmp_path):
    out = tmp_path / "out.csv"
    args = ["simulate", "--q0", "0", "30", "0", "--duration", "3", "--output", out]
    refused(cli(*args, "--max-rows", "300"), "301 rows", "--max-rows")
    done = cli(*args, "--max-rows", "301")
    assert done.returncode == 0, done.stderr
    assert len(out.read_text().splitlines()) == 2 + 301   # units line, header, rows


def test_the_step_bound_uses_dop853s_stability_region():
    # The largest |h lambda| in DOP853's region of absolute stability, from scipy's own
    # tableau: STABLE_STEP may not be below it (the bound would not be a bound) and is
    # within a tenth of it (the bound is not slack).
    from scipy.integrate._ivp import dop853_coefficients as tableau

    a, b = tableau.A[:12, :12], tableau.B
    identity, ones = np.eye(12), np.ones(12)

    def amplification(z):
        return abs(1 + z * b @ np.linalg.solve(identity - z * a, ones))

    radius = 0.0
    for angle in np.linspace(np.pi / 2, np.pi, 91):
        direction = np.exp(1j * angle)
        r = next(r for r in np.arange(0.01, 10, 0.005) if amplification(r * direction) > 1)
        radius = max(radius, r)
    assert radius <= STABLE_STEP < radius + 0.1


def test_fewest_steps_is_a_lower_bound_on_the_steps_taken_and_grows_with_the_gains():
    arm = preset("offsets-loaded")
    bounds = []
    for kind, speed, stiffer in (("pd", 1, 1), ("pd", 8, 100), ("computed-torque", 4, 1000)):
        target = DEMOS["reach"].motion(speed=speed)
        kp = stiffer * np.array([400.0, 400.0, 100.0])
        kd = np.sqrt(stiffer) * np.array([40.0, 40.0, 10.0])
        run = track(arm, kind, target, kp=kp, kd=kd, budget=Budget(steps=10 ** 6))
        q0, qd0, _ = target.at(target.start)
        law = controller(kind, arm, target, kp, kd)
        bounds.append(fewest_steps(StateDynamics(arm), law, q0, qd0, target.end + 0.5))
        assert 0 < bounds[-1] <= run.steps, (kind, speed, stiffer)
    assert bounds[2] > 10 * bounds[0]   # the gains' frequency counts: sqrt(1000) ~ 32


def test_a_run_within_budget_is_the_same_with_any_budget():
    arm = preset("offsets-loaded")
    runs = [simulate(arm, [0.2, 1.0, 0.5], [1.0, -0.5, 0.8], 1.0, budget=Budget(*b))
            for b in ((10 ** 4, 10 ** 5), (10 ** 6, 10 ** 6))]
    assert np.array_equal(runs[0].q, runs[1].q) and runs[0].steps == runs[1].steps


# --- files of the wrong kind, and hostile trajectories --------------------------------

STATES = "q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n0,30,0,0,0,0,0,0,0\n10,30,0,0,0,0,0,0,0\n"


def trajectory_text(t, q1):
    rows = [",".join(TRAJECTORY_COLUMNS)] + [f"{a!r},{b!r},1,0,0,0,0,0,0,0" for a, b in zip(t, q1)]
    return "\n".join(rows) + "\n"


@pytest.mark.parametrize("content, words", [
    (STATES, ["not a trajectory file", "states file"]),
    (trajectory_text([-1e308, 1e308], [0.0, 0.0]), ["times span"]),
    (trajectory_text([0.0, 1.0], [0.0, 1e308]), ["beyond 1e+09 rad"]),
], ids=["states file", "times +-1e308", "angle 1e308"])
@pytest.mark.parametrize("command", ["animate", "simulate"])
def test_hostile_or_wrong_trajectory_files_are_refused(cli, tmp_path, content, words,
                                                       command):
    path = tmp_path / "in.csv"
    path.write_text(content)
    args = (["animate", "--input", path] if command == "animate"
            else ["simulate", "--control", "pd", "--target", path])
    message = refused(cli(*args, "--output", tmp_path / "out"), *words)
    assert str(path) in message


def test_torques_refuses_a_trajectory_read_as_degrees(cli, tmp_path):
    path, out = tmp_path / "run.csv", tmp_path / "torques.csv"
    move = DEMOS["lift"].trajectory(rate=4.0)
    write_trajectory(move, path)
    refused(cli("torques", "--input", path, "--output", out), "is a trajectory file",
            "--rad")
    done = cli("torques", "--input", path, "--rad", "--output", out)
    assert done.returncode == 0, done.stderr
    assert len(out.read_text().splitlines()) == 1 + move.t.size


def test_a_long_run_shows_progress_on_a_terminal_and_stops_cleanly_on_ctrl_c(tmp_path):
    out = tmp_path / "run.csv"
    out.write_text("the previous run\n")
    exe = Path(sys.executable).with_name("chain3dof")
    controller_fd, terminal_fd = pty.openpty()
    process = subprocess.Popen(
        [str(exe), "simulate", "--q0", "0", "30", "0", "--duration", "600", "--rate", "1",
         "--max-steps", "10000000", "--output", str(out)],
        stdout=subprocess.PIPE, stderr=terminal_fd, stdin=subprocess.DEVNULL)
    os.close(terminal_fd)
    shown = b""
    try:
        while b"simulating" not in shown:   # the bar is drawn: the run is under way
            ready, _, _ = select.select([controller_fd], [], [], 60)
            assert ready, "no progress bar on the terminal"
            shown += os.read(controller_fd, 4096)
        process.send_signal(signal.SIGINT)
        process.wait(timeout=60)
        while select.select([controller_fd], [], [], 0.5)[0]:
            try:
                shown += os.read(controller_fd, 4096)
            except OSError:
                break
    finally:
        if process.poll() is None:
            process.kill()
        os.close(controller_fd)
    text = shown.decode(errors="replace")
    assert process.returncode in (1, 130), text
    said = [line for line in text.replace("\r", "\n").splitlines()
            if line.startswith("chain3dof:")]
    assert "Traceback" not in text and len(said) == 1, text
    assert out.read_text() == "the previous run\n"   # nothing half-written, the old file kept
    assert not [p for p in tmp_path.iterdir() if p.name != out.name], list(tmp_path.iterdir())
