"""How the book's cells show what ``chain3dof_cli`` computes: derived expressions as display
mathematics in the memo's notation, labelled equations (through myst-nb's glue), and the CLI
run as a reader would run it.

Nothing here computes physics; every expression shown comes from the library.  The module
ships in the package as ``chain3dof_cli.book.showing`` (with the chapters), so the chapters
also run as plain notebooks (``chain3dof notebooks DIR``): outside a book's build, where
myst-nb's ``{glue:...}`` directives do not exist, :func:`glue` shows what it is given
instead of keeping it for the prose.
"""

import html
import re
import shlex
import subprocess
import sys

import sympy as sp
from IPython.display import HTML, Markdown, Math, display

from chain3dof_cli.memo import errata
from chain3dof_cli.memo import transcription as memo
from chain3dof_cli.symbolic import kinematics as kin
from chain3dof_cli.symbolic.notation import latex, memo_form


def in_book(start=None):
    """Whether the cell runs in a book's build: myst-nb is there and a ``_config.yml`` is in
    the working folder or above it (Jupyter Book runs each chapter in its own folder)."""
    from chain3dof_cli.scene.animation import book_root

    try:
        import myst_nb  # noqa: F401

        book_root(start)
    except (ImportError, FileNotFoundError):
        return False
    return True


def glue(name, value, display=True):
    """myst-nb's ``glue`` in a book's build; elsewhere (a notebook), where no ``{glue:...}``
    in the prose would show it, ``value`` is shown under the cell (text as ``name = value``)."""
    if in_book():
        from myst_nb import glue as myst_glue

        return myst_glue(name, value, display=display)
    show_it = globals()["display"]
    show_it(Markdown(f"*{name}* = {value}") if isinstance(value, str) else value)


#: Products the memo gathers a torque by: accelerations first, then products of rates.
_RATES = (*kin.theta_ddot, *kin.theta_dot)
_KEYS = [*kin.theta_ddot, *(kin.rate_product(j, k) for j, k in kin.RATE_PRODUCTS)]
#: About how many characters of mathematics fit on one line of the page.
_WIDTH = 52


def _visible(tex):
    """A rough count of the characters ``tex`` shows (commands and braces show nothing)."""
    tex = re.sub(r"\\(left|right|cdot|quad|,)", "", tex)
    tex = re.sub(r"\\frac\{([^{}]*)\}\{([^{}]*)\}", lambda m: max(m[1], m[2], key=len), tex)
    tex = re.sub(r"\\[a-zA-Z]+", "x", tex)
    return len(re.sub(r"[{}^_ ]", "", tex))


def _signed(tex):
    return tex if tex.startswith("-") else "+ " + tex


def _gathered_terms(expr, by):
    """``expr`` as the memo prints a torque: one term per acceleration and per product of
    rates (or per symbol of ``by``), coefficient in brackets, in the memo's order.  A group
    too long for one line is written out term by term."""
    expr = sp.expand(expr)
    if expr == 0 or not expr.has(*by):
        return None
    groups = {}
    for monomial, coefficient in sp.Poly(expr, *by).terms():
        key = sp.Mul(*(v ** n for v, n in zip(by, monomial)))
        groups[key] = groups.get(key, 0) + coefficient
    keys = _KEYS if by == _RATES else list(by)
    order = sorted(groups, key=lambda k: keys.index(k) if k in keys else len(keys))
    terms = []
    for key in order:
        coefficient = sp.factor_terms(groups[key])
        if coefficient == 0:
            continue
        tail = latex(key) if key != 1 else ""
        sign = ""
        if coefficient.could_extract_minus_sign():
            sign, coefficient = "-", -coefficient
        body = latex(coefficient)
        if _visible(body) > _WIDTH - 8:
            terms.extend(f"{latex(sp.expand(-t if sign else t))} {tail}".strip()
                         for t in sp.Add.make_args(sp.expand(coefficient)))
            continue
        if isinstance(coefficient, sp.Add):
            body = rf"\left({body}\right)"
        elif coefficient == 1:
            body = ""
        terms.append(f"{sign}{body} {tail}".strip())
    return terms


def _terms(expr, gather):
    """The addends of ``expr`` in LaTeX, gathered when asked (and possible)."""
    if gather:
        terms = _gathered_terms(expr, _RATES if gather is True else tuple(gather))
        if terms:
            return terms
    expr = sp.sympify(expr)
    if _visible(latex(expr)) <= _WIDTH:
        return [latex(expr)]
    if isinstance(expr, sp.Add):
        return [latex(arg) for arg in sp.Add.make_args(memo_form(expr))]
    sums = [f for f in sp.Mul.make_args(expr) if isinstance(f, sp.Add)]
    if isinstance(expr, sp.Mul) and len(sums) == 1:
        # a factor times a long sum, as the memo prints M_3[...]: break inside the bracket
        outside = latex(sp.Mul(*(f for f in sp.Mul.make_args(expr) if f is not sums[0])))
        inside = [latex(arg) for arg in sp.Add.make_args(memo_form(sums[0]))]
        inside[0] = rf"{'' if outside == '1' else outside} \Bigl[ {inside[0]}"
        inside[-1] = rf"{inside[-1]} \Bigr]"
        return inside
    return [latex(expr)]


def _lines(lhs, expr, gather):
    """Lines ``lhs &= ...``, ``&\\quad + ...`` of an aligned display, wrapped to the page."""
    if isinstance(expr, sp.MatrixBase) and expr.shape == (3, 1):
        # a vector: one equation per component along the memo's unit vectors i, j, k
        return [line for e, u in zip(expr, "ijk")
                for line in _lines(rf"{lhs} \cdot \mathbf{{{u}}}", e, gather)]
    if isinstance(expr, sp.MatrixBase):
        return [f"{lhs} &= {latex(expr)}"]
    parts = _terms(expr, gather)
    lines, current = [], ""
    for part in parts:
        piece = part if not current else f"{current} {_signed(part)}"
        if current and _visible(piece) > _WIDTH:
            lines.append(current)
            current = part
        else:
            current = piece
    lines.append(current)
    first, *rest = lines
    return [f"{lhs} &= {first}"] + [rf"&\quad {_signed(line)}" for line in rest]


def _display(lines):
    return Math(r"\begin{aligned}" + r" \\ ".join(lines) + r"\end{aligned}")


def equation(lhs, expr, gather=False):
    """``lhs = expr`` as display mathematics in the memo's notation, broken into lines that
    fit the page; ``expr`` may be a sympy expression, a vector (shown by its i, j, k
    components) or a matrix.  ``gather=True`` writes a torque or an energy as the memo does:
    one term per acceleration and per product of joint rates; ``gather`` may also be a tuple
    of symbols to gather by (the components of gravity, say)."""
    return _display(_lines(lhs, expr, gather))


def show(lhs, expr, gather=False):
    """Display ``lhs = expr`` at once (unnumbered)."""
    display(equation(lhs, expr, gather))


def label(name, lhs, expr, gather=False):
    """Keep ``lhs = expr`` under ``name`` for a numbered ``{glue:math}`` block in the prose."""
    glue(name, equation(lhs, expr, gather), display=False)


def label_steps(name, *pairs, gather=False):
    """Keep several aligned ``(lhs, expr)`` equations under ``name`` as one numbered block."""
    glue(name, _display([line for lhs, expr in pairs for line in _lines(lhs, expr, gather)]),
         display=False)


def steps(*pairs, gather=False):
    """Several ``(lhs, expr)`` equations aligned on their equals signs, in one display."""
    display(_display([line for lhs, expr in pairs for line in _lines(lhs, expr, gather)]))


def chain3dof(*args):
    """Run the ``chain3dof`` command of this Python (``python -m chain3dof_cli``), print the
    command line and what it printed."""
    args = [str(a) for a in args]
    result = subprocess.run([sys.executable, "-m", "chain3dof_cli", *args],
                            capture_output=True, text=True, timeout=120)
    print("$ chain3dof " + shlex.join(args))
    print(result.stdout + result.stderr, end="")
    if result.returncode not in (0, 2):
        raise RuntimeError(f"chain3dof exited with status {result.returncode}")
    return result


def note(markdown):
    """A paragraph of computed prose (numbers the library gives, in words)."""
    display(Markdown(markdown))


def _rate_terms(expr):
    """The nonzero coefficient of each product of joint rates in ``expr`` (accelerations set
    to 0), by the pair (j, k) of :data:`chain3dof_cli.symbolic.kinematics.RATE_PRODUCTS`."""
    expr = sp.expand(expr).subs({a: 0 for a in kin.theta_ddot})
    return {jk: c for jk, c in kin.by_rate_products(expr).items() if c != 0}


def cancellations(body):
    """Where the two parts of a body's Euler-Lagrange equation cancel: for each joint i, the
    terms (product of rates times coefficient) that d/dt dK/d(thetadot_i) and dK/d(theta_i)
    both contain and the torque T_i does not.  Returns [(i, from_ddt, from_dK), ...]."""
    el = body.euler_lagrange
    found = []
    for i in range(3):
        first, second = _rate_terms(el.ddt_dK_dthetadot[i]), _rate_terms(el.dK_dtheta[i])
        left = _rate_terms(body.motion[i])
        # From thetadot3^2 back to thetadot1^2, as the chapters have always listed them.
        for jk in sorted(set(first) & set(second), reverse=True):
            if jk not in left:
                product = kin.rate_product(*jk)
                found.append((i, first[jk] * product, second[jk] * product))
    return found


def show_cancellations(body, name):
    """Display :func:`cancellations` of ``body`` (whose torques are written ``T_{i name}``)."""
    rows = []
    for i, a, b in cancellations(body):
        rows.append(rf"T_{{{i + 1}{name}}}:\quad & {latex(a)}"
                    rf"\ \text{{from }} \tfrac{{d}}{{dt}}\tfrac{{\partial K}}"
                    rf"{{\partial \dot\theta_{{{i + 1}}}}}")
        rows.append(rf"& {latex(-b)}\ \text{{from }} -\tfrac{{\partial K}}"
                    rf"{{\partial \theta_{{{i + 1}}}}}\text{{: they cancel}}")
    display(Math(r"\begin{aligned}" + r"\\".join(rows or [r"\text{none}"]) + r"\end{aligned}"))


# --- The memo's printed equations beside the derivation ---------------------------------

_BOX = "border-left: 4px solid {colour}; padding: 0.1em 0.9em; margin: 1em 0;"
_BADGE = ("background: {colour}; color: white; padding: 0.05em 0.45em; border-radius: 3px; "
          "font-weight: 600;")
AGREES, DIFFERS = "#2e7d32", "#c62828"


def erratum_anchor(id):
    """The HTML id of the erratum of the memo equation ``id`` in the errata chapter."""
    return "erratum-" + id.replace(".", "-")


def erratum_number(id):
    """The erratum's number in the errata chapter (its place in the memo's order)."""
    return [e.id for e in errata.ERRATA].index(id) + 1


def _math_block(lhs, expr):
    lines = _lines(lhs, expr, False)
    return ('<div class="math notranslate nohighlight">\\[\\begin{aligned}'
            + html.escape(r" \\ ".join(lines)) + "\\end{aligned}\\]</div>")


def _badge(text, colour):
    return f'<span style="{_BADGE.format(colour=colour)}">{text}</span>'


def _selected(selectors):
    chosen = []
    for selector in selectors:
        # an exact id, or else every id that starts with the selector, in the memo's order
        matches = ([memo.BY_ID[selector]] if selector in memo.BY_ID else
                   [e for e in memo.EQUATIONS if e.id.startswith(selector)])
        if not matches:
            raise KeyError(f"no memo equation matches {selector!r}")
        chosen.extend(m for m in matches if m not in chosen)
    return chosen


def memo_verdicts(*selectors):
    """Show the memo's printed forms of the equations ``selectors`` name (ids, or prefixes
    of ids), each with its verdict against the derivation, computed now: "agrees",
    or "differs" with a link to its erratum."""
    rows, verdicts = [], []
    for eq in _selected(selectors):
        agrees = memo.agrees(eq.value, eq.derived)
        verdicts.append(agrees)
        if agrees:
            verdict = f"{_badge('agrees', AGREES)} with the derivation."
        else:
            n = erratum_number(eq.id)
            e = errata.BY_ID[eq.id]
            verdict = (f"{_badge('differs', DIFFERS)} from the derivation, a {e.kind}: "
                       f"{html.escape(e.why)}. "
                       f'<a href="verification.html#{erratum_anchor(eq.id)}">Erratum {n}</a>.')
        reading = (f"<br><small>Read as: {html.escape(eq.reading)}.</small>"
                   if eq.reading else "")
        rows.append(f"{_math_block(eq.label, eq.printed)}<p>{verdict}{reading}</p>")
    sections = sorted({eq.section for eq in _selected(selectors)})
    head = ("<p><b>As the memo prints it</b> (“" + html.escape("”, “".join(sections))
            + "”):</p>")
    colour = AGREES if all(verdicts) else DIFFERS
    display(HTML(f'<div class="memo-check" style="{_BOX.format(colour=colour)}">{head}'
                 + "".join(rows) + "</div>"))


def show_erratum(erratum):
    """One erratum in full for the errata chapter: the printed form, the amended form, their
    difference, the reason and the argument, and the check that the amended form is the
    derivation's, computed now."""
    eq = erratum.equation
    n = erratum_number(erratum.id)
    correct_agrees = memo.agrees(erratum.correct.doit(), erratum.derived)
    printed_agrees = memo.agrees(eq.value, eq.derived)
    device = "device with offsets" if eq.quantity.device == "offsets" else "device without offsets"
    parts = [
        f'<p id="{erratum_anchor(erratum.id)}"><b>Erratum {n}.</b> '
        f"“{html.escape(eq.section)}”, {device}; {_badge(erratum.kind, DIFFERS)}</p>",
        "<p>Printed:</p>", _math_block(eq.label, eq.printed),
        "<p>Should read:</p>", _math_block(eq.label, erratum.correct),
        "<p>Printed minus correct:</p>", _math_block(r"\Delta", erratum.difference),
        f"<p>{html.escape(erratum.why)}.</p>",
    ]
    if erratum.argument:
        parts.append(f"<p><i>Argument:</i> {html.escape(erratum.argument)}</p>")
    parts.append(
        f"<p>Checked now: the printed form {'agrees' if printed_agrees else 'differs'}; the "
        f"corrected form {_badge('agrees', AGREES) if correct_agrees else _badge('differs', DIFFERS)}"
        " with the derivation.</p>")
    display(HTML(f'<div style="{_BOX.format(colour=DIFFERS)}">' + "".join(parts) + "</div>"))
