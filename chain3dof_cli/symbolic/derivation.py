"""The whole derivation, body by body, following the memo's "Plan of action".

For each body: position of a particle, its velocity, v^2, kinetic energy by integration,
potential energy, then Euler-Lagrange; finally the torques of all bodies are added up.  Every
intermediate is kept so that the book can show each step and the tests can hold each against
the memo's printed equations.

>>> d = derive(offsets=False, loads=False)
>>> d.bodies["column"].motion[0]
R**2*m1*thetaddot1/2
"""

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import kinematics as kin
from .energy import (BODIES, Body, kinetic_energy, particle_position, potential_energy,
                     quadratic_in_s, speed_squared)
from .lagrange import AssembledForm, EulerLagrange, assemble, euler_lagrange

NO_OFFSETS = {kin.delta2: 0, kin.delta3: 0}
#: Gravity of magnitude g straight down the column, the memo's "simple case".
g = sp.Symbol("g", positive=True)
SIMPLE_GRAVITY = {kin.g1: 0, kin.g2: 0, kin.g3: -g}


@dataclass(frozen=True)
class BodyDerivation:
    """Every step of the memo's method for one body (indices of tuples are joints 1..3).

    >>> link2 = derive(offsets=False, loads=False).bodies["link2"]
    >>> link2.quadratic       # v^2 = a + b s + c s^2: all in c, the speed is proportional to s
    (0, 0, thetadot1**2*sin(theta2)**2 + thetadot2**2)
    >>> link2.kinetic_energy
    l2**2*m2*thetadot1**2*sin(theta2)**2/6 + l2**2*m2*thetadot2**2/6
    """

    body: Body
    position: sp.Matrix
    velocity: sp.Matrix
    speed_squared: sp.Expr
    quadratic: tuple          # (a, b, c) of v^2 = a + b s + c s^2, rods and shells only
    kinetic_energy: sp.Expr
    center_of_mass: sp.Matrix
    potential_energy: sp.Expr
    euler_lagrange: EulerLagrange

    @property
    def motion(self):
        """T_ij for i = 1, 2, 3: torque to support this body's motion (no gravity).

        >>> derive(offsets=False, loads=False).bodies["link2"].motion[1]
        l2**2*m2*thetaddot2/3 - l2**2*m2*thetadot1**2*sin(theta2)*cos(theta2)/3
        """
        return self.euler_lagrange.motion

    @property
    def gravity(self):
        """Torque at each joint that holds this body against gravity.

        >>> simple_gravity(derive(offsets=False, loads=False).bodies["link2"].gravity[1])
        -g*l2*m2*sin(theta2)/2
        """
        return self.euler_lagrange.gravity

    @property
    def share(self):
        """This body's whole share of each actuator's torque: motion plus gravity.

        >>> derive(offsets=False, loads=False).bodies["column"].share
        (R**2*m1*thetaddot1/2, 0, 0)
        """
        return tuple(sp.expand(a + b) for a, b in zip(self.motion, self.gravity))


@dataclass(frozen=True)
class Derivation:
    """The derived dynamics of one device: its bodies and the assembled coefficients.

    >>> list(derive(offsets=True, loads=True).bodies)
    ['column', 'link2', 'link3', 'load2', 'load3']
    """

    offsets: bool
    loads: bool
    bodies: dict

    def summed(self, part):
        """sum_j of one part of each body's torques (``"motion"``, ``"gravity"`` or
        ``"share"``): the whole arm's, at joints 1, 2, 3.

        >>> simple_gravity(derive(offsets=False, loads=False).summed("gravity")[2])
        -g*l3*m3*sin(theta2 + theta3)/2
        """
        return tuple(sum((getattr(b, part)[i] for b in self.bodies.values()), sp.S.Zero)
                     for i in range(3))

    @property
    def torques(self):
        """T_i = sum_j T_ij (motion plus gravity), expanded.

        >>> T1 = derive(offsets=False, loads=False).torques[0]
        >>> T1.coeff(kin.theta_ddot[0]).subs({kin.theta[1]: 0, kin.theta[2]: 0})   # upright
        R**2*m1/2
        """
        return tuple(sp.expand(t) for t in self.summed("share"))

    @property
    def assembled(self) -> AssembledForm:
        """G_i, I_ij and the rate-product coefficients V_ijk of the memo's assembled form
        (:class:`~chain3dof_cli.symbolic.lagrange.AssembledForm`).

        >>> derive(offsets=False, loads=False).assembled.inertia[2][2]      # I_33
        l3**2*m3/3
        """
        return _assembled(self.offsets, self.loads)


def _derive_body(body, substitutions):
    from .energy import center_of_mass

    position = particle_position(body).subs(substitutions)
    velocity = kin.velocity(position)
    v2 = speed_squared(velocity)
    quadratic = quadratic_in_s(v2) if body.kind != "point" else ()
    K = kinetic_energy(body, v2)
    r_cm = center_of_mass(body).subs(substitutions)
    P = potential_energy(body).subs(substitutions)
    return BodyDerivation(body, position, velocity, v2, quadratic, K, r_cm, P,
                          euler_lagrange(K, P))


def derive(offsets=True, loads=True) -> Derivation:
    """Derive the device with or without the memo's offsets, with or without point loads.

    >>> list(derive(offsets=False, loads=False).bodies)
    ['column', 'link2', 'link3']
    """
    # One cache entry per device, however the caller spells the arguments.
    return _derive(bool(offsets), bool(loads))


@lru_cache(maxsize=None)
def _derive(offsets, loads):
    substitutions = {} if offsets else NO_OFFSETS
    bodies = {body.name: _derive_body(body, substitutions)
              for body in BODIES if loads or body.kind != "point"}
    return Derivation(offsets, loads, bodies)


@lru_cache(maxsize=None)
def _assembled(offsets, loads):
    d = derive(offsets, loads)
    return assemble(d.summed("motion"), d.summed("gravity"))


def body_assembled(offsets, loads, name) -> AssembledForm:
    """The coefficients of one body's share alone (its T_ij in the memo's form).

    >>> body_assembled(False, False, "link2").inertia[0][0]
    l2**2*m2*sin(theta2)**2/3
    """
    b = derive(offsets, loads).bodies[name]
    return assemble(b.motion, b.gravity)


def simple_gravity(expr):
    """An expression with gravity of magnitude g pointing down the column (-z).

    >>> simple_gravity(kin.g3 * kin.m2 + kin.g1)
    -g*m2
    """
    return expr.subs(SIMPLE_GRAVITY)
