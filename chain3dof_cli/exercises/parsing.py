"""Reading what a student types, safely: a whitelist over Python's ``ast``, nothing evaluated.

An answer is read in three stages, each able to refuse it with one clear line:

1. the raw text: bounded length and bracket depth, ``^`` read as power (students' notation),
   no character outside an answer's alphabet (:data:`FORBIDDEN`: quotes, ``=``, ``;`` ...);
2. ``ast.parse`` in ``eval`` mode, then a walk that admits only numbers, the exercise's names,
   ``+ - * / **``, unary signs and calls of a few named functions (no attributes, subscripts,
   lambdas, comprehensions, keywords, strings ...);
3. size bounds that keep the exact check cheap: the number of nodes, small literal exponents,
   a bound on the polynomial degree and on the digits of any constant.

Only then is a sympy expression *built* from the admitted nodes (never ``eval``, never
``sympify`` of the text), and a float evaluator walks the same nodes for the fast numeric test.
Names follow the memo ("The second link"): ``s2`` = sin(theta2), ``c23`` = cos(theta2 + theta3).

>>> read_expression("m2*l2^2*thetadot2^2/6", ["m2", "l2", "thetadot2"]).sympy
l2**2*m2*thetadot2**2/6
>>> read_expression("__import__('os').system('ls')", ["m2"])
Traceback (most recent call last):
...
chain3dof_cli.exercises.parsing.AnswerError: only numbers, names, + - * / ^ and brackets may appear in an answer
>>> read_expression("__import__(m2)", ["m2"])
Traceback (most recent call last):
...
chain3dof_cli.exercises.parsing.AnswerError: function calls other than sin, cos, tan, sqrt are not allowed
"""

import ast
import math
import operator
import re
from dataclasses import dataclass

from ..errors import UserError
from ..files import nesting
from ..parameters import SYMBOL_NAMES
from .messages import say

MAX_LENGTH = 600
MAX_DEPTH = 40          # brackets and operator nesting
MAX_NODES = 400
MAX_EXPONENT = 12       # |n| in x**n, n a literal number
MAX_DEGREE = 40         # total polynomial degree the exact check may have to expand
MAX_DIGITS = 400        # decimal digits of any constant built from literals
MAX_LITERAL_DIGITS = 20

FUNCTIONS = ("sin", "cos", "tan", "sqrt")


class AnswerError(UserError):
    """An answer that cannot be read; the message says why, in one line, for the student.

    >>> gravity2 = ("m2", "l2", "g", "theta2")     # link 2's gravity torque, -m2 g l2 s2 / 2
    >>> read_expression("2 m2*g*l2", gravity2)
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.parsing.AnswerError: write * between factors (2*l2, not 2 l2)
    """


def _joint_names():
    names = {}
    for i in (1, 2, 3):
        for prefix in ("theta", "q", "th"):
            names[f"{prefix}{i}"] = f"theta{i}"
        for prefix in ("thetadot", "qd", "qdot", "dtheta"):
            names[f"{prefix}{i}"] = f"thetadot{i}"
        for prefix in ("thetaddot", "qdd", "qddot", "ddtheta"):
            names[f"{prefix}{i}"] = f"thetaddot{i}"
    return names


#: Every spelling a student may type -> the canonical name of the quantity.
ALIASES = {
    **_joint_names(),
    **{name: name for name in SYMBOL_NAMES},
    "ell2": "l2", "ell3": "l3",
}

#: The memo's shorthands ("The second link"): name -> (function, angles summed).
SHORTHANDS = {
    **{f"s{i}": ("sin", (f"theta{i}",)) for i in (1, 2, 3)},
    **{f"c{i}": ("cos", (f"theta{i}",)) for i in (1, 2, 3)},
    "s23": ("sin", ("theta2", "theta3")),
    "c23": ("cos", ("theta2", "theta3")),
}

CONSTANTS = {"pi": math.pi}

_BINARY = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "**"}
_UNARY = {ast.UAdd: "+", ast.USub: "-"}


def names_for(symbols):
    """Every name a student may type for an exercise whose answer uses ``symbols``
    (canonical names): the aliases of those symbols and the shorthands they allow.

    With theta2 and theta3 the memo's s23 and c23 are allowed (memo, "The third and last
    link"):

    >>> sorted(names_for(("theta2", "theta3")))
    ['c2', 'c23', 'c3', 'q2', 'q3', 's2', 's23', 's3', 'th2', 'th3', 'theta2', 'theta3']
    """
    allowed = set(symbols)
    typed = {alias: name for alias, name in ALIASES.items() if name in allowed}
    for short, (_fn, angles) in SHORTHANDS.items():
        if all(a in allowed for a in angles):
            typed[short] = short
    return typed


@dataclass(frozen=True)
class Expression:
    """An admitted answer: its validated tree, the names it uses, and builders.

    Link 2's gravity torque as a student types it, in N m for 2 kg, 0.5 m and 9.81 m/s^2
    straight out:

    >>> gravity2 = ("m2", "l2", "g", "theta2")     # link 2's gravity torque, -m2 g l2 s2 / 2
    >>> e = read_expression("-m2*g*l2*s2/2", gravity2)
    >>> ast.unparse(e.tree), sorted(e.names)
    ('-m2 * g * l2 * sin(theta2) / 2', ['g', 'l2', 'm2', 'theta2'])
    >>> e.value({"m2": 2.0, "l2": 0.5, "g": 9.81, "theta2": math.pi / 2}), e.sympy
    (-4.905, -g*l2*m2*sin(theta2)/2)
    """

    text: str
    tree: ast.AST
    names: frozenset     # canonical names used (shorthands resolved to their angles)

    @property
    def sympy(self):
        return _to_sympy(self.tree)

    def value(self, point):
        """The answer's value at ``point`` (canonical name -> float); NaN where undefined."""
        try:
            result = _to_float(self.tree, point)
        except (ValueError, ZeroDivisionError, OverflowError):
            return math.nan
        if isinstance(result, complex) or not math.isfinite(result):
            return math.nan
        return result


def prepare(text):
    """Stage 1: a bounded string with ``^`` read as power.

    >>> prepare(" m2·l2^2 − 1 ")
    'm2*l2**2 - 1'
    """
    if not isinstance(text, str):
        raise AnswerError("the answer must be text")
    text = text.strip()
    if not text:
        raise AnswerError(say("empty"))
    if len(text) > MAX_LENGTH:
        raise AnswerError(say("too_long", length=len(text), limit=MAX_LENGTH))
    if nesting(text, "([{", ")]}") > MAX_DEPTH:
        raise AnswerError(say("too_nested", limit=MAX_DEPTH))
    text = text.replace("^", "**").replace("·", "*").replace("−", "-")
    _refuse_function_power(text)
    if ";" in text:
        raise AnswerError(say("semicolon"))
    if re.search(FORBIDDEN, text):
        raise AnswerError(say("characters"))
    return text


#: Characters no answer may hold, checked before parsing (the page uses this same pattern,
#: sent in its widget data): assignments, statements, strings, comparisons, operators
#: other than + - * / ** ...
FORBIDDEN = r"""[=;"'`\\?:{}@%&|!~$#<>]"""
#: A decimal comma (0,5) in a number or an expression; the page uses the same pattern.
DECIMAL_COMMA = r"\d+,\d+"


def refuse_decimal_comma(text):
    """A decimal comma, where a list is not expected, is named as such.

    >>> refuse_decimal_comma("0,0098 N m")
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.parsing.AnswerError: write a decimal point, not a comma: 0.0098, not 0,0098
    """
    found = re.search(DECIMAL_COMMA, text)
    if found:
        raise AnswerError(say("decimal_comma", typed=found.group(0),
                              fixed=found.group(0).replace(",", ".")))


_FUNCTION_POWER = re.compile(r"\b(sin|cos|tan|sqrt)\s*\*\*\s*(\d+)\s*\(")


def _refuse_function_power(text):
    """``sin^2(theta2)``, the textbook's notation, is a power of the function: say how to
    write it (``sin(theta2)^2``) rather than blame a missing ``*``."""
    found = _FUNCTION_POWER.search(text)
    if not found:
        return
    depth, start = 0, found.end() - 1
    for end in range(start, len(text)):
        depth += {"(": 1, ")": -1}.get(text[end], 0)
        if depth == 0:
            break
    argument = text[start + 1:end].strip() if depth == 0 else "..."
    raise AnswerError(say("function_power", fn=found.group(1), n=found.group(2),
                          arg=argument.replace("**", "^")))


def parse_tree(text):
    """Stages 1 and 2 up to the syntax: the ``ast`` of the prepared text (not yet checked).

    >>> ast.unparse(parse_tree("m2*l2^2/3"))
    'm2 * l2 ** 2 / 3'
    """
    prepared = prepare(text)
    try:
        return ast.parse(prepared, mode="eval").body
    except SyntaxError:
        # two factors side by side ("2 l2", "l2 m2") is the commonest slip: say so
        implicit = re.search(r"[\w.)]\s+[\w(]", prepared)
        raise AnswerError(say("implicit" if implicit else "syntax")) from None
    except (RecursionError, MemoryError, ValueError):
        raise AnswerError("the answer is too deeply nested") from None


def read_expression(text, symbols):
    """An :class:`Expression` over the canonical ``symbols`` an exercise allows, or an
    :class:`AnswerError`.

    >>> gravity2 = ("m2", "l2", "g", "theta2")     # link 2's gravity torque, -m2 g l2 s2 / 2
    >>> sorted(read_expression("-m2*g*l2*sin(q2)/2", gravity2).names)
    ['g', 'l2', 'm2', 'theta2']
    >>> read_expression("-m3*g*l2*s2/2", gravity2)
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.parsing.AnswerError: m3 does not appear in this exercise's answer; use c2, g, l2, m2, s2, theta2
    """
    refuse_decimal_comma(prepare(text))
    return admit(parse_tree(text), text, symbols)


def admit(tree, text, symbols):
    """Stage 2 and 3 on a parsed tree: whitelist every node, then bound its size.

    Aliases become canonical names; a call outside sin, cos, tan, sqrt is refused:

    >>> gravity2 = ("m2", "l2", "g", "theta2")     # link 2's gravity torque, -m2 g l2 s2 / 2
    >>> ast.unparse(admit(parse_tree("th2 + q2"), "th2 + q2", gravity2).tree)
    'theta2 + theta2'
    >>> admit(parse_tree("__import__(g)"), "", gravity2)
    Traceback (most recent call last):
    ...
    chain3dof_cli.exercises.parsing.AnswerError: function calls other than sin, cos, tan, sqrt are not allowed
    """
    typed = names_for(symbols)
    checker = _Checker(typed)
    canonical_tree = checker.visit(tree, 0)
    return Expression(text, canonical_tree, frozenset(checker.used))


class _Checker:
    """Walks a tree once: refuses anything outside the whitelist, resolves names, and
    measures (nodes, degree, digits) so that nothing large is ever built."""

    def __init__(self, typed):
        self.typed = typed
        self.nodes = 0
        self.used = set()

    def visit(self, node, depth):
        self.nodes += 1
        if self.nodes > MAX_NODES:
            raise AnswerError(f"the answer is too long (more than {MAX_NODES} terms and factors)")
        if depth > MAX_DEPTH:
            raise AnswerError("the answer is too deeply nested")
        rebuilt = self._visit(node, depth + 1)
        degree, digits = self.size(rebuilt)
        if degree > MAX_DEGREE:
            raise AnswerError(f"the answer's degree is too high (more than {MAX_DEGREE})")
        if digits > MAX_DIGITS:
            raise AnswerError(f"a number in the answer is too large (more than {MAX_DIGITS} "
                              "digits)")
        return rebuilt

    def _visit(self, node, depth):
        if isinstance(node, ast.Constant):
            value = node.value
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise AnswerError("only numbers and names may appear in the answer "
                                  f"(not {type(value).__name__} literals)")
            if isinstance(value, int) and len(str(value)) > MAX_LITERAL_DIGITS:
                raise AnswerError(f"the number {str(value)[:12]}... is too long")
            if isinstance(value, float) and not math.isfinite(value):
                raise AnswerError("numbers must be finite")
            node = ast.Constant(value)
            node._size = (0, len(str(abs(int(value)))) if isinstance(value, int)
                          else max(1, int(math.log10(abs(value) + 1)) + 1))
            return node
        if isinstance(node, ast.Name):
            return self._name(node.id)
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            left = self.visit(node.left, depth)
            right = self.visit(node.right, depth)
            if isinstance(node.op, ast.Pow):
                self._check_exponent(right)
            return ast.BinOp(left, node.op, right)
        if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
            return ast.UnaryOp(node.op, self.visit(node.operand, depth))
        if isinstance(node, ast.Call):
            return self._call(node, depth)
        raise AnswerError(_refusal(node))

    def _name(self, name):
        if name in CONSTANTS:
            return ast.Name(name)
        if name in FUNCTIONS:
            raise AnswerError(f"{name} is a function: write {name}(...)")
        if name not in self.typed:
            if name in ALIASES or name in SHORTHANDS:
                raise AnswerError(say("not_here", name=name, names=_listing(self.typed)))
            raise AnswerError(say("unknown", name=name, names=_listing(self.typed)))
        canonical = self.typed[name]
        if canonical in SHORTHANDS:
            fn, angles = SHORTHANDS[canonical]
            self.used.update(angles)
            argument = ast.Name(angles[0])
            for angle in angles[1:]:
                argument = ast.BinOp(argument, ast.Add(), ast.Name(angle))
            return ast.Call(ast.Name(fn), [argument], [])
        self.used.add(canonical)
        return ast.Name(canonical)

    def _call(self, node, depth):
        if isinstance(node.func, (ast.Constant, ast.BinOp, ast.UnaryOp)) or (
                isinstance(node.func, ast.Name) and node.func.id in self.typed):
            raise AnswerError(say("implicit"))
        if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS:
            raise AnswerError(f"function calls other than {', '.join(FUNCTIONS)} are not allowed")
        if node.keywords or len(node.args) != 1 or isinstance(node.args[0], ast.Starred):
            raise AnswerError(f"{node.func.id} takes exactly one argument")
        return ast.Call(ast.Name(node.func.id), [self.visit(node.args[0], depth)], [])

    def _check_exponent(self, exponent):
        value = _literal_number(exponent)
        if value is None:
            raise AnswerError("exponents must be plain numbers (like 2, -1 or 1/2)")
        if abs(value) > MAX_EXPONENT:
            raise AnswerError(f"the exponent {value:g} is too large (at most {MAX_EXPONENT})")

    def size(self, node):
        """(degree, digits): the polynomial degree the node expands to and the digits of the
        largest constant it can produce, both upper bounds."""
        if hasattr(node, "_size"):
            return node._size
        if isinstance(node, ast.Name):
            size = (0, 1) if node.id in CONSTANTS else (1, 1)
        elif isinstance(node, ast.UnaryOp):
            size = self.size(node.operand)
        elif isinstance(node, ast.Call):
            degree, digits = self.size(node.args[0])
            # sin/cos of a sum expands into products: one factor per summand, at most.
            size = (max(1, degree), digits)
        else:
            (ld, lg), (rd, rg) = self.size(node.left), self.size(node.right)
            if isinstance(node.op, (ast.Add, ast.Sub)):
                size = (max(ld, rd), max(lg, rg) + 1)
            elif isinstance(node.op, (ast.Mult, ast.Div)):
                size = (ld + rd, lg + rg)
            else:
                n = abs(_literal_number(node.right))
                size = (math.ceil(ld * n), math.ceil(lg * max(n, 1)))
        node._size = size
        return size


def _literal_number(node):
    """The value of a literal number, a signed one, or a ratio of two (else None)."""
    if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
        return float(node.value)
    if isinstance(node, ast.UnaryOp):
        inner = _literal_number(node.operand)
        return None if inner is None else (-inner if isinstance(node.op, ast.USub) else inner)
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div):
        top, bottom = _literal_number(node.left), _literal_number(node.right)
        if top is not None and bottom:
            return top / bottom
    return None


def _refusal(node):
    kinds = {
        ast.Attribute: "attribute access (a.b)",
        ast.Subscript: "subscripts (a[i])",
        ast.Lambda: "lambdas",
        ast.ListComp: "comprehensions", ast.SetComp: "comprehensions",
        ast.DictComp: "comprehensions", ast.GeneratorExp: "comprehensions",
        ast.Compare: "comparisons", ast.BoolOp: "and/or",
        ast.IfExp: "conditional expressions", ast.NamedExpr: "assignments",
        ast.Tuple: "lists of values", ast.List: "lists of values",
        ast.Dict: "dictionaries", ast.Set: "sets", ast.Starred: "* unpacking",
        ast.JoinedStr: "strings", ast.Await: "await", ast.Yield: "yield",
    }
    for kind, text in kinds.items():
        if isinstance(node, kind):
            return f"{text} are not allowed in an answer"
    if isinstance(node, ast.BinOp):
        return "only + - * / and powers (^ or **) are allowed"
    if isinstance(node, ast.UnaryOp):
        return "only the signs + and - may stand before a term"
    return f"{type(node).__name__} is not allowed in an answer"


def _listing(typed):
    names = sorted(n for n in typed if n == typed[n] or n in SHORTHANDS)
    return ", ".join(names) if names else "numbers only"


def _walk(node, leaf, call, power):
    """Fold an admitted tree: ``leaf`` for numbers and names, ``call`` for functions,
    ``power`` for x**n (n a literal), the four operations as Python's operators."""
    if isinstance(node, (ast.Constant, ast.Name)):
        return leaf(node)
    if isinstance(node, ast.UnaryOp):
        inner = _walk(node.operand, leaf, call, power)
        return -inner if isinstance(node.op, ast.USub) else inner
    if isinstance(node, ast.Call):
        return call(node.func.id, _walk(node.args[0], leaf, call, power))
    left = _walk(node.left, leaf, call, power)
    if isinstance(node.op, ast.Pow):
        return power(left, _literal_number(node.right))
    return _ARITHMETIC[type(node.op)](left, _walk(node.right, leaf, call, power))


_ARITHMETIC = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
               ast.Div: operator.truediv}


def _to_sympy(tree):
    import sympy as sp

    from ..symbolic import kinematics as kin
    from ..symbolic.derivation import g

    def leaf(node):
        if isinstance(node, ast.Name):
            return sp.pi if node.id == "pi" else symbol(node.id, kin, g)
        return sp.Integer(node.value) if isinstance(node.value, int) else sp.Float(node.value)

    def power(base, n):
        exponent = sp.Integer(int(n)) if float(n).is_integer() else sp.nsimplify(n, rational=True)
        return base ** exponent

    return _walk(tree, leaf, lambda fn, arg: getattr(sp, fn)(arg), power)


def symbol(name, kin=None, g=None):
    """The library's sympy symbol for a canonical name.

    >>> symbol("thetadot2"), symbol("m2"), symbol("g")
    (thetadot2, m2, g)
    """
    if kin is None:
        from ..symbolic import kinematics as kin
        from ..symbolic.derivation import g
    for family, prefix in ((kin.theta_ddot, "thetaddot"), (kin.theta_dot, "thetadot"),
                           (kin.theta, "theta")):
        if name.startswith(prefix) and name[len(prefix):] in ("1", "2", "3"):
            return family[int(name[len(prefix):]) - 1]
    if name == "g":
        return g
    if name in ("g1", "g2", "g3"):
        return getattr(kin, name)
    return kin.parameter_symbols[name]


_FLOAT_FUNCTIONS = {"sin": math.sin, "cos": math.cos, "tan": math.tan, "sqrt": math.sqrt}


def _to_float(tree, point):
    def leaf(node):
        if isinstance(node, ast.Name):
            return CONSTANTS[node.id] if node.id in CONSTANTS else point[node.id]
        return float(node.value)

    return _walk(tree, leaf, lambda fn, arg: _FLOAT_FUNCTIONS[fn](arg), operator.pow)
