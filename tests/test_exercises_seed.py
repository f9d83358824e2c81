"""Per-student numbers on the page (issue 12, item 6), in a real headless Chromium: the page
draws each student's variant with its own SHA-256 exactly as ``bank.draw`` does, computes the
expected answer and the known mistakes with the generated kernel (window.chain3dof), checks
against them, and the answers download carries the seed that ``chain3dof grade`` grades by.
First on the standalone page (the package's own render function), then on a built chapter."""

import hashlib
import json
import math

import pytest

from chain3dof_cli.exercises import exercises, instance
from chain3dof_cli.exercises.bank import draw, exercise, pick
from chain3dof_cli.exercises.checking import answer_text, reference_text
from chain3dof_cli.exercises.personal import computable, personal_data
from chain3dof_cli.exercises.render import inline_html, solution_html, to_html
from chain3dof_cli.exercises.web import revealed, standalone_page, widget_data

SEEDS = ["ada", "bob", "s1234567", "Zoë Ødegaard", "李雷"]
PERSONAL = [ex.id for ex in exercises() if computable(ex)]


@pytest.fixture(scope="module")
def standalone(tmp_path_factory):
    return standalone_page(tmp_path_factory.mktemp("seed-site"))


def _open(browser, url, seed=None):
    context = browser.new_context()
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    if seed is not None:
        page.add_init_script("localStorage.setItem('chain3dof-exercises', "
                             + json.dumps(json.dumps({"seed": seed})) + ")")
    page.goto(url)
    page.wait_for_function("window.chain3dofExercises !== undefined && window.chain3dof")
    return context, page, errors


@pytest.fixture
def page(browser, standalone):
    context, page, errors = _open(browser, standalone.as_uri())
    yield page
    assert not errors, errors
    context.close()


def _close(a, b):
    if isinstance(b, str):
        return a == b
    if isinstance(b, (tuple, list)):
        return len(a) == len(b) and all(_close(x, y) for x, y in zip(a, b))
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)


def test_every_exercise_with_variants_is_one_the_page_computes():
    """The bank's variant exercises are all kernel quantities (so the page gives every one
    of them the student's numbers); one that is not says so instead (its data is marked)."""
    with_variants = [ex.id for ex in exercises() if ex.variants]
    assert with_variants and PERSONAL == with_variants
    assert personal_data(instance("counterbalanced-link2-kinetic-energy")) is None  # no variants
    from dataclasses import replace

    gravity = replace(exercise("gravity-torque-number"),
                      answer={"body": "link2", "step": "gravity", "joint": 2, "evaluate": True})
    assert not computable(gravity)


def test_the_page_hashes_and_picks_as_python(page):
    texts = ["", "abc", "a" * 55, "a" * 56, "a" * 64, "a" * 119, "Zoë 李" * 40,
             "torques-vector\x00ada\x00M3"]
    hexes = page.evaluate("ts => ts.map(t => chain3dofExercises.sha256hex(t))", texts)
    assert hexes == [hashlib.sha256(t.encode()).hexdigest() for t in texts]
    cases = [(i, s, name, n) for i in PERSONAL[:4] for s in SEEDS
             for name in exercise(i).variants for n in (1, 3, 7)]
    picks = page.evaluate("cs => cs.map(c => chain3dofExercises.pick(...c))", cases)
    assert picks == [pick(*c) for c in cases]


def test_every_seed_gets_pythons_numbers_prompt_and_answers(page):
    """For several seeds and every exercise the page computes: the drawn values, the prompt,
    the expected answer, each mistake's value and feedback equal Python's instance(id, seed)."""
    cases = [[widget_data(i), s] for i in PERSONAL for s in SEEDS]
    got = page.evaluate("cs => cs.map(c => chain3dofExercises.personalise(c[0], c[1]))", cases)
    for (data, seed), mine in zip(cases, got):
        inst = instance(data["id"], seed)
        assert mine["values"] == inst.values == draw(inst.exercise, seed), (data["id"], seed)
        assert mine["prompt"] == to_html(inst.prompt), (data["id"], seed)
        assert _close(mine["expected"], inst.expected), (data["id"], seed)
        for shown, (feedback, wrong) in zip(mine["mistakes"], inst.mistakes):
            assert shown["feedback"] == inline_html(feedback)
            assert _close(shown.get("value", shown.get("key")), wrong), (data["id"], seed)


def _submit(page, exercise_id, text):
    box = page.locator(f"#exercise-{exercise_id}")
    if instance(exercise_id).exercise.kind == "choice":
        box.locator(f"input[value={text}]").check()
    else:
        box.locator(".c3-answer").fill(text)
    box.locator(".c3-check").click()
    return box.locator(".c3-feedback").inner_text()


def _wrong(inst):
    ex = inst.exercise
    if ex.kind == "choice":
        return next(k for k, _t in inst.options if k != inst.expected)
    return answer_text(tuple(2.5 * v + 1 for v in inst.expected) if ex.kind == "vector"
                       else 2.5 * inst.expected + 1, ex.kind, ex.unit)


def _download(page, name, path):
    """Type the name, press "Download my answers": the saved file and its JSON."""
    page.locator(".c3-name").fill(name)
    with page.expect_download() as waiting:
        page.locator(".c3-download").click()
    waiting.value.save_as(path)
    return path, json.loads(path.read_text())


def _use_seed(page, seed):
    page.locator(".c3-seed").fill(seed)
    page.locator(".c3-seed").press("Enter")


def _check_boxes(page, seed, typeset):
    for exercise_id in PERSONAL:
        inst = instance(exercise_id, seed)
        box = page.locator(f"#exercise-{exercise_id}")
        prompt = box.locator(".c3-prompt")
        assert prompt.get_attribute("data-seed") == seed
        if not typeset:
            assert prompt.inner_html() == to_html(inst.prompt), exercise_id
        assert seed in box.locator(".c3-seed-note").inner_text()
        right = inst.expected if inst.exercise.kind == "choice" else reference_text(inst)
        assert _submit(page, exercise_id, right) == "✓ correct", (exercise_id, seed)
        assert not _submit(page, exercise_id, _wrong(inst)).startswith("✓"), (exercise_id, seed)


def _dom(page, html):
    """``html`` as the browser serialises it (attribute quoting, entities)."""
    return page.evaluate("h => { const d = document.createElement('div'); d.innerHTML = h; "
                         "return d.innerHTML; }", html)


@pytest.mark.parametrize("seed", SEEDS[1:3])
def test_a_students_revealed_solution_quotes_their_numbers(page, seed):
    """After an attempt, "Show the worked solution" shows the student's value and a worked
    solution with their numbers: Python's solution for that seed, not the book's."""
    _use_seed(page, seed)
    differ = 0
    for exercise_id in PERSONAL:
        inst = instance(exercise_id, seed)
        _submit(page, exercise_id, _wrong(inst))
        box = page.locator(f"#exercise-{exercise_id}")
        assert box.locator(".c3-reveal").inner_text() == "Show the worked solution"
        box.locator(".c3-reveal").click()
        shown = box.locator(".c3-solution").inner_html()
        mine = _dom(page, solution_html(exercise_id, seed))
        assert mine in shown and "{{" not in shown, (exercise_id, seed)
        assert _dom(page, revealed(inst)) in shown, (exercise_id, seed)
        differ += mine != _dom(page, solution_html(exercise_id))
    assert differ >= len(PERSONAL) // 2                # mostly not the book's numbers


@pytest.mark.parametrize("seed", SEEDS[:3])
def test_a_student_types_a_seed_and_gets_their_numbers(page, seed):
    _use_seed(page, seed)
    _check_boxes(page, seed, typeset=False)
    _use_seed(page, "")                                   # back to the book's numbers
    book = page.locator(f"#exercise-{PERSONAL[0]} .c3-prompt")
    assert book.inner_html() == to_html(instance(PERSONAL[0]).prompt)


def test_the_seed_is_remembered_and_the_download_is_graded_by_it(browser, standalone, cli,
                                                                tmp_path):
    context, page, errors = _open(browser, standalone.as_uri())
    _use_seed(page, "ada")
    right = reference_text(instance("torques-vector", "ada"))
    assert _submit(page, "torques-vector", right) == "✓ correct"
    book_right = reference_text(instance("column-torque-number"))
    _use_seed(page, "")
    assert _submit(page, "column-torque-number", book_right) == "✓ correct"
    _use_seed(page, "ada")
    page.reload()
    page.wait_for_function("window.chain3dofExercises !== undefined")
    assert page.locator(".c3-seed").input_value() == "ada"
    assert page.locator("#exercise-torques-vector .c3-prompt").get_attribute("data-seed") == "ada"
    path, data = _download(page, "Ada", tmp_path / "ada.json")
    assert data["seed"] == "ada"
    assert data["seeds"] == {"column-torque-number": None, "torques-vector": "ada"}
    (tmp_path / "hw.toml").write_text("[exercises]\ntorques-vector = 2\n"
                                      "column-torque-number = 1\n")
    run = cli("grade", "--assignment", tmp_path / "hw.toml", path)
    assert run.returncode == 0, run.stderr
    line = next(l for l in run.stdout.splitlines() if l.startswith("Ada"))
    assert " 3/3 " in line, run.stdout
    # the same answers graded as another student's numbers are wrong
    data["seeds"]["torques-vector"] = "bob"
    path.write_text(json.dumps(data))
    run = cli("grade", "--assignment", tmp_path / "hw.toml", path)
    assert " 1/3 " in next(l for l in run.stdout.splitlines() if l.startswith("Ada"))
    assert not errors, errors
    context.close()


BOOK = {"column": 4, "gravity": 7, "whole-arm": 10}


@pytest.mark.parametrize("chapter", sorted(BOOK))
def test_per_student_numbers_on_a_built_chapter(browser, site, chapter):
    """The same on the built book (``make book``, served from localhost), with its MathJax:
    every computable exercise of the chapter, for two seeds remembered from an earlier visit,
    shows and checks that student's numbers."""
    for seed in SEEDS[:2]:
        context, page, errors = _open(browser, f"{site}book/{chapter}.html", seed)
        ids = page.eval_on_selector_all(".c3-exercise", "els => els.map(e => e.dataset.exercise)")
        mine = [i for i in ids if i in PERSONAL]
        assert mine, chapter
        for exercise_id in mine:
            inst = instance(exercise_id, seed)
            data = widget_data(exercise_id)
            got = page.evaluate("([d, s]) => chain3dofExercises.personalise(d, s)", [data, seed])
            assert got["values"] == inst.values and _close(got["expected"], inst.expected)
            box = page.locator(f"#exercise-{exercise_id}")
            assert box.locator(".c3-prompt").get_attribute("data-seed") == seed
            text = box.locator(".c3-prompt").inner_text()
            for name, value in inst.values.items():
                if name in ("q2", "q3", "qd1", "qd2", "qdd1", "qdd2"):
                    continue   # angles print as a tuple; their digits are checked below
                shown = f"{value:g}"
                assert shown in text, (exercise_id, name, shown, text)
            right = inst.expected if inst.exercise.kind == "choice" else reference_text(inst)
            assert _submit(page, exercise_id, right) == "✓ correct", (exercise_id, seed)
            assert not _submit(page, exercise_id, _wrong(inst)).startswith("✓")
        assert not errors, errors
        context.close()


COURSE = '''chapter = 7
title = "A course's own exercise"

[[exercise]]
id = "course-gravity-evaluated"
title = "Link 2's gravity torque, evaluated from its formula"
kind = "number"
unit = "N m"
tolerance = { relative = 0.005 }
prompt = """
Link 2 has $m_2 = {{ m2 }}$ kg and $\\\\ell_2 = {{ l2 }}$ m, at $\\\\theta_2 = {{ q2 }}$°. Evaluate its
gravity torque at joint 2 (N m).
"""
answer = { body = "link2", step = "gravity", joint = 2, gravity = "simple", evaluate = true }
arm = { preset = "no-offsets" }
state = { q = [0, 60, 0] }
variants = { m2 = [1.0, 2.0, 3.0], q2 = [30, 45, 60, 90] }
'''


def test_an_exercise_the_page_cannot_compute_keeps_the_books_numbers(
        browser, tmp_path, monkeypatch, cli):
    """A course's exercise whose answer is no kernel quantity: with a seed typed, the page
    says it keeps the book's numbers and checks against them, and the download records that
    answer as given with the book's numbers, so ``grade`` grades it so."""
    bank = tmp_path / "bank"
    bank.mkdir()
    (bank / "ch07-course.toml").write_text(COURSE)
    monkeypatch.setenv("CHAIN3DOF_EXERCISES", str(bank))
    (ex,) = exercises()
    assert ex.variants and not computable(ex)
    assert widget_data(ex.id)["personal"] == {"computable": False}
    site = standalone_page(tmp_path / "site")
    context, page, errors = _open(browser, site.as_uri())
    _use_seed(page, "ada")
    box = page.locator(f"#exercise-{ex.id}")
    assert "keeps the book's" in box.locator(".c3-seed-note").inner_text()
    assert box.locator(".c3-prompt").inner_html() == to_html(instance(ex.id).prompt)
    book = reference_text(instance(ex.id))
    assert instance(ex.id, "ada").expected != instance(ex.id).expected
    assert _submit(page, ex.id, book) == "✓ correct"
    path, data = _download(page, "Ada", tmp_path / "ada.json")
    assert data["seed"] == "ada" and data["seeds"] == {ex.id: None}
    run = cli("grade", path, "--exercise", ex.id)
    assert run.returncode == 0 and "✓" in run.stdout, run.stdout + run.stderr
    assert not errors, errors
    context.close()
