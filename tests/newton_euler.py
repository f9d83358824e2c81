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


def _states(q, qd, qdd):
    q, qd, qdd = (np.asarray(a, dtype=float) for a in (q, qd, qdd))
    single = q.ndim == 1
    return single, [np.atleast_2d(a) for a in np.broadcast_arrays(q, qd, qdd)]


def _motion(arm, q, qd, qdd):
    """Outward pass: for each body its frame, joint axis and joint origin (world), its angular
    velocity and acceleration, and the velocity and acceleration of its joint origin (a point
    of the body before it)."""
    n = q.shape[0]
    # Joint frames: column turned by theta1 about z; links 2 and 3 then turned about the
    # column's local y by theta2 (from the vertical) and theta2 + theta3.
    R1 = _rotation((0.0, 0.0, 1.0), q[:, 0])
    R2 = R1 @ _rotation((0.0, 1.0, 0.0), q[:, 1])
    R3 = R2 @ _rotation((0.0, 1.0, 0.0), q[:, 2])
    frames = (R1, R2, R3)
    local_axes = (np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0]), np.array([0.0, 1.0, 0.0]))
    axes = [R @ a for R, a in zip(frames, local_axes)]
    # Joints 1 and 2 at the top of the column, joint 3 at the end of link 2 (the offset of
    # link 3 is measured along joint 3's own axis, from link 2's centre line).
    top = np.zeros((n, 3))
    origins = (top, top, _matvec(R2, np.broadcast_to([0.0, 0.0, arm.l2], (n, 3))))

    bodies = []
    w, dw, v, a = (np.zeros((n, 3)) for _ in range(4))
    previous = top
    for i in range(3):
        r = origins[i] - previous
        v = v + np.cross(w, r)
        a = a + np.cross(dw, r) + np.cross(w, np.cross(w, r))
        spin = axes[i] * qd[:, i:i + 1]
        dw = dw + axes[i] * qdd[:, i:i + 1] + np.cross(w, spin)
        w = w + spin
        bodies.append(dict(frame=frames[i], axis=axes[i], origin=origins[i],
                           omega=w, alpha=dw, velocity=v, accel=a))
        previous = origins[i]
    return bodies


def _pieces(arm, motion):
    """Every mass element of every body: (body index, mass, centre relative to the body's
    joint origin in world axes, inertia tensor about the centre in world axes)."""
    for i, (body, state) in enumerate(zip(_bodies(arm), motion)):
        R = state["frame"]
        for mass, centre, inertia in body.pieces:
            c = _matvec(R, np.broadcast_to(centre, (R.shape[0], 3)))
            yield i, mass, c, R @ inertia @ np.swapaxes(R, 1, 2)


def inverse_dynamics(arm, q, qd, qdd, gravity=None):
    """Actuator torques (N m) for states in rad, rad/s, rad/s^2, shaped (3,) or (N, 3).

    ``gravity`` overrides ``arm.gravity`` (a 3-vector, m/s^2, z up)."""
    single, (q, qd, qdd) = _states(q, qd, qdd)
    n = q.shape[0]
    g = np.asarray(arm.gravity if gravity is None else gravity, dtype=float)
    motion = _motion(arm, q, qd, qdd)

    # Each body's resultant: force F = sum m (a_c - g) and moment about its joint origin
    # N = sum [c x m (a_c - g) + I alpha + omega x I omega].
    force = [np.zeros((n, 3)) for _ in range(3)]
    moment = [np.zeros((n, 3)) for _ in range(3)]
    for i, mass, c, I in _pieces(arm, motion):
        w, dw = motion[i]["omega"], motion[i]["alpha"]
        a_c = motion[i]["accel"] + np.cross(dw, c) + np.cross(w, np.cross(w, c))
        f = mass * (a_c - g)
        moment[i] = moment[i] + np.cross(c, f) + _matvec(I, dw) + np.cross(w, _matvec(I, w))
        force[i] = force[i] + f

    # Inward: what joint i transmits carries every body outboard of it; the actuator
    # supplies the component of that moment along the joint axis.
    tau = np.empty((n, 3))
    f_out = np.zeros((n, 3))
    n_out = np.zeros((n, 3))
    for i in (2, 1, 0):
        lever = (motion[i + 1]["origin"] - motion[i]["origin"]) if i < 2 else np.zeros((n, 3))
        n_out = moment[i] + n_out + np.cross(lever, f_out)
        f_out = force[i] + f_out
        tau[:, i] = np.einsum("ni,ni->n", motion[i]["axis"], n_out)
    return tau[0] if single else tau


def kinetic_energy(arm, q, qd):
    """K = sum over mass elements of m v_c^2 / 2 + omega . I omega / 2 (J)."""
    single, (q, qd, _) = _states(q, qd, 0.0)
    motion = _motion(arm, q, qd, np.zeros_like(q))
    K = np.zeros(q.shape[0])
    for i, mass, c, I in _pieces(arm, motion):
        w = motion[i]["omega"]
        v_c = motion[i]["velocity"] + np.cross(w, c)
        K += 0.5 * mass * np.einsum("ni,ni->n", v_c, v_c)
        K += 0.5 * np.einsum("ni,ni->n", w, _matvec(I, w))
    return K[0] if single else K


def potential_energy(arm, q):
    """P = -sum m g . r_c (J), zero at the top of the column."""
    single, (q, _, _) = _states(q, 0.0, 0.0)
    zero = np.zeros_like(q)
    motion = _motion(arm, q, zero, zero)
    g = np.asarray(arm.gravity, dtype=float)
    P = np.zeros(q.shape[0])
    for i, mass, c, _I in _pieces(arm, motion):
        P -= mass * ((motion[i]["origin"] + c) @ g)
    return P[0] if single else P
