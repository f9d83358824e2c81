"""The memo's compact notation for showing expressions: c_i = cos(theta_i), s_i = sin(theta_i),
c_23 = cos(theta_2 + theta_3), s_23 = sin(theta_2 + theta_3) ("The second link").

Display only: the derivation computes with sympy's sin and cos; these functions rename them so
that the book and ``chain3dof equations`` read like the memo.
"""

import sympy as sp

from ..parameters import PARAMETERS
from . import kinematics as kin

_TRIG = kin.trig_symbols(real=True)

_LATEX_NAMES = {
    **{q: rf"\theta_{{{i}}}" for i, q in enumerate(kin.theta, 1)},
    **{q: rf"\dot{{\theta}}_{{{i}}}" for i, q in enumerate(kin.theta_dot, 1)},
    **{q: rf"\ddot{{\theta}}_{{{i}}}" for i, q in enumerate(kin.theta_ddot, 1)},
    **{sym: f"{sym.name[0]}_{{{sym.name[1:]}}}" for sym in _TRIG.values()},
    **{kin.parameter_symbols[p.name]: p.latex for p in PARAMETERS.values() if p.latex},
}


def memo_form(expr):
    """``expr`` with sines and cosines of the joint angles written as the memo's s_i, c_ij.

    >>> memo_form(sp.sin(kin.theta[1]) * sp.cos(kin.theta[1] + kin.theta[2]))
    c23*s2
    """
    return sp.sympify(expr).subs(_TRIG)


def gathered(expr):
    """A torque gathered as the memo prints it: by accelerations, then by products of rates.

    >>> from chain3dof_cli.symbolic.derivation import derive
    >>> gathered(derive(offsets=False, loads=False).bodies["link2"].motion[1])
    l2**2*m2*thetaddot2/3 - l2**2*m2*thetadot1**2*sin(theta2)*cos(theta2)/3
    """
    expr = sp.expand(expr)
    keys = list(kin.theta_ddot) + [kin.rate_product(j, k) for j, k in kin.RATE_PRODUCTS]
    return sp.collect(expr, keys, func=sp.factor_terms)


def by_mass(expr):
    """``expr`` gathered by the masses, as the memo groups a coefficient by link and load.

    >>> from chain3dof_cli.symbolic.derivation import derive
    >>> by_mass(derive(offsets=False, loads=False).assembled.inertia[1][1])     # I_22
    l2**2*m2/3 + m3*(l2**2 + l2*l3*cos(theta3) + l3**2/3)
    """
    masses = [kin.m1, kin.m2, kin.m3, kin.M2, kin.M3]
    return sp.collect(sp.expand(expr), masses, func=sp.factor_terms)


def latex(expr, gather=False):
    r"""LaTeX of ``expr`` in the memo's notation (theta with dots, l as ell, s_23 ...).

    >>> print(latex(kin.l2 * sp.sin(kin.theta[1] + kin.theta[2]) * kin.theta_dot[0]))
    s_{23} \dot{\theta}_{1} \ell_{2}
    """
    if gather:
        expr = gathered(expr)
    return sp.latex(memo_form(expr), symbol_names=_LATEX_NAMES, order="none")


def text(expr, gather=False):
    """Plain text of ``expr`` in the memo's notation (s2, c23, thetadot1 ...).

    >>> from chain3dof_cli.symbolic.derivation import derive
    >>> text(derive(offsets=False, loads=False).bodies["link2"].motion[1], gather=True)
    '-c2*l2**2*m2*s2*thetadot1**2/3 + l2**2*m2*thetaddot2/3'
    """
    if gather:
        expr = gathered(expr)
    return sp.sstr(memo_form(expr))
