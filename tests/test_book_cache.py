"""The book's rebuilds (book/_ext/exercise_cache.py and the Makefile's cache rule): editing one
exercise changes the cache key of the one chapter that shows it and marks only that page
outdated, and a real incremental build then executes exactly that chapter's notebook.  No
timings here: ``bench/book.py`` (``make bench``) times the rebuilds."""

import ast
import doctest
import importlib.util
import re
import shutil
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

from chain3dof_cli.exercises import bank

ROOT = Path(__file__).resolve().parents[1]
EXTENSIONS = ROOT / "book" / "_ext"


def _module(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


exercise_cache = _module("exercise_cache", EXTENSIONS / "exercise_cache.py")
notebook_downloads = _module("notebook_downloads", EXTENSIONS / "notebook_downloads.py")
#: the bench's edit of a bank file, checked here to change the title the page shows
retitle = _module("bench_book", ROOT / "bench" / "book.py").retitle

COLUMN, LINK2 = "ch04-column.toml", "ch05-link2.toml"   # chapters 4 and 5


@pytest.fixture
def own_bank(tmp_path, monkeypatch):
    """A copy of the bank, read through $CHAIN3DOF_EXERCISES; the bank's cache is cleared on
    every change (a new build is a new process)."""
    folder = tmp_path / "bank"
    shutil.copytree(ROOT / "exercises", folder)
    monkeypatch.setenv("CHAIN3DOF_EXERCISES", str(folder))
    bank._load.cache_clear()
    yield folder
    bank._load.cache_clear()


def _edited(folder, name, edit):
    edit(folder / name)
    bank._load.cache_clear()


def _stamps(*chapters):
    return [exercise_cache.stamped((ROOT / "book" / f"{c}.md").read_text(encoding="utf-8"))[0]
            for c in chapters]


def test_the_extension_examples():
    assert doctest.testmod(exercise_cache).failed == 0
    assert doctest.testmod(notebook_downloads).failed == 0


def test_only_the_edited_chapters_notebook_is_written_again(own_bank, monkeypatch):
    monkeypatch.syspath_prepend(str(EXTENSIONS))   # as Sphinx loads the book's extensions
    before = notebook_downloads.notebook_keys()
    _edited(own_bank, LINK2, retitle)
    after = notebook_downloads.notebook_keys()
    assert [name for name in before if before[name] != after[name]] == ["second-link"]


def test_an_edited_exercise_changes_its_chapter_key_only(own_bank):
    column, link2 = _stamps("column", "second-link")
    _edited(own_bank, LINK2, retitle)
    column_after, link2_after = _stamps("column", "second-link")
    assert column_after == column
    assert link2_after != link2
    # the stamp is one comment line in the exercises' cell, nothing else moves
    added = set(link2_after.splitlines()) - set(link2.splitlines())
    assert len(added) == 1 and next(iter(added)).startswith(exercise_cache.STAMP)


def test_the_stamp_leaves_the_cell_the_same_python():
    text, calls = exercise_cache.stamped((ROOT / "book" / "column.md").read_text("utf-8"))
    assert calls == ((4, None),)
    cell = next(m[1] for m in exercise_cache._CELL.finditer(text) if "exercise_widgets(" in m[1])
    code = "\n".join(line for line in cell.splitlines() if not line.startswith(":"))
    plain = code.replace(code[code.index(exercise_cache.STAMP):], "")
    assert ast.dump(ast.parse(code)) == ast.dump(ast.parse(plain))


def _environment(docs):
    """A stand-in for Sphinx's environment after reading ``docs`` (name -> chapter file)."""
    env = SimpleNamespace()
    app = SimpleNamespace(env=env)
    for doc, chapter in docs.items():
        exercise_cache._read(app, doc, [(ROOT / "book" / f"{chapter}.md").read_text("utf-8")])
    return app, env


def test_only_the_page_whose_exercises_changed_is_read_again(own_bank):
    app, env = _environment({"book/column": "column", "book/second-link": "second-link",
                             "book/frames": "frames"})
    assert set(exercise_cache._noted(env)) == {"book/column", "book/second-link"}
    assert exercise_cache._outdated(app, env, set(), set(), set()) == []
    _edited(own_bank, LINK2, retitle)
    assert exercise_cache._outdated(app, env, set(), set(), set()) == ["book/second-link"]


def test_an_exercise_moved_to_another_chapter_refreshes_both(own_bank):
    app, env = _environment({"book/column": "column", "book/second-link": "second-link",
                             "book/gravity": "gravity"})
    _edited(own_bank, LINK2, lambda p: p.write_text(
        p.read_text("utf-8").replace(
            'id = "counterbalanced-link2-kinetic-energy"\n',
            'id = "counterbalanced-link2-kinetic-energy"\nchapter = 4\n', 1), "utf-8"))
    assert sorted(exercise_cache._outdated(app, env, set(), set(), set())) == [
        "book/column", "book/second-link"]


def test_a_broken_bank_marks_its_pages_outdated_for_the_read_to_report(own_bank):
    app, env = _environment({"book/column": "column"})
    _edited(own_bank, COLUMN, lambda p: p.write_text("[[exercise]]\nid = 'x'\n", "utf-8"))
    assert exercise_cache._outdated(app, env, set(), set(), set()) == ["book/column"]
    with pytest.raises(bank.BankError):
        exercise_cache._read(app, "book/column", [(ROOT / "book" / "column.md").read_text()])


MINI_CONFIG = f"""\
title: rebuild test
only_build_toc_files: true
execute:
  execute_notebooks: cache
  allow_errors: false
sphinx:
  local_extensions:
    exercise_cache: {EXTENSIONS}
"""
MINI_TOC = "format: jb-book\nroot: index\nchapters:\n  - file: four\n  - file: five\n"
HEADER = "---\njupytext:\n  text_representation:\n    format_name: myst\nkernelspec:\n" \
         "  display_name: Python 3\n  language: python\n  name: python3\n---\n"


def _chapter(title, chapter):
    return (f"{HEADER}\n# {title}\n\nSome prose.\n\n"
            f"```{{code-cell}} python\n:tags: [remove-input]\n"
            f"from chain3dof_cli.exercises.web import exercise_widgets\n"
            f"exercise_widgets(chapter={chapter})\n```\n")


def _build(book):
    done = subprocess.run([str(Path(sys.executable).with_name("jupyter-book")), "build",
                           str(book), "-W", "-n", "--keep-going"],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return done.stdout


def _executed(log):
    """The chapters whose notebooks a build's log says it executed."""
    return [Path(path).stem for path in re.findall(r"^(\S+): Executing notebook", log, re.M)]


def test_a_real_rebuild_after_an_exercise_edit_executes_one_chapter(own_bank, tmp_path):
    """A two-chapter book (chapters 4 and 5's exercises) built with jupyter-book twice: after
    one exercise of chapter 5 is retitled, only chapter 5 runs, and its page shows the new
    title; after a prose edit to chapter 4, nothing runs."""
    book = tmp_path / "book"
    book.mkdir()
    (book / "_config.yml").write_text(MINI_CONFIG)
    (book / "_toc.yml").write_text(MINI_TOC)
    (book / "index.md").write_text("# Rebuilds\n")
    (book / "four.md").write_text(_chapter("Four", 4))
    (book / "five.md").write_text(_chapter("Five", 5))
    assert sorted(_executed(_build(book))) == ["five", "four"]
    retitle(own_bank / LINK2)
    log = _build(book)
    assert _executed(log) == ["five"]
    assert "A title edited for the rebuild" in (book / "_build/html/five.html").read_text("utf-8")
    assert exercise_cache.STAMP not in (book / "_build/html/five.html").read_text("utf-8")
    (book / "four.md").write_text(_chapter("Four", 4).replace("Some prose.", "Other prose."))
    log = _build(book)
    assert _executed(log) == []
    assert "Other prose." in (book / "_build/html/four.html").read_text("utf-8")
