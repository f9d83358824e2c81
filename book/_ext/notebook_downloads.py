"""Offer each chapter for download, as a notebook (.ipynb) and as its MyST source (.md).

After the build, :func:`chain3dof_cli.notebooks.write_notebooks` writes the chapters as
notebooks (the same files ``chain3dof notebooks DIR`` writes) into the site's
``_static/notebooks``, beside a copy of each chapter's ``.md``; every chapter page gets a line
under its title that links both.  The files are the site's own, so the links work offline
(the theme's download button is left off in ``_config.yml``: it offers the source and a
print dialogue, not the notebook).
"""

import html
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


def _write(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    from chain3dof_cli.notebooks import write_notebooks

    target = Path(app.outdir) / FOLDER
    write_notebooks(target)
    for docname, (name, _notebook) in _chapters().items():
        shutil.copyfile(Path(app.srcdir) / f"{docname}.md", target / f"{name}.md")


def setup(app):
    app.connect("doctree-resolved", _links)
    app.connect("build-finished", _write)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
