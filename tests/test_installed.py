"""The package as a user installs it, not as its repository holds it.

A wheel is built once per session from a clean copy of the source tree, installed (not
editable) into a fresh virtual environment, and every command the README shows is run from a
temporary folder outside the repository, with nothing of the repository on the path; their
results are compared with the library's own.  The same again with a wheel built with no C
compiler (``CC=false``): it still installs, and the numpy kernel gives the same numbers.

The fresh environment gets its dependencies from this test environment, so nothing is
downloaded, but only the ones the wheel declares: the closure of its ``Requires-Dist`` (with
the extras a test asks for) is linked, distribution by distribution, into one folder that a
``.pth`` line puts on the path.  A module the package imports without declaring it is then
missing there, as after a plain ``pip install``.  The editable install of this environment
is not among them: only the wheel provides ``chain3dof_cli``.
"""

import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import zipfile
from email.parser import Parser
from importlib import metadata
from pathlib import Path

import numpy as np
import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

from chain3dof_cli import numerics
from chain3dof_cli.kernels import batch
from chain3dof_cli.notebooks import CHAPTERS
from chain3dof_cli.parameters import build_arm
from chain3dof_cli.torques import state_torques

from expression_answers import RIGHT_K2

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.installed
#: What a clean copy of the source tree leaves out: what builds, installs and tests leave.
LEFT_OUT = shutil.ignore_patterns(".git", ".venv", "node_modules", "_build", "build", "dist",
                                  "*.egg-info", "*.so", "__pycache__", ".pytest_cache")


# --- the batch kernel without the compiled extension --------------------------------------

def test_the_development_environment_runs_the_compiled_kernel():
    """`make test` installs gcc and the Python headers, so here the extension must be built."""
    assert numerics.KERNEL == "compiled" and batch.torque_batch is not batch.numpy_torque_batch


def test_numpy_kernel_agrees_with_the_compiled_one():
    rng = np.random.default_rng(11)
    q, qd, qdd = (rng.uniform(-3, 3, (3, 500)) for _ in range(3))
    for _ in range(5):
        arm = build_arm(None, None, [f"{name}={rng.uniform(0.05, 2):.6f}" for name in
                                     ("m1", "R", "m2", "l2", "m3", "l3", "delta2", "delta3",
                                      "M2", "M3")], tuple(rng.normal(0, 5, 3)))
        from chain3dof_cli.torques import kernel_parameters

        parameters = np.array(kernel_parameters(arm))
        compiled, fallback = np.empty((2, batch.OUTPUTS, 500))
        batch.torque_batch(q, qd, qdd, parameters, compiled)
        batch.numpy_torque_batch(q, qd, qdd, parameters, fallback)
        scale = np.abs(compiled).max(axis=1, keepdims=True) + 1.0
        assert np.abs(fallback - compiled).max() / scale.max() < 1e-12
        assert np.all(np.abs(fallback - compiled) <= 1e-12 * scale)


@pytest.mark.parametrize("choice, expected", [("numpy", "numpy"), ("compiled", "compiled"),
                                              ("", "compiled")])
def test_chain3dof_kernel_chooses_the_kernel(choice, expected):
    out = subprocess.run([sys.executable, "-c", "from chain3dof_cli import numerics; "
                          "print(numerics.KERNEL)"], capture_output=True, text=True,
                         env={**os.environ, "CHAIN3DOF_KERNEL": choice}, check=True)
    assert out.stdout.strip() == expected


def test_an_unknown_kernel_choice_is_refused():
    out = subprocess.run([sys.executable, "-c", "import chain3dof_cli.numerics"],
                         capture_output=True, text=True,
                         env={**os.environ, "CHAIN3DOF_KERNEL": "fortran"})
    assert out.returncode != 0 and "CHAIN3DOF_KERNEL='fortran'" in out.stderr


# --- a wheel, installed, used from elsewhere ----------------------------------------------

@pytest.fixture(scope="session")
def source_copy(tmp_path_factory):
    target = tmp_path_factory.mktemp("source") / "chain3dof"
    shutil.copytree(ROOT, target, ignore=LEFT_OUT)
    return target


def build_wheel(source, folder, env=None):
    """``pip wheel`` of ``source`` into ``folder``; the wheel's path."""
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps",
                    "--wheel-dir", str(folder), str(source)], check=True,
                   capture_output=True, text=True, env={**os.environ, **(env or {})})
    (wheel,) = Path(folder).glob("chain3dof-*.whl")
    return wheel


def declared(wheel, extras=()):
    """The requirements a wheel declares (its METADATA's ``Requires-Dist``), with the
    ``extras`` asked for and no others, markers evaluated here."""
    with zipfile.ZipFile(wheel) as archive:
        (name,) = [n for n in archive.namelist() if n.endswith(".dist-info/METADATA")]
        lines = Parser().parsestr(archive.read(name).decode()).get_all("Requires-Dist") or []
    return [r for r in map(Requirement, lines) if _wanted(r, extras)]


def _wanted(requirement, extras):
    if requirement.marker is None:
        return True
    return any(requirement.marker.evaluate({"extra": extra}) for extra in ("", *extras))


def dependency_closure(requirements):
    """name -> the installed distribution, for ``requirements`` and everything they require
    in turn (their own extras as asked, markers evaluated for this Python); each distribution
    is read once for each set of extras asked of it, so extras that ask for each other end."""
    found, seen, todo = {}, set(), [(r, r.extras) for r in requirements]
    while todo:
        requirement, extras = todo.pop()
        name = canonicalize_name(requirement.name)
        if name == "chain3dof" or (name, frozenset(extras)) in seen:
            continue
        seen.add((name, frozenset(extras)))
        dist = found.get(name) or metadata.distribution(requirement.name)
        found[name] = dist
        todo.extend((r, r.extras) for r in map(Requirement, dist.requires or ())
                    if _wanted(r, extras))
    return found


def link_distributions(distributions, folder):
    """Link each distribution's top-level entries (packages, modules, ``.dist-info``,
    ``.libs``) from site-packages into ``folder``; files installed outside site-packages
    (scripts, data) are left out."""
    folder.mkdir()
    for dist in distributions.values():
        where = Path(dist.locate_file(""))
        for top in {f.parts[0] for f in dist.files or () if f.parts[0] not in ("..", "__pycache__")}:
            if not (folder / top).exists():
                (folder / top).symlink_to(where / top)


class Installed:
    """A fresh virtual environment holding the wheel, and a working folder outside the
    repository where its commands run."""

    def __init__(self, folder, wheel, extras=(), also=(), without=()):
        self.venv = folder / "venv"
        subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(self.venv)],
                       check=True)
        self.python = self.venv / "bin" / "python"
        purelib = subprocess.run([str(self.python), "-c", "import sysconfig; "
                                  "print(sysconfig.get_paths()['purelib'])"],
                                 capture_output=True, text=True, check=True).stdout.strip()
        deps = folder / "dependencies"
        wanted = [r for r in declared(wheel, extras) if r.name not in without]
        link_distributions(dependency_closure([*wanted, *also]), deps)
        Path(purelib, "test-dependencies.pth").write_text(f"{deps}\n")
        subprocess.run([sys.executable, "-m", "pip", "--python", str(self.python), "install",
                        "--quiet", "--no-deps", "--no-index", str(wheel)], check=True,
                       capture_output=True, text=True)
        self.home = folder / "work"
        self.home.mkdir()
        drop = ("PYTHONPATH", "VIRTUAL_ENV", "CHAIN3DOF_EXERCISES", "CHAIN3DOF_KERNEL")
        self.env = {k: v for k, v in os.environ.items() if k not in drop}
        self.env["PATH"] = f"{self.venv / 'bin'}{os.pathsep}{os.environ.get('PATH', '')}"

    def run(self, *args, expect=0):
        result = subprocess.run([str(self.venv / "bin" / "chain3dof"), *map(str, args)],
                                cwd=self.home, env=self.env, capture_output=True, text=True,
                                timeout=300)
        assert result.returncode == expect, (args, result.stdout, result.stderr)
        return result

    def python_says(self, code):
        result = subprocess.run([str(self.python), "-c", code], cwd=self.home, env=self.env,
                                capture_output=True, text=True, timeout=1800)
        assert result.returncode == 0, result.stderr[-3000:]
        return result.stdout.strip()


@pytest.fixture(scope="session")
def installs(source_copy, tmp_path_factory):
    """(kind, extras, also, without) -> the wheel installed, as built with a C compiler
    ("compiled") or with none ("numpy": CC=false), with the dependencies it declares for
    those extras (plus ``also``, what a test's own runner needs, less ``without``); each built
    and installed once a session."""
    wheels, made = {}, {}

    def install(kind, extras=(), also=(), without=()):
        if kind not in wheels:
            folder = tmp_path_factory.mktemp(f"wheel-{kind}")
            # each wheel from its own copy: a build/ left by the other build would be reused
            source = folder / "source"
            shutil.copytree(source_copy, source)
            env = {"CC": "false"} if kind == "numpy" else {}
            wheels[kind] = build_wheel(source, folder / "wheel", env)
        key = (kind, extras, also, without)
        if key not in made:
            folder = tmp_path_factory.mktemp(f"installed-{kind}")
            made[key] = Installed(folder, wheels[kind], extras,
                                  [Requirement(r) for r in also], without)
            made[key].kernel = kind
        return made[key]

    return install


@pytest.fixture(scope="session", params=["compiled", "numpy"])
def user(request, installs):
    return installs(request.param)


def repository(*args):
    """The same command from the repository's own environment, for comparison."""
    return subprocess.run([sys.executable, "-m", "chain3dof_cli", *map(str, args)],
                          capture_output=True, text=True, check=True, cwd=ROOT).stdout


def test_the_package_comes_from_the_wheel(user):
    where = Path(user.python_says("import chain3dof_cli; print(chain3dof_cli.__file__)"))
    assert user.venv in where.parents and ROOT not in where.parents
    assert user.python_says("from chain3dof_cli import numerics; print(numerics.KERNEL)") == \
        user.kernel
    compiled = list(where.parent.glob("kernels/_compiled*"))
    assert bool(compiled) == (user.kernel == "compiled")


def test_python_m_runs_the_cli(user):
    out = subprocess.run([str(user.python), "-m", "chain3dof_cli", "--help"], cwd=user.home,
                         env=user.env, capture_output=True, text=True, check=True).stdout
    assert "torques" in out and "exercises" in out


@pytest.mark.parametrize("args", [
    ("torques", "--q", 0, 90, 0, "--qd", 30, 0, 0, "--preset", "offsets"),
    ("equations", "--device", "offsets", "--loads"),
    ("params", "--preset", "offsets-loaded"),
    ("exercises", "list", "--chapter", 5),
    ("exercises", "show", "column-torque-number", "--seed", "ada42"),
])
def test_text_commands_print_what_the_repository_prints(user, args):
    assert user.run(*args).stdout == repository(*args)


def test_torques_json_has_the_library_numbers(user):
    out = json.loads(user.run("torques", "--q", 10, 20, 30, "--qd", 1, 2, 3, "--qdd", 4, 5, 6,
                              "--format", "json").stdout)
    expected = state_torques(build_arm(None, None, (), None),
                             *[[math.radians(x) for x in v] for v in
                               ((10, 20, 30), (1, 2, 3), (4, 5, 6))]).total
    assert [j["total"] for j in out["joints"]] == pytest.approx(expected, rel=1e-12, abs=1e-12)


def test_torques_batch_file_has_the_library_numbers(user):
    rng = np.random.default_rng(5)
    states = rng.uniform(-90, 90, (20, 9))
    with open(user.home / "states.csv", "w", newline="") as f:
        csv.writer(f).writerows(states.tolist())
    user.run("torques", "--input", "states.csv", "--output", "torques.csv")
    with open(user.home / "torques.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    got = np.array([[float(r[f"tau{j}_total"]) for j in (1, 2, 3)] for r in rows])
    expected = numerics.joint_torques(build_arm(None, None, (), None),
                                      *np.split(np.radians(states), 3, axis=1)).total
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12)


def test_simulate_and_animate(user):
    user.run("simulate", "--q0", 0, 60, 30, "--duration", 3, "--output", "free.csv")
    with open(user.home / "free.csv", newline="") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))  # units line
    assert float(rows[0]["t"]) == 0 and float(rows[-1]["t"]) == pytest.approx(3)
    assert float(rows[0]["q2"]) == pytest.approx(math.radians(60))
    user.run("simulate", "--control", "computed-torque", "--demo", "reach", "--speed", 4,
             "--preset", "offsets-loaded", "--model-param", "M3=0", "--output",
             "wrong-model.csv", "--animate", "run.html")
    user.run("animate", "--demo", "ice-skater", "--output", "skater.html")
    user.run("animate", "--input", "free.csv", "--preset", "offsets", "--output", "free.html")
    for page in ("run.html", "skater.html", "free.html"):
        text = (user.home / page).read_text(encoding="utf-8")
        assert text.startswith("<!DOCTYPE html>") and "MeshCat" in text, page


def test_check_and_grade(user):
    right, three_times = RIGHT_K2, RIGHT_K2.replace("/96", "/32")
    exercise = "counterbalanced-link2-kinetic-energy"
    assert "correct" in user.run("check", exercise, right).stdout.lower()
    wrong = user.run("check", exercise, three_times, expect=1)
    assert "3 times" in wrong.stdout
    answers = user.home / "answers"
    answers.mkdir()
    for student, answer in (("Ada", right), ("Bob", three_times)):
        (answers / f"{student}.toml").write_text(
            f'student = "{student}"\n[answers]\n{exercise} = "{answer}"\n')
    user.run("grade", "answers/", "--report", "class.csv")
    with open(user.home / "class.csv", newline="") as f:
        scores = {r["student"]: (r["status"], r["points"]) for r in csv.DictReader(f)}
    assert scores == {"Ada": ("correct", "1"), "Bob": ("wrong", "0")}


def test_check_from_python(user):
    verdict = user.python_says(
        "from chain3dof_cli.exercises import check; "
        f"r = check('counterbalanced-link2-kinetic-energy', '{RIGHT_K2}'); "
        "print(r.correct)")
    assert verdict.splitlines() == ["✓ correct", "True"]


@pytest.mark.parametrize("fmt", ["urdf", "mjcf"])
def test_export_writes_the_library_description(user, fmt):
    from chain3dof_cli.export import export

    user.run("export", "--format", fmt, "--preset", "offsets-loaded", "--output", f"arm.{fmt}")
    assert (user.home / f"arm.{fmt}").read_text() == export(
        build_arm("offsets-loaded", None, (), None), fmt)


def test_every_chapter_runs_as_a_notebook_outside_the_repository(installs):
    """`chain3dof notebooks DIR`, then every notebook executed there (nbclient), by a kernel of
    the fresh environment: only the installed package and what its ``notebook`` extra
    declares, with the runner (nbclient) in place of the front end (jupyterlab, which runs
    nothing itself and is not in the test environment), no repository on the path."""
    user = installs("compiled", ("notebook",), ("nbclient",), ("jupyterlab",))
    written = user.run("notebooks", "chapters").stdout.split()
    assert len(written) == len(CHAPTERS)
    report = user.python_says(NOTEBOOK_RUNNER)
    ran = json.loads(report)
    assert sorted(ran) == sorted(Path(p).name for p in written)
    assert all(errors == [] for errors in ran.values()), ran
    assert (user.home / "chapters" / "animations").is_dir()   # the animations beside them


#: Run in the fresh environment: execute each notebook in its folder; name -> error outputs.
NOTEBOOK_RUNNER = """
import json, pathlib, sys
import nbformat
from nbclient import NotebookClient
folder = pathlib.Path("chapters").resolve()
import chain3dof_cli
assert pathlib.Path(sys.prefix) in pathlib.Path(chain3dof_cli.__file__).parents
found = {}
for path in sorted(folder.glob("*.ipynb")):
    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(folder)}}).execute()
    found[path.name] = [o.get("ename") for c in nb.cells for o in c.get("outputs", [])
                        if o.get("output_type") == "error"]
    nbformat.write(nb, path)
print(json.dumps(found))
"""


def readme_examples():
    return re.findall(r"^```python\n(.*?)^```", (ROOT / "README.md").read_text(), re.S | re.M)


@pytest.mark.parametrize("number", range(len(readme_examples())))
def test_readme_python_examples_run(user, number):
    user.python_says(readme_examples()[number])
