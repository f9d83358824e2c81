"""Keep every page of the book offline.

1. Serve MathJax 3 from the project's own npm copy, with no network: its fonts for the
mathematics the build typesets (``typeset.py``), and MathJax itself for what a page typesets
live (an exercise's preview), loaded only then.

``_config.yml`` sets ``mathjax_path: mathjax/tex-chtml.js`` (relative to ``_static``); this
extension copies ``node_modules/mathjax-full/es5`` (pinned in package.json, installed by
``npm ci``; the same files as the ``mathjax`` package, so one npm package serves both the
build's node script and the pages) to ``_static/mathjax`` of the HTML output.  It does not
use a root ``_static`` folder because Jupyter Book 1 would inject every script in it into
every page.

2. Leave out sphinx-thebe's scripts.  Jupyter Book 1 always loads the extension; with live
code off (``launch_buttons: thebe: false``) its scripts do nothing but name a script on
unpkg.com, and they are added twice, which the browser reports as a console error.

3. Give the root page (sphinx-external-toc's redirect to the first page) the book's icon;
without one the browser asks the server for /favicon.ico, gets a 404 and logs an error.
"""

import html
import re
import shutil
from pathlib import Path

from sphinx.errors import ExtensionError

# MathJax's combined TeX-to-HTML component, what it loads on demand, and its fonts; the
# rest of es5 (SVG output, the Node entry points, speech rules) is not used by the pages.
NEEDED = ("tex-chtml.js", "input/tex/extensions", "output/chtml/fonts/woff-v2", "ui", "a11y",
          "sre", "adaptors")


def _source(app):
    source = Path(app.srcdir) / "node_modules" / "mathjax-full" / "es5"
    if not (source / "tex-chtml.js").is_file():
        raise ExtensionError(f"MathJax is missing at {source}: run `npm ci` (or `make book`)")
    return source


def _check(app, config):
    _source(app)


def _copy(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    source = _source(app)
    target = Path(app.outdir) / "_static" / "mathjax"
    for name in NEEDED:
        path = source / name
        if path.is_dir():
            shutil.copytree(path, target / name, dirs_exist_ok=True)
        else:
            target.mkdir(parents=True, exist_ok=True)
            shutil.copy2(path, target / name)
    _root_page(app)


def _without_thebe(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if scripts is None:
        return
    # str() of a script names its file and its inline body
    context["script_files"] = [script for script in scripts if "thebe" not in str(script).lower()]


_REDIRECT = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta http-equiv="Refresh" content="0; url={target}">
<link rel="icon" href="_static/{icon}">
<title>{title}</title></head>
<body><p><a href="{target}">{title}</a></p></body></html>
"""


def _root_page(app):
    page = Path(app.outdir) / "index.html"
    if not page.is_file():
        return
    found = re.search(r'url=([^"\s]+)"', page.read_text(encoding="utf-8"))
    if found and app.config.html_favicon:
        page.write_text(_REDIRECT.format(target=found[1], title=html.escape(app.config.html_title or app.config.project),
                                         icon=Path(app.config.html_favicon).name),
                        encoding="utf-8")


def setup(app):
    app.connect("config-inited", _check)
    app.connect("html-page-context", _without_thebe)
    app.connect("build-finished", _copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
