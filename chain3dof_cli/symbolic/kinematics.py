"""Step 1 of the memo's plan: where each particle of each body is.

Coordinates are the memo's: the origin at joint 2 (the top of the upright column), z up along
the column's axis, theta1 the column's rotation about z, theta2 the angle of link 2 from the
vertical, theta3 the angle of link 3 relative to link 2.  ``s`` is the distance of a particle
along its link (for the column, its distance from the axis).

Positions are those printed in "The second link", "The third and last link" and, with offsets,
"The second link in a device with offsets" and "The third link in a device with offsets"; the
loads sit at the ends of their links ("Mass concentration at the end of link 2 / link 3").
"""

import sympy as sp

t = sp.Symbol("t")
s = sp.Symbol("s", nonnegative=True)

theta = sp.symbols("theta1:4", real=True)
theta_dot = sp.symbols("thetadot1:4", real=True)
theta_ddot = sp.symbols("thetaddot1:4", real=True)

m1, R, H, m2, l2, m3, l3, M2, M3 = sp.symbols("m1 R H m2 l2 m3 l3 M2 M3", positive=True)
delta2, delta3 = sp.symbols("delta2 delta3", real=True)
g1, g2, g3 = sp.symbols("g1 g2 g3", real=True)
gravity_vector = sp.Matrix([g1, g2, g3])

#: The parameter symbols by the names :class:`chain3dof_cli.parameters.Arm` uses.
parameter_symbols = {
    "m1": m1, "R": R, "H": H, "m2": m2, "l2": l2, "m3": m3, "l3": l3,
    "delta2": delta2, "delta3": delta3, "M2": M2, "M3": M3,
}

c1, c2, c3 = (sp.cos(q) for q in theta)
s1, s2, s3 = (sp.sin(q) for q in theta)
c23 = sp.cos(theta[1] + theta[2])
s23 = sp.sin(theta[1] + theta[2])

radial = sp.Matrix([c1, s1, 0])      # horizontal, in the plane of links 2 and 3
sideways = sp.Matrix([-s1, c1, 0])   # horizontal, normal to that plane: the offsets' direction
up = sp.Matrix([0, 0, 1])


def link2_particle(along=s):
    """r of a particle of link 2 a distance ``along`` from joint 2 (memo, "The second link";
    the offset term from "The second link in a device with offsets")."""
    return along * s2 * radial + delta2 * sideways + along * c2 * up


def link3_particle(along=s):
    """r of a particle of link 3 a distance ``along`` from joint 3 (memo, "The third and last
    link"; offset term from "The third link in a device with offsets")."""
    return (l2 * s2 + along * s23) * radial + delta3 * sideways + (l2 * c2 + along * c23) * up


def column_particle(along=s):
    """A particle of the column's cylindrical shell of radius ``along`` (memo, figure 4),
    at the shell's point in the plane of the arm: every point of the shell moves alike."""
    return along * radial - H / 2 * up


def time_derivative(expr):
    """d/dt of an expression in the joint angles and rates, by the chain rule."""
    return sum(
        (sp.diff(expr, q) * qd + sp.diff(expr, qd) * qdd
         for q, qd, qdd in zip(theta, theta_dot, theta_ddot)),
        sp.S.Zero,
    )


def velocity(position):
    """v = dr/dt, component by component, as the memo differentiates each position."""
    return position.applyfunc(time_derivative)
