"""Typeset the book's mathematics at build time, so no page waits for MathJax to read.

1. After the build, one node process (``typeset.js``, MathJax 3.2.2 from the npm package
   ``mathjax-full``) reads every page of the site, finds its mathematics as the browser's
   MathJax would (the same delimiters, the same ``mathjax3_config``), and typesets each
   formula as SVG into a file of its own, ``_static/math/<hash>.svg`` (one per distinct
   formula, shared by the pages).  The page shows it as an image sized in ex of its text,
   loaded lazily, with the formula as a line of text (read off its MathML) in its ``alt``.
   A TeX error is a Sphinx warning (so ``-W`` fails the build), not a red box on a
   published page.  Pages with no mathematics left (typeset by an earlier build and not
   rewritten since) are left as they are.
2. No page loads MathJax when it opens: the script and configuration that
   ``sphinx.ext.mathjax`` adds are taken out of every page.  ``live_math.js`` gives every
   page ``window.chain3dofTypeset(element) -> Promise`` instead, which loads the site's
   MathJax on its first call and typesets ``element`` (the exercises' "read as" preview and
   feedback).
3. The same script makes the search page's snippets readable: Sphinx's ``searchtools.js``
   takes a snippet from the text of the fetched page, where a formula (an image) has none;
   the script puts each formula's line of text (``K₂ = (1/2) m₂ ℓ₂² θ̇₂²``) in its place.
4. ``typeset.css``: the containers' layout (a display formula is a centred block that
   ``reader.css`` lets scroll sideways), and the dark theme (the images' black turned light).

Why SVG images, not CommonHTML in the page: measured on the heaviest chapter (267
formulas), CommonHTML put 35,000 elements (1.9 MB) in the page, and parsing, styling and
laying them out kept the chapter 4-6 s from ready, where an image per formula leaves the
page's HTML at its size without mathematics; images below the fold are not even fetched
until the reader scrolls to them.  Each image is a vector drawing, so it prints and zooms
sharply, and a formula shown on several pages is one cached file.  What it gives up: the
glyphs are not the page's text (copy gives the alt text), and the colour is the image's, so
the dark theme inverts it (as Wikipedia does with its formula images).  The live previews
keep MathJax's CommonHTML, in the page's colour.
"""

import hashlib
import json
import shutil
import subprocess
import time
from pathlib import Path

from sphinx.errors import ExtensionError
from sphinx.util import logging

HERE = Path(__file__).resolve().parent
LOADER = "chain3dof-math.js"
STYLE = "chain3dof-math.css"
logger = logging.getLogger(__name__)


def _node_modules(app):
    return Path(app.srcdir) / "node_modules"


def _check(app, config):
    if shutil.which("node") is None:
        raise ExtensionError("node is missing: the book's mathematics is typeset by MathJax in "
                             "node at build time (install nodejs, or run `make book`)")
    if not (_node_modules(app) / "mathjax-full" / "js" / "mathjax.js").is_file():
        raise ExtensionError(f"mathjax-full is missing in {_node_modules(app)}: run `npm ci` "
                             "(or `make book`)")


def _mathjax_config(app):
    """The page's MathJax configuration (``mathjax3_config``, with MyST's classes) as JSON."""
    return json.dumps(app.config.mathjax3_config or {}, sort_keys=True)


def _is_mathjax(script, app):
    """The MathJax script or its inline configuration, as ``sphinx.ext.mathjax`` adds them."""
    filename = getattr(script, "filename", str(script)) or ""
    body = getattr(script, "attributes", {}).get("body", "")
    return filename.endswith(app.config.mathjax_path) or body.startswith("window.MathJax")


def _without_mathjax(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if scripts is not None:
        context["script_files"] = [s for s in scripts if not _is_mathjax(s, app)]


def _pages(outdir):
    """Every page of the site, not the animations' own pages under ``_static``."""
    return sorted(p for p in Path(outdir).rglob("*.html")
                  if not p.relative_to(outdir).parts[0].startswith("_"))


def _typeset(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    static = Path(app.outdir) / "_static"
    static.mkdir(parents=True, exist_ok=True)
    loader = (HERE / "live_math.js").read_text(encoding="utf-8")
    (static / LOADER).write_text(loader.replace("__MATHJAX_CONFIG__", _mathjax_config(app)),
                                 encoding="utf-8")
    shutil.copy2(HERE / "typeset.css", static / STYLE)
    started = time.perf_counter()
    run = subprocess.run(["node", str(HERE / "typeset.js"), str(app.outdir),
                          *map(str, _pages(app.outdir))],
                         input=_mathjax_config(app), capture_output=True, text=True,
                         cwd=app.srcdir)
    if run.returncode != 0:
        raise ExtensionError(f"typesetting the mathematics failed:\n{run.stderr[-3000:]}")
    report = json.loads(run.stdout)
    for page, result in report.items():
        for error in result["errors"]:
            logger.warning(f"{page}: {error}", type="chain3dof", subtype="math")
    count = sum(r["math"] for r in report.values())
    logger.info(f"typeset {count} formulas on {sum(bool(r['math']) for r in report.values())} "
                f"pages in {time.perf_counter() - started:.1f} s (MathJax in node)")


def _version():
    """What the typeset pages depend on beyond their source: a change to it (a new typeset.js)
    makes Sphinx write every page again (an "html" configuration value), so none keeps the
    old typesetting; the chapters are not executed again."""
    return hashlib.sha1((HERE / "typeset.js").read_bytes()).hexdigest()


def setup(app):
    app.add_config_value("chain3dof_typeset_version", _version(), "html")
    app.add_js_file(LOADER)
    app.add_css_file(STYLE)
    app.connect("config-inited", _check)
    # after sphinx.ext.mathjax (priority 500) has added its script to the page
    app.connect("html-page-context", _without_mathjax, priority=900)
    # last: the other extensions' rewrites of pages (the front page's title) come first
    app.connect("build-finished", _typeset, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
