"""A second, independent method: recursive Newton-Euler inverse dynamics of the memo's arm.

Nothing here comes from the package's kinematics, energies, derivation or generated code: the
geometry is rebuilt from the memo's figures with rotation matrices, each body is a rigid body
with its own inertia tensor, and the torques follow from Newton's and Euler's laws, body by
body from the column out (velocities, accelerations) and back in (forces, moments).  Only the
parameter values are read from an ``Arm``.

Geometry (AI Memo 478, "The second link", "The third and last link" and "The second/third link
in a device with offsets"): z up along the column; joint 1 turns the column about z; joints 2
and 3 turn about the horizontal axis (-s1, c1, 0) through the top of the column, resp. through
the end of link 2.  Link 2 leaves joint 2 at the sideways offset delta2 along that axis and
points along (c1 s2, s1 s2, c2); link 3 sits at the offset delta3 and points along
(c1 s23, s1 s23, c23).  Loads M2, M3 are point masses at the far ends of links 2 and 3.

>>> import numpy as np
>>> from chain3dof_cli.parameters import Arm
>>> tau = inverse_dynamics(Arm(), [0.0, np.pi / 2, 0.0], [0, 0, 0], [0, 0, 0])
>>> [round(float(x), 3) for x in tau]   # both links straight out, held against gravity
[0.0, -15.941, -3.679]
"""

import numpy as np


def _rotation(axis, angle):
    """Rotation matrices (N, 3, 3) about a fixed unit axis by angles (N,) (Rodrigues)."""
    x, y, z = axis
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return np.eye(3) + s * k + (1 - c) * (k @ k)


def _rod_inertia(mass, length):
    """A thin uniform rod along its local z axis, about its centre: m l^2/12 across, 0 along."""
    return np.diag([mass * length ** 2 / 12, mass * length ** 2 / 12, 0.0])


def _cylinder_inertia(mass, radius, height):
    """A solid cylinder along its local z axis, about its centre."""
    across = mass * (3 * radius ** 2 + height ** 2) / 12
    return np.diag([across, across, mass * radius ** 2 / 2])


class _Body:
    """A rigid body in its own frame: point masses and rods, each (mass, centre, inertia)."""

    def __init__(self, *pieces):
        self.pieces = pieces


def _bodies(arm):
    """The three moving bodies, each in the frame of its joint (joint on the frame's origin,
    joint axis along local y, the link along local z)."""
    column = _Body((arm.m1, np.array([0.0, 0.0, -arm.H / 2]),
                    _cylinder_inertia(arm.m1, arm.R, arm.H)))
    link2 = _Body((arm.m2, np.array([0.0, arm.delta2, arm.l2 / 2]), _rod_inertia(arm.m2, arm.l2)),
                  (arm.M2, np.array([0.0, arm.delta2, arm.l2]), np.zeros((3, 3))))
    link3 = _Body((arm.m3, np.array([0.0, arm.delta3, arm.l3 / 2]), _rod_inertia(arm.m3, arm.l3)),
                  (arm.M3, np.array([0.0, arm.delta3, arm.l3]), np.zeros((3, 3))))
    return column, link2, link3


def _matvec(R, v):
    return np.einsum("nij,nj->ni", R, v)


def inverse_dynamics(arm, q, qd, qdd, gravity=None):
    """Actuator torques (N m) for states in rad, rad/s, rad/s^2, shaped (3,) or (N, 3).

    ``gravity`` overrides ``arm.gravity`` (a 3-vector, m/s^2, z up)."""
    q, qd, qdd = (np.asarray(a, dtype=float) for a in (q, qd, qdd))
    single = q.ndim == 1
    q, qd, qdd = (np.atleast_2d(a) for a in np.broadcast_arrays(q, qd, qdd))
    n = q.shape[0]
    g = np.asarray(arm.gravity if gravity is None else gravity, dtype=float)

    # Joint frames: column turned by theta1 about z; links 2 and 3 then turned about the
    # column's local y by theta2 (from the vertical) and theta2 + theta3.
    R1 = _rotation((0.0, 0.0, 1.0), q[:, 0])
    R2 = R1 @ _rotation((0.0, 1.0, 0.0), q[:, 1])
    R3 = R2 @ _rotation((0.0, 1.0, 0.0), q[:, 2])
    frames = (R1, R2, R3)
    local_axes = (np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0]), np.array([0.0, 1.0, 0.0]))
    axes = [R @ a for R, a in zip(frames, local_axes)]
    # Joint origins: joints 1 and 2 at the top of the column, joint 3 at the end of link 2
    # (the offset of link 3 is measured along joint 3's own axis, from link 2's centre line).
    origin = np.zeros((n, 3))
    joint3 = _matvec(R2, np.broadcast_to([0.0, 0.0, arm.l2], (n, 3)))
    origins = (origin, origin, joint3)

    # Outward: angular velocity and acceleration of each body, linear acceleration of each
    # joint origin (as a point of the body before it).
    omega, alpha, accel = [], [], []
    w = np.zeros((n, 3))
    dw = np.zeros((n, 3))
    a = np.zeros((n, 3))
    previous = origin
    for i in range(3):
        r = origins[i] - previous
        a = a + np.cross(dw, r) + np.cross(w, np.cross(w, r))
        spin = axes[i] * qd[:, i:i + 1]
        dw = dw + axes[i] * qdd[:, i:i + 1] + np.cross(w, spin)
        w = w + spin
        omega.append(w), alpha.append(dw), accel.append(a)
        previous = origins[i]

    # Each body's resultant: force F = sum m (a_c - g) and moment about its joint origin
    # N = sum [c x m (a_c - g) + I alpha + omega x I omega].
    force, moment = [], []
    for i, body in enumerate(_bodies(arm)):
        F = np.zeros((n, 3))
        N = np.zeros((n, 3))
        for mass, centre, inertia in body.pieces:
            c = _matvec(frames[i], np.broadcast_to(centre, (n, 3)))
            a_c = accel[i] + np.cross(alpha[i], c) + np.cross(omega[i], np.cross(omega[i], c))
            f = mass * (a_c - g)
            I = frames[i] @ inertia @ np.swapaxes(frames[i], 1, 2)
            N = N + np.cross(c, f) + _matvec(I, alpha[i]) + np.cross(omega[i], _matvec(I, omega[i]))
            F = F + f
        force.append(F), moment.append(N)

    # Inward: what joint i transmits carries every body outboard of it; the actuator
    # supplies the component of that moment along the joint axis.
    tau = np.empty((n, 3))
    f_out = np.zeros((n, 3))
    n_out = np.zeros((n, 3))
    for i in (2, 1, 0):
        lever = (origins[i + 1] - origins[i]) if i < 2 else np.zeros((n, 3))
        n_out = moment[i] + n_out + np.cross(lever, f_out)
        f_out = force[i] + f_out
        tau[:, i] = np.einsum("ni,ni->n", axes[i], n_out)
    return tau[0] if single else tau
