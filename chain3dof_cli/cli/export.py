"""``chain3dof export``: the arm as URDF or MJCF, for Pinocchio, Drake, MuJoCo and the like."""

import click

from .main import arm_from, arm_options
from ..export import FORMATS


@click.command()
@click.option("--format", "fmt", type=click.Choice(FORMATS), required=True,
              help="urdf (Pinocchio, Drake, the Robotics Toolbox, ROS) or mjcf (MuJoCo).")
@click.option("--output", "output_file", type=click.Path(dir_okay=False), default="-",
              help="The file to write (default: standard output).")
@arm_options
def export(fmt, output_file, preset, arm_file, overrides, gravity):
    """The arm as a robot description: the column a solid cylinder, links 2 and 3 thin
    rods at their offsets, the point loads at their ends.

    Frames are the memo's: origin at joint 2 on the column's axis, z up; joint 1 turns about
    z, joints 2 and 3 about y; all angles zero is the arm upright (theta2 from the vertical).
    URDF has no gravity (it is in a comment); MJCF carries it.

    \b
    Examples:
      chain3dof export --format urdf --preset offsets-loaded --output arm.urdf
      chain3dof export --format mjcf --gravity 0 1 -9.81 --output arm.xml
    """
    from ..export import export as describe
    from ..files import write_text

    write_text(output_file, describe(arm_from(preset, arm_file, overrides, gravity), fmt))
