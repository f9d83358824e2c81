"""Serve the page kernel and the arm explorer on every page of the book.

Every page gets ``chain3dof.js`` (the generated kernel, ``chain3dof_cli/kernels/generated.js``,
which puts ``window.chain3dof.torques`` and its siblings on the page), ``dynamics.js`` (its
forward dynamics, for the control chapter), ``framing.js`` (where the 3-D view's camera
stands), ``explorer.js`` and
``explorer.css`` (``chain3dof_cli/scene``), copied into ``_static`` after the build from the
package's own files, as :func:`chain3dof_cli.scene.explorer.assets` lists them.  A chapter's
explorer is made by a code cell, ``explorer(chapter=N)``; it loads meshcat's viewer from the
one copy the site serves beside its animations, which this extension makes sure is there.
Pages without an explorer load the two small scripts and do nothing with them.
"""

import shutil
from pathlib import Path


def _copy(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    from chain3dof_cli.scene.animation import SITE_FOLDER
    from chain3dof_cli.scene.explorer import assets
    from chain3dof_cli.scene.recording import share_viewer_script

    static = Path(app.outdir) / "_static"
    static.mkdir(parents=True, exist_ok=True)
    for name, source in assets().items():
        shutil.copyfile(source, static / name)
    share_viewer_script(Path(app.outdir) / SITE_FOLDER)


def setup(app):
    app.add_js_file("chain3dof.js")
    app.add_js_file("dynamics.js")
    app.add_js_file("framing.js")
    app.add_js_file("explorer.js")
    app.add_css_file("explorer.css")
    app.connect("build-finished", _copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
