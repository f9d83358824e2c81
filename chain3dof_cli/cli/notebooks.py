"""``chain3dof notebooks DIR``: the book's chapters as Jupyter notebooks, runnable anywhere."""

from pathlib import Path

import click

from ..errors import UserError
from .main import command_doctests


@click.command()
@click.argument("directory", type=click.Path(file_okay=False))
def notebooks(directory):
    """Write every chapter of the book as a notebook (.ipynb) into DIRECTORY.

    They run with the installed package alone; for Jupyter itself,
    pip install "chain3dof[notebook]" and then: jupyter lab DIRECTORY.
    Each exercise is a live check("ID", "") cell: type the answer, run the cell.
    DIRECTORY must not be inside a Jupyter Book (a _config.yml in it or above), where
    the cells would behave as the book's own chapters do.

    \b
    Example:
      chain3dof notebooks chapters && jupyter lab chapters
    \f
    The fourteen chapters, one notebook each, in reading order; a folder inside the book is
    refused with one line:

    >>> import pathlib, tempfile
    >>> from click.testing import CliRunner
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     result = CliRunner().invoke(notebooks, [str(pathlib.Path(folder, "chapters"))])
    >>> written = [pathlib.Path(line).name for line in result.output.splitlines()]
    >>> len(written), written[3], written[-1]
    (14, '04-column.ipynb', '14-frames.ipynb')
    >>> import contextlib, io
    >>> from chain3dof_cli.cli.main import main
    >>> stderr = io.StringIO()
    >>> with tempfile.TemporaryDirectory() as book, contextlib.redirect_stderr(stderr):
    ...     _ = pathlib.Path(book, "_config.yml").write_text("title: A book\\n")
    ...     main(["notebooks", str(pathlib.Path(book, "chapters"))])
    2
    >>> stderr.getvalue().startswith("chain3dof: error: "), stderr.getvalue()[-27:]
    (True, 'choose a folder outside it\\n')
    """
    from ..notebooks import write_notebooks
    from ..scene.animation import book_root

    try:
        book = book_root(Path(directory).resolve())
    except FileNotFoundError:
        book = None
    if book is not None:
        raise UserError(f"{directory} is inside the Jupyter Book at {book} (its _config.yml): "
                        "choose a folder outside it")
    for path in write_notebooks(directory):
        click.echo(str(path))


__test__ = command_doctests(globals())
