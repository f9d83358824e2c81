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

from chain3dof_cli import kinematics as kin
from chain3dof_cli.notation import gathered, latex

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    # the figure scripts live in figures/ at the repository's root
    sys.path.insert(0, str(ROOT))


def equation(lhs, expr, gather=False):
    """``lhs = expr`` as display mathematics in the memo's notation; ``expr`` may be a sympy
    expression or Matrix (``gather`` sorts a torque by accelerations and rate products)."""
    if isinstance(expr, sp.MatrixBase):
        return Math(f"{lhs} = {latex(expr.applyfunc(lambda e: gathered(e) if gather else e))}")
    return Math(f"{lhs} = {latex(expr, gather)}")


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


def _rate_terms(expr):
    """The coefficient of each product of joint rates in ``expr`` (accelerations set to 0)."""
    expr = sp.expand(expr).subs({a: 0 for a in kin.theta_ddot})
    return sp.Poly(expr, *kin.theta_dot).as_dict()


def cancellations(body):
    """Where the two parts of a body's Euler-Lagrange equation cancel: for each joint i, the
    terms (product of rates times coefficient) that d/dt dK/d(thetadot_i) and dK/d(theta_i)
    both contain and the torque T_i does not.  Returns [(i, from_ddt, from_dK), ...]."""
    el = body.euler_lagrange
    found = []
    for i in range(3):
        first, second = _rate_terms(el.ddt_dK_dthetadot[i]), _rate_terms(el.dK_dtheta[i])
        left = _rate_terms(body.motion[i])
        for powers in sorted(set(first) & set(second)):
            if powers not in left:
                product = sp.Mul(*(r ** n for r, n in zip(kin.theta_dot, powers)))
                found.append((i, first[powers] * product, second[powers] * product))
    return found


def show_cancellations(body, name):
    """Display :func:`cancellations` of ``body`` (whose torques are written ``T_{i name}``)."""
    rows = [rf"T_{{{i + 1}{name}}}: && {latex(a)} && \text{{from }} \tfrac{{d}}{{dt}}"
            rf"\tfrac{{\partial K}}{{\partial \dot\theta_{{{i + 1}}}}} && \text{{cancels}} && "
            rf"{latex(-b)} && \text{{from }} -\tfrac{{\partial K}}{{\partial \theta_{{{i + 1}}}}}"
            for i, a, b in cancellations(body)]
    display(Math(r"\begin{aligned}" + r"\\".join(rows or [r"\text{none}"]) + r"\end{aligned}"))
