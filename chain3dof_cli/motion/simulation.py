"""Forward dynamics of the memo's arm, and the controllers its conclusion argues about.

The memo derives the torques an arm needs, T = M(theta) theta_ddot + (centrifugal + Coriolis)
+ G(theta).  Read the other way round it is a simulation: given the actuators' torques,

    theta_ddot = M(theta)^-1 (tau - bias(theta, theta_dot)),  bias = centrifugal + Coriolis + G,

integrated here with scipy's DOP853 (``solve_ivp``'s loop, written out to bound its work).
"Summary and conclusions" then makes the control argument this module lets one test:
"traditional control systems ... can maintain stable control only for low speeds", whereas a
controller that computes the required torques from the model needs feedback only "to account
for small errors which come about because of differences between the actual device and the
mathematical model".  The controllers (each a torque law tau(t, theta, theta_dot) tracking a
desired motion theta_d(t) of :mod:`chain3dof_cli.motion.model`) are

* ``none``: free motion, tau = 0;
* ``hold``: gravity hold, tau = G(theta) of the controller's model;
* ``pd``: feedback alone, tau = Kp e + Kd de/dt with e = theta_desired - theta;
* ``computed-torque``: the memo's inverse plant, tau = T_model(desired theta, rates and
  accelerations) + Kp e + Kd de/dt; the model may be a different arm from the one simulated
  (a load the controller does not know about).

Kp and Kd act joint by joint (diagonal gains, :data:`DEFAULT_KP`, :data:`DEFAULT_KD`).  Outside
its span of time the desired motion holds still at its first or last angles with zero rates
and accelerations (:meth:`chain3dof_cli.motion.model.Motion.at`); a run starts on the target's
first state and, by default, goes on 0.5 s after it ends.

Angles are in radians, rates in rad/s, torques in N m, times in s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import UserError
from ..kernels import generated as kernel
from ..kernels.batch import OUTPUTS, ROWS, torque_batch
from ..torques import kernel_parameters, trig
from .model import Motion
from .trajectory import ANGLE_LIMIT, Trajectory, write_trajectory

CONTROLLERS = ("none", "hold", "pd", "computed-torque")
#: Default feedback gains per joint (N m/rad and N m s/rad): roughly critically damped for
#: the presets' inertias (about 1.5, 1 and 0.13 kg m^2 at joints 1, 2 and 3).
DEFAULT_KP = (400.0, 400.0, 100.0)
DEFAULT_KD = (40.0, 40.0, 10.0)
#: Mass matrices worse conditioned than this are treated as singular: solving with them would
#: lose all but a few of a double's sixteen digits.
CONDITION_LIMIT = 1e12
#: DOP853's region of absolute stability lies inside |h lambda| < 6.8 (from its Butcher
#: tableau; tests/test_motion_bounds.py computes it), so no step of it is longer than 6.8
#: over the fastest rate of change of the motion.
STABLE_STEP = 6.8


class SimulationError(UserError):
    """A simulation that cannot go on (singular mass matrix, failed step, a result that is not
    finite, work beyond its budget): one line, for the user.

    >>> controller("pid")
    Traceback (most recent call last):
    ...
    chain3dof_cli.motion.simulation.SimulationError: unknown controller 'pid'; controllers: none, hold, pd, computed-torque
    """


@dataclass(frozen=True)
class Budget:
    """The most work one simulation may do: ``steps`` of the integrator and ``rows`` of
    output (each row, one sample, holds about :data:`ROW_BYTES` bytes in memory while the run
    is assembled, so ``rows`` bounds the memory too).

    Ten seconds at 100 samples/s is 1001 rows, more than a budget of 100 allows:

    >>> sample_count(10.0, 100.0, Budget(rows=100))   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    chain3dof_cli.motion.simulation.SimulationError: 10 s at 100 samples/s is 1001 rows (280 kB of memory), beyond the budget of 100 rows: ...
    """

    steps: int = 10_000
    rows: int = 100_000


#: Bytes of memory a sample costs while a run is assembled: the solver's 6 values, the
#: 3 x 3 state and torque columns, the desired angles and the 13-column table, in float64.
ROW_BYTES = 8 * (6 + 9 + 3 + 3 + 13 + 1)


class StateDynamics:
    """One arm's generated kernel, prepared for the many single-state calls of an integrator.

    :func:`chain3dof_cli.numerics.mass_matrix` and ``bias_torques`` answer the same questions
    but pay numpy's per-call overhead on every (3,) state; here the torques of one state go
    straight through the batch kernel (:mod:`chain3dof_cli.kernels.batch`, a batch of one) and the
    mass matrix through the pure-Python kernel's 79 operations, several times faster
    (``tests/bench_simulation.py`` measures how many), and an integrator asks one state at a
    time.  Every answer is finite or a :class:`SimulationError`.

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
    #: Where the batch kernel writes the gravity and total torques, by the rows' names.
    _GRAVITY, _TOTAL = (slice(kernel.JOINTS * ROWS.index(name), kernel.JOINTS * (ROWS.index(name) + 1))
                        for name in ("gravity", "total"))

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
        try:
            M = self.mass_matrix(q)
            eigenvalues, vectors = np.linalg.eigh(M)
            qdd = np.linalg.solve(M, np.asarray(tau, dtype=float) - self.bias(q, qd))
        except (ValueError, np.linalg.LinAlgError) as error:   # sin(inf), eigh(nan), ...
            raise self._failure(q, qd, tau, t, error) from None
        if not (eigenvalues[0] > eigenvalues[-1] / CONDITION_LIMIT and np.isfinite(qdd).all()):
            raise self._failure(q, qd, tau, t)
        return qdd

    def _failure(self, q, qd, tau, t, error=None):
        """The :class:`SimulationError` that says why :meth:`acceleration` failed (looked
        into only once it has, so that the integrator's many calls pay nothing for it)."""
        state = f" at theta = {_vector(q)} rad, theta_dot = {_vector(qd)} rad/s"
        where = _when(t) + state
        for name, value in (("theta", q), ("theta_dot", qd), ("the applied torque", tau)):
            if not np.isfinite(value).all():
                return SimulationError(f"{name} is no longer finite{_when(t)}: the motion ran "
                                       f"away (gains, rates or gravity too large for it)")
        M = self.mass_matrix(q)
        if not np.isfinite(M).all():
            return SimulationError(f"the mass matrix overflows{where}")
        eigenvalues, vectors = np.linalg.eigh(M)
        if not eigenvalues[0] > eigenvalues[-1] / CONDITION_LIMIT:
            joint = int(np.argmax(np.abs(vectors[:, 0]))) + 1
            return SimulationError(
                f"singular mass matrix{_when(t)} (condition number {_condition(eigenvalues)}): "
                f"joint {joint} has next to no inertia{state} (a column "
                f"with m1 R^2 = 0 under a vertical arm, or a massless link)")
        return SimulationError(f"theta_ddot is not finite{where}" +
                               (f": {error}" if error else ""))


def _when(t):
    return "" if t is None else f" at t = {t:.6g} s"


def _condition(eigenvalues):
    if eigenvalues[0] <= 0:
        return "infinite"
    return f"{eigenvalues[-1] / eigenvalues[0]:.3g}"


def _vector(values):
    return "(" + ", ".join(f"{float(v):.6g}" for v in values) + ")"


# --- Controllers ----------------------------------------------------------------------------

@dataclass(frozen=True)
class Controller:
    """A torque law tau(t, theta, theta_dot).  ``model`` is the arm the controller believes in
    (a :class:`StateDynamics`), ``target`` what it tracks.

    The gravity hold on the memo's first device with its load, at theta = (0, 1, 0.5) rad
    (N m; joint 1 needs none, its axis is vertical):

    >>> from chain3dof_cli.parameters import preset
    >>> hold = controller("hold", preset("offsets-loaded"))
    >>> hold(0.0, np.array([0.0, 1.0, 0.5]), np.zeros(3)).round(3).tolist()
    [0.0, -36.156, -13.455]
    """

    kind: str
    model: StateDynamics | None = None
    target: Motion | None = None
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

    Feedback alone on the reach, 1 s in, where the target is at (0.75, 0.9, 0.1) rad and
    moving at (1.125, 0.75, -1.05) rad/s: the arm is at (0.75, 0.9, 0) and still, so
    tau = Kp e + Kd de/dt (N m):

    >>> from chain3dof_cli.motion.demos import DEMOS
    >>> pd = controller("pd", target=DEMOS["reach"].motion())
    >>> pd(1.0, np.array([0.75, 0.9, 0.0]), np.zeros(3)).round(3).tolist()
    [56.25, 37.5, -3.125]
    >>> controller("pd")
    Traceback (most recent call last):
    ...
    chain3dof_cli.motion.simulation.SimulationError: the pd controller needs a target to track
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
    the target's angles at the same times when there was a target; ``steps`` counts the
    integrator's steps.

    The memo's first device with its load let fall for 0.5 s from theta = (0, 1, 0.5) rad,
    at rest, sampled at 4 Hz (rad, no torque applied):

    >>> from chain3dof_cli.parameters import preset
    >>> run = simulate(preset("offsets-loaded"), [0.0, 1.0, 0.5], [0, 0, 0], 0.5, rate=4.0)
    >>> run.t.tolist(), run.q.round(3).tolist()
    ([0.0, 0.25, 0.5], [[0.0, 1.0, 0.5], [0.011, 1.515, 0.116], [-0.104, 2.846, -0.402]])
    >>> run.table().shape, float(run.torque.max())
    ((3, 13), 0.0)
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    torque: np.ndarray
    desired: np.ndarray | None = None
    steps: int = 0   # the integrator's steps, the work the run took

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
        """A trajectory file (see :mod:`chain3dof_cli.motion.trajectory`) with the torques."""
        write_trajectory(self.trajectory(), path, self.torque)


def sample_count(duration, rate, budget=Budget()):
    """The number of output rows of a run of ``duration`` s sampled at ``rate`` Hz (both
    ends included), or a :class:`SimulationError` if it is beyond ``budget.rows``.

    >>> sample_count(3.0, 100.0)
    301
    >>> sample_count(1e9, 100.0)   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    chain3dof_cli.motion.simulation.SimulationError: 1e+09 s at 100 samples/s is 1e+11 rows ...
    """
    if not (math.isfinite(duration) and duration > 0):
        raise SimulationError(f"duration must be a positive number of seconds, not {duration}")
    if not (math.isfinite(rate) and rate > 0):
        raise SimulationError(f"sample rate must be positive, not {rate}")
    if duration * rate >= 1e18:
        size = "more than 1e18 rows"
    else:
        rows = max(round(duration * rate), 1) + 1
        if rows <= budget.rows:
            return rows
        size = f"{rows:.6g} rows ({_bytes(rows * ROW_BYTES)} of memory)"
    raise SimulationError(f"{duration:.6g} s at {rate:.6g} samples/s is {size}, beyond the "
                          f"budget of {budget.rows} rows: lower --rate or --duration, or allow "
                          f"more with --max-rows")


def _bytes(n):
    for unit in ("B", "kB", "MB", "GB", "TB"):
        if n < 1000 or unit == "TB":
            return f"{n:.3g} {unit}"
        n /= 1000


def fewest_steps(plant, control, q0, qd0, duration):
    """A lower bound on the steps DOP853 needs for a run: none is longer than
    :data:`STABLE_STEP` over the fastest rate ``omega`` (1/s) the run starts with, the largest
    of the angular rates, the square root of the accelerations (per radian), and the closed
    loop's frequency through each joint's own inertia I_jj, sqrt(Kp_j / I_jj), and damping,
    Kd_j / (2 I_jj) (one of a pair of roots of I s^2 + Kd s + Kp is at least as large).

    >>> from chain3dof_cli.parameters import Arm
    >>> d = StateDynamics(Arm())
    >>> fewest_steps(d, controller("hold", Arm()), [0, 1, 0], [6.8, 0, 0], 10.0)
    10
    """
    qdd0 = plant.acceleration(q0, qd0, control(0.0, q0, qd0), 0.0)
    inertia = np.diag(plant.mass_matrix(q0))
    with np.errstate(over="ignore", invalid="ignore"):
        rates = [np.max(np.abs(qd0)), math.sqrt(np.max(np.abs(qdd0)))]
        if getattr(control, "kind", None) in ("pd", "computed-torque"):   # feedback
            rates += [np.max(np.sqrt(control.kp / inertia)),
                      np.max(control.kd / (2 * inertia))]
        steps = duration * max(rates) / STABLE_STEP
    return math.ceil(steps) if math.isfinite(steps) else math.inf


def simulate(arm, q0, qd0, duration, control=None, rate=100.0, rtol=1e-9, atol=1e-10,
             budget=Budget(), progress=None):
    """Integrate ``arm`` under ``control`` (a :class:`Controller`; default free motion) from
    angles ``q0`` and rates ``qd0`` for ``duration`` seconds, sampled ``rate`` times a second,
    with scipy's DOP853 (eighth-order Runge-Kutta, error ``rtol``/``atol``).

    Work beyond ``budget`` (its rows before anything is computed; its steps before the first
    step when ``fewest_steps`` already exceeds them, else as the steps are taken) is a
    :class:`SimulationError`, as is any result that is not finite.  ``progress``, if given, is
    called with the fraction of the work done.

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
    if np.max(np.abs(q0)) > ANGLE_LIMIT:
        raise SimulationError(f"an initial angle is beyond {ANGLE_LIMIT:g} rad, too large for "
                              f"its sine and cosine to keep any digits")
    times = np.linspace(0.0, duration, sample_count(duration, rate, budget))
    plant = StateDynamics(arm)
    needed = fewest_steps(plant, control, q0, qd0, duration)
    if needed > budget.steps:
        raise SimulationError(
            f"this run needs at least {needed:.3g} integrator steps (its fastest rate times "
            f"{duration:.6g} s over {STABLE_STEP}), beyond the budget of {budget.steps}: "
            f"lower the gains, rates or --duration, or allow more with --max-steps")

    def rhs(t, y):
        return np.concatenate([y[3:], plant.acceleration(y[:3], y[3:], control(t, y[:3], y[3:]),
                                                          t)])

    with np.errstate(all="ignore"):   # every result is checked for being finite instead
        y, steps = _integrate(rhs, np.concatenate([q0, qd0]), times, rtol, atol, budget.steps,
                       progress and (lambda f: progress(f / 2)))
        q, qd = y[:, :3], y[:, 3:]
        torque, qdd = np.empty_like(q), np.empty_like(q)
        for n, t in enumerate(times):
            torque[n] = control(t, q[n], qd[n])
            qdd[n] = plant.acceleration(q[n], qd[n], torque[n], t)
            if progress and n % 100 == 0:
                progress(0.5 + 0.5 * n / times.size)
    desired = None
    if control.target is not None:
        desired = np.array([control.target.at(t)[0] for t in times])
    return SimulatedMotion(times, q, qd, qdd, torque, desired, steps)


def _integrate(rhs, y0, times, rtol, atol, max_steps, progress):
    """The states (len(times), 6) at ``times`` (from 0 to the run's end) of y' = rhs(t, y),
    and the number of steps taken: scipy's ``solve_ivp(method="DOP853", t_eval=times)``
    written out, so that the steps can be counted and bounded and the progress told; each
    sample is the step's dense output, as there."""
    from scipy.integrate import DOP853

    end_time = float(times[-1])
    solver = DOP853(rhs, 0.0, y0, end_time, rtol=rtol, atol=atol)
    out, done, steps = np.empty((times.size, y0.size)), 0, 0
    while solver.status == "running":
        if steps == max_steps or (steps == max_steps // 10 >= 100
                                  and steps * end_time > 10 * max_steps * solver.t):
            # At a tenth of the budget, a pace that would need ten times the budget ends
            # the run then, rather than after the whole budget is spent.
            raise SimulationError(
                f"the integrator took {steps} steps and reached only t = {solver.t:.6g} s "
                f"of {end_time:.6g} s: at that pace the run needs about "
                f"{steps * end_time / max(solver.t, 1e-300):.3g} steps, beyond the budget of "
                f"{max_steps}: allow more with --max-steps")
        message = solver.step()
        steps += 1
        if solver.status == "failed":
            raise SimulationError(f"integration failed near t = {solver.t:.6g} s at theta = "
                                  f"{_vector(solver.y[:3])} rad: {message}")
        end = int(np.searchsorted(times, solver.t, side="right"))
        if end > done:
            out[done:end] = solver.dense_output()(times[done:end]).T
            done = end
        if progress:
            progress(solver.t / times[-1])
    if not np.all(np.isfinite(out)):
        raise SimulationError("the simulated motion is not finite")
    return out, steps

def track(arm, kind, target, model_arm=None, kp=DEFAULT_KP, kd=DEFAULT_KD, settle=0.5,
          **options):
    """Simulate ``kind`` control of ``arm`` tracking ``target`` from the target's first state,
    until ``settle`` seconds after the target ends; ``model_arm`` defaults to ``arm`` (a perfect
    model).

    >>> from chain3dof_cli.parameters import Arm
    >>> from chain3dof_cli.motion.demos import DEMOS
    >>> run = track(Arm(), "computed-torque", DEMOS["reach"].motion(speed=2))
    >>> run.max_error() < 1e-6
    True
    """
    q0, qd0, _ = target.at(target.start)
    control = controller(kind, model_arm if model_arm is not None else arm, target, kp, kd)
    return simulate(arm, q0, qd0, target.end + settle, control, **options)


def mechanical_energy(arm, q, qd):
    """K + P (J) at states q, qd shaped (N, 3): K = qd^T M qd / 2 from the generated kernel,
    P = -sum m r_cm . g of every body from :mod:`chain3dof_cli.symbolic.energy` (imports sympy).

    Free fall keeps it constant: the run of :class:`SimulatedMotion`'s example, in J,

    >>> from chain3dof_cli.parameters import preset
    >>> arm = preset("offsets-loaded")
    >>> run = simulate(arm, [0.0, 1.0, 0.5], [0, 0, 0], 0.5, rate=4.0)
    >>> mechanical_energy(arm, run.q, run.qd).round(6).tolist()
    [-8.994838, -8.994838, -8.994838]
    """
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
