"""Plots of the torque breakdown over a motion (the whole-arm chapter): the four terms of each
actuator's torque, how they scale with the speed of the move, and each body's share.

The torques come from :func:`chain3dof_cli.numerics.joint_torques`, the kernel the CLI runs.
"""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.ticker import NullFormatter

from chain3dof_cli.labels import (BODY_COLOURS, BODY_LABELS, TERM_COLOURS, TERM_LABELS,
                                  TOTAL_COLOUR, TOTAL_LABEL)
from chain3dof_cli.numerics import joint_torques

from . import style  # noqa: F401  (the figures' shared matplotlib style)


def breakdown(arm, t, q, qd, qdd, title=None):
    """The terms of each joint's torque against time: one panel per joint."""
    torques = joint_torques(arm, q, qd, qdd)
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.4), sharex=True)
    for joint, ax in enumerate(axes):
        for term, colour in TERM_COLOURS.items():
            ax.plot(t, getattr(torques, term)[:, joint], color=colour, label=TERM_LABELS[term])
        ax.plot(t, torques.total[:, joint], color=TOTAL_COLOUR, lw=2, ls="--",
                label=TOTAL_LABEL)
        ax.set_title(f"joint {joint + 1}")
        ax.set_xlabel("t (s)")
        ax.axhline(0, color="black", lw=0.5)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("torque (N m)")
    axes[-1].legend(loc="best", fontsize=8)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return fig


def peaks_against_duration(arm, durations, move):
    """The largest |term| over a move at each joint, for moves of each duration;
    ``move(duration)`` returns (t, q, qd, qdd)."""
    peaks = {term: [] for term in TERM_COLOURS}
    for duration in durations:
        torques = joint_torques(arm, *move(duration)[1:])
        for term in TERM_COLOURS:
            peaks[term].append(np.abs(getattr(torques, term)).max(axis=0))
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.4), sharex=True)
    for joint, ax in enumerate(axes):
        for term, colour in TERM_COLOURS.items():
            values = np.array(peaks[term])[:, joint]
            if values.max() > 0:
                ax.loglog(durations, values, "o-", color=colour, label=TERM_LABELS[term], ms=3)
        ax.set_title(f"joint {joint + 1}")
        ax.set_xticks(durations[::3], [f"{d:.2g}" for d in durations[::3]])
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("duration of the move (s)")
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("largest |torque| (N m)")
    # a term that is zero at a joint has no line there, so the legend lists every term
    handles = [Line2D([], [], color=colour, marker="o", ms=3, label=TERM_LABELS[term])
               for term, colour in TERM_COLOURS.items()]
    axes[-1].legend(handles=handles, loc="best", fontsize=8)
    fig.tight_layout()
    return fig


def shares(arm, q, qd, qdd):
    """Each body's share of each joint's torque over a move, as its root-mean-square."""
    torques = joint_torques(arm, q, qd, qdd)
    names = [name for name in BODY_COLOURS if np.abs(torques.bodies[name]).max() > 0]
    rms = {name: np.sqrt((torques.bodies[name] ** 2).mean(axis=0)) for name in names}
    fig, ax = plt.subplots(figsize=(7, 3.4))
    width = 0.8 / len(names)
    for k, name in enumerate(names):
        ax.bar(np.arange(3) + (k - (len(names) - 1) / 2) * width, rms[name], width,
               color=BODY_COLOURS[name], label=BODY_LABELS[name], edgecolor=TOTAL_COLOUR,
               linewidth=0.5)
    ax.set_xticks(range(3), [f"joint {j + 1}" for j in range(3)])
    ax.set_ylabel("RMS share of the torque (N m)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    return fig
