"""Serve the exercises' answer boxes from the book's own files, with no network.

Every page gets ``exercises.js`` and ``exercises.css`` (package data of
``chain3dof_cli.exercises``, in its ``assets`` folder) and the one local copy of math.js (``node_modules/mathjs/lib/browser/math.js``, pinned in package.json,
installed by ``npm ci``), copied into ``_static`` by :func:`chain3dof_cli.exercises.web.copy_assets`
— the same function the standalone test page uses.  Pages without exercises load them from
the browser's cache and do nothing with them.

The boxes are made by a code cell (``exercise_widgets(chapter=N)``) whose source does not
change when the bank does; ``exercise_cache.py`` stamps that cell with a digest of the
exercises it shows, so an edit to the bank runs that chapter again, and the Makefile's cache
rule (``_build/.book-code``) runs every chapter again when the library changes.
"""

from pathlib import Path

from sphinx.errors import ExtensionError


def _mathjs(app):
    from chain3dof_cli.exercises.web import MATHJS

    path = Path(app.srcdir) / MATHJS
    if not path.is_file():
        raise ExtensionError(f"math.js is missing at {path}: run `npm ci` (or `make book`)")
    return path


def _check(app, config):
    _mathjs(app)


def _copy(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    from chain3dof_cli.exercises.web import copy_assets

    copy_assets(Path(app.outdir) / "_static", _mathjs(app))


def setup(app):
    app.add_js_file("math.js")
    app.add_js_file("exercises.js")
    app.add_css_file("exercises.css")
    app.connect("config-inited", _check)
    app.connect("build-finished", _copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
