"""What the torque terms and the bodies are called on screen, and the colour of each.

One vocabulary for every front end: the terminal report, the torque chart under an animation,
the 3-D scene, the book's figures and the explorer.  The keys are the kernel's own names
(:data:`chain3dof_cli.torques.TERMS`, :data:`chain3dof_cli.torques.BODIES`); the labels are
the memo's words ("Calculation of actuator torques": inertial, centrifugal, Coriolis, gravity).

The palette is Okabe and Ito's colour-blind-safe set ("Color Universal Design", 2002), with
every colour of middle lightness so that it reads on a light page and on a dark one.  Terms and
bodies never share a colour: a reader who has learnt that green is gravity does not meet a
green link.  The total is a neutral grey, drawn thicker.

This module imports neither numpy nor sympy.

>>> TERM_LABELS["coriolis"], BODY_LABELS["load3"]
('Coriolis', 'load 3')
>>> set(TERM_COLOURS.values()) & set(BODY_COLOURS.values())
set()
"""

#: The four terms of an actuator's torque, and the total, as shown.
TERM_LABELS = {"inertial": "inertial", "centrifugal": "centrifugal", "coriolis": "Coriolis",
               "gravity": "gravity"}
TOTAL_LABEL = "total"

#: The five bodies whose shares the torques are split into, as shown.
BODY_LABELS = {"column": "column", "link2": "link 2", "link3": "link 3", "load2": "load 2",
               "load3": "load 3"}

#: Okabe-Ito blue, orange, reddish purple and bluish green for the terms.
TERM_COLOURS = {"inertial": "#0072B2", "centrifugal": "#E69F00", "coriolis": "#CC79A7",
                "gravity": "#009E73"}
TOTAL_COLOUR = "#7F7F7F"

#: Okabe-Ito vermillion, sky blue and yellow for link 2, link 3 and the load on link 2; a
#: stone grey for the column and a slate for the load carried, both away from the total's grey.
BODY_COLOURS = {"column": "#A39274", "link2": "#D55E00", "link3": "#56B4E9",
                "load2": "#F0E442", "load3": "#5B6C8F"}


def series_labels():
    """Every term and the total -> its label, in the order charts list them.

    >>> list(series_labels().values())
    ['inertial', 'centrifugal', 'Coriolis', 'gravity', 'total']
    """
    return {**TERM_LABELS, "total": TOTAL_LABEL}


def series_colours():
    """Every term and the total -> its colour, as ``#RRGGBB``.

    >>> series_colours()["total"]
    '#7F7F7F'
    """
    return {**TERM_COLOURS, "total": TOTAL_COLOUR}


def as_integer(colour):
    """A ``#RRGGBB`` colour as the integer 0xRRGGBB that three.js (meshcat) takes.

    >>> hex(as_integer(BODY_COLOURS["link2"]))
    '0xd55e00'
    """
    return int(colour.lstrip("#"), 16)
