"""`chain3dof export`: the URDF loads in Pinocchio and the MJCF in MuJoCo, and both compute the
inverse dynamics of :func:`chain3dof_cli.numerics.joint_torques` at random states of random
arms (offsets, loads, tilted gravity): to 1e-9 relative with Pinocchio, 1e-6 with MuJoCo.
Both are independent implementations (Featherstone's recursive Newton-Euler), so agreement
checks the file, frames and inertias included, against the memo's derivation."""

import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from chain3dof_cli import numerics
from chain3dof_cli.export import bodies, mjcf, urdf
from chain3dof_cli.parameters import Arm
from contract import error_line

ARMS, STATES = 10, 1000


def random_arms(seed=478):
    rng = np.random.default_rng(seed)
    for _ in range(ARMS):
        m1, m2, m3, M2, M3 = rng.uniform(0.1, 5.0, 5)
        R, H, l2, l3 = rng.uniform(0.05, 1.0, 4)
        delta2, delta3 = rng.uniform(-0.3, 0.3, 2)
        gravity = tuple(rng.normal(0, 1, 3) + (0, 0, -9.81))
        yield Arm(m1=m1, R=R, H=H, m2=m2, l2=l2, m3=m3, l3=l3, delta2=delta2, delta3=delta3,
                  M2=M2, M3=M3, gravity=gravity)


def random_states(seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(-np.pi, np.pi, (STATES, 3)), *rng.normal(0, 3, (2, STATES, 3))


def relative_error(theirs, ours):
    """Each state's largest difference over its largest torque; the worst state's."""
    return np.max(np.abs(theirs - ours).max(axis=1) / np.abs(ours).max(axis=1))


@pytest.mark.parametrize("n, arm", list(enumerate(random_arms())))
def test_pinocchio_computes_our_torques_from_the_urdf(n, arm):
    model = pin.buildModelFromXML(urdf(arm))
    model.gravity = pin.Motion(np.array(arm.gravity), np.zeros(3))  # URDF holds no gravity
    data = model.createData()
    q, qd, qdd = random_states(n)
    # URDF "continuous" joints: Pinocchio's configuration is (cos, sin) per joint
    config = np.stack([np.cos(q), np.sin(q)], -1).reshape(STATES, 6)
    theirs = np.array([pin.rnea(model, data, config[k], qd[k], qdd[k]) for k in range(STATES)])
    assert model.nv == 3 and relative_error(theirs, numerics.joint_torques(arm, q, qd, qdd)
                                            .total) < 1e-9


@pytest.mark.parametrize("n, arm", list(enumerate(random_arms())))
def test_mujoco_computes_our_torques_from_the_mjcf(n, arm):
    model = mujoco.MjModel.from_xml_string(mjcf(arm))
    data = mujoco.MjData(model)
    q, qd, qdd = random_states(n)
    theirs = np.empty_like(q)
    for k in range(STATES):
        data.qpos[:], data.qvel[:], data.qacc[:] = q[k], qd[k], qdd[k]
        mujoco.mj_inverse(model, data)
        theirs[k] = data.qfrc_inverse
    assert model.nv == 3 and np.allclose(model.opt.gravity, arm.gravity)
    assert relative_error(theirs, numerics.joint_torques(arm, q, qd, qdd).total) < 1e-6


def test_pinocchio_sees_the_bodies_where_the_memo_puts_them():
    """Total mass, and the tip of link 3 at the memo's position at a pose."""
    from chain3dof_cli.geometry import joint_positions

    arm = Arm(delta2=0.12, delta3=-0.05, M2=0.5, M3=1.0)
    model = pin.buildModelFromXML(urdf(arm))
    data = model.createData()
    q = np.array([0.4, 0.9, -0.6])
    pin.forwardKinematics(model, data, np.stack([np.cos(q), np.sin(q)], -1).ravel())
    pin.updateFramePlacements(model, data)
    tip = data.oMf[model.getFrameId("load3")].translation
    np.testing.assert_allclose(tip, joint_positions(arm, q).tip, atol=1e-12)
    assert sum(i.mass for i in model.inertias) == pytest.approx(sum(b.mass for b in bodies(arm)))


def test_the_zero_pose_is_upright():
    """All angles zero: link 3's tip straight above the origin, l2 + l3 up, offsets sideways."""
    arm = Arm(delta2=0.1, delta3=0.05, M3=1.0)
    model = mujoco.MjModel.from_xml_string(mjcf(arm))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    np.testing.assert_allclose(data.body("load3").xpos, [0.0, 0.05, arm.l2 + arm.l3], atol=1e-12)


@pytest.mark.parametrize("fmt", ["urdf", "mjcf"])
def test_cli_writes_the_same_file(cli, tmp_path, fmt):
    out = tmp_path / f"arm.{fmt}"
    result = cli("export", "--format", fmt, "--preset", "offsets-loaded", "--gravity", 0, 1,
                 -9.81, "--output", out)
    assert result.returncode == 0, result.stderr
    from chain3dof_cli.parameters import build_arm

    arm = build_arm("offsets-loaded", None, (), (0.0, 1.0, -9.81))
    text = out.read_text()
    assert text == {"urdf": urdf, "mjcf": mjcf}[fmt](arm)
    ET.fromstring(text.split("\n", 1)[1] if fmt == "urdf" else text)  # well-formed XML


def test_cli_refuses_bad_input(cli, tmp_path):
    for args in (("--format", "sdf"), ("--format", "urdf", "--param", "m2=-1"),
                 ("--format", "mjcf", "--output", tmp_path / "missing" / "arm.xml")):
        result = cli("export", *args)
        error_line(result)
