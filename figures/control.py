"""Plots of the chapter "From model to control": simulated motions, drawn.

Nothing here simulates: each function draws results that :mod:`chain3dof_cli.motion.simulation` and
:mod:`chain3dof_cli.motion.pymunk_check` computed.
"""

import matplotlib.pyplot as plt
import numpy as np

from matplotlib.lines import Line2D

from .style import COLOURS, PHONE_WIDTH, legend_above  # also the figures' shared style

JOINT_COLOURS = (COLOURS["column"], COLOURS["link2"], COLOURS["link3"])
KIND_STYLES = {"pd": ("PD feedback alone", COLOURS["link3"], "o"),
               "computed-torque": ("computed torque, exact model", COLOURS["link2"], "s"),
               "wrong-model": ("computed torque, load not modelled", COLOURS["offset"], "^")}


def _plot_axes(height, rows=1):
    """A figure as wide as a phone's column (so that its type is not shrunk there) and its
    ``rows`` axes, one above the other."""
    fig, axes = plt.subplots(rows, 1, figsize=(PHONE_WIDTH, height), squeeze=False,
                             sharex=True, layout="constrained")
    return fig, axes[:, 0]


def _finish(fig, ax, xlabel, ylabel, legend=True):
    """Labels, a light grid (major and minor on log axes), the legend above the axes, one
    entry a row."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", lw=0.3)
    if legend:
        legend_above(fig, ax.get_legend_handles_labels()[0], columns=1)
    return fig


def tracking_errors(runs, title_of):
    r"""The largest joint error against time, one panel per controller (one above the other,
    to fit a phone's column) and one curve per speed.

    ``runs`` maps (kind, speed) to a :class:`~chain3dof_cli.motion.simulation.SimulatedMotion`;
    ``title_of`` maps kind to a panel title.

    PD feedback alone on the memo's first device, tracking the ``reach`` demo 4 and 8 times
    faster: the faster move is tracked worse (rad):

    >>> from chain3dof_cli.motion.demos import demo
    >>> from chain3dof_cli.motion.simulation import DEFAULT_KD, DEFAULT_KP, controller, simulate
    >>> from chain3dof_cli.parameters import preset
    >>> arm, runs = preset("no-offsets"), {}
    >>> for speed in (4, 8):
    ...     target = demo("reach").motion(speed=speed)
    ...     q0, qd0, _ = target.at(target.start)
    ...     law = controller("pd", arm, target, DEFAULT_KP, DEFAULT_KD)
    ...     runs["pd", speed] = simulate(arm, q0, qd0, target.end, law, rate=40)
    >>> fig = tracking_errors(runs, {"pd": "PD feedback alone"})
    >>> ax = fig.axes[0]
    >>> ax.get_title(loc="left"), [line.get_label() for line in ax.lines]
    ('PD feedback alone', ['speed 4', 'speed 8'])
    >>> [text.get_text() for text in fig.legends[0].get_texts()]     # above the panels
    ['speed 4', 'speed 8']
    >>> [bool(line.get_ydata().max() == np.abs(runs["pd", s].error).max())   # per sample
    ...  for line, s in zip(ax.lines, (4, 8))]
    [True, True]
    >>> bool(runs["pd", 8].max_error() > runs["pd", 4].max_error())
    True
    >>> plt.close("all")
    """
    kinds = list(dict.fromkeys(kind for kind, _ in runs))
    speeds = sorted({speed for _, speed in runs})
    fig, axes = _plot_axes(0.8 + 2.4 * len(kinds), len(kinds))
    shades = np.linspace(0.35, 1.0, len(speeds))
    for ax, kind in zip(axes, kinds):
        colour = KIND_STYLES[kind][1]
        for shade, speed in zip(shades, speeds):
            run = runs[kind, speed]
            error = np.max(np.abs(run.error), axis=1)
            ax.semilogy(run.t, np.maximum(error, 1e-14), color=colour, alpha=shade,
                        label=f"speed {speed:g}")
        ax.set_title(title_of[kind], loc="left", fontsize=plt.rcParams["font.size"])
        ax.grid(True, which="major", lw=0.3)
    # one legend for the panels, above them: the speeds in shades of grey, as in each panel's
    # colour (the faster, the darker)
    legend_above(fig, [Line2D([], [], color="black", alpha=shade, label=f"speed {speed:g}")
                       for shade, speed in zip(shades, speeds)], columns=2)
    axes[-1].set_xlabel("time (s)")
    fig.supylabel("largest joint error (rad)", fontsize=plt.rcParams["axes.labelsize"])
    return fig


def error_against_speed(speeds, errors):
    r"""Largest tracking error of each controller against the speed of the move (log-log).

    ``errors`` maps a key of :data:`KIND_STYLES` to one error per speed (rad).

    >>> fig = error_against_speed([1, 2, 4], {"pd": [0.01, 0.04, 0.16],
    ...                                      "computed-torque": [1e-9, 2e-9, 4e-9]})
    >>> ax = fig.axes[0]
    >>> [line.get_label() for line in ax.lines], [t.get_text() for t in ax.get_xticklabels()]
    (['PD feedback alone', 'computed torque, exact model'], ['1', '2', '4'])
    >>> ax.get_xscale(), ax.get_yscale(), ax.lines[0].get_ydata().tolist()
    ('log', 'log', [0.01, 0.04, 0.16])
    >>> plt.close(fig)
    """
    fig, (ax,) = _plot_axes(3.6)
    for kind, values in errors.items():
        label, colour, marker = KIND_STYLES[kind]
        ax.loglog(speeds, values, marker=marker, color=colour, label=label)
    ax.set_xticks(speeds, [f"{speed:g}" for speed in speeds])
    ax.minorticks_off()
    return _finish(fig, ax, "speed of the move (1: in 2 s)",
                   "largest joint error (rad)")


def pendulum_overlay(comparison):
    r"""theta2 and theta3 of the double pendulum: our forward dynamics (lines) and pymunk's
    (dots).

    The comparison of :func:`chain3dof_cli.motion.pymunk_check.compare` (the loaded first
    device released at theta2 = 2, theta3 = 0.5 rad): lines for ours, every third sample of
    pymunk's as dots:

    >>> from chain3dof_cli.motion.pymunk_check import compare
    >>> from chain3dof_cli.parameters import Arm
    >>> run = compare(Arm(M3=1.0), (2.0, 0.5), duration=0.5, dt=1e-3)
    >>> ax = pendulum_overlay(run).axes[0]
    >>> [line.get_label() for line in ax.lines[:3]]
    ['$\\theta_2$, chain3dof (solve_ivp)', '$\\theta_2$, pymunk, dt = 0.001 s', '$\\theta_3$, chain3dof (solve_ivp)']
    >>> bool(np.array_equal(ax.lines[1].get_ydata(), run.pymunk[::3, 0]))
    True
    >>> plt.close("all")
    """
    fig, (ax,) = _plot_axes(4.0)
    for k, name in enumerate((r"$\theta_2$", r"$\theta_3$")):
        colour = JOINT_COLOURS[k + 1]
        ax.plot(comparison.t, comparison.ours[:, k], color=colour,
                label=f"{name}, chain3dof (solve_ivp)")
        ax.plot(comparison.t[::3], comparison.pymunk[::3, k], ls="none", marker=".",
                color="black", ms=3.5, label=f"{name}, pymunk, dt = {comparison.dt:.2g} s"
                if k == 0 else None)
    return _finish(fig, ax, "time (s)", "joint angle (rad)")


def convergence(errors, wrong=None, wrong_label=None):
    r"""pymunk's largest angle error against its time step, with a line of slope 1; ``wrong``
    (same form as ``errors``) is the difference from a deliberately wrong model.

    The errors of :func:`chain3dof_cli.motion.pymunk_check.error_against_step` (the loaded
    first device, 0.5 s), and against a model without the load; the guide line has slope 1
    through the finest step:

    >>> fig = convergence([(2e-3, 0.013), (1e-3, 0.0066), (5e-4, 0.0033)],
    ...                   [(2e-3, 0.17), (1e-3, 0.17), (5e-4, 0.17)], "without the load")
    >>> ax = fig.axes[0]
    >>> [line.get_label() for line in ax.lines]
    ['pymunk against chain3dof', 'without the load', 'proportional to dt']
    >>> ax.lines[-1].get_ydata().round(4).tolist()
    [0.0132, 0.0066, 0.0033]
    >>> plt.close(fig)
    """
    steps = np.array([dt for dt, _ in errors])
    values = np.array([error for _, error in errors])
    fig, (ax,) = _plot_axes(3.8)
    ax.loglog(steps, values, marker="o", color=COLOURS["link2"], label="pymunk against chain3dof")
    if wrong is not None:
        ax.loglog([dt for dt, _ in wrong], [e for _, e in wrong], marker="^",
                  color=COLOURS["link3"], label=wrong_label)
    ax.loglog(steps, values[-1] * steps / steps[-1], ls="--", color=COLOURS["axis"],
              label="proportional to dt")
    return _finish(fig, ax, "pymunk time step dt (s)", "largest angle difference (rad)")


def energy(run, total):
    r"""Mechanical energy of a free motion, less its starting value, against time.

    The memo's first device falling freely from (0, 1.0, 0.5) rad for 0.5 s: its energy
    (-17.64 J at the start) is kept to a nanojoule:

    >>> from chain3dof_cli.motion.simulation import controller, mechanical_energy, simulate
    >>> from chain3dof_cli.parameters import preset
    >>> arm = preset("no-offsets")
    >>> free = simulate(arm, [0, 1.0, 0.5], [0, 0, 0], 0.5, controller("none", arm, None,
    ...                 (0, 0, 0), (0, 0, 0)), rate=20)
    >>> total = mechanical_energy(arm, free.q, free.qd)
    >>> ax = energy(free, total).axes[0]
    >>> round(float(total[0]), 2), bool(np.abs(ax.lines[0].get_ydata()).max() < 1e-8)
    (-17.64, True)
    >>> ax.get_ylabel()
    'E(t) - E(0) (J)'
    >>> plt.close("all")
    """
    fig, (ax,) = _plot_axes(2.6)
    ax.plot(run.t, total - total[0], color=COLOURS["link2"])
    ax.ticklabel_format(axis="y", style="sci", scilimits=(0, 0))
    return _finish(fig, ax, "time (s)", "E(t) - E(0) (J)", legend=False)
