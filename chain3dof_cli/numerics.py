"""Step 6 over many states: the generated kernel run on numpy arrays.

The torques are evaluated in the form the memo's T_i has, sums of (arm coefficient) x (state
monomial): the generated kernel gives the few distinct monomials F_k of a state and, once per
arm, the weights W_ik, so that every output of a chunk of states is one matrix product
W F.  States go in chunks so that the monomials of a chunk stay in cache.
"""

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from . import generated_kernel as kernel
from .torques import BODIES, TERMS, kernel_parameters, trig

CHUNK = 2048
#: States per matrix product.  BLAS spreads larger products over threads, which on a busy
#: machine made them ten times slower than one thread; products this small stay on one.
BLOCK = 256
#: Rows of the weight matrix: the kernel's outputs (TERMS x joints, then BODIES x joints),
#: then the total at each joint.
OUTPUTS = len(TERMS) + len(BODIES) + 1


@dataclass(frozen=True)
class TorqueBreakdown:
    """Actuator torques (N m), each array shaped like the state given (``(3,)`` or ``(N, 3)``).

    ``total = inertial + centrifugal + coriolis + gravity``, and the shares in ``bodies``
    (``column``, ``link2``, ``link3``, ``load2``, ``load3``: the memo's T_ij with that body's
    gravity) also sum to ``total``."""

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


@lru_cache(maxsize=32)
def _weights(arm):
    """W' (MONOMIALS, OUTPUTS * 3): every output of a state is its monomials @ W'.  Cached,
    because a simulation asks for the same arm at every step."""
    W = np.zeros((OUTPUTS * 3, kernel.MONOMIALS))
    rows, columns = zip(*kernel.WEIGHTS)
    W[rows, columns] = kernel.monomial_weights(*kernel_parameters(arm))
    terms = 3 * len(TERMS)
    W[-3:] = W[:terms].reshape(len(TERMS), 3, -1).sum(axis=0)
    W = np.ascontiguousarray(W.T)
    W.setflags(write=False)
    return W


def joint_torques(arm, q, qd, qdd) -> TorqueBreakdown:
    """Actuator torques of ``arm`` at states given in rad, rad/s and rad/s^2.

    >>> from chain3dof_cli.parameters import Arm
    >>> t = joint_torques(Arm(), [0.0, np.pi / 2, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    >>> bool(np.allclose(t.total, t.inertial + t.centrifugal + t.coriolis + t.gravity))
    True
    >>> bool(np.allclose(sum(t.bodies.values()), t.total))
    True
    """
    shape, (q, qd, qdd) = _states(q, qd, qdd)
    n = q.shape[0]
    # One row per joint, so that each chunk's sines, cosines and rates are contiguous.
    q, qd, qdd = (np.ascontiguousarray(a.T) for a in (q, qd, qdd))
    W = _weights(arm)
    out = np.empty((n, OUTPUTS * 3))
    monomials = np.empty((kernel.MONOMIALS, min(n, CHUNK)))
    for start in range(0, n, CHUNK):
        stop = min(start + CHUNK, n)
        F = monomials[:, :stop - start]
        (s1, s2, s3), (c1, c2, c3) = np.sin(q[:, start:stop]), np.cos(q[:, start:stop])
        s23, c23 = s2 * c3 + c2 * s3, c2 * c3 - s2 * s3
        for k, value in enumerate(kernel.state_monomials(
                s1, c1, s2, c2, s3, c3, s23, c23, *qd[:, start:stop], *qdd[:, start:stop])):
            F[k] = value
        for block in range(start, stop, BLOCK):
            end = min(block + BLOCK, stop)
            np.matmul(F[:, block - start:end - start].T, W, out=out[block:end])
    arrays = [out[:, 3 * k:3 * k + 3].reshape(shape) for k in range(OUTPUTS)]
    return TorqueBreakdown(**dict(zip(TERMS, arrays)), total=arrays[-1],
                           bodies=dict(zip(BODIES, arrays[len(TERMS):-1])))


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
    """G(theta): the torque that holds the arm still against gravity, shaped like ``q``."""
    zero = np.zeros_like(np.asarray(q, dtype=np.float64))
    return joint_torques(arm, q, zero, zero).gravity


def bias_torques(arm, q, qd):
    """Centrifugal + Coriolis + gravity torques: what the actuators supply at zero acceleration."""
    t = joint_torques(arm, q, qd, np.zeros_like(np.asarray(q, dtype=np.float64)))
    return t.centrifugal + t.coriolis + t.gravity
