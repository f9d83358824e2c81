"""Why the integrator's right-hand side is built as it is.  First, the cost of one state's mass
matrix and bias torques through chain3dof_cli.numerics (built for arrays of states) against
StateDynamics (the compiled kernel as a batch of one).  Second, the cost of one instant of the
desired motion: Motion.at on the quintic profiles (the float fast path) against the same move
as the piecewise quintic through its samples (round 1's Target, now Motion.through).  Prints
times and their ratios; run with ``.venv/bin/python bench/simulation.py`` (``make bench`` runs it too)."""

import timeit

import numpy as np

from chain3dof_cli import numerics
from chain3dof_cli.motion.demos import DEMOS
from chain3dof_cli.motion.model import Motion
from chain3dof_cli.motion.simulation import StateDynamics
from chain3dof_cli.parameters import preset


def per_call(call):
    number, _ = timeit.Timer(call).autorange()
    return min(timeit.repeat(call, number=number, repeat=5)) / number


def main():
    arm = preset("offsets-loaded")
    q, qd = np.array([0.3, 1.0, -0.5]), np.array([0.4, -0.2, 0.7])
    fast = StateDynamics(arm)
    move = DEMOS["reach"].motion()
    through = Motion.through(move.sample(rate=1.0))   # two samples: the move's own quintic
    cases = {
        "numerics (numpy, one state)": lambda: (numerics.mass_matrix(arm, q),
                                                numerics.bias_torques(arm, q, qd)),
        "StateDynamics (one state)": lambda: (fast.mass_matrix(q), fast.bias(q, qd)),
        "Motion.at, quintic profiles": lambda: move.at(0.7),
        "Motion.at, through samples": lambda: through.at(0.7),
        "one right-hand side, computed torque": lambda: fast.acceleration(
            q, qd, fast.torques(*move.at(0.7)), 0.7),
    }
    times = {name: per_call(call) for name, call in cases.items()}
    for name, seconds in times.items():
        print(f"{name:40s} {seconds * 1e6:8.1f} us")
    print(f"numerics / StateDynamics: "
          f"{times['numerics (numpy, one state)'] / times['StateDynamics (one state)']:.1f}x")
    ratio = times["Motion.at, quintic profiles"] / times["Motion.at, through samples"]
    print(f"profiles / through samples: {ratio:.2f}x")


if __name__ == "__main__":
    main()
