"""``chain3dof notebooks DIR``: the book's chapters as Jupyter notebooks, runnable anywhere."""

import click


@click.command()
@click.argument("directory", type=click.Path(file_okay=False))
def notebooks(directory):
    """Write every chapter of the book as a notebook (.ipynb) into DIRECTORY.

    They run with the installed package alone; for Jupyter itself,
    pip install "chain3dof[notebook]" and then: jupyter lab DIRECTORY.
    Each exercise is a live check("ID", "") cell: type the answer, run the cell.

    \b
    Example:
      chain3dof notebooks chapters && jupyter lab chapters
    """
    from ..notebooks import write_notebooks

    for path in write_notebooks(directory):
        click.echo(str(path))
