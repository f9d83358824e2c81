"""Where AI Memo 478's printed equations differ from the derivation: the errata, as data.

Each :class:`Erratum` names a transcribed equation of :mod:`chain3dof_cli.memo.transcription` by its id and
says how to amend it: ``fixes`` replace the fragments the transcription marks with
:func:`chain3dof_cli.memo.transcription.slip` (an amended fragment, or a function of the printed one), and
``whole`` changes the whole expression (the sign of gravity; a bracket that closes early).
The amended expression is :attr:`Erratum.correct`; ``tests/test_memo.py`` proves it is the
derivation's, exactly, and that every other transcribed equation agrees as printed.

Kinds:

* ``"typesetting slip"``: evident from the page itself.  The printed line does not have the
  dimensions its quantity must have (:func:`dimensions`), or the memo's own next step uses
  the right form, so no result the memo states rests on it.
* ``"substantive"``: dimensionally sound, and carried by the memo into a final torque, so a
  reader who computes with the printed torque gets wrong torques.
* ``"sign convention"``: the gravity torques.  The memo defines G_i = dP/d theta_i
  ("Calculation of actuator torques") as part of the torque the actuator must supply, but
  every gravity section prints -dP/d theta_i: the torque gravity itself exerts.
"""

from dataclasses import dataclass, replace
from typing import Callable, Optional

import sympy as sp

from ..parameters import DIMENSIONS, GRAVITY, GRAVITY_MAGNITUDE, PARAMETERS
from ..symbolic import kinematics as kin
from ..symbolic.algebra import canonical, tidy
from ..symbolic.derivation import g
from ..symbolic.kinematics import M3, c2, c23, delta3, l2, l3, s2, s23
from .transcription import amend, derived, equation

td1, td2, td3 = kin.theta_dot
tdd1, tdd2, tdd3 = kin.theta_ddot

SLIP, SUBSTANTIVE, SIGN = "typesetting slip", "substantive", "sign convention"
KINDS = (SLIP, SUBSTANTIVE, SIGN)


@dataclass(frozen=True)
class Erratum:
    """One printed equation that differs from the derivation, and how it should read.

    >>> e = BY_ID["link2.v2.second-form"]
    >>> e.kind, e.section
    ('typesetting slip', 'The second link')
    >>> e.printed, e.correct
    (s**2*(thetadot1**2 + thetadot2**2), s**2*(thetadot1**2*sin(theta2)**2 + thetadot2**2))
    """

    id: str
    kind: str
    why: str
    fixes: tuple = ()                      # ((mark, amended fragment or function), ...)
    whole: Optional[Callable] = None       # applied to the whole after the fixes
    argument: str = ""                     # the physical argument, where one is needed

    @property
    def equation(self):
        """The transcribed equation this erratum amends.

        >>> BY_ID["link2.v2.second-form"].equation.label
        'v^2'
        """
        return equation(self.id)

    @property
    def section(self):
        return self.equation.section

    @property
    def printed(self):
        return self.equation.printed

    @property
    def correct(self):
        """The printed equation, amended: what the page should say."""
        expr = amend(self.equation.page, dict(self.fixes))
        return self.whole(expr) if self.whole else expr

    @property
    def derived(self):
        return derived(self.equation.quantity)

    @property
    def difference(self):
        """printed - correct, expanded and tidied: the proof the book shows.

        >>> BY_ID["link2.v2.second-form"].difference
        s**2*thetadot1**2*cos(theta2)**2
        """
        return tidy(sp.expand(self.printed - self.correct))


def _negated(expr):
    return -expr


def _enclosed_by_M3(expr):
    # Every term of T'_1 is a torque to move the load, so every term carries its mass.
    return M3 * expr.subs(M3, 1)


_SIGN_WHY = (r"printed as $-\partial P/\partial\theta_{i}$, the torque gravity exerts; the "
             r"actuator must supply $+\partial P/\partial\theta_{i}$, the memo's own $G_{i}$")
_SIGN_ARGUMENT = (
    r"Lagrange's equation with the potential energy reads "
    r"$\frac{d}{dt}\frac{\partial K}{\partial\dot\theta} - \frac{\partial K}{\partial\theta}"
    r" + \frac{\partial P}{\partial\theta} = T$, with $T$ the actuators' torque.  An arm at "
    r"rest under $T = +\partial P/\partial\theta$ stays at rest.  Under the printed "
    r"$T = -\partial P/\partial\theta$ it accelerates with twice gravity's torque: faster "
    r"than if the actuators were switched off.  `held_still()` computes this for each joint.")
_TWO_DELTA3_L3 = (
    r"The Coriolis term $2\delta_3\ell_3 s_{23}\dot\theta_2\dot\theta_3$ is printed with "
    r"$\ell_2$: terms in $\ell_2$ alone come from link 2's geometry, which $\theta_3$ does not "
    r"change, so they cannot carry $\dot\theta_3$.  The memo's own first form gives $\ell_3$ "
    r"(read with $\dot\theta_2$ for $\ddot\theta_2$)")
_LOAD_AT_JOINT3 = (
    r"Put the load at joint 3 ($\ell_3 = 0$): then nothing about it depends on $\theta_3$ or "
    r"$\dot\theta_3$, yet the printed equation keeps "
    r"$2\delta_3\ell_2 s_{23}\dot\theta_2\dot\theta_3$.  `load_at_joint3()` computes this.")


def _sign(id, joint):
    return Erratum(id, SIGN, _SIGN_WHY.format(i=joint), whole=_negated, argument=_SIGN_ARGUMENT)


ERRATA = (
    Erratum("link2.v2.second-form", SLIP,
            r"$s_2^2$ is lost from $\dot\theta_1^2$; the memo's next line integrates "
            r"$s_2^2\dot\theta_1^2 + \dot\theta_2^2$",
            fixes=((1, s2**2 * td1**2),),
            argument=r"with link 2 upright ($s_2 = 0$) it lies on the column's axis and "
                     r"turning the column moves none of its particles; the printed $v^2$ says "
                     r"they move."),
    Erratum("link2.K.second-form", SLIP,
            r"$s_2^2$ is lost from $\dot\theta_1^2$; the partial derivatives that follow use "
            r"$s_2^2\dot\theta_1^2$",
            fixes=((1, s2**2 * td1**2),)),
    Erratum("link3.dK_dtheta2", SLIP,
            r"the square on $\dot\theta_1$ is lost (a partial of $K$ by an angle is quadratic "
            r"in the rates); $T_{23}$ has $\dot\theta_1^2$",
            fixes=((1, td1**2),)),
    Erratum("link3.ddt_dK_dthetadot1", SLIP,
            r"$\dot\theta_1$ printed where $\ddot\theta_1$ is meant (a term linear in a rate); "
            r"$T_{13}$ has $\ddot\theta_1$",
            fixes=((1, tdd1),)),
    _sign("gravity-simple.T2g", 2),
    _sign("gravity-simple.T3g", 3),
    _sign("gravity.T1g", 1),
    _sign("gravity.T2g", 2),
    _sign("gravity.T3g", 3),
    Erratum("load3.dK_dthetadot2", SLIP,
            r"$\ell_2$ printed for $\ell_2^2$ (a length added to areas); the memo's "
            r"$\frac{d}{dt}$ of it has $\ell_2^2$",
            fixes=((1, l2**2),)),
    _sign("load-gravity.T1g", 1),
    _sign("load-gravity.T2g", 2),
    _sign("load-gravity.T3g", 3),
    Erratum("offsets.link3.ddt_dK_dthetadot1", SLIP,
            r"the bracket $2(\dots)$ closes before its last term "
            r"$\frac{2\ell_3^2}{3} s_{23} c_{23} (\dot\theta_2 + \dot\theta_3)$ and its factor "
            r"$\dot\theta_1$: the first group is left linear in the rates and the last term "
            r"without its 2; $T_{13}$ is right",
            fixes=((1, lambda printed: printed * td1), (2, lambda printed: 2 * printed))),
    _sign("offsets.gravity.T1g", 1),
    _sign("offsets.gravity.T2g", 2),
    _sign("offsets.gravity.T3g", 3),
    Erratum("offsets.load3.dK_dthetadot3", SLIP,
            r"$\dot\theta_3$ printed where a minus is meant: "
            r"$-\delta_3\ell_3 c_{23}\dot\theta_1$ (the partial is linear in the rates); the "
            r"memo's $\frac{d}{dt}$ of it has the minus",
            fixes=((1, -delta3 * l3 * c23 * td1),)),
    Erratum("offsets.load3.ddt_dK_dthetadot1.first-form", SLIP,
            r"$\ddot\theta_2$ printed for $\dot\theta_2$ in all three "
            r"$(\dot\theta_2 + \dot\theta_3)$ (an acceleration added to a rate)",
            fixes=((1, td2), (2, td2), (3, td2))),
    Erratum("offsets.load3.ddt_dK_dthetadot1.second-form", SUBSTANTIVE,
            r"$\ell_2^2 s_2$ and $\ell_3^2 s_{23}$ printed for $\ell_2^2 s_2^2$ and "
            r"$\ell_3^2 s_{23}^2$, $s_2$ for $c_2$ in $\delta_3(\ell_2 c_2 + \ell_3 c_{23})$ "
            r"(the first form is right in all three).  "
            + _TWO_DELTA3_L3 + r"; the memo carries the $\ell_2$ into $T'_1$",
            fixes=((1, l2**2 * s2**2), (2, l3**2 * s23**2), (3, c2), (4, l3)),
            argument=_LOAD_AT_JOINT3),
    Erratum("offsets.load3.ddt_dK_dthetadot2.first-form", SLIP,
            r"$c_3$ printed for $\delta_3$ in $-\delta_3(\ell_2 c_2 + \ell_3 c_{23})\ddot\theta_1$ "
            r"(the partial it differentiates and $T'_2$ have $\delta_3$)",
            fixes=((1, delta3),)),
    Erratum("offsets.load3.ddt_dK_dthetadot2.second-form", SLIP,
            r"$c_3$ printed for $\delta_3$ in $-\delta_3(\ell_2 c_2 + \ell_3 c_{23})\ddot\theta_1$, "
            r"as in the first form",
            fixes=((1, delta3),)),
    Erratum("offsets.load3.ddt_dK_dthetadot3", SLIP,
            r"$\dot\theta_1$ printed where $\ddot\theta_1$ is meant (a term linear in a rate); "
            r"$T'_3$ has $\ddot\theta_1$",
            fixes=((1, tdd1),)),
    Erratum("offsets.load3.T1", SUBSTANTIVE,
            _TWO_DELTA3_L3 + r", carried from the $\frac{d}{dt}$ before it.  And the bracket "
            r"$M_3[\dots]$ closes after the $\ddot\theta_1$ coefficient, leaving every other "
            r"term without the load's mass",
            fixes=((1, l3),), whole=_enclosed_by_M3, argument=_LOAD_AT_JOINT3),
    Erratum("offsets.load3.T3", SLIP,
            r"a minus at the line break splits "
            r"$-\ell_3 c_{23}(\ell_2 s_2 + \ell_3 s_{23})\dot\theta_1^2$ into a rate-free term "
            r"$-\ell_3 c_{23}$ and $-(\ell_2 s_2 + \ell_3 s_{23})\dot\theta_1^2$; the memo's "
            r"$T'_3$ without offsets has the product",
            fixes=((1, -l3 * c23 * (l2 * s2 + l3 * s23) * td1**2),)),
    _sign("offsets.load-gravity.T1g", 1),
    _sign("offsets.load-gravity.T2g", 2),
    _sign("offsets.load-gravity.T3g", 3),
)

#: The errata by id.
BY_ID = {erratum.id: erratum for erratum in ERRATA}


# --- Proofs ------------------------------------------------------------------------------

_M, _L, _T = sp.symbols("M L T", positive=True)
_KINDS = {kind: sp.sympify(text, locals={"M": _M, "L": _L, "T": _T})
          for kind, text in DIMENSIONS.items()}
_DIMENSIONS = {
    **{kin.parameter_symbols[p.name]: _KINDS[p.kind] for p in PARAMETERS.values()},
    **{kin.gravity_symbols[p.name]: _KINDS[p.kind] for p in GRAVITY.values()},
    g: _KINDS[GRAVITY_MAGNITUDE.kind],
    kin.s: _L,
    **{qd: 1 / _T for qd in kin.theta_dot},
    **{qdd: 1 / _T**2 for qdd in kin.theta_ddot},
}


def dimensions(expr):
    """The set of dimensions (in mass M, length L, time T) of the terms of ``expr``: one
    element for an equation that is dimensionally sound.

    >>> sorted(map(str, dimensions(kin.l2 * td1 + kin.l3 * td1**2)))
    ['L/T', 'L/T**2']
    """
    expr = sp.expand(expr).replace(lambda e: isinstance(e, (sp.sin, sp.cos)), lambda e: 1)
    return {sp.expand(term).xreplace(_DIMENSIONS).as_coeff_Mul()[1]
            for term in sp.Add.make_args(sp.expand(expr)) if term != 0}


@dataclass(frozen=True)
class HeldStill:
    """Acceleration of one joint of an arm at rest, the other joints locked, under three
    torques at that joint (a canonical numerator over the joint's inertia).

    >>> held_still("gravity.T3g").correct
    0
    """

    printed: sp.Expr     # the memo's printed gravity torque
    released: sp.Expr    # no torque: the arm falls
    correct: sp.Expr     # the derived (actuator) gravity torque: the arm stays put


def held_still(id):
    """What the printed gravity torque of erratum ``id`` does to an arm at rest: by
    T = I thetaddot + G, the joint accelerates at (T - G) / I.

    >>> h = held_still("gravity-simple.T2g")    # links 2 and 3, at joint 2
    >>> sp.cancel(h.printed / h.released), h.correct
    (2, 0)
    """
    erratum = BY_ID[id]
    q = erratum.equation.quantity
    i = q.joint - 1
    at_rest = {**{qd: 0 for qd in kin.theta_dot},
               **{qdd: 0 for j, qdd in enumerate(kin.theta_ddot) if j != i}}
    motion = sp.expand(derived(replace(q, step="motion")).subs(at_rest))
    inertia = motion.coeff(kin.theta_ddot[i])
    gravity = erratum.derived

    def acceleration(torque):
        return canonical(torque - gravity) / inertia
    return HeldStill(acceleration(erratum.printed), acceleration(sp.S.Zero),
                     acceleration(erratum.correct))


_JOINT3 = {kin.theta[2], kin.theta_dot[2], kin.theta_ddot[2]}


def load_at_joint3(expr):
    """The joint-3 variables (theta3 and its rates) that ``expr`` still depends on when the
    load sits at joint 3 (l3 = 0).  A load there cannot feel joint 3, so the set must be
    empty for a true torque.

    >>> erratum = BY_ID["offsets.load3.T1"]
    >>> sorted(map(str, load_at_joint3(erratum.printed))), load_at_joint3(erratum.correct)
    (['theta3', 'thetadot3'], set())
    """
    return sp.expand(expr.subs(kin.l3, 0)).free_symbols & _JOINT3
