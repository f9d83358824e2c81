"""Forward dynamics of the memo's arm, and the controllers its conclusion argues about.

The memo derives the torques an arm needs, T = M(theta) theta_ddot + (centrifugal + Coriolis)
+ G(theta).  Read the other way round it is a simulation: given the actuators' torques,

    theta_ddot = M(theta)^-1 (tau - bias(theta, theta_dot)),  bias = centrifugal + Coriolis + G,

integrated here with scipy's ``solve_ivp``.  "Summary and conclusions" then makes the control
argument this module lets one test: "traditional control systems ... can maintain stable
control only for low speeds", whereas a controller that computes the required torques from the
model needs feedback only "to account for small errors which come about because of differences
between the actual device and the mathematical model".  The controllers are

* ``none``: free motion, tau = 0;
* ``hold``: gravity hold, tau = G(theta) of the controller's model;
* ``pd``: feedback alone, tau = Kp e + Kd de/dt with e = theta_desired - theta;
* ``computed-torque``: the memo's inverse plant, tau = T_model(desired theta, rates and
  accelerations) + Kp e + Kd de/dt; the model may be a different arm from the one simulated
  (a load the controller does not know about).

Angles are in radians, rates in rad/s, torques in N m, times in s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..kernels.batch import OUTPUTS, torque_batch
from ..kernels import generated as kernel
from ..torques import kernel_parameters, trig
from .trajectory import TRAJECTORY_COLUMNS, Trajectory
from ..errors import UserError
from ..files import write_table

#: Extra columns ``simulate`` writes after the state: the torque applied at each joint.
TORQUE_COLUMNS = ("tau1", "tau2", "tau3")
CONTROLLERS = ("none", "hold", "pd", "computed-torque")
#: Default feedback gains per joint (N m/rad and N m s/rad): roughly critically damped for
#: the presets' inertias (about 1.5, 1 and 0.13 kg m^2 at joints 1, 2 and 3).
DEFAULT_KP = (400.0, 400.0, 100.0)
DEFAULT_KD = (40.0, 40.0, 10.0)
#: Mass matrices worse conditioned than this are treated as singular: solving with them would
#: lose all but a few of a double's sixteen digits.
CONDITION_LIMIT = 1e12

class SimulationError(UserError):
    """A simulation that cannot go on (singular mass matrix, failed step): one line, for the
    user."""


class StateDynamics:
    """One arm's generated kernel, prepared for the many single-state calls of an integrator.

    :func:`chain3dof_cli.numerics.mass_matrix` and ``bias_torques`` answer the same questions
    but pay numpy's per-call overhead on every (3,) state; here the torques of one state go
    straight through the batch kernel (:mod:`chain3dof_cli.kernels.batch`, a batch of one) and the
    mass matrix through the pure-Python kernel's 79 operations, several times faster
    (``tests/bench_simulation.py`` measures how many), and an integrator asks one state at a
    time.

    >>> from chain3dof_cli.parameters import Arm
    >>> from chain3dof_cli import numerics
    >>> arm = Arm(delta2=0.1, M3=1.0)
    >>> q, qd = [0.3, 1.0, -0.5], [0.4, -0.2, 0.7]
    >>> d = StateDynamics(arm)
    >>> bool(np.allclose(d.mass_matrix(q), numerics.mass_matrix(arm, q)))
    True
    >>> bool(np.allclose(d.bias(q, qd), numerics.bias_torques(arm, q, qd)))
    True
    >>> bool(np.allclose(d.gravity(q), numerics.gravity_torques(arm, q)))
    True
    """

    _ZERO = np.zeros(3)
    #: Rows of the batch kernel's output: TERMS x joints, BODIES x joints, totals.
    _GRAVITY = slice(3 * kernel.TERMS.index("gravity"), 3 * kernel.TERMS.index("gravity") + 3)
    _TOTAL = slice(OUTPUTS - 3, OUTPUTS)

    def __init__(self, arm):
        self.arm = arm
        self._parameters = kernel_parameters(arm)
        self._packed = np.array(self._parameters, dtype=float)
        self._out = np.empty(OUTPUTS)

    def _outputs(self, q, qd, qdd):
        torque_batch(*(np.ascontiguousarray(v, dtype=float) for v in (q, qd, qdd)),
                     self._packed, self._out)
        return self._out

    def torques(self, q, qd, qdd):
        """Actuator torques (3,) for one state: the memo's T_i."""
        return self._outputs(q, qd, qdd)[self._TOTAL].copy()

    def bias(self, q, qd):
        """Centrifugal + Coriolis + gravity torques (3,): the torques at zero acceleration."""
        return self.torques(q, qd, self._ZERO)

    def gravity(self, q):
        """G(theta) (3,): the torques that hold the arm still."""
        return self._outputs(q, self._ZERO, self._ZERO)[self._GRAVITY].copy()

    def mass_matrix(self, q):
        """M(theta) (3, 3), the memo's I_ij."""
        q1, q2, q3 = (float(x) for x in q)
        i11, i12, i13, i22, i23, i33 = kernel.mass_matrix_entries(
            *trig(math.sin, math.cos, q1, q2, q3), *self._parameters)
        return np.array([[i11, i12, i13], [i12, i22, i23], [i13, i23, i33]], dtype=float)

    def acceleration(self, q, qd, tau, t=None):
        """theta_ddot = M^-1 (tau - bias); a :class:`SimulationError` if M is singular.

        >>> from chain3dof_cli.parameters import Arm
        >>> StateDynamics(Arm(m1=0.0)).acceleration([0, 0, 0], [0, 0, 0], [0, 0, 0], t=0.0)
        Traceback (most recent call last):
        ...
        chain3dof_cli.motion.simulation.SimulationError: singular mass matrix at t = 0 s ...
        """
        M = self.mass_matrix(q)
        eigenvalues, vectors = np.linalg.eigh(M)
        if not eigenvalues[0] > eigenvalues[-1] / CONDITION_LIMIT:
            joint = int(np.argmax(np.abs(vectors[:, 0]))) + 1
            when = "" if t is None else f" at t = {t:.6g} s"
            raise SimulationError(
                f"singular mass matrix{when} (condition number {_condition(eigenvalues)}): "
                f"joint {joint} has next to no inertia at theta = {_vector(q)} rad, "
                f"theta_dot = {_vector(qd)} rad/s (a column with m1 R^2 = 0 under a vertical "
                f"arm, or a massless link)")
        return np.linalg.solve(M, np.asarray(tau, dtype=float) - self.bias(q, qd))


def _condition(eigenvalues):
    if eigenvalues[0] <= 0:
        return "infinite"
    return f"{eigenvalues[-1] / eigenvalues[0]:.3g}"


def _vector(values):
    return "(" + ", ".join(f"{float(v):.6g}" for v in values) + ")"


# --- Targets: what the controllers track --------------------------------------------------

class Target:
    """A desired motion through given samples of angle, rate and acceleration (radians), times
    (N,) and states (N, 9).  Between samples it is the quintic that matches angle, rate and
    acceleration at both ends (scipy's ``BPoly.from_derivatives``), so the desired angles, rates
    and accelerations agree with one another and are smooth enough for a tight integrator;
    before the first sample and after the last it holds still there.

    ``at(t)`` gives the desired angles, rates and accelerations (each (3,)).  The pieces are
    kept as power-series coefficients and evaluated with numpy: an integrator asks one time at
    a time, and scipy's own evaluation costs about 30 us a call.

    >>> target = Target([0.0, 2.0], [[0, 0, 0, 1, 1, 1, 0, 0, 0], [2, 2, 2, 1, 1, 1, 0, 0, 0]])
    >>> [float(x) for x in target.at(0.5)[0]], [float(x) for x in target.at(9.0)[1]]
    ([0.5, 0.5, 0.5], [0.0, 0.0, 0.0])
    """

    def __init__(self, times, states):
        from scipy.interpolate import BPoly, PPoly

        self.times = np.asarray(times, dtype=float)
        states = np.asarray(states, dtype=float)
        self.states = states
        derivatives = np.stack([states[:, 0:3], states[:, 3:6], states[:, 6:9]], axis=1)
        curve = PPoly.from_bernstein_basis(BPoly.from_derivatives(self.times, derivatives))
        # (pieces, order, joints) coefficients of angle, rate and acceleration, highest first
        self._coefficients = [np.ascontiguousarray(np.moveaxis(c.c, 1, 0))
                              for c in (curve, curve.derivative(), curve.derivative(2))]
        self._exponents = np.arange(self._coefficients[0].shape[1] - 1, -1, -1)

    @classmethod
    def from_trajectory(cls, trajectory):
        """A target through the samples of a :class:`chain3dof_cli.motion.trajectory.Trajectory`."""
        return cls(trajectory.t, trajectory.states())

    @property
    def start(self):
        return float(self.times[0])

    @property
    def end(self):
        return float(self.times[-1])

    @property
    def duration(self):
        return self.end - self.start

    def at(self, t):
        if t <= self.start or t >= self.end:
            angles = self.states[0 if t <= self.start else -1, 0:3]
            return angles, np.zeros(3), np.zeros(3)
        piece = min(int(np.searchsorted(self.times, t, side="right")) - 1,
                    len(self.times) - 2)
        powers = (t - self.times[piece]) ** self._exponents
        return tuple(powers[len(powers) - c.shape[1]:] @ c[piece] for c in self._coefficients)


def point_to_point(start, goal, duration, begin=0.0):
    """A move from rest at angles ``start`` to rest at ``goal`` (rad) in ``duration`` s from
    time ``begin``: the one quintic with zero rate and acceleration at both ends, the
    minimum-jerk move 10u^3 - 15u^4 + 6u^5 of :func:`chain3dof_cli.motion.trajectory.smooth_move`.

    >>> move = point_to_point((0, 0, 0), (1, 2, 3), 2.0)
    >>> [round(float(x), 12) for x in move.at(1.0)[0]], [float(x) for x in move.at(5.0)[1]]
    ([0.5, 1.0, 1.5], [0.0, 0.0, 0.0])
    """
    rest = np.zeros(3)
    return Target([begin, begin + duration],
                  [np.concatenate([start, rest, rest]), np.concatenate([goal, rest, rest])])


#: Named demonstration moves: name -> (description, start, goal in rad, duration at speed 1).
DEMOS = {
    "reach": ("All three joints at once: turn the column and stretch the arm out and down.",
              (0.0, 0.4, 0.8), (1.5, 1.4, -0.6), 2.0),
    "swing": ("Turn the column with the arm held out: the centrifugal and Coriolis terms.",
              (-1.2, 1.2, 0.6), (1.2, 1.2, 0.6), 2.0),
    "lift": ("In the arm's vertical plane: from hanging down to raised up.",
             (0.0, 2.6, 0.3), (0.0, 0.5, 1.0), 2.0),
}


def demo(name, speed=1.0, begin=0.0):
    """The named demo move, ``speed`` times faster than its base duration.

    >>> demo("reach", speed=4).duration
    0.5
    """
    if name not in DEMOS:
        raise SimulationError(f"unknown demo {name!r}; demos: {', '.join(DEMOS)}")
    if not (math.isfinite(speed) and speed > 0):
        raise SimulationError(f"speed must be a positive number, not {speed}")
    _text, start, goal, duration = DEMOS[name]
    return point_to_point(start, goal, duration / speed, begin)


def read_target(path):
    """The :class:`Target` through the samples of a trajectory file (see
    :func:`chain3dof_cli.motion.trajectory.read_trajectory`)."""
    from .trajectory import TrajectoryError, read_trajectory

    try:
        return Target.from_trajectory(read_trajectory(path))
    except TrajectoryError as error:
        raise SimulationError(str(error)) from None


# --- Controllers ----------------------------------------------------------------------------

@dataclass(frozen=True)
class Controller:
    """A torque law tau(t, theta, theta_dot).  ``model`` is the arm the controller believes in
    (a :class:`StateDynamics`), ``target`` what it tracks."""

    kind: str
    model: StateDynamics | None = None
    target: Target | None = None
    kp: np.ndarray = field(default_factory=lambda: np.array(DEFAULT_KP))
    kd: np.ndarray = field(default_factory=lambda: np.array(DEFAULT_KD))

    def __call__(self, t, q, qd):
        if self.kind == "none":
            return np.zeros(3)
        if self.kind == "hold":
            return self.model.gravity(q)
        q_d, qd_d, qdd_d = self.target.at(t)
        feedback = self.kp * (q_d - q) + self.kd * (qd_d - qd)
        if self.kind == "pd":
            return feedback
        return self.model.torques(q_d, qd_d, qdd_d) + feedback


def controller(kind, model_arm=None, target=None, kp=DEFAULT_KP, kd=DEFAULT_KD):
    """A controller by name (one of :data:`CONTROLLERS`).

    ``model_arm`` is the arm the controller's model describes (needed by ``hold`` and
    ``computed-torque``); ``target`` is needed by ``pd`` and ``computed-torque``.
    """
    if kind not in CONTROLLERS:
        raise SimulationError(f"unknown controller {kind!r}; controllers: "
                              f"{', '.join(CONTROLLERS)}")
    if kind in ("pd", "computed-torque") and target is None:
        raise SimulationError(f"the {kind} controller needs a target to track")
    if kind in ("hold", "computed-torque") and model_arm is None:
        raise SimulationError(f"the {kind} controller needs a model arm")
    gains = [np.asarray(g, dtype=float).reshape(3) for g in (kp, kd)]
    if any(not np.all(np.isfinite(g)) or np.any(g < 0) for g in gains):
        raise SimulationError("feedback gains must be finite and not negative")
    model = StateDynamics(model_arm) if model_arm is not None else None
    return Controller(kind, model, target, *gains)


# --- Integration ------------------------------------------------------------------------------

@dataclass(frozen=True)
class SimulatedMotion:
    """A simulated motion sampled at times ``t`` (N,): angles ``q``, rates ``qd``,
    accelerations ``qdd`` and applied torques ``torque`` (each (N, 3)); ``desired`` holds
    the target's angles at the same times when there was a target."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    torque: np.ndarray
    desired: np.ndarray | None = None

    @property
    def error(self):
        """Tracking error desired - actual (N, 3), radians."""
        if self.desired is None:
            raise ValueError("this trajectory had no target")
        return self.desired - self.q

    def max_error(self):
        """The largest tracking error of any joint at any sample, radians."""
        return float(np.max(np.abs(self.error)))

    def trajectory(self):
        """The motion as a :class:`chain3dof_cli.motion.trajectory.Trajectory` (what the animation
        draws)."""
        return Trajectory(self.t, self.q, self.qd, self.qdd)

    def table(self):
        """(N, 13): t, the nine state columns, the three torques."""
        return np.column_stack([self.t, self.q, self.qd, self.qdd, self.torque])

    def write_csv(self, path):
        write_table(path, self.table(), (*TRAJECTORY_COLUMNS, *TORQUE_COLUMNS), "simulation file")


def simulate(arm, q0, qd0, duration, control=None, rate=100.0, rtol=1e-9, atol=1e-10,
             method="DOP853"):
    """Integrate ``arm`` under ``control`` (a :class:`Controller`; default free motion) from
    angles ``q0`` and rates ``qd0`` for ``duration`` seconds, sampled ``rate`` times a second.

    >>> from chain3dof_cli.parameters import Arm
    >>> arm = Arm()
    >>> held = simulate(arm, [0.0, 1.0, 0.5], [0, 0, 0], 1.0, controller("hold", arm))
    >>> float(np.max(np.abs(held.q - held.q[0]))) < 1e-12
    True
    """
    control = control or controller("none")
    q0, qd0 = (np.asarray(v, dtype=float).reshape(3) for v in (q0, qd0))
    if not (np.all(np.isfinite(q0)) and np.all(np.isfinite(qd0))):
        raise SimulationError("the initial state must be finite")
    if not (math.isfinite(duration) and duration > 0):
        raise SimulationError(f"duration must be a positive number of seconds, not {duration}")
    if not (math.isfinite(rate) and rate > 0):
        raise SimulationError(f"sample rate must be positive, not {rate}")
    plant = StateDynamics(arm)

    def acceleration(t, q, qd):
        return plant.acceleration(q, qd, control(t, q, qd), t)

    def rhs(t, y):
        return np.concatenate([y[3:], acceleration(t, y[:3], y[3:])])

    samples = max(int(round(duration * rate)), 1) + 1
    times = np.linspace(0.0, duration, samples)
    from scipy.integrate import solve_ivp

    solution = solve_ivp(rhs, (0.0, duration), np.concatenate([q0, qd0]), method=method,
                         t_eval=times, rtol=rtol, atol=atol)
    if solution.status != 0 or not np.all(np.isfinite(solution.y)):
        t_fail = solution.t[-1] if len(solution.t) else 0.0
        state = solution.y[:, -1] if solution.y.size else np.concatenate([q0, qd0])
        raise SimulationError(f"integration failed near t = {t_fail:.6g} s at theta = "
                              f"{_vector(state[:3])} rad: {solution.message}")
    q, qd = solution.y[:3].T, solution.y[3:].T
    torque = np.array([control(t, a, b) for t, a, b in zip(solution.t, q, qd)])
    qdd = np.array([plant.acceleration(a, b, tau, t)
                    for t, a, b, tau in zip(solution.t, q, qd, torque)])
    desired = None
    if control.target is not None:
        desired = np.array([control.target.at(t)[0] for t in solution.t])
    return SimulatedMotion(solution.t, q, qd, qdd, torque, desired)


def track(arm, kind, target, model_arm=None, kp=DEFAULT_KP, kd=DEFAULT_KD, settle=0.5,
          **options):
    """Simulate ``kind`` control of ``arm`` tracking ``target`` from the target's first state,
    until ``settle`` seconds after the target ends; ``model_arm`` defaults to ``arm`` (a perfect
    model).

    >>> from chain3dof_cli.parameters import Arm
    >>> run = track(Arm(), "computed-torque", demo("reach", speed=2))
    >>> run.max_error() < 1e-6
    True
    """
    q0, qd0, _ = target.at(target.start)
    control = controller(kind, model_arm if model_arm is not None else arm, target, kp, kd)
    return simulate(arm, q0, qd0, target.end + settle, control, **options)


def mechanical_energy(arm, q, qd):
    """K + P (J) at states q, qd shaped (N, 3): K = qd^T M qd / 2 from the generated kernel,
    P = -sum m r_cm . g of every body from :mod:`chain3dof_cli.symbolic.energy` (imports sympy)."""
    from ..numerics import mass_matrix

    q, qd = np.atleast_2d(q), np.atleast_2d(qd)
    kinetic = 0.5 * np.einsum("ni,nij,nj->n", qd, mass_matrix(arm, q), qd)
    return kinetic + _potential_function(arm)(q)


def _potential_function(arm):
    import sympy as sp

    from ..symbolic import kinematics as kin
    from ..symbolic.energy import BODIES, potential_energy

    values = {symbol: getattr(arm, name) for name, symbol in kin.parameter_symbols.items()}
    values.update(zip((kin.g1, kin.g2, kin.g3), arm.gravity))
    total = sum((potential_energy(body) for body in BODIES), sp.S.Zero).subs(values)
    function = sp.lambdify(kin.theta, total, "numpy")
    return lambda q: np.broadcast_to(function(q[:, 0], q[:, 1], q[:, 2]), q.shape[:1])
