"""Step 4 of the memo's plan: the Euler-Lagrange equations, applied one body at a time.

"Calculation of actuator torques": the torque at joint i that supports the motion of body j is

    T_ij = d/dt (dK_j/d thetadot_i) - dK_j/d theta_i,

and the torque that holds body j up against gravity is dP_j/d theta_i.  The memo defines
G_i = dP/d theta_i but then prints -dP/d theta_i in its gravity sections; the actuator must
supply +dP/d theta_i (see the errata), and that is what is computed here.

The sum over bodies takes the memo's form T_i = G_i + sum_j I_ij thetaddot_j
+ sum_jk C_ijk thetadot_j thetadot_k.
"""

import itertools
from dataclasses import dataclass

import sympy as sp

from . import kinematics as kin
from .algebra import tidy


@dataclass(frozen=True)
class EulerLagrange:
    """The memo's partial derivatives and torques for one body; index i is the joint."""

    dK_dtheta: tuple
    dK_dthetadot: tuple
    ddt_dK_dthetadot: tuple
    motion: tuple    # T_ij without gravity, as the memo prints it
    gravity: tuple   # dP_j / d theta_i


def euler_lagrange(K, P):
    """The three Euler-Lagrange torques of one body with kinetic energy K, potential P."""
    dK_dtheta = tuple(sp.expand(sp.diff(K, q)) for q in kin.theta)
    dK_dthetadot = tuple(sp.expand(sp.diff(K, qd)) for qd in kin.theta_dot)
    ddt = tuple(sp.expand(kin.time_derivative(p)) for p in dK_dthetadot)
    motion = tuple(sp.expand(a - b) for a, b in zip(ddt, dK_dtheta))
    gravity = tuple(sp.expand(sp.diff(P, q)) for q in kin.theta)
    return EulerLagrange(dK_dtheta, dK_dthetadot, ddt, motion, gravity)


#: Products of joint rates, in the order the memo's double sum meets them.
RATE_PRODUCTS = tuple(itertools.combinations_with_replacement(range(3), 2))


@dataclass(frozen=True)
class Coefficients:
    """T_i = G_i + sum_j I_ij thetaddot_j + sum_{j<=k} V_ijk thetadot_j thetadot_k.

    ``inertia[i][j]`` is I_ij; ``velocity[i][(j, k)]`` is the whole coefficient of
    thetadot_j thetadot_k for j <= k (so the memo's symmetric C_ijk is V_ijk / 2 for j != k
    and V_ijj for j == k); ``gravity[i]`` is G_i.  Indices count from 0."""

    inertia: tuple
    velocity: tuple
    gravity: tuple

    def C(self, i, j, k):
        """The memo's C_ijk, split evenly between C_ijk and C_ikj (0-based indices)."""
        j, k = min(j, k), max(j, k)
        value = self.velocity[i][(j, k)]
        return value if j == k else value / 2

    @property
    def centrifugal(self):
        """V_ijj: the coefficients of thetadot_j squared."""
        return tuple({j: row[(j, j)] for j in range(3)} for row in self.velocity)

    @property
    def coriolis(self):
        """V_ijk, j < k: the coefficients of products of two different joint rates."""
        return tuple({jk: v for jk, v in row.items() if jk[0] != jk[1]} for row in self.velocity)


def coefficients(motion, gravity, simplify=tidy):
    """Split motion torques (linear in accelerations, quadratic in rates) into I and V."""
    inertia, velocity = [], []
    for torque in motion:
        torque = sp.expand(torque)
        inertia.append(tuple(simplify(torque.coeff(qdd)) for qdd in kin.theta_ddot))
        rates_only = torque.subs({qdd: 0 for qdd in kin.theta_ddot})
        poly = sp.Poly(rates_only, *kin.theta_dot)
        row = {}
        for j, k in RATE_PRODUCTS:
            exponents = [0, 0, 0]
            exponents[j] += 1
            exponents[k] += 1
            row[(j, k)] = simplify(poly.coeff_monomial(tuple(exponents)))
        velocity.append(row)
    return Coefficients(tuple(inertia), tuple(velocity), tuple(simplify(g) for g in gravity))
