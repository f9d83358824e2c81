"""The one kind of error a user can cause and fix: a bad number, file, answer or request.

Every such error is a :class:`UserError` (or a subclass named for where it arises), carries a
message of one line that says what is wrong and where, and is turned into that line on stderr
with exit status 2 in one place, :func:`chain3dof_cli.cli.main.main`.  Anything else that
escapes is a bug in chain3dof, not in the user's input.

Three helpers keep the contract the same everywhere: :func:`read_float` reads a number the one
strict way (ASCII decimal or scientific notation), :func:`plain` shows a number in a message
as the user would write it, and :func:`finite_or_error` refuses a result that overflowed,
naming the quantity.  This module imports only the standard library (the terminal query runs
through it).

>>> from chain3dof_cli.parameters import ArmError
>>> issubclass(ArmError, UserError)
True
>>> str(UserError("m2 must be a number, not 'two'"))
"m2 must be a number, not 'two'"
"""

import math


class UserError(ValueError):
    """Something the user gave that cannot be used as given (one line, for the user).

    An arm with a negative mass is one: :class:`~chain3dof_cli.parameters.ArmError` is a
    subclass, so ``cli.main`` prints its message and exits with status 2.

    >>> from chain3dof_cli.parameters import Arm
    >>> try:
    ...     Arm(m2=-1.0)
    ... except UserError as error:
    ...     print(type(error).__name__, isinstance(error, ValueError))
    ArmError True
    """


class NotFiniteError(UserError):
    """A result that overflowed (infinite or NaN) for the arm and state given.

    The memo's first device, with its load, spun at 1e200 rad/s:

    >>> from chain3dof_cli.parameters import preset
    >>> from chain3dof_cli.cli.report import finite_torques
    >>> finite_torques(preset("offsets-loaded"), (0, 1, 0), (1e200, 0, 0), (0, 0, 0))
    Traceback (most recent call last):
    ...
    chain3dof_cli.errors.NotFiniteError: the torque at joint 2 overflows (not finite) for this arm and state
    """


#: The characters a number may be written with: ASCII digits, sign, point, exponent, blanks.
NUMBER_CHARACTERS = frozenset("0123456789+-.eE \t")


def read_float(text):
    """``text`` as a float when it is a number in ASCII decimal or scientific notation
    (blanks around it allowed), else ``None``.  Python's ``float`` also takes ``1_0``, other
    scripts' digits (``١٢``), ``inf`` and ``nan``; a number typed for chain3dof is none of those.
    Too large a number reads as an infinity, which the caller refuses as not finite.

    >>> read_float(" -1.5e3 "), read_float("12"), read_float(".5")
    (-1500.0, 12.0, 0.5)
    >>> [read_float(t) for t in ("1_0", "١٢", "nan", "inf", "0x10", "", "1e", "--1")]
    [None, None, None, None, None, None, None, None]
    >>> read_float("1e400")
    inf
    """
    if not isinstance(text, str) or not NUMBER_CHARACTERS.issuperset(text):
        return None
    try:
        return float(text)
    except ValueError:
        return None


def expected_number(text):
    """What ``text``, which :func:`read_float` refused or read as an infinity, should have
    been: "a finite number" if Python would read it as NaN or an infinity, else "a number".

    >>> expected_number("nan"), expected_number("1e400"), expected_number("1_0")
    ('a finite number', 'a finite number', 'a number')
    """
    try:
        return "a number" if math.isfinite(float(text)) else "a finite number"
    except (TypeError, ValueError):
        return "a number"


#: The most of a user's text a message repeats.
SHOWN_CHARACTERS = 50


def plain(value):
    """A number (or a sequence of them) as a message shows it: ``0.0``, not
    ``np.float64(0.0)``; a text quoted; anything else as ``str`` shows it.

    >>> plain(0.5), plain(3), plain((1, 2.5)), plain("x")
    ('0.5', '3', '(1, 2.5)', "'x'")
    >>> plain("9" * 5000)   # a message stays short whatever was typed
    "'99999999999999999999999999999999999999999999999999...' (5000 characters)"
    """
    if isinstance(value, str):
        if len(value) > SHOWN_CHARACTERS:
            return f"{value[:SHOWN_CHARACTERS]!r}"[:-1] + f"...' ({len(value)} characters)"
        return repr(value)
    if isinstance(value, bool):
        return repr(value)
    if isinstance(value, int) and not hasattr(value, "dtype"):
        return str(value)
    try:
        return repr(float(value))
    except (TypeError, ValueError):
        pass
    try:
        return "(" + ", ".join(plain(v) for v in value) + ")"
    except TypeError:
        return str(value)


def finite_or_error(named_values, where):
    """Refuse the first of ``named_values`` (pairs of a name and a number, a sequence of
    numbers or a numpy array) that holds a value that is not finite: a
    :class:`NotFiniteError` "NAME overflows (not finite) WHERE".  ``where`` is a phrase, or
    a function of the flat index of the first bad value (a row of a batch) that gives one.

    >>> finite_or_error([("the torque at joint 1", (1.0, 2.0))], "here")
    >>> finite_or_error([("the torque at joint 2", (1.0, math.inf))],
    ...                 "for this arm and state")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    chain3dof_cli.errors.NotFiniteError: the torque at joint 2 overflows (not finite) for this...
    """
    for name, values in named_values:
        bad = _first_not_finite(values)
        if bad is not None:
            place = where(bad) if callable(where) else where
            raise NotFiniteError(f"{name} overflows (not finite) {place}")


def _first_not_finite(values):
    if hasattr(values, "dtype"):  # a numpy array: checked whole, searched only when bad
        import numpy as np

        flat = np.asarray(values, dtype=np.float64).ravel()
        if np.isfinite(flat).all():
            return None
        return int(np.flatnonzero(~np.isfinite(flat))[0])
    if isinstance(values, (int, float)):
        return None if math.isfinite(values) else 0
    return next((k for k, v in enumerate(values) if not math.isfinite(v)), None)


def torque_quantities(result):
    """``(name, values)`` for every torque a result reports, joint by joint: the torque, then
    each of its terms, then each body's share.  ``result`` is one state's
    :class:`~chain3dof_cli.torques.StateTorques` (values: a number per joint) or a batch's
    :class:`~chain3dof_cli.numerics.TorqueBreakdown` (values: an array over the states).

    >>> from chain3dof_cli.parameters import Arm
    >>> from chain3dof_cli.torques import state_torques
    >>> result = state_torques(Arm(), (0, 1, 0), (0, 0, 0), (0, 0, 0))
    >>> names = [name for name, _ in torque_quantities(result)]
    >>> for name in names[:3] + names[-1:]:
    ...     print(name)
    the torque at joint 1
    the inertial term of the torque at joint 1
    the centrifugal term of the torque at joint 1
    load3's share of the torque at joint 3
    """
    if hasattr(result, "terms"):
        terms, total, bodies = result.terms, result.total, result.bodies
    else:
        from dataclasses import fields

        terms = {f.name: getattr(result, f.name) for f in fields(result)
                 if f.name not in ("total", "bodies")}
        total, bodies = result.total, result.bodies
    at = (lambda values, j: values[j]) if isinstance(total, tuple) else \
        (lambda values, j: values[..., j])
    for j in range(3):
        torque = f"the torque at joint {j + 1}"
        yield torque, at(total, j)
        for name, values in terms.items():
            yield f"the {name} term of {torque}", at(values, j)
        for name, values in bodies.items():
            yield f"{name}'s share of {torque}", at(values, j)
