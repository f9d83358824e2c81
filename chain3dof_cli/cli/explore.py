"""``chain3dof explore``: write the arm explorer as one HTML page that works offline."""

import click

from .main import arm_from, arm_options, command_doctests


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
    \f
    ``offsets-loaded`` with a 2.5 kg tip load: the page carries that arm in its configuration
    (``M3`` as the slider's starting value):

    >>> import pathlib, tempfile
    >>> from click.testing import CliRunner
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     page = pathlib.Path(folder, "explorer.html")
    ...     result = CliRunner().invoke(explore, ["--preset", "offsets-loaded", "--param",
    ...                                           "M3=2.5", "--output", str(page)])
    ...     text = page.read_text()
    >>> import json
    >>> config = json.loads(text.split('class="arm-explorer-config">')[1].split("</script>")[0])
    >>> result.exit_code, config["arm"]["M3"], [s["value"] for s in config["sliders"]
    ...                                         if s["key"] == "M3"]
    (0, 2.5, [2.5])
    """
    arm = arm_from(preset, arm_file, overrides, gravity)
    from ..scene.explorer import write_explorer

    path = write_explorer(output_file, arm)
    click.echo(f"wrote {path} ({path.stat().st_size / 1e6:.1f} MB)")


__test__ = command_doctests(globals())
