"""Step 6: the torque each actuator must supply at one state, split the memo's way.

Pure Python on the generated kernel (no sympy, no numpy), so a terminal query answers at about
the speed of Python starting up.  :mod:`chain3dof_cli.numerics` runs the same kernel over arrays.
"""

import math
from dataclasses import dataclass

from .kernels import generated as kernel

TERMS = kernel.TERMS
BODIES = kernel.BODIES
#: A state as the batch files and trajectories hold it: angles, rates, accelerations.
STATE_COLUMNS = ("q1", "q2", "q3", "qd1", "qd2", "qd3", "qdd1", "qdd2", "qdd3")


def kernel_parameters(arm):
    """The arm's values in the order the generated kernel takes them."""
    values = {name: getattr(arm, name) for name in kernel.PARAMETERS if hasattr(arm, name)}
    values["g1"], values["g2"], values["g3"] = arm.gravity
    return tuple(values[name] for name in kernel.PARAMETERS)


def trig(sin, cos, q1, q2, q3):
    """The sines and cosines the kernel takes: s1 c1 s2 c2 s3 c3 s23 c23."""
    return (sin(q1), cos(q1), sin(q2), cos(q2), sin(q3), cos(q3),
            sin(q2 + q3), cos(q2 + q3))


@dataclass(frozen=True)
class StateTorques:
    """Torques at joints 1, 2, 3 (N m) for one state: each term, the total, each body's share."""

    terms: dict    # term name -> (joint 1, joint 2, joint 3)
    bodies: dict   # body name -> (joint 1, joint 2, joint 3)

    @property
    def total(self):
        return tuple(sum(values[i] for values in self.terms.values()) for i in range(3))


def state_torques(arm, q, qd, qdd):
    """Actuator torques (N m) at one state; angles in rad, rates rad/s, accelerations rad/s^2.

    >>> from chain3dof_cli.parameters import Arm
    >>> held = state_torques(Arm(), (0.0, math.pi / 2, 0.0), (0, 0, 0), (0, 0, 0))
    >>> [round(x, 3) for x in held.total]   # links 2 and 3 straight out, held against gravity
    [0.0, -15.941, -3.679]
    """
    out = [float(v) for v in kernel.torque_terms(*trig(math.sin, math.cos, *q), *qd, *qdd,
                                                 *kernel_parameters(arm))]
    terms = {name: tuple(out[3 * k:3 * k + 3]) for k, name in enumerate(TERMS)}
    base = 3 * len(TERMS)
    bodies = {name: tuple(out[base + 3 * k:base + 3 * k + 3]) for k, name in enumerate(BODIES)}
    return StateTorques(terms, bodies)
