"""Plots of the torque breakdown over a motion (the whole-arm chapter): the four terms of each
actuator's torque, how they scale with the speed of the move, and each body's share.

The torques come from :func:`chain3dof_cli.numerics.joint_torques`, the kernel the CLI runs.
"""

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.ticker import FuncFormatter, NullFormatter

from chain3dof_cli.labels import (BODY_COLOURS, BODY_LABELS, TERM_COLOURS, TERM_LABELS,
                                  TOTAL_COLOUR, TOTAL_LABEL)
from chain3dof_cli.numerics import joint_torques

from . import style  # also the figures' shared matplotlib style


#: The stacked figures' size (in): their SVG is 72 units per inch, drawn at 96 px per inch, so
#: a 4.5 in figure is 324 units and 432 px wide, and a phone's 342 px column shows it at 1.06
#: px a unit.
SIZE = (4.5, 7.2)
#: Type and tick sizes (pt = SVG units) chosen for that phone column: 10 pt is 10.6 px of
#: text there, and a 5 pt tick 5.3 px.
TYPE = {"ticks": 10, "labels": 11, "legend": 10}
TICK = {"length": 5.0, "width": 1.0}


def _stacked(xlabel, ylabel):
    """Three panels, one per joint, stacked so each is the figure's full width, each named in
    its top-left corner; one y label for the three."""
    fig, axes = plt.subplots(3, 1, figsize=SIZE, sharex=True, layout="constrained")
    for joint, ax in enumerate(axes):
        ax.set_title(f"joint {joint + 1}", loc="left", fontsize=TYPE["labels"], pad=3)
        ax.tick_params(labelsize=TYPE["ticks"], **TICK)
        ax.tick_params(which="minor", length=TICK["length"] * 0.8)
    axes[-1].set_xlabel(xlabel, fontsize=TYPE["labels"])
    fig.supylabel(ylabel, fontsize=TYPE["labels"])
    return fig, axes


def _legend_above(fig, handles, title=None):
    """The legend above the three panels (:func:`~figures.style.legend_above`), in rows of
    three, so that it fits the figure's width."""
    style.legend_above(fig, handles, fontsize=TYPE["legend"])
    if title:
        fig.suptitle(title)


def breakdown(arm, t, q, qd, qdd, title=None):
    r"""The terms of each joint's torque against time: one panel per joint.

    ``offsets-loaded`` reaching from (0, 0.5, 1.0) to (1.5, 1.0, 0.5) rad in 1 s: a panel per
    joint, a curve per term and the total; joint 2's gravity curve is the kernel's:

    >>> from chain3dof_cli.motion.model import rest_to_rest
    >>> from chain3dof_cli.parameters import preset
    >>> arm = preset("offsets-loaded")
    >>> move = rest_to_rest([0, 0.5, 1.0], [1.5, 1.0, 0.5], 1.0, samples=21)
    >>> fig = breakdown(arm, move.t, move.q, move.qd, move.qdd, title="A reach")
    >>> joint2 = fig.axes[1]
    >>> len(fig.axes), [line.get_label() for line in joint2.lines[:5]]
    (3, ['inertial', 'centrifugal', 'Coriolis', 'gravity', 'total'])
    >>> gravity = joint_torques(arm, move.q, move.qd, move.qdd).gravity[:, 1]
    >>> bool(np.array_equal(joint2.lines[3].get_ydata(), gravity)), round(float(gravity[0]), 4)
    (True, -26.3887)
    >>> plt.close(fig)
    """
    torques = joint_torques(arm, q, qd, qdd)
    fig, axes = _stacked("t (s)", "torque (N m)")
    for joint, ax in enumerate(axes):
        for term, colour in TERM_COLOURS.items():
            ax.plot(t, getattr(torques, term)[:, joint], color=colour, label=TERM_LABELS[term])
        ax.plot(t, torques.total[:, joint], color=TOTAL_COLOUR, lw=2, ls="--",
                label=TOTAL_LABEL)
        ax.axhline(0, color="black", lw=0.5)
        ax.grid(alpha=0.3)
    _legend_above(fig, axes[0].get_legend_handles_labels()[0], title)
    return fig


def peaks_against_duration(arm, durations, move):
    r"""The largest |term| over a move at each joint, for moves of each duration;
    ``move(duration)`` returns (t, q, qd, qdd).

    The same reach in 0.5, 1 and 2 s: at joint 1 each dynamic term's peak falls by four each
    time the move takes twice as long (1/T^2):

    >>> from chain3dof_cli.motion.model import rest_to_rest
    >>> from chain3dof_cli.parameters import preset
    >>> def reach(duration):
    ...     move = rest_to_rest([0, 0.5, 1.0], [1.5, 1.0, 0.5], duration, samples=21)
    ...     return move.t, move.q, move.qd, move.qdd
    >>> fig = peaks_against_duration(preset("offsets-loaded"), [0.5, 1.0, 2.0], reach)
    >>> {line.get_label(): line.get_ydata().round(2).tolist() for line in fig.axes[0].lines}
    {'inertial': [93.23, 23.31, 5.83], 'centrifugal': [1.12, 0.28, 0.07], 'Coriolis': [23.59, 5.9, 1.47]}
    >>> plt.close(fig)
    """
    peaks = {term: [] for term in TERM_COLOURS}
    for duration in durations:
        torques = joint_torques(arm, *move(duration)[1:])
        for term in TERM_COLOURS:
            peaks[term].append(np.abs(getattr(torques, term)).max(axis=0))
    fig, axes = _stacked("duration of the move (s)", "largest |torque| (N m)")
    for joint, ax in enumerate(axes):
        for term, colour in TERM_COLOURS.items():
            values = np.array(peaks[term])[:, joint]
            if values.max() > 0:
                ax.loglog(durations, values, "o-", color=colour, label=TERM_LABELS[term], ms=3)
        ax.set_xticks(durations[::3], [f"{d:.2g}" for d in durations[::3]])
        ax.xaxis.set_minor_formatter(NullFormatter())
        # 0.1, 1, 10 rather than 10 to a power: the exponent would be 7 pt, too small on a phone
        ax.yaxis.set_major_formatter(FuncFormatter(lambda value, _: f"{value:g}"))
        ax.grid(alpha=0.3, which="both")
    # a term that is zero at a joint has no line there, so the legend lists every term
    _legend_above(fig, [Line2D([], [], color=colour, marker="o", ms=3, label=TERM_LABELS[term])
                        for term, colour in TERM_COLOURS.items()])
    return fig


def shares(arm, q, qd, qdd):
    r"""Each body's share of each joint's torque over a move, as its root-mean-square.

    Over the 1 s reach of :func:`breakdown`: the bars, body by body, joints 1 to 3 (N m); the
    column has no share at joints 2 and 3, and the tip load has the largest everywhere:

    >>> from chain3dof_cli.motion.model import rest_to_rest
    >>> from chain3dof_cli.parameters import preset
    >>> move = rest_to_rest([0, 0.5, 1.0], [1.5, 1.0, 0.5], 1.0, samples=21)
    >>> ax = shares(preset("offsets-loaded"), move.q, move.qd, move.qdd).axes[0]
    >>> heights = [round(float(bar.get_height()), 3) for bar in ax.patches]
    >>> for body, bars in zip(ax.get_legend_handles_labels()[1], zip(*[iter(heights)] * 3)):
    ...     print(f"{body:7}", *bars)
    column  0.303 0.0 0.0
    link 2  0.614 3.658 0.0
    link 3  3.455 9.858 3.733
    load 2  0.801 3.823 0.0
    load 3  8.682 18.704 9.992
    >>> plt.close("all")
"""
    torques = joint_torques(arm, q, qd, qdd)
    names = [name for name in BODY_COLOURS if np.abs(torques.bodies[name]).max() > 0]
    rms = {name: np.sqrt((torques.bodies[name] ** 2).mean(axis=0)) for name in names}
    fig, ax = plt.subplots(figsize=(SIZE[0], 3.6), layout="constrained")
    width = 0.8 / len(names)
    for k, name in enumerate(names):
        ax.bar(np.arange(3) + (k - (len(names) - 1) / 2) * width, rms[name], width,
               color=BODY_COLOURS[name], label=BODY_LABELS[name], edgecolor=TOTAL_COLOUR,
               linewidth=0.5)
    ax.set_xticks(range(3), [f"joint {j + 1}" for j in range(3)])
    ax.tick_params(labelsize=TYPE["ticks"], **TICK)
    ax.set_ylabel("RMS share of the torque (N m)", fontsize=TYPE["labels"])
    ax.grid(alpha=0.3, axis="y")
    _legend_above(fig, ax.get_legend_handles_labels()[0])
    return fig
