"""The package's torques against an independent recursive Newton-Euler (tests/newton_euler.py).

The RNEA shares nothing with the Lagrangian derivation but the parameter values, so agreement
at random states of random arms (offsets, loads, tilted gravity, massless bodies) checks the
positions, the energies, the Euler-Lagrange step, the memo-style split into terms and the
generated code at once.
"""

from dataclasses import replace

import numpy as np
import pytest

from chain3dof_cli.numerics import joint_torques
from chain3dof_cli.parameters import PRESETS
from chain3dof_cli.torques import BODIES, TERMS, state_torques
from newton_euler import inverse_dynamics
from random_arms import random_arm, random_states

#: The RNEA and the kernel round differently; torques reach ~1e3 N m at the fastest states.
RTOL, ATOL = 1e-9, 1e-9
#: Which Arm masses make up each body's share.
BODY_MASSES = {"column": "m1", "link2": "m2", "link3": "m3", "load2": "M2", "load3": "M3"}
MASSES = tuple(BODY_MASSES.values())


def arms():
    """Presets, random arms, and random arms with some bodies massless, by name."""
    rng = np.random.default_rng(478)
    out = [(name, arm) for name, (_text, arm) in PRESETS.items()]
    out += [(f"random{k}", random_arm(rng)) for k in range(8)]
    for k, massless in enumerate([MASSES, ("m1", "m2"), ("m3", "M3"), ("M2", "M3"), ("m2",)]):
        out.append((f"massless{k}", random_arm(rng, massless)))
    return out


ARMS = arms()
#: Each arm with its own seed for its random states.
SEEDED = [(1000 + k, arm) for k, (_name, arm) in enumerate(ARMS)]
IDS = [name for name, _ in ARMS]


def close(actual, expected):
    np.testing.assert_allclose(actual, expected, rtol=RTOL, atol=ATOL)


@pytest.mark.parametrize("seed, arm", SEEDED, ids=IDS)
def test_total_agrees_with_newton_euler(seed, arm):
    q, qd, qdd = random_states(np.random.default_rng(seed))
    close(joint_torques(arm, q, qd, qdd).total, inverse_dynamics(arm, q, qd, qdd))


@pytest.mark.parametrize("seed, arm", SEEDED, ids=IDS)
def test_each_term_agrees_with_newton_euler(seed, arm):
    """gravity = RNEA(q, 0, 0); inertial = RNEA(q, 0, qdd) - gravity; the velocity terms
    RNEA(q, qd, 0) - gravity; the centrifugal part is what each joint's rate does alone."""
    q, qd, qdd = random_states(np.random.default_rng(seed + 500), 50)
    t = joint_torques(arm, q, qd, qdd)
    zero = np.zeros_like(q)
    gravity = inverse_dynamics(arm, q, zero, zero)
    close(t.gravity, gravity)
    close(t.inertial, inverse_dynamics(arm, q, zero, qdd) - gravity)
    velocity = inverse_dynamics(arm, q, qd, zero) - gravity
    close(t.centrifugal + t.coriolis, velocity)
    centrifugal = sum(inverse_dynamics(arm, q, qd * np.eye(3)[j], zero) - gravity
                      for j in range(3))
    close(t.centrifugal, centrifugal)
    close(t.coriolis, velocity - centrifugal)


@pytest.mark.parametrize("arm", [a for _, a in ARMS[:6]], ids=[name for name, _ in ARMS[:6]])
def test_body_shares_agree_with_newton_euler(arm):
    """T_ij, the torque at joint i for body j, is the RNEA of the arm with only body j's mass
    (torques are linear in the masses)."""
    q, qd, qdd = random_states(np.random.default_rng(2), 50)
    shares = joint_torques(arm, q, qd, qdd).bodies
    assert set(shares) == set(BODY_MASSES)
    for body, mass in BODY_MASSES.items():
        alone = replace(arm, **{m: (getattr(arm, m) if m == mass else 0.0) for m in MASSES})
        close(shares[body], inverse_dynamics(alone, q, qd, qdd))


@pytest.mark.parametrize("arm", [a for _, a in ARMS], ids=[name for name, _ in ARMS])
def test_shares_and_terms_sum_to_total(arm):
    q, qd, qdd = random_states(np.random.default_rng(3), 50)
    t = joint_torques(arm, q, qd, qdd)
    close(sum(t.bodies.values()), t.total)
    close(t.inertial + t.centrifugal + t.coriolis + t.gravity, t.total)
    assert t.total.shape == q.shape


@pytest.mark.parametrize("arm", [a for _, a in ARMS[::3]], ids=[name for name, _ in ARMS[::3]])
def test_single_state_path_agrees_with_vectorised_path(arm):
    q, qd, qdd = random_states(np.random.default_rng(4), 20)
    batch = joint_torques(arm, q, qd, qdd)
    for n in range(len(q)):
        one = state_torques(arm, tuple(q[n]), tuple(qd[n]), tuple(qdd[n]))
        single = joint_torques(arm, q[n], qd[n], qdd[n])
        assert single.total.shape == (3,)
        close(one.total, batch.total[n])
        close(single.total, batch.total[n])
        for term in TERMS:
            close(one.terms[term], getattr(batch, term)[n])
        for body in BODIES:
            close(one.bodies[body], batch.bodies[body][n])


def test_batches_give_each_state_its_own_torques():
    """A batch, given as strided views and broadcast rows, gives each state the torques the
    single-state pure-Python path gives it alone."""
    arm = ARMS[2][1]
    q, qd, qdd = random_states(np.random.default_rng(5), 301)
    wide = np.repeat(q, 2, axis=1)[:, ::2]            # a non-contiguous view of q
    batch = joint_torques(arm, wide, qd, qdd[0]).total   # qdd broadcast over the states
    for n in (0, 1, 150, 300):
        close(batch[n], state_torques(arm, tuple(q[n]), tuple(qd[n]), tuple(qdd[0])).total)
    close(batch, inverse_dynamics(arm, q, qd, np.broadcast_to(qdd[0], q.shape)))


def test_newton_euler_is_sensitive_to_what_it_checks():
    """The comparison can fail: a changed offset, load or gravity moves the RNEA's torques
    far beyond the tolerance."""
    arm = ARMS[2][1]
    q, qd, qdd = random_states(np.random.default_rng(6), 20)
    ours = joint_torques(arm, q, qd, qdd).total
    for change in ({"delta3": arm.delta3 + 1e-3}, {"M3": arm.M3 + 1e-3},
                   {"gravity": (0.01, 0.0, -9.81)}, {"R": arm.R * 1.01}):
        other = inverse_dynamics(replace(arm, **change), q, qd, qdd)
        assert np.max(np.abs(other - ours)) > 1e3 * ATOL, change
