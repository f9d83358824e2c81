"""Plots of the chapter "From model to control": simulated motions, drawn.

Nothing here simulates: each function draws results that :mod:`chain3dof_cli.motion.simulation` and
:mod:`chain3dof_cli.motion.pymunk_check` computed.
"""

import matplotlib.pyplot as plt
import numpy as np

from .style import COLOURS  # also sets the figures' shared matplotlib style

JOINT_COLOURS = (COLOURS["column"], COLOURS["link2"], COLOURS["link3"])
KIND_STYLES = {"pd": ("PD feedback alone", COLOURS["link3"], "o"),
               "computed-torque": ("computed torque, exact model", COLOURS["link2"], "s"),
               "wrong-model": ("computed torque, load not modelled", COLOURS["offset"], "^")}


def _plot_axes(width, height, columns=1):
    fig, axes = plt.subplots(1, columns, figsize=(width, height), squeeze=False)
    return fig, axes[0]


def _finish(fig, ax, xlabel, ylabel, legend=True):
    """Labels, a light grid (major and minor on log axes), the legend, a tight layout."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", lw=0.3)
    if legend:
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def tracking_errors(runs, title_of):
    """The largest joint error against time, one panel per controller and one curve per speed.

    ``runs`` maps (kind, speed) to a :class:`~chain3dof_cli.motion.simulation.SimulatedMotion`;
    ``title_of`` maps kind to a panel title."""
    kinds = list(dict.fromkeys(kind for kind, _ in runs))
    speeds = sorted({speed for _, speed in runs})
    fig, axes = _plot_axes(4.0 * len(kinds), 3.2, len(kinds))
    shades = np.linspace(0.35, 1.0, len(speeds))
    for ax, kind in zip(axes, kinds):
        colour = KIND_STYLES[kind][1]
        for shade, speed in zip(shades, speeds):
            run = runs[kind, speed]
            error = np.max(np.abs(run.error), axis=1)
            ax.semilogy(run.t, np.maximum(error, 1e-14), color=colour, alpha=shade,
                        label=f"speed {speed:g}")
        ax.set_title(title_of[kind], fontsize=10)
        ax.set_xlabel("time (s)")
        ax.grid(True, which="major", lw=0.3)
    axes[0].set_ylabel("largest joint error (rad)")
    axes[-1].legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return fig


def error_against_speed(speeds, errors):
    """Largest tracking error of each controller against the speed of the move (log-log).

    ``errors`` maps a key of :data:`KIND_STYLES` to one error per speed (rad)."""
    fig, (ax,) = _plot_axes(5.0, 3.4)
    for kind, values in errors.items():
        label, colour, marker = KIND_STYLES[kind]
        ax.loglog(speeds, values, marker=marker, color=colour, label=label)
    ax.set_xticks(speeds, [f"{speed:g}" for speed in speeds])
    ax.minorticks_off()
    return _finish(fig, ax, "speed of the move (1 = the move takes 2 s)",
                   "largest joint error (rad)")


def pendulum_overlay(comparison):
    """theta2 and theta3 of the double pendulum: our forward dynamics (lines) and pymunk's
    (dots)."""
    fig, (ax,) = _plot_axes(5.5, 3.4)
    for k, name in enumerate((r"$\theta_2$", r"$\theta_3$")):
        colour = JOINT_COLOURS[k + 1]
        ax.plot(comparison.t, comparison.ours[:, k], color=colour,
                label=f"{name}, chain3dof (solve_ivp)")
        ax.plot(comparison.t[::3], comparison.pymunk[::3, k], ls="none", marker=".",
                color="black", ms=3.5, label=f"{name}, pymunk, dt = {comparison.dt:.2g} s"
                if k == 0 else None)
    return _finish(fig, ax, "time (s)", "joint angle (rad)")


def convergence(errors, wrong=None, wrong_label=None):
    """pymunk's largest angle error against its time step, with a line of slope 1; ``wrong``
    (same form as ``errors``) is the difference from a deliberately wrong model."""
    steps = np.array([dt for dt, _ in errors])
    values = np.array([error for _, error in errors])
    fig, (ax,) = _plot_axes(4.8, 3.4)
    ax.loglog(steps, values, marker="o", color=COLOURS["link2"], label="pymunk against chain3dof")
    if wrong is not None:
        ax.loglog([dt for dt, _ in wrong], [e for _, e in wrong], marker="^",
                  color=COLOURS["link3"], label=wrong_label)
    ax.loglog(steps, values[-1] * steps / steps[-1], ls="--", color=COLOURS["axis"],
              label="proportional to dt")
    return _finish(fig, ax, "pymunk time step dt (s)", "largest angle difference (rad)")


def energy(run, total):
    """Mechanical energy of a free motion, less its starting value, against time."""
    fig, (ax,) = _plot_axes(4.8, 3.0)
    ax.plot(run.t, total - total[0], color=COLOURS["link2"])
    ax.ticklabel_format(axis="y", style="sci", scilimits=(0, 0))
    return _finish(fig, ax, "time (s)", "E(t) - E(0) (J)", legend=False)
