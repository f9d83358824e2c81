"""The benchmark of the issue "The model ... and `chain3dof torques`" (``make bench``).

Prints ratios measured in this one run, on this machine; it asserts only that the three
methods compute the same torques, never a time:

1. the terminal query ``chain3dof torques --q 10 20 30 --qd 1 2 3 --qdd 4 5 6`` against
   ``python -c "import click"`` (wall time, median of repeated runs; target <= 1.3);
2. ``numerics.joint_torques`` over 10^6 states against ``pinocchio.rnea`` called per state in
   a Python loop on the same arm (target >= 10x faster per state) and against a plain
   ``sympy.lambdify`` of the un-simplified derived torques, vectorised over the same arrays;
3. the operation count of the generated kernel (the memo calls the computation
   "manageable").

Run it with ``make bench`` (which installs pinocchio); it lives outside ``tests/`` because it
times things, and timings do not belong in the suite.
"""

import ast
import compileall
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pinocchio as pin
import sympy as sp

from chain3dof_cli.kernels import generated as generated_kernel
from chain3dof_cli.numerics import KERNEL, joint_torques
from chain3dof_cli.parameters import PRESETS, Arm
from chain3dof_cli.symbolic import kinematics as kin
from chain3dof_cli.symbolic.derivation import derive

ROOT = Path(__file__).resolve().parents[1]
VENV_BIN = Path(sys.executable).parent
QUERY = ["torques", "--q", "10", "20", "30", "--qd", "1", "2", "3", "--qdd", "4", "5", "6"]
RUNS = 21
BATCH = 10 ** 6
PINOCCHIO_STATES = 100_000
ROUNDS = 5
AGREEMENT = 1e-9


def run_times(command, runs=RUNS):
    """Median wall time and median CPU time (user + system, s) of a command run as a user runs
    it (bytecode caching on), after one untimed run that warms the caches."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    subprocess.run(command, env=env, capture_output=True, check=True)
    wall, cpu = [], []
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        subprocess.run(command, env=env, capture_output=True, check=True)
        wall.append(time.perf_counter() - start)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return statistics.median(wall), statistics.median(cpu)


def terminal_query():
    """The single-state query against Python starting up and importing click."""
    # What a user's first run leaves behind: the package's bytecode.
    compileall.compile_dir(str(ROOT / "chain3dof_cli"), quiet=1)
    query = run_times([str(VENV_BIN / "chain3dof"), *QUERY])
    click = run_times([sys.executable, "-c", "import click"])
    bare = run_times([sys.executable, "-c", "pass"])
    return {"query": query, "click": click, "python": bare,
            "ratio": query[0] / click[0], "cpu_ratio": query[1] / click[1]}


def pinocchio_model(arm):
    """The same arm as a pinocchio Model: three revolute joints (z, then y, y), the column a
    solid cylinder, links 2 and 3 thin rods at their offsets, point loads at their ends."""
    model = pin.Model()

    def rod(mass, length, offset):
        inertia = np.diag([mass * length ** 2 / 12, mass * length ** 2 / 12, 0.0])
        return pin.Inertia(mass, np.array([0.0, offset, length / 2]), inertia)

    def load(mass, length, offset):
        return pin.Inertia(mass, np.array([0.0, offset, length]), np.zeros((3, 3)))

    across = arm.m1 * (3 * arm.R ** 2 + arm.H ** 2) / 12
    column = pin.Inertia(arm.m1, np.array([0.0, 0.0, -arm.H / 2]),
                         np.diag([across, across, arm.m1 * arm.R ** 2 / 2]))
    j1 = model.addJoint(0, pin.JointModelRZ(), pin.SE3.Identity(), "joint1")
    model.appendBodyToJoint(j1, column, pin.SE3.Identity())
    j2 = model.addJoint(j1, pin.JointModelRY(), pin.SE3.Identity(), "joint2")
    model.appendBodyToJoint(j2, rod(arm.m2, arm.l2, arm.delta2), pin.SE3.Identity())
    model.appendBodyToJoint(j2, load(arm.M2, arm.l2, arm.delta2), pin.SE3.Identity())
    joint3 = pin.SE3(np.eye(3), np.array([0.0, 0.0, arm.l2]))
    j3 = model.addJoint(j2, pin.JointModelRY(), joint3, "joint3")
    model.appendBodyToJoint(j3, rod(arm.m3, arm.l3, arm.delta3), pin.SE3.Identity())
    model.appendBodyToJoint(j3, load(arm.M3, arm.l3, arm.delta3), pin.SE3.Identity())
    model.gravity = pin.Motion(np.array(arm.gravity), np.zeros(3))
    return model


def pinocchio_torques(model, q, qd, qdd):
    """pinocchio.rnea state by state, as a Python user calls it."""
    data = model.createData()
    out = np.empty_like(q)
    for n in range(len(q)):
        out[n] = pin.rnea(model, data, q[n], qd[n], qdd[n])
    return out


def lambdified_torques():
    """sympy.lambdify (numpy) of derive().torques, un-simplified: f(q, qd, qdd, arm)."""

    args = [*kin.theta, *kin.theta_dot, *kin.theta_ddot, *kin.parameter_symbols.values(),
            *kin.gravity_vector]
    f = sp.lambdify(args, list(derive().torques), "numpy")

    def evaluate(q, qd, qdd, arm):
        params = [getattr(arm, name) for name in kin.parameter_symbols]
        rows = f(*q.T, *qd.T, *qdd.T, *params, *arm.gravity)
        return np.stack([np.broadcast_to(r, q.shape[:1]) for r in rows], -1)

    return evaluate


def interleaved(functions, rounds=ROUNDS):
    """Smallest wall time and smallest CPU time of this thread (s) of each function over
    ``rounds`` rounds that call them in turn, so that every method meets the same load of a
    shared machine; and each last result.  All methods timed here run on one thread (the
    kernel keeps its matrix products below BLAS's threading size), so CPU time is comparable
    and less disturbed by other processes than wall time."""
    wall = {name: float("inf") for name in functions}
    cpu = dict(wall)
    results = {}
    for _ in range(rounds):
        for name, function in functions.items():
            start, start_cpu = time.perf_counter(), time.thread_time()
            results[name] = function()
            cpu[name] = min(cpu[name], time.thread_time() - start_cpu)
            wall[name] = min(wall[name], time.perf_counter() - start)
    return wall, cpu, results


def random_arms():
    """The presets and two random arms with tilted gravity (offsets and loads)."""

    rng = np.random.default_rng(478)
    arms = [arm for _text, arm in PRESETS.values()]
    for _ in range(2):
        arms.append(Arm(m1=rng.uniform(1, 20), R=rng.uniform(0.05, 0.3), H=0.8,
                        m2=rng.uniform(0.5, 5), l2=rng.uniform(0.2, 1), m3=rng.uniform(0.5, 5),
                        l3=rng.uniform(0.2, 1), delta2=rng.uniform(-0.2, 0.2),
                        delta3=rng.uniform(-0.2, 0.2), M2=rng.uniform(0, 3),
                        M3=rng.uniform(0, 3), gravity=tuple(rng.normal(size=3) * 5)))
    return arms


def states(n, seed=1):
    rng = np.random.default_rng(seed)
    return (rng.uniform(-np.pi, np.pi, (n, 3)), rng.normal(scale=2.0, size=(n, 3)),
            rng.normal(scale=5.0, size=(n, 3)))


def assert_same(name, expected, got):
    scale = max(1.0, float(np.max(np.abs(expected))))
    error = float(np.max(np.abs(got - expected)))
    if error > AGREEMENT * scale:
        raise SystemExit(f"bench: {name} disagrees with joint_torques by {error:.3g} N m")
    return error


def batch():
    """ns per state of joint_torques, pinocchio's loop and the lambdified derivation."""
    lambdified = lambdified_torques()
    worst = {"pinocchio": 0.0, "lambdify": 0.0}
    for arm in random_arms():
        q, qd, qdd = states(2000, seed=7)
        ours = joint_torques(arm, q, qd, qdd).total
        worst["pinocchio"] = max(worst["pinocchio"], assert_same(
            "pinocchio.rnea", ours, pinocchio_torques(pinocchio_model(arm), q, qd, qdd)))
        worst["lambdify"] = max(worst["lambdify"], assert_same(
            "lambdify", ours, lambdified(q, qd, qdd, arm)))

    arm = random_arms()[2]   # offsets and loads: every term of the kernel is alive
    q, qd, qdd = states(BATCH)
    model = pinocchio_model(arm)
    m = PINOCCHIO_STATES
    wall, cpu, results = interleaved({
        "ours": lambda: joint_torques(arm, q, qd, qdd),
        "pinocchio": lambda: pinocchio_torques(model, q[:m], qd[:m], qdd[:m]),
    })
    lambdify_wall, lambdify_cpu, theirs = interleaved(
        {"lambdify": lambda: lambdified(q, qd, qdd, arm)}, 2)
    wall.update(lambdify_wall)
    cpu.update(lambdify_cpu)
    assert_same("lambdify", results["ours"].total, theirs["lambdify"])
    assert_same("pinocchio.rnea", results["ours"].total[:m], results["pinocchio"])
    states_timed = {"ours": BATCH, "pinocchio": m, "lambdify": BATCH}
    ns = {clock: {name: seconds[name] / states_timed[name] * 1e9 for name in states_timed}
          for clock, seconds in (("wall", wall), ("cpu", cpu))}
    return ns, worst


def operations():
    """The generated kernel's operations, by kind, counted in its source text."""

    source = Path(generated_kernel.__file__).read_text()
    tree = ast.parse(source)
    counts = {}
    for function in (n for n in tree.body if isinstance(n, ast.FunctionDef)):
        kinds = {"add/sub": 0, "mul": 0, "div": 0, "pow": 0, "neg": 0, "calls": 0}
        for node in ast.walk(function):
            if isinstance(node, ast.BinOp):
                op = type(node.op)
                if op in (ast.Add, ast.Sub):
                    kinds["add/sub"] += 1
                elif op is ast.Mult:
                    kinds["mul"] += 1
                elif op is ast.Div:
                    kinds["div"] += 1
                elif op is ast.Pow:
                    kinds["pow"] += 1
            elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
                kinds["neg"] += 1
            elif isinstance(node, ast.Call):
                kinds["calls"] += 1
        kinds["assignments"] = sum(isinstance(n, ast.Assign) for n in function.body)
        counts[function.name] = kinds
    return generated_kernel.OPERATIONS, counts


def main():
    print(f"machine: {os.cpu_count()} cores, Python {sys.version.split()[0]}, "
          f"numpy {np.__version__}, pinocchio {pin.__version__}")
    print(f"batch kernel: {KERNEL} (chain3dof_cli.numerics.KERNEL; CHAIN3DOF_KERNEL=numpy "
          "forces the numpy one)")

    t = terminal_query()
    print(f"\n1. terminal query, median of {RUNS} runs each     wall      CPU")
    for key, label in (("query", f"chain3dof {' '.join(QUERY[:4])} ..."),
                       ("click", "python -c 'import click'"),
                       ("python", "python -c 'pass' (for reference)")):
        wall, cpu = t[key]
        print(f"   {label:40s} {wall * 1e3:6.1f} ms {cpu * 1e3:6.1f} ms")
    print(f"   query / import click = {t['ratio']:.2f} wall, {t['cpu_ratio']:.2f} CPU"
          "  (target <= 1.3)")

    ns, worst = batch()
    print(f"\n2. batch, ns per state ({BATCH:.0e} states; pinocchio loop on "
          f"{PINOCCHIO_STATES:.0e} states; best of {ROUNDS} interleaved rounds)")
    print("                                                        wall       CPU")
    rows = (("ours", "numerics.joint_torques (all terms and body shares)"),
            ("pinocchio", "pinocchio.rnea, Python loop (totals only)"),
            ("lambdify", "sympy.lambdify of derive().torques (totals only)"))
    for name, label in rows:
        print(f"   {label:51s} {ns['wall'][name]:8.1f}  {ns['cpu'][name]:8.1f}")
    for clock in ("wall", "cpu"):
        t = ns[clock]
        print(f"   {clock:4s}: pinocchio / ours = {t['pinocchio'] / t['ours']:.1f}x  "
              f"(target >= 10);  lambdify / ours = {t['lambdify'] / t['ours']:.1f}x")
    print(f"   same torques: max |difference| {worst['pinocchio']:.1e} N m (pinocchio), "
          f"{worst['lambdify']:.1e} N m (lambdify), on 5 arms x 2000 states; "
          f"tolerance {AGREEMENT:g} relative")

    total, counts = operations()
    print("\n3. generated kernel, operations (sympy count_ops; then by kind in the source)")
    for name, kinds in counts.items():
        listed = ", ".join(f"{k} {v}" for k, v in kinds.items())
        print(f"   {name}: {total[name]} operations; {listed}")
    print("   trigonometry: the compiled batch kernel 3 sincos calls per state (q2 + q3 by angle"
          " addition),\n   the single-state path 8 (sin and cos of q1, q2, q3 and q2 + q3)")


if __name__ == "__main__":
    main()
