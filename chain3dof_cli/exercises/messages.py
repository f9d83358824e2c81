"""Every feedback text the checker gives, in one place: the Python checker formats them with
:func:`say`, and the static page receives the same table in its widget data
(:mod:`.web`) and fills the same ``{placeholders}``, so the terminal, the notebook and the page
say the same words for the same answer.

>>> say("ratio", ratio="21/20")
'your answer is 21/20 times the right one: check the constant factor'
"""

MESSAGES = {
    "correct": "✓ correct",
    "wrong": "✗",
    "invalid": "⚠ could not read the answer:",
    "undecided": "⚠ could not decide: simplify your answer",
    "sign": "the sign is wrong",
    "ratio": "your answer is {ratio} times the right one: check the constant factor",
    "multiple": "your answer is a constant multiple of the right one: check the constant factor",
    "missing": "the answer depends on {names}; yours does not",
    "extra": "the answer does not depend on {names}; yours does",
    "not_equal": "your answer is not equal to the expected one",
    "decimals": "your answer is close but not exact: write fractions such as 1/3, not decimals "
                "such as 0.3333",
    "near": "your answer agrees at the sample points but is not identically equal to the "
            "expected one",
    "components": "component{s} {list} not equal to the expected one",
    "components_tolerance": "component{s} {list} not within the tolerance",
    "degrees": "degrees and radians mixed up?",
    "factor2": "off by a factor 2",
    "tolerance": "not within the tolerance of the expected value",
    "not_that_one": "not that one",
    "read": "read {value} {unit} from {typed}",
    "hint": "hint: {hint}",
    "choose": "choose one of the options",
    # why an answer cannot be read (the Python parser and the page's say the same, checked
    # in the same order: empty, too long, too nested, sin^2(x), ;, other characters, then
    # a decimal comma and, for one number, a list)
    "empty": "the answer is empty",
    "too_long": "the answer is too long ({length} characters; at most {limit})",
    "too_nested": "too many nested brackets (at most {limit})",
    "semicolon": "separate components with commas, as in [1, 2, 3], not with semicolons",
    "characters": "only numbers, names, + - * / ^ and brackets may appear in an answer",
    "decimal_comma": "write a decimal point, not a comma: {fixed}, not {typed}",
    "implicit": "write * between factors (2*l2, not 2 l2)",
    "function_power": "write {fn}({arg})^{n}, not {fn}^{n}({arg})",
    # shown after the "invalid" line's own "could not read the answer:", so not repeated here
    "syntax": "check the brackets, and write * between factors "
              "(2*l2, not 2 l2) and ** or ^ for powers",
    "unknown": "unknown name '{name}'; use {names}",
    "not_here": "{name} does not appear in this exercise's answer; use {names}",
    "unit": "the unit '{unit}' is not one for this answer; give it in {wanted} or as a plain "
            "number",
    "unit_none": "the unit '{unit}' is not one for this answer; drop it",
    "one_number": "give one number, not a list",
    "count": "give {count} components, like [a, b, c]",
    "count_not": "give {count} components, not {given}",
    # why the exact check could not decide (shown after "could not decide")
    "too_big": "its numbers grow beyond {bits} bits",
    "unknown_name": "it uses {name}, which the exact check does not take",
    "irrational_root": "it takes a root that is not a rational number",
    "odd_sine": "a sine or cosine of something other than a whole multiple of angles "
                "(and of pi/2)",
    "undefined": "it divides by zero where the expected answer has a value",
    "no_points": "the expected answer has no value at the points drawn",
    # what may be revealed after an attempt (web.revealed and the page's own numbers)
    "reveal_value": "the value computed by chain3dof_cli: <strong>{value}</strong>",
    "reveal_option": "the right option: {option}",
    # per-student numbers on the static page (exercises.js)
    "seed_yours": "Your own numbers (seed \u201c{seed}\u201d).",
    "seed_book": "This page cannot compute this exercise's numbers, so it keeps the book's "
                 "(chain3dof exercises show {id} --seed {seed} prints yours; the answers "
                 "file says which numbers you answered).",
}


def say(key, **values):
    """The message ``key`` with its placeholders filled.

    >>> say("ratio", ratio="1/2")     # -m2*g*l2*s2/4 for link 2's gravity torque
    'your answer is 1/2 times the right one: check the constant factor'
    """
    return MESSAGES[key].format(**values)


def components(key, numbers):
    """The component message for 1-based component ``numbers``: "component 2", "components
    1, 3".

    A torque vector with joint 2's torque off (say, gravity's sign), then joints 1 and 3:

    >>> components("components_tolerance", [2]), components("components_tolerance", [1, 3])
    ('component 2 not within the tolerance', 'components 1, 3 not within the tolerance')
    """
    return say(key, s="s" if len(numbers) > 1 else "", list=", ".join(map(str, numbers)))
