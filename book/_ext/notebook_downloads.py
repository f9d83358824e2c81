"""Offer each chapter for download, as a notebook (.ipynb) and as its MyST source (.md).

After the build, :func:`chain3dof_cli.notebooks.write_notebooks` writes the chapters as
notebooks (the same files ``chain3dof notebooks DIR`` writes) into the site's
``_static/notebooks``, beside a copy of each chapter's ``.md``; every chapter page gets a line
under its title that links both.  The files are the site's own, so the links work offline
(the theme's download button is left off in ``_config.yml``: it offers the source and a
print dialogue, not the notebook).

A notebook is written again only when what it is made of changed: its chapter's text with the
stamp of ``exercise_cache.py`` (the digest of the exercises it shows) and every chapter's
labels (its links), hashed into ``notebook-keys.json`` beside Sphinx's environment, which the
Makefile drops with the cache when the library changes.  Writing them all took 9 s a build
(each exercise's prompt is drawn from the bank and the library), most of a rebuild.
"""

import hashlib
import html
import json
import shutil
from pathlib import Path

from docutils import nodes
from sphinx.util.osutil import relative_uri

FOLDER = "_static/notebooks"


def _chapters():
    from chain3dof_cli.notebooks import CHAPTERS, notebook_name

    return {f"book/{name}": (name, notebook_name(number, name))
            for number, name in enumerate(CHAPTERS, 1)}


def _links(app, doctree, docname):
    chapter = _chapters().get(docname)
    section = doctree.next_node(nodes.section)
    if chapter is None or section is None or app.builder.format != "html":
        return
    name, notebook = chapter
    here = app.builder.get_target_uri(docname)
    ipynb, md = (html.escape(relative_uri(here, f"{FOLDER}/{file}")) for file in
                 (notebook, f"{name}.md"))
    section.insert(1, nodes.raw("", (
        f'<p class="chapter-downloads">Run this chapter yourself: '
        f'<a href="{ipynb}" download>{notebook}</a> (Jupyter notebook) or '
        f'<a href="{md}" download>{name}.md</a> (its MyST source); '
        f'<code>chain3dof notebooks DIR</code> writes them all.</p>'), format="html"))


KEYS = "notebook-keys.json"


def notebook_keys():
    """Chapter -> SHA-256 of what its notebook is made of: its text as the book reads it
    (stamped with its exercises' digest) and every chapter's labels."""
    from exercise_cache import stamped

    from chain3dof_cli.notebooks import CHAPTERS, book_labels, chapter_text

    shared = json.dumps(book_labels(), sort_keys=True)
    return {name: hashlib.sha256((stamped(chapter_text(name))[0] + shared).encode("utf-8"))
            .hexdigest() for name in CHAPTERS}


def stale(keys, before, target):
    """The chapters whose notebook must be written: a key that changed, or no file.

    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp())
    >>> _ = (folder / "04-column.ipynb").write_text("{}")
    >>> sorted(stale({"column": "k", "frames": "k"}, {"column": "k", "frames": "old"}, folder))
    ['frames']
    >>> sorted(stale({"column": "k"}, {"column": "k"}, Path("/nonexistent")))
    ['column']
    """
    names = {name: notebook for name, notebook in _chapters().values()}
    return {name for name, key in keys.items()
            if before.get(name) != key or not (target / names[name]).is_file()}


def _recorded(path):
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}


def _write(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    from chain3dof_cli.files import write_text
    from chain3dof_cli.notebooks import write_notebooks

    target = Path(app.outdir) / FOLDER
    record = Path(app.doctreedir) / KEYS
    keys = notebook_keys()
    write_notebooks(target, only=stale(keys, _recorded(record), target))
    write_text(record, json.dumps(keys, indent=1) + "\n", "notebook keys")
    for docname, (name, _notebook) in _chapters().items():
        shutil.copyfile(Path(app.srcdir) / f"{docname}.md", target / f"{name}.md")


def setup(app):
    app.connect("doctree-resolved", _links)
    app.connect("build-finished", _write)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
