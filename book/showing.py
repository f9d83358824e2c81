"""How the book's cells show what ``chain3dof_cli`` computes: derived expressions as display
mathematics in the memo's notation, labelled equations (through myst-nb's glue), and the CLI
run as a reader would run it.

Nothing here computes physics; every expression shown comes from the library.
"""

import shlex
import subprocess
import sys
from pathlib import Path

import sympy as sp
from IPython.display import Markdown, Math, display
from myst_nb import glue

from chain3dof_cli.notation import latex

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    # the figure scripts live in figures/ at the repository's root
    sys.path.insert(0, str(ROOT))


def equation(lhs, expr, gather=False):
    """``lhs = expr`` as display mathematics; ``expr`` may be a sympy expression or a
    sympy Matrix (shown as a column), in the memo's notation."""
    if isinstance(expr, sp.MatrixBase):
        body = r"\begin{bmatrix}" + r" \\ ".join(latex(e, gather) for e in expr) + \
               r"\end{bmatrix}"
    else:
        body = latex(expr, gather)
    return Math(f"{lhs} = {body}")


def show(lhs, expr, gather=False):
    """Display ``lhs = expr`` at once (unnumbered)."""
    display(equation(lhs, expr, gather))


def label(name, lhs, expr, gather=False):
    """Keep ``lhs = expr`` under ``name`` for a numbered ``{glue:math}`` block in the prose."""
    glue(name, equation(lhs, expr, gather), display=False)


def steps(*pairs, gather=False):
    """Several ``(lhs, expr)`` lines aligned on their equals signs, in one display."""
    lines = []
    for lhs, expr in pairs:
        lines.append(f"{lhs} &= {latex(expr, gather)}")
    display(Math(r"\begin{aligned}" + r" \\ ".join(lines) + r"\end{aligned}"))


def chain3dof(*args):
    """Run the installed ``chain3dof`` command, print the command line and what it printed."""
    exe = Path(sys.executable).with_name("chain3dof")
    args = [str(a) for a in args]
    result = subprocess.run([str(exe), *args], capture_output=True, text=True, timeout=120)
    print("$ chain3dof " + shlex.join(args))
    print(result.stdout + result.stderr, end="")
    if result.returncode not in (0, 2):
        raise RuntimeError(f"chain3dof exited with status {result.returncode}")
    return result


def note(markdown):
    """A paragraph of computed prose (numbers the library gives, in words)."""
    display(Markdown(markdown))
