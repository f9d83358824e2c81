"""The book as a reader reads it (issue 13, second pass): numbers in the prose come from the
model, the whole-arm figures are readable on a phone, and no output cell shows Python's
plumbing (a bare ``True``, a numpy or sympy repr, a dict) where a sentence or typeset
mathematics is meant.

The page checks read the site ``make book`` built (the ``site`` fixture of conftest.py), in
headless Chromium where the size on the screen matters.
"""

import re
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SITE = ROOT / "_build" / "html"

#: Every chapter's built page, from the table of contents (the site may not be built yet when
#: the tests are collected: the ``site`` fixture builds it).
_CHAPTERS = [SITE / f"{name}.html" for name in
             re.findall(r"^\s*- file:\s*(book/\S+)", (ROOT / "_toc.yml").read_text(), re.M)]


# --- Chapter 10's "each way in 0.7 s" -------------------------------------------------------

def _moving_spans(motion, rate=2000.0):
    """The (start, end) times (s) of each stretch in which some joint moves."""
    samples = motion.sample(rate)
    t, moving = samples.t, np.abs(samples.qd).max(axis=1) > 1e-9
    edges = np.flatnonzero(np.diff(moving.astype(int)))
    starts, ends = t[edges[::2]], t[edges[1::2] + 1]   # the last still sample, the first
    return list(zip(starts, ends)), 1.0 / rate


def test_fast_move_moves_for_the_time_it_names():
    """FAST_MOVE_TIME is the time fast-move's two moves take, measured on the motion itself
    (so a schedule typed beside the constant would fail here)."""
    from chain3dof_cli.motion.demos import DEMOS, FAST_MOVE_TIME

    spans, step = _moving_spans(DEMOS["fast-move"].motion())
    assert len(spans) == 2, f"fast-move should make two moves, there and back: {spans}"
    for start, end in spans:
        assert end - start == pytest.approx(FAST_MOVE_TIME, abs=2 * step)


def _text(path):
    return re.sub(r"\s+", " ", re.sub(r"<[^>]+>", "", path.read_text(encoding="utf-8")))


def test_the_whole_arm_chapter_states_the_demos_time(site):
    from chain3dof_cli.motion.demos import FAST_MOVE_TIME

    said = re.findall(r"each way in ([\d.]+) s from rest to rest", _text(SITE / "book" /
                                                                          "whole-arm.html"))
    assert said == [f"{FAST_MOVE_TIME:g}"]


# --- Every figure on a phone and a desktop ----------------------------------------------------

_FIGURE_IMAGES = """() => [...document.querySelectorAll('img')]
  .filter(i => i.getAttribute('src').includes('_images/') && i.src.endsWith('.svg'))
  .map(i => [i.src, i.getBoundingClientRect().width])"""

_SVG = "{http://www.w3.org/2000/svg}"


def _sizes(svg_text):
    """(font sizes, tick lengths) of a matplotlib SVG, in its own units (its viewBox), and
    the viewBox's width."""
    root = ET.fromstring(svg_text)
    width = float(root.get("viewBox").split()[2])
    fonts = [float(m) for m in re.findall(r"font-size:\s*([\d.]+)px", svg_text)]
    ticks = []
    for group in root.iter(f"{_SVG}g"):
        if re.fullmatch(r"[xy]tick_\d+", group.get("id", "")):
            # a tick is a marker defined as the path M 0 0 L dx dy (a grid line is drawn
            # between two points of the axes instead)
            for path in group.iter(f"{_SVG}path"):
                numbers = [float(x) for x in re.findall(r"-?[\d.]+", path.get("d", ""))]
                if len(numbers) == 4 and numbers[:2] == [0.0, 0.0]:
                    ticks.append(float(np.hypot(numbers[2], numbers[3])))
    return fonts, ticks, width


def _draws_figures(page):
    """Whether a chapter's source draws a figure with :mod:`chain3dof_cli.figures`."""
    return "chain3dof_cli.figures" in (ROOT / "book" / f"{page.stem}.md").read_text()


@pytest.mark.parametrize("width", [390, 1280])
def test_every_figure_is_readable(site, browser, width):
    """Every matplotlib figure of every chapter, as drawn on the screen: its text at least 10
    CSS px, sub- and superscripts included, and its ticks at least 4 px.  Only chapter 10's
    passed at 390 px: the 3-D device views' text was 7 px there, the control chapter's 4-7 px
    with 1-3 px ticks, and the drawings' subscripts 9 px even at 1280 px."""
    page = browser.new_page(viewport={"width": width, "height": 900})
    small, shown_by = [], {}
    try:
        for chapter in _CHAPTERS:
            page.goto(site + f"book/{chapter.name}", wait_until="networkidle")
            for src, shown in page.evaluate(_FIGURE_IMAGES):
                svg = (SITE / "_images" / src.rsplit("/", 1)[-1]).read_text(encoding="utf-8")
                if "Matplotlib v" not in svg[:2000]:
                    continue
                shown_by.setdefault(chapter.stem, []).append(src)
                fonts, ticks, units = _sizes(svg)
                scale = shown / units
                name = f"{chapter.stem}: {src.rsplit('/', 1)[-1][:12]}"
                if not fonts:
                    small.append(f"{name} has no text")
                elif min(fonts) * scale < 10:
                    small.append(f"{name} {min(fonts) * scale:.1f} px text")
                if ticks and min(ticks) * scale < 4:
                    small.append(f"{name} {min(ticks) * scale:.1f} px ticks")
    finally:
        page.close()
    drawing = {chapter.stem for chapter in _CHAPTERS if _draws_figures(chapter)}
    assert drawing and drawing <= set(shown_by), f"no figure found in {drawing - set(shown_by)}"
    assert not small, f"too small at {width} px: {small}"


def test_writing_a_still_leaves_the_notebooks_figures_alone(tmp_path):
    """An animation's print still is drawn without touching pyplot's backend: switching it to
    Agg (as it did) left chapter 10 without figures 10.3 and 10.4, and the offsets chapter
    without its last three, since Jupyter's inline backend no longer showed them."""
    import matplotlib
    import matplotlib.pyplot as plt

    from chain3dof_cli.parameters import Arm
    from chain3dof_cli.scene.still import write_still

    before = matplotlib.get_backend()
    plt.switch_backend("svg")
    try:
        write_still(tmp_path / "still.svg", Arm(), [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0]])
        assert matplotlib.get_backend() == "svg"
    finally:
        plt.switch_backend(before)


def _whole_arm_figures():
    from chain3dof_cli.figures import torque_plots
    from chain3dof_cli.motion.model import rest_to_rest
    from chain3dof_cli.parameters import preset

    arm = preset("offsets-loaded")

    def move(duration):
        m = rest_to_rest(np.radians([0, 30, 60]), np.radians([120, 100, -30]), duration)
        return m.t, m.q, m.qd, m.qdd

    t, q, qd, qdd = move(0.5)
    return [torque_plots.breakdown(arm, t, q, qd, qdd),
            torque_plots.peaks_against_duration(arm, np.geomspace(0.25, 8, 4), move),
            torque_plots.shares(arm, q, qd, qdd)]


def test_the_whole_arm_legends_cover_no_curve():
    """Each figure's legend lies outside every one of its axes (it used to sit on the
    curves)."""
    import matplotlib.pyplot as plt

    for fig in _whole_arm_figures():
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        legends = fig.legends + [ax.get_legend() for ax in fig.axes if ax.get_legend()]
        assert legends, "a legend"
        for legend in legends:
            box = legend.get_window_extent(renderer)
            for ax in fig.axes:
                assert not box.overlaps(ax.get_window_extent(renderer)), \
                    f"legend over the axes of {ax.get_title(loc='left') or 'the figure'}"
        plt.close(fig)


# --- Output cells ----------------------------------------------------------------------------

_VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source",
         "track", "wbr"}


class _Outputs(HTMLParser):
    """The text of each cell output of a page, leaving out typeset mathematics (its TeX),
    scripts and styles, the outputs that show a file or a command as it is (a cell tagged
    file-listing, or the CLI run: its lines start with ``$ chain3dof``), and what is set as
    code on purpose: the exercises and the notation page's table of names, which tell the
    reader to type ``thetadot1``."""

    def __init__(self):
        super().__init__()
        self.outputs, self._stack = [], []

    def handle_starttag(self, tag, attrs):
        classes = (dict(attrs).get("class") or "").split()
        if tag in _VOID:
            return
        if tag == "div" and "cell_output" in classes:
            self.outputs.append("")
            self._stack.append("output")
        elif (tag in ("script", "style", "code") or "math" in classes
              or (tag == "div" and ({"tag_file-listing", "c3-exercises"} & set(classes)))):
            self._stack.append("skip")
        else:
            self._stack.append(None)

    def handle_startendtag(self, tag, attrs):
        pass   # <img ... />: no content, nothing to close

    def handle_endtag(self, tag):
        if tag not in _VOID and self._stack:
            self._stack.pop()

    def handle_data(self, data):
        if "output" in self._stack and "skip" not in self._stack:
            self.outputs[-1] += data


def _outputs(page):
    parser = _Outputs()
    parser.feed(page.read_text(encoding="utf-8"))
    return [o.strip() for o in parser.outputs if o.strip() and not o.strip().startswith("$ ")]


#: What Python's plumbing looks like in an output: a bare truth value (alone, or after a
#: colon), a numpy array, a dict, or a sympy expression printed as a string.
_PLUMBING = {
    "a bare True/False": re.compile(r"^(True|False)$|:\s*(True|False)\b", re.M),
    "a numpy repr": re.compile(r"array\(|\[\[\s*-?\d|\d\.\s+-?\d+\.\s"),
    "a dict": re.compile(r"\{\s*'[^']*'\s*:|\{\s*\(\d+,\s*\d+\)\s*:"),
    "a sympy string": re.compile(r"\w\*\*\d|\bthetadot\d|\b(sin|cos)\(theta|Matrix\("),
}

def test_every_chapter_is_read(site):
    assert len(_CHAPTERS) >= 12 and all(page.is_file() for page in _CHAPTERS)


@pytest.mark.parametrize("page", _CHAPTERS, ids=lambda p: p.stem)
def test_no_output_shows_plumbing(site, page):
    """Outputs are sentences, tables and typeset mathematics, never a bare True, a numpy or
    sympy repr or a dict (chapter 12's mass matrix was numpy's; six checks printed True)."""
    found = [(what, m.group(0), text[:80]) for text in _outputs(page)
             for what, pattern in _PLUMBING.items() for m in [pattern.search(text)] if m]
    assert not found, f"{page.name}: {found}"


def test_the_plumbing_patterns_catch_what_the_pages_used_to_show():
    """The patterns above are sharp: each catches the output it was written for."""
    shown = ["True", "G1 changed by the offsets: True",
             "[[ 0.3861  0.      0.    ]\n [ 0.      0.9208  0.1804]]",
             "{'link2': 1.0}", "l2**2*m2*sin(theta2)**2/3"]
    caught = [any(p.search(text) for p in _PLUMBING.values()) for text in shown]
    assert all(caught), dict(zip(shown, caught))
    assert not any(p.search("The largest mismatch is 8.6 of the peak power.")
                   for p in _PLUMBING.values())


# --- Alt text ---------------------------------------------------------------------------------

class _Images(HTMLParser):
    def __init__(self):
        super().__init__()
        self.images = []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.images.append(dict(attrs))


@pytest.mark.parametrize("page", _CHAPTERS, ids=lambda p: p.stem)
def test_every_image_says_what_it_shows(site, page):
    """Each image's alt text describes it: not missing, and not its file's path (which is
    what a figure without an ``alt`` option got).  A formula typeset at build time
    (``img.c3-math``) says itself, however short: ``θ₂`` is the whole of it."""
    parser = _Images()
    parser.feed(page.read_text(encoding="utf-8"))

    def described(image):
        alt = image.get("alt") or ""
        if re.search(r"\.(svg|png)\b|_images/|_static/", alt):
            return False
        formula = "c3-math" in (image.get("class") or "").split()
        return bool(alt.strip()) if formula else len(alt.split()) >= 3

    bad = [i.get("src") for i in parser.images if not described(i)]
    assert not bad, f"{page.name}: images without a description: {bad}"
