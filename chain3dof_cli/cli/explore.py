"""``chain3dof explore``: write the arm explorer as one HTML page that works offline."""

import click

from .main import arm_from, arm_options


@click.command()
@click.option("--output", "output_file", type=click.Path(dir_okay=False), required=True,
              help="The HTML file to write (self-contained: open it from disk, no server).")
@arm_options
def explore(output_file, preset, arm_file, overrides, gravity):
    """Sliders for the arm's angles, rates, accelerations and parameters, with the torque of
    each joint, term by term and body by body, and the arm's 3-D pose, recomputed in the
    browser as they move.  The page's address keeps the state, so a link reproduces it.

    \b
    Example:
      chain3dof explore --preset offsets-loaded --output explorer.html
    """
    arm = arm_from(preset, arm_file, overrides, gravity)
    from ..scene.explorer import write_explorer

    path = write_explorer(output_file, arm)
    click.echo(f"wrote {path} ({path.stat().st_size / 1e6:.1f} MB)")
