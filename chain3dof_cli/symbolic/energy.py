"""Steps 2 and 3 of the memo's plan: v^2 of a particle, then each body's kinetic energy by
integration, and its potential energy in a gravity field of any direction.

"Review of basic mechanics": for a thin uniform rod of mass m and length l, v^2(s) is a
quadratic a + b s + c s^2 in the distance s along the rod, so

    K = m/(2 l) [a l + b l^2/2 + c l^3/3].

The column is integrated over cylindrical shells instead ("The upright column"), and a point
load is a single particle ("Mass concentration at the end of link 2 / link 3").  Potential
energy is P = -m r_cm . g ("Gravity compensation in general case").
"""

from dataclasses import dataclass
from typing import Callable

import sympy as sp

from . import kinematics as kin
from .algebra import tidy


@dataclass(frozen=True)
class Body:
    """One body of the arm, described as the memo integrates it.

    ``kind`` is ``"shells"`` (the column: particles on shells of radius s in [0, extent]),
    ``"rod"`` (uniform along s in [0, extent]) or ``"point"`` (a single particle at
    s = extent of ``position``).

    >>> [(b.name, b.kind, b.extent) for b in BODIES][1:4]
    [('link2', 'rod', l2), ('link3', 'rod', l3), ('load2', 'point', l2)]
    """

    name: str
    title: str
    mass: sp.Symbol
    kind: str
    extent: sp.Expr
    position: Callable
    section: str


BODIES = (
    Body("column", "upright column", kin.m1, "shells", kin.R, kin.column_particle,
         "The upright column"),
    Body("link2", "link 2", kin.m2, "rod", kin.l2, kin.link2_particle, "The second link"),
    Body("link3", "link 3", kin.m3, "rod", kin.l3, kin.link3_particle,
         "The third and last link"),
    Body("load2", "load at the end of link 2", kin.M2, "point", kin.l2, kin.link2_particle,
         "Mass concentration at the end of link 2"),
    Body("load3", "load at the end of link 3", kin.M3, "point", kin.l3, kin.link3_particle,
         "Mass concentration at the end of link 3 -- load carried"),
)

BODY_NAMES = tuple(body.name for body in BODIES)


def particle_position(body):
    """r of the particle the memo follows: a distance s along the body, or the load's place.

    >>> particle_position(BODIES[3])[2]          # the load at the end of link 2
    l2*cos(theta2)
    """
    if body.kind == "point":
        return body.position(body.extent)
    return body.position(kin.s)


def speed_squared(velocity):
    """v . v, tidied and gathered by the products of joint rates, as the memo prints it.

    >>> speed_squared(kin.velocity(kin.link2_particle().subs(kin.delta2, 0)))
    s**2*thetadot1**2*sin(theta2)**2 + s**2*thetadot2**2
    """
    v2 = sp.expand((velocity.T * velocity)[0])
    return sp.Add(*(sp.collect(tidy(coeff), kin.s) * kin.rate_product(*jk)
                    for jk, coeff in kin.by_rate_products(v2).items()))


def quadratic_in_s(v2):
    """(a, b, c) with v^2 = a + b s + c s^2 ("Review of basic mechanics").

    >>> quadratic_in_s((kin.l2 + kin.s) ** 2 * kin.theta_dot[0] ** 2)
    (l2**2*thetadot1**2, 2*l2*thetadot1**2, thetadot1**2)
    """
    poly = sp.Poly(sp.expand(v2), kin.s)
    if poly.degree() > 2:
        raise ValueError("v^2 is not quadratic in s")
    return tuple(sp.factor_terms(tidy(poly.coeff_monomial(kin.s ** n))) for n in range(3))


def kinetic_energy(body, v2):
    """K of one body: integrated over its length (rods), over shells (the column), or
    (1/2) M v^2 (a load).

    >>> kinetic_energy(BODIES[1], kin.s ** 2 * kin.theta_dot[1] ** 2)   # link 2 about joint 2
    l2**2*m2*thetadot2**2/6
    >>> kinetic_energy(BODIES[0], kin.s ** 2 * kin.theta_dot[0] ** 2)   # the column's shells
    R**2*m1*thetadot1**2/4
    """
    m, extent = body.mass, body.extent
    if body.kind == "point":
        return sp.expand(m * v2 / 2)
    if body.kind == "rod":
        a, b, c = quadratic_in_s(v2)
        return sp.expand(m / (2 * extent) * (a * extent + b * extent ** 2 / 2
                                              + c * extent ** 3 / 3))
    # A shell of radius s holds dm = m 2 pi s H ds / (pi R^2 H) of the column's mass.
    dm = m * 2 * kin.s / extent ** 2
    return sp.expand(sp.integrate(dm * v2 / 2, (kin.s, 0, extent)))


def center_of_mass(body):
    """r_cm: the mean of r over the body (r is linear in s along a rod).

    >>> center_of_mass(BODIES[1]).subs(kin.delta2, 0)[2]
    l2*cos(theta2)/2
    """
    if body.kind == "point":
        return particle_position(body)
    if body.kind == "rod":
        return body.position(body.extent / 2)
    return sp.Matrix([0, 0, -kin.H / 2])  # on the column's axis, at half its height


def potential_energy(body):
    """P = -m r_cm . g: with g = (0, 0, -g) this is m g z_cm ("Gravitational torque
    components in simple case").

    >>> potential_energy(BODIES[1]).subs({kin.g1: 0, kin.g2: 0, kin.g3: -9.81})
    4.905*l2*m2*cos(theta2)
    """
    return sp.expand(-body.mass * (center_of_mass(body).T * kin.gravity_vector)[0])
