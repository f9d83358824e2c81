"""Numbers as students type them: arithmetic of numbers, an optional unit, lists of three.

``2.45``, ``-9.81*0.5``, ``3.2 N m``, ``3.2 N*m``, ``[1.5, -2, 0] N m`` and ``320 mm`` (where
the exercise asks for metres) are all read by the same safe parser as expressions
(:mod:`.parsing`), with no names allowed but ``pi``.

>>> read_number("3.2 N*m", "N m")
3.2
>>> read_number("250 mm", "m")
0.25
>>> read_vector("[1, -2, 0.5] N m", "N m")
(1.0, -2.0, 0.5)
"""

import ast
import re

from .messages import say
from .parsing import AnswerError, admit, parse_tree, prepare, refuse_decimal_comma

#: unit -> {spelling with spaces, '*', '.', '·' removed: factor to that unit}
UNITS = {
    "N m": {"Nm": 1.0, "mN": 1.0, "J": 1.0},
    "J": {"J": 1.0, "Nm": 1.0, "kJ": 1000.0},
    "kg m^2": {"kgm^2": 1.0, "kgm**2": 1.0, "kgm2": 1.0},
    "m": {"m": 1.0, "cm": 0.01, "mm": 0.001},
    "m/s": {"m/s": 1.0, "ms^-1": 1.0, "ms**-1": 1.0},
    "kg": {"kg": 1.0, "g": 0.001},
    "rad/s": {"rad/s": 1.0, "1/s": 1.0, "s^-1": 1.0},
}

_TRAILING_WORD = re.compile(r"[\d.)\]\s]\s*([A-Za-z][A-Za-z0-9*/^.\s\-]*)$")


def _spelling(unit_text):
    return re.sub(r"[\s*.\u00b7]", "", unit_text)


def split_unit(text, unit):
    """(number text, factor to ``unit``): a trailing unit, if any, recognised and removed.
    Every place a unit could start is tried, so ``3.2e3 Nm`` keeps its exponent.

    >>> split_unit("3.2e3 Nm", "N m"), split_unit("250 mm", "m"), split_unit("-33.69", "N m")
    (('3.2e3', 1.0), ('250', 0.001), ('-33.69', 1.0))
    """
    text = prepare(text)
    table = UNITS.get(unit, {})
    for i, char in enumerate(text):
        if char.isalpha() and text[:i].strip() and _spelling(text[i:]) in table:
            return text[:i].rstrip(" *"), table[_spelling(text[i:])]
    return text, 1.0


def _parsed(body, unit):
    """The tree of the number part; an unknown unit is named as such, not as bad syntax."""
    try:
        return parse_tree(body)
    except AnswerError:
        word = _TRAILING_WORD.search(body)
        if word and word.group(1).strip() not in ("pi",):
            unit_typed = word.group(1).strip()
            raise AnswerError(say("unit", unit=unit_typed, wanted=unit) if unit
                              else say("unit_none", unit=unit_typed)) from None
        raise


def _number(node, text):
    value = admit(node, text, ()).value({})
    if value != value:  # NaN: e.g. a square root of a negative number
        raise AnswerError("the answer is not a real number")
    return value


def read_number(text, unit=""):
    """A float in ``unit`` from a student's text, or an :class:`AnswerError`.

    The torque at joint 2 of the memo's first device with its load, for student ``ada``
    (-33.687 N m), typed three ways, and once in a unit that is not a torque's:

    >>> read_number("-33.69 N m", "N m"), read_number("-33.69 Nm", "N m"), read_number("-33.69", "N m")
    (-33.69, -33.69, -33.69)
    >>> read_number("-33.69 ft", "N m")
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.parsing.AnswerError: the unit 'ft' is not one for this answer; give it in N m or as a plain number
    """
    body, factor = split_unit(text, unit)
    refuse_decimal_comma(body)
    if "," in body:            # a list, however it is bracketed (the page says the same)
        raise AnswerError(say("one_number"))
    tree = _parsed(body, unit)
    if isinstance(tree, (ast.Tuple, ast.List)):
        raise AnswerError(say("one_number"))
    return _number(tree, text) * factor


def vector_parts(text, count=3, unit=""):
    """The component trees of ``[a, b, c]``, ``(a, b, c)`` or ``a, b, c``.

    >>> [ast.unparse(node) for node in vector_parts("1.46, -33.69, -5.955")]
    ['1.46', '-33.69', '-5.955']
    """
    tree = _parsed(text, unit)
    if not isinstance(tree, (ast.Tuple, ast.List)):
        raise AnswerError(say("count", count=count))
    if len(tree.elts) != count:
        raise AnswerError(say("count_not", count=count, given=len(tree.elts)))
    return tree.elts


def read_vector(text, unit="", count=3):
    """A tuple of ``count`` floats in ``unit``.

    Student ``ada``'s three torques (N m) on the memo's first device with its load:

    >>> read_vector("[1.46, -33.69, -5.955] N m", "N m")
    (1.46, -33.69, -5.955)
    >>> read_vector("[1.46, -33.69]", "N m")
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.parsing.AnswerError: give 3 components, not 2
    """
    body, factor = split_unit(text, unit)
    return tuple(_number(node, text) * factor for node in vector_parts(body, count, unit))
