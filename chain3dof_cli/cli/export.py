"""``chain3dof export``: the arm as URDF or MJCF, for Pinocchio, Drake, MuJoCo and the like."""

import click

from .main import arm_from, arm_options, command_doctests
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
    \f
    ``offsets-loaded`` as URDF on standard output: link 2 is a 2 kg rod whose centre is
    0.12 m sideways (its offset) and 0.25 m up (half its length) from joint 2, with the
    inertia m2 l2^2 / 12 = 2 * 0.5^2 / 12 kg m^2 about its centre across the rod:

    >>> from click.testing import CliRunner
    >>> urdf = CliRunner().invoke(export, ["--format", "urdf", "--preset", "offsets-loaded"])
    >>> link2 = urdf.output.split('<link name="link2">')[1].split("<visual>")[0]
    >>> print(link2.strip().replace("><", ">\\n<"))
    <inertial>
    <origin xyz="0.0 0.12 0.25" rpy="0.0 0.0 0.0"/>
    <mass value="2.0"/>
    <inertia ixx="0.041666666666666664" ixy="0.0" ixz="0.0" iyy="0.041666666666666664" iyz="0.0" izz="0.0"/>
    </inertial>
    """
    from ..export import export as describe
    from ..files import write_text

    write_text(output_file, describe(arm_from(preset, arm_file, overrides, gravity), fmt))


__test__ = command_doctests(globals())
