"""The arm's parameters, its presets, and how a user states them.

The memo (AI Memo 478) names the parameters but gives no numbers: the column is a solid
cylinder of mass ``m1``, radius ``R`` and height ``H`` ("The upright column"), links 2 and 3 are
thin uniform rods (``m2``, ``l2``, ``m3``, ``l3``), the offsets ``delta2`` and ``delta3`` are those of
"Three degree of freedom device with offsets", and ``M2``, ``M3`` are the point masses of "Mass
concentration at the end of link 2 / link 3".  Every numeric preset here is illustrative.

This module imports neither sympy nor numpy: the terminal query reads its arm through it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

from .errors import UserError, plain, read_float, expected_number


class ArmError(UserError):
    """A parameter, preset or arm file that cannot describe an arm (one line, for the user).

    >>> Arm(l2=0.0)
    Traceback (most recent call last):
    ...
    chain3dof_cli.parameters.ArmError: l2 is a length and must be positive (0.0)
    """


@dataclass(frozen=True)
class Parameter:
    r"""One named quantity of the arm: its unit, its kind and what it is.

    ``kind`` drives validation (masses >= 0, lengths > 0, offsets and gravity any finite
    number), the sympy assumptions of its symbol (:data:`SYMBOL_ASSUMPTIONS`) and its
    dimensions in the errata's check (:data:`DIMENSIONS`); ``latex`` is how the book writes it
    where the memo's letter differs from sympy's default (l as ell, delta as a Greek letter).

    >>> PARAMETERS["l2"].description, PARAMETERS["l2"].latex
    ('length of link 2', '\\ell_{2}')
    >>> PARAMETERS["M3"].unit, DIMENSIONS[PARAMETERS["M3"].kind]
    ('kg', 'M')
    """

    name: str
    unit: str
    kind: str
    description: str
    latex: str = ""


def _table(*rows):
    return {row[0]: Parameter(*row) for row in rows}


#: The one table of the arm's parameters, in the documented order (the order of ``Arm``'s
#: fields, of ``chain3dof params`` and of the kernel's arguments).
PARAMETERS = _table(
    ("m1", "kg", "mass", "mass of the upright column (solid cylinder)"),
    ("R", "m", "length", "radius of the column"),
    ("H", "m", "length", "height of the column (drawn; its potential energy is constant)"),
    ("m2", "kg", "mass", "mass of link 2 (thin uniform rod)"),
    ("l2", "m", "length", "length of link 2", r"\ell_{2}"),
    ("m3", "kg", "mass", "mass of link 3 (thin uniform rod)"),
    ("l3", "m", "length", "length of link 3", r"\ell_{3}"),
    ("delta2", "m", "offset", "sideways offset of link 2 from the column's axis", r"\delta_{2}"),
    ("delta3", "m", "offset", "sideways offset of link 3 from the column's axis", r"\delta_{3}"),
    ("M2", "kg", "mass", "point load at the end of link 2"),
    ("M3", "kg", "mass", "point load at the end of link 3 (the load carried)"),
)

#: The components of ``Arm.gravity`` (z up, the column's axis) as the derivation names them,
#: and ``g``, the magnitude of gravity straight down the column (the memo's "simple case").
GRAVITY = _table(
    ("g1", "m/s^2", "acceleration", "x component of gravity"),
    ("g2", "m/s^2", "acceleration", "y component of gravity"),
    ("g3", "m/s^2", "acceleration", "z component of gravity (z up)"),
)
GRAVITY_MAGNITUDE = Parameter("g", "m/s^2", "acceleration",
                              "magnitude of gravity straight down the column")

#: Every name a formula of the arm may use for a parameter or gravity.
SYMBOL_NAMES = (*PARAMETERS, *GRAVITY, GRAVITY_MAGNITUDE.name)

#: sympy assumptions of each kind's symbols: masses and lengths positive, the rest real.
#: (A load of mass zero is allowed numerically; the algebra treats M2, M3 as present.)
SYMBOL_ASSUMPTIONS = {"mass": {"positive": True}, "length": {"positive": True},
                      "offset": {"real": True}, "acceleration": {"real": True}}

#: Each kind's dimensions in mass M, length L and time T, as an expression in those letters.
DIMENSIONS = {"mass": "M", "length": "L", "offset": "L", "acceleration": "L/T**2"}


def symbol_values(arm) -> dict:
    """Every parameter and gravity name of :data:`SYMBOL_NAMES` -> its value for ``arm``.

    >>> values = symbol_values(Arm())
    >>> values["l2"], values["g3"], values["g"]
    (0.5, -9.81, 9.81)
    """
    values = {name: getattr(arm, name) for name in PARAMETERS}
    values.update(zip(GRAVITY, arm.gravity))
    values[GRAVITY_MAGNITUDE.name] = -arm.gravity[2]
    return values


STANDARD_GRAVITY = (0.0, 0.0, -9.81)


@dataclass(frozen=True)
class Arm:
    """One three-joint arm of the memo, in SI units; gravity is a vector, z up.

    >>> Arm().m2, Arm().gravity
    (2.0, (0.0, 0.0, -9.81))
    >>> Arm(delta2=0.1).with_values({"M3": "1.5"}).M3
    1.5
    """

    m1: float = 10.0
    R: float = 0.1
    H: float = 0.5
    m2: float = 2.0
    l2: float = 0.5
    m3: float = 1.5
    l3: float = 0.5
    delta2: float = 0.0
    delta3: float = 0.0
    M2: float = 0.0
    M3: float = 0.0
    gravity: tuple = STANDARD_GRAVITY

    def __post_init__(self):
        for name, kind in ((p.name, p.kind) for p in PARAMETERS.values()):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or isinstance(value, bool):
                raise ArmError(f"{name} must be a number, not {plain(value)}")
            if not math.isfinite(value):
                raise ArmError(f"{name} must be a finite number, not {plain(value)}")
            if kind == "mass" and value < 0:
                raise ArmError(f"{name} is a mass and cannot be negative ({plain(value)})")
            if kind == "length" and value <= 0:
                raise ArmError(f"{name} is a length and must be positive ({plain(value)})")
            object.__setattr__(self, name, float(value))
        object.__setattr__(self, "gravity", gravity_vector(self.gravity))

    def with_values(self, values: dict) -> "Arm":
        """A copy with some parameters replaced; values may be strings as typed by a user.

        >>> Arm().with_values({"M3": "1.5", "delta2": 0.1}).M3
        1.5
        >>> Arm().with_values({"m4": 1})  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        chain3dof_cli.parameters.ArmError: unknown parameter 'm4'; known parameters: m1, R, H, ...
        """
        unknown = sorted(set(values) - set(PARAMETERS) - {"gravity"})
        if unknown:
            raise ArmError(
                f"unknown parameter {plain(unknown[0])}; known parameters: "
                f"{', '.join(PARAMETERS)}"
            )
        parsed = {}
        for name, value in values.items():
            parsed[name] = gravity_vector(value) if name == "gravity" else \
                parse_number(name, value)
        return replace(self, **parsed)

    def values(self) -> dict:
        """The parameters as a plain mapping (gravity as a list), in the documented order.

        >>> values = Arm().values()
        >>> list(values)[:4], values["gravity"]
        (['m1', 'R', 'H', 'm2'], [0.0, 0.0, -9.81])
        """
        out = {f.name: getattr(self, f.name) for f in fields(self)}
        out["gravity"] = list(self.gravity)
        return out


def parse_number(name: str, value) -> float:
    """A user's value for ``name`` as a float, or an :class:`ArmError` that says why not.
    Text must be a number in ASCII decimal or scientific notation
    (:func:`chain3dof_cli.errors.read_float`).

    >>> parse_number("m2", " 2.5e0 "), parse_number("m2", 3)
    (2.5, 3.0)
    >>> parse_number("m2", "1_0")
    Traceback (most recent call last):
    ...
    chain3dof_cli.parameters.ArmError: m2 must be a number, not '1_0'
    """
    if (isinstance(value, (int, float)) or hasattr(value, "dtype")) and \
            not isinstance(value, bool):
        return float(value)
    number = read_float(value)
    if number is None or not math.isfinite(number):
        raise ArmError(f"{name} must be {expected_number(value)}, not {plain(value)}")
    return number


def gravity_vector(value) -> tuple:
    """A user's gravity vector (a list of three numbers, or texts of numbers) as a tuple of
    three finite floats, or an :class:`ArmError` that says why not.

    >>> gravity_vector([0, "0", -9.81])
    (0.0, 0.0, -9.81)
    >>> gravity_vector(5)
    Traceback (most recent call last):
    ...
    chain3dof_cli.parameters.ArmError: gravity must be three finite numbers [gx, gy, gz], not 5
    """
    wrong = ArmError(f"gravity must be three finite numbers [gx, gy, gz], not {plain(value)}")
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__len__") or len(value) != 3:
        raise wrong
    try:
        vector = tuple(parse_number("gravity", g) for g in value)
    except ArmError:
        raise wrong from None
    if not all(math.isfinite(g) for g in vector):
        raise wrong
    return vector


#: Presets.  The memo gives no numbers: these are illustrative, of the size of a small
#: laboratory arm, and say so wherever they are shown.
PRESETS = {
    "no-offsets": (
        "The memo's first device (figure 1): no offsets, no loads. Illustrative numbers.",
        Arm(),
    ),
    "offsets": (
        "A device with offsets like the MIT-Scheinman arm (figure 9), without loads. "
        "Illustrative numbers.",
        Arm(delta2=0.12, delta3=0.06),
    ),
    "offsets-loaded": (
        "The device with offsets carrying point loads at the ends of links 2 and 3. "
        "Illustrative numbers.",
        Arm(delta2=0.12, delta3=0.06, M2=1.0, M3=2.0),
    ),
}

DEFAULT_PRESET = "no-offsets"


def preset(name: str) -> Arm:
    """The arm of a named preset.

    >>> preset("offsets").delta2, preset("offsets-loaded").M3
    (0.12, 2.0)
    """
    try:
        return PRESETS[name][1]
    except KeyError:
        raise ArmError(f"unknown preset {plain(name)}; presets: {', '.join(PRESETS)}") from None


#: Bounds of an arm file: a dozen ``NAME = VALUE`` lines need far less.
ARM_FILE_BYTES, ARM_FILE_LINES = 64 * 1024, 1000


def read_arm_file(path: str, base: Arm) -> Arm:
    """Parameters from a TOML file (``name = value`` lines, optional ``gravity = [gx, gy, gz]``
    and ``preset = "..."``, or all of them under an ``[arm]`` table) laid over ``base``.

    >>> import pathlib, tempfile
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "arm.toml"
    >>> _ = path.write_text('preset = "offsets"\\nM3 = 2.5\\n')
    >>> arm = read_arm_file(str(path), Arm())
    >>> arm.delta2, arm.M3
    (0.12, 2.5)
    """
    from .files import load_toml

    data = load_toml(path, "arm file", limit=ARM_FILE_BYTES, max_lines=ARM_FILE_LINES)
    if "arm" in data and isinstance(data["arm"], dict) and len(data) == 1:
        data = data["arm"]
    preset_name = data.pop("preset", None)
    if preset_name is not None:
        base = preset(str(preset_name))
    return base.with_values(data)


def build_arm(preset_name=None, arm_file=None, overrides=(), gravity=None) -> Arm:
    """The arm a command line asks for: a preset, then a TOML file, then ``NAME=VALUE``
    overrides, then a gravity vector, each laid over the one before.

    >>> arm = build_arm("offsets", overrides=("M3=2",), gravity=(0, 0, -1.62))  # on the Moon
    >>> arm.delta2, arm.M3, arm.gravity
    (0.12, 2.0, (0.0, 0.0, -1.62))
    """
    arm = preset(preset_name or DEFAULT_PRESET)
    if arm_file is not None:
        arm = read_arm_file(arm_file, arm)
    values = {}
    for item in overrides:
        name, sep, value = item.partition("=")
        if not sep:
            raise ArmError(f"--param takes NAME=VALUE, not {plain(item)}")
        values[name.strip()] = value
    if values:
        arm = arm.with_values(values)
    if gravity is not None:
        arm = replace(arm, gravity=gravity_vector(gravity))
    return arm
