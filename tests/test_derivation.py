"""The derivation holds together: each step of the memo's method agrees with a direct one."""

from dataclasses import fields

import pytest
import sympy as sp

from chain3dof_cli.kernels import generated as kernel
from chain3dof_cli.parameters import GRAVITY, PARAMETERS, Arm
from chain3dof_cli.symbolic import kinematics as kin
from chain3dof_cli.symbolic.algebra import same
from chain3dof_cli.symbolic.derivation import NO_OFFSETS, derive
from chain3dof_cli.symbolic.kinematics import RATE_PRODUCTS


@pytest.fixture(scope="module")
def full():
    return derive(offsets=True, loads=True)


def test_the_parameter_table_is_the_arm_and_the_kernel_order(full):
    """Arm's fields are the table's rows, and the kernel takes exactly the parameters the
    torques depend on, in the table's order (the column's height H changes no torque)."""
    assert [f.name for f in fields(Arm)] == [*PARAMETERS, "gravity"]
    used = {s.name for t in full.torques for s in t.free_symbols}
    table = [*PARAMETERS, *GRAVITY]
    assert list(kernel.PARAMETERS) == [name for name in table if name in used]
    assert "H" not in kernel.PARAMETERS and "H" in PARAMETERS


def test_column_inertia_comes_from_shells(full):
    column = full.bodies["column"]
    assert sp.simplify(column.kinetic_energy - kin.m1 * kin.R ** 2 / 2 * kin.theta_dot[0] ** 2 / 2) == 0
    assert column.motion == (kin.m1 * kin.R ** 2 / 2 * kin.theta_ddot[0], 0, 0)


@pytest.mark.parametrize("name", ["link2", "link3"])
def test_rod_energy_by_the_memo_formula_equals_direct_integration(full, name):
    b = full.bodies[name]
    a, bb, c = b.quadratic
    assert same(b.speed_squared, a + bb * kin.s + c * kin.s ** 2)
    direct = sp.integrate(b.body.mass / b.body.extent * b.speed_squared / 2,
                          (kin.s, 0, b.body.extent))
    assert same(b.kinetic_energy, direct)


@pytest.mark.parametrize("name", ["link2", "link3", "load2", "load3"])
def test_speed_squared_is_v_dot_v(full, name):
    b = full.bodies[name]
    assert same(b.speed_squared, (b.velocity.T * b.velocity)[0])


def test_no_offset_device_is_the_offset_device_with_zero_offsets(full):
    plain = derive(offsets=False, loads=True)
    for name, b in plain.bodies.items():
        for i in range(3):
            assert same(b.share[i], full.bodies[name].share[i].subs(NO_OFFSETS))


def test_coefficients_rebuild_the_torques(full):
    c = full.assembled
    for i in range(3):
        rebuilt = c.gravity[i] + sum(c.inertia[i][j] * kin.theta_ddot[j] for j in range(3))
        rebuilt += sum(c.rate_products[i][(j, k)] * kin.theta_dot[j] * kin.theta_dot[k]
                       for j, k in RATE_PRODUCTS)
        assert same(rebuilt, full.torques[i])
        # the memo's symmetric double sum gives the same
        double_sum = sum(c.C(i, j, k) * kin.theta_dot[j] * kin.theta_dot[k]
                         for j in range(3) for k in range(3))
        single = sum(c.rate_products[i][(j, k)] * kin.theta_dot[j] * kin.theta_dot[k]
                     for j, k in RATE_PRODUCTS)
        assert same(double_sum, single)


def test_inertia_matrix_is_symmetric(full):
    I = full.assembled.inertia
    for i in range(3):
        for j in range(3):
            assert same(I[i][j], I[j][i])


def test_coefficients_depend_on_configuration_only(full):
    """'all three kinds of coefficients G_i, I_ij and C_ijk are functions of the
    configuration only' (Calculation of actuator torques)."""
    c = full.assembled
    rates = set(kin.theta_dot) | set(kin.theta_ddot)
    values = [c.gravity[i] for i in range(3)] + [v for row in c.inertia for v in row]
    values += [v for row in c.rate_products for v in row.values()]
    assert all(not (sp.sympify(v).free_symbols & rates) for v in values)


def test_gravity_torque_is_the_potential_slope(full):
    """The actuator supplies +dP/dtheta: with P = -m r.g, the potential rises as the arm is
    pushed against gravity."""
    P = sum(b.potential_energy for b in full.bodies.values())
    for i, q in enumerate(kin.theta):
        assert same(full.assembled.gravity[i], sp.diff(P, q))
