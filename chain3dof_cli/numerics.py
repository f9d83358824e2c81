"""Step 6 over many states: the generated kernel looped over arrays of states.

The batch kernel (:mod:`chain3dof_cli.kernels.batch`) is ``chain3dof_cli.kernels._compiled``,
built at install time from ``kernels/generated.c`` (the same straight-line arithmetic as the
pure-Python single-state kernel), so a batch runs at the speed of compiled code with one pass
over the states and no temporaries.  Where no C compiler was there to build it, the same
generated arithmetic runs with numpy, with the same numbers; :data:`KERNEL` says which.
"""

from dataclasses import dataclass

import numpy as np

from .kernels import generated as kernel
from .kernels.batch import KERNEL, OUTPUTS, ROWS, torque_batch
from .torques import BODIES, TERMS, kernel_parameters, rows, trig


@dataclass(frozen=True)
class TorqueBreakdown:
    """Actuator torques (N m), each array shaped like the state given (``(3,)`` or ``(N, 3)``).

    ``total = inertial + centrifugal + coriolis + gravity``, and the shares in ``bodies``
    (``column``, ``link2``, ``link3``, ``load2``, ``load3``: the memo's T_ij with that body's
    gravity) also sum to ``total``.

    >>> from chain3dof_cli.parameters import Arm
    >>> t = joint_torques(Arm(), [0.0, np.pi / 2, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    >>> t.total.round(5).tolist(), t.bodies["link3"].round(5).tolist()
    ([0.0, -15.94125, -3.67875], [0.0, -11.03625, -3.67875])
    """

    inertial: np.ndarray
    centrifugal: np.ndarray
    coriolis: np.ndarray
    gravity: np.ndarray
    total: np.ndarray
    bodies: dict


def _states(*arrays):
    arrays = [np.asarray(a, dtype=np.float64) for a in arrays]
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    if not shape or shape[-1] != 3 or len(shape) > 2:
        raise ValueError(f"states must be shaped (3,) or (N, 3), not {shape}")
    return shape, [np.broadcast_to(a, shape).reshape(-1, 3) for a in arrays]


def _columns(block):
    return [block[:, k] for k in range(block.shape[1])]


def joint_torques(arm, q, qd, qdd) -> TorqueBreakdown:
    """Actuator torques of ``arm`` at states given in rad, rad/s and rad/s^2.

    >>> from chain3dof_cli.parameters import Arm
    >>> t = joint_torques(Arm(), [0.0, np.pi / 2, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    >>> bool(np.allclose(t.total, t.inertial + t.centrifugal + t.coriolis + t.gravity))
    True
    >>> bool(np.allclose(sum(t.bodies.values()), t.total))
    True
    """
    shape, states = _states(q, qd, qdd)
    # One row per state, as given: the batch kernel gathers each block of states by joint.
    q, qd, qdd = (np.ascontiguousarray(a) for a in states)
    out = np.empty((OUTPUTS, q.shape[0]))
    torque_batch(q, qd, qdd, np.array(kernel_parameters(arm)), out, True)
    arrays = {name: block.T.reshape(shape) for name, block in rows(out, ROWS).items()}
    return TorqueBreakdown(**{name: arrays[name] for name in (*TERMS, "total")},
                           bodies={name: arrays[name] for name in BODIES})


def mass_matrix(arm, q):
    """M(theta), the memo's I_ij: shape (3, 3) for one state or (N, 3, 3) for N states.

    >>> from chain3dof_cli.parameters import Arm
    >>> M = mass_matrix(Arm(), [0.3, 1.0, -0.5])
    >>> bool(np.allclose(M, M.T)) and bool(np.all(np.linalg.eigvalsh(M) > 0))
    True
    """
    shape, (q,) = _states(q)
    entries = kernel.mass_matrix_entries(*trig(np.sin, np.cos, *_columns(q)),
                                         *kernel_parameters(arm))
    entries = [np.broadcast_to(np.asarray(e, dtype=np.float64), q.shape[:1]) for e in entries]
    i11, i12, i13, i22, i23, i33 = entries
    M = np.stack([np.stack([i11, i12, i13], -1), np.stack([i12, i22, i23], -1),
                  np.stack([i13, i23, i33], -1)], -2)
    return M.reshape(shape[:-1] + (3, 3))


def gravity_torques(arm, q):
    """G(theta): the torque that holds the arm still against gravity, shaped like ``q``.

    >>> from chain3dof_cli.parameters import Arm
    >>> held = gravity_torques(Arm(), [[0.0, np.pi / 2, 0.0], [0.0, 0.0, 0.0]])
    >>> (held + 0.0).round(5).tolist()          # straight out, then upright (+ 0.0: no -0.0)
    [[0.0, -15.94125, -3.67875], [0.0, 0.0, 0.0]]
    """
    zero = np.zeros_like(np.asarray(q, dtype=np.float64))
    return joint_torques(arm, q, zero, zero).gravity


def bias_torques(arm, q, qd):
    """Centrifugal + Coriolis + gravity torques: what the actuators supply at zero acceleration.

    >>> from chain3dof_cli.parameters import Arm
    >>> bias_torques(Arm(), [0.0, np.pi / 4, 0.0], [2.0, 0.0, 0.0]).round(4).tolist()
    [0.0, -13.3555, -3.2263]
    """
    t = joint_torques(arm, q, qd, np.zeros_like(np.asarray(q, dtype=np.float64)))
    return t.centrifugal + t.coriolis + t.gravity
