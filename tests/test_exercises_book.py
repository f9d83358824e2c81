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
