"""The book as a reader meets it: the look of the pages beyond the theme's defaults.

1. ``reader.css`` (``book/assets``): exercise and output colours from the theme's own
   variables, so they read in dark mode too; display equations that scroll sideways, with
   a shadow at the edge that still hides something, where a phone is too narrow for them;
   and the printed page (no answer boxes or buttons, code wrapped instead of cut, no code
   cell split across pages, no heading alone at a page foot).
2. The front page's browser tab: its heading is the book's title, so the theme's
   "title — book title" would say it twice.

The files are copied into the output only, after the build, for the reason
``animations.py`` gives.
"""

import html
import shutil
from pathlib import Path

ASSETS = Path(__file__).resolve().parents[1] / "assets"
FILES = ("reader.css",)


def _copy(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    target = Path(app.outdir) / "_static"
    target.mkdir(parents=True, exist_ok=True)
    for name in FILES:
        shutil.copy2(ASSETS / name, target / name)
    for pagename in getattr(app, "chain3dof_titled_pages", ()):
        _single_title(Path(app.builder.get_outfilename(pagename)), app.config.html_title)


def _note_title(app, pagename, templatename, context, doctree):
    # The basic layout sets the tab title to "title — book title" in the template itself.
    if context.get("title") and context["title"] == app.config.html_title:
        app.chain3dof_titled_pages = {*getattr(app, "chain3dof_titled_pages", ()), pagename}


def _single_title(page, title):
    if not page.is_file():
        return
    text = page.read_text(encoding="utf-8")
    doubled = f"<title>{html.escape(title)} &#8212; {html.escape(title)}</title>"
    page.write_text(text.replace(doubled, f"<title>{html.escape(title)}</title>"), encoding="utf-8")


def setup(app):
    app.add_css_file("reader.css")
    app.connect("html-page-context", _note_title)
    app.connect("build-finished", _copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
