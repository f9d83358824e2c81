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
    """A parameter, preset or arm file that cannot describe an arm (one line, for the user)."""


#: name -> (unit, kind, description).  ``kind`` drives validation: masses >= 0, lengths > 0,
#: offsets any finite number.
PARAMETERS = {
    "m1": ("kg", "mass", "mass of the upright column (solid cylinder)"),
    "R": ("m", "length", "radius of the column"),
    "H": ("m", "length", "height of the column (drawn; its potential energy is constant)"),
    "m2": ("kg", "mass", "mass of link 2 (thin uniform rod)"),
    "l2": ("m", "length", "length of link 2"),
    "m3": ("kg", "mass", "mass of link 3 (thin uniform rod)"),
    "l3": ("m", "length", "length of link 3"),
    "delta2": ("m", "offset", "sideways offset of link 2 from the column's axis"),
    "delta3": ("m", "offset", "sideways offset of link 3 from the column's axis"),
    "M2": ("kg", "mass", "point load at the end of link 2"),
    "M3": ("kg", "mass", "point load at the end of link 3 (the load carried)"),
}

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
        for name, (_unit, kind, _text) in PARAMETERS.items():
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
        """A copy with some parameters replaced; values may be strings as typed by a user."""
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
        """The parameters as a plain mapping (gravity as a list), in the documented order."""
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
    """The arm of a named preset."""
    try:
        return PRESETS[name][1]
    except KeyError:
        raise ArmError(f"unknown preset {plain(name)}; presets: {', '.join(PRESETS)}") from None


#: Bounds of an arm file: a dozen ``NAME = VALUE`` lines need far less.
ARM_FILE_BYTES, ARM_FILE_LINES = 64 * 1024, 1000


def read_arm_file(path: str, base: Arm) -> Arm:
    """Parameters from a TOML file (``name = value`` lines, optional ``gravity = [gx, gy, gz]``)
    laid over ``base``."""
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
    overrides, then a gravity vector, each laid over the one before."""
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
