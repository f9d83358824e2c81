"""The numeric joint positions are the memo's sympy positions, evaluated: checked by
substituting numbers into the sympy expressions directly at random poses."""

import numpy as np
import sympy as sp

from chain3dof_cli.symbolic import kinematics as k
from chain3dof_cli.geometry import POINTS, joint_positions
from chain3dof_cli.parameters import Arm

ARM = Arm(l2=0.55, l3=0.35, delta2=0.12, delta3=-0.07)


def sympy_point(expr, q):
    values = {**dict(zip(k.theta, q)), k.l2: ARM.l2, k.l3: ARM.l3,
              k.delta2: ARM.delta2, k.delta3: ARM.delta3}
    return np.array([float(c.subs(values)) for c in expr])


def test_points_match_sympy_positions_at_random_poses():
    rng = np.random.default_rng(478)
    poses = rng.uniform(-np.pi, np.pi, size=(5, 3))
    batch = joint_positions(ARM, poses)
    exprs = {"shoulder": k.link2_particle(0), "elbow": k.link2_particle(k.l2),
             "forearm": k.link3_particle(0), "tip": k.link3_particle(k.l3)}
    for n, q in enumerate(poses):
        single = joint_positions(ARM, q)
        for name in POINTS:
            expected = sympy_point(exprs[name], q)
            assert np.allclose(getattr(single, name), expected, atol=1e-12), name
            assert np.allclose(getattr(batch, name)[n], expected, atol=1e-12), name


def test_links_keep_their_lengths_and_offsets_run_sideways():
    rng = np.random.default_rng(1977)
    p = joint_positions(ARM, rng.uniform(-np.pi, np.pi, size=(50, 3)))
    assert np.allclose(np.linalg.norm(p.elbow - p.shoulder, axis=1), ARM.l2)
    assert np.allclose(np.linalg.norm(p.tip - p.forearm, axis=1), ARM.l3)
    # the step from link 2 to link 3 is delta3 - delta2 along the joint axis
    assert np.allclose(p.forearm - p.elbow, (ARM.delta3 - ARM.delta2) * p.sideways)
    assert np.allclose(np.einsum("ij,ij->i", p.radial, p.sideways), 0.0)
    assert np.allclose(p.sideways[:, 2], 0.0)
