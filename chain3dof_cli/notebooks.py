"""The book's chapters as Jupyter notebooks that run anywhere (``chain3dof notebooks DIR``).

The chapters are MyST Markdown notebooks (``book/*.md``, shipped in the package as
``chain3dof_cli.book``); this module turns each into an ``.ipynb`` (nbformat 4) that runs with
only the installed package and ``pip install "chain3dof[notebook]"``:

- every code cell is kept, in order, so every name a cell uses is defined above it; cells the
  site shows folded or without their code (``hide-input``, ``remove-input``) arrive folded
  (``jupyter.source_hidden``), and a figure's caption follows its cell;
- the exercises' answer boxes (a cell calling ``exercise_widgets``) become one prompt and one
  live ``check("ID", "")`` cell per exercise: type the answer between the quotes and run it
  (``chain3dof grade`` reads those calls from a saved notebook);
- what only a book build understands goes: targets ``(name)=``, ``{glue:math}`` blocks (in a
  notebook :func:`chain3dof_cli.book.showing.glue` shows the equation under its cell instead);
  cross-references become links to the other notebooks or plain words.

The converter is small because the chapters use a small part of MyST (a test converts them
all and runs every notebook); it needs no jupytext and no nbformat.

>>> nb = notebook(chapter_text("column"), "column")
>>> nb["nbformat"], nb["cells"][0]["cell_type"]
(4, 'markdown')
>>> any('check("column-T11"' in "".join(c["source"]) for c in nb["cells"])
True
"""

import ast
import json
import re
from importlib.resources import files
from pathlib import Path

#: The chapters with code, in the book's order (``_toc.yml``; a test keeps the two the same):
#: the twelve of the memo and the appendix on other tools (the API appendix has no code).
CHAPTERS = ("introduction", "basic-mechanics", "euler-lagrange", "column", "second-link",
            "third-link", "gravity", "loads", "offsets", "whole-arm", "verification", "control",
            "notation", "frames")
#: Tags with which the site hides a cell's code; the notebook folds it.
FOLDED = {"hide-input", "remove-input", "remove-cell"}

_FRONT = re.compile(r"\A---\n.*?\n---\n", re.S)
_CELL = re.compile(r"^```\{code-cell\}[^\n]*\n(.*?)^```[ \t]*$\n?", re.S | re.M)
_GLUE_BLOCK = re.compile(r"^```\{(glue:math|tableofcontents|index)\}[^\n]*\n(:[^\n]*\n)*```[ \t]*$\n?",
                         re.M)
#: A boxed note (the key results): its title and body, which a notebook shows as a quote.
_ADMONITION = re.compile(r"^```\{admonition\}([^\n]*)\n(?::[^\n]*\n)*(.*?)^```[ \t]*$\n?",
                         re.S | re.M)
_TARGET = re.compile(r"^\(([\w-]+)\)=[ \t]*$\n?", re.M)
_ROLE = re.compile(r"\{(ref|doc|numref|eq|glue:text)\}`([^`<]*?)(?:\s*<([^`>]*)>)?`")


def chapter_text(name):
    """The MyST source of chapter ``name`` (one of :data:`CHAPTERS`), from the package.

    >>> chapter_text("column").splitlines()[12]
    '(column)='
    """
    return (files("chain3dof_cli.book") / f"{name}.md").read_text(encoding="utf-8")


def notebook_name(number, name):
    """The notebook's file name, numbered as in the book so that a folder lists them in order.

    >>> notebook_name(4, "column")
    '04-column.ipynb'
    """
    return f"{number:02d}-{name}.ipynb"


def _source(text):
    lines = text.strip("\n").split("\n")
    return [line + "\n" for line in lines[:-1]] + lines[-1:]


def _markdown(text):
    return {"cell_type": "markdown", "metadata": {}, "source": _source(text)}


def _code(text, tags=()):
    metadata = {"tags": list(tags)} if tags else {}
    if FOLDED & set(tags):
        metadata["jupyter"] = {"source_hidden": True}
    return {"cell_type": "code", "execution_count": None, "metadata": metadata,
            "outputs": [], "source": _source(text)}


def _options(body):
    """(tags, figure caption, figure name, code) of a code cell's body."""
    lines = body.split("\n")
    head = []
    if lines and lines[0].strip() == "---":
        end = lines.index("---", 1)
        head, lines = lines[1:end], lines[end + 1:]
    else:
        while lines and lines[0].startswith(":"):
            head.append(lines.pop(0)[1:])
    text = "\n".join(head)
    tags = re.search(r"^\s*tags:\s*\[(.*?)\]", text, re.M)
    caption = re.search(r"^(\s*)caption:\s*\|?\s*\n((?:\1\s+.*\n?)+)|^\s*caption:\s*(\S.*)$",
                        text, re.M)
    name = re.search(r"^\s*name:\s*(\S+)", text, re.M)
    if caption:
        caption = caption[3] or " ".join(line.strip() for line in caption[2].split("\n"))
    return ([t.strip() for t in tags[1].split(",") if t.strip()] if tags else [],
            caption.strip() if caption else None, name[1] if name else None, "\n".join(lines))


def _exercise_cells(code):
    """The cells that replace an ``exercise_widgets(...)`` cell: per exercise a prompt and a
    live check."""
    from .exercises.bank import exercises, instance

    call = next(node for node in ast.walk(ast.parse(code)) if isinstance(node, ast.Call)
                and getattr(node.func, "id", "") == "exercise_widgets")
    options = {k.arg: ast.literal_eval(k.value) for k in call.keywords}
    ids = options.get("ids") or [e.id for e in exercises(options.get("chapter"))]
    cells = [_markdown("Each exercise below has a cell `check(\"ID\", \"\")`: type your answer "
                       "between the second pair of quotes and run the cell. Add "
                       "`seed=\"your student id\"` for numbers of your own "
                       "(`chain3dof exercises show ID --seed ...` prints them)."),
             _code("from chain3dof_cli.exercises import check")]
    for n, exercise_id in enumerate(ids, 1):
        inst = instance(exercise_id)
        ex = inst.exercise
        options = "".join(f"\n- `{key}`: {text}" for key, text in inst.options)
        cells.append(_markdown(f"**Exercise {ex.chapter}.{n}** {ex.title} (`{ex.id}`)\n\n"
                               f"{inst.prompt}{options}"))
        cells.append(_code(f'check("{ex.id}", "")'))
    return cells


def _prose(text, labels, here):
    """A chapter's Markdown without what only a book build understands."""
    text = _TARGET.sub("", _GLUE_BLOCK.sub("", text))
    text = _ADMONITION.sub(lambda m: f"> **{m[1].strip()}**\n>\n" + "\n".join(
        f"> {line}".rstrip() for line in m[2].strip("\n").split("\n")) + "\n", text)

    def role(match):
        kind, shown, target = match[1], match[2].strip(), match[3]
        target = (target or shown).strip()
        words = shown if match[3] else target.replace("-", " ")
        if kind in ("ref", "doc") and labels.get(target, here) != here:
            return f"[{words}]({labels[target]})"
        if kind == "eq":
            return f"equation *{target}*"
        if kind == "numref":
            return f"figure *{target}*"
        if kind == "glue:text":
            return f"*{target}* (computed in a cell below)"
        return words

    return _ROLE.sub(role, text).strip()


def notebook(text, name, labels=None):
    """One chapter's MyST text as a notebook (a dict in nbformat 4).

    A two-cell chapter: the front matter and the target go, a reference to another chapter
    becomes a link to its notebook (``labels``: target -> file), and a ``hide-input`` cell is
    folded:

    >>> text = ("---\\nkernelspec: {name: python3}\\n---\\n(column)=\\n# The column\\n\\n"
    ...         "As {ref}`the gravity chapter <gravity>` shows:\\n\\n"
    ...         "```{code-cell} ipython3\\n:tags: [hide-input]\\n"
    ...         "from chain3dof_cli.book.showing import chain3dof\\n```\\n")
    >>> nb = notebook(text, "column", {"gravity": "07-gravity.ipynb"})
    >>> [(cell["cell_type"], cell["id"]) for cell in nb["cells"]]
    [('markdown', 'column-0'), ('code', 'column-1')]
    >>> print("".join(nb["cells"][0]["source"]))
    # The column
    <BLANKLINE>
    As [the gravity chapter](07-gravity.ipynb) shows:
    >>> nb["cells"][1]["metadata"]
    {'tags': ['hide-input'], 'jupyter': {'source_hidden': True}}
    """
    labels = labels or {}
    here = labels.get(name, "")
    text = _FRONT.sub("", text)
    cells, start = [], 0
    for match in _CELL.finditer(text):
        prose = _prose(text[start:match.start()], labels, here)
        if prose:
            cells.append(_markdown(prose))
        tags, caption, figure, code = _options(match[1])
        if "exercise_widgets(" in code:
            cells.extend(_exercise_cells(code))
        else:
            cells.append(_code(code, tags))
            if caption:
                cells.append(_markdown(f"*Figure {figure or ''}.* {caption}"))
        start = match.end()
    tail = _prose(text[start:], labels, here)
    if tail:
        cells.append(_markdown(tail))
    for number, cell in enumerate(cells):
        cell["id"] = f"{name}-{number}"
    return {"nbformat": 4, "nbformat_minor": 5, "cells": cells,
            "metadata": {"kernelspec": {"display_name": "Python 3", "language": "python",
                                        "name": "python3"},
                         "language_info": {"name": "python"}}}


def book_labels():
    """Every target of every chapter -> the notebook file that holds it (the notebooks' links).

    >>> book_labels()["column"], book_labels()["column-exercises"]
    ('04-column.ipynb', '04-column.ipynb')
    """
    found = {}
    for number, name in enumerate(CHAPTERS, 1):
        found[name] = notebook_name(number, name)
        for label in _TARGET.findall(chapter_text(name)):
            found[label] = notebook_name(number, name)
    return found


def write_notebooks(directory, only=None):
    """Write every chapter (or those named in ``only``) as a notebook into ``directory``
    (created if needed); their paths.

    >>> import tempfile
    >>> [p.name for p in write_notebooks(tempfile.mkdtemp())][:2]
    ['01-introduction.ipynb', '02-basic-mechanics.ipynb']
    >>> [p.name for p in write_notebooks(tempfile.mkdtemp(), only={"column", "frames"})]
    ['04-column.ipynb', '14-frames.ipynb']
    """
    from .files import write_text

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    labels = book_labels()
    written = []
    for number, name in enumerate(CHAPTERS, 1):
        if only is not None and name not in only:
            continue
        path = directory / notebook_name(number, name)
        nb = notebook(chapter_text(name), name, labels)
        write_text(path, json.dumps(nb, indent=1, ensure_ascii=False) + "\n", "notebook")
        written.append(path)
    return written
