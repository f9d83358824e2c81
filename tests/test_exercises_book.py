"""The answer boxes on the built book (``make book``), served from localhost as in
test_book.py: each chapter 2-10 ends with its exercises, and they check in the browser."""

import pytest

from chain3dof_cli.exercises import exercises

from expression_answers import RIGHT_K2

CHAPTERS = {2: "basic-mechanics", 3: "euler-lagrange", 4: "column", 5: "second-link",
            6: "third-link", 7: "gravity", 8: "loads", 9: "offsets", 10: "whole-arm",
            11: "verification", 12: "control"}


@pytest.mark.parametrize("chapter", sorted(CHAPTERS))
def test_each_chapter_ends_with_its_exercises(site, browser, chapter):
    page = browser.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(f"{site}book/{CHAPTERS[chapter]}.html")
    page.wait_for_function("window.chain3dofExercises !== undefined")
    ids = page.eval_on_selector_all(".c3-exercise", "els => els.map(e => e.dataset.exercise)")
    assert ids == [e.id for e in exercises(chapter)]
    assert page.locator(f"#{CHAPTERS[chapter]}-exercises").count() == 1  # the section label
    assert not errors, errors
    page.close()


def test_a_right_and_a_wrong_answer_on_the_built_page(site, browser):
    page = browser.new_page()
    page.goto(f"{site}book/second-link.html")
    page.wait_for_function("window.chain3dofExercises !== undefined")
    box = page.locator("#exercise-counterbalanced-link2-kinetic-energy")
    box.locator(".c3-answer").fill(RIGHT_K2)
    box.locator(".c3-check").click()
    assert box.locator(".c3-feedback").inner_text() == "✓ correct"
    box.locator(".c3-answer").fill(RIGHT_K2.replace("thetadot1^2*s2^2 + ", ""))
    box.locator(".c3-check").click()
    assert "column's rotation" in box.locator(".c3-feedback").inner_text()
    page.close()


def _preview(site, browser):
    page = browser.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(f"{site}book/second-link.html")
    # the book's pages typeset live through the build's loader (book/_ext/live_math.js)
    page.wait_for_function("window.chain3dofExercises !== undefined "
                           "&& typeof window.chain3dofTypeset === 'function'")
    box = page.locator("#exercise-counterbalanced-link2-kinetic-energy")
    box.locator(".c3-answer").press_sequentially("m2*l2^2*thetadot2^2/6")
    preview = box.locator(".c3-preview")
    preview.locator("mjx-container").wait_for()
    return page, preview, errors


def test_the_preview_is_typeset_on_a_book_page(site, browser):
    """On a book page the "read as" preview is typeset mathematics (MathJax's, loaded by the
    book's window.chain3dofTypeset on first use: tests/test_book.py checks the loading), not
    text."""
    page, preview, errors = _preview(site, browser)
    assert preview.inner_text().startswith("read as:")
    assert r"\dot{\theta}_{2}" in preview.get_attribute("data-tex")
    assert not errors, errors
    page.close()


#: The unicode text of a displayed equation (its image's alt text) as sympy reads it.
_READ = [("θ̇", "thetadot"), ("θ̈", "thetaddot"), ("θ", "theta"), ("ℓ", "l"), ("δ", "delta"),
         ("−", "-"), (";", " "), ("²", "**2"), ("³", "**3"), ("′", "_p")]
_SUBSCRIPTS = str.maketrans("₀₁₂₃₄₅₆₇₈₉", "0123456789")


def _displayed(chapter):
    """Each right-hand side displayed in a chapter's text above its exercises, as sympy
    expressions (s2, c23 ... as sines and cosines); what sympy cannot read is left out."""
    import html
    import re
    from pathlib import Path

    import sympy as sp
    from sympy.parsing.sympy_parser import (convert_xor, implicit_multiplication_application,
                                            parse_expr, standard_transformations)

    text = (Path(__file__).parents[1] / "_build" / "html" / "book"
            / f"{CHAPTERS[chapter]}.html").read_text("utf-8")
    text = text[:text.find(f'id="{CHAPTERS[chapter]}-exercises"')]
    rules = standard_transformations + (implicit_multiplication_application, convert_xor)
    for alt in re.findall(r'<img class="c3-math[^"]*" src="[^"]*" alt="([^"]*)"', text):
        sides = re.split(r"\s=\s", html.unescape(alt))[1:]
        for side in sides + [s.rsplit(";", 1)[0] for s in sides if ";" in s]:
            for old, new in _READ:
                side = side.replace(old, new)
            side = side.translate(_SUBSCRIPTS)
            names = {n: sp.Symbol(n) for n in re.findall(r"[A-Za-z_]\w*", side)}
            for name in [n for n in names if re.fullmatch(r"[sc]\d+", n)]:
                angle = sum(sp.Symbol(f"theta{d}") for d in name[1:])
                names[name] = (sp.sin if name[0] == "s" else sp.cos)(angle)
            try:
                yield parse_expr(side, local_dict=names, transformations=rules)
            except Exception:  # noqa: BLE001 - prose notation (integrals, dots, sums)
                continue


def _shown_in(chapter, expected):
    """Whether the chapter displays ``expected`` (equal at three random points)."""
    import random

    import sympy as sp

    names = {str(s) for s in expected.free_symbols}
    expected = expected.subs({s: sp.Symbol(str(s)) for s in expected.free_symbols})
    for shown in _displayed(chapter):
        if not isinstance(shown, sp.Expr) or {str(s) for s in shown.free_symbols} != names:
            continue
        rng = random.Random(1)
        points = [{sp.Symbol(n): rng.uniform(0.3, 1.7) for n in names} for _ in range(3)]
        if all(abs(complex(shown.subs(p)) - complex(expected.subs(p))) < 1e-9 for p in points):
            return True
    return False


def test_no_exercise_asks_for_a_formula_its_chapter_displays(site):
    """Issue 13: an exercise whose answer is displayed just above it can be copied.  The
    check is sharp: it finds link 2's K_2 (the old exercise 5.1) on chapter 5's page."""
    from chain3dof_cli.exercises import instance
    from chain3dof_cli.symbolic.derivation import derive

    assert _shown_in(5, derive(offsets=False).bodies["link2"].kinetic_energy)
    copied = [e.id for e in exercises() if e.kind == "expression"
              and _shown_in(e.chapter, instance(e.id).expected)]
    assert not copied, copied


def test_a_worked_solutions_display_step_stands_on_its_own_line(site, browser):
    """A worked solution's $$...$$ step is display mathematics: a line of its own, from the
    solution's left edge to its right (it used to sit inside the sentence)."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    try:
        page.goto(f"{site}book/second-link.html")
        page.wait_for_function("window.chain3dofExercises !== undefined "
                               "&& typeof window.chain3dofTypeset === 'function'")
        box = page.locator("#exercise-counterbalanced-link2-kinetic-energy")
        box.locator(".c3-answer").fill("m2")
        box.locator(".c3-check").click()
        box.locator(".c3-reveal").click()
        box.locator('.c3-solution mjx-container[display="true"]').first.wait_for()
        step, solution = box.evaluate("""b => [
            b.querySelector('.c3-solution mjx-container[display="true"]').parentElement,
            b.querySelector('.c3-solution')].map(e => {
                const r = e.getBoundingClientRect(); return [r.left, r.right]; })""")
        assert abs(step[0] - solution[0]) <= 2 and abs(step[1] - solution[1]) <= 2, \
            (step, solution)
    finally:
        page.close()
