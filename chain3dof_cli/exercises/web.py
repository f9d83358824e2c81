"""The static site's answer boxes: everything the browser needs, computed here at build time.

The page checks without the expected expression: it holds, at a few rational points fixed
by the exercise, the exact values ("p/q") of every name a student may type and
of the expected answer, so the browser decides exactly as :mod:`.exact` does (BigInt
fractions); and at the float sample points the Python checker uses, the expected values and
those of each known mistake (for the feedback).  The browser reads the student's text with a
hardened math.js parser (``chain3dof_cli/exercises/assets/exercises.js``) and walks it itself.  Numbers carry
their value, tolerance and unit spellings; choices their options; every widget the one table
of feedback texts (:mod:`.messages`).  The points are public, so this is a practice check:
``chain3dof grade`` draws its points from each answer.

>>> html = exercise_widgets(chapter=4).data
>>> "c3-exercise" in html and "R**2" not in html
True
"""

import html as html_escape
import json
import math
import shutil
from pathlib import Path

from . import exact, parsing
from .bank import exercises, instance
from .checking import (POINT_AGREEMENT, expression_names, sample_points, values_at)
from .messages import MESSAGES, say
from .personal import personal_data
from .quantities import UNITS
from .render import answer_text, inline_html, solution_html, to_html

#: The widget's script and style: package data, shipped in the wheel.
ASSETS = Path(__file__).with_name("assets")
#: Where ``npm ci`` puts the one pinned math.js (package.json), below a folder.
MATHJS = Path("node_modules", "mathjs", "lib", "browser", "math.js")
#: The generated page kernel (``make generate``): window.chain3dof, for per-student numbers.
KERNEL = Path(__file__).parents[1] / "kernels" / "generated.js"


def find_mathjs(start=None):
    """The local math.js the answer boxes evaluate with: ``node_modules`` of ``start`` (default:
    the working directory) or of a folder above it.  Only the book's build and the standalone
    page need it; checking and grading never do.

    >>> find_mathjs().name
    'math.js'
    """
    here = Path(start or Path.cwd()).resolve()
    for folder in (here, *here.parents):
        if (folder / MATHJS).is_file():
            return folder / MATHJS
    raise FileNotFoundError(f"math.js is missing: no {MATHJS} in {here} or above "
                            "(run `npm ci` in the repository, or `make book`)")


def _typed_values(typed, point):
    """Every name a student may type (aliases, shorthands) -> its value at a point."""
    out = {}
    for name, canonical in typed.items():
        if canonical in parsing.SHORTHANDS:
            fn, angles = parsing.SHORTHANDS[canonical]
            out[name] = getattr(math, fn)(sum(point[a] for a in angles))
        else:
            out[name] = point[canonical]
    return out


def _used(typed):
    """Typed name -> the canonical names it stands for (a shorthand: its angles)."""
    return {name: list(parsing.SHORTHANDS[c][1]) if c in parsing.SHORTHANDS else [c]
            for name, c in typed.items()}


def _fraction(x):
    return f"{x.numerator}/{x.denominator}"


def exact_data(inst, names, components):
    """Rational points (fixed by the exercise) with the exact expected values there, for the
    page's own exact check (BigInt fractions): the values of the names, each angle's exact
    (cos, sin), and each component's value, as "p/q" strings.

    Link 2's gravity torque, -m2 g l2 sin(theta2) / 2: at each point the expected value is
    exactly that product of the point's fractions, and (cos, sin) of theta2 lie exactly on
    the unit circle:

    >>> from fractions import Fraction
    >>> inst = instance("link2-gravity-torque")
    >>> inst.expected
    -g*l2*m2*sin(theta2)/2
    >>> data = exact_data(inst, {"m2", "g", "l2", "theta2"}, (inst.expected,))
    >>> point = data["points"][0]
    >>> v = {name: Fraction(text) for name, text in point["values"].items()}
    >>> cos, sin = map(Fraction, point["turns"]["theta2"])
    >>> len(data["points"]), cos**2 + sin**2 == 1
    (5, True)
    >>> Fraction(data["expected"][0][0]) == -v["m2"] * v["g"] * v["l2"] * sin / 2
    True
    """
    import hashlib
    import random

    rng = random.Random(hashlib.sha256(f"{inst.exercise.id}\x00{inst.seed}\x00page".encode())
                        .digest())
    trees = [exact.expected_tree(e) for e in components]
    points, expected = [], [[] for _ in trees]
    while len(points) < exact.POINTS:
        point = exact.draw_point(rng, set(names) | {"pi"})
        try:
            values = [exact.value(t, point) for t in trees]
        except exact.Undefined:
            continue
        points.append({"values": {k: _fraction(v) for k, v in point.values.items()},
                       "turns": {k: [_fraction(c), _fraction(s)]
                                 for k, (c, s) in point.turns.items()}})
        for column, v in zip(expected, values):
            column.append(_fraction(v))
    return {"points": points, "expected": expected, "bits": exact.MAX_BITS,
            "multiple": exact.MAX_MULTIPLE, "root": exact.MAX_ROOT}


def widget_data(exercise_id, seed=None):
    """The JSON-ready description of one answer box (no expected expression in it).

    A number: the column (10 kg, R = 0.1 m) spun up at 180 deg/s^2 needs 0.157 N m, within
    0.5 %; the thin shell's twice that and the degrees slip's 9 are known mistakes:

    >>> data = widget_data("column-torque-number")
    >>> data["kind"], round(data["expected"], 4), data["unit"], data["relative"]
    ('number', 0.1571, 'N m', 0.005)
    >>> [round(m["value"], 4) for m in data["mistakes"]]
    [0.3142, 9.0]

    An expression carries values at sample points, never the expression:

    >>> data = widget_data("link2-gravity-torque")
    >>> data["symbolic"], data["depends"], len(data["scope"]), "sin(theta2)" in str(data)
    (True, ['g', 'l2', 'm2', 'theta2'], 8, False)
    """
    inst = instance(exercise_id, seed)
    ex = inst.exercise
    data = {"id": ex.id, "kind": ex.kind, "chapter": ex.chapter,
            "limits": {"length": parsing.MAX_LENGTH, "depth": parsing.MAX_DEPTH,
                       "nodes": parsing.MAX_NODES, "exponent": parsing.MAX_EXPONENT},
            "functions": list(parsing.FUNCTIONS), "messages": MESSAGES,
            "patterns": {"forbidden": parsing.FORBIDDEN, "decimal_comma": parsing.DECIMAL_COMMA},
            "vocabulary": sorted({*parsing.ALIASES, *parsing.SHORTHANDS}),
            "hints": [inline_html(h) for h in ex.hints], "personal": personal_data(inst),
            # shown on request after an attempt: the value or option (None for an
            # expression) and the worked solution
            "solution": revealed(inst), "worked": solution_html(ex.id, inst.seed)}
    feedback = [inline_html(fb) for fb, _wrong in inst.mistakes]
    wrongs = [wrong for _fb, wrong in inst.mistakes]
    if ex.kind == "choice":
        data["options"] = [{"key": k, "html": inline_html(t)} for k, t in inst.options]
        data["expected"] = inst.expected
        data["mistakes"] = [{"key": w, "feedback": f} for w, f in zip(wrongs, feedback)]
        return data
    symbolic = ex.kind == "expression" or (
        ex.kind == "vector" and not isinstance(inst.expected[0], float))
    if symbolic:
        components = inst.expected if ex.kind == "vector" else (inst.expected,)
        names = set(ex.symbols).union(*(expression_names(e) for e in components))
        points = sample_points(inst, names)
        typed = parsing.names_for(ex.symbols)
        data.update(symbolic=True, agreement=POINT_AGREEMENT,
                    scope=[_typed_values(typed, p) for p in points], used=_used(typed),
                    depends=sorted(set().union(*(expression_names(e) for e in components))),
                    expected=[values_at(e, points) for e in components],
                    canonical=typed, shorthands={k: v for k, v in parsing.SHORTHANDS.items()
                                                 if k in typed},
                    exact=exact_data(inst, names, components))
        data["mistakes"] = [
            {"values": [values_at(e, points) for e in (w if ex.kind == "vector" else (w,))],
             "feedback": f} for w, f in zip(wrongs, feedback)]
        return data
    data.update(symbolic=False, unit=ex.unit, units=UNITS.get(ex.unit, {}),
                relative=ex.relative, absolute=ex.absolute,
                expected=list(inst.expected) if ex.kind == "vector" else inst.expected)
    data["mistakes"] = [{"value": list(w) if ex.kind == "vector" else w, "feedback": f}
                        for w, f in zip(wrongs, feedback)]
    return data


def revealed(inst):
    """The answer the page may show on request after an attempt, as HTML, or None: a number
    (or list of numbers) as the value the library computes, with its unit, a choice as the
    right option.  An expression's answer is shown only inside its worked solution
    (``worked``, :func:`~.render.solution_html`), revealed after an attempt too.

    >>> revealed(instance("column-torque-number"))
    'the value computed by chain3dof_cli: <strong>0.1571 N m</strong>'
    """
    text = answer_text(inst)
    if text is None:
        return None
    if inst.exercise.kind == "choice":
        return say("reveal_option", option=inline_html(text))
    return say("reveal_value", value=html_escape.escape(text))


def widget_html(exercise_id, number=None, seed=None):
    """One exercise: its title, prompt (math for MathJax), answer box and embedded data.

    >>> box = widget_html("column-torque-number", "4.3")
    >>> box[:97]
    '<div class="c3-exercise" id="exercise-column-torque-number" data-exercise="column-torque-number">'
    >>> "<strong>Exercise 4.3</strong> Spinning up the column" in box
    True
    >>> 'placeholder="a number in N m"' in box
    True
    """
    inst = instance(exercise_id, seed)
    ex = inst.exercise
    # allow_nan=False: a value the browser's JSON cannot read fails the build, not the page
    data = widget_data(exercise_id, seed)
    payload = json.dumps(data, separators=(",", ":"), allow_nan=False)
    payload = payload.replace("<", "\\u003c")  # nothing in the data can close the script
    label = f"Exercise {number}" if number else "Exercise"
    esc = html_escape.escape
    if ex.kind == "choice":
        entry = "".join(
            f'<label class="c3-option"><input type="radio" name="c3-{esc(ex.id)}" '
            f'value="{esc(key)}"> {inline_html(text)}</label>' for key, text in inst.options)
    else:
        placeholder = {"number": f"a number{f' in {ex.unit}' if ex.unit else ''}",
                       "vector": "[x, y, z]" + (f" in {ex.unit}" if ex.unit else ""),
                       "expression": "an expression, e.g. m2*l2^2*s2/3"}[ex.kind]
        entry = (f'<input class="c3-answer" type="text" maxlength="{parsing.MAX_LENGTH}" '
                 f'autocomplete="off" spellcheck="false" aria-label="answer to {esc(ex.id)}" '
                 f'placeholder="{esc(placeholder)}">')
    return (
        f'<div class="c3-exercise" id="exercise-{esc(ex.id)}" data-exercise="{esc(ex.id)}">'
        f'<div class="c3-title"><strong>{esc(label)}</strong> {esc(ex.title)} '
        f'<code class="c3-id">{esc(ex.id)}</code> <span class="c3-status"></span></div>'
        f'<div class="c3-prompt">{to_html(inst.prompt)}</div>'
        + ('<p class="c3-seed-note" hidden></p>' if data.get("personal") else '') +
        f'<form class="c3-form" autocomplete="off">{entry}'
        f'<button type="submit" class="c3-check">Check</button></form>'
        + ('' if ex.kind == "choice" else
           '<div class="c3-preview" aria-live="polite" hidden></div>') +
        f'<div class="c3-feedback" aria-live="polite"></div>'
        + ('<div class="c3-reveal-area"><button type="button" class="c3-reveal" hidden>'
           f'{"Show the worked solution" if data.get("worked") else "Show the answer"}'
           '</button><div class="c3-solution" hidden></div></div>'
           if data.get("solution") or data.get("worked") else '') +
        f'<script type="application/json" class="c3-data">{payload}</script></div>')


#: What every chapter's exercises say first: how to answer, and where else to check.
HOW_TO = to_html(
    "Type an answer in a box and press *Check*. The check runs in your browser: the page "
    "checks with the values of the right answer at a few sample points, shows the worked "
    "solution (and so the answer) only after an attempt, and remembers your best answer to "
    "each exercise in this browser only. Type your name or student id as your *seed* for "
    "numbers of your own (the exercises this page can compute change to yours). Expressions use "
    "the names the prompts give (`theta2`, `thetadot1`, `l2`, `m2` ...), the memo's "
    "shorthands (`s2`, `c23`), `sin(...)`, `cos(...)`, and `^` or `**` for powers; write "
    "fractions (`1/3`), not decimals (`0.3333`). In a notebook, "
    "`from chain3dof_cli.exercises import check` and `check(\"ID\", \"answer\")`; in a "
    "terminal, `chain3dof check ID \"answer\"`, with `--seed` and your student id for numbers "
    "of your own (`chain3dof exercises show ID --seed ...` prints them).\n\n"
    "This page is a practice check: its sample points are public, so an answer made to fit "
    "them could pass here. Graded work goes through `chain3dof grade`, which decides every "
    "answer exactly at points drawn from the answer itself: *Download my answers* saves your "
    "best answers (from every chapter you worked in this browser) as the file your teacher "
    "grades.").replace("<p>", '<p class="c3-how">')

#: One seed box per page: a student's name or id, remembered in this browser, gives every
#: exercise the page can compute (:mod:`.personal`) that student's own numbers.
SEED = (
    '<div class="c3-seed-area"><label>Your seed (your name or student id, for numbers of '
    'your own) <input class="c3-seed" type="text" maxlength="200" autocomplete="off" '
    'spellcheck="false"></label> <button type="button" class="c3-seed-use">Use</button> '
    '<span class="c3-seed-status" aria-live="polite"></span></div>')

#: The name box and the button that writes the answers file ``chain3dof grade`` reads.
DOWNLOAD = (
    '<div class="c3-download-area"><label>Your name <input class="c3-name" type="text" '
    'maxlength="200" autocomplete="name"></label> '
    '<button type="button" class="c3-download">Download my answers</button></div>')


def widgets_html(chapter=None, ids=None):
    """The answer boxes of a chapter (or of the given ids), numbered chapter.n, after the
    how-to and before the progress line and the download button.

    >>> boxes = widgets_html(ids=["column-torque-number", "column-energy-height"])
    >>> boxes.count('class="c3-exercise"'), "Exercise 4.1" in boxes, "Exercise 4.2" in boxes
    (2, True, True)
    >>> "Download my answers" in boxes
    True
    """
    chosen = [e.id for e in exercises(chapter)] if ids is None else list(ids)
    if not chosen:
        raise ValueError(f"no exercises in chapter {chapter}")
    numbered = [(f"{instance(i).exercise.chapter}.{n}", i) for n, i in enumerate(chosen, 1)]
    return ('<div class="c3-exercises">' + HOW_TO + SEED
            + "".join(widget_html(i, number) for number, i in numbered)
            + '<p class="c3-progress"></p>' + DOWNLOAD + '</div>')


def exercise_widgets(chapter=None, ids=None):
    """IPython HTML with the answer boxes of a chapter (or of the given ids), for a book cell.
    The book serves ``math.js`` and ``exercises.js`` on every page (its ``_config.yml``).

    >>> cell = exercise_widgets(chapter=4)
    >>> cell.data.count('class="c3-exercise"'), 'id="exercise-column-T11"' in cell.data
    (4, True)
    """
    from IPython.display import HTML

    return HTML(widgets_html(chapter, ids))


def copy_assets(directory, mathjs=None):
    """Put exercises.js, exercises.css and the one local math.js (``mathjs``, default
    :func:`find_mathjs`) into ``directory``.

    >>> import tempfile
    >>> folder = Path(tempfile.mkdtemp(), "_static")
    >>> copy_assets(folder)
    >>> sorted(path.name for path in folder.iterdir())
    ['exercises.css', 'exercises.js', 'math.js']
    """
    directory = Path(directory)
    sources = (Path(mathjs) if mathjs else find_mathjs(), ASSETS / "exercises.js",
               ASSETS / "exercises.css")
    directory.mkdir(parents=True, exist_ok=True)
    for source in sources:
        shutil.copyfile(source, directory / source.name)


def standalone_page(directory, chapter=None, ids=None, title="chain3dof exercises"):
    """Write a self-contained page (index.html plus its scripts) of answer boxes, for trying the
    widget without the book; returns the page's path.

    >>> import tempfile
    >>> page = standalone_page(Path(tempfile.mkdtemp(), "try"), ids=["column-torque-number"])
    >>> page.name, sorted(path.name for path in page.parent.iterdir())
    ('index.html', ['chain3dof.js', 'exercises.css', 'exercises.js', 'index.html', 'math.js'])
    >>> text = page.read_text()
    >>> '<script src="math.js"></script>' in text, text.count('class="c3-exercise"')
    (True, 1)
    """
    directory = Path(directory)
    copy_assets(directory)
    # the page kernel the book serves as chain3dof.js (book/_ext/explorer.py): per-student numbers
    shutil.copyfile(KERNEL, directory / "chain3dof.js")
    page = directory / "index.html"
    page.write_text(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
        f"<title>{html_escape.escape(title)}</title>"
        '<link rel="stylesheet" href="exercises.css">'
        '<script src="math.js"></script><script src="chain3dof.js"></script>'
        '<script src="exercises.js"></script>'
        f"</head><body><h1>{html_escape.escape(title)}</h1>{widgets_html(chapter, ids)}"
        "</body></html>\n", encoding="utf-8")
    return page
