"""Where the arm's joints and link ends are, as numbers: the memo's positions evaluated.

The points are the sympy positions of :mod:`chain3dof_cli.symbolic.kinematics` ("The second link",
"The third and last link", and with offsets "The second link in a device with offsets",
"The third link in a device with offsets") at the ends of each link, ``s = 0`` and ``s = l``,
turned into numpy functions once.  Drawing (the animations, the book's figures) and checking
use these, so a picture can never show a pose the model does not have.
"""

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

#: The points of :class:`JointPositions`, in order from the column out to the tip.
POINTS = ("shoulder", "elbow", "forearm", "tip")


@dataclass(frozen=True)
class JointPositions:
    """Points of the arm in metres (memo coordinates: origin at joint 2 on the column's axis,
    z up), each shaped ``(3,)`` for one pose or ``(N, 3)`` for N poses.

    - ``shoulder``: where link 2 starts, on joint 2's axis, ``delta2`` sideways of the column's
      axis (the origin itself when there are no offsets);
    - ``elbow``: the end of link 2, on joint 3's axis (where the load M2 sits);
    - ``forearm``: where link 3 starts, on joint 3's axis, ``delta3`` sideways of the column's
      axis (``elbow`` itself when ``delta2 == delta3``);
    - ``tip``: the end of link 3 (where the load M3 sits);
    - ``radial``: unit vector, horizontal, in the plane in which links 2 and 3 swing;
    - ``sideways``: unit vector, horizontal, normal to that plane: the direction of the offsets
      and of the axes of joints 2 and 3.

    >>> from chain3dof_cli.parameters import Arm
    >>> p = joint_positions(Arm(delta2=0.1), [np.pi / 2, 0.0, 0.0])   # column turned 90 deg
    >>> p.radial.round(12).tolist(), p.sideways.round(12).tolist()
    ([0.0, 1.0, 0.0], [-1.0, 0.0, 0.0])
    """

    shoulder: np.ndarray
    elbow: np.ndarray
    forearm: np.ndarray
    tip: np.ndarray
    radial: np.ndarray
    sideways: np.ndarray


@lru_cache(maxsize=None)
def _point_functions():
    """Numpy functions, component by component, of each point and direction."""
    import sympy as sp

    from .symbolic import kinematics as k

    exprs = {
        "shoulder": k.link2_particle(0),
        "elbow": k.link2_particle(k.l2),
        "forearm": k.link3_particle(0),
        "tip": k.link3_particle(k.l3),
        "radial": k.radial,
        "sideways": k.sideways,
    }
    args = (*k.theta, k.l2, k.l3, k.delta2, k.delta3)
    return {name: [sp.lambdify(args, component, "numpy") for component in expr]
            for name, expr in exprs.items()}


def joint_positions(arm, q) -> JointPositions:
    """The points of ``arm`` at joint angles ``q`` (radians), shaped ``(3,)`` or ``(N, 3)``.

    >>> from chain3dof_cli.parameters import Arm
    >>> p = joint_positions(Arm(l2=0.5, l3=0.4), [0.0, np.pi / 2, 0.0])   # straight out along x
    >>> np.round(p.elbow, 12).tolist(), np.round(p.tip, 12).tolist()
    ([0.5, 0.0, 0.0], [0.9, 0.0, 0.0])
    >>> p = joint_positions(Arm(delta2=0.1, delta3=0.05), [[0.0, 0.0, 0.0]] * 2)
    >>> p.shoulder.shape, (p.shoulder[0] + 0.0).tolist(), (p.forearm[0] + 0.0).tolist()
    ((2, 3), [0.0, 0.1, 0.0], [0.0, 0.05, 0.5])
    """
    q = np.asarray(q, dtype=np.float64)
    if q.shape[-1:] != (3,) or q.ndim > 2:
        raise ValueError(f"joint angles must be shaped (3,) or (N, 3), not {q.shape}")
    angles = [q[..., k] for k in range(3)]
    lengths = (arm.l2, arm.l3, arm.delta2, arm.delta3)
    points = {}
    for name, components in _point_functions().items():
        values = [np.broadcast_to(np.asarray(f(*angles, *lengths), dtype=np.float64),
                                  q.shape[:-1]) for f in components]
        points[name] = np.stack(values, axis=-1)
    return JointPositions(**points)
