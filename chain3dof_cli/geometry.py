"""Where the arm's parts are, in numbers: the positions of :mod:`chain3dof_cli.kinematics`
evaluated for an :class:`~chain3dof_cli.parameters.Arm`.

The positions are the memo's ("The second link", "The third and last link", and with offsets
"The second link in a device with offsets", "The third link in a device with offsets"),
lambdified once from the same sympy expressions the derivation differentiates, so a drawing
or an animation shows exactly the arm whose torques are computed.  Angles are in radians.
"""

from functools import lru_cache

import numpy as np
import sympy as sp

from . import kinematics as kin

_ALONG = sp.Symbol("along")
_LENGTHS = (kin.l2, kin.l3, kin.delta2, kin.delta3)
_LINKS = {"link2": kin.link2_particle, "link3": kin.link3_particle}

#: The arm's skeleton from the top of the column to the tip, in order: joint 2 (the origin),
#: the start of link 2 (joint 2 moved sideways by delta2), the end of link 2 (where load M2
#: sits), the start of link 3 (moved sideways to delta3) and the end of link 3 (load M3).
SKELETON = ("joint2", "link2_start", "link2_end", "link3_start", "link3_end")


@lru_cache(maxsize=None)
def _position_function(link):
    position = _LINKS[link](_ALONG)
    return sp.lambdify((kin.theta, _ALONG, _LENGTHS), list(position), "numpy")


def _lengths(arm):
    return (arm.l2, arm.l3, arm.delta2, arm.delta3)


def point_on(arm, q, link, along):
    """r of the particle of ``link`` ("link2" or "link3") a distance ``along`` (m) from the
    link's joint, for joint angles ``q`` (rad) shaped (3,) or (N, 3); returns (3,) or (N, 3).

    >>> from chain3dof_cli.parameters import Arm
    >>> (point_on(Arm(l2=0.5), [0.0, np.pi / 2, 0.0], "link2", 0.5).round(12) + 0.0).tolist()
    [0.5, 0.0, 0.0]
    """
    q = np.asarray(q, dtype=np.float64)
    components = _position_function(link)(tuple(q[..., k] for k in range(3)), along,
                                          _lengths(arm))
    components = np.broadcast_arrays(*(np.asarray(c, dtype=np.float64) for c in components))
    return np.stack(components, axis=-1)


def skeleton(arm, q):
    """The points of :data:`SKELETON` for joint angles ``q`` (rad): shape (5, 3) for one
    state, (N, 5, 3) for N states.  Consecutive points are joined by the links and by the
    (massless) offset members.

    >>> from chain3dof_cli.parameters import Arm
    >>> points = skeleton(Arm(l2=0.5, l3=0.4, delta2=0.1), [0.0, 0.0, np.pi / 2])
    >>> (points.round(12) + 0.0).tolist()
    [[0.0, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.1, 0.5], [0.0, 0.0, 0.5], [0.4, 0.0, 0.5]]
    """
    q = np.asarray(q, dtype=np.float64)
    link2_start = point_on(arm, q, "link2", 0.0)
    points = [np.zeros_like(link2_start), link2_start, point_on(arm, q, "link2", arm.l2),
              point_on(arm, q, "link3", 0.0), point_on(arm, q, "link3", arm.l3)]
    return np.stack(points, axis=-2)
