"""The two trigonometric facts the memo leans on, used to tidy and to compare expressions.

The memo simplifies with sin^2 + cos^2 = 1 and c2 c23 + s2 s23 = c3 ("The third and last link").
``tidy`` applies them where they shorten an expression, keeping the memo's compound angles
(s23, c23) intact; ``same`` decides equality exactly, which is what the memo checks and the
errata rest on.
"""

import sympy as sp

from .kinematics import theta

_ANGLES = (theta[0], theta[1], theta[2], theta[1] + theta[2])


def _shortest(*candidates):
    return min(candidates, key=sp.count_ops)


def tidy(expr):
    """A shorter, memo-like form of a trigonometric polynomial: Pythagoras per angle, then the
    memo's c2 c23 + s2 s23 = c3, each kept only where it shortens.

    >>> from chain3dof_cli.symbolic.kinematics import theta
    >>> tidy(sp.sin(theta[1])**2 + sp.cos(theta[1])**2)
    1
    """
    expr = sp.expand(expr)
    for angle in _ANGLES:
        expr = _shortest(
            expr,
            sp.expand(expr.subs(sp.sin(angle) ** 2, 1 - sp.cos(angle) ** 2)),
            sp.expand(expr.subs(sp.cos(angle) ** 2, 1 - sp.sin(angle) ** 2)),
        )
    c2, s2 = sp.cos(theta[1]), sp.sin(theta[1])
    c23, s23 = sp.cos(theta[1] + theta[2]), sp.sin(theta[1] + theta[2])
    expr = _shortest(expr, sp.expand(expr.subs(c2 * c23, sp.cos(theta[2]) - s2 * s23)))
    return expr


_SIN = sp.symbols("S1:4")
_COS = sp.symbols("C1:4")
_PYTHAGORAS = [s_ ** 2 + c_ ** 2 - 1 for s_, c_ in zip(_SIN, _COS)]


def canonical(expr):
    """A canonical polynomial form: every trig function expanded into sines and cosines of
    the single joint angles, reduced modulo sin^2 + cos^2 = 1.  Two expressions are equal as
    functions exactly when their canonical forms are equal.

    >>> from chain3dof_cli.symbolic.kinematics import theta
    >>> canonical(sp.sin(theta[1] + theta[2]))        # S_i = sin(theta_i), C_i = cos(theta_i)
    C2*S3 + C3*S2
    >>> canonical(1 - sp.sin(theta[1]) ** 2)
    C2**2
    """
    expr = sp.expand_trig(sp.sympify(expr))
    # xreplace, not subs: after expand_trig only sin/cos of the single angles remain, and an
    # exact structural replacement is several times faster.
    expr = expr.xreplace({sp.sin(q): S for q, S in zip(theta, _SIN)})
    expr = expr.xreplace({sp.cos(q): C for q, C in zip(theta, _COS)})
    expr = sp.expand(expr)
    if expr == 0:
        return sp.S.Zero
    numerator, denominator = sp.fraction(sp.together(expr))
    gens = list(_SIN) + list(_COS)
    _, remainder = sp.reduced(sp.expand(numerator), _PYTHAGORAS, *gens, order="lex")
    return sp.expand(remainder / denominator)


def same(a, b):
    """Whether two expressions of the joint angles are identically equal (exact).

    >>> from chain3dof_cli.symbolic.kinematics import theta
    >>> same(sp.cos(theta[1] - theta[1] - theta[2]),
    ...      sp.cos(theta[1]) * sp.cos(theta[1] + theta[2])
    ...      + sp.sin(theta[1]) * sp.sin(theta[1] + theta[2]))
    True
    """
    return canonical(sp.sympify(a) - sp.sympify(b)) == 0
