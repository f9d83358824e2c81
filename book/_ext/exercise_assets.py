"""Serve the exercises' answer boxes from the book's own files, with no network.

Every page gets ``exercises.js`` and ``exercises.css`` (package data of
``chain3dof_cli.exercises``, in its ``assets`` folder) and the one local copy of math.js (``node_modules/mathjs/lib/browser/math.js``, pinned in package.json,
installed by ``npm ci``), copied into ``_static`` by :func:`chain3dof_cli.exercises.web.copy_assets`
— the same function the standalone test page uses.  Pages without exercises load them from
the browser's cache and do nothing with them.

The boxes are made by a code cell (``exercise_widgets(chapter=N)``) whose *source* does not
change when the bank does, so neither Sphinx nor jupyter-cache would notice an edited exercise.
When the bank's fingerprint (its TOML files and the exercises package) changes, the chapters
that show exercises are marked outdated and their cached executions dropped.
"""

import hashlib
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


def fingerprint():
    """SHA-256 of what the answer boxes are computed from: the bank and the checker."""
    import chain3dof_cli.exercises as package
    from chain3dof_cli.exercises.bank import bank_directory

    digest = hashlib.sha256()
    sources = sorted(bank_directory().glob("*.toml")) + sorted(
        Path(package.__file__).parent.glob("*.py"))
    for path in sources:
        digest.update(path.name.encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


def _outdated(app, env, added, changed, removed):
    current = fingerprint()
    if getattr(env, "chain3dof_exercises", None) == current:
        return []
    env.chain3dof_exercises = current
    pages = [name for name in env.found_docs
             if "exercise_widgets(" in Path(env.doc2path(name)).read_text(encoding="utf-8")]
    cache_path = getattr(getattr(env, "mystnb_config", None), "execution_cache_path", None)
    if cache_path and Path(cache_path).exists():
        from jupyter_cache import get_cache

        cache = get_cache(cache_path)
        sources = {str(Path(env.doc2path(name)).resolve()) for name in pages}
        for record in cache.list_cache_records():
            if str(Path(record.uri).resolve()) in sources:
                cache.remove_cache(record.pk)
    return pages


def setup(app):
    app.add_js_file("math.js")
    app.add_js_file("exercises.js")
    app.add_css_file("exercises.css")
    app.connect("config-inited", _check)
    app.connect("build-finished", _copy)
    app.connect("env-get-outdated", _outdated)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
