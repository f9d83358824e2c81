"""Step 4 of the memo's plan: the Euler-Lagrange equations, applied one body at a time.

"Calculation of actuator torques": the torque at joint i that supports the motion of body j is

    T_ij = d/dt (dK_j/d thetadot_i) - dK_j/d theta_i,

and the torque that holds body j up against gravity is dP_j/d theta_i.  The memo defines
G_i = dP/d theta_i but then prints -dP/d theta_i in its gravity sections; the actuator must
supply +dP/d theta_i (see the errata), and that is what is computed here.

The sum over bodies takes the memo's form T_i = G_i + sum_j I_ij thetaddot_j
+ sum_jk C_ijk thetadot_j thetadot_k.
"""

from dataclasses import dataclass

import sympy as sp

from . import kinematics as kin
from .algebra import tidy


@dataclass(frozen=True)
class EulerLagrange:
    """The memo's partial derivatives and torques for one body; index i is the joint.

    >>> el = euler_lagrange(kin.m2 * kin.theta_dot[1] ** 2 / 2, sp.S.Zero)
    >>> el.dK_dthetadot[1], el.motion
    (m2*thetadot2, (0, m2*thetaddot2, 0))
    """

    dK_dtheta: tuple
    dK_dthetadot: tuple
    ddt_dK_dthetadot: tuple
    motion: tuple    # T_ij without gravity, as the memo prints it
    gravity: tuple   # dP_j / d theta_i


def euler_lagrange(K, P):
    """The three Euler-Lagrange torques of one body with kinetic energy K, potential P.

    A point mass m at distance l on joint 2, without gravity ("Review of basic mechanics"):

    >>> K = kin.M2 * kin.l2 ** 2 * kin.theta_dot[1] ** 2 / 2
    >>> euler_lagrange(K, kin.M2 * 9.81 * kin.l2 * sp.cos(kin.theta[1])).motion[1]
    M2*l2**2*thetaddot2
    >>> euler_lagrange(K, kin.M2 * 9.81 * kin.l2 * sp.cos(kin.theta[1])).gravity[1]
    -9.81*M2*l2*sin(theta2)
    """
    dK_dtheta = tuple(sp.expand(sp.diff(K, q)) for q in kin.theta)
    dK_dthetadot = tuple(sp.expand(sp.diff(K, qd)) for qd in kin.theta_dot)
    ddt = tuple(sp.expand(kin.time_derivative(p)) for p in dK_dthetadot)
    motion = tuple(sp.expand(a - b) for a, b in zip(ddt, dK_dtheta))
    gravity = tuple(sp.expand(sp.diff(P, q)) for q in kin.theta)
    return EulerLagrange(dK_dtheta, dK_dthetadot, ddt, motion, gravity)


@dataclass(frozen=True)
class AssembledForm:
    """The memo's assembled form of the torques (its G_i, I_ij and C_ijk, "all three kinds of
    coefficients"): T_i = G_i + sum_j I_ij thetaddot_j + sum_{j<=k} V_ijk thetadot_j thetadot_k.

    ``inertia[i][j]`` is I_ij; ``rate_products[i][(j, k)]`` is V_ijk, the whole coefficient of
    thetadot_j thetadot_k for j <= k (so the memo's symmetric C_ijk is V_ijk / 2 for j != k
    and V_ijj for j == k); ``gravity[i]`` is G_i.  Indices count from 0.

    >>> from chain3dof_cli.symbolic.derivation import derive
    >>> c = derive(offsets=False, loads=False).assembled
    >>> c.inertia[1][2]          # I_23: link 3 alone
    l2*l3*m3*cos(theta3)/2 + l3**2*m3/3
    >>> c.rate_products[2][(0, 1)]    # V_312: no thetadot1 thetadot2 at joint 3
    0
    """

    inertia: tuple
    rate_products: tuple
    gravity: tuple

    def C(self, i, j, k):
        """The memo's C_ijk, split evenly between C_ijk and C_ikj (0-based indices).

        >>> from chain3dof_cli.symbolic.derivation import derive
        >>> c = derive(offsets=False, loads=False).assembled
        >>> c.rate_products[1][(1, 2)], c.C(1, 1, 2), c.C(1, 2, 1)       # V_223 = C_223 + C_232
        (-l2*l3*m3*sin(theta3), -l2*l3*m3*sin(theta3)/2, -l2*l3*m3*sin(theta3)/2)
        """
        j, k = min(j, k), max(j, k)
        value = self.rate_products[i][(j, k)]
        return value if j == k else value / 2

    @property
    def centrifugal(self):
        """V_ijj: the coefficients of thetadot_j squared.

        >>> from chain3dof_cli.symbolic.derivation import derive
        >>> derive(offsets=False, loads=False).assembled.centrifugal[1][2]      # V_233
        -l2*l3*m3*sin(theta3)/2
        """
        return tuple({j: row[(j, j)] for j in range(3)} for row in self.rate_products)

    @property
    def coriolis(self):
        """V_ijk, j < k: the coefficients of products of two different joint rates.

        >>> from chain3dof_cli.symbolic.derivation import derive
        >>> derive(offsets=False, loads=False).assembled.coriolis[1]         # at joint 2
        {(0, 1): 0, (0, 2): 0, (1, 2): -l2*l3*m3*sin(theta3)}
        """
        return tuple({jk: v for jk, v in row.items() if jk[0] != jk[1]}
                     for row in self.rate_products)

    def terms(self, i):
        """The torque at joint ``i`` (0-based) rebuilt as its (inertial, centrifugal, Coriolis,
        gravity) terms: I_ij thetaddot_j, V_ijj thetadot_j^2, V_ijk thetadot_j thetadot_k
        (j < k), G_i.

        >>> from chain3dof_cli.symbolic.derivation import derive, simple_gravity
        >>> terms = derive(offsets=False, loads=False).assembled.terms(2)     # joint 3
        >>> terms[2], simple_gravity(terms[3])
        (0, -g*l3*m3*sin(theta2 + theta3)/2)
        """
        inertial = sum((a * qdd for a, qdd in zip(self.inertia[i], kin.theta_ddot)), sp.S.Zero)
        rates = {jk: v * kin.rate_product(*jk) for jk, v in self.rate_products[i].items()}
        centrifugal = sum((v for (j, k), v in rates.items() if j == k), sp.S.Zero)
        coriolis = sum((v for (j, k), v in rates.items() if j != k), sp.S.Zero)
        return inertial, centrifugal, coriolis, self.gravity[i]


def assemble(motion, gravity, simplify=tidy):
    """Split motion torques (linear in accelerations, quadratic in rates) into I and V, each
    coefficient passed through ``simplify``.

    >>> qd, qdd = kin.theta_dot, kin.theta_ddot
    >>> c = assemble([3 * qdd[0] + 2 * qd[0] * qd[1], 0, 5 * qd[2] ** 2], [0, 1, 0])
    >>> c.inertia[0], c.rate_products[0][(0, 1)], c.rate_products[2][(2, 2)], c.gravity
    ((3, 0, 0), 2, 5, (0, 1, 0))
    """
    inertia, rate_products = [], []
    for torque in motion:
        torque = sp.expand(torque)
        inertia.append(tuple(simplify(torque.coeff(qdd)) for qdd in kin.theta_ddot))
        rates_only = torque.subs({qdd: 0 for qdd in kin.theta_ddot})
        rate_products.append({jk: simplify(v)
                              for jk, v in kin.by_rate_products(rates_only).items()})
    return AssembledForm(tuple(inertia), tuple(rate_products), tuple(simplify(g) for g in gravity))
