"""The memo's figures 1-13 by number: what each shows and how it is drawn from an arm."""

from functools import partial

from chain3dof_cli.parameters import preset

from . import column, coordinates, device, views

#: number -> (caption, draw function of an Arm, preset it is drawn for)
FIGURES = {
    1: ("The device without offsets", device.draw, "no-offsets"),
    2: ("The coordinate system and the joint angles", coordinates.draw, "no-offsets"),
    3: ("The coordinate system, top view", coordinates.draw_top, "no-offsets"),
    4: ("A cylindrical shell of the column", column.draw, "no-offsets"),
    5: ("Link 2, side view", partial(views.side, link="link2"), "no-offsets"),
    6: ("Link 2, top view", partial(views.top, link="link2"), "no-offsets"),
    7: ("Link 3, side view", partial(views.side, link="link3"), "no-offsets"),
    8: ("Link 3, top view", partial(views.top, link="link3"), "no-offsets"),
    9: ("The device with offsets", device.draw, "offsets-loaded"),
    10: ("Link 2 with its offset, top view", partial(views.top, link="link2"), "offsets"),
    11: ("Link 2 with its offset, side view", partial(views.side, link="link2"), "offsets"),
    12: ("Link 3 with its offset, top view", partial(views.top, link="link3"), "offsets"),
    13: ("Link 3 with its offset, side view", partial(views.side, link="link3"), "offsets"),
}


def draw(number, arm=None):
    """Figure ``number`` drawn for ``arm`` (default: the preset the memo's figure shows)."""
    caption, function, preset_name = FIGURES[number]
    return function(arm if arm is not None else preset(preset_name))
