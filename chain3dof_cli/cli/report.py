"""Formatting for the terminal: what ``chain3dof`` prints, built from library results.

The torque report is on the fast path: it imports neither sympy nor numpy.
"""

from ..errors import NotFiniteError, finite_or_error, torque_quantities
from ..labels import TERM_LABELS
from ..parameters import PARAMETERS, PRESETS, DEFAULT_PRESET
from ..torques import BODIES, TERMS, in_radians, state_torques


def units(rad):
    """The units a state is given in, and torques are reported in.

    >>> units(rad=False)["rate"], units(rad=True)["acceleration"]
    ('deg/s', 'rad/s^2')
    """
    angle = "rad" if rad else "deg"
    return {"angle": angle, "rate": f"{angle}/s", "acceleration": f"{angle}/s^2",
            "torque": "N m"}


def joints_report(result):
    """The documented per-joint records: terms, total and body shares.

    >>> import math
    >>> from chain3dof_cli.parameters import Arm
    >>> joint2 = joints_report(state_torques(Arm(), (0, math.pi / 2, 0), (0, 0, 0), (0, 0, 0)))[1]
    >>> joint2["gravity"], joint2["total"], joint2["bodies"]["link2"]
    (-15.94125, -15.94125, -4.905)
    """
    total = result.total
    return [
        {"joint": i + 1,
         **{name: result.terms[name][i] for name in TERMS},
         "total": total[i],
         "bodies": {name: result.bodies[name][i] for name in BODIES}}
        for i in range(3)
    ]


def render_torques(arm, preset, q, qd, qdd, rad, fmt):
    """The report of ``chain3dof torques`` for one state, as table, JSON or CSV text.

    >>> from chain3dof_cli.parameters import Arm
    >>> text = render_torques(Arm(), None, (0, 90, 0), (0, 0, 0), (0, 0, 0), False, "table")
    >>> print(text.splitlines()[7])
      gravity                       0.0000    -15.9413     -3.6787
    >>> print(render_torques(Arm(), None, (0, 90, 0), (0, 0, 0), (0, 0, 0), False, "csv"))
    joint,inertial,centrifugal,coriolis,gravity,total,column,link2,link3,load2,load3
    1,0.0,0.0,0.0,0.0,0.0,0.0,0.0,0.0,0.0,0.0
    2,0.0,-0.0,-0.0,-15.94125,-15.94125,0.0,-4.905,-11.036249999999999,0.0,0.0
    3,0.0,-0.0,0.0,-3.67875,-3.67875,0.0,0.0,-3.67875,0.0,0.0
    <BLANKLINE>
    """
    joints = joints_report(finite_torques(arm, *(in_radians(x, rad) for x in (q, qd, qdd))))
    state = {"q": list(q), "qd": list(qd), "qdd": list(qdd)}
    if fmt == "json":
        import json

        return json.dumps({"units": units(rad), "state": state, "arm": arm.values(),
                           "joints": joints}, indent=2, allow_nan=False) + "\n"
    if fmt == "csv":
        header = ["joint", *TERMS, "total", *BODIES]
        rows = [[j["joint"], *(j[n] for n in (*TERMS, "total")), *j["bodies"].values()]
                for j in joints]
        return "\n".join(",".join(map(str, r)) for r in [header] + rows) + "\n"
    return _table(arm, preset, state, units(rad), joints)


def finite_torques(arm, q, qd, qdd):
    """:func:`~chain3dof_cli.torques.state_torques`, every value finite, or a
    :class:`~chain3dof_cli.errors.NotFiniteError` naming the torque that overflowed.  Where
    pure Python raises instead (``OverflowError`` for a rate squared past 1e308, a math
    domain error for the sine of an infinite angle) the compiled kernel, which gives
    infinities instead, finds the quantity; numpy is imported on that path only.

    >>> from chain3dof_cli.parameters import Arm
    >>> finite_torques(Arm(), (0, 1, 0), (0, 0, 0), (0, 0, 0)).total[1] < 0
    True
    >>> finite_torques(Arm(), (0, 0, 0), (1e200, 0, 0), (0, 0, 0))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    chain3dof_cli.errors.NotFiniteError: the torque at joint 2 overflows (not finite) for this...
    """
    where = "for this arm and state"
    try:
        result = state_torques(arm, q, qd, qdd)
    except (OverflowError, ValueError):
        from ..numerics import joint_torques

        result = joint_torques(arm, q, qd, qdd)
        finite_or_error(torque_quantities(result), where)
        raise NotFiniteError(f"the torques overflow (not finite) {where}") from None
    finite_or_error(torque_quantities(result), where)
    return result


def _table(arm, preset, state, unit, joints):
    width = 12
    line = lambda label, values: f"  {label:<24}" + "".join(_cell(v, width) for v in values)
    out = [
        f"Arm{f' (from preset {preset!r})' if preset else ''}: {_arm_summary(arm)}",
        f"State: q = {_triple(state['q'])} {unit['angle']}, "
        f"qd = {_triple(state['qd'])} {unit['rate']}, "
        f"qdd = {_triple(state['qdd'])} {unit['acceleration']}",
        "",
        f"Torque the actuators must supply, N m{'':<4}"
        + "".join(f"{'joint ' + str(i):>{width}}" for i in (1, 2, 3)),
    ]
    for term in TERMS:
        out.append(line(TERM_LABELS[term], [j[term] for j in joints]))
    out.append("  " + "-" * (24 + 3 * width))
    out.append(line("total", [j["total"] for j in joints]))
    out.append("")
    out.append("  share of each body (motion and gravity)")
    for body in BODIES:
        out.append(line("  " + body, [j["bodies"][body] for j in joints]))
    return "\n".join(out) + "\n"


def _cell(value, width):
    text = f"{value:.4f}" if abs(value) < 1e7 else f"{value:.3e}"
    # A term that is zero up to rounding should not print as -0.0000.
    return f"{'0.0000' if text == '-0.0000' else text:>{width}}"


def _triple(values):
    return "(" + ", ".join(f"{v:g}" for v in values) + ")"


def _arm_summary(arm):
    values = arm.values()
    return ", ".join(f"{n}={values[n]:g}" for n in PARAMETERS) + \
        ", gravity=" + _triple(arm.gravity)


def render_params(arm, preset):
    """``chain3dof params``: every parameter with its unit and meaning.

    >>> from chain3dof_cli.parameters import Arm
    >>> print(render_params(Arm(), None).splitlines()[7])
      l2             0.5 m    length of link 2
    """
    name = preset or DEFAULT_PRESET
    out = [f"Preset {name!r}: {PRESETS[name][0]}",
           "The memo gives no numbers; every preset is illustrative.", ""]
    for key, p in PARAMETERS.items():
        out.append(f"  {key:<8}{getattr(arm, key):>10g} {p.unit:<4} {p.description}")
    out.append(f"  {'gravity':<8}{_triple(arm.gravity):>10} m/s^2 gravity vector, z up")
    out.append("")
    out.append("Presets: " + ", ".join(PRESETS))
    return "\n".join(out) + "\n"


def render_equations(offsets, loads, bodies, fmt):
    """``chain3dof equations``: G_i, I_ij and V_ijk (the whole coefficient of each product of
    rates), simplified, in the memo's notation.

    >>> lines = render_equations(False, False, False, "text").splitlines()
    >>> print(lines[14]); print(lines[-1])
    I_33 = l3**2*m3/3
    V_333 = 0
    """
    from ..symbolic import notation
    from ..symbolic.derivation import body_assembled, derive

    render = notation.latex if fmt == "latex" else notation.text
    show = lambda expr: render(notation.by_mass(expr))
    d = derive(offsets, loads)
    title = ("device with offsets" if offsets else "device without offsets") + \
        (", with loads M2 and M3" if loads else "")
    out = [f"# {title}: T_i = G_i + sum_j I_ij qdd_j + sum_(j<=k) V_ijk qd_j qd_k",
           "# (V_ijk is the whole coefficient of qd_j qd_k: the memo's C_ijk + C_ikj for "
           "j != k, C_ijj for j == k)", ""]
    out += _assembled_lines(d.assembled, show)
    if bodies:
        for name in d.bodies:
            out.append("")
            out.append(f"# share of {name} (T_i{name})")
            out += _assembled_lines(body_assembled(offsets, loads, name), show)
    return "\n".join(out) + "\n"


def _assembled_lines(c, show):
    out = []
    for i in range(3):
        out.append(f"G_{i + 1} = {show(c.gravity[i])}")
    for i in range(3):
        for j in range(3):
            out.append(f"I_{i + 1}{j + 1} = {show(c.inertia[i][j])}")
    for i in range(3):
        for (j, k), value in c.rate_products[i].items():
            out.append(f"V_{i + 1}{j + 1}{k + 1} = {show(value)}")
    return out
