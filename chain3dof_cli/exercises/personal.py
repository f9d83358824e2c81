"""Per-student numbers on the static page: which exercises the page can compute itself with
the generated JavaScript kernel (``window.chain3dof``), and what it needs to draw a student's
variant exactly as :func:`~chain3dof_cli.exercises.bank.draw` does.

The page draws with the same scheme as Python (:func:`~chain3dof_cli.exercises.bank.pick`:
one SHA-256 per variant, 64 bits modulo the count), fills the prompt's placeholders (and the worked
solution's, :mod:`.solutions`) with the same strings Python would (each value's text is written
here), and computes the expected
answer and each known mistake with the kernel: a term, a body's share or the total torque
(``torques``), the term or body that dominates (``dominant``), or one body's kinetic energy
(the whole arm's with every other body's mass set to zero: energy adds up body by body).  An
exercise with variants whose answer is anything else keeps the book's numbers on the page,
and says so; its answer is graded with the book's numbers (the download records that).
"""

from .bank import _format, _laid_over, placeholders, variant_choices
from .render import inline_html, to_html

#: The mass that makes each body count (the others set to zero leave one body's energy).
BODY_MASS = {"column": "m1", "link2": "m2", "link3": "m3", "load2": "M2", "load3": "M3"}
_TORQUES = {"torques", "joint", "scale"}
_DOMINANT = {"dominant", "joint"}
_ENERGY = {"device", "loads", "body", "step", "evaluate", "scale"}
_MISTAKE = {"feedback", "factor", "negate", "arm", "state", "answer", "option"}


def kernel_answer(spec):
    """Whether the page's kernel computes an answer table (a torque query, a dominant term or
    body, or one body's kinetic energy evaluated at the arm and state).

    >>> kernel_answer({"torques": "gravity", "joint": 2})     # chapter 7's number
    True
    >>> kernel_answer({"body": "link2", "step": "kinetic_energy", "evaluate": True})
    True
    >>> kernel_answer({"body": "link2", "step": "gravity", "joint": 2, "evaluate": True})
    False
    """
    keys = set(spec)
    if "torques" in spec:
        return keys <= _TORQUES
    if "dominant" in spec:
        return keys <= _DOMINANT
    return (keys <= _ENERGY and bool(spec.get("evaluate")) and
            spec.get("step") == "kinetic_energy" and spec.get("body") in BODY_MASS)


def computable(ex):
    """Whether the page gives this exercise each student's own numbers: it has variants, and
    its answer and every known mistake are kernel quantities (a body's energy on the device
    without offsets only where the arm's offsets are zero whatever is drawn).

    >>> from chain3dof_cli.exercises.bank import exercise
    >>> computable(exercise("torques-vector"))
    True
    >>> computable(exercise("counterbalanced-link2-kinetic-energy"))
    False
    """
    if not ex.variants or ex.kind == "expression" or not kernel_answer(ex.answer):
        return False
    for m in ex.mistakes:
        if not set(m) <= _MISTAKE or "preset" in m.get("arm", {}) or \
                not kernel_answer({**ex.answer, **m.get("answer", {})}):
            return False
    if "step" in ex.answer and ex.answer.get("device", "no-offsets") == "no-offsets":
        from .sources import exercise_arm

        arm = exercise_arm(ex.arm)
        if arm.delta2 or arm.delta3 or {"delta2", "delta3"} & set(ex.variants):
            return False
    return True


def personal_data(inst):
    """What the page needs to give a student their own numbers, or None for an exercise
    without variants.  ``computable`` False: the page keeps the book's numbers.

    Chapter 4's column torque: the no-offsets arm, three variants, the prompt as a template:

    >>> from chain3dof_cli.exercises.bank import instance
    >>> data = personal_data(instance("column-torque-number"))
    >>> data["computable"], data["arm"]["m1"], [v["name"] for v in data["variants"]]
    (True, 10.0, ['m1', 'R', 'qdd1'])
    >>> data["variants"][1]["values"], data["variants"][1]["shown"]
    ([0.05, 0.08, 0.1, 0.12, 0.15], ['0.05', '0.08', '0.1', '0.12', '0.15'])
    >>> "{{ qdd1 }}" in data["prompt"], "{{ qdd1 }}" in data["worked"]
    (True, True)
    """
    from .solutions import solution_template
    from .sources import exercise_arm

    ex = inst.exercise
    if not ex.variants:
        return None
    if not computable(ex):
        return {"computable": False}
    arm, state = _laid_over(ex, {})
    variants = []
    for name in ex.variants:
        choices = variant_choices(ex, name)
        variants.append({"name": name, "values": choices, "shown": [_format(v) for v in choices]})
    return {"computable": True, "answer": ex.answer, "arm": exercise_arm(arm).values(),
            "state": {k: [float(v) for v in state[k]] for k in state}, "variants": variants,
            "shown": placeholders(ex, arm, state, {}), "prompt": to_html(ex.prompt),
            "worked": to_html(solution_template(ex.id)) if ex.solution else "",
            "unit": ex.unit, "mistakes": [
                {**{k: v for k, v in m.items() if k != "feedback"},
                 "feedback": inline_html(str(m["feedback"]))} for m in ex.mistakes]}
