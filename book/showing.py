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
from sympy.printing.latex import LatexPrinter
from IPython.display import HTML, Markdown, Math, display

from chain3dof_cli.exercises.render import inline_html
from chain3dof_cli.memo import errata
from chain3dof_cli.memo import transcription as memo
from chain3dof_cli.symbolic import kinematics as kin
from chain3dof_cli.symbolic.notation import latex, memo_form


def in_book(start=None):
    r"""Whether the cell runs in a book's build: myst-nb is there and a ``_config.yml`` is in
    the working folder or above it (Jupyter Book runs each chapter in its own folder).

    >>> import tempfile
    >>> from pathlib import Path
    >>> in_book(tempfile.mkdtemp())           # a notebook's folder, no _config.yml above
    False
    >>> book = Path(tempfile.mkdtemp()); _ = (book / "_config.yml").write_text("title: A\n")
    >>> in_book(book)                         # myst-nb comes with the book's tools
    True
    """
    from chain3dof_cli.scene.animation import book_root

    try:
        import myst_nb  # noqa: F401

        book_root(start)
    except (ImportError, FileNotFoundError):
        return False
    return True


def glue(name, value, display=True):
    r"""myst-nb's ``glue`` in a book's build; elsewhere (a notebook), where no ``{glue:...}``
    in the prose would show it, ``value`` is shown under the cell (text as ``name = value``).

    In a notebook (no book around it) a glued number shows under the cell:

    >>> from unittest import mock
    >>> with mock.patch(f"{__name__}.in_book", lambda: False), \
    ...         mock.patch(f"{__name__}.display", lambda cell: print(cell.data)):
    ...     glue("peak-torque", "40.47 N m")
    *peak-torque* = 40.47 N m
    """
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
#: The memo's s_i, c_i, s_23, c_23 (as :func:`memo_form` writes them).
_TRIG = [memo_form(f(q)) for f in (sp.sin, sp.cos)
         for q in (*kin.theta, kin.theta[1] + kin.theta[2])]
#: The order of the factors of every product shown: numbers, masses, gravity, sines and
#: cosines, lengths and offsets, sums, then rates and accelerations.
_FACTOR_ORDER = [(kin.m1, kin.R, kin.H, kin.m2, kin.m3, kin.M2, kin.M3),
                 (kin.g1, kin.g2, kin.g3, sp.Symbol("g", positive=True)),
                 tuple(_TRIG), (kin.l2, kin.l3, kin.delta2, kin.delta3, kin.s), (), kin.theta,
                 kin.theta_dot, kin.theta_ddot]
_RANK = {sym: (group, place) for group, syms in enumerate(_FACTOR_ORDER, 1)
         for place, sym in enumerate(syms)}
_SUMS = (5, 0)
#: The names the memo's symbols are shown by (the library's notation).
_NAMES = {sym: latex(sym) for sym in _RANK if isinstance(sym, sp.Symbol)}


class Marked(sp.Function):
    r"""A fragment an erratum changes, shown framed in red (display only).

    The fragment the memo's v^2 of link 2 lost, framed:

    >>> tex(Marked(kin.theta_dot[0]**2 * sp.sin(kin.theta[1])**2))
    '\\bbox[1px,border:1.5px solid #c62828]{s_{2}^{2} \\dot{\\theta}_{1}^{2}}'
    """

    nargs = 1

    def _latex(self, printer):
        return rf"\bbox[1px,border:1.5px solid {DIFFERS}]{{{printer._print(self.args[0])}}}"


def _rank(factor):
    if factor.is_Number:
        return (0, 0)
    base = factor.base if isinstance(factor, sp.Pow) else factor
    if isinstance(base, Marked):
        return _rank(base.args[0])
    return _RANK.get(base, _SUMS)


class _MemoPrinter(LatexPrinter):
    """sympy's LaTeX in the memo's notation, with the factors of every product in one order
    (:data:`_FACTOR_ORDER`), so that like terms look alike."""

    def _print_Mul(self, expr):
        coefficient, _rest = expr.as_coeff_Mul()
        if coefficient.is_negative:
            return "- " + self._print(-expr)
        factors = sorted(sp.Mul.make_args(expr), key=_rank)
        return super()._print_Mul(sp.Mul(*factors, evaluate=False))


def tex(expr):
    """LaTeX of ``expr`` in the memo's notation, factors in the book's one order.

    >>> from chain3dof_cli.symbolic import kinematics as kin
    >>> tex(kin.theta_dot[1]**2 * kin.l2 * sp.cos(kin.theta[2]) * kin.m3 / 2)
    '\\\\frac{m_{3} c_{3} \\\\ell_{2} \\\\dot{\\\\theta}_{2}^{2}}{2}'
    """
    return _MemoPrinter({"symbol_names": _NAMES, "order": "none"}).doprint(memo_form(expr))


def _visible(tex):
    """A rough count of the characters ``tex`` shows (commands and braces show nothing)."""
    tex = re.sub(r"\\bbox\[[^\]]*\]", "", tex)
    tex = re.sub(r"\\(left|right|[bB]igl|[bB]igr|cdot|quad|,)", "", tex)
    tex = re.sub(r"\\frac\{([^{}]*)\}\{([^{}]*)\}", lambda m: max(m[1], m[2], key=len), tex)
    tex = re.sub(r"\\[a-zA-Z]+", "x", tex)
    return len(re.sub(r"[{}^_ ]", "", tex))


def _signed(tex):
    return tex if tex.startswith("-") else "+ " + tex


_MASSES = (kin.m1, kin.m2, kin.m3, kin.M2, kin.M3)


def _factored(expr):
    try:
        return sp.factor(memo_form(expr))
    except sp.PolynomialError:
        return expr


def _shortest(coefficient):
    """A coefficient in its shortest form: collected, factored, or gathered by the masses
    (link by link and load by load, as the memo groups them) with each part factored."""
    coefficient = memo_form(coefficient)
    by_mass = sp.collect(sp.expand(coefficient), _MASSES, func=_factored)
    forms = (sp.factor_terms(coefficient), _factored(coefficient), by_mass)
    return min(forms, key=lambda c: _visible(tex(c)))


def _pieces(expr, room=_WIDTH - 8):
    """``expr`` as addends in LaTeX for the line breaker, each short enough to fit in ``room``
    if it can be: a sum gives its addends, and a long product with a sum in it is opened at
    its bracket, ``a \\bigl( b + c + d \\bigr)``, so the lines can break inside (recursively)."""
    shown = tex(expr)
    if _visible(shown) <= room:
        return [shown]
    if isinstance(expr, sp.Add):
        return [piece for term in sp.Add.make_args(expr) for piece in _pieces(term, room)]
    factors = sp.Mul.make_args(expr)
    sums = [f for f in factors if isinstance(f, sp.Add)]
    if not isinstance(expr, sp.Mul) or not sums:
        return [shown]
    inner = max(sums, key=lambda f: _visible(tex(f)))
    outside = sp.Mul(*(f for f in factors if f is not inner))
    head, tail = sp.Mul(*sorted((f for f in sp.Mul.make_args(outside)
                                 if _rank(f) < _SUMS), key=_rank)), \
        sp.Mul(*(f for f in sp.Mul.make_args(outside) if _rank(f) >= _SUMS))
    head_tex = {"1": "", "-1": "-"}.get(tex(head), tex(head))
    tail_tex = "" if tail == 1 else tex(tail)
    pieces = _pieces(memo_form(inner), room)
    pieces[0] = rf"{head_tex} \Bigl( {pieces[0]}".strip()
    pieces[-1] = rf"{pieces[-1]} \Bigr) {tail_tex}".rstrip()
    return pieces


def _gathered_terms(expr, by):
    """``expr`` as the memo prints a torque: one term per acceleration and per product of
    rates (or per symbol of ``by``), its coefficient collected, and factored where that is
    shorter, in the memo's order.  A coefficient too long for one line is broken inside its
    bracket."""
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
        if groups[key] == 0:
            continue
        coefficient = _shortest(groups[key])
        sign = ""
        if coefficient.could_extract_minus_sign():
            sign, coefficient = "-", -coefficient
        tail = tex(key) if key != 1 else ""
        if coefficient == 1:
            terms.append(f"{sign}{tail}")
            continue
        body = tex(coefficient)
        if _visible(body) + _visible(tail) <= _WIDTH - 8:
            if isinstance(coefficient, sp.Add):
                body = rf"\left({body}\right)"
            terms.append(f"{sign}{body} {tail}".strip())
            continue
        pieces = _pieces(coefficient)
        if isinstance(coefficient, sp.Add):
            pieces[0], pieces[-1] = rf"\Bigl( {pieces[0]}", rf"{pieces[-1]} \Bigr)"
        pieces[0] = f"{sign}{pieces[0]}"
        pieces[-1] = f"{pieces[-1]} {tail}".strip()
        terms.extend(pieces)
    return terms


def _terms(expr, gather):
    """The addends of ``expr`` in LaTeX, gathered when asked (and possible)."""
    if gather:
        terms = _gathered_terms(expr, _RATES if gather is True else tuple(gather))
        if terms:
            return terms
    return _pieces(sp.sympify(expr), _WIDTH)


def _lines(lhs, expr, gather):
    """Lines ``lhs &= ...``, ``&\\quad + ...`` of an aligned display, wrapped to the page."""
    if isinstance(expr, sp.MatrixBase) and expr.shape == (3, 1):
        # a vector: one equation per component along the memo's unit vectors i, j, k
        return [line for e, u in zip(expr, "ijk")
                for line in _lines(rf"{lhs} \cdot \mathbf{{{u}}}", e, gather)]
    if isinstance(expr, sp.MatrixBase):
        return [f"{lhs} &= {tex(expr)}"]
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
    r"""``lhs = expr`` as display mathematics in the memo's notation, broken into lines that
    fit the page; ``expr`` may be a sympy expression, a vector (shown by its i, j, k
    components) or a matrix.  ``gather=True`` writes a torque or an energy as the memo does:
    one term per acceleration and per product of joint rates; ``gather`` may also be a tuple
    of symbols to gather by (the components of gravity, say).

    Link 3's own inertial torque at joint 3, and link 2's potential energy gathered by the
    components of gravity:

    >>> print(equation("T_{33}", kin.m3 * kin.l3**2 * kin.theta_ddot[2] / 3).data)
    \begin{aligned}T_{33} &= \frac{m_{3} \ell_{3}^{2} \ddot{\theta}_{3}}{3}\end{aligned}
    >>> P2 = kin.m2 * kin.l2 * (kin.g3 * sp.cos(kin.theta[1]) + kin.g1 * sp.sin(kin.theta[1])) / 2
    >>> print(equation("P_2", P2, gather=(kin.g1, kin.g3)).data)
    \begin{aligned}P_2 &= \frac{m_{2} s_{2} \ell_{2}}{2} g_{1} + \frac{m_{2} c_{2} \ell_{2}}{2} g_{3}\end{aligned}
    """
    return _display(_lines(lhs, expr, gather))


def show(lhs, expr, gather=False):
    r"""Display ``lhs = expr`` at once (unnumbered).

    >>> from unittest import mock
    >>> with mock.patch(f"{__name__}.display", lambda cell: print(cell.data)):
    ...     show("I_{33}", kin.m3 * kin.l3**2 / 3)
    \begin{aligned}I_{33} &= \frac{m_{3} \ell_{3}^{2}}{3}\end{aligned}
    """
    display(equation(lhs, expr, gather))


def label(name, lhs, expr, gather=False):
    r"""Keep ``lhs = expr`` under ``name`` for a numbered ``{glue:math}`` block in the prose.

    In a notebook (no book around it) the labelled equation shows under the cell:

    >>> from unittest import mock
    >>> with mock.patch(f"{__name__}.in_book", lambda: False), \
    ...         mock.patch(f"{__name__}.display", lambda cell: print(cell.data)):
    ...     label("link3-I33", "I_{33}", kin.m3 * kin.l3**2 / 3)
    \begin{aligned}I_{33} &= \frac{m_{3} \ell_{3}^{2}}{3}\end{aligned}
    """
    glue(name, equation(lhs, expr, gather), display=False)


def label_steps(name, *pairs, gather=False):
    r"""Keep several aligned ``(lhs, expr)`` equations under ``name`` as one numbered block.

    >>> from unittest import mock
    >>> with mock.patch(f"{__name__}.in_book", lambda: False), \
    ...         mock.patch(f"{__name__}.display", lambda cell: print(cell.data)):
    ...     label_steps("link3-joint3", ("I_{33}", kin.m3 * kin.l3**2 / 3),
    ...                 ("T_{33}", kin.m3 * kin.l3**2 * kin.theta_ddot[2] / 3))
    \begin{aligned}I_{33} &= \frac{m_{3} \ell_{3}^{2}}{3} \\ T_{33} &= \frac{m_{3} \ell_{3}^{2} \ddot{\theta}_{3}}{3}\end{aligned}
    """
    glue(name, _display([line for lhs, expr in pairs for line in _lines(lhs, expr, gather)]),
         display=False)


def steps(*pairs, gather=False):
    r"""Several ``(lhs, expr)`` equations aligned on their equals signs, in one display.

    >>> from unittest import mock
    >>> with mock.patch(f"{__name__}.display", lambda cell: print(cell.data)):
    ...     steps(("K_1", kin.m1 * kin.R**2 * kin.theta_dot[0]**2 / 4),
    ...           ("T_{11}", kin.m1 * kin.R**2 * kin.theta_ddot[0] / 2))
    \begin{aligned}K_1 &= \frac{m_{1} R^{2} \dot{\theta}_{1}^{2}}{4} \\ T_{11} &= \frac{m_{1} R^{2} \ddot{\theta}_{1}}{2}\end{aligned}
    """
    display(_display([line for lhs, expr in pairs for line in _lines(lhs, expr, gather)]))


def chain3dof(*args):
    r"""Run the ``chain3dof`` command of this Python (``python -m chain3dof_cli``), print the
    command line and what it printed.

    >>> result = chain3dof("params", "--preset", "offsets-loaded")   # doctest: +ELLIPSIS
    $ chain3dof params --preset offsets-loaded
    Preset 'offsets-loaded': The device with offsets carrying point loads ...
      M3               2 kg   point load at the end of link 3 (the load carried)
    ...
    >>> result.returncode
    0
    """
    args = [str(a) for a in args]
    result = subprocess.run([sys.executable, "-m", "chain3dof_cli", *args],
                            capture_output=True, text=True, timeout=120)
    print("$ chain3dof " + shlex.join(args))
    print(result.stdout + result.stderr, end="")
    if result.returncode not in (0, 2):
        raise RuntimeError(f"chain3dof exited with status {result.returncode}")
    return result


def number(value, digits=4):
    """A number as a reader reads it: ``digits`` decimals, and no ``-0`` or float noise
    (a torque of -5.5e-17 N m is a zero).

    >>> number(-5.5e-17), number(0.40000000000000002, 3), number(-40.46625)
    ('0.0000', '0.400', '-40.4663')
    """
    rounded = round(float(value), digits)
    return f"{rounded + 0.0 if rounded else 0.0:.{digits}f}"


def power_of_ten(value, digits=2):
    """A very small or large number as inline mathematics, ``$7.7 \\times 10^{-11}$``.

    >>> print(power_of_ten(7.7e-11))
    $7.7 \\times 10^{-11}$
    """
    mantissa, exponent = f"{float(value):.{digits - 1}e}".split("e")
    return rf"${mantissa} \times 10^{{{int(exponent)}}}$"


def table(header, rows, caption="", markdown=False):
    r"""Display ``rows`` (lists of cells: numbers are formatted by :func:`number`, anything
    else shown as text, or with ``markdown`` read as Markdown with TeX between dollars)
    under ``header`` as an HTML table.

    >>> from unittest import mock
    >>> with mock.patch(f"{__name__}.display", lambda cell: print(cell.data)):
    ...     table(["", "joint 2"], [["gravity", -40.46625], ["share", "link 2"]], "N m")
    ...     table(["quantity", "typed as"], [[r"$\ell_2$", "`l2`"]], markdown=True)
    <table class="table c3-numbers"><caption>N m</caption><thead><tr><th></th><th>joint 2</th></tr></thead><tbody><tr><td>gravity</td><td>-40.4663</td></tr><tr><td>share</td><td>link 2</td></tr></tbody></table>
    <table class="table c3-numbers"><thead><tr><th>quantity</th><th>typed as</th></tr></thead><tbody><tr><td><span class="math notranslate nohighlight">\(\ell_2\)</span></td><td><code>l2</code></td></tr></tbody></table>
    """
    def cell(value, tag):
        if isinstance(value, (float, int)) and not isinstance(value, bool):
            shown = number(value)
        else:
            shown = inline_html(str(value)) if markdown else html.escape(str(value))
        return f"<{tag}>{shown}</{tag}>"
    head = "".join(cell(h, "th") for h in header)
    body = "".join("<tr>" + "".join(cell(v, "td") for v in row) + "</tr>" for row in rows)
    shown = inline_html(caption) if markdown else html.escape(caption)
    title = f"<caption>{shown}</caption>" if caption else ""
    display(HTML(f'<table class="table c3-numbers">{title}<thead><tr>{head}</tr></thead>'
                 f"<tbody>{body}</tbody></table>"))


_TERMS = ("inertial", "centrifugal", "coriolis", "gravity", "total")


def torque_table(torques, caption="Torque the actuators must supply, N m"):
    r"""Display a :class:`chain3dof_cli.numerics.TorqueBreakdown` of one state: one row per
    term, one column per joint.

    ``offsets-loaded`` held with both links horizontal: gravity alone, -40.4663 N m at joint 2
    and -13.4887 N m at joint 3:

    >>> from unittest import mock
    >>> from chain3dof_cli.numerics import joint_torques
    >>> from chain3dof_cli.parameters import preset
    >>> torques = joint_torques(preset("offsets-loaded"), [0, sp.pi / 2, 0], [0] * 3, [0] * 3)
    >>> with mock.patch(f"{__name__}.display", lambda cell: print(cell.data)):
    ...     torque_table(torques)           # doctest: +ELLIPSIS
    <table ...<tr><td>gravity</td><td>0.0000</td><td>-40.4663</td><td>-13.4887</td></tr><tr><td>total</td><td>0.0000</td><td>-40.4663</td><td>-13.4887</td></tr></tbody></table>
    """
    table(["", "joint 1", "joint 2", "joint 3"],
          [[term, *map(float, getattr(torques, term))] for term in _TERMS], caption)


def csv_head(path, rows=3):
    r"""Display the first ``rows`` rows of a CSV file the CLI wrote (the file keeps every
    digit; the page shows four decimals), after the line that says its units, if it has one.

    >>> import tempfile
    >>> from pathlib import Path
    >>> from unittest import mock
    >>> path = Path(tempfile.mkdtemp(), "free.csv")
    >>> _ = path.write_text("# t in s; q1-q3 in rad\nt,q1,q2\n0,0,1.0471975511965976\n"
    ...                     "0.1,0,1.1381587497080481\n0.2,0,1.44301563268376\n")
    >>> with mock.patch(f"{__name__}.display", lambda cell: print(cell.data)):
    ...     csv_head(path, rows=2)          # doctest: +ELLIPSIS
    <table class="table c3-numbers"><caption><code>.../free.csv</code>: the first 2 of 3 rows (<code># t in s; q1-q3 in rad</code>)</caption><thead><tr><th><code>t</code></th><th><code>q1</code></th><th><code>q2</code></th></tr></thead><tbody><tr><td>0.0000</td><td>0.0000</td><td>1.0472</td></tr><tr><td>0.1000</td><td>0.0000</td><td>1.1382</td></tr></tbody></table>
    """
    from chain3dof_cli.files import read_csv_rows
    from chain3dof_cli.motion.trajectory import split_comments

    comments, (header, *data) = split_comments(read_csv_rows(path, "CSV file"))
    # the units line as the file writes it, code like the file's name
    units = f" (`# {'; '.join(comments)}`)" if comments else ""
    table([f"`{h}`" for h in header], [[float(v) for v in row] for row in data[:rows]],
          f"`{path}`: the first {rows} of {len(data)} rows{units}", markdown=True)


def note(markdown):
    r"""A paragraph of computed prose (numbers the library gives, in words).

    >>> from unittest import mock
    >>> with mock.patch(f"{__name__}.display", lambda cell: print(cell.data)):
    ...     note(f"Held horizontal, joint 2 must supply **{number(-40.46625)} N m**.")
    Held horizontal, joint 2 must supply **-40.4663 N m**.
    """
    display(Markdown(markdown))


def confirm(holds, claim):
    """A check the page makes, shown as the sentence it proves (not a bare ``True``); a check
    that fails stops the build.

    >>> confirm(1 + 1 == 2, "one and one make two")
    <IPython.core.display.Markdown object>
    >>> confirm(1 + 1 == 3, "one and one make three")
    Traceback (most recent call last):
    ...
    AssertionError: the page claims that one and one make three, and it does not hold
    """
    if not holds:
        raise AssertionError(f"the page claims that {claim}, and it does not hold")
    note(f"&#x2714; Checked: {claim}.")


def matrix(name, values, digits=4, unit=""):
    r"""Display a matrix of numbers as typeset mathematics (:func:`matrix_tex`), not as
    numpy prints it: the mass matrix of ``offsets-loaded`` stretched out level (theta2 = 90
    deg), whose 1e-17 couplings of the column are shown as the zeros they are.

    >>> from unittest import mock
    >>> from chain3dof_cli.numerics import mass_matrix
    >>> from chain3dof_cli.parameters import preset
    >>> M = mass_matrix(preset("offsets-loaded"), [0, sp.pi / 2, 0])
    >>> with mock.patch(f"{__name__}.display", lambda cell: print(cell.data)):
    ...     matrix("M", M, 3, r"\mathrm{kg\,m^2}")
    M = \begin{bmatrix} 3.397 & 0.000 & 0.000 \\ 0.000 & 3.292 & 1.312 \\ 0.000 & 1.312 & 0.625 \end{bmatrix}\,\mathrm{kg\,m^2}
    """
    display(Math(matrix_tex(name, values, digits, unit)))


def matrix_tex(name, values, digits=4, unit=""):
    """The LaTeX of ``name = [values] unit``, each entry written as :func:`number` writes it
    (no ``-0.`` or float noise).

    >>> print(matrix_tex("M", [[1.0, -5.5e-17], [0.40000000000000002, 2.0]], 2, r"kg\\,m^2"))
    M = \\begin{bmatrix} 1.00 & 0.00 \\\\ 0.40 & 2.00 \\end{bmatrix}\\,kg\\,m^2
    """
    rows = r" \\ ".join(" & ".join(number(v, digits) for v in row) for row in values)
    shown = rf"{name} = \begin{{bmatrix}} {rows} \end{{bmatrix}}"
    return shown + (rf"\,{unit}" if unit else "")


def _rate_terms(expr):
    """The nonzero coefficient of each product of joint rates in ``expr`` (accelerations set
    to 0), by the pair (j, k) of :data:`chain3dof_cli.symbolic.kinematics.RATE_PRODUCTS`."""
    expr = sp.expand(expr).subs({a: 0 for a in kin.theta_ddot})
    return {jk: c for jk, c in kin.by_rate_products(expr).items() if c != 0}


def cancellations(body):
    r"""Where the two parts of a body's Euler-Lagrange equation cancel: for each joint i, the
    terms (product of rates times coefficient) that d/dt dK/d(thetadot_i) and dK/d(theta_i)
    both contain and the torque T_i does not.  Returns [(i, from_ddt, from_dK), ...].

    Link 3 of the memo's first device: in T_3 the thetadot2 thetadot3 terms of the two parts
    cancel:

    >>> from chain3dof_cli.symbolic.derivation import derive
    >>> link3 = derive(offsets=False, loads=False).bodies["link3"]
    >>> [(i + 1, from_ddt, from_dK) for i, from_ddt, from_dK in cancellations(link3)]
    [(3, -l2*l3*m3*thetadot2*thetadot3*sin(theta3)/2, -l2*l3*m3*thetadot2*thetadot3*sin(theta3)/2)]
    """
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
    r"""Display :func:`cancellations` of ``body`` (whose torques are written ``T_{i name}``).

    >>> from unittest import mock
    >>> from chain3dof_cli.symbolic.derivation import derive
    >>> link3 = derive(offsets=False, loads=False).bodies["link3"]
    >>> with mock.patch(f"{__name__}.display", lambda cell: print(cell.data)):
    ...     show_cancellations(link3, "3")  # doctest: +ELLIPSIS
    \begin{aligned}T_{33}:\quad & - \frac{s_{3} \dot{\theta}_{2} \dot{\theta}_{3} \ell_{2} \ell_{3} m_{3}}{2}\ \text{from } ...\text{: they cancel}\end{aligned}
    """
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
    r"""The HTML id of the erratum of the memo equation ``id`` in the errata chapter.

    >>> erratum_anchor("link2.v2.second-form")
    'erratum-link2-v2-second-form'
    """
    return "erratum-" + id.replace(".", "-")


def erratum_number(id):
    r"""The erratum's number in the errata chapter (its place in the memo's order).

    >>> erratum_number("link2.v2.second-form"), erratum_number("gravity-simple.T2g")
    (1, 5)
    """
    return [e.id for e in errata.ERRATA].index(id) + 1


def _math_block(lhs, expr):
    lines = _lines(lhs, expr, False)
    return ('<div class="math notranslate nohighlight">\\[\\begin{aligned}'
            + html.escape(r" \\ ".join(lines)) + "\\end{aligned}\\]</div>")


def marked_forms(erratum):
    r"""The erratum's printed and corrected right-hand sides with each fragment it changes
    wrapped in :class:`Marked` (the transcription's slip marks say where), so both forms
    show the place framed.  An erratum that changes the whole (a sign, a factor) has no
    marks, and its forms are returned as they are.

    The memo's second form of link 2's v^2 lost s2^2 from thetadot1^2:

    >>> printed, correct = marked_forms(errata.BY_ID["link2.v2.second-form"])
    >>> printed, correct
    (s**2*(thetadot2**2 + Marked(thetadot1**2)), s**2*(thetadot2**2 + Marked(thetadot1**2*sin(theta2)**2)))
    """
    fixes = dict(erratum.fixes)
    page = erratum.equation.page

    def corrected(n):
        fix = fixes[n]
        return lambda fragment: Marked(fix(fragment) if callable(fix) else fix)

    printed = memo.amend(page, {n: Marked for n in fixes})
    correct = memo.amend(page, {n: corrected(n) for n in fixes})
    return printed, erratum.whole(correct) if erratum.whole else correct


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
    r"""Show the memo's printed forms of the equations ``selectors`` name (ids, or prefixes
    of ids), each with its verdict against the derivation, computed now: "agrees",
    or "differs" with a link to its erratum.

    The column's torque agrees; link 2's second form of v^2 differs, with a link to its
    erratum:

    >>> from unittest import mock
    >>> seen = []
    >>> with mock.patch(f"{__name__}.display", lambda cell: seen.append(cell.data)):
    ...     memo_verdicts("column.T11")
    ...     memo_verdicts("link2.v2.second-form")
    >>> [("agrees</span>" in box, "differs</span>" in box) for box in seen]
    [(True, False), (False, True)]
    >>> 'href="verification.html#erratum-link2-v2-second-form">Erratum 1</a>' in seen[1]
    True
    """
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
                       f"{inline_html(e.why)}. "
                       f'<a href="verification.html#{erratum_anchor(eq.id)}">Erratum {n}</a>.')
        reading = (f"<br><small>Read as: {inline_html(eq.reading)}.</small>"
                   if eq.reading else "")
        printed = eq.printed if agrees else marked_forms(errata.BY_ID[eq.id])[0]
        rows.append(f"{_math_block(eq.label, printed)}<p>{verdict}{reading}</p>")
    sections = sorted({eq.section for eq in _selected(selectors)})
    head = ("<p><b>As the memo prints it</b> (“" + html.escape("”, “".join(sections))
            + "”):</p>")
    colour = AGREES if all(verdicts) else DIFFERS
    display(HTML(f'<div class="memo-check" style="{_BOX.format(colour=colour)}">{head}'
                 + "".join(rows) + "</div>"))


def _argument(erratum):
    """An erratum's argument in full where it is first made, and a link back to it from each
    erratum after that rests on the same argument (the fifteen sign errata share one)."""
    first = next(e for e in errata.ERRATA if e.argument == erratum.argument)
    if first is erratum:
        return inline_html(erratum.argument)
    return (f'as for <a href="#{erratum_anchor(first.id)}">Erratum '
            f"{erratum_number(first.id)}</a>.")


def show_erratum(erratum):
    r"""One erratum in full for the errata chapter: the printed form, the amended form, their
    difference, the reason and the argument, and the check that the amended form is the
    derivation's, computed now.

    >>> from unittest import mock
    >>> seen = []
    >>> with mock.patch(f"{__name__}.display", lambda cell: seen.append(cell.data)):
    ...     show_erratum(errata.BY_ID["link2.v2.second-form"])
    >>> box = seen[0]
    >>> '<p id="erratum-link2-v2-second-form"><b>Erratum 1.</b>' in box
    True
    >>> r"\Delta &amp;= c_{2}^{2} s^{2} \dot{\theta}_{1}^{2}" in box     # printed - correct
    True
    >>> "Checked now: the printed form differs; the corrected form <span" in box
    True
    """
    eq = erratum.equation
    n = erratum_number(erratum.id)
    correct_agrees = memo.agrees(erratum.correct.doit(), erratum.derived)
    printed_agrees = memo.agrees(eq.value, eq.derived)
    device = "device with offsets" if eq.quantity.device == "offsets" else "device without offsets"
    printed, correct = marked_forms(erratum)
    place = (f"the changed {'term is' if len(erratum.fixes) == 1 else 'terms are'} framed"
             if erratum.fixes else "the whole right-hand side changes")
    parts = [
        f'<p id="{erratum_anchor(erratum.id)}"><b>Erratum {n}.</b> '
        f"“{html.escape(eq.section)}”, {device}; {_badge(erratum.kind, DIFFERS)}</p>",
        f"<p>Printed ({place}):</p>", _math_block(eq.label, printed),
        "<p>Should read:</p>", _math_block(eq.label, correct),
        "<p>Printed minus correct:</p>", _math_block(r"\Delta", erratum.difference),
        f"<p>{inline_html(erratum.why)}.</p>",
    ]
    if erratum.argument:
        parts.append(f"<p><i>Argument:</i> {_argument(erratum)}</p>")
    parts.append(
        f"<p>Checked now: the printed form {'agrees' if printed_agrees else 'differs'}; the "
        f"corrected form {_badge('agrees', AGREES) if correct_agrees else _badge('differs', DIFFERS)}"
        " with the derivation.</p>")
    display(HTML(f'<div style="{_BOX.format(colour=DIFFERS)}">' + "".join(parts) + "</div>"))
