"""Why the integrator's right-hand side uses StateDynamics: the cost of one state's mass
matrix and bias torques through chain3dof_cli.numerics (built for arrays of states) against
StateDynamics (the compiled kernel as a batch of one).  Prints times and their ratio; run
with ``.venv/bin/python bench/simulation.py`` (``make bench`` runs it too)."""

import timeit

import numpy as np

from chain3dof_cli import numerics
from chain3dof_cli.motion.simulation import StateDynamics, demo
from chain3dof_cli.parameters import preset


def main():
    arm = preset("offsets-loaded")
    q, qd = np.array([0.3, 1.0, -0.5]), np.array([0.4, -0.2, 0.7])
    fast = StateDynamics(arm)
    move = demo("reach")
    cases = {
        "numerics (numpy, one state)": lambda: (numerics.mass_matrix(arm, q),
                                                numerics.bias_torques(arm, q, qd)),
        "StateDynamics (one state)": lambda: (fast.mass_matrix(q), fast.bias(q, qd)),
        "one right-hand side, computed torque": lambda: fast.acceleration(
            q, qd, fast.torques(*move.at(0.7)), 0.7),
    }
    times = {}
    for name, call in cases.items():
        number, total = timeit.Timer(call).autorange()
        times[name] = min(timeit.repeat(call, number=number, repeat=5)) / number
        print(f"{name:40s} {times[name] * 1e6:8.1f} us")
    slow, quick = list(times.values())[:2]
    print(f"numerics / StateDynamics: {slow / quick:.1f}x")


if __name__ == "__main__":
    main()
