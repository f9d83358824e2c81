"""The motions the book's numeric chapters drive the arm through."""

import numpy as np


def minimum_jerk(start, end, duration, samples=400):
    """A move from joint angles ``start`` to ``end`` (rad) in ``duration`` seconds along
    q = start + (end - start)(10 u^3 - 15 u^4 + 6 u^5), u = t / duration: it starts and ends
    at rest with zero acceleration.  Returns t (N,), q, qd, qdd (N, 3) in s, rad, rad/s,
    rad/s^2."""
    start, end = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
    t = np.linspace(0.0, duration, samples)
    u = t[:, None] / duration
    span = end - start
    q = start + span * (10 * u**3 - 15 * u**4 + 6 * u**5)
    qd = span * (30 * u**2 - 60 * u**3 + 30 * u**4) / duration
    qdd = span * (60 * u - 180 * u**2 + 120 * u**3) / duration**2
    return t, q, qd, qdd
