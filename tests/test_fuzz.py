"""A fuzz test of the terminal's contract: every command, its options and its file inputs,
given values drawn from a pool of hostile ones, must either succeed with finite numbers or
fail with one error line (plus click's hint for a usage error), with a documented exit status
and never a traceback (tests/contract.py says exactly what is checked).

The generator is our own and bounded: a fixed seed, a fixed number of cases per command, and
for ``simulate`` only values whose work is small (its budget is tested in
tests/test_simulation.py).  ``CHAIN3DOF_FUZZ=deep`` (optionally with ``CHAIN3DOF_FUZZ_SEED``)
runs twenty times as many cases with the whole pool for every command; it is slow and stays
out of ``make test``.
"""

import json
import os
import random
import subprocess
import sys
from pathlib import Path

import pytest

from contract import NUMBER, holds, run
from expression_answers import RIGHT_K2
from chain3dof_cli.parameters import PARAMETERS, PRESETS

DEEP = os.environ.get("CHAIN3DOF_FUZZ") == "deep"
SEED = int(os.environ.get("CHAIN3DOF_FUZZ_SEED", "478"))
SCALE = 20 if DEEP else 1

#: Numbers as a user (or an attacker) might type them: numbers, some of them huge ...
NUMBERS = ["0", "1", "-2.5", "90", "+.5", "1e3", "-0", "5e-324", "1e200", "-1e308", "1e308",
           "9" * 60]
#: ... and texts that are not numbers to chain3dof, though some are to Python.
NOT_NUMBERS = ["1e400", "nan", "-inf", "infinity", "1_0", "١٢", "0x10", "", " ", "abc", "1e",
               "--", "1,5", "2.5.1", "−1"]
#: Numbers whose work is small (seconds at most), for simulate outside deep mode.
TAME = ["0", "1", "-2.5", "0.5", "30", "-0"]

COMMANDS = {}


def command(name, cases):
    def register(generate):
        COMMANDS[name] = (generate, cases * SCALE)
        return generate
    return register


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """Hostile and ordinary input files, by kind: arm, states, trajectory, answers."""
    folder = tmp_path_factory.mktemp("fuzz")
    fifo = folder / "fifo"
    os.mkfifo(fifo)

    def files(kind, contents):
        """The files of one kind in a folder of their own, and the special files: a FIFO,
        /dev/zero, that folder, a missing file."""
        (folder / kind).mkdir()
        paths = []
        for n, content in enumerate(contents):
            path = folder / kind / f"{n}.{'toml' if kind in ('arm', 'answers') else 'csv'}"
            path.write_bytes(content if isinstance(content, bytes) else content.encode())
            paths.append(str(path))
        return paths + [str(fifo), "/dev/zero", str(folder / kind), str(folder / "missing")]

    header = "q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n"
    trajectory = "t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n"
    return {
        "arm": files("arm", [
            'preset = "offsets"\nm2 = 3.5\n', "m2 = 1e308\n", "gravity = 5\n",
            "gravity = [0, 0, -9.81]\nM3 = 2\n", "m2 = " + "1" * 5000, "x = " + "[" * 500,
            b"\xef\xbb\xbfm3 = 1\n", "m2 = 'heavy'\n", "wheels = 4\n", bytes(range(256)),
            "m2 = = 3\n", "\n".join(f"k{i} = 1" for i in range(3000)), "preset = 7\n",
            "[arm]\nl2 = 0.7\n", "gravity = 1979-05-27\n", "m1 = -1\n"]),
        "states": files("states", [
            header + "0,90,0,0,0,0,0,0,0\n", "1,2,3,4,5,6,7,8,9\n", header, "",
            "a,b," + header + "x,1,0,0,0,0,0,0,0,0,0\n", "0,0,0,1e200,0,0,0,0,0\n",
            b"\xef\xbb\xbf" + header.encode() + b"0,0,0,0,0,0,0,0,0\n", "1,2\n",
            header + "1_0,0,0,0,0,0,0,0,0\n", '"1","2",3,4,5,6,7,8,9\n', "\x00\n",
            header + "\n\n0,0,0,0,0,0,0,0,0\n"]),
        "trajectory": files("trajectory", [
            trajectory + "0,0,1,0,0,0,0,0,0,0\n1,0,1.2,0,0,0.2,0,0,0,0\n",
            trajectory + "0,0,0,0,0,0,0,0,0,0\n0,0,0,0,0,0,0,0,0,0\n", trajectory,
            trajectory + "0,0,1,0,1e200,0,0,0,0,0\n1,0,1,0,0,0,0,0,0,0\n", "t\n1\n",
            trajectory + "-1e308,0,0,0,0,0,0,0,0,0\n1e308,0,0,0,0,0,0,0,0,0\n"]),
        "answers": files("answers", [
            'student = "Ada"\n[answers]\ncounterbalanced-link2-kinetic-energy = "7*m2*l2^2/96"\n',
            '[answers]\nnope = "1"\n', "answers = 5\n", bytes(range(256)),
            json.dumps({"answers": {"counterbalanced-link2-kinetic-energy": "m2"}})]),
        "out": str(folder / "out"),
    }


def number(rng, pool=NUMBERS):
    """A number from ``pool``, or (one time in twenty-five) a text that is not one."""
    return rng.choice(NOT_NUMBERS if rng.random() < 0.04 else pool)


def numbers(rng, count, pool=NUMBERS):
    """``count`` numbers, now and then one too few (an arity error)."""
    return [number(rng, pool) for _ in range(count - (rng.random() < 0.02))]


def options(rng, menu, most=5):
    """A few options from ``menu`` (name -> a function of rng giving its values), in any
    order, now and then one twice or one unknown."""
    chosen = rng.sample(list(menu), rng.randint(0, min(most, len(menu))))
    if chosen and rng.random() < 0.03:
        chosen.append(chosen[0])
    argv = []
    for name in chosen:
        argv += [name, *menu[name](rng)]
    if rng.random() < 0.03:
        argv.insert(rng.randrange(len(argv) + 1), rng.choice(["--bogus", "-x", "--"]))
    return argv


def arm_menu(files):
    names = [*PARAMETERS, "gravity", "mass", ""]
    return {
        "--preset": lambda rng: [rng.choice([*PRESETS, *PRESETS, "nope", ""])],
        "--arm": lambda rng: [rng.choice(files["arm"])],
        "--param": lambda rng: [f"{rng.choice(names)}{rng.choice(['=', '=', '=', '', '=='])}"
                                f"{number(rng)}"],
        "--gravity": lambda rng: numbers(rng, 3),
    }


@command("torques", 150)
def torques(rng, files):
    menu = {**arm_menu(files),
            "--qd": lambda rng: numbers(rng, 3), "--qdd": lambda rng: numbers(rng, 3),
            "--rad": lambda rng: [], "--format": lambda rng: [rng.choice(["table", "json",
                                                                          "csv", "xml"])]}
    if rng.random() < 0.3:
        menu["--input"] = lambda rng: [rng.choice(files["states"])]
        menu["--output"] = lambda rng: [rng.choice([files["out"] + ".csv", "-"])]
        head = ["--input", rng.choice(files["states"])]
    else:
        head = ["--q", *numbers(rng, 3)] if rng.random() < 0.97 else []
    return ["torques", *head, *options(rng, menu)]


@command("params", 30)
def params(rng, files):
    return ["params", *options(rng, arm_menu(files), 4)]


@command("equations", 12)
def equations(rng, files):
    # Deriving takes seconds per device: one valid device, many invalid options.
    return ["equations", *options(rng, {
        "--device": lambda rng: [rng.choice(["no-offsets", "sideways"])],
        "--loads": lambda rng: [], "--bodies": lambda rng: [],
        "--format": lambda rng: [rng.choice(["text", "latex", "pdf"])]}, 3)]


@command("exercises", 40)
def exercises(rng, files):
    if rng.random() < 0.5:
        return ["exercises", "list", *options(rng, {
            "--chapter": lambda rng: [rng.choice(["2", "5", "0", "100", "x", "-1"])]}, 2)]
    return ["exercises", "show", rng.choice(["counterbalanced-link2-kinetic-energy",
                                             "column-torque-number", "nope", ""]),
            *options(rng, {"--seed": lambda rng: [rng.choice(["ada42", "", "١٢", "x" * 500])]},
                     2)]


@command("check", 40)
def check(rng, files):
    answer = rng.choice([RIGHT_K2, "m2", "1/0", "2**999999",
                         "x" * 5000, "((((((((((1))))))))))", "__import__('os')", "", "-m2*l2",
                         "0.0098 N m", "1e308*1e308", "nan", "١٢"])
    return ["check", rng.choice(["counterbalanced-link2-kinetic-energy", "column-torque-number",
                                 "nope"]),
            answer, *options(rng, {"--seed": lambda rng: [rng.choice(["ada42", ""])]}, 2)]


def _grade_reads_within_bounds():
    """Whether ``grade`` reads through :mod:`chain3dof_cli.files` (the grading work of issue
    13); before it, /dev/zero as an answers file grows memory until the kernel kills the
    test, so the special files are offered to ``grade`` only when its reader is bounded."""
    from chain3dof_cli.exercises import grading

    return hasattr(grading, "files")


@command("grade", 20)
def grade(rng, files):
    pool = files["answers"] if _grade_reads_within_bounds() else files["answers"][:-4]
    paths = [rng.choice(pool) for _ in range(rng.randint(0, 3))]
    return ["grade", *paths, *options(rng, {
        "--report": lambda rng: [files["out"] + rng.choice([".csv", ".json", ".txt"])],
        "--exercise": lambda rng: [rng.choice(["counterbalanced-link2-kinetic-energy", "nope"])],
        "--chapter": lambda rng: [rng.choice(["5", "x", "0"])]}, 3)]


@command("animate", 6)
def animate(rng, files):
    menu = arm_menu(files)
    motion = rng.choice([["--demo", rng.choice(["ice-skater", "column-turn", "nope"])],
                         ["--input", rng.choice(files["trajectory"])], []])
    return ["animate", *motion, "--output", files["out"] + ".html", *options(rng, menu, 3)]


@command("simulate", 8)
def simulate(rng, files):
    pool = NUMBERS if DEEP else TAME
    menu = {**arm_menu(files),
            "--qd0": lambda rng: numbers(rng, 3, pool),
            "--control": lambda rng: [rng.choice(["none", "hold", "pd", "computed-torque", "x"])],
            "--target": lambda rng: [rng.choice(files["trajectory"])],
            "--speed": lambda rng: [number(rng, pool)],
            "--kp": lambda rng: numbers(rng, 3, pool), "--kd": lambda rng: numbers(rng, 3, pool),
            "--model-param": lambda rng: [f"{rng.choice([*PARAMETERS, 'x'])}="
                                          f"{number(rng, pool)}"],
            "--rad": lambda rng: []}
    duration = rng.choice(NUMBERS + NOT_NUMBERS if DEEP else ["0.2", "0.5", "0.3", "-1", "x"])
    return ["simulate", "--q0", *numbers(rng, 3, pool), "--duration", duration,
            "--output", files["out"] + ".csv", *options(rng, menu, 3)]


@pytest.mark.parametrize("name", list(COMMANDS))
def test_every_command_keeps_the_contract(name, inputs):
    """Each command's cases in turn; a failure names the arguments that broke the contract."""
    rng = random.Random(f"{SEED}-{name}")
    generate, count = COMMANDS[name]
    for _ in range(count):
        argv = generate(rng, inputs)
        _clear(inputs["out"])
        result = run(*argv)
        try:
            holds(result)
            _outputs_are_finite(inputs["out"], result)
        except AssertionError as failure:
            raise AssertionError(f"chain3dof {' '.join(map(repr, argv))}: {failure}") from None


def _clear(stem):
    for suffix in (".csv", ".json", ".html", ".txt"):
        Path(stem + suffix).unlink(missing_ok=True)


def _outputs_are_finite(stem, result):
    """A file a successful run wrote holds no NaN or infinity (an HTML page: in its data)."""
    for suffix in (".csv", ".json"):
        path = Path(stem + suffix)
        if path.exists():
            assert result.returncode in (0, 1, 2, 3), result
            assert not NUMBER.search(path.read_text()), f"{path} holds a non-finite number"
    page = Path(stem + ".html")
    if page.exists():
        text = page.read_text()
        start = text.index('id="torque-data">') + len('id="torque-data">')
        json.loads(text[start:text.index("</script>", start)], parse_constant=_not_finite)


def _not_finite(name):
    raise AssertionError(f"the animation's torque data hold {name}")


SUBPROCESS_CASES = [
    ["torques", "--q", "0", "1e308", "1e308", "--rad", "--format", "json"],
    ["torques", "--q", "0", "0", "0", "--preset", "offsets", "--preset", "offsets"],
    ["params", "--param", "m2=١٢"],
    ["exercises"],
    ["check", "nope", "1"],
    ["torques", "--bogus"],
]


@pytest.mark.parametrize("argv", SUBPROCESS_CASES, ids=[" ".join(a) for a in SUBPROCESS_CASES])
def test_python_dash_m_keeps_the_contract(argv):
    """The same contract through ``python -m chain3dof_cli``, as a real process."""
    done = subprocess.run([sys.executable, "-m", "chain3dof_cli", *argv], capture_output=True,
                          text=True, timeout=120)
    result = holds(type("Result", (), {"returncode": done.returncode, "stdout": done.stdout,
                                       "stderr": done.stderr})())
    assert result.returncode == 2
