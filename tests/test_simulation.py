"""Forward dynamics, the controllers of the memo's conclusion, and the pymunk cross-check."""

import csv

import numpy as np
import pytest

from chain3dof_cli.parameters import Arm, preset
from chain3dof_cli.motion.demos import DEMOS
from chain3dof_cli.motion.model import Motion
from chain3dof_cli.motion.pymunk_check import compare, error_against_step, pymunk_pendulum
from chain3dof_cli.motion.trajectory import (TORQUE_COLUMNS, TRAJECTORY_COLUMNS, UNITS_LINE,
                                             TrajectoryError, read_trajectory)
from chain3dof_cli.motion.simulation import (SimulationError, StateDynamics, controller,
                                             mechanical_energy, simulate, track)

LOADED = preset("offsets-loaded")


def reach(speed):
    return DEMOS["reach"].motion(speed=speed)


@pytest.mark.parametrize("gravity", [(0.0, 0.0, -9.81), (3.0, -2.0, -8.0)])
def test_free_motion_conserves_energy(gravity):
    arm = Arm(**{**LOADED.values(), "gravity": tuple(gravity)})
    run = simulate(arm, [0.2, 1.0, 0.5], [1.0, -0.5, 0.8], 2.0, rtol=1e-10, atol=1e-10)
    energy = mechanical_energy(arm, run.q, run.qd)
    kinetic = 0.5 * np.einsum("ni,nij,nj->n", run.qd,
                              np.array([StateDynamics(arm).mass_matrix(q) for q in run.q]),
                              run.qd)
    assert np.ptp(kinetic) > 1.0, "the motion should trade kinetic for potential energy"
    drift = np.max(np.abs(energy - energy[0]))
    assert drift < 1e-6, f"energy drifted by {drift:.3g} J in a free motion"


def test_a_wrong_sign_of_gravity_would_show_as_energy_drift():
    # The energy test can fail: drive the arm with twice its gravity torque (as if G had the
    # wrong sign in the plant) and the "free" motion gains or loses energy at once.
    arm = LOADED
    model = StateDynamics(arm)

    class TwiceGravity:
        target = None

        def __call__(self, t, q, qd):
            return 2 * model.gravity(q)

    run = simulate(arm, [0.2, 1.0, 0.5], [1.0, -0.5, 0.8], 0.5, TwiceGravity())
    energy = mechanical_energy(arm, run.q, run.qd)
    assert np.max(np.abs(energy - energy[0])) > 0.1


def test_held_arm_stays_still_and_an_unknown_load_makes_it_droop():
    start = [0.3, 1.2, 0.7]
    held = simulate(LOADED, start, [0, 0, 0], 2.0, controller("hold", LOADED))
    assert np.max(np.abs(held.q - start)) < 1e-10
    assert np.max(np.abs(held.qd)) < 1e-10
    unaware = simulate(LOADED, start, [0, 0, 0], 0.5,
                       controller("hold", LOADED.with_values({"M3": 0})))
    assert np.max(np.abs(unaware.q - start)) > 0.05


def test_computed_torque_with_perfect_model_tracks_and_pd_falls_behind_with_speed():
    for speed in (1, 8):
        exact = track(LOADED, "computed-torque", reach(speed))
        assert exact.max_error() < 1e-6, f"computed torque off by {exact.max_error()} rad"
    pd_errors = [track(LOADED, "pd", reach(speed)).max_error() for speed in (1, 2, 4, 8)]
    assert pd_errors[0] > 1e3 * 1e-6
    assert all(a < b for a, b in zip(pd_errors, pd_errors[1:])), pd_errors


def test_feedback_carries_what_the_model_does_not_know():
    target = reach(4)
    wrong = LOADED.with_values({"M3": 0})
    model_wrong = track(LOADED, "computed-torque", target, model_arm=wrong).max_error()
    assert 1e-3 < model_wrong < track(LOADED, "pd", target).max_error()
    stiffer = track(LOADED, "computed-torque", target, model_arm=wrong,
                    kp=(1600, 1600, 400), kd=(80, 80, 20)).max_error()
    assert stiffer < model_wrong / 2


@pytest.mark.parametrize("arm", [Arm(m1=0.0), Arm(R=1e-9)], ids=["m1=0", "R tiny"])
def test_singular_mass_matrix_is_reported_not_nan(arm):
    with pytest.raises(SimulationError) as caught:
        simulate(arm, [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], 1.0)
    message = str(caught.value)
    assert "singular mass matrix at t = 0 s" in message and "joint 1" in message
    assert "\n" not in message


@pytest.mark.parametrize("name", list(DEMOS))
def test_a_controller_asks_the_motion_an_animation_samples(name):
    # Motion.at (one float instant, the integrator's fast path) and Motion.sample (arrays,
    # for an animation) are two evaluations of one model: they must give the same motion,
    # and at() holds still outside the motion's span.
    motion = DEMOS[name].motion(speed=2.0)
    sampled = motion.sample(rate=37.0)
    for n in range(0, sampled.t.size, 7):
        for part, values in zip(("q", "qd", "qdd"), motion.at(float(sampled.t[n]))):
            assert np.allclose(values, getattr(sampled, part)[n], rtol=1e-9, atol=1e-9), part
    q_end, qd_after, qdd_after = motion.at(motion.end + 1.0)
    assert np.array_equal(q_end, motion.at(motion.end)[0])
    assert not qd_after.any() and not qdd_after.any()


def test_the_move_is_minimum_jerk_at_any_speed():
    # rest to rest, halfway in half the time at the fastest, with 15/8 the mean rate there
    for speed in (1.0, 4.0):
        move = reach(speed)
        start, _, _ = move.at(move.start)
        goal, rest, still = move.at(move.end)
        q, qd, qdd = move.at(move.duration / 2)
        assert move.duration == pytest.approx(2.0 / speed)
        assert not rest.any() and not still.any()
        assert np.allclose(q, (start + goal) / 2) and np.allclose(qdd, 0, atol=1e-12)
        assert np.allclose(qd, 15 / 8 * (goal - start) / move.duration)


def test_sampled_target_is_tracked(tmp_path):
    # a plain CSV as round 1 wrote them, without the units line: still a trajectory file
    move = DEMOS["lift"].motion(speed=2)
    times = np.linspace(0, move.end, 101)
    rows = [[t, *np.concatenate(move.at(t))] for t in times]
    path = tmp_path / "target.csv"
    with open(path, "w", newline="") as handle:
        csv.writer(handle).writerows([TRAJECTORY_COLUMNS, *rows])
    target = Motion.through(read_trajectory(path))
    run = track(LOADED, "computed-torque", target)
    assert run.max_error() < 1e-6
    path.write_text("t,q1,q2\n0,1,2\n")
    with pytest.raises(TrajectoryError, match="lacks column"):
        read_trajectory(path)


def test_pymunk_double_pendulum_agrees_and_converges_first_order():
    arm = Arm(M2=0.5, M3=1.0)
    start, rates, dt = (1.2, -0.4), (1.5, -2.0), 2.5e-4
    fine = compare(arm, start, rates, duration=1.0, dt=dt)
    # A first-order integrator's error e(h) grows by a ratio r with each doubling of h
    # (r >= 1.6 below), so |theta(2h) - theta(h)| >= (r - 1) e(h), and pymunk's own error at
    # dt is at most |theta(2 dt) - theta(dt)| / 0.6 (Richardson's estimate, made a bound).
    coarse = pymunk_pendulum(arm, start, rates, 1.0, 2 * dt)[1]
    assert fine.max_error <= np.max(np.abs(coarse - fine.pymunk)) / 0.6
    errors = error_against_step(arm, (2.0, 0.5), duration=1.0,
                                steps=[2e-3, 1e-3, 5e-4, 2.5e-4])
    assert errors[-1][1] < 5e-3, errors
    ratios = [a[1] / b[1] for a, b in zip(errors, errors[1:])]
    assert all(1.6 < r < 2.4 for r in ratios), ratios
    # the check can fail: against a model whose load is 5 % off, the difference stays large
    (_, off), = error_against_step(arm, (2.0, 0.5), duration=1.0, steps=[2.5e-4],
                                   model_arm=arm.with_values({"M3": 1.05}))
    assert off > 10 * errors[-1][1]


def test_cli_writes_the_trajectory_columns_and_an_animation(cli, tmp_path):
    out, page = tmp_path / "run.csv", tmp_path / "run.html"
    done = cli("simulate", "--control", "computed-torque", "--demo", "swing", "--speed", "2",
               "--preset", "offsets-loaded", "--rate", "50", "--output", out, "--animate", page)
    assert done.returncode == 0, done.stderr
    with open(out) as handle:
        rows = list(csv.reader(handle))
    assert rows[0] == ["# " + UNITS_LINE] and rows[1] == [*TRAJECTORY_COLUMNS, *TORQUE_COLUMNS]
    assert len(rows) == 2 + 50 * 1.5 + 1   # a 1 s move, 0.5 s settling, both ends
    assert float(rows[2][1]) == pytest.approx(-1.2)
    assert read_trajectory(out).t[-1] == pytest.approx(1.5)   # what `chain3dof animate` reads
    assert page.read_text().lstrip().lower().startswith("<!doctype html")
    again = cli("simulate", "--control", "pd", "--target", out, "--preset", "offsets-loaded",
                "--output", tmp_path / "again.csv")
    assert again.returncode == 0, again.stderr


@pytest.mark.parametrize("args, words", [
    (["--q0", "0", "0", "0", "--duration", "1", "--param", "m1=0"], "singular mass matrix"),
    (["--control", "pd", "--q0", "0", "0", "0", "--duration", "1"], "needs --target"),
    (["--control", "pd", "--demo", "reach", "--model-param", "mass=3"], "unknown parameter"),
    (["--control", "pd", "--demo", "reach", "--speed", "0"], "speed must be"),
    (["--control", "pd", "--target", "missing.csv"], "not found"),
    (["--q0", "0", "30", "0"], "--duration"),
    (["--q0", "0", "30", "0", "--duration", "nan"], "not a finite number"),
])
def test_cli_bad_input_is_one_line_exit_2(cli, tmp_path, args, words):
    done = cli("simulate", *args, "--output", tmp_path / "out.csv")
    assert done.returncode == 2
    assert done.stderr.startswith("chain3dof: error:") and words in done.stderr
    # One error line; a usage error adds click's "Try 'chain3dof simulate --help'" line.
    lines = [line for line in done.stderr.splitlines() if not line.startswith("Try 'chain3dof")]
    assert len(lines) == 1 and "Traceback" not in done.stderr


def test_simulate_and_animate_take_the_same_demo_names():
    # one registry: both commands offer its names, and none of the names round 1's two
    # lists had (README, book, tests) is lost
    from chain3dof_cli.cli.animate import animate
    from chain3dof_cli.cli.simulate import simulate_command

    def choices(command):
        return next(p.type.choices for p in command.params if p.name == "demo_name")

    round_1 = {"reach", "swing", "lift", "column-turn", "ice-skater", "centrifugal",
               "elbow-swing", "offsets", "load-swing", "fast-move"}
    assert set(choices(simulate_command)) == set(choices(animate)) == set(DEMOS) >= round_1


def test_cli_tracks_a_looping_demo_on_its_own_preset(cli, tmp_path):
    out = tmp_path / "run.csv"
    done = cli("simulate", "--control", "computed-torque", "--demo", "load-swing", "--rate",
               "20", "--output", out)
    assert done.returncode == 0, done.stderr
    run = read_trajectory(out)
    motion = DEMOS["load-swing"].motion()
    assert run.t[-1] == pytest.approx(motion.end + 0.5)
    ends = [i for i, t in enumerate(run.t) if t <= motion.end]
    desired = np.array([motion.at(float(t))[0] for t in run.t[ends]])
    assert np.max(np.abs(desired - run.q[ends])) < 1e-6   # a perfect model tracks it
    # on the arm the demo is made for (offsets-loaded): the torques are that arm's
    from chain3dof_cli.numerics import joint_torques

    tau = np.loadtxt(out, delimiter=",", skiprows=2)[:, 10:13]
    for arm, same in ((preset("offsets-loaded"), True), (preset("no-offsets"), False)):
        model = joint_torques(arm, run.q[0], run.qd[0], run.qdd[0]).total
        assert np.allclose(tau[0], model, atol=1e-9) == same
