"""Serve the book's animations: copy the pages that ``chain3dof_cli.scene.animation.embed`` wrote
while the chapters executed (and the one shared copy of meshcat's viewer script) into the
site's ``_static/animations``, where the chapters' iframes point.

The copy is made after the build, into the output only: a source ``_static`` folder would have
Jupyter Book 1 add meshcat's 0.9 MB script to every page.
"""

import shutil
from pathlib import Path

from chain3dof_cli.scene.animation import SITE_FOLDER, book_staging


def _copy(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    staging = book_staging(app.srcdir)
    if staging.is_dir():
        shutil.copytree(staging, Path(app.outdir) / SITE_FOLDER, dirs_exist_ok=True)


def setup(app):
    app.connect("build-finished", _copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
