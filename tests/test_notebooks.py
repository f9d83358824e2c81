"""The chapters as notebooks (`chain3dof notebooks`): what the conversion keeps, folds, drops
and adds.  Executing every notebook outside the repository is in test_installed.py."""

import json
import re
from pathlib import Path

import pytest

from chain3dof_cli.exercises.bank import exercises
from chain3dof_cli.notebooks import CHAPTERS, FOLDED, chapter_text, notebook, write_notebooks
from contract import error_line
from expression_answers import RIGHT_K2

ROOT = Path(__file__).resolve().parents[1]


def test_chapters_are_the_books_in_its_order():
    toc = re.findall(r"^\s*- file: book/([\w-]+)\s*$", (ROOT / "_toc.yml").read_text(), re.M)
    with_code = [name for name in toc
                 if "```{code-cell}" in (ROOT / "book" / f"{name}.md").read_text()]
    assert tuple(with_code) == CHAPTERS


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    folder = tmp_path_factory.mktemp("notebooks")
    return {p.name: json.loads(p.read_text()) for p in write_notebooks(folder)}


def source(cell):
    return "".join(cell["source"])


def code_cells(name):
    return re.findall(r"^```\{code-cell\}[^\n]*\n(.*?)^```", chapter_text(name), re.S | re.M)


def without_options(body):
    """A code cell's code: its ``:key: value`` lines or its ``---`` YAML block left out."""
    lines = body.rstrip("\n").split("\n")
    if lines[0] == "---":
        lines = lines[lines.index("---", 1) + 1:]
    while lines[0].startswith(":"):
        lines.pop(0)
    return "\n".join(lines).strip("\n")


@pytest.mark.parametrize("number, name", list(enumerate(CHAPTERS, 1)))
def test_every_code_cell_is_kept_in_order_and_nothing_book_only_is_left(written, number, name):
    nb = written[f"{number:02d}-{name}.ipynb"]
    code = [source(c) for c in nb["cells"] if c["cell_type"] == "code"
            and not source(c).startswith(("check(", "from chain3dof_cli.exercises import"))]
    kept = [without_options(body) for body in code_cells(name)
            if "exercise_widgets(" not in body]
    assert code == kept
    prose = "\n".join(source(c) for c in nb["cells"] if c["cell_type"] == "markdown")
    for book_only in ("{glue", "{ref}", "{eq}", "{numref}", "{doc}", ")=\n", "```{"):
        assert book_only not in prose, (name, book_only)
    assert len({c["id"] for c in nb["cells"]}) == len(nb["cells"])


@pytest.mark.parametrize("name", CHAPTERS)
def test_cells_the_site_hides_arrive_folded(name):
    nb = notebook(chapter_text(name), name)
    for cell in nb["cells"]:
        if cell["cell_type"] == "code":
            folded = cell["metadata"].get("jupyter", {}).get("source_hidden", False)
            assert folded == bool(FOLDED & set(cell["metadata"].get("tags", ())))
    # the set-up cell comes first and is folded, not removed
    first = next(c for c in nb["cells"] if c["cell_type"] == "code")
    assert first["metadata"]["tags"] == ["hide-input"]


def test_each_exercise_is_a_live_check_cell(written):
    checks = {}
    for nb in written.values():
        for cell in nb["cells"]:
            found = re.fullmatch(r'check\("([\w-]+)", ""\)', source(cell))
            if found:
                checks[found[1]] = cell
    with_boxes = [name for name in CHAPTERS
                  if any("exercise_widgets(" in body for body in code_cells(name))]
    expected = {e.id for name in with_boxes for e in exercises()
                if f"exercise_widgets(chapter={e.chapter})" in chapter_text(name)}
    assert expected and set(checks) == expected
    html = [source(c) for nb in written.values() for c in nb["cells"]]
    assert not any("c3-exercise" in text for text in html)


def test_links_between_chapters_point_to_the_notebooks(written):
    prose = "".join(source(c) for c in written["03-euler-lagrange.ipynb"]["cells"]
                    if c["cell_type"] == "markdown")
    assert "](02-basic-mechanics.ipynb)" in prose and "](07-gravity.ipynb)" in prose


def test_a_saved_notebook_is_graded(cli, tmp_path):
    """A reader's answer typed into a check cell is what `chain3dof grade` reads."""
    (path,) = [p for p in write_notebooks(tmp_path) if p.name.startswith("05-")]
    nb = json.loads(path.read_text())
    for cell in nb["cells"]:
        if source(cell) == 'check("counterbalanced-link2-kinetic-energy", "")':
            cell["source"] = [f'check("counterbalanced-link2-kinetic-energy", "{RIGHT_K2}")']
    path.write_text(json.dumps(nb))
    result = cli("grade", path, "--exercise", "counterbalanced-link2-kinetic-energy")
    assert result.returncode == 0 and "1/1" in result.stdout, result.stdout + result.stderr


def test_the_command_refuses_a_file_for_a_folder(cli, tmp_path):
    (tmp_path / "taken").write_text("")
    result = cli("notebooks", tmp_path / "taken")
    error_line(result)


def test_the_command_refuses_a_folder_inside_a_book(cli, tmp_path):
    """There the chapters' glue and animations would act as in the book's build."""
    (tmp_path / "_config.yml").write_text("title: a book\n")
    result = cli("notebooks", tmp_path / "chapters")
    assert result.returncode == 2 and "inside the Jupyter Book" in result.stderr
    assert not (tmp_path / "chapters").exists()
