"""The benchmark of the issues "The model ... and `chain3dof torques`" and "Fast where people
wait" (``make bench``).

Every figure is a ratio of two things measured side by side in this one run, on this machine
(commands interleaved run by run, functions round by round, so both meet the same load):

1. the terminal queries, each against the Python start-up it should approach (wall time,
   median of interleaved runs): ``chain3dof torques --q ...`` against ``python -c "import
   click"`` (target <= 1.3); ``chain3dof check`` on an expression against ``import sympy``
   (<= 1.3) and on a number against ``import numpy`` (<= 2); ``chain3dof equations --device
   offsets --loads`` against ``import sympy`` (<= 2); and a ``check`` in a warm Python, as in
   a notebook (<= 50 ms);
2. the batch kernel (into a reused output) and ``numerics.joint_torques`` (into fresh arrays)
   over 10^6 states against ``pinocchio.rnea`` called per state in
   a Python loop on the same arm (target >= 20x faster per state) and against a plain
   ``sympy.lambdify`` of the un-simplified derived torques, vectorised over the same arrays;
   beside them the kernel's operations and bytes per state and the limits they imply on this
   machine (a numpy copy's bandwidth, a one-thread matrix product's flop rate, the first
   touch of fresh memory), measured in the same run;
3. ``chain3dof torques --input`` end to end on 10^6 states against the kernel plus a bare
   read and write of the same tables with pyarrow.csv on one thread (CPU time, the children
   counted; target <= 3);
4. the operation count of the generated kernel (the memo calls the computation
   "manageable").

It prints a table of every figure, its target and a verdict, and exits with status 1 when a
target is missed.  It asserts that the methods compute the same torques.  Run it with ``make
bench`` (which installs pinocchio); it lives outside ``tests/`` because it times things, and
timings do not belong in the suite.
"""

import os

# One BLAS thread: the flop peak below is one core's, as every method timed here runs on one.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import ast
import compileall
import csv
import re
import tempfile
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
from chain3dof_cli.kernels.batch import OUTPUTS, torque_batch
from chain3dof_cli.numerics import KERNEL, joint_torques
from chain3dof_cli.torques import kernel_parameters
from chain3dof_cli.parameters import PRESETS, Arm
from chain3dof_cli.symbolic import kinematics as kin
from chain3dof_cli.symbolic.derivation import derive

ROOT = Path(__file__).resolve().parents[1]
VENV_BIN = Path(sys.executable).parent
QUERY = ["torques", "--q", "10", "20", "30", "--qd", "1", "2", "3", "--qdd", "4", "5", "6"]
RUNS = 11
CHECK_EXPRESSION = ["check", "counterbalanced-link2-kinetic-energy",
                    "7*m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/96"]
CHECK_NUMBER = ["check", "link2-share-number", "--", "-4.164"]
EQUATIONS = ["equations", "--device", "offsets", "--loads"]
BATCH = 10 ** 6
PINOCCHIO_STATES = 100_000
ROUNDS = 5
AGREEMENT = 1e-9


def run_times(commands, runs=RUNS):
    """Median wall time and median CPU time (user + system, s) of each command (a dict of
    argument lists) run as a user runs it (bytecode caching on), the commands taking turns
    run by run, after one untimed run of each that warms the caches.  A command may exit 0
    or 1 (``check``: right or wrong), not with a usage error."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}

    def run(command):
        done = subprocess.run(command, env=env, capture_output=True)
        if done.returncode not in (0, 1):
            raise SystemExit(f"bench: {' '.join(command)} failed: {done.stderr.decode()}")

    for command in commands.values():
        run(command)
    wall = {name: [] for name in commands}
    cpu = {name: [] for name in commands}
    for _ in range(runs):
        for name, command in commands.items():
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            start = time.perf_counter()
            run(command)
            wall[name].append(time.perf_counter() - start)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu[name].append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return {name: (statistics.median(wall[name]), statistics.median(cpu[name]))
            for name in commands}


def terminal_queries():
    """The terminal queries and the Python start-ups they are measured against."""
    # What a user's first run leaves behind: the package's bytecode.
    compileall.compile_dir(str(ROOT / "chain3dof_cli"), quiet=1)
    cli = str(VENV_BIN / "chain3dof")
    python = lambda code: [sys.executable, "-c", code]
    return run_times({
        "torques": [cli, *QUERY], "check expression": [cli, *CHECK_EXPRESSION],
        "check number": [cli, *CHECK_NUMBER], "equations": [cli, *EQUATIONS],
        "import click": python("import click"), "import sympy": python("import sympy"),
        "import numpy": python("import numpy"), "python": python("pass"),
    })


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
    parameters, reused = np.array(kernel_parameters(arm)), np.empty((OUTPUTS, BATCH))
    wall, cpu, results = interleaved({
        "kernel": lambda: torque_batch(q, qd, qdd, parameters, reused, True),
        "ours": lambda: joint_torques(arm, q, qd, qdd),
        "pinocchio": lambda: pinocchio_torques(model, q[:m], qd[:m], qdd[:m]),
    })
    lambdify_wall, lambdify_cpu, theirs = interleaved(
        {"lambdify": lambda: lambdified(q, qd, qdd, arm)}, 2)
    wall.update(lambdify_wall)
    cpu.update(lambdify_cpu)
    assert_same("lambdify", results["ours"].total, theirs["lambdify"])
    assert_same("pinocchio.rnea", results["ours"].total[:m], results["pinocchio"])
    assert_same("the kernel into a reused output", results["ours"].total, reused[-3:].T)
    states_timed = {"kernel": BATCH, "ours": BATCH, "pinocchio": m, "lambdify": BATCH}
    ns = {clock: {name: seconds[name] / states_timed[name] * 1e9 for name in states_timed}
          for clock, seconds in (("wall", wall), ("cpu", cpu))}
    return ns, worst


def peaks(size=OUTPUTS * BATCH, rounds=ROUNDS):
    """This machine's limits, measured now, on one thread (best CPU time of ``rounds``):
    bytes per second of a numpy copy of ``size`` doubles (read + written; the size of the
    kernel's output, so it meets the same level of the memory hierarchy), of filling fresh
    memory of that size (first touch: the operating system's page faults and zeroing, which
    every new output pays), and flops per second of a one-thread 256 x 256 matrix product
    (2 n^3 flops: near the core's multiply-add peak)."""
    source, target = np.ones(size), np.ones(size)
    matrix = np.random.default_rng(0).normal(size=(256, 256))
    _, cpu, _ = interleaved({
        "copy": lambda: np.copyto(target, source),
        "fresh": lambda: np.empty(size).fill(1.0),
        "gemm": lambda: [matrix @ matrix for _ in range(20)],
    }, rounds)
    return {"copy": 16 * size / cpu["copy"], "fresh": 8 * size / cpu["fresh"],
            "flops": 20 * 2 * 256 ** 3 / cpu["gemm"]}


def _c_operations(text):
    """Arithmetic operations (+ - * /; pow(x, 2) as one multiplication) and compare/select
    operations in a C text, counted in its tokens."""
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"0x[0-9a-fA-F.]+p[-+]?\d+|\d+\.?\d*(?:[eE][-+]?\d+)?", "N", text)
    arithmetic = len(re.findall(r"(?<=[\w)\]])\s*[-+*/](?![=+-])\s*(?=[\w(.-])", text))
    arithmetic += text.count("pow(")
    selects = len(re.findall(r"[<>]|==|\?", text))
    return arithmetic, selects


def kernel_costs():
    """Per state, in the compiled kernel's source (generated.c): its arithmetic operations,
    its compare/select operations, and the bytes it reads and writes (9 float64 in, OUTPUTS
    out).  The count is of the source, before the compiler hoists what does not depend on
    the state (the arm's own products) out of the loop."""
    c = (ROOT / "chain3dof_cli" / "kernels" / "generated.c").read_text()
    body = lambda start, end: c[c.index(start):c.index(end, c.index(start))]
    two_sum = _c_operations(body("void two_sum(", "\n}\n"))
    sin_cos_text = body("void sin_cos(", "\n}\n")
    calls = sin_cos_text.count("two_sum(")
    sin_cos = [a + calls * b for a, b in zip(_c_operations(sin_cos_text), two_sum)]
    state = _c_operations(body("k < n; k++) {", "\n    }\n"))
    return {"arithmetic": state[0] + 3 * sin_cos[0], "selects": state[1] + 3 * sin_cos[1],
            "sin_cos": sin_cos[0], "in": 9 * 8, "out": OUTPUTS * 8}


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


def end_to_end(arm, n=BATCH):
    """Seconds (wall, CPU) of ``chain3dof torques --input`` on ``n`` states in a CSV file,
    of the kernel on them (``numerics.joint_torques``), and of a bare read of the states file
    and a bare write of the output's numbers with pyarrow.csv (one thread, as the
    CLI runs on one), each timed once, in turn (one run: 10^6 states take seconds)."""
    import pyarrow
    import pyarrow.csv as arrow_csv

    pyarrow.set_cpu_count(1)
    q, qd, qdd = states(n, seed=3)
    table = np.hstack([np.degrees(q), np.degrees(qd), np.degrees(qdd)])
    with tempfile.TemporaryDirectory() as folder:
        source, target, bare = (Path(folder) / name for name in ("in.csv", "out.csv", "b.csv"))
        with source.open("w", newline="") as handle:
            handle.write("q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n")
            csv.writer(handle).writerows(table.tolist())
        cli = timed(lambda: subprocess.run(
            [str(VENV_BIN / "chain3dof"), "torques", "--input", str(source), "--output",
             str(target), *arm_arguments(arm)], check=True, capture_output=True))
        kernel = timed(lambda: joint_torques(arm, q, qd, qdd))
        columns = next(csv.reader(target.open()))
        t = joint_torques(arm, q, qd, qdd)
        out = np.hstack([table, t.inertial, t.centrifugal, t.coriolis, t.gravity, t.total,
                         *t.bodies.values()])       # the output's numbers, in another order
        assert out.shape == (n, len(columns))
        read = timed(lambda: arrow_csv.read_csv(
            source, read_options=arrow_csv.ReadOptions(use_threads=False)))
        write = timed(lambda: arrow_csv.write_csv(
            pyarrow.table({name: out[:, k] for k, name in enumerate(columns)}), bare))
    return {"cli": cli, "kernel": kernel, "read": read, "write": write}


def warm_checks(runs=RUNS):
    """Median seconds of one ``check`` in a warm Python, as a notebook's kernel is after its
    first check (the issue's target: under 50 ms).  Each run checks a different answer, so
    no answer is decided twice; the first call of each kind, which loads the bank and the
    checker, is left out."""
    import contextlib
    import io

    from chain3dof_cli.exercises import check

    kinds = {"expression": (CHECK_EXPRESSION[1],
                            lambda k: f"m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/{6 + k}"),
             "number": (CHECK_NUMBER[1], lambda k: f"{-4.164 - k * 1e-4:.4f}")}
    out = {}
    for kind, (exercise_id, answer) in kinds.items():
        times = []
        for k in range(runs + 1):
            start = time.perf_counter()
            with contextlib.redirect_stdout(io.StringIO()):
                check(exercise_id, answer(k))
            times.append(time.perf_counter() - start)
        out[kind] = statistics.median(times[1:])
    return out


def timed(function):
    """(wall, CPU) seconds of one call: CPU of this process and of the children it waited
    for (user + system), so a subprocess is counted too."""
    def cpu():
        own, children = (resource.getrusage(who) for who in
                         (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
        return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime

    start, start_cpu = time.perf_counter(), cpu()
    function()
    return time.perf_counter() - start, cpu() - start_cpu


def arm_arguments(arm):
    """``--param name=value`` options giving ``arm`` (and its gravity) to the CLI."""
    out = []
    for name, value in arm.values().items():
        if name != "gravity":
            out += ["--param", f"{name}={value!r}"]
    return [*out, "--gravity", *(repr(g) for g in arm.gravity)]


def verdict(ratio, target, at_most=True):
    """"pass", "FAIL" or "report" (no target) for a ratio."""
    if target is None:
        return "report"
    return "pass" if (ratio <= target if at_most else ratio >= target) else "FAIL"


def main():
    print(f"machine: {os.cpu_count()} cores, Python {sys.version.split()[0]}, "
          f"numpy {np.__version__}, pinocchio {pin.__version__}, "
          f"load average {os.getloadavg()[0]:.1f}")
    print(f"batch kernel: {KERNEL} (chain3dof_cli.numerics.KERNEL; CHAIN3DOF_KERNEL=numpy "
          "forces the numpy one)")

    t = terminal_queries()
    print(f"\n1. terminal queries, median of {RUNS} interleaved runs each   wall      CPU")
    labels = {"torques": f"chain3dof {' '.join(QUERY[:4])} ...",
              "check expression": f"chain3dof check {CHECK_EXPRESSION[1]} ...",
              "check number": f"chain3dof check {CHECK_NUMBER[1]} ...",
              "equations": f"chain3dof {' '.join(EQUATIONS)}",
              "import click": "python -c 'import click'",
              "import sympy": "python -c 'import sympy'",
              "import numpy": "python -c 'import numpy'",
              "python": "python -c 'pass' (for reference)"}
    for key, label in labels.items():
        wall, cpu = t[key]
        print(f"   {label:52s} {wall * 1e3:6.0f} ms {cpu * 1e3:6.0f} ms")
    ratio = lambda a, b: t[a][0] / t[b][0]
    figures = [
        ("chain3dof torques (one state) / import click", ratio("torques", "import click"), 1.3),
        ("chain3dof check, expression / import sympy",
         ratio("check expression", "import sympy"), 1.3),
        ("chain3dof check, number / import numpy", ratio("check number", "import numpy"), 2.0),
        ("chain3dof equations --device offsets --loads / import sympy",
         ratio("equations", "import sympy"), 2.0),
    ]

    warm = warm_checks()
    for kind, seconds in warm.items():
        print(f"   check ({kind}) in a warm Python, as in a notebook: {seconds * 1e3:.1f} ms "
              f"(median of {RUNS}, each a different answer)")
        figures.append((f"check ({kind}) in a warm notebook kernel, ms", seconds * 1e3, 50.0))

    ns, worst = batch()
    print(f"\n2. batch, ns per state ({BATCH:.0e} states; pinocchio loop on "
          f"{PINOCCHIO_STATES:.0e} states; best of {ROUNDS} interleaved rounds)")
    print("                                                        wall       CPU")
    rows = (("kernel", f"the {KERNEL} kernel, into a reused output"),
            ("ours", "numerics.joint_torques (its fresh output arrays)"),
            ("pinocchio", "pinocchio.rnea, Python loop (totals only)"),
            ("lambdify", "sympy.lambdify of derive().torques (totals only)"))
    for name, label in rows:
        print(f"   {label:51s} {ns['wall'][name]:8.1f}  {ns['cpu'][name]:8.1f}")
    for clock in ("wall", "cpu"):
        times = ns[clock]
        print(f"   {clock:4s}: pinocchio / kernel = {times['pinocchio'] / times['kernel']:.1f}x;  "
              f"pinocchio / joint_torques = {times['pinocchio'] / times['ours']:.1f}x;  "
              f"lambdify / joint_torques = {times['lambdify'] / times['ours']:.1f}x")
    print(f"   same torques: max |difference| {worst['pinocchio']:.1e} N m (pinocchio), "
          f"{worst['lambdify']:.1e} N m (lambdify), on 5 arms x 2000 states; "
          f"tolerance {AGREEMENT:g} relative")
    cost, peak = kernel_costs(), peaks()
    traffic = cost["in"] + cost["out"]
    limits = {"memory": traffic / peak["copy"] * 1e9,
              "compute": cost["arithmetic"] / peak["flops"] * 1e9,
              "fresh": cost["out"] / peak["fresh"] * 1e9}
    print(f"   the kernel per state: {cost['arithmetic']} arithmetic operations (3 sin_cos of "
          f"{cost['sin_cos']} each) and {cost['selects']} compares/selects;\n"
          f"   {cost['in']} B in + {cost['out']} B out = {traffic} B")
    print(f"   limits measured now: memory {traffic} B at {peak['copy'] / 1e9:.1f} GB/s (numpy "
          f"copy) = {limits['memory']:.1f} ns;\n   compute {cost['arithmetic']} flops at "
          f"{peak['flops'] / 1e9:.1f} Gflop/s (one-thread matrix product) = "
          f"{limits['compute']:.1f} ns;\n   a fresh output's first touch {cost['out']} B at "
          f"{peak['fresh'] / 1e9:.1f} GB/s (numpy.empty + fill) = {limits['fresh']:.1f} ns")
    floor = max(limits["memory"], limits["compute"])
    print(f"   the kernel, {ns['cpu']['kernel']:.1f} ns, is {ns['cpu']['kernel'] / floor:.1f}x "
          f"the larger of memory and compute; joint_torques, {ns['cpu']['ours']:.1f} ns, is "
          f"{ns['cpu']['ours'] / (floor + limits['fresh']):.1f}x that plus a fresh output's")
    figures.append((f"batch kernel ({KERNEL}) speed-up over pinocchio's loop, CPU",
                    ns["cpu"]["pinocchio"] / ns["cpu"]["kernel"], 20.0, False))
    figures.append(("joint_torques (fresh output) speed-up over pinocchio's, CPU",
                    ns["cpu"]["pinocchio"] / ns["cpu"]["ours"], None))

    e = end_to_end(random_arms()[2])
    print(f"\n3. batch end to end, {BATCH:.0e} states (one run each)       wall      CPU")
    labels = {"cli": "chain3dof torques --input ... --output ...",
              "kernel": "numerics.joint_torques",
              "read": "bare read of the states (pyarrow.csv)",
              "write": "bare write of a 39-column table (pyarrow.csv)"}
    for key, label in labels.items():
        print(f"   {label:48s} {e[key][0]:7.2f} s {e[key][1]:7.2f} s")
    peer = [sum(e[key][clock] for key in ("kernel", "read", "write")) for clock in (0, 1)]
    print(f"   wall: chain3dof / (kernel + bare read and write) = {e['cli'][0] / peer[0]:.2f}")
    figures.append(("batch end to end / (kernel + pyarrow.csv read and write), CPU",
                    e["cli"][1] / peer[1], 3.0))

    total, counts = operations()
    print("\n4. generated kernel, operations (sympy count_ops; then by kind in the source)")
    for name, kinds in counts.items():
        listed = ", ".join(f"{k} {v}" for k, v in kinds.items())
        print(f"   {name}: {total[name]} operations; {listed}")
    print("   trigonometry: the compiled batch kernel 3 inline, vectorised sin_cos per state (q2 + q3"
          " by angle\n   addition), the single-state path 8 (sin and cos of q1, q2, q3 and q2 + q3)")

    print("\nfigure                                                        ratio  target  verdict")
    missed = 0
    for name, value, target, *at_most in figures:
        at_most = at_most[0] if at_most else True
        said = verdict(value, target, at_most)
        missed += said == "FAIL"
        bound = "-" if target is None else f"{'<=' if at_most else '>='} {target:g}"
        print(f"{name:60s} {value:6.2f}  {bound:>6s}  {said}")
    print(f"\n{missed} target(s) missed (load average {os.getloadavg()[0]:.1f})")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
