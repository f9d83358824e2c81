"""The equations AI Memo 478 prints, transcribed once, each beside the derived quantity it
should equal.

Each :class:`Equation` is data: a stable id, the memo's section heading, the left-hand side
as LaTeX, the printed right-hand side as a sympy expression (written in the memo's notation
below, so the transcription reads like the page), and the :class:`Quantity` of
:func:`chain3dof_cli.symbolic.derivation.derive` it claims to be.  ``tests/test_memo.py`` holds every
one against the derivation; where they differ the difference is recorded in
:mod:`chain3dof_cli.memo.errata`, and nowhere else.

How the text of the memo was read (the rules, applied throughout):

* The text we have is a transcription of a typewritten page.  Where a *label* is garbled
  (dots lost or added, e.g. ``dK2/d(thetadot1) = 0`` where dK2/d(theta1) is meant, since it
  is the partial with respect to an angle that vanishes; ``l2^2 s-dot_2^2`` where s2 and the
  distance s are meant) the evident meaning is transcribed and ``reading`` says so.
* Where the *content* differs -- a lost power, a wrong symbol, a sign, a minus in the wrong
  place, a balanced bracket that closes early -- what is printed is transcribed, even when the
  slip is evident; the erratum then records it.
* Line breaks: an operator printed at the end of one line *and* the start of the next counts
  once (the old convention of repeating it); a line break with no operator at all inside a
  sum is read as "+" (a product there would be quartic in the rates).  An unbalanced bracket
  has no literal reading; its evident meaning is transcribed and ``reading`` says so.
* Lines that only restate the method (T_ij = d/dt(dK_j/d thetadot_i) - dK_j/d theta_i,
  K = integral of v^2 m/l ds / 2, P = -(r . g) m, P' = P2' + P3', tau11 = d/dt(I1 thetadot1))
  are not transcribed; their evaluated right-hand sides are.
* The memo writes l and ell, tau and T, m for m1 in "The upright column"; all read alike.
"""

import operator
from dataclasses import dataclass
from functools import reduce

import sympy as sp

from ..symbolic import kinematics as kin
from ..symbolic.algebra import same
from ..symbolic.derivation import derive, g, simple_gravity
from ..symbolic.kinematics import (M2, M3, R, c1, c2, c3, c23, delta2, delta3, g1, g2, g3, l2, l3, m1,
                         m2, m3, s, s1, s2, s3, s23)

# Memo notation for the rates: td = theta-dot, tdd = theta-double-dot.
td1, td2, td3 = kin.theta_dot
tdd1, tdd2, tdd3 = kin.theta_ddot


def vec(i, j, k):
    """x i + y j + z k, as the memo writes a vector (immutable, as transcriptions are).

    >>> vec(s * s2, 0, s * c2).T
    Matrix([[s*sin(theta2), 0, s*cos(theta2)]])
    """
    return sp.ImmutableMatrix([i, j, k])


def integral(expr, upper):
    """The memo's integral along a link (or over shells), kept unevaluated for display.

    >>> integral(s ** 2, l2), integral(s ** 2, l2).doit()
    (Integral(s**2, (s, 0, l2)), l2**3/3)
    """
    return sp.Integral(expr, (s, 0, upper))


@dataclass(frozen=True)
class Quantity:
    """Which derived expression a printed equation claims to be.

    ``device`` is ``"no-offsets"`` or ``"offsets"``; ``bodies`` names one body or several
    whose values add (the memo's total potential energy and gravity torques); ``step`` is a
    field of :class:`chain3dof_cli.symbolic.derivation.BodyDerivation` or of
    :class:`chain3dof_cli.symbolic.lagrange.EulerLagrange`, or ``"height"`` (z of the centre of mass)
    or ``"inertia"`` (the coefficient of thetaddot_acceleration in T_joint); ``joint`` counts
    from 1; ``gravity`` is ``"general"`` (g1, g2, g3) or ``"simple"`` (g down the column).

    >>> derived(Quantity("no-offsets", ("link2",), "kinetic_energy"))
    l2**2*m2*thetadot1**2*sin(theta2)**2/6 + l2**2*m2*thetadot2**2/6
    """

    device: str
    bodies: tuple
    step: str
    joint: int = 0
    acceleration: int = 0
    gravity: str = "general"


class Slip(sp.Function):
    """A margin mark: ``Slip(n, fragment)`` is the printed ``fragment`` that erratum mark
    ``n`` of :mod:`chain3dof_cli.memo.errata` amends.  It marks a place; it changes nothing.

    >>> equation("link2.v2.second-form").page
    s**2*(thetadot2**2 + Slip(1, thetadot1**2))
    """

    nargs = 2


def slip(n, fragment):
    """Mark a printed fragment as the place of an erratum (see :class:`Slip`).

    >>> slip(1, td1 ** 2).args
    (1, thetadot1**2)
    """
    return Slip(sp.Integer(n), fragment)


def marks(expr):
    """The margin marks in an expression, by number.

    >>> marks(equation("link2.v2.second-form").page)
    {1: thetadot1**2}
    """
    return {int(m.args[0]): m.args[1] for m in expr.atoms(Slip)}


def amend(expr, fixes):
    """``expr`` with each marked fragment replaced: ``fixes[n]`` is the amended fragment, or
    a function of the printed one; unlisted marks keep what is printed.

    >>> amend(equation("link2.v2.second-form").page, {1: s2 ** 2 * td1 ** 2})
    s**2*(thetadot1**2*sin(theta2)**2 + thetadot2**2)
    """
    def replacement(mark):
        n, fragment = int(mark.args[0]), mark.args[1]
        fix = fixes.get(n, fragment)
        return fix(fragment) if callable(fix) else fix
    return expr.replace(lambda e: isinstance(e, Slip), replacement)


@dataclass(frozen=True)
class Equation:
    """One printed equation of the memo.

    >>> eq = equation("link2.v2.second-form")
    >>> eq.section, eq.quantity.step
    ('The second link', 'speed_squared')
    """

    id: str
    section: str
    label: str                 # LaTeX of the left-hand side, in its evident meaning
    page: object               # sympy expression or 3x1 Matrix as printed, with slip marks
    quantity: Quantity
    reading: str = ""          # how a garbled transcription was read, if it was

    @property
    def printed(self):
        """The right-hand side exactly as printed (margin marks removed).

        >>> equation("link2.v2.second-form").printed
        s**2*(thetadot1**2 + thetadot2**2)
        """
        return amend(self.page, {})

    @property
    def value(self):
        """The printed right-hand side with its integrals carried out.

        >>> equation("link2.T22").value == equation("link2.T22").printed     # no integral
        True
        """
        return self.printed.doit()

    @property
    def derived(self):
        """What the derivation says this quantity is.

        >>> equation("link2.v2.second-form").derived
        s**2*thetadot1**2*sin(theta2)**2 + s**2*thetadot2**2
        """
        return derived(self.quantity)


_PER_JOINT = {"dK_dtheta", "dK_dthetadot", "ddt_dK_dthetadot", "motion", "gravity"}


def _body_value(body, q):
    if q.step in _PER_JOINT:
        return getattr(body.euler_lagrange, q.step)[q.joint - 1]
    if q.step == "inertia":
        return sp.expand(body.motion[q.joint - 1]).coeff(kin.theta_ddot[q.acceleration - 1])
    if q.step == "height":
        return body.center_of_mass[2]
    return getattr(body, q.step)


def derived(quantity):
    """The derivation's expression for a :class:`Quantity`.

    >>> derived(Quantity("no-offsets", ("column",), "motion", joint=1))
    R**2*m1*thetaddot1/2
    """
    # Positional, as derivation.py itself calls it, so that lru_cache meets one key.
    d = derive(quantity.device == "offsets", True)
    value = reduce(operator.add, (_body_value(d.bodies[name], quantity)
                                  for name in quantity.bodies))
    return simple_gravity(value) if quantity.gravity == "simple" else value


def agrees(a, b):
    """Whether two expressions (or 3x1 vectors) are identically equal, exactly.

    >>> eq = equation("link2.v2.second-form")
    >>> agrees(eq.printed, eq.derived), agrees(1 - s2 ** 2, c2 ** 2)
    (False, True)
    """
    if isinstance(a, sp.MatrixBase) or isinstance(b, sp.MatrixBase):
        return a.shape == b.shape and all(same(x, y) for x, y in zip(a, b))
    return same(a, b)


# --- LaTeX for the left-hand sides -------------------------------------------------------

def _dtheta(K, i):
    return rf"\frac{{\partial {K}}}{{\partial \theta_{{{i}}}}}"


def _dthetadot(K, i):
    return rf"\frac{{\partial {K}}}{{\partial \dot{{\theta}}_{{{i}}}}}"


def _ddt(K, i):
    return rf"\frac{{d}}{{dt}}\left({_dthetadot(K, i)}\right)"


_EQUATIONS = []


def _eq(id, section, label, page, quantity, reading=""):
    _EQUATIONS.append(Equation(id, section, label, page, quantity, reading))


def _on(device, *bodies, gravity="general"):
    """A maker of Quantities for one device and body (or sum of bodies)."""
    def make(step, joint=0, acceleration=0):
        return Quantity(device, bodies, step, joint, acceleration, gravity)
    return make


_GARBLED_ANGLE = (r"printed as a partial with respect to $\dot\theta_{i}$; the partial with "
                  r"respect to the angle $\theta_{i}$ is meant (it is the one that is {what})")
_GARBLED_RATE = (r"printed as a partial with respect to $\theta_{i}$; the partial with "
                 r"respect to the rate $\dot\theta_{i}$ is meant (it is linear in the rates)")
_GARBLED_DOT_S = (r"the transcription puts dots on $s_2$, $s_{23}$ and $s$; the page means "
                  r"$s_2$, $s_{23}$ and the distance $s$ (no time derivative belongs there)")


def _angle(i, what):
    return _GARBLED_ANGLE.format(i=i, what=what)


def _rate(i):
    return _GARBLED_RATE.format(i=i)


# --- The upright column ------------------------------------------------------------------

_section = "The upright column"
_column = _on("no-offsets", "column")
I1 = m1 * R**2 / 2
_eq("column.I1", _section, "I_1", I1, _column("inertia", 1, 1))
_eq("column.v2", _section, r"v^2", (s * td1)**2, _column("speed_squared"))
_eq("column.K.integral", _section, "K_1", m1 / R**2 * td1**2 * integral(s**3, R),
    _column("kinetic_energy"), reading="the memo writes $m$ for the column's mass $m_1$")
_eq("column.K", _section, "K_1", sp.Rational(1, 2) * (m1 * R**2 / 2) * td1**2,
    _column("kinetic_energy"), reading="the memo writes $m$ for the column's mass $m_1$")

_section = "Actuator torques required to support motion of link 1"
_eq("column.dK_dtheta1", _section, _dtheta("K_1", 1), sp.S.Zero, _column("dK_dtheta", 1))
_eq("column.dK_dthetadot1", _section, _dthetadot("K_1", 1), I1 * td1, _column("dK_dthetadot", 1))
_eq("column.T11", _section, r"\tau_{11}", I1 * tdd1, _column("motion", 1))

# --- The second link ---------------------------------------------------------------------

_section = "The second link"
_link2 = _on("no-offsets", "link2")
_eq("link2.r", _section, r"\underline{r}", s * vec(c1 * s2, s1 * s2, c2), _link2("position"))
_eq("link2.v", _section, r"\underline{v}",
    s * vec(-s1 * td1 * s2 + c1 * c2 * td2, c1 * td1 * s2 + s1 * c2 * td2, -s2 * td2),
    _link2("velocity"))
_eq("link2.v2.first-form", _section, "v^2",
    s**2 * ((-s1 * td1 * s2 + c1 * c2 * td2)**2 + (c1 * td1 * s2 + s1 * c2 * td2)**2
            + (s2 * td2)**2),
    _link2("speed_squared"))
_eq("link2.v2.second-form", _section, "v^2", s**2 * (slip(1, td1**2) + td2**2),
    _link2("speed_squared"))
_eq("link2.K.first-form", _section, "K_2",
    sp.Rational(1, 2) * m2 / l2 * (s2**2 * td1**2 + td2**2) * integral(s**2, l2),
    _link2("kinetic_energy"))
_eq("link2.K.second-form", _section, "K_2", m2 * l2**2 / 6 * (slip(1, td1**2) + td2**2),
    _link2("kinetic_energy"))

_section = "Actuator torques required to support motion of link 2"
_eq("link2.dK_dtheta1", _section, _dtheta("K_2", 1), sp.S.Zero, _link2("dK_dtheta", 1),
    reading=_angle(1, "zero"))
_eq("link2.dK_dtheta2", _section, _dtheta("K_2", 2), m2 * l2**2 / 3 * (s2 * c2 * td1**2),
    _link2("dK_dtheta", 2), reading=_angle(2, "quadratic in the rates"))
_eq("link2.dK_dthetadot1", _section, _dthetadot("K_2", 1), m2 * l2**2 / 3 * (s2**2 * td1),
    _link2("dK_dthetadot", 1))
_eq("link2.dK_dthetadot2", _section, _dthetadot("K_2", 2), m2 * l2**2 / 3 * td2,
    _link2("dK_dthetadot", 2))
_eq("link2.ddt_dK_dthetadot1", _section, _ddt("K_2", 1),
    m2 * l2**2 / 3 * (2 * s2 * c2 * td2 * td1 + s2**2 * tdd1), _link2("ddt_dK_dthetadot", 1))
_eq("link2.ddt_dK_dthetadot2", _section, _ddt("K_2", 2), m2 * l2**2 / 3 * tdd2,
    _link2("ddt_dK_dthetadot", 2))
_eq("link2.T12", _section, r"\tau_{12}", m2 * l2**2 / 3 * (s2**2 * tdd1 + 2 * s2 * c2 * td1 * td2),
    _link2("motion", 1))
_eq("link2.T22", _section, r"\tau_{22}", m2 * l2**2 / 3 * (tdd2 - s2 * c2 * td1**2),
    _link2("motion", 2))

_section = "Analysis of torque components"
_eq("link2.I11", _section, "I_{11}", m2 * l2**2 * s2**2 / 3, _link2("inertia", 1, 1))
_eq("link2.I22", _section, "I_{22}", m2 * l2**2 / 3, _link2("inertia", 2, 2))

# --- The third and last link -------------------------------------------------------------

_section = "The third and last link"
_link3 = _on("no-offsets", "link3")
_eq("link3.r", _section, r"\underline{r}",
    vec(c1 * (l2 * s2 + s * s23), s1 * (l2 * s2 + s * s23), l2 * c2 + s * c23),
    _link3("position"))
_eq("link3.v", _section, r"\underline{v}",
    vec(-s1 * td1 * (l2 * s2 + s * s23) + c1 * (l2 * c2 * td2 + s * c23 * (td2 + td3)),
        c1 * td1 * (l2 * s2 + s * s23) + s1 * (l2 * c2 * td2 + s * c23 * (td2 + td3)),
        -l2 * s2 * td2 - s * s23 * (td2 + td3)),
    _link3("velocity"))
_eq("link3.v2.first-form", _section, "v^2",
    td1**2 * (l2 * s2 + s * s23)**2 + (l2 * c2 * td2 + s * c23 * (td2 + td3))**2
    + (-l2 * s2 * td2 - s * s23 * (td2 + td3))**2,
    _link3("speed_squared"))
_eq("link3.v2.second-form", _section, "v^2",
    (l2**2 * s2**2 + 2 * l2 * s2 * s23 * s + s23**2 * s**2) * td1**2 + l2**2 * td2**2
    + 2 * l2 * c3 * td2 * (td2 + td3) * s + (td2 + td3)**2 * s**2,
    _link3("speed_squared"), reading=_GARBLED_DOT_S)
_eq("link3.K.first-form", _section, "K_3",
    m3 / 2 * ((l2**2 * s2**2 + l2 * l3 * s2 * s23 + l3**2 / 3 * s23**2) * td1**2
              + l2**2 * td2**2 + l2 * l3 * c3 * td2 * (td2 + td3)
              + l3**2 / 3 * (td2 + td3)**2),
    _link3("kinetic_energy"), reading=_GARBLED_DOT_S)
_eq("link3.K.second-form", _section, "K_3",
    m3 / 2 * ((l2**2 * s2**2 + l2 * l3 * s2 * s23 + l3**2 / 3 * s23**2) * td1**2
              + (l2**2 + l2 * l3 * c3 + l3**2 / 3) * td2**2
              + (l2 * l3 * c3 + 2 * l3**2 / 3) * td2 * td3 + (l3**2 / 3) * td3**2),
    _link3("kinetic_energy"), reading=_GARBLED_DOT_S)

_section = "Partial derivatives needed"
_eq("link3.dK_dtheta1", _section, _dtheta("K_3", 1), sp.S.Zero, _link3("dK_dtheta", 1))
_eq("link3.dK_dtheta2", _section, _dtheta("K_3", 2),
    m3 / 2 * (2 * l2**2 * s2 * c2 + l2 * l3 * (c2 * s23 + s2 * c23)
              + 2 * l3**2 / 3 * s23 * c23) * slip(1, td1),
    _link3("dK_dtheta", 2))
_eq("link3.dK_dtheta3", _section, _dtheta("K_3", 3),
    m3 / 2 * ((l2 * l3 * s2 * c23 + 2 * l3**2 / 3 * s23 * c23) * td1**2
              + (-l2 * l3 * s3) * td2**2 + (-l2 * l3 * s3) * td2 * td3),
    _link3("dK_dtheta", 3))
_eq("link3.dK_dthetadot1", _section, _dthetadot("K_3", 1),
    m3 / 2 * (2 * (l2**2 * s2**2 + l2 * l3 * s2 * s23 + l3**2 / 3 * s23**2) * td1),
    _link3("dK_dthetadot", 1), reading=_rate(1))
_eq("link3.dK_dthetadot2", _section, _dthetadot("K_3", 2),
    m3 / 2 * (2 * (l2**2 + l2 * l3 * c3 + l3**2 / 3) * td2
              + (l2 * l3 * c3 + 2 * l3**2 / 3) * td3),
    _link3("dK_dthetadot", 2), reading=_rate(2))
_eq("link3.dK_dthetadot3", _section, _dthetadot("K_3", 3),
    m3 / 2 * ((l2 * l3 * c3 + 2 * l3**2 / 3) * td2 + 2 * l3**2 / 3 * td3),
    _link3("dK_dthetadot", 3), reading=_rate(3))
_eq("link3.ddt_dK_dthetadot1", _section, _ddt("K_3", 1),
    m3 / 2 * (2 * (l2**2 * s2**2 + l2 * l3 * s2 * s23 + l3**2 / 3 * s23**2) * slip(1, td1)
              + 2 * (2 * l2**2 * s2 * c2 * td2
                     + l2 * l3 * (c2 * td2 * s23 + s2 * c23 * (td2 + td3))
                     + 2 * l3**2 / 3 * s23 * c23 * (td2 + td3)) * td1),
    _link3("ddt_dK_dthetadot", 1))
_eq("link3.ddt_dK_dthetadot2", _section, _ddt("K_3", 2),
    m3 / 2 * (2 * (l2**2 + l2 * l3 * c3 + l3**2 / 3) * tdd2
              + (l2 * l3 * c3 + 2 * l3**2 / 3) * tdd3
              + 2 * (-l2 * l3 * s3 * td3) * td2 + (-l2 * l3 * s3 * td3) * td3),
    _link3("ddt_dK_dthetadot", 2))
_eq("link3.ddt_dK_dthetadot3", _section, _ddt("K_3", 3),
    m3 / 2 * ((l2 * l3 * c3 + 2 * l3**2 / 3) * tdd2 + 2 * l3**2 / 3 * tdd3
              + (-l2 * l3 * s3 * td3) * td2),
    _link3("ddt_dK_dthetadot", 3))

_section = "Actuator torques required to support motion of link 3"
_eq("link3.T13", _section, "T_{13}",
    m3 / 2 * (2 * (l2**2 * s2**2 + l2 * l3 * s2 * s23 + l3**2 / 3 * s23**2) * tdd1
              + 2 * (2 * l2**2 * s2 * c2 + l2 * l3 * (c2 * s23 + s2 * c23)
                     + 2 * l3**2 / 3 * s23 * c23) * td1 * td2
              + 2 * (l2 * l3 * s2 * c23 + 2 * l3**2 / 3 * s23 * c23) * td3 * td1),
    _link3("motion", 1))
_eq("link3.T23", _section, "T_{23}",
    m3 / 2 * (2 * (l2**2 + l2 * l3 * c3 + l3**2 / 3) * tdd2
              + (l2 * l3 * c3 + 2 * l3**2 / 3) * tdd3
              - (2 * l2**2 * s2 * c2 + l2 * l3 * (c2 * s23 + s2 * c23)
                 + 2 * l3**2 / 3 * s23 * c23) * td1**2
              - 2 * l2 * l3 * s3 * td2 * td3 - l2 * l3 * s3 * td3**2),
    _link3("motion", 2),
    reading="both line breaks print the minus twice (end of line, start of next): one "
            "minus each, by the convention of repeating an operator at a break")
_eq("link3.T33", _section, "T_{33}",
    m3 / 2 * ((l2 * l3 * c3 + 2 * l3**2 / 3) * tdd2 + 2 * l3**2 / 3 * tdd3
              - (l2 * l3 * s2 * c23 + 2 * l3**2 / 3 * s23 * c23) * td1**2
              + (l2 * l3 * s3) * td2**2),
    _link3("motion", 3))

# --- Gravity, simple case ----------------------------------------------------------------

_section = "Gravitational torque components in simple case"
_simple2 = _on("no-offsets", "link2", gravity="simple")
_simple3 = _on("no-offsets", "link3", gravity="simple")
_simple = _on("no-offsets", "link2", "link3", gravity="simple")
_eq("gravity-simple.z2", _section, "z_2", l2 / 2 * c2, _simple2("height"))
_eq("gravity-simple.z3", _section, "z_3", l2 * c2 + l3 / 2 * c23, _simple3("height"))
_eq("gravity-simple.P", _section, "P", g * (m2 * l2 / 2 * c2 + m3 * (l2 * c2 + l3 / 2 * c23)),
    _simple("potential_energy"))
_eq("gravity-simple.T2g", _section, r"\tau_{2g}",
    g * (m2 * l2 / 2 * s2 + m3 * (l2 * s2 + l3 / 2 * s23)), _simple("gravity", 2))
_eq("gravity-simple.T3g", _section, r"\tau_{3g}", g * (m3 * l3 / 2 * s23), _simple("gravity", 3))

# --- Gravity, general case ---------------------------------------------------------------

_section = "Gravity compensation in general case"
_general2 = _on("no-offsets", "link2")
_general3 = _on("no-offsets", "link3")
_general = _on("no-offsets", "link2", "link3")
_eq("gravity.r2", _section, r"\underline{r}_2", l2 / 2 * vec(c1 * s2, s1 * s2, c2),
    _general2("center_of_mass"))
_eq("gravity.P2", _section, "P_2", -m2 * l2 / 2 * (c1 * s2 * g1 + s1 * s2 * g2 + c2 * g3),
    _general2("potential_energy"))
_eq("gravity.r3", _section, r"\underline{r}_3",
    vec(c1 * (l2 * s2 + l3 / 2 * s23), s1 * (l2 * s2 + l3 / 2 * s23), l2 * c2 + l3 / 2 * c23),
    _general3("center_of_mass"))
_eq("gravity.P3", _section, "P_3",
    -m3 * (c1 * (l2 * s2 + l3 / 2 * s23) * g1 + s1 * (l2 * s2 + l3 / 2 * s23) * g2
           + (l2 * c2 + l3 / 2 * c23) * g3),
    _general3("potential_energy"))
_eq("gravity.T1g", _section, "T_{1g}",
    s1 * (-m2 * l2 / 2 * s2 - m3 * (l2 * s2 + l3 / 2 * s23)) * g1
    + c1 * (m2 * l2 / 2 * s2 + m3 * (l2 * s2 + l3 / 2 * s23)) * g2,
    _general("gravity", 1))
_eq("gravity.T2g", _section, "T_{2g}",
    c1 * (m2 * l2 / 2 * c2 + m3 * (l2 * c2 + l3 / 2 * c23)) * g1
    + s1 * (m2 * l2 / 2 * c2 + m3 * (l2 * c2 + l3 / 2 * c23)) * g2
    + (-m2 * l2 / 2 * s2 - m3 * (l2 * s2 + l3 / 2 * s23)) * g3,
    _general("gravity", 2))
_eq("gravity.T3g", _section, "T_{3g}",
    m3 * (c1 * (l3 / 2 * c23) * g1 + s1 * (l3 / 2 * c23) * g2 - l3 / 2 * s23 * g3),
    _general("gravity", 3))

# --- The loads ---------------------------------------------------------------------------

_section = "Mass concentration at the end of link 2"
_load2 = _on("no-offsets", "load2")
_eq("load2.v2", _section, "v^2", l2**2 * (s2**2 * td1**2 + td2**2), _load2("speed_squared"))
_eq("load2.K", _section, "K_2'", sp.Rational(1, 2) * M2 * l2**2 * (s2**2 * td1**2 + td2**2),
    _load2("kinetic_energy"))
_eq("load2.T1", _section, "T_1'", M2 * l2**2 * (s2**2 * tdd1 + 2 * s2 * c2 * td1 * td2),
    _load2("motion", 1))
_eq("load2.T2", _section, "T_2'", M2 * l2**2 * (tdd2 - s2 * c2 * td1**2), _load2("motion", 2))

_section = "Mass concentration at the end of link 3 -- load carried"
_load3 = _on("no-offsets", "load3")
_eq("load3.v2", _section, "v^2",
    (l2 * s2 + l3 * s23)**2 * td1**2 + l2**2 * td2**2 + 2 * l2 * l3 * c3 * td2 * (td2 + td3)
    + l3**2 * (td2 + td3)**2,
    _load3("speed_squared"))
_eq("load3.K", _section, "K_3'",
    sp.Rational(1, 2) * M3 * ((l2 * s2 + l3 * s23)**2 * td1**2
                              + (l2**2 + 2 * l2 * l3 * c3 + l3**2) * td2**2
                              + 2 * l3 * (l2 * c3 + l3) * td2 * td3 + l3**2 * td3**2),
    _load3("kinetic_energy"))
_eq("load3.dK_dtheta1", _section, _dtheta("K_3'", 1), sp.S.Zero, _load3("dK_dtheta", 1))
_eq("load3.dK_dtheta2", _section, _dtheta("K_3'", 2),
    M3 * ((l2 * s2 + l3 * s23) * (l2 * c2 + l3 * c23) * td1**2), _load3("dK_dtheta", 2))
_eq("load3.dK_dtheta3", _section, _dtheta("K_3'", 3),
    M3 * ((l2 * s2 + l3 * s23) * l3 * c23 * td1**2 - l2 * l3 * s3 * td2**2
          - l2 * l3 * s3 * td2 * td3),
    _load3("dK_dtheta", 3))
_eq("load3.dK_dthetadot1", _section, _dthetadot("K_3'", 1), M3 * ((l2 * s2 + l3 * s23)**2 * td1),
    _load3("dK_dthetadot", 1))
_eq("load3.dK_dthetadot2", _section, _dthetadot("K_3'", 2),
    M3 * ((slip(1, l2) + 2 * l2 * l3 * c3 + l3**2) * td2 + l3 * (l2 * c3 + l3) * td3),
    _load3("dK_dthetadot", 2))
_eq("load3.dK_dthetadot3", _section, _dthetadot("K_3'", 3),
    M3 * (l3 * (l2 * c3 + l3) * td2 + l3**2 * td3), _load3("dK_dthetadot", 3))
_eq("load3.ddt_dK_dthetadot1", _section, _ddt("K_3'", 1),
    M3 * ((l2 * s2 + l3 * s23)**2 * tdd1
          + 2 * (l2 * s2 + l3 * s23) * (l2 * c2 * td2 + l3 * c23 * (td2 + td3)) * td1),
    _load3("ddt_dK_dthetadot", 1))
_eq("load3.ddt_dK_dthetadot2", _section, _ddt("K_3'", 2),
    M3 * ((l2**2 + 2 * l2 * l3 * c3 + l3**2) * tdd2 + l3 * (l2 * c3 + l3) * tdd3
          - 2 * l2 * l3 * s3 * td2 * td3 - l2 * l3 * s3 * td3**2),
    _load3("ddt_dK_dthetadot", 2))
_eq("load3.ddt_dK_dthetadot3", _section, _ddt("K_3'", 3),
    M3 * (l3 * (l2 * c3 + l3) * tdd2 + l3**2 * tdd3 - l2 * l3 * s3 * td2 * td3),
    _load3("ddt_dK_dthetadot", 3))
_eq("load3.T1", _section, "T_1'",
    M3 * ((l2 * s2 + l3 * s23)**2 * tdd1
          + 2 * (l2 * s2 + l3 * s23) * (l2 * c2 + l3 * c23) * td1 * td2
          + 2 * l3 * c23 * (l2 * s2 + l3 * s23) * td3 * td1),
    _load3("motion", 1))
_eq("load3.T2", _section, "T_2'",
    M3 * ((l2**2 + 2 * l2 * l3 * c3 + l3**2) * tdd2 + l3 * (l2 * c3 + l3) * tdd3
          - (l2 * s2 + l3 * s23) * (l2 * c2 + l3 * c23) * td1**2
          - 2 * l2 * l3 * s3 * td2 * td3 - l2 * l3 * s3 * td3**2),
    _load3("motion", 2))
_eq("load3.T3", _section, "T_3'",
    M3 * (l3 * (l2 * c3 + l3) * tdd2 + l3**2 * tdd3
          - l3 * c23 * (l2 * s2 + l3 * s23) * td1**2 + l2 * l3 * s3 * td2**2),
    _load3("motion", 3))

_section = "Gravity compensation for the mass concentrations at the ends of link 2 and link 3"
_mass2 = _on("no-offsets", "load2")
_mass3 = _on("no-offsets", "load3")
_masses = _on("no-offsets", "load2", "load3")
_eq("load-gravity.R2", _section, r"\underline{R}_2", l2 * vec(c1 * s2, s1 * s2, c2),
    _mass2("center_of_mass"),
    reading=r"the transcription underlines $\ell_2$ as if a vector; it is the length")
_eq("load-gravity.P2", _section, "P_2'", -M2 * l2 * (c1 * s2 * g1 + s1 * s2 * g2 + c2 * g3),
    _mass2("potential_energy"))
_eq("load-gravity.R3", _section, r"\underline{R}_3",
    vec(c1 * (l2 * s2 + l3 * s23), s1 * (l2 * s2 + l3 * s23), l2 * c2 + l3 * c23),
    _mass3("center_of_mass"))
_eq("load-gravity.P3", _section, "P_3'",
    -M3 * (c1 * (l2 * s2 + l3 * s23) * g1 + s1 * (l2 * s2 + l3 * s23) * g2
           + (l2 * c2 + l3 * c23) * g3),
    _mass3("potential_energy"))
_eq("load-gravity.T1g", _section, r"\tau_{1g}",
    s1 * (-M2 * l2 * s2 - M3 * (l2 * s2 + l3 * s23)) * g1
    + c1 * (M2 * l2 * s2 + M3 * (l2 * s2 + l3 * s23)) * g2,
    _masses("gravity", 1))
_eq("load-gravity.T2g", _section, "T'_{2g}",
    c1 * (M2 * l2 * c2 + M3 * (l2 * c2 + l3 * c23)) * g1
    + s1 * (M2 * l2 * c2 + M3 * (l2 * c2 + l3 * c23)) * g2
    - (M2 * l2 * s2 + M3 * (l2 * s2 + l3 * s23)) * g3,
    _masses("gravity", 2))
_eq("load-gravity.T3g", _section, "T'_{3g}",
    M3 * (l3 * c1 * c23 * g1 + l3 * s1 * c23 * g2 - l3 * s23 * g3), _masses("gravity", 3))

# --- The device with offsets: link 2 -----------------------------------------------------

_section = "The second link in a device with offsets"
_olink2 = _on("offsets", "link2")
_eq("offsets.link2.r", _section, r"\underline{r}",
    vec(s * c1 * s2 - delta2 * s1, s * s1 * s2 + delta2 * c1, s * c2), _olink2("position"))
_eq("offsets.link2.v", _section, r"\underline{v}",
    vec(-s * s1 * td1 * s2 + s * c1 * c2 * td2 - delta2 * c1 * td1,
        s * c1 * td1 * s2 + s * s1 * c2 * td2 - delta2 * s1 * td1,
        -s * s2 * td2),
    _olink2("velocity"))
_eq("offsets.link2.v2.first-form", _section, "v^2",
    s**2 * s2**2 * td1**2 + (s * c2 * td2 - delta2 * td1)**2 + s**2 * s2**2 * td2**2,
    _olink2("speed_squared"))
_eq("offsets.link2.v2.second-form", _section, "v^2",
    (delta2**2 + s**2 * s2**2) * td1**2 - 2 * s * delta2 * c2 * td1 * td2 + s**2 * td2**2,
    _olink2("speed_squared"))
_eq("offsets.link2.K", _section, "K_2",
    sp.Rational(1, 2) * m2 * ((delta2**2 + l2**2 / 3 * s2**2) * td1**2
                              - l2 * delta2 * c2 * td1 * td2 + l2**2 / 3 * td2**2),
    _olink2("kinetic_energy"))

_section = "Actuator torques required to support motion of link 2"
_eq("offsets.link2.dK_dtheta1", _section, _dtheta("K_2", 1), sp.S.Zero, _olink2("dK_dtheta", 1),
    reading=_angle(1, "zero"))
_eq("offsets.link2.dK_dtheta2", _section, _dtheta("K_2", 2),
    m2 / 2 * (2 * l2**2 / 3 * s2 * c2 * td1**2 + l2 * delta2 * s2 * td1 * td2),
    _olink2("dK_dtheta", 2), reading=_angle(2, "quadratic in the rates"))
_eq("offsets.link2.dK_dthetadot1", _section, _dthetadot("K_2", 1),
    m2 / 2 * (2 * (delta2**2 + l2**2 / 3 * s2**2) * td1 - l2 * delta2 * c2 * td2),
    _olink2("dK_dthetadot", 1))
_eq("offsets.link2.dK_dthetadot2", _section, _dthetadot("K_2", 2),
    m2 / 2 * (-l2 * delta2 * c2 * td1 + 2 * l2**2 / 3 * td2), _olink2("dK_dthetadot", 2))
_OFFSETS_LINK2_T12 = m2 / 2 * (2 * (delta2**2 + l2**2 / 3 * s2**2) * tdd1
                               - l2 * delta2 * c2 * tdd2 + 4 * l2**2 / 3 * s2 * c2 * td1 * td2
                               + l2 * delta2 * s2 * td2**2)
# The memo prints the same right-hand side for d/dt(dK2/d thetadot1) and for tau_12.
_eq("offsets.link2.ddt_dK_dthetadot1", _section, _ddt("K_2", 1), _OFFSETS_LINK2_T12,
    _olink2("ddt_dK_dthetadot", 1))
_eq("offsets.link2.ddt_dK_dthetadot2", _section, _ddt("K_2", 2),
    m2 / 2 * (-l2 * delta2 * c2 * tdd1 + 2 * l2**2 / 3 * tdd2 + l2 * delta2 * s2 * td1 * td2),
    _olink2("ddt_dK_dthetadot", 2))
_eq("offsets.link2.T12", _section, r"\tau_{12}", _OFFSETS_LINK2_T12, _olink2("motion", 1))
_eq("offsets.link2.T22", _section, r"\tau_{22}",
    m2 / 2 * (-l2 * delta2 * c2 * tdd1 + 2 * l2**2 / 3 * tdd2
              - 2 * l2**2 / 3 * s2 * c2 * td1**2),
    _olink2("motion", 2))

# --- The device with offsets: link 3 -----------------------------------------------------

_section = "The third link in a device with offsets"
_olink3 = _on("offsets", "link3")
_eq("offsets.link3.r", _section, r"\underline{r}",
    vec((l2 * s2 + s * s23) * c1 - delta3 * s1, (l2 * s2 + s * s23) * s1 + delta3 * c1,
        l2 * c2 + s * c23),
    _olink3("position"))
_eq("offsets.link3.v", _section, r"\underline{v}",
    vec(-(l2 * s2 + s * s23) * s1 * td1 - delta3 * c1 * td1
        + (l2 * c2 * td2 + s * c23 * (td2 + td3)) * c1,
        (l2 * s2 + s * s23) * c1 * td1 - delta3 * s1 * td1
        + (l2 * c2 * td2 + s * c23 * (td2 + td3)) * s1,
        -l2 * s2 * td2 - s * s23 * (td2 + td3)),
    _olink3("velocity"), reading=_GARBLED_DOT_S)
_eq("offsets.link3.v2.first-form", _section, "v^2",
    (l2 * s2 + s * s23)**2 * td1**2
    + (-delta3 * td1 + l2 * c2 * td2 + s * c23 * (td2 + td3))**2
    + (-l2 * s2 * td2 - s * s23 * (td2 + td3))**2,
    _olink3("speed_squared"), reading=_GARBLED_DOT_S)
_eq("offsets.link3.v2.second-form", _section, "v^2",
    (l2 * s2 + s * s23)**2 * td1**2 + delta3**2 * td1**2 + l2**2 * td2**2
    + s**2 * (td2 + td3)**2 - 2 * delta3 * l2 * c2 * td1 * td2
    + 2 * s * l2 * c3 * td2 * (td2 + td3) - 2 * delta3 * s * c23 * td1 * (td2 + td3),
    _olink3("speed_squared"))
_eq("offsets.link3.v2.third-form", _section, "v^2",
    (l2**2 * s2**2 + 2 * s * l2 * s2 * s23 + s**2 * s23**2 + delta3**2) * td1**2
    - 2 * delta3 * (l2 * c2 + s * c23) * td1 * td2
    + (l2**2 + 2 * s * l2 * c3 + s**2) * td2**2 + (2 * s * l2 * c3 + 2 * s**2) * td2 * td3
    + (s**2) * td3**2 - 2 * s * delta3 * c23 * td3 * td1,
    _olink3("speed_squared"))
_eq("offsets.link3.K", _section, "K_3",
    m3 / 2 * ((l2**2 * s2**2 + l2 * l3 * s2 * s23 + l3**2 / 3 * s23**2 + delta3**2) * td1**2
              - delta3 * (2 * l2 * c2 + l3 * c23) * td1 * td2
              + (l2**2 + l2 * l3 * c3 + l3**2 / 3) * td2**2
              + (l2 * l3 * c3 + 2 * l3**2 / 3) * td2 * td3 + (l3**2 / 3) * td3**2
              - delta3 * (l3 * c23) * td3 * td1),
    _olink3("kinetic_energy"))

_section = "Partial derivatives needed"
_eq("offsets.link3.dK_dtheta1", _section, _dtheta("K_3", 1), sp.S.Zero, _olink3("dK_dtheta", 1))
_eq("offsets.link3.dK_dtheta2", _section, _dtheta("K_3", 2),
    m3 / 2 * ((2 * l2**2 * s2 * c2 + l2 * l3 * (c2 * s23 + s2 * c23)
               + 2 * l3**2 / 3 * s23 * c23) * td1**2
              + delta3 * (2 * l2 * s2 + l3 * s23) * td1 * td2
              + delta3 * l3 * s23 * td3 * td1),
    _olink3("dK_dtheta", 2))
_eq("offsets.link3.dK_dtheta3", _section, _dtheta("K_3", 3),
    m3 / 2 * ((l2 * l3 * s2 * c23 + 2 * l3**2 / 3 * s23 * c23) * td1**2
              + delta3 * (l3 * s23) * td1 * td2 - (l2 * l3 * s3) * td2**2
              - (l2 * l3 * s3) * td2 * td3 + delta3 * (l3 * s23) * td3 * td1),
    _olink3("dK_dtheta", 3))
_eq("offsets.link3.dK_dthetadot1", _section, _dthetadot("K_3", 1),
    m3 / 2 * (2 * (l2**2 * s2**2 + l2 * l3 * s2 * s23 + l3**2 / 3 * s23**2 + delta3**2) * td1
              - delta3 * (2 * l2 * c2 + l3 * c23) * td2 - delta3 * (l3 * c23) * td3),
    _olink3("dK_dthetadot", 1))
_eq("offsets.link3.dK_dthetadot2", _section, _dthetadot("K_3", 2),
    m3 / 2 * (-delta3 * (2 * l2 * c2 + l3 * c23) * td1
              + 2 * (l2**2 + l2 * l3 * c3 + l3**2 / 3) * td2
              + (l2 * l3 * c3 + 2 * l3**2 / 3) * td3),
    _olink3("dK_dthetadot", 2))
_eq("offsets.link3.dK_dthetadot3", _section, _dthetadot("K_3", 3),
    m3 / 2 * ((l2 * l3 * c3 + 2 * l3**2 / 3) * td2 + 2 * l3**2 / 3 * td3
              - delta3 * (l3 * c23) * td1),
    _olink3("dK_dthetadot", 3))
_eq("offsets.link3.ddt_dK_dthetadot1", _section, _ddt("K_3", 1),
    m3 / 2 * (2 * (l2**2 * s2**2 + l2 * l3 * s2 * s23 + l3**2 / 3 * s23**2 + delta3**2) * tdd1
              - delta3 * (2 * l2 * c2 + l3 * c23) * tdd2 - delta3 * (l3 * c23) * tdd3
              # The page closes the bracket of 2(...) before its last term and its factor
              # thetadot1; transcribed as printed (balanced, so it has a literal meaning).
              + 2 * slip(1, 2 * l2**2 * s2 * c2 * td2
                         + l2 * l3 * (c2 * td2 * s23 + s2 * c23 * (td2 + td3)))
              + slip(2, 2 * l3**2 / 3 * s23 * c23 * (td2 + td3) * td1)
              + delta3 * (2 * l2 * s2 * td2 + l3 * s23 * (td2 + td3)) * td2
              + delta3 * (l3 * s23 * (td2 + td3)) * td3),
    _olink3("ddt_dK_dthetadot", 1))
_eq("offsets.link3.ddt_dK_dthetadot2", _section, _ddt("K_3", 2),
    m3 / 2 * (-delta3 * (2 * l2 * c2 + l3 * c23) * tdd1
              + 2 * (l2**2 + l2 * l3 * c3 + l3**2 / 3) * tdd2
              + (l2 * l3 * c3 + 2 * l3**2 / 3) * tdd3
              + delta3 * (2 * l2 * s2 * td2 + l3 * s23 * (td2 + td3)) * td1
              - 2 * (l2 * l3 * s3 * td3) * td2 - (l2 * l3 * s3 * td3) * td3),
    _olink3("ddt_dK_dthetadot", 2))
_eq("offsets.link3.ddt_dK_dthetadot3", _section, _ddt("K_3", 3),
    m3 / 2 * ((l2 * l3 * c3 + 2 * l3**2 / 3) * tdd2 + 2 * l3**2 / 3 * tdd3
              - delta3 * (l3 * c23) * tdd1 - (l2 * l3 * s3 * td3) * td2
              + delta3 * (l3 * s23 * (td2 + td3)) * td1),
    _olink3("ddt_dK_dthetadot", 3))

_section = "Actuator torques required to support motion of link 3"
_eq("offsets.link3.T13", _section, "T_{13}",
    m3 / 2 * (2 * (l2**2 * s2**2 + l2 * l3 * s2 * s23 + l3**2 / 3 * s23**2 + delta3**2) * tdd1
              - delta3 * (2 * l2 * c2 + l3 * c23) * tdd2 - delta3 * (l3 * c23) * tdd3
              + 2 * (2 * l2**2 * s2 * c2 + l2 * l3 * (c2 * s23 + s2 * c23)
                     + 2 * l3**2 / 3 * s23 * c23) * td1 * td2
              + delta3 * (2 * l2 * s2 + l3 * s23) * td2**2
              + 2 * delta3 * l3 * s23 * td2 * td3 + delta3 * l3 * s23 * td3**2
              + 2 * l3 * c23 * (l2 * s2 + 2 * l3 / 3 * s23) * td3 * td1),
    _olink3("motion", 1))
_eq("offsets.link3.T23", _section, "T_{23}",
    m3 / 2 * (-delta3 * (2 * l2 * c2 + l3 * c23) * tdd1
              + 2 * (l2**2 + l2 * l3 * c3 + l3**2 / 3) * tdd2
              + (l2 * l3 * c3 + 2 * l3**2 / 3) * tdd3
              - (2 * l2**2 * s2 * c2 + l2 * l3 * (c2 * s23 + s2 * c23)
                 + 2 * l3**2 / 3 * s23 * c23) * td1**2
              - 2 * (l2 * l3 * s3) * td2 * td3 - (l2 * l3 * s3) * td3**2),
    _olink3("motion", 2))
_eq("offsets.link3.T33", _section, "T_{33}",
    m3 / 2 * (-delta3 * (l3 * c23) * tdd1 + (l2 * l3 * c3 + 2 * l3**2 / 3) * tdd2
              + 2 * l3**2 / 3 * tdd3 - l3 * c23 * (l2 * s2 + 2 * l3 / 3 * s23) * td1**2
              + (l2 * l3 * s3) * td2**2),
    _olink3("motion", 3))

# --- The device with offsets: gravity ----------------------------------------------------

_section = "Torques required to support gravitational forces"
_ogravity2 = _on("offsets", "link2")
_ogravity3 = _on("offsets", "link3")
_ogravity = _on("offsets", "link2", "link3")
_eq("offsets.gravity.r2", _section, "r_2",
    vec(l2 / 2 * c1 * s2 - delta2 * s1, l2 / 2 * s1 * s2 + delta2 * c1, l2 / 2 * c2),
    _ogravity2("center_of_mass"))
_eq("offsets.gravity.P2", _section, "P_2",
    -m2 * ((l2 / 2 * c1 * s2 - delta2 * s1) * g1 + (l2 / 2 * s1 * s2 + delta2 * c1) * g2
           + (l2 / 2 * c2) * g3),
    _ogravity2("potential_energy"))
_eq("offsets.gravity.r3", _section, "r_3",
    vec((l2 * s2 + l3 / 2 * s23) * c1 - delta3 * s1, (l2 * s2 + l3 / 2 * s23) * s1
        + delta3 * c1, l2 * c2 + l3 / 2 * c23),
    _ogravity3("center_of_mass"))
_eq("offsets.gravity.P3", _section, "P_3",
    -m3 * (((l2 * s2 + l3 / 2 * s23) * c1 - delta3 * s1) * g1
           + ((l2 * s2 + l3 / 2 * s23) * s1 + delta3 * c1) * g2
           + (l2 * c2 + l3 / 2 * c23) * g3),
    _ogravity3("potential_energy"))
_eq("offsets.gravity.T1g", _section, "T_{1g}",
    g1 * (-m2 * (l2 / 2 * s1 * s2 + delta2 * c1) - m3 * (l2 * s2 + l3 / 2 * s23) * s1
          - m3 * delta3 * c1)
    + g2 * (m2 * (l2 / 2 * c1 * s2 - delta2 * s1) + m3 * (l2 * s2 + l3 / 2 * s23) * c1
            - m3 * delta3 * s1),
    _ogravity("gravity", 1))
_eq("offsets.gravity.T2g", _section, "T_{2g}",
    g1 * (m2 * l2 / 2 * c1 * c2 + m3 * (l2 * c2 + l3 / 2 * c23) * c1)
    + g2 * (m2 * l2 / 2 * s1 * c2 + m3 * (l2 * c2 + l3 / 2 * c23) * s1)
    + g3 * (-m2 * l2 / 2 * s2 - m3 * (l2 * s2 + l3 / 2 * s23)),
    _ogravity("gravity", 2))
_eq("offsets.gravity.T3g", _section, "T_{3g}",
    g1 * (m3 * l3 / 2 * c23 * c1) + g2 * (m3 * l3 / 2 * c23 * s1) + g3 * (-m3 * l3 / 2 * s23),
    _ogravity("gravity", 3))

# --- The device with offsets: the load at the end of link 3 ------------------------------

_section = "Mass concentration at the end of link 3 -- load carried"
_oload3 = _on("offsets", "load3")
_OFFSETS_LOAD3_V2 = (
    (l2**2 * s2**2 + 2 * l2 * l3 * s2 * s23 + l3**2 * s23**2 + delta3**2) * td1**2
    - 2 * delta3 * (l2 * c2 + l3 * c23) * td1 * td2
    + (l2**2 + 2 * l2 * l3 * c3 + l3**2) * td2**2
    + (2 * l2 * l3 * c3 + 2 * l3**2) * td2 * td3 + l3**2 * td3**2
    - 2 * l3 * delta3 * c23 * td3 * td1)
_eq("offsets.load3.v2", _section, "v^2", _OFFSETS_LOAD3_V2, _oload3("speed_squared"))
_eq("offsets.load3.K", _section, "K_3'", sp.Rational(1, 2) * M3 * _OFFSETS_LOAD3_V2,
    _oload3("kinetic_energy"))
_eq("offsets.load3.dK_dtheta1", _section, _dtheta("K_3'", 1), sp.S.Zero, _oload3("dK_dtheta", 1))
_eq("offsets.load3.dK_dtheta2", _section, _dtheta("K_3'", 2),
    M3 * ((l2 * s2 + l3 * s23) * (l2 * c2 + l3 * c23) * td1**2
          + delta3 * (l2 * s2 + l3 * s23) * td1 * td2 + l3 * delta3 * s23 * td3 * td1),
    _oload3("dK_dtheta", 2))
_eq("offsets.load3.dK_dtheta3", _section, _dtheta("K_3'", 3),
    M3 * ((l2 * s2 + l3 * s23) * l3 * c23 * td1**2 + delta3 * l3 * s23 * td1 * td2
          - l2 * l3 * s3 * (td2 + td3) * td2 + l3 * delta3 * s23 * td3 * td1),
    _oload3("dK_dtheta", 3))
_eq("offsets.load3.dK_dthetadot1", _section, _dthetadot("K_3'", 1),
    M3 * ((l2**2 * s2**2 + 2 * l2 * l3 * s2 * s23 + l3**2 * s23**2 + delta3**2) * td1
          - delta3 * (l2 * c2 + l3 * c23) * td2 - delta3 * l3 * c23 * td3),
    _oload3("dK_dthetadot", 1), reading=_rate(1))
_eq("offsets.load3.dK_dthetadot2", _section, _dthetadot("K_3'", 2),
    M3 * (-delta3 * (l2 * c2 + l3 * c23) * td1 + (l2**2 + 2 * l2 * l3 * c3 + l3**2) * td2
          + (l2 * l3 * c3 + l3**2) * td3),
    _oload3("dK_dthetadot", 2), reading=_rate(2))
_eq("offsets.load3.dK_dthetadot3", _section, _dthetadot("K_3'", 3),
    M3 * (slip(1, td3 * delta3 * l3 * c23 * td1) + (l2 * l3 * c3 + l3**2) * td2 + l3**2 * td3),
    _oload3("dK_dthetadot", 3))
_eq("offsets.load3.ddt_dK_dthetadot1.first-form", _section, _ddt("K_3'", 1),
    M3 * ((l2**2 * s2**2 + 2 * l2 * l3 * s2 * s23 + l3**2 * s23**2 + delta3**2) * tdd1
          - delta3 * (l2 * c2 + l3 * c23) * tdd2 - delta3 * l3 * c23 * tdd3
          + 2 * (l2 * s2 + l3 * s23) * (l2 * c2 * td2 + l3 * c23 * (slip(1, tdd2) + td3)) * td1
          + delta3 * (l2 * s2 * td2 + l3 * s23 * (slip(2, tdd2) + td3)) * td2
          + delta3 * l3 * s23 * (slip(3, tdd2) + td3) * td3),
    _oload3("ddt_dK_dthetadot", 1))
_eq("offsets.load3.ddt_dK_dthetadot1.second-form", _section, _ddt("K_3'", 1),
    M3 * ((slip(1, l2**2 * s2) + 2 * l2 * l3 * s2 * s23 + slip(2, l3**2 * s23) + delta3**2)
          * tdd1 - delta3 * (l2 * slip(3, s2) + l3 * c23) * tdd2 - delta3 * l3 * c23 * tdd3
          + 2 * (l2 * s2 + l3 * s23) * (l2 * c2 + l3 * c23) * td1 * td2
          + (l2 * s2 + l3 * s23) * delta3 * td2**2 + 2 * delta3 * slip(4, l2) * s23 * td2 * td3
          + delta3 * l3 * s23 * td3**2 + 2 * (l2 * s2 + l3 * s23) * l3 * c23 * td3 * td1),
    _oload3("ddt_dK_dthetadot", 1),
    reading=r"no operator at the break after the $\dot\theta_1\dot\theta_2$ term; read as $+$")
_eq("offsets.load3.ddt_dK_dthetadot2.first-form", _section, _ddt("K_3'", 2),
    M3 * (-slip(1, c3) * (l2 * c2 + l3 * c23) * tdd1 + (l2**2 + 2 * l2 * l3 * c3 + l3**2) * tdd2
          + (l2 * l3 * c3 + l3**2) * tdd3
          + delta3 * (l2 * s2 * td2 + l3 * s23 * (td2 + td3)) * td1
          - 2 * l2 * l3 * s3 * td2 * td3 - l2 * l3 * s3 * td3**2),
    _oload3("ddt_dK_dthetadot", 2),
    reading="the minus is printed at the end of a line and again at the start of the "
            "next: one minus, by the convention of repeating an operator at a break")
_eq("offsets.load3.ddt_dK_dthetadot2.second-form", _section, _ddt("K_3'", 2),
    M3 * (-slip(1, c3) * (l2 * c2 + l3 * c23) * tdd1 + (l2**2 + 2 * l2 * l3 * c3 + l3**2) * tdd2
          + (l2 * l3 * c3 + l3**2) * tdd3 + delta3 * (l2 * s2 + l3 * s23) * td1 * td2
          - 2 * l2 * l3 * s3 * td2 * td3 - l2 * l3 * s3 * td3**2
          + delta3 * l3 * s23 * td3 * td1),
    _oload3("ddt_dK_dthetadot", 2))
_eq("offsets.load3.ddt_dK_dthetadot3", _section, _ddt("K_3'", 3),
    M3 * (-delta3 * l3 * c23 * slip(1, td1) + (l2 * l3 * c3 + l3**2) * tdd2 + l3**2 * tdd3
          + delta3 * l3 * s23 * td1 * td2 - l2 * l3 * s3 * td2 * td3
          + delta3 * l3 * s23 * td3 * td1),
    _oload3("ddt_dK_dthetadot", 3))
_eq("offsets.load3.T1", _section, "T_1'",
    # M3[...] closes after the thetaddot1 coefficient on the page; transcribed as printed.
    M3 * (l2**2 * s2**2 + 2 * l2 * l3 * s2 * s23 + l3**2 * s23**2 + delta3**2) * tdd1
    - delta3 * (l2 * c2 + l3 * c23) * tdd2 - delta3 * l3 * c23 * tdd3
    + 2 * (l2 * s2 + l3 * s23) * (l2 * c2 + l3 * c23) * td1 * td2
    + (l2 * s2 + l3 * s23) * delta3 * td2**2 + 2 * delta3 * slip(1, l2) * s23 * td2 * td3
    + delta3 * l3 * s23 * td3**2 + 2 * l3 * c23 * (l2 * s2 + l3 * s23) * td3 * td1,
    _oload3("motion", 1))
_eq("offsets.load3.T2", _section, "T_2'",
    M3 * (-delta3 * (l2 * c2 + l3 * c23) * tdd1 + (l2**2 + 2 * l2 * l3 * c3 + l3**2) * tdd2
          + l3 * (l2 * c3 + l3) * tdd3
          - (l2 * s2 + l3 * s23) * (l2 * c2 + l3 * c23) * td1**2
          - 2 * l2 * l3 * s3 * td2 * td3 - l2 * l3 * s3 * td3**2),
    _oload3("motion", 2))
_eq("offsets.load3.T3", _section, "T_3'",
    M3 * (-delta3 * l3 * c23 * tdd1 + l3 * (l2 * c3 + l3) * tdd2 + l3**2 * tdd3
          + slip(1, -l3 * c23 - (l2 * s2 + l3 * s23) * td1**2) + l2 * l3 * s3 * td2**2),
    _oload3("motion", 3))

_section = "Gravity compensation for load carried"
_eq("offsets.load-gravity.R3", _section, r"\mathbf{r}_3",
    vec((l2 * s2 + l3 * s23) * c1 - delta3 * s1, (l2 * s2 + l3 * s23) * s1 + delta3 * c1,
        l2 * c2 + l3 * c23),
    _oload3("center_of_mass"))
_eq("offsets.load-gravity.P3", _section, "P_3'",
    -M3 * (g1 * ((l2 * s2 + l3 * s23) * c1 - delta3 * s1)
           + g2 * ((l2 * s2 + l3 * s23) * s1 + delta3 * c1) + g3 * (l2 * c2 + l3 * c23)),
    _oload3("potential_energy"),
    reading=r"the transcription's brackets do not balance ($g_2$ opens no bracket of its own, "
            r"one ']' too many); read as $g_2((\ell_2 s_2 + \ell_3 s_{23}) s_1 + \delta_3 c_1)$, "
            r"as in $\underline{r}_3$")
_eq("offsets.load-gravity.T1g", _section, "T'_{1g}",
    M3 * (-g1 * ((l2 * s2 + l3 * s23) * s1 + delta3 * c1)
          + g2 * ((l2 * s2 + l3 * s23) * c1 - delta3 * s1)),
    _oload3("gravity", 1))
_eq("offsets.load-gravity.T2g", _section, "T'_{2g}",
    M3 * (g1 * (l2 * c2 + l3 * c23) * c1 + g2 * (l2 * c2 + l3 * c23) * s1
          - g3 * (l2 * s2 + l3 * s23)),
    _oload3("gravity", 2))
_eq("offsets.load-gravity.T3g", _section, "T'_{3g}",
    M3 * (g1 * l3 * c23 * c1 + g2 * l3 * c23 * s1 - g3 * l3 * s23), _oload3("gravity", 3))

#: Every transcribed equation, in the memo's order.
EQUATIONS = tuple(_EQUATIONS)
#: The same, by id.
BY_ID = {eq.id: eq for eq in EQUATIONS}
if len(BY_ID) != len(EQUATIONS):  # pragma: no cover - a guard on the data itself
    raise RuntimeError("two memo equations share an id")
del _EQUATIONS


def equation(id):
    """The transcribed equation with this id.

    >>> equation("link2.T22").section
    'Actuator torques required to support motion of link 2'
    """
    return BY_ID[id]
