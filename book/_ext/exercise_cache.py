"""The exercise bank in the book's cache keys: editing one exercise re-runs one chapter.

A chapter shows its answer boxes from an executed cell, ``exercise_widgets(chapter=N)`` (or
``ids=[...]``), so the bank (``exercises/*.toml``) is read when the cell runs, and
jupyter-cache, which keys a notebook by the text of its code cells, cannot see an edit to it.
Two hooks make a chapter's cache key and its page follow exactly the exercises it shows:

1. ``source-read``: such a cell gets a last line ``# exercise bank <digest>``, the SHA-256 of
   those exercises as the bank reads them (all their fields, in the order shown).  myst-nb
   builds the notebook it executes and caches from this text, so the chapter whose exercise
   changed, and no other, runs again.  The cells are ``remove-input``, and the downloadable
   notebooks and sources (``notebook_downloads.py``) are written from the chapters' files,
   not from this text, so no reader sees the line.
2. ``env-get-outdated``: Sphinx reads a page again when its file changes.  The digests noted
   at the last read are computed anew, and a page whose digest differs is read again too:
   an exercise moved from one chapter to another refreshes both, and an edit to a file of the
   bank refreshes no page that does not show that exercise.

The library is not in these keys: the Makefile drops the whole cache when it changes.
"""

import ast
import hashlib
import re

#: A code cell of a MyST notebook: its body up to (not including) the closing fence.
_CELL = re.compile(r"^```\{code-cell\}[^\n]*\n(.*?)(?=^```[ \t]*$)", re.S | re.M)
_CALL = re.compile(r"\bexercise_widgets\((.*?)\)", re.S)
STAMP = "# exercise bank "


def rendered(chapter=None, ids=None):
    """The bank's exercises a cell ``exercise_widgets(chapter=..., ids=...)`` shows, in order
    (as :func:`chain3dof_cli.exercises.web.widgets_html` picks them).

    >>> [ex.id for ex in rendered(chapter=8)][:2]
    ['load3-kinetic-energy', 'load2-share-T2']
    """
    from chain3dof_cli.exercises.bank import exercise, exercises

    return exercises(chapter) if ids is None else [exercise(i) for i in ids]


def digest(calls):
    """SHA-256 (hex) of the exercises that the calls ``(chapter, ids)`` show.

    >>> digest([(4, None)]) == digest([(4, None)]) != digest([(5, None)])
    True
    """
    shown = [rendered(chapter, ids) for chapter, ids in calls]
    return hashlib.sha256(repr(shown).encode("utf-8")).hexdigest()


def _call(arguments):
    """(chapter, ids) of the literal keyword arguments of one ``exercise_widgets`` call."""
    call = ast.parse(f"f({arguments})", mode="eval").body
    options = {k.arg: ast.literal_eval(k.value) for k in call.keywords}
    ids = options.get("ids")
    return options.get("chapter"), None if ids is None else tuple(ids)


def stamped(text):
    """A chapter's MyST text with each ``exercise_widgets`` cell stamped with the digest of
    what it shows, and the calls found (a tuple of (chapter, ids)).

    >>> cell = ("```{code-cell} python\\n:tags: [remove-input]\\n"
    ...         "exercise_widgets(chapter=4)\\n```\\n")
    >>> out, calls = stamped(cell)
    >>> calls, out.splitlines()[3] == STAMP + digest(calls)
    (((4, None),), True)
    >>> stamped("no cells here")
    ('no cells here', ())
    """
    found = []

    def stamp(match):
        calls = tuple(_call(args) for args in _CALL.findall(match[1]))
        if not calls:
            return match[0]
        found.extend(calls)
        body = match[0] if match[0].endswith("\n") else match[0] + "\n"
        return f"{body}{STAMP}{digest(calls)}\n"

    return _CELL.sub(stamp, text), tuple(found)


def _noted(env):
    """docname -> (calls, digest) at its last read, kept in Sphinx's pickled environment."""
    if not hasattr(env, "chain3dof_exercise_digests"):
        env.chain3dof_exercise_digests = {}
    return env.chain3dof_exercise_digests


def _read(app, docname, source):
    source[0], calls = stamped(source[0])
    noted = _noted(app.env)
    noted.pop(docname, None)
    if calls:
        noted[docname] = (calls, digest(calls))


def _outdated(app, env, added, changed, removed):
    """The pages whose exercises changed since they were read (or can no longer be read: the
    read then reports why)."""
    def changed_since(calls, before):
        try:
            return digest(calls) != before
        except Exception:  # a broken bank: read the page again, and its hook says what is wrong
            return True

    return [doc for doc, (calls, before) in _noted(env).items()
            if doc not in removed and changed_since(calls, before)]


def _purge(app, env, docname):
    _noted(env).pop(docname, None)


def _merge(app, env, docnames, other):
    _noted(env).update({doc: _noted(other)[doc] for doc in docnames if doc in _noted(other)})


def setup(app):
    app.connect("source-read", _read)
    app.connect("env-get-outdated", _outdated)
    app.connect("env-purge-doc", _purge)
    app.connect("env-merge-info", _merge)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
