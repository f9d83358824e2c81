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
    """``expr`` with sines and cosines of the joint angles written as the memo's s_i, c_ij."""
    return sp.sympify(expr).subs(_TRIG)


def gathered(expr):
    """A torque gathered as the memo prints it: by accelerations, then by products of rates."""
    expr = sp.expand(expr)
    keys = list(kin.theta_ddot) + [kin.rate_product(j, k) for j, k in kin.RATE_PRODUCTS]
    return sp.collect(expr, keys, func=sp.factor_terms)


def by_mass(expr):
    """``expr`` gathered by the masses, as the memo groups a coefficient by link and load."""
    masses = [kin.m1, kin.m2, kin.m3, kin.M2, kin.M3]
    return sp.collect(sp.expand(expr), masses, func=sp.factor_terms)


def latex(expr, gather=False):
    """LaTeX of ``expr`` in the memo's notation (theta with dots, l as ell, s_23 ...)."""
    if gather:
        expr = gathered(expr)
    return sp.latex(memo_form(expr), symbol_names=_LATEX_NAMES, order="none")


def text(expr, gather=False):
    """Plain text of ``expr`` in the memo's notation (s2, c23, thetadot1 ...)."""
    if gather:
        expr = gathered(expr)
    return sp.sstr(memo_form(expr))
