"""Deciding whether an answer *is* the expected expression: exact rational arithmetic at random
rational points, with every cost bounded by counting, never by a clock.

Every expected answer of the bank is a rational function of the sines and cosines of the joint
angles and their sums (the memo's ``s2``, ``c23``, "The second link"), of the rates, the
accelerations and the parameters.  The tangent half-angle ``t = tan(theta/2)`` makes the sine
and cosine rational too::

    sin theta = 2t / (1 + t**2),    cos theta = (1 - t**2) / (1 + t**2),

and a sum of angles goes through the addition formulas (``cos theta + i sin theta`` multiplied
out), so ``s23 = s2*c3 + c2*s3`` holds *exactly*.  Two such answers are the same function
exactly when their difference, a rational function of independent variables, is zero; a
nonzero one vanishes at a random point of ``[1, N]**n`` with probability at most its degree
over ``N`` (the Schwartz-Zippel lemma).  With ``N = 2**24``, degrees below a few hundred and
:data:`POINTS` points, a wrong answer passes with probability below ``1e-25``; a right one
always passes.  An angle outside any sine (``theta2*m2``) and ``pi`` outside one are
transcendental over everything else, so each gets a value of its own.

What this cannot take exactly (the sine of a mass, ``sqrt`` of a number that is not a square
at the point, ``sin(pi/3)``) or what grows beyond :data:`MAX_BITS` bits is *undecided*: the
caller says so, it never guesses.  The points are drawn from SHA-256 of a key the caller gives
(the exercise, the seed and the answer), so the same answer gets the same verdict every run,
on an idle or a saturated machine.

>>> from chain3dof_cli.exercises.parsing import read_expression
>>> names = ["theta2", "theta3"]
>>> decide(read_expression("s23", names).tree,
...        read_expression("s2*c3 + c2*s3", names).tree, "doctest").status
'correct'
>>> decide(read_expression("s2^2", names).tree, read_expression("1 - c2", names).tree,
...        "doctest").status
'wrong'
>>> decide(read_expression("sin(theta2*theta3)", names).tree,
...        read_expression("s2", names).tree, "doctest").status
'undecided'
"""

import ast
import hashlib
import math
import random
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

from .messages import say

#: Points at which two answers must agree exactly.
POINTS = 5
#: Values are drawn from 1 .. SPREAD (and -SPREAD .. SPREAD for signed quantities).
SPREAD = 2 ** 24
#: The largest numerator or denominator, in bits, any intermediate value may have.
MAX_BITS = 20_000
#: The largest integer multiple of an angle a sine or cosine may take (sin(n*theta)).
MAX_MULTIPLE = 48
#: The largest root (the 3 of x**(1/3)) taken exactly.
MAX_ROOT = 12


class Undecided(Exception):
    """The exact arithmetic cannot take this answer (the reason is for the student).

    >>> from fractions import Fraction as F
    >>> power(F(2), F(1, 2))
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.exact.Undecided: it takes a root that is not a rational number
    """


class Undefined(Exception):
    """The expression has no value at this point (a pole, a root of a negative number).

    >>> from fractions import Fraction as F
    >>> power(F(-4), F(1, 2))
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.exact.Undefined: a root of a negative number
    """


@dataclass(frozen=True)
class Verdict:
    """``status``: correct, wrong or undecided, the ``reason`` when there is one, and for a
    wrong answer that is a constant multiple of the right one, that ``ratio``.

    Link 2's gravity torque, -m2 g l2 s2 / 2, given with the wrong sign:

    >>> import ast
    >>> expected = ast.parse("-m2*g*l2*sin(theta2)/2", mode="eval").body
    >>> decide(ast.parse("m2*g*l2*sin(theta2)/2", mode="eval").body, expected, "doc")
    Verdict(status='wrong', reason='', ratio=Fraction(-1, 1))
    """

    status: str
    reason: str = ""
    ratio: object = None


def is_angle(name):
    """Whether a canonical name is a joint angle (``theta2``), not a rate (``thetadot2``).

    >>> is_angle("theta2"), is_angle("thetadot2"), is_angle("delta2")
    (True, False, False)
    """
    return name.startswith("theta") and name[5:].isdigit()


def _positive(name):
    """Parameters (masses, lengths, offsets, g) are positive; angles, rates, accelerations
    and gravity's components take either sign."""
    return not (name.startswith("theta") or name in ("g1", "g2", "g3"))


@dataclass(frozen=True)
class Point:
    """A point where answers are compared exactly: each name's rational value, and each
    angle's exact (cos, sin) from a rational tangent half-angle, so cos^2 + sin^2 = 1.

    >>> from fractions import Fraction as F
    >>> point = Point({"theta2": F(0)}, {"theta2": (F(3, 5), F(4, 5))})
    >>> point.turns["theta2"][0] ** 2 + point.turns["theta2"][1] ** 2
    Fraction(1, 1)
    """

    values: dict      # name -> Fraction (an angle's own value, used outside sines)
    turns: dict       # angle -> (cos, sin), exact, from its tangent half-angle


def draw_point(rng, names):
    """One random rational point for the canonical ``names`` (and ``pi``).

    Masses are positive integers; an angle's cosine and sine are exact rationals:

    >>> import random
    >>> point = draw_point(random.Random(0), {"m2", "theta2"})
    >>> point.values["m2"] > 0, sum(x * x for x in point.turns["theta2"])
    (True, Fraction(1, 1))
    """
    values, turns = {}, {}
    for name in sorted(names):
        low = 1 if _positive(name) else -SPREAD
        values[name] = Fraction(rng.randint(low, SPREAD))
        if is_angle(name):
            t = Fraction(rng.randint(-SPREAD, SPREAD), rng.randint(1, 2 ** 8))
            turns[name] = ((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t))
    return Point(values, turns)


def _bounded(x):
    if max(x.numerator.bit_length(), x.denominator.bit_length()) > MAX_BITS:
        raise Undecided(say("too_big", bits=MAX_BITS))
    return x


def _bits(x):
    return max(x.numerator.bit_length(), x.denominator.bit_length(), 1)


def value(node, point):
    """The exact value (a Fraction) of an admitted answer tree (:mod:`.parsing`) at a point;
    :class:`Undefined` where it has none, :class:`Undecided` where exact arithmetic cannot
    follow it.

    Link 2's gravity torque (N m) for 2 kg, 0.5 m and 9.81 m/s^2, exactly:

    >>> import ast
    >>> from fractions import Fraction as F
    >>> tree = lambda text: ast.parse(text, mode="eval").body
    >>> point = Point({"m2": F(2), "l2": F(1, 2), "g": F(981, 100), "theta2": F(0)},
    ...               {"theta2": (F(3, 5), F(4, 5))})     # theta2 with cos 3/5, sin 4/5
    >>> value(tree("-m2*g*l2*sin(theta2)/2"), point)
    Fraction(-981, 250)
    >>> value(tree("1/(theta2 - theta2)"), point)
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.exact.Undefined: division by zero
    """
    if isinstance(node, ast.Constant):
        if isinstance(node.value, float):
            return Fraction(repr(node.value))  # the decimal as typed: 0.1 is 1/10
        return Fraction(node.value)
    if isinstance(node, ast.Name):
        if node.id not in point.values:
            raise Undecided(say("unknown_name", name=node.id))
        return point.values[node.id]
    if isinstance(node, ast.UnaryOp):
        inner = value(node.operand, point)
        return -inner if isinstance(node.op, ast.USub) else inner
    if isinstance(node, ast.Call):
        return _function(node.func.id, node.args[0], point)
    if isinstance(node, ast.BinOp):
        left = value(node.left, point)
        if isinstance(node.op, ast.Pow):
            return power(left, value(node.right, point))
        right = value(node.right, point)
        if isinstance(node.op, ast.Add):
            return _bounded(left + right)
        if isinstance(node.op, ast.Sub):
            return _bounded(left - right)
        if isinstance(node.op, ast.Mult):
            return _bounded(left * right)
        if isinstance(node.op, ast.Div):
            if right == 0:
                raise Undefined("division by zero")
            return _bounded(left / right)
    raise Undecided(say("unknown_name", name=type(node).__name__))


def power(base, exponent):
    """``base ** exponent`` exactly: any integer exponent, a fractional one when the root is
    exact at this point.

    >>> from fractions import Fraction as F
    >>> power(F(9, 4), F(1, 2)), power(F(2), F(-3))
    (Fraction(3, 2), Fraction(1, 8))
    """
    if exponent.denominator == 1:
        n = exponent.numerator
        if base == 0 and n < 0:
            raise Undefined("division by zero")
        if _bits(base) * abs(n) > MAX_BITS:
            raise Undecided(say("too_big", bits=MAX_BITS))
        return base ** n
    if base < 0:
        raise Undefined("a root of a negative number")
    if exponent.denominator > MAX_ROOT:
        raise Undecided(say("irrational_root"))
    root = _root(base, exponent.denominator)
    return power(root, Fraction(exponent.numerator))


def _root(x, k):
    top, bottom = _integer_root(x.numerator, k), _integer_root(x.denominator, k)
    if top ** k != x.numerator or bottom ** k != x.denominator:
        raise Undecided(say("irrational_root"))
    return Fraction(top, bottom)


def _integer_root(n, k):
    """The integer part of the k-th root of n >= 0 (Newton's method on integers)."""
    if n < 2:
        return n
    guess = 1 << -(-n.bit_length() // k)
    while True:
        better = ((k - 1) * guess + n // guess ** (k - 1)) // k
        if better >= guess:
            return guess
        guess = better


def _function(name, argument, point):
    if name == "sqrt":
        return power(value(argument, point), Fraction(1, 2))
    cos, sin = turn(argument, point)
    if name == "sin":
        return sin
    if name == "cos":
        return cos
    if cos == 0:
        raise Undefined("tan of a right angle")
    return _bounded(sin / cos)


def linear_form(node):
    """The argument of a sine as {angle or "pi" or "": coefficient}: an integer combination
    of angles (and multiples of pi); anything else is :class:`Undecided`.

    >>> import ast
    >>> from fractions import Fraction as F
    >>> tree = lambda text: ast.parse(text, mode="eval").body
    >>> sorted(linear_form(tree("2*theta2 - theta3 + pi/2")).items())
    [('pi', Fraction(1, 2)), ('theta2', Fraction(2, 1)), ('theta3', Fraction(-1, 1))]
    """
    if isinstance(node, ast.Constant):
        return {"": Fraction(repr(node.value)) if isinstance(node.value, float)
                else Fraction(node.value)}
    if isinstance(node, ast.Name) and (is_angle(node.id) or node.id == "pi"):
        return {node.id: Fraction(1)}
    if isinstance(node, ast.UnaryOp):
        form = linear_form(node.operand)
        return {k: -v for k, v in form.items()} if isinstance(node.op, ast.USub) else form
    if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub)):
        left, right = linear_form(node.left), linear_form(node.right)
        sign = 1 if isinstance(node.op, ast.Add) else -1
        return {k: left.get(k, 0) + sign * right.get(k, 0) for k in {*left, *right}}
    if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Mult, ast.Div)):
        left, right = linear_form(node.left), linear_form(node.right)
        if isinstance(node.op, ast.Div):
            if set(right) != {""} or right[""] == 0:
                raise Undecided(say("odd_sine"))
            return {k: v / right[""] for k, v in left.items()}
        constant, other = (left, right) if set(left) <= {""} else (right, left)
        if not set(constant) <= {""}:
            raise Undecided(say("odd_sine"))
        return {k: v * constant.get("", 0) for k, v in other.items()}
    raise Undecided(say("odd_sine"))


def turn(argument, point):
    """(cos, sin) of an argument: the product of each angle's exact turn, raised to its
    multiple (the addition formulas), times a quarter turn for each pi/2.

    >>> import ast
    >>> from fractions import Fraction as F
    >>> tree = lambda text: ast.parse(text, mode="eval").body
    >>> point = Point({"m2": F(2), "l2": F(1, 2), "g": F(981, 100), "theta2": F(0)},
    ...               {"theta2": (F(3, 5), F(4, 5))})     # theta2 with cos 3/5, sin 4/5
    >>> turn(tree("2*theta2"), point)                  # cos 2x = c^2 - s^2, sin 2x = 2 s c
    (Fraction(-7, 25), Fraction(24, 25))
    >>> turn(tree("theta2 + pi/2"), point)
    (Fraction(-4, 5), Fraction(3, 5))
    """
    form = {k: v for k, v in linear_form(argument).items() if v}
    if form.get("", 0):
        raise Undecided(say("odd_sine"))
    quarters = form.pop("pi", Fraction(0)) * 2
    if quarters.denominator != 1:
        raise Undecided(say("odd_sine"))
    result = [(Fraction(1), Fraction(0)), (Fraction(0), Fraction(1)),
              (Fraction(-1), Fraction(0)), (Fraction(0), Fraction(-1))][quarters.numerator % 4]
    for angle, multiple in sorted(form.items()):
        if multiple.denominator != 1 or abs(multiple) > MAX_MULTIPLE:
            raise Undecided(say("odd_sine"))
        cos, sin = point.turns[angle]
        step = (cos, sin if multiple > 0 else -sin)
        for _ in range(abs(multiple.numerator)):
            result = _times(result, step)
    return result


def _times(a, b):
    return (_bounded(a[0] * b[0] - a[1] * b[1]), _bounded(a[0] * b[1] + a[1] * b[0]))


def names_in(tree):
    """Every name a tree uses (``pi`` included).

    >>> import ast
    >>> sorted(names_in(ast.parse("m2*l2**2*sin(theta2 + pi)", mode="eval").body))
    ['l2', 'm2', 'pi', 'theta2']
    """
    return {n.id for n in ast.walk(tree) if isinstance(n, ast.Name) and
            n.id not in ("sin", "cos", "tan", "sqrt")}


@lru_cache(maxsize=256)
def library_tree(text):
    """The tree of a library expression written by ``sympy.sstr`` (trusted: computed here).

    >>> ast.unparse(library_tree("-g*l2*m2*sin(theta2)/2"))
    '-g * l2 * m2 * sin(theta2) / 2'
    """
    return ast.parse(text, mode="eval").body


def expected_tree(expr):
    """The tree of a library (sympy) expression, or of a :class:`Written` one, for
    :func:`decide`.

    Link 2's gravity torque from the derivation (memo, "Gravitational torque components in
    simple case"):

    >>> from chain3dof_cli.exercises.bank import instance
    >>> ast.unparse(expected_tree(instance("link2-gravity-torque").expected))
    '-g * l2 * m2 * sin(theta2) / 2'
    """
    if isinstance(expr, Written):
        return expr.tree
    import sympy as sp

    return library_tree(sp.sstr(expr, full_prec=True))


_FLOATS = {"__builtins__": {}, "sin": math.sin, "cos": math.cos, "tan": math.tan,
           "sqrt": math.sqrt, "pi": math.pi}


@dataclass(frozen=True)
class Written:
    """A library expression as the text ``sympy.sstr`` wrote for it (generated, so trusted):
    what a check needs of an expected answer, without sympy.

    >>> w = Written("l2**2*m2*sin(theta2)**2/3")
    >>> sorted(w.names), w.values([{"l2": 1.0, "m2": 3.0, "theta2": math.pi / 2}])
    (['l2', 'm2', 'theta2'], [1.0])
    """

    text: str

    @property
    def tree(self):
        return library_tree(self.text)

    @property
    def names(self):
        """Its symbols' canonical names (as sympy's ``free_symbols``: no ``pi``)."""
        return names_in(self.tree) - {"pi"}

    def values(self, points):
        """Its float values at the points (canonical name -> float)."""
        code = _compiled(self.text)
        return [float(eval(code, _FLOATS, dict(point))) for point in points]


@lru_cache(maxsize=256)
def _compiled(text):
    return compile(text, "<library expression>", "eval")


def decide(mine, expected, key, count=POINTS):
    """Is tree ``mine`` the same function as tree ``expected``?  A :class:`Verdict`; a wrong
    answer that is a constant multiple of the expected one carries that ``ratio``.

    ``key`` (text) fixes the points: pass what identifies the question and the answer.

    Link 2's gravity torque written another way is correct; one with a square root of an
    angle cannot be followed exactly:

    >>> import ast
    >>> from fractions import Fraction as F
    >>> tree = lambda text: ast.parse(text, mode="eval").body
    >>> expected = tree("-g*l2*m2*sin(theta2)/2")
    >>> decide(tree("-(m2*g)*(l2/2)*sin(theta2)"), expected, "doc")
    Verdict(status='correct', reason='', ratio=None)
    >>> decide(tree("-m2*g*l2*sqrt(theta2)"), expected, "doc").reason
    'it takes a root that is not a rational number'
    """
    rng = random.Random(hashlib.sha256(f"{key}\x00exact".encode()).digest())
    names = names_in(mine) | names_in(expected)
    pairs, undefined = [], 0
    try:
        for _attempt in range(3 * count):
            point = draw_point(rng, names)
            try:
                theirs = value(expected, point)
            except Undefined:
                continue
            try:
                pairs.append((value(mine, point), theirs))
            except Undefined:
                undefined += 1
                continue
            if len(pairs) == count:
                break
    except Undecided as why:
        return Verdict("undecided", str(why))
    return verdict_of(pairs, undefined, count)


def verdict_of(pairs, undefined, count=POINTS):
    """The verdict on (answer, expected) exact values at the usable points.

    >>> from fractions import Fraction as F
    >>> verdict_of([(F(2), F(1)), (F(4), F(2))], 0, count=2)     # twice the right answer
    Verdict(status='wrong', reason='', ratio=Fraction(2, 1))
    >>> verdict_of([], 3, count=2).reason
    'it divides by zero where the expected answer has a value'
    """
    if pairs and all(a == b for a, b in pairs) and len(pairs) >= count:
        return Verdict("correct")
    if pairs and any(a != b for a, b in pairs):
        ratios = {a / b if b else None for a, b in pairs}
        ratio = ratios.pop() if len(ratios) == 1 else None
        return Verdict("wrong", ratio=ratio)
    if undefined:
        return Verdict("wrong", say("undefined"))
    return Verdict("undecided", say("no_points"))
