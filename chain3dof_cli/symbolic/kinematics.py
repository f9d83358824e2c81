"""Step 1 of the memo's plan: where each particle of each body is.

Coordinates are the memo's: the origin at joint 2 (the top of the upright column), z up along
the column's axis, theta1 the column's rotation about z, theta2 the angle of link 2 from the
vertical, theta3 the angle of link 3 relative to link 2.  ``s`` is the distance of a particle
along its link (for the column, its distance from the axis).

Positions are those printed in "The second link", "The third and last link" and, with offsets,
"The second link in a device with offsets" and "The third link in a device with offsets"; the
loads sit at the ends of their links ("Mass concentration at the end of link 2 / link 3").
"""

import itertools

import sympy as sp

from ..parameters import GRAVITY, PARAMETERS, SYMBOL_ASSUMPTIONS

s = sp.Symbol("s", nonnegative=True)

theta = sp.symbols("theta1:4", real=True)
theta_dot = sp.symbols("thetadot1:4", real=True)
theta_ddot = sp.symbols("thetaddot1:4", real=True)


def _symbols(table):
    return {p.name: sp.Symbol(p.name, **SYMBOL_ASSUMPTIONS[p.kind]) for p in table.values()}


#: The parameter symbols by the names :class:`chain3dof_cli.parameters.Arm` uses, made from
#: :data:`chain3dof_cli.parameters.PARAMETERS` with the assumptions of their kinds.
parameter_symbols = _symbols(PARAMETERS)
#: The components of the gravity vector, z up.
gravity_symbols = _symbols(GRAVITY)
# The memo's letters, for the derivation's formulas (unpacking fails if the table changes).
m1, R, H, m2, l2, m3, l3, delta2, delta3, M2, M3 = parameter_symbols.values()
g1, g2, g3 = gravity_symbols.values()
gravity_vector = sp.Matrix([g1, g2, g3])

c1, c2, c3 = (sp.cos(q) for q in theta)
s1, s2, s3 = (sp.sin(q) for q in theta)
c23 = sp.cos(theta[1] + theta[2])
s23 = sp.sin(theta[1] + theta[2])

#: The memo's shorthand for each sine and cosine of the joint angles ("The second link"):
#: s_i = sin(theta_i), c_i = cos(theta_i), s_23 = sin(theta_2 + theta_3), c_23 likewise.
TRIG_NAMES = {
    s23: "s23", c23: "c23",
    **{sp.sin(q): f"s{i}" for i, q in enumerate(theta, 1)},
    **{sp.cos(q): f"c{i}" for i, q in enumerate(theta, 1)},
}


def trig_symbols(**assumptions):
    """The map sin/cos of the joint angles -> the memo's shorthand as symbols.

    >>> trig_symbols()[sp.cos(theta[1] + theta[2])]
    c23
    """
    return {f: sp.Symbol(name, **assumptions) for f, name in TRIG_NAMES.items()}


#: Products thetadot_j thetadot_k, j <= k (0-based), in the order the memo's double sum meets
#: them.
RATE_PRODUCTS = tuple(itertools.combinations_with_replacement(range(3), 2))


def rate_product(j, k):
    """thetadot_j thetadot_k (0-based indices).

    >>> rate_product(0, 1), rate_product(2, 2)
    (thetadot1*thetadot2, thetadot3**2)
    """
    return theta_dot[j] * theta_dot[k]


def by_rate_products(expr):
    """{(j, k): coefficient of thetadot_j thetadot_k} for every pair in :data:`RATE_PRODUCTS`,
    of an expression quadratic in the joint rates (a speed squared, or a motion torque with
    its accelerations removed).

    >>> split = by_rate_products(3 * theta_dot[0]**2 + s2 * theta_dot[0] * theta_dot[2])
    >>> split[(0, 0)], split[(0, 2)], split[(1, 2)]
    (3, sin(theta2), 0)
    """
    out = dict.fromkeys(RATE_PRODUCTS, sp.S.Zero)
    for monomial, coefficient in sp.Poly(sp.expand(expr), *theta_dot).terms():
        if coefficient == 0:
            continue
        pair = tuple(j for j, n in enumerate(monomial) for _ in range(n))
        if len(pair) != 2:
            raise ValueError(f"{expr} is not quadratic in the joint rates")
        out[pair] = coefficient
    return out

radial = sp.Matrix([c1, s1, 0])      # horizontal, in the plane of links 2 and 3
sideways = sp.Matrix([-s1, c1, 0])   # horizontal, normal to that plane: the offsets' direction
up = sp.Matrix([0, 0, 1])


def link2_particle(along=s):
    """r of a particle of link 2 a distance ``along`` from joint 2 (memo, "The second link";
    the offset term from "The second link in a device with offsets").

    >>> link2_particle().subs(delta2, 0).T       # s along link 2, in its vertical plane
    Matrix([[s*sin(theta2)*cos(theta1), s*sin(theta1)*sin(theta2), s*cos(theta2)]])
    """
    return along * s2 * radial + delta2 * sideways + along * c2 * up


def link3_particle(along=s):
    """r of a particle of link 3 a distance ``along`` from joint 3 (memo, "The third and last
    link"; offset term from "The third link in a device with offsets").

    >>> link3_particle(l3).subs(delta3, 0)[2]   # the tip's height
    l2*cos(theta2) + l3*cos(theta2 + theta3)
    """
    return (l2 * s2 + along * s23) * radial + delta3 * sideways + (l2 * c2 + along * c23) * up


def column_particle(along=s):
    """A particle of the column's cylindrical shell of radius ``along`` (memo, figure 4),
    at the shell's point in the plane of the arm: every point of the shell moves alike.

    >>> column_particle(R).T
    Matrix([[R*cos(theta1), R*sin(theta1), -H/2]])
    """
    return along * radial - H / 2 * up


def time_derivative(expr):
    """d/dt of an expression in the joint angles and rates, by the chain rule.

    >>> time_derivative(sp.sin(theta[1]) * theta_dot[0])
    thetaddot1*sin(theta2) + thetadot1*thetadot2*cos(theta2)
    """
    return sum(
        (sp.diff(expr, q) * qd + sp.diff(expr, qd) * qdd
         for q, qd, qdd in zip(theta, theta_dot, theta_ddot)),
        sp.S.Zero,
    )


def velocity(position):
    """v = dr/dt, component by component, as the memo differentiates each position.

    >>> velocity(link2_particle())[2]             # link 2's particles rise and fall with theta2
    -s*thetadot2*sin(theta2)
    """
    return position.applyfunc(time_derivative)
