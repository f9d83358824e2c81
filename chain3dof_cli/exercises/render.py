r"""Showing the bank's Markdown: as plain text for the terminal, as HTML (math left for
MathJax) for the notebook and the static site.

>>> plain(r"$\frac12 m_2\ell_2^2\dot\theta_1^2$ and $s_{23}$")
'(1/2) m2 l2^2 thetadot1^2 and s23'
"""

import html
import re

_PLAIN = [
    (r"\\left|\\right|\\,|\\;|\\!|\\quad", " "),
    (r"\\frac12", "(1/2)"), (r"\\frac13", "(1/3)"), (r"\\frac14", "(1/4)"),
    (r"\\frac\{([^{}]*)\}\{([^{}]*)\}", r"(\1)/(\2)"),
    (r"\\ddot\{?\\theta\}?_\{?(\d+)\}?", r" thetaddot\1"),
    (r"\\dot\{?\\theta\}?_\{?(\d+)\}?", r" thetadot\1"),
    (r"\\theta_\{?(\d+)\}?", r" theta\1"), (r"\\ell_\{?(\d+)\}?", r" l\1"),
    (r"\\delta_\{?(\d+)\}?", r" delta\1"), (r"\\ell", "l"), (r"\\theta", "theta"),
    (r"\\delta", "delta"), (r"\\partial", "d"), (r"\\cdot", "."), (r"\\pi", "pi"),
    (r"\\sin", "sin"), (r"\\cos", "cos"), (r"\\int", "integral "), (r"\\sum", "sum "),
    (r"\\to", "->"), (r"\\propto", "~"), (r"\\mathbf\{([^{}]*)\}", r"\1"), (r"\\dots", "..."),
    (r"([A-Za-z])_\{([^{}]*)\}", r"\1\2"), (r"([A-Za-z])_(\w)", r"\1\2"),
    (r"\$", ""), (r"`", ""), (r"\\", ""), (r"[{}]", ""), (r"  +", " "), (r"\( ", "("), (r" \)", ")"),
]


def plain(text):
    """Markdown with TeX as readable terminal text (memo names: theta2, thetadot1, l2)."""
    for pattern, replacement in _PLAIN:
        text = re.sub(pattern, replacement, text)
    return text.strip()


def _markdown():
    from markdown_it import MarkdownIt
    from mdit_py_plugins.dollarmath import dollarmath_plugin

    md = MarkdownIt("commonmark").use(dollarmath_plugin, double_inline=True)
    # Math as Sphinx writes it, so the book's MathJax (and the notebook's) typesets it.
    md.add_render_rule("math_inline", lambda self, tokens, idx, options, env:
                       f'<span class="math notranslate nohighlight">\\({html.escape(tokens[idx].content)}\\)</span>')
    md.add_render_rule("math_block", lambda self, tokens, idx, options, env:
                       f'<div class="math notranslate nohighlight">\\[{html.escape(tokens[idx].content)}\\]</div>')
    return md


_MD = None


def to_html(markdown):
    """HTML of a prompt or hint; math stays TeX inside ``class="math"`` for MathJax."""
    global _MD
    if _MD is None:
        _MD = _markdown()
    return _MD.render(markdown).strip()


def inline_html(markdown):
    """HTML of a one-line text (feedback, an option) without the surrounding paragraph."""
    rendered = to_html(markdown)
    if rendered.startswith("<p>") and rendered.endswith("</p>") and rendered.count("<p>") == 1:
        return rendered[3:-4]
    return rendered


def prompt_markdown(exercise_id, seed=None):
    """The Markdown a notebook shows for one exercise (with the numbers of ``seed``)."""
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
    """Display an exercise in a notebook: ``show("column-torque-number", seed="ada42")``."""
    from IPython.display import Markdown

    return Markdown(prompt_markdown(exercise_id, seed))
