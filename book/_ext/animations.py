"""Serve the book's animations: copy the pages that ``chain3dof_cli.scene.animation.embed`` wrote
while the chapters executed (and the one shared copy of meshcat's viewer script) into the
site's ``_static/animations``, where the chapters' iframes point.

The copy is made after the build, into the output only: a source ``_static`` folder would have
Jupyter Book 1 add meshcat's 0.9 MB script to every page.

On the site a frame starts loading only after its chapter has (``animations.js``): the
chapter's iframes carry their page in ``data-src``, which the script moves to ``src`` after
the load event, as the reader nears each frame.  A browser's own ``loading="lazy"`` still
loads a frame near the top of the page before the load event, and meshcat's viewer kept the
animated chapters from ready for up to 2.5 times as long as the lightest page (issue 15).
Outside the book (``embed`` in a notebook) the iframe keeps its ``src``: no script is needed.
"""

import shutil
from pathlib import Path

from chain3dof_cli.scene.animation import SITE_FOLDER, book_staging


SCRIPT = "chain3dof-animations.js"
FRAME = '<iframe class="arm-animation" src="'


def deferred(body):
    """A page's HTML with each animation frame's page moved from ``src`` to ``data-src``.

    >>> deferred('<div><iframe class="arm-animation" src="../_static/animations/a.html"></iframe>')
    '<div><iframe class="arm-animation" data-src="../_static/animations/a.html"></iframe>'
    """
    return body.replace(FRAME, FRAME.replace(' src="', ' data-src="'))


def _defer_frames(app, pagename, templatename, context, doctree):
    if FRAME in context.get("body", ""):
        context["body"] = deferred(context["body"])


def _copy(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    staging = book_staging(app.srcdir)
    if staging.is_dir():
        shutil.copytree(staging, Path(app.outdir) / SITE_FOLDER, dirs_exist_ok=True)
    static = Path(app.outdir) / "_static"
    static.mkdir(parents=True, exist_ok=True)
    shutil.copy2(Path(__file__).with_name("animations.js"), static / SCRIPT)


def setup(app):
    app.add_js_file(SCRIPT)
    app.connect("html-page-context", _defer_frames)
    app.connect("build-finished", _copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
