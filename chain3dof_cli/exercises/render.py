r"""Showing the bank's Markdown: as plain Unicode text for the terminal, as HTML (math left for
MathJax) for the notebook and the static site.

>>> plain(r"$\frac12 m_2\ell_2^2\dot\theta_1^2$ and $s_{23}$")
'½ m₂ℓ₂²θ̇₁² and s₂₃'
>>> plain(r"$K_2 = \frac{m_2}{2\ell_2}\int_0^{\ell_2} v^2(s)\,ds$, `chain3dof torques`")
'K₂ = m₂/(2ℓ₂) ∫₀^ℓ₂ v²(s) ds, chain3dof torques'
"""

import html
import re

_SYMBOLS = {
    "theta": "θ", "delta": "δ", "ell": "ℓ", "pi": "π", "tau": "τ", "partial": "∂",
    "int": "∫", "sum": "Σ", "to": " → ", "cdot": "·", "dots": "…", "ldots": "…",
    "propto": " ∝ ", "sin": " sin ", "cos": " cos ", "tan": " tan ", "prime": "′", "approx": " ≈ ",
    "times": " × ", "leq": " ≤ ", "geq": " ≥ ", "neq": " ≠ ", "omega": "ω", "alpha": "α", "mu": "μ",
    "perp": "⊥", "quad": " ", "qquad": " ", "left": "", "right": "", "displaystyle": "",
    "rho": "ρ", "le": " ≤ ", "ge": " ≥ ", "ne": " ≠ ", "Delta": "Δ",
}
_SPACES = {",": " ", ";": " ", "!": "", " ": " "}
_SUB = str.maketrans("0123456789+-=()aehijklmnoprstuvx", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓ")
_SUP = str.maketrans("0123456789+-=()ni", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁿⁱ")
_SUB_OK, _SUP_OK = set("0123456789+-=()aehijklmnoprstuvx"), set("0123456789+-=()ni")
_FRACTIONS = {"12": "½", "13": "⅓", "23": "⅔", "14": "¼", "34": "¾", "16": "⅙", "18": "⅛"}
_ACCENTS = {"dot": "\u0307", "ddot": "\u0308", "hat": "\u0302", "bar": "\u0304"}
#: Commands whose argument is written as it is, in any typeface.
_TYPEFACES = ("mathbf", "mathrm", "text", "operatorname", "boldsymbol")


def _group(text, i):
    """(the argument starting at ``text[i]``: a {group}, a command or one character, end)."""
    while i < len(text) and text[i] == " ":
        i += 1
    if i >= len(text):
        return "", i
    if text[i] == "{":
        depth, j = 0, i
        while j < len(text):
            depth += {"{": 1, "}": -1}.get(text[j], 0)
            if depth == 0:
                return text[i + 1:j], j + 1
            j += 1
        return text[i + 1:], len(text)
    if text[i] == "\\":
        match = re.match(r"\\([A-Za-z]+|.)", text[i:])
        return match.group(0), i + len(match.group(0))
    return text[i], i + 1


def _script(body, table, allowed, mark):
    if body and set(body) <= allowed:
        return body.translate(table)
    if body and set(body) <= {"′"}:
        return body.translate(table)
    return f"{mark}{body}" if _atom(body) else f"{mark}({body})"


_SCRIPTS = "\u0300-\u036f\u2080-\u209c\u00b2\u00b3\u00b9\u2070-\u207f\u1d62-\u1d6a\u2c7c"


def _atom(text):
    """One number, or one letter with its accents and scripts: needs no brackets."""
    return re.fullmatch(rf"\d+|[A-Za-z]{{1,2}}|[A-Za-zθδℓπτ∂ωαμ][{_SCRIPTS}]*", text) is not None


def _matrix(body):
    """A matrix environment's rows (``\\``) and cells (``&``) as text: a column as the
    vector ``(a, b, c)``, anything wider as ``[a, b; c, d]``."""
    rows = [[tex_text(cell).strip() for cell in row.split("&")]
            for row in re.split(r"\\\\", body) if row.strip()]
    if all(len(row) == 1 for row in rows):
        return "(" + ", ".join(row[0] for row in rows) + ")"
    return "[" + "; ".join(", ".join(row) for row in rows) + "]"


#: Every TeX command :func:`tex_text` writes as text (the rest would show by name).
KNOWN_COMMANDS = frozenset({*_SYMBOLS, *_ACCENTS, *_SPACES, *_TYPEFACES, "frac", "begin",
                            "end"})


def tex_text(tex):
    """One TeX formula as Unicode text: greek letters, dotted rates, sub- and superscripts,
    vulgar fractions, ∫ and Σ.

    Link 2's kinetic energy about the column (memo, "The second link"), and an offset:

    >>> tex_text(r"\\frac{1}{2} m_2 \\ell_2^2 \\dot\\theta_1^2"), tex_text(r"\\delta_2 = 0.12")
    ('½ m₂ ℓ₂² θ̇₁²', 'δ₂ = 0.12')

    A particle of link 2 (memo, "The second link") and a bound:

    >>> tex_text(r"\\begin{pmatrix} c_1 s_2 s \\\\ s_1 s_2 s \\\\ c_2 s \\end{pmatrix}")
    '(c₁ s₂ s, s₁ s₂ s, c₂ s)'
    >>> tex_text(r"-\\ell_2/4 \\le s \\le 3\\ell_2/4")
    '-ℓ₂/4 ≤ s ≤ 3ℓ₂/4'
    """
    out, i = [], 0
    while i < len(tex):
        char = tex[i]
        if char == "\\":
            # spaces that end a control word before a letter join, as TeX sets them
            match = re.match(r"\\([A-Za-z]+(?: +(?=[A-Za-z\\]))?|.)", tex[i:])
            name, i = match.group(1).rstrip(" ") or " ", i + len(match.group(0))
            if name == "begin":
                environment, i = _group(tex, i)
                closing = rf"\end{{{environment}}}"
                end = tex.find(closing, i)
                end = len(tex) if end < 0 else end
                out.append(_matrix(tex[i:end]))
                i = end + len(closing)
                continue
            if name == "frac":
                top, i = _group(tex, i)
                bottom, i = _group(tex, i)
                if top + bottom in _FRACTIONS:
                    out.append(_FRACTIONS[top + bottom])
                    continue
                top, bottom = tex_text(top), tex_text(bottom)
                out.append(f"{top if _atom(top) else f'({top})'}/"
                           f"{bottom if _atom(bottom) else f'({bottom})'} ")
            elif name in _ACCENTS:
                body, i = _group(tex, i)
                body = tex_text(body)
                out.append(body[:1] + _ACCENTS[name] + body[1:])
            elif name in _TYPEFACES:
                body, i = _group(tex, i)
                out.append(tex_text(body))
            elif name in _SPACES:
                out.append(_SPACES[name])
            else:
                out.append(_SYMBOLS.get(name, name))
        elif char in "_^":
            body, i = _group(tex, i + 1)
            body = tex_text(body)
            out.append(_script(body, _SUB, _SUB_OK, "_") if char == "_"
                       else _script(body, _SUP, _SUP_OK, "^"))
        elif char in "{}":
            i += 1
        else:
            out.append(char)
            i += 1
    text = re.sub(r"(?<=[\w)])(?=[∫Σ])", " ", "".join(out))
    text = re.sub(r"\b(sin|cos|tan) ([⁰¹²³⁴⁵⁶⁷⁸⁹⁻]+)", r"\1\2 ", text)
    text = re.sub(r"  +", " ", text)      # a spaced symbol (" ≤ ") between spaces
    return re.sub(r" +(?=[)\],.;:])|(?<=[(\[]) +", "", text)


def plain(text):
    """Markdown with TeX as readable terminal text (Unicode: θ̇₁, ½, ∫), code spans as their
    text.

    >>> plain(r"The `offsets-loaded` arm ($M_3 = 2$ kg) is at $\\theta = (0, 90, 60)°$")
    'The offsets-loaded arm (M₃ = 2 kg) is at θ = (0, 90, 60)°'
    """
    parts = re.split(r"(\$\$.+?\$\$|\$[^$]+\$)", text, flags=re.DOTALL)
    shown = [tex_text(p.strip("$")) if p.startswith("$") else p.replace("`", "")
             for p in parts]
    return re.sub(r"[ \t]+", " ", "".join(shown)).strip()


def _markdown():
    from markdown_it import MarkdownIt
    from mdit_py_plugins.dollarmath import dollarmath_plugin

    md = MarkdownIt("commonmark").use(dollarmath_plugin, double_inline=True)
    # Math as Sphinx writes it, so the book's MathJax (and the notebook's) typesets it.
    md.add_render_rule("math_inline", lambda self, tokens, idx, options, env:
                       f'<span class="math notranslate nohighlight">\\({html.escape(tokens[idx].content)}\\)</span>')
    md.add_render_rule("math_block", lambda self, tokens, idx, options, env:
                       f'<div class="math notranslate nohighlight">\\[{html.escape(tokens[idx].content)}\\]</div>')
    # $$...$$ inside a paragraph (a worked solution's displayed step): display math that
    # stays inside the paragraph's HTML
    md.add_render_rule("math_inline_double", lambda self, tokens, idx, options, env:
                       f'<span class="math notranslate nohighlight">\\[{html.escape(tokens[idx].content)}\\]</span>')
    return md


_MD = None


def to_html(markdown):
    """HTML of a prompt or hint; math stays TeX inside ``class="math"`` for MathJax.

    >>> print(to_html("Give $T_2$ in **N m**."))
    <p>Give <span class="math notranslate nohighlight">\\(T_2\\)</span> in <strong>N m</strong>.</p>
    """
    global _MD
    if _MD is None:
        _MD = _markdown()
    return _MD.render(markdown).strip()


def inline_html(markdown):
    """HTML of a one-line text (feedback, an option) without the surrounding paragraph.

    >>> print(inline_html(r"$\\delta_2 = 0.12$ m is **missing**"))
    <span class="math notranslate nohighlight">\\(\\delta_2 = 0.12\\)</span> m is <strong>missing</strong>
    """
    rendered = to_html(markdown)
    if rendered.startswith("<p>") and rendered.endswith("</p>") and rendered.count("<p>") == 1:
        return rendered[3:-4]
    return rendered


def answer_text(inst):
    """What the page reveals after an attempt (:func:`~.web.revealed`) and ``chain3dof
    exercises solution`` prints first, as Markdown: a number (or list) to 4 significant digits
    with its unit, a choice as the right option's text; None for an expression.

    >>> from chain3dof_cli.exercises.bank import instance
    >>> answer_text(instance("column-torque-number")), answer_text(instance("link2-own-inertia"))
    ('0.1571 N m', None)
    """
    ex = inst.exercise
    if ex.kind == "choice":
        return dict(inst.options)[inst.expected]
    values = inst.expected if ex.kind == "vector" else (inst.expected,)
    if not all(isinstance(v, float) for v in values):
        return None
    shown = ", ".join(f"{v:.4g}" for v in values)
    if ex.kind == "vector":
        shown = f"[{shown}]"
    return shown + (f" {ex.unit}" if ex.unit else "")


def solution_html(exercise_id, seed=None):
    """An exercise's worked solution as HTML (math left for MathJax), its equations computed
    by the package (:mod:`.solutions`) and the numbers it quotes those of ``seed`` (None: the
    book's), or "" when the bank gives none.

    >>> html = solution_html("link2-own-inertia")
    >>> html.startswith("<p>Link 2's kinetic energy is <span class=\\"math"), "{{" in html
    (True, False)
    >>> "m_1 = 10" in solution_html("column-torque-number", "ada42")
    True
    """
    from .solutions import solution_markdown

    text = solution_markdown(exercise_id, seed)
    return to_html(text) if text else ""


def prompt_markdown(exercise_id, seed=None):
    """The Markdown a notebook shows for one exercise (with the numbers of ``seed``).

    Student ``ada``'s numbers on the memo's first device with its load:

    >>> text = prompt_markdown("torques-vector", "ada").splitlines()
    >>> print("\\n".join(text[:3] + text[-3:]))
    **All three torques** (`torques-vector`, chapter 10)
    <BLANKLINE>
    The `offsets-loaded` arm ($M_3 = 2$ kg) is at $\\theta = (0, 90, 0)°$,
    Unit: N m.
    <BLANKLINE>
    Check with `check("torques-vector", answer, seed='ada')`.
    """
    from .bank import instance

    inst = instance(exercise_id, seed)
    ex = inst.exercise
    lines = [f"**{ex.title}** (`{ex.id}`, chapter {ex.chapter})", "", inst.prompt]
    lines += [f"- ({chr(ord('a') + i)}) {text}" for i, (_key, text) in enumerate(inst.options)]
    if ex.unit:
        lines += ["", f"Unit: {ex.unit}."]
    seed_part = f", seed={seed!r}" if seed is not None else ""
    lines += ["", f'Check with `check("{ex.id}", answer{seed_part})`.']
    return "\n".join(lines)


def show(exercise_id, seed=None):
    """Display an exercise in a notebook: ``show("column-torque-number", seed="ada42")``.

    >>> show("torques-vector", "ada").data.splitlines()[0]
    '**All three torques** (`torques-vector`, chapter 10)'
    """
    from IPython.display import Markdown

    return Markdown(prompt_markdown(exercise_id, seed))
