"""The terminal face: every format, batch mode, and every bad input a user can type."""

import csv
import io
import json
import math

import numpy as np
import pytest

from contract import error_line
from chain3dof_cli.numerics import joint_torques
from chain3dof_cli.parameters import Arm, preset

STATE = ("--q", 10, 20, 30, "--qd", 1, 2, 3, "--qdd", 4, 5, 6)


def expected(arm, q, qd, qdd):
    return joint_torques(arm, np.radians(q), np.radians(qd), np.radians(qdd))


def test_json_follows_the_documented_contract(cli):
    r = cli("torques", *STATE, "--preset", "offsets-loaded", "--format", "json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert set(out) == {"units", "state", "arm", "joints"}
    assert out["units"]["angle"] == "deg" and out["units"]["torque"] == "N m"
    assert out["state"] == {"q": [10, 20, 30], "qd": [1, 2, 3], "qdd": [4, 5, 6]}
    assert [j["joint"] for j in out["joints"]] == [1, 2, 3]
    t = expected(preset("offsets-loaded"), [10, 20, 30], [1, 2, 3], [4, 5, 6])
    for i, joint in enumerate(out["joints"]):
        for term in ("inertial", "centrifugal", "coriolis", "gravity", "total"):
            assert joint[term] == pytest.approx(getattr(t, term)[i], abs=1e-12)
        assert set(joint["bodies"]) == {"column", "link2", "link3", "load2", "load3"}
        for body, value in joint["bodies"].items():
            assert value == pytest.approx(t.bodies[body][i], abs=1e-12)
        assert sum(joint["bodies"].values()) == pytest.approx(joint["total"], abs=1e-12)


def test_radians_are_taken_as_given(cli):
    r = cli("torques", "--q", 0.1, 0.2, 0.3, "--qd", 1, 0, 0, "--rad", "--format", "json")
    out = json.loads(r.stdout)
    assert out["units"]["rate"] == "rad/s"
    t = joint_torques(Arm(), [0.1, 0.2, 0.3], [1, 0, 0], [0, 0, 0])
    assert [j["total"] for j in out["joints"]] == pytest.approx(list(t.total), abs=1e-12)


def test_csv_has_a_row_per_joint(cli):
    r = cli("torques", *STATE, "--format", "csv")
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    assert [row["joint"] for row in rows] == ["1", "2", "3"]
    t = expected(Arm(), [10, 20, 30], [1, 2, 3], [4, 5, 6])
    assert [float(row["total"]) for row in rows] == pytest.approx(list(t.total), abs=1e-12)


def test_table_names_units_terms_and_bodies(cli):
    r = cli("torques", *STATE, "--param", "M3=2")
    assert r.returncode == 0
    for word in ("deg/s^2", "N m", "inertial", "centrifugal", "Coriolis", "gravity", "total",
                 "column", "link2", "link3", "load2", "load3", "M3=2"):
        assert word in r.stdout
    t = expected(Arm(M3=2), [10, 20, 30], [1, 2, 3], [4, 5, 6])
    total_line = next(line for line in r.stdout.splitlines() if line.strip().startswith("total"))
    assert [float(x) for x in total_line.split()[1:]] == pytest.approx(list(t.total), abs=1e-4)


def test_arm_file_and_overrides_and_gravity(cli, tmp_path):
    arm_file = tmp_path / "arm.toml"
    arm_file.write_text('preset = "offsets"\nm2 = 3.5\nM3 = 0.25\n')
    r = cli("torques", *STATE, "--arm", arm_file, "--param", "l3=0.7", "--gravity", 1, 0, -9,
            "--format", "json")
    out = json.loads(r.stdout)
    arm = preset("offsets").with_values({"m2": 3.5, "M3": 0.25, "l3": 0.7,
                                         "gravity": (1.0, 0.0, -9.0)})
    assert out["arm"]["m2"] == 3.5 and out["arm"]["gravity"] == [1.0, 0.0, -9.0]
    t = expected(arm, [10, 20, 30], [1, 2, 3], [4, 5, 6])
    assert [j["total"] for j in out["joints"]] == pytest.approx(list(t.total), abs=1e-12)


def test_batch_matches_single_queries(cli, tmp_path):
    rng = np.random.default_rng(7)
    states = rng.uniform(-90, 90, size=(50, 9))
    path = tmp_path / "states.csv"
    with open(path, "w") as f:
        f.write("q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n")
        for row in states:
            f.write(",".join(repr(float(x)) for x in row) + "\n")
    out = tmp_path / "torques.csv"
    r = cli("torques", "--input", path, "--output", out, "--preset", "offsets-loaded")
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(open(out)))
    assert len(rows) == 50
    t = expected(preset("offsets-loaded"), states[:, :3], states[:, 3:6], states[:, 6:])
    for j in (1, 2, 3):
        got = np.array([float(row[f"tau{j}_total"]) for row in rows])
        np.testing.assert_allclose(got, t.total[:, j - 1], rtol=1e-13, atol=1e-12)
        got = np.array([float(row[f"tau{j}_load3"]) for row in rows])
        np.testing.assert_allclose(got, t.bodies["load3"][:, j - 1], rtol=1e-13, atol=1e-12)


def test_batch_without_header_to_stdout(cli, tmp_path):
    path = tmp_path / "states.csv"
    path.write_text("0,90,0,0,0,0,0,0,0\n")
    r = cli("torques", "--input", path)
    lines = r.stdout.splitlines()
    assert lines[0].startswith("q1,q2,q3,qd1") and len(lines) == 2
    header = lines[0].split(",")
    gravity2 = float(lines[1].split(",")[header.index("tau2_gravity")])
    assert gravity2 == pytest.approx(-9.81 * (2.0 * 0.25 + 1.5 * 0.75))


BAD_INPUTS = [
    (("torques", "--q", 0, "x", 0), "not a number"),
    (("torques", "--q", 0, "nan", 0), "finite"),
    (("torques", "--q", 0, "1_0", 0), "not a number"),
    (("torques", "--q", 0, "١٢", 0), "not a number"),
    (("torques", "--q", 0, 1, 2, "--param", "m2=1_0"), "must be a number"),
    (("torques", "--q", 0, 1, 2, "--preset", "offsets", "--preset", "offsets"),
     "--preset is given more than once"),
    (("torques", "--q", 0, 1, 2, "--format", "csv", "--format", "json"),
     "--format is given more than once"),
    (("torques", "--q", 0, 1, 2, "--q", 0, 1, 2), "--q is given more than once"),
    (("exercises", "list", "--chapter", 2, "--chapter", 3), "--chapter is given more than once"),
    (("torques", "--q", 0, "inf", 0), "finite"),
    (("torques", "--q", 0, 1), "requires 3 arguments"),
    (("torques", "--q", 0, 1, 2, "--param", "m2=-1"), "cannot be negative"),
    (("torques", "--q", 0, 1, 2, "--param", "l2=0"), "must be positive"),
    (("torques", "--q", 0, 1, 2, "--param", "l3=abc"), "must be a number"),
    (("torques", "--q", 0, 1, 2, "--param", "m2=nan"), "finite"),
    (("torques", "--q", 0, 1, 2, "--param", "mass=1"), "known parameters: m1"),
    (("torques", "--q", 0, 1, 2, "--param", "m2"), "NAME=VALUE"),
    (("torques", "--q", 0, 1, 2, "--preset", "nope"), "nope"),
    (("torques", "--q", 0, 1, 2, "--arm", "/no/such/arm.toml"), "not found"),
    (("torques", "--q", 0, 1, 2, "--format", "xml"), "xml"),
    (("torques", "--q", 0, 1, 2, "--gravity", 0, 0), "requires 3 arguments"),
    (("torques",), "--q"),
    (("torques", "--input", "/no/such/states.csv"), "not found"),
    (("torques", "--q", 0, 1, 2, "--output", "x.csv"), "--input"),
    (("torques", "--bogus"), "bogus"),
    (("frobnicate",), "frobnicate"),
    (("equations", "--device", "sideways"), "sideways"),
]


@pytest.mark.parametrize("args, needle", BAD_INPUTS, ids=[" ".join(map(str, a)) for a, _ in BAD_INPUTS])
def test_bad_input_is_one_line_and_exit_2(cli, args, needle):
    r = cli(*args)
    assert r.stdout == ""
    assert needle in error_line(r)


BAD_FILES = [
    ("arm.toml", "m2 = = 3\n", "not valid TOML"),
    ("arm.toml", "m2 = 'heavy'\n", "must be a number"),
    ("arm.toml", "wheels = 4\n", "unknown parameter"),
    ("arm.toml", "m3 = -2\n", "cannot be negative"),
    ("states.csv", "q1,q2,q3\n1,2,3\n", "lacks column"),
    ("states.csv", "1,2,3,4\n", "expected 9 values"),
    ("states.csv", "1,2,3,4,5,6,7,8,x\n", "not a number"),
    ("states.csv", "1,2,3,4,5,6,7,8,nan\n", "not finite"),
    ("states.csv", "1,2,3,4,5,6,7,8,1_0\n", "not a number"),
    ("states.csv", "", "no rows"),
    ("states.csv", "\xff\xfe\x00garbage", "is not UTF-8 text"),
]


@pytest.mark.parametrize("name, content, needle", BAD_FILES, ids=[c for _, c, _ in BAD_FILES])
def test_bad_files_are_one_line_and_exit_2(cli, tmp_path, name, content, needle):
    path = tmp_path / name
    path.write_bytes(content.encode("latin-1"))
    option = "--arm" if name.endswith(".toml") else "--input"
    args = ("torques", option, path) + (("--q", 1, 2, 3) if option == "--arm" else ())
    assert needle in error_line(cli(*args))


def test_help_and_version(cli):
    for command in ("torques", "equations", "params"):
        r = cli(command, "--help")
        assert r.returncode == 0 and "Usage:" in r.stdout
    r = cli("--version")
    assert r.returncode == 0 and "chain3dof" in r.stdout


def test_params_says_presets_are_illustrative(cli):
    r = cli("params", "--preset", "offsets")
    assert r.returncode == 0
    assert "illustrative" in r.stdout and "delta2" in r.stdout and "0.12" in r.stdout


def test_equations_text_and_latex(cli):
    r = cli("equations", "--device", "no-offsets")
    assert r.returncode == 0
    assert "I_11 = R**2*m1/2" in r.stdout.replace(" + ", " + ")
    assert "V_223 = -l2*l3*m3*s3" in r.stdout
    r = cli("equations", "--device", "offsets", "--loads", "--bodies", "--format", "latex")
    assert r.returncode == 0 and r"\delta_{3}" in r.stdout and "share of load3" in r.stdout


def test_single_query_imports_neither_numpy_nor_sympy():
    import subprocess
    import sys

    code = ("import sys; from chain3dof_cli.cli.main import main; main(['torques', '--q', '1', '2', "
            "'3']); print(sorted(m for m in ('numpy', 'sympy') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout
    assert out.strip().splitlines()[-1] == "[]"


def test_gravity_torque_sign_holds_the_arm(cli):
    """Straight out horizontally (theta2 = 90 deg) gravity pulls link 2 towards theta2 = 180;
    the actuator must push back: a negative torque at joint 2 of magnitude g times the
    moment of the links about joint 2."""
    out = json.loads(cli("torques", "--q", 0, 90, 0, "--format", "json").stdout)
    arm = Arm()
    moment = arm.m2 * arm.l2 / 2 + arm.m3 * (arm.l2 + arm.l3 / 2)
    assert out["joints"][1]["gravity"] == pytest.approx(-9.81 * moment)
    assert math.isclose(out["joints"][2]["gravity"], -9.81 * arm.m3 * arm.l3 / 2)
