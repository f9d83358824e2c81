"""Physical laws the model must obey, each checked so that a wrong model would fail it.

- M(theta) is symmetric positive definite, and 1/2 qd' M qd is the kinetic energy computed
  independently from rigid-body velocities (tests/newton_euler.py).
- Mdot - 2C is skew-symmetric, with C built from the derivation's own velocity coefficients
  (memo's C_ijk) and Mdot from the numeric mass matrix; a wrong C breaks it.
- Power balance: d/dt (K + P) = qd . tau along any motion, with K and P independent; a free
  motion (tau = 0) conserves energy, over a long integration too.
- The gravity torques hold a static arm still; the memo's printed sign (-G) would not.
"""

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from chain3dof_cli.symbolic import kinematics as kin
from chain3dof_cli.symbolic.derivation import derive
from chain3dof_cli.numerics import bias_torques, gravity_torques, joint_torques, mass_matrix
from newton_euler import inverse_dynamics, kinetic_energy, potential_energy
from random_arms import random_arm, random_states

RNG_SEED = 1977


def arms_and_states(count=6, n=40):
    rng = np.random.default_rng(RNG_SEED)
    return [(random_arm(rng), *random_states(rng, n)) for _ in range(count)]


CASES = arms_and_states()


def derivative(f, h):
    """d/dt f(t) at t = 0 by the five-point stencil (error ~ h^4)."""
    return (f(-2 * h) - 8 * f(-h) + 8 * f(h) - f(2 * h)) / (12 * h)


# --- M(theta) -------------------------------------------------------------------------------

@pytest.mark.parametrize("case", range(len(CASES)))
def test_mass_matrix_is_symmetric_positive_definite_and_gives_kinetic_energy(case):
    arm, q, qd, _ = CASES[case]
    M = mass_matrix(arm, q)
    assert M.shape == (len(q), 3, 3)
    np.testing.assert_array_equal(M, np.swapaxes(M, 1, 2))
    assert np.all(np.linalg.eigvalsh(M) > 0)
    K = 0.5 * np.einsum("ni,nij,nj->n", qd, M, qd)
    np.testing.assert_allclose(K, kinetic_energy(arm, q, qd), rtol=1e-12, atol=1e-12)
    # The inertial torques are M qdd.
    qdd = CASES[case][3]
    np.testing.assert_allclose(np.einsum("nij,nj->ni", M, qdd),
                               joint_torques(arm, q, qd, qdd).inertial, rtol=1e-12, atol=1e-9)


# --- Mdot - 2C ------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def christoffel():
    """C_ijk of the derivation (the memo's symmetric split of the rate-product coefficients),
    lambdified: a function (arm, q) -> array (N, 3, 3, 3)."""
    c = derive().assembled
    names = list(kin.parameter_symbols)
    args = [*kin.theta, *kin.parameter_symbols.values(), *kin.gravity_vector]
    table = [[[c.C(i, j, k) for k in range(3)] for j in range(3)] for i in range(3)]
    f = sp.lambdify(args, table, "numpy")

    def evaluate(arm, q):
        values = [getattr(arm, name) for name in names] + list(arm.gravity)
        out = np.empty((len(q), 3, 3, 3))
        rows = f(*q.T, *values)
        for i in range(3):
            for j in range(3):
                for k in range(3):
                    out[:, i, j, k] = rows[i][j][k]
        return out

    return evaluate


def step(qd):
    """A time step that moves every joint by at most 1e-4 rad: small enough for the stencil's
    h^4 error, large enough for rounding."""
    return 1e-4 / max(1.0, float(np.max(np.abs(qd))))


def mass_matrix_rate(arm, q, qd):
    """Mdot = dM/dt along q + qd t, by finite differences of the numeric mass matrix."""
    return derivative(lambda t: mass_matrix(arm, q + qd * t), step(qd))


def skewness(N):
    """Largest |N + N'| relative to the largest |N|."""
    return np.max(np.abs(N + np.swapaxes(N, 1, 2))) / np.max(np.abs(N))


@pytest.mark.parametrize("case", range(len(CASES)))
def test_mdot_minus_2c_is_skew_symmetric(christoffel, case):
    arm, q, qd, _ = CASES[case]
    gamma = christoffel(arm, q)
    C = np.einsum("nijk,nk->nij", gamma, qd)
    # This C is the one the torques use: C qd is the centrifugal plus Coriolis torque.
    t = joint_torques(arm, q, qd, np.zeros_like(q))
    np.testing.assert_allclose(np.einsum("nij,nj->ni", C, qd), t.centrifugal + t.coriolis,
                               rtol=1e-10, atol=1e-10)
    Mdot = mass_matrix_rate(arm, q, qd)
    assert skewness(Mdot - 2 * C) < 1e-9


@pytest.mark.parametrize("case", range(3))
def test_wrong_velocity_terms_break_skew_symmetry(christoffel, case):
    """The property is not automatic: a C with a wrong centrifugal sign, halved Coriolis
    terms, or C_ijk not split evenly between C_ijk and C_ikj fails it."""
    arm, q, qd, _ = CASES[case]
    gamma = christoffel(arm, q)
    diagonal = np.zeros_like(gamma)
    for j in range(3):
        diagonal[:, :, j, j] = gamma[:, :, j, j]
    off_diagonal = gamma - diagonal
    upper = np.triu(np.ones((3, 3)))
    lumped = diagonal + 2 * off_diagonal * upper   # all of V_ijk on C_ijk, j < k
    Mdot = mass_matrix_rate(arm, q, qd)
    for wrong in (off_diagonal - diagonal, diagonal + off_diagonal / 2, lumped):
        C = np.einsum("nijk,nk->nij", wrong, qd)
        assert skewness(Mdot - 2 * C) > 1e-3


# --- energy ---------------------------------------------------------------------------------

def energy(arm, q, qd):
    """K + P, both from the independent rigid-body formulas."""
    return kinetic_energy(arm, q, qd) + potential_energy(arm, q)


def power_balance(arm, q, qd, qdd):
    """(d/dt (K + P), qd . tau) along q(t) = q + qd t + qdd t^2 / 2, tau = joint_torques."""
    h = 10 * step(qd)
    dE = derivative(lambda t: energy(arm, q + qd * t + qdd * t * t / 2, qd + qdd * t), h)
    tau = joint_torques(arm, q, qd, qdd).total
    return dE, np.einsum("ni,ni->n", qd, tau)


@pytest.mark.parametrize("case", range(len(CASES)))
def test_power_of_the_actuators_is_the_rate_of_change_of_energy(case):
    arm, q, qd, qdd = CASES[case]
    dE, power = power_balance(arm, q, qd, qdd)
    np.testing.assert_allclose(dE, power, rtol=1e-8, atol=1e-8 * np.max(np.abs(power)))


def free_acceleration(arm, q, qd, flip_gravity=False, coriolis_factor=1.0):
    """qdd = M^-1 (-bias): the motion with no actuator torque.  ``flip_gravity`` uses the
    memo's printed gravity sign instead, ``coriolis_factor`` scales the Coriolis terms (both
    to show that a wrong model fails the energy test)."""
    bias = bias_torques(arm, q, qd)
    if flip_gravity:
        bias = bias - 2 * gravity_torques(arm, q)
    if coriolis_factor != 1.0:
        coriolis = joint_torques(arm, q, qd, np.zeros_like(q)).coriolis
        bias = bias + (coriolis_factor - 1.0) * coriolis
    return np.linalg.solve(mass_matrix(arm, q), -bias[..., None])[..., 0]


@pytest.mark.parametrize("case", range(len(CASES)))
def test_free_motion_conserves_energy_at_each_instant(case):
    arm, q, qd, _ = CASES[case]
    qdd = free_acceleration(arm, q, qd)
    dE, power = power_balance(arm, q, qd, qdd)
    np.testing.assert_allclose(power, 0.0, atol=1e-9)
    scale = np.max(np.abs(kinetic_energy(arm, q, qd)))
    assert np.max(np.abs(dE)) < 1e-8 * scale
    # With the memo's -G, or with Coriolis terms half as large, the "free" arm would gain or
    # lose energy.
    for wrong in ({"flip_gravity": True}, {"coriolis_factor": 0.5}):
        dE_wrong, _ = power_balance(arm, q, qd, free_acceleration(arm, q, qd, **wrong))
        assert np.max(np.abs(dE_wrong)) > 1e-2 * scale, wrong


def test_free_motion_conserves_energy_over_time():
    """Integrating the unpowered arm for a second keeps K + P constant while energy flows
    between K and P."""
    arm, q, qd, _ = CASES[0]
    y0 = np.concatenate([q[0], qd[0]])

    def rhs(_t, y):
        return np.concatenate([y[3:], free_acceleration(arm, y[:3], y[3:])])

    sol = solve_ivp(rhs, (0.0, 1.0), y0, method="DOP853", rtol=1e-10, atol=1e-10,
                    t_eval=np.linspace(0, 1, 21))
    assert sol.success
    E = energy(arm, sol.y[:3].T, sol.y[3:].T)
    K0 = kinetic_energy(arm, q[0], qd[0])
    assert np.max(np.abs(E - E[0])) < 1e-8 * K0
    # The motion really explored the workspace: the energy moved between K and P.
    K = kinetic_energy(arm, sol.y[:3].T, sol.y[3:].T)
    assert np.ptp(K) > 1e-2 * K0


# --- gravity --------------------------------------------------------------------------------

def forward_dynamics(arm, q, qd, tau):
    """qdd (N, 3) from the independent Newton-Euler: M e_j = RNEA(q, 0, e_j) - RNEA(q, 0, 0)."""
    zero = np.zeros_like(q)
    held = inverse_dynamics(arm, q, zero, zero)
    M = np.stack([inverse_dynamics(arm, q, zero, zero + e) - held for e in np.eye(3)], -1)
    return np.linalg.solve(M, (tau - inverse_dynamics(arm, q, qd, zero))[..., None])[..., 0]


@pytest.mark.parametrize("case", range(len(CASES)))
def test_gravity_torques_hold_a_static_arm_still(case):
    arm, q, _, _ = CASES[case]
    zero = np.zeros_like(q)
    G = gravity_torques(arm, q)
    # In the package's own equations of motion ...
    qdd = np.linalg.solve(mass_matrix(arm, q), (G - bias_torques(arm, q, zero))[..., None])
    np.testing.assert_allclose(qdd, 0.0, atol=1e-9)
    # ... and in the independent Newton-Euler dynamics: G holds the arm, -G does not.
    held = forward_dynamics(arm, q, zero, G)
    np.testing.assert_allclose(held, 0.0, atol=1e-9 * max(1.0, np.max(np.abs(G))))
    falling = np.max(np.abs(forward_dynamics(arm, q, zero, zero)), axis=1)
    memo = np.max(np.abs(forward_dynamics(arm, q, zero, -G)), axis=1)
    np.testing.assert_allclose(memo, 2 * falling, rtol=1e-9)
    assert np.all(falling > 1e-3)


@pytest.mark.parametrize("case", range(len(CASES)))
def test_gravity_torque_is_the_gradient_of_potential_energy(case):
    """G = +dP/dtheta (not the memo's -dP/dtheta): an unpowered arm released from rest moves
    downhill, its potential energy falling."""
    arm, q, _, _ = CASES[case]
    G = gravity_torques(arm, q)
    h = 1e-3
    gradient = np.column_stack([
        derivative(lambda t: potential_energy(arm, q + t * e), h) for e in np.eye(3)])
    np.testing.assert_allclose(G, gradient, rtol=1e-8, atol=1e-9 * np.max(np.abs(G)))
    zero = np.zeros_like(q)
    qdd = free_acceleration(arm, q, zero)
    t = 1e-3
    moving = np.linalg.norm(G, axis=1) > 1e-6
    fallen = potential_energy(arm, q + qdd * t * t / 2) - potential_energy(arm, q)
    assert np.all(fallen[moving] < 0)
