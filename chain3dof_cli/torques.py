"""Step 6: the torque each actuator must supply at one state, split the memo's way.

Pure Python on the generated kernel (no sympy, no numpy), so a terminal query answers at about
the speed of Python starting up.  :mod:`chain3dof_cli.numerics` runs the same kernel over arrays.
"""

import math
from dataclasses import dataclass

from .kernels import generated as kernel
from .parameters import symbol_values

TERMS = kernel.TERMS
BODIES = kernel.BODIES
JOINTS = kernel.JOINTS
#: A state as the batch files and trajectories hold it: angles, rates, accelerations.
STATE_COLUMNS = ("q1", "q2", "q3", "qd1", "qd2", "qd3", "qdd1", "qdd2", "qdd3")
#: Radians in a degree: states are typed in degrees and computed in radians.
RADIANS_PER_DEGREE = math.pi / 180


def in_radians(values, rad=False):
    """Angles (or rates, or accelerations) given in degrees, in radians; unchanged if ``rad``.
    A list or tuple comes back as a tuple; a number or a numpy array is scaled as it is.

    >>> in_radians((180.0, 90.0, 0.0))
    (3.141592653589793, 1.5707963267948966, 0.0)
    >>> in_radians((1.0, 2.0), rad=True)
    (1.0, 2.0)
    """
    if isinstance(values, (list, tuple)):
        return tuple(values) if rad else tuple(v * RADIANS_PER_DEGREE for v in values)
    return values if rad else values * RADIANS_PER_DEGREE


def kernel_parameters(arm):
    """The arm's values in the order the generated kernel takes them (``kernel.PARAMETERS``).

    >>> from chain3dof_cli.parameters import Arm
    >>> kernel_parameters(Arm())
    (10.0, 0.1, 2.0, 0.5, 1.5, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -9.81)
    """
    values = symbol_values(arm)
    return tuple(values[name] for name in kernel.PARAMETERS)


def trig(sin, cos, q1, q2, q3):
    """The sines and cosines the kernel takes: s1 c1 s2 c2 s3 c3 s23 c23.

    >>> [round(x, 3) for x in trig(math.sin, math.cos, 0.0, math.pi / 2, 0.0)]
    [0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0]
    """
    return (sin(q1), cos(q1), sin(q2), cos(q2), sin(q3), cos(q3),
            sin(q2 + q3), cos(q2 + q3))


def rows(values, names):
    """A kernel's output split by row name: ``names[k]`` holds ``values[JOINTS*k:JOINTS*(k+1)]``,
    its three joints (the first axis, for a list or an array of many states).

    >>> rows(list(range(6)), ("inertial", "gravity"))
    {'inertial': [0, 1, 2], 'gravity': [3, 4, 5]}
    """
    return {name: values[JOINTS * k:JOINTS * (k + 1)] for k, name in enumerate(names)}


@dataclass(frozen=True)
class StateTorques:
    """Torques at joints 1, 2, 3 (N m) for one state: each term, the total, each body's share.

    >>> from chain3dof_cli.parameters import Arm
    >>> t = state_torques(Arm(), (0.0, math.pi / 2, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    >>> t.bodies["link2"], t.terms["gravity"]     # link 2's share: its weight at joint 2
    ((0.0, -4.905, 0.0), (0.0, -15.94125, -3.67875))
    """

    terms: dict    # term name -> (joint 1, joint 2, joint 3)
    bodies: dict   # body name -> (joint 1, joint 2, joint 3)

    @property
    def total(self):
        """The sum of the terms at each joint (N m).

        >>> from chain3dof_cli.parameters import Arm
        >>> state_torques(Arm(), (0.0, math.pi / 2, 0.0), (0, 0, 0), (0, 0, 0)).total
        (0.0, -15.94125, -3.67875)
        """
        return tuple(sum(values[i] for values in self.terms.values()) for i in range(JOINTS))


def state_torques(arm, q, qd, qdd):
    """Actuator torques (N m) at one state; angles in rad, rates rad/s, accelerations rad/s^2.

    >>> from chain3dof_cli.parameters import Arm
    >>> held = state_torques(Arm(), (0.0, math.pi / 2, 0.0), (0, 0, 0), (0, 0, 0))
    >>> [round(x, 3) for x in held.total]   # links 2 and 3 straight out, held against gravity
    [0.0, -15.941, -3.679]
    """
    out = [float(v) for v in kernel.torque_terms(*trig(math.sin, math.cos, *q), *qd, *qdd,
                                                 *kernel_parameters(arm))]
    split = {name: tuple(values) for name, values in rows(out, kernel.ROWS).items()}
    return StateTorques({name: split[name] for name in TERMS},
                        {name: split[name] for name in BODIES})
