"""Random arms and states for the tests that compare the package with an oracle or a law
(tests/test_independent.py, tests/test_physics.py, tests/test_generated.py).

>>> import numpy as np
>>> arm = random_arm(np.random.default_rng(1), massless=("M2", "M3"))
>>> arm.M2, arm.M3, [a.shape for a in random_states(np.random.default_rng(1), 4)]
(0.0, 0.0, [(4, 3), (4, 3), (4, 3)])
"""

import math

from chain3dof_cli.parameters import Arm

N_STATES = 200


def random_arm(rng, massless=()):
    """An arm with every parameter random: offsets of either sign, loads, tilted gravity."""
    values = dict(
        m1=rng.uniform(0.5, 20), R=rng.uniform(0.02, 0.3), H=rng.uniform(0.1, 1.5),
        m2=rng.uniform(0.1, 5), l2=rng.uniform(0.1, 1.2), m3=rng.uniform(0.1, 5),
        l3=rng.uniform(0.1, 1.2), delta2=rng.uniform(-0.3, 0.3), delta3=rng.uniform(-0.3, 0.3),
        M2=rng.uniform(0, 3), M3=rng.uniform(0, 3),
    )
    values.update({name: 0.0 for name in massless})
    gravity = tuple(rng.normal(size=3) * 5)
    return Arm(**values, gravity=gravity)


def random_states(rng, n=N_STATES):
    q = rng.uniform(-2 * math.pi, 2 * math.pi, (n, 3))
    qd = rng.normal(scale=3.0, size=(n, 3))
    qdd = rng.normal(scale=10.0, size=(n, 3))
    return q, qd, qdd
