"""The book as a reader gets it: built once by ``make book``, then every page opened in
headless Chromium from a localhost server.

Each page must load with no console error, ship its mathematics typeset by the build (no raw
TeX in the HTML, no MathJax loaded when the page opens, every formula shown as its image),
load every image, link only to pages and anchors that exist, and make no request to any host
but the local server.  MathJax itself is loaded only on demand, by the pages'
``window.chain3dofTypeset`` (an exercise's preview); a test types into a real book page.  A
full-page screenshot of each page is written to ``_build/screenshots`` for a person to look at.
"""

import functools
import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urldefrag, urlparse

import pytest

ROOT = Path(__file__).resolve().parents[1]
SITE = ROOT / "_build" / "html"
SHOTS = ROOT / "_build" / "screenshots"


def _toc_pages():
    """The pages the table of contents promises, as paths relative to the site."""
    files = re.findall(r"^\s*(?:root|- file):\s*(\S+)", (ROOT / "_toc.yml").read_text(), re.M)
    return ["index.html", *(f"{name}.html" for name in files), "genindex.html", "search.html"]


PAGES = _toc_pages()


class _Ids(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids = set()

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if name in ("id", "name") and value:
                self.ids.add(value)


@functools.lru_cache(maxsize=None)
def _anchors(path):
    parser = _Ids()
    parser.feed(path.read_text(encoding="utf-8"))
    return frozenset(parser.ids)


def test_every_printed_equation_of_the_memo_is_shown():
    """Each equation transcribed in chain3dof_cli.memo.transcription is held against the derivation on
    some page (the chapters name them in memo_verdicts(...) cells)."""
    from chain3dof_cli.memo import transcription as memo

    selectors = set()
    for chapter in (ROOT / "book").glob("*.md"):
        for call in re.findall(r"memo_verdicts\(([^)]*)\)", chapter.read_text()):
            selectors.update(re.findall(r'"([^"]+)"', call))
    shown = {eq.id for eq in memo.EQUATIONS
             if eq.id in selectors or any(eq.id.startswith(s) for s in selectors
                                          if s not in memo.BY_ID)}
    missing = [eq.id for eq in memo.EQUATIONS if eq.id not in shown]
    assert not missing, f"memo equations no chapter shows: {missing}"


def test_every_built_page_is_checked(site):
    built = {str(p.relative_to(SITE)) for p in SITE.rglob("*.html")
             if not p.relative_to(SITE).parts[0].startswith("_")}
    assert built == set(PAGES), "pages built but not in _toc.yml (or the reverse)"


class _Text(HTMLParser):
    """The text of a page as a browser shows it: no scripts, styles, code or attributes."""

    SKIP = {"script", "style", "pre", "code", "textarea"}

    def __init__(self):
        super().__init__()
        self.depth, self.parts = 0, []

    def handle_starttag(self, tag, attrs):
        self.depth += tag in self.SKIP

    def handle_endtag(self, tag):
        self.depth -= tag in self.SKIP

    def handle_data(self, data):
        if not self.depth:
            self.parts.append(data)


def _shipped_text(path):
    parser = _Text()
    parser.feed(path.read_text(encoding="utf-8"))
    return "".join(parser.parts)


#: What TeX looks like when nothing typeset it.
_RAW_TEX = ("$$", "\\(", "\\[", "\\begin{", "\\frac", "\\theta", "\\dot")

#: Every formula of the page is shown: each .math element holds a typeset container, and each
#: container's image has loaded and, where it is visible, has a size in the layout.
_MATH_SHOWN = """() => {
  const math = [...document.querySelectorAll('.math')];
  const images = [...document.querySelectorAll('mjx-container > img.c3-math')];
  return {math: math.length, untypeset: math.filter(m => !m.querySelector('mjx-container')).length,
          images: images.length,
          // loaded, and laid out at a size where it is shown (not in a closed dropdown)
          blank: images.filter(i => !(i.naturalWidth > 0 && (!i.checkVisibility() ||
                                                             i.getBoundingClientRect().width > 0)))
                       .map(i => i.alt).slice(0, 5),
          mathjax: typeof window.MathJax};
}"""

_IMAGES = """async () => {
  const imgs = [...document.images];
  imgs.forEach(i => { i.loading = 'eager'; });
  await Promise.all(imgs.map(i => i.complete ? null :
      new Promise(r => { i.addEventListener('load', r); i.addEventListener('error', r); })));
  return imgs.filter(i => !(i.naturalWidth > 0)).map(i => i.getAttribute('src'));
}"""

_VISIBLE_TEXT = """() => {
  const clone = document.body.cloneNode(true);
  clone.querySelectorAll('mjx-container, script, style, pre, code, .highlight, textarea')
       .forEach(e => e.remove());
  return clone.innerText;
}"""


@pytest.mark.parametrize("page_path", PAGES)
def test_page(site, browser, page_path):
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    requests, errors = [], []
    page.on("request", lambda request: requests.append(request.url))
    page.on("console", lambda message: message.type == "error" and errors.append(message.text))
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.on("response", lambda r: r.status >= 400 and errors.append(f"{r.status} {r.url}"))
    try:
        response = page.goto(site + page_path, wait_until="networkidle")
        assert response is not None and response.ok, f"{page_path} did not load"

        foreign = [u for u in requests
                   if not (u.startswith(site) or u.split(":", 1)[0] in ("data", "blob", "about"))]
        assert not foreign, f"{page_path} reached outside the book: {foreign}"
        assert not errors, f"{page_path} logged console errors: {errors}"

        shipped = _shipped_text(SITE / page_path)
        for raw in _RAW_TEX:
            assert raw not in shipped, f"{page_path}: raw TeX {raw!r} in the shipped HTML"
        text = page.evaluate(_VISIBLE_TEXT)
        for raw in _RAW_TEX:
            assert raw not in text, f"{page_path}: raw TeX {raw!r} left on the page"
        assert not [u for u in requests if "/mathjax/" in u], f"{page_path} loaded MathJax"

        missing = page.evaluate(_IMAGES)
        assert not missing, f"{page_path}: images that did not load: {missing}"
        shown = page.evaluate(_MATH_SHOWN)
        assert shown["mathjax"] == "undefined", f"{page_path}: MathJax is set up at page load"
        assert shown["untypeset"] == 0, f"{page_path}: {shown['untypeset']} formulas not typeset"
        assert shown["images"] >= shown["math"], f"{page_path}: formulas without an image"
        assert not shown["blank"], f"{page_path}: formulas not shown: {shown['blank']}"

        hrefs = page.evaluate("() => [...document.querySelectorAll('a[href]')].map(a => a.href)")
        for href in hrefs:
            if not href.startswith(site):
                assert urlparse(href).scheme in ("http", "https", "mailto"), href
                continue
            target, anchor = urldefrag(href)
            relative = unquote(target[len(site):]) or "index.html"
            path = SITE / relative
            if path.is_dir():
                path = path / "index.html"
            assert path.is_file(), f"{page_path} links to a missing page: {href}"
            if anchor and path.suffix == ".html":
                assert unquote(anchor) in _anchors(path), \
                    f"{page_path} links to a missing anchor: {href}"

        shot = SHOTS / (page_path.replace("/", "__").removesuffix(".html") + ".png")
        SHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(shot), full_page=True)
    finally:
        page.close()


# --- The book as a reader meets it (issue 13) ------------------------------------------------

_CHAPTER = "book/gravity.html"   # a chapter with equations, exercises and outputs

_CHAPTER_LIST_SHOWN = """() => [...document.querySelectorAll('a.reference.internal')]
  .filter(a => a.textContent.includes('The third link') && a.closest('.bd-sidebar-primary, dialog')
          && a.checkVisibility({checkVisibilityCSS: true}) && a.getBoundingClientRect().width > 0
          && a.getBoundingClientRect().right > 0).length > 0"""


@pytest.mark.parametrize("width", [390, 1280])
def test_the_menu_button_shows_and_hides_the_chapter_list(site, browser, width):
    """The visible menu button works: on a phone it opens the chapter list (hidden until
    then), on a desktop it hides the list and brings it back."""
    page = browser.new_page(viewport={"width": width, "height": 900})
    try:
        page.goto(site + _CHAPTER, wait_until="networkidle")
        buttons = [b for b in page.query_selector_all("button.primary-toggle") if b.is_visible()]
        assert len(buttons) == 1, "one visible menu button"
        shown = page.evaluate(_CHAPTER_LIST_SHOWN)
        assert shown == (width >= 992), "chapter list shown at first only on a wide screen"
        buttons[0].click()
        page.wait_for_timeout(400)
        assert page.evaluate(_CHAPTER_LIST_SHOWN) != shown, "the menu button did nothing"
        assert page.locator("input.search-button__input, button.search-button-field").filter(
            visible=True).count() <= 1, "one search box, not two"
    finally:
        page.close()


_CONTRAST = """() => {
  const rgb = s => s.match(/[\\d.]+/g).slice(0, 4).map(Number);
  const lum = ([r, g, b]) => [r, g, b].map(v => v / 255)
      .map(v => v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4)
      .reduce((s, v, i) => s + v * [0.2126, 0.7152, 0.0722][i], 0);
  const background = el => {
    for (; el; el = el.parentElement) {
      const c = rgb(getComputedStyle(el).backgroundColor);
      if (c.length < 4 || c[3] > 0) return c;
    }
    return rgb(getComputedStyle(document.body).backgroundColor);
  };
  const worst = [];
  for (const box of document.querySelectorAll('.c3-exercise')) {
    for (const el of box.querySelectorAll('*')) {
      if (![...el.childNodes].some(n => n.nodeType === 3 && n.textContent.trim())) continue;
      const a = lum(rgb(getComputedStyle(el).color)), b = lum(background(el));
      const ratio = (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);
      worst.push([ratio, el.tagName + '.' + el.className + ': ' + el.textContent.slice(0, 30)]);
    }
  }
  return worst.sort((x, y) => x[0] - y[0]).slice(0, 3);
}"""


@pytest.mark.parametrize("theme", ["light", "dark"])
def test_exercise_text_is_readable_in_both_themes(site, browser, theme):
    """Every piece of text in the answer boxes has a WCAG AA contrast (>= 4.5) against what
    is behind it, in the light and in the dark theme."""
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    context.add_init_script(f"localStorage.setItem('mode', '{theme}')")
    page = context.new_page()
    try:
        page.goto(site + _CHAPTER, wait_until="networkidle")
        assert page.evaluate("document.documentElement.dataset.theme") == theme
        worst = page.evaluate(_CONTRAST)
        assert worst, "no exercise text found"
        assert worst[0][0] >= 4.5, f"{theme}: low contrast {worst}"
    finally:
        context.close()


_WIDE_EQUATIONS = """async () => {
  const wide = [];
  for (const box of document.querySelectorAll('.bd-content div.math')) {
    const math = box.querySelector('mjx-container > img.c3-math') || box.querySelector('mjx-container');
    if (!math) continue;
    const width = math.getBoundingClientRect().width;
    if (width > box.clientWidth + 1)
      wide.push(`${Math.round(width)} px in ${box.clientWidth} px, in #${
        (box.closest('section') || {id: ''}).id}: ${box.textContent.slice(0, 40)}`);
  }
  return wide;
}"""

_MATH_PAGES = [p for p in PAGES if p.startswith("book/")]


@pytest.mark.parametrize("page_path", _MATH_PAGES)
def test_every_display_equation_fits_its_column(site, browser, page_path):
    """At 1280 px no display equation is wider than the text column beside its number (the
    long ones are broken into aligned lines); on a phone they scroll sideways in their own
    box (overflow-x: auto), so a wide one never widens the page."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    try:
        page.goto(site + page_path, wait_until="networkidle")
        if page.evaluate("!document.querySelector('.math')"):
            return
        wide = page.evaluate(_WIDE_EQUATIONS)
        assert not wide, f"{page_path}: equations wider than the column: {wide}"
        page.set_viewport_size({"width": 390, "height": 900})
        page.wait_for_timeout(300)
        assert page.evaluate("document.documentElement.scrollWidth <= window.innerWidth + 1"), \
            f"{page_path}: the page scrolls sideways on a phone"
        scrolls = page.evaluate("""() => [...document.querySelectorAll(
            '.bd-content div.math')].every(b => getComputedStyle(b).overflowX == 'auto')""")
        assert scrolls, f"{page_path}: a display equation that cannot scroll on its own"
    finally:
        page.close()


#: What a float printed raw looks like: a tiny exponent, a run of zeros before a last digit,
#: or a negative zero.
_FLOAT_NOISE = re.compile(r"\d[eE]-1\d|\d0{7,}\d|(?<![\w.])-0(\.0*)?(?![\d.])")


@pytest.mark.parametrize("page_path", _MATH_PAGES)
def test_no_float_noise_in_any_output(site, browser, page_path):
    """Outputs show numbers as a reader reads them: no 5.5e-17, 0.40000000000000002 or -0."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    try:
        page.goto(site + page_path, wait_until="networkidle")
        # a file's text shown as the file holds it (tag file-listing) keeps every digit
        outputs = page.evaluate("""() => [...document.querySelectorAll(
                ':not(.tag_file-listing) > .cell_output')]
            .map(o => { const c = o.cloneNode(true);
                        c.querySelectorAll('mjx-container, script, svg').forEach(e => e.remove());
                        return c.textContent; })""")
        noisy = [m.group(0) for text in outputs for m in _FLOAT_NOISE.finditer(text)]
        assert not noisy, f"{page_path}: raw floats in the outputs: {noisy}"
    finally:
        page.close()


#: Mathematics written as plain text where prose is meant: a rate or angle spelt out
#: (thetadot1, theta3), a power with a caret (v^2, s2^2), a derivative as d/dt, a subscript
#: with an underscore (K_2, T'_13).
_PLAIN_NOTATION = re.compile(r"thetad?d?ot\d?|\btheta_?\d|(?<![\w$])[A-Za-z]{1,3}\d{0,2}\^\d"
                             r"|\bd/d ?\w|(?<![\w\\])[A-Za-z]'?_\{?\d")


@pytest.mark.parametrize("page_path", [p for p in _MATH_PAGES if p != "book/api.html"])
def test_prose_writes_mathematics_as_mathematics(site, browser, page_path):
    """The text a page shows outside code, formulas and listed files has no mathematics in
    plain text: the erratum notes, verdicts, exercise titles, tables and links typeset it.
    (The API appendix is left out: it shows docstrings, written for ``help()``.)"""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    try:
        page.goto(site + page_path, wait_until="networkidle")
        text = page.evaluate("""() => {
            const main = document.querySelector('main').cloneNode(true);
            main.querySelectorAll('code, pre, script, style, svg, mjx-container, .math, '
                + '.cell_input, .highlight, textarea, input, .tag_file-listing')
                .forEach(e => e.remove());
            return main.textContent; }""")
        found = [text[max(0, m.start() - 30):m.end() + 10].strip()
                 for m in _PLAIN_NOTATION.finditer(text)]
        assert not found, f"{page_path}: mathematics in plain text: {found}"
    finally:
        page.close()


def test_the_plain_notation_pattern_catches_what_pages_used_to_show():
    seen = ["the memo's d/dt of it has", "reads d/dt(dK/d thetadot)", "the printed v^2 says",
            "Exercise 2.3 K_2 for numbers", "C_211", "Does I_11 depend on theta3?", "T'_1"]
    assert all(_PLAIN_NOTATION.search(text) for text in seen)
    assert not _PLAIN_NOTATION.search("link 2, joint 3, 0.7 s, 2 kg, rad/s, offsets-loaded")


_ARM_IN_VIEW = """() => {
  // Every vertex of every mesh of the arm (not the floor) at every keyframe of the loop,
  // projected with the camera to normalised device coordinates (-1 to 1 across the view):
  // the farthest |x| or |y| (1 is the view's edge), and the extent of all of them in x and
  // in y, as a fraction of the view's width and height.
  const animator = viewer.animator, camera = viewer.camera;
  const Vector = camera.position.constructor;
  const inArm = o => { for (let a = o; a; a = a.parent) if (a.name === "arm") return true; return false; };
  const meshes = [];
  viewer.scene.traverse(o => {
    if (o.geometry && o.parent && o.parent.name !== "floor" && inArm(o)) meshes.push(o); });
  const times = [...new Set(animator.actions.flatMap(a => a._clip.tracks.flatMap(t => [...t.times])))];
  let worst = 0, where = "", low = [Infinity, Infinity], high = [-Infinity, -Infinity];
  const v = new Vector();
  for (const time of times) {
    animator.seek(time);
    animator.mixer.update(0);
    viewer.scene.updateMatrixWorld(true);
    camera.updateMatrixWorld(true);
    for (const mesh of meshes) {
      const position = mesh.geometry.attributes.position;
      for (let i = 0; i < position.count; i++) {
        const p = v.fromBufferAttribute(position, i).applyMatrix4(mesh.matrixWorld).project(camera);
        const out = Math.max(Math.abs(p.x), Math.abs(p.y));
        if (out > worst) { worst = out; where = `${mesh.parent.name} at t = ${time.toFixed(2)} s`; }
        low = [Math.min(low[0], p.x), Math.min(low[1], p.y)];
        high = [Math.max(high[0], p.x), Math.max(high[1], p.y)];
      }
    }
  }
  return {meshes: meshes.length, moments: times.length, worst: worst, where: where,
          filled: [(high[0] - low[0]) / 2, (high[1] - low[1]) / 2],
          controls: getComputedStyle(viewer.gui.domElement).display};
}"""

#: The least part of the view, in its tighter direction, that the arm's motion fills.
FILLS = 0.8


def arm_in_view(page, name, size):
    """Check the animation open in ``page``: its bodies in view at every keyframe, and their
    motion filling the view (at least :data:`FILLS` of its width or its height)."""
    seen = page.evaluate(_ARM_IN_VIEW)
    assert seen["meshes"] >= 8, f"{name}: the arm's meshes were not found"
    assert seen["moments"] >= 30, f"{name}: only {seen['moments']} keyframes"
    assert seen["worst"] < 1.0, f"{name}: {seen['where']} leaves the view at {size}"
    assert max(seen["filled"]) >= FILLS, (
        f"{name}: at {size} the arm fills only {seen['filled'][0]:.0%} of the view's width "
        f"and {seen['filled'][1]:.0%} of its height")
    assert seen["controls"] == "none", f"{name}: meshcat's controls are shown"
    return seen


@pytest.mark.parametrize("size", [(690, 640), (358, 560)])
def test_every_animation_keeps_the_arm_in_view(site, browser, size):
    """In every animation of the book, at a desktop column's width and a phone's, every body
    of the arm stays inside the camera's view at every keyframe of the loop, and the motion
    fills the view in its tighter direction (the camera is as near as the motion allows);
    and meshcat's developer controls are hidden."""
    pages = sorted((SITE / "_static" / "animations").glob("*.html"))
    assert pages, "no animation pages were built"
    page = browser.new_page(viewport={"width": size[0], "height": size[1]})
    try:
        for path in pages:
            page.goto(f"{site}_static/animations/{path.name}", wait_until="networkidle")
            page.wait_for_timeout(300)
            arm_in_view(page, path.name, size)
    finally:
        page.close()


_FRAME_FIT = """f => {
  const doc = f.contentDocument, pane = doc.getElementById("meshcat-pane");
  return {width: f.clientWidth, height: f.clientHeight, pane: pane.clientHeight,
          chart: doc.getElementById("torques").getBoundingClientRect().bottom,
          aspect: Number(f.dataset.aspect), scrolls: doc.documentElement.scrollHeight > f.clientHeight};
}"""


@pytest.mark.parametrize("width", [390, 1280])
def test_animation_frames_are_sized_to_their_motion(site, browser, width):
    """On a chapter page each animation's 3-D pane is as tall as its motion needs at the
    frame's width (the motion's width over height as seen, within half and the whole of the
    width, at most 420 px), with the torque chart whole below it: no empty band above the
    chart on a phone, and a tall motion not squeezed (book/_ext/animations.js)."""
    page = browser.new_page(viewport={"width": width, "height": 900})
    try:
        for chapter in ("whole-arm", "third-link", "loads", "control"):
            page.goto(f"{site}book/{chapter}.html", wait_until="networkidle")
            frames = page.locator("iframe.arm-animation")
            assert frames.count(), f"{chapter}: no animation"
            for n in range(frames.count()):
                frame = frames.nth(n)
                frame.scroll_into_view_if_needed()
                page.wait_for_function(
                    "f => f.dataset.sized === 'true'",
                    arg=frame.element_handle(), timeout=20000)
                fit = frame.evaluate(_FRAME_FIT)
                want = min(max(fit["width"] / fit["aspect"], fit["width"] / 2), fit["width"], 420)
                assert abs(fit["pane"] - want) <= 2, f"{chapter} #{n} at {width} px: {fit}"
                assert fit["chart"] <= fit["height"] + 1 and not fit["scrolls"], \
                    f"{chapter} #{n} at {width} px: the chart is cut off: {fit}"
    finally:
        page.close()


def test_make_pdf_writes_the_whole_book(site, tmp_path):
    """book/pdf.py (make pdf) prints every chapter into one PDF, atomically."""
    import subprocess
    import sys

    target = tmp_path / "book.pdf"
    run = subprocess.run([sys.executable, str(ROOT / "book" / "pdf.py"), str(target)],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr[-2000:]
    data = target.read_bytes()
    assert data.startswith(b"%PDF-")
    pages = len(re.findall(rb"/Type\s*/Page[^s]", data))
    assert pages > 10 * (len(PAGES) - 3), f"only {pages} pages for the whole book"
    assert not list(tmp_path.glob(".*.part")), "a temporary file was left behind"


_PRINTED = """() => [...document.querySelectorAll('input, button, iframe, label, .c3-form')]
  .filter(e => getComputedStyle(e).display !== 'none' && e.getClientRects().length).length"""


def test_a_printed_page_has_no_widgets_and_a_still_for_each_animation(site, browser):
    page = browser.new_page(viewport={"width": 800, "height": 1000})
    try:
        page.goto(site + "book/whole-arm.html", wait_until="networkidle")
        page.emulate_media(media="print")
        assert page.evaluate(_PRINTED) == 0, \
            "answer boxes, buttons, their labels or iframes are printed"
        stills = page.evaluate("""() => [...document.querySelectorAll('.arm-animation-still')]
            .map(i => i.getBoundingClientRect().width > 100 && i.naturalWidth > 0)""")
        assert stills and all(stills), "an animation without a printed still"
    finally:
        page.close()


# --- Mathematics typeset live, on demand (issue 15) -------------------------------------------

_LIVE_PREVIEW = """async () => {
  const out = document.querySelector('#exercise-link2-gravity-torque .c3-preview');
  const tex = out.getAttribute('data-tex');
  // as exercises.js shows a preview: the reading as inline TeX, typeset in place
  out.innerHTML = 'read as: \\\\(' + tex + '\\\\)';
  await window.chain3dofTypeset(out);
  const first = out.querySelectorAll('mjx-container').length;
  out.innerHTML = 'read as: \\\\(' + tex + ' + 1\\\\)';
  await window.chain3dofTypeset(out);
  const box = out.querySelector('mjx-container');
  return {tex, first, second: out.querySelectorAll('mjx-container').length,
          errors: out.querySelectorAll('mjx-merror').length,
          width: box ? box.getBoundingClientRect().width : 0,
          left: out.textContent.includes('\\\\('),
          colour: box ? getComputedStyle(box).color === getComputedStyle(out).color : false};
}"""


def test_the_live_loader_typesets_a_preview_on_a_book_page(site, browser):
    """A book page opens with no MathJax; typing an answer has ``window.chain3dofTypeset``
    load the site's own copy (once) and typeset the exercise's "read as" preview in the
    page's colour; later calls reuse it."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    requests, errors = [], []
    page.on("request", lambda request: requests.append(request.url))
    page.on("console", lambda message: message.type == "error" and errors.append(message.text))
    page.on("pageerror", lambda error: errors.append(str(error)))
    try:
        page.goto(site + _CHAPTER, wait_until="networkidle")
        assert not [u for u in requests if "/mathjax/" in u], "MathJax loaded with the page"
        assert page.evaluate("typeof window.MathJax") == "undefined"
        # typing an answer: exercises.js typesets its preview through the loader
        page.fill("#exercise-link2-gravity-torque .c3-answer", "-m2*g*l2*c2/2")
        page.wait_for_selector("#exercise-link2-gravity-torque .c3-preview mjx-container")
        result = page.evaluate(_LIVE_PREVIEW)
        assert result["tex"], "exercises.js gave the preview no TeX"
        assert result["first"] == 1 and result["second"] == 1, result
        assert result["errors"] == 0 and not result["left"], result
        assert result["width"] > 20, "the preview has no typeset width"
        assert result["colour"], "the typeset preview does not take the text's colour"
        loads = [u for u in requests if u.endswith("/mathjax/tex-chtml.js")]
        assert loads == [site + "_static/mathjax/tex-chtml.js"], loads
        assert not errors, errors
    finally:
        page.close()


def test_search_snippets_read_the_formulas(site, browser):
    """The search page's snippets (taken by Sphinx's searchtools.js from the text of the pages
    found) show each formula as its line of text, never TeX."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    try:
        page.goto(site + "search.html?q=kinetic+energy", wait_until="networkidle")
        page.wait_for_selector("#search-results p.context", timeout=30_000)
        page.wait_for_load_state("networkidle")
        snippets = page.eval_on_selector_all("#search-results p.context",
                                             "ps => ps.map(p => p.textContent)")
        assert snippets, "no snippets"
        for snippet in snippets:
            for raw in _RAW_TEX:
                assert raw not in snippet, f"raw TeX {raw!r} in a snippet: {snippet}"
        assert any(re.search("[θδℓ][\u0307]?[₁₂₃]", s) for s in snippets), \
            f"no formula read in any snippet: {snippets[:3]}"
    finally:
        page.close()


# --- Every page at both widths, in both themes (issue 13's closing review) -----------------------

def _themed_page(browser, theme, width, height=844):
    """A page of a fresh context whose reader chose ``theme`` (the theme's own stored choice)."""
    context = browser.new_context(viewport={"width": width, "height": height})
    context.add_init_script(f"localStorage.setItem('mode', '{theme}')")
    return context, context.new_page()


def _edge_shades(png, background):
    """How far (0-255) the median pixel of the leftmost and of the rightmost 4 px columns of
    a screenshot is from the page's background colour."""
    import io

    from PIL import Image

    image = Image.open(io.BytesIO(png)).convert("L")
    width, height = image.size
    level = sum(background[:3]) / 3

    def shade(x0):
        strip = sorted(image.crop((x0, 0, x0 + 4, height)).tobytes())   # one byte a pixel (L)
        return abs(strip[len(strip) // 2] - level)

    return shade(0), shade(width - 4)


_WIDE_SCROLLER = """selector => {
  const box = [...document.querySelectorAll(selector)]
    .find(m => m.scrollWidth > m.clientWidth + 20 && !m.closest('.admonition'));
  if (!box) return null;
  box.id = 'c3-wide-box';
  box.scrollIntoView({block: 'center'});
  // the colour behind it: its own, or that of the first ancestor that has one
  for (let el = box; el; el = el.parentElement) {
    const c = getComputedStyle(el).backgroundColor.match(/[\\d.]+/g).map(Number);
    if (c.length < 4 || c[3] > 0) return c;
  }
  return [255, 255, 255];
}"""

#: What scrolls sideways on its own: a display equation's formula, a code cell or an output.
_SCROLLERS = {"equation": ("book/basic-mechanics.html", ".bd-content div.math > mjx-container"),
              "output": ("book/whole-arm.html", ".bd-content .cell_output pre"),
              "code": ("book/whole-arm.html", ".bd-content .cell_input pre")}


@pytest.mark.parametrize("what", sorted(_SCROLLERS))
@pytest.mark.parametrize("theme", ["light", "dark"])
def test_what_is_wider_than_a_phone_shows_that_it_scrolls(site, browser, theme, what):
    """On a phone a display equation, a code cell or a command's output wider than the
    screen scrolls in its own box, and a shadow at the edge says where more is hidden: at
    the right before it is scrolled, at the left (and no longer at the right) once it is
    scrolled to its end.  Measured on the pixels, since the shadow must be on the box that
    actually scrolls and must not be painted over by the box's own background."""
    page_path, selector = _SCROLLERS[what]
    context, page = _themed_page(browser, theme, 390)
    try:
        page.goto(site + page_path, wait_until="networkidle")
        background = page.evaluate(_WIDE_SCROLLER, selector)
        assert background, f"no {what} wider than a phone on {page_path}"
        box = page.locator("#c3-wide-box")
        page.wait_for_timeout(200)
        left, right = _edge_shades(box.screenshot(), background)
        assert right > 12 and left < 4, f"{what}, {theme}, unscrolled: edge shades {left}, {right}"
        box.evaluate("b => { b.scrollLeft = b.scrollWidth; }")
        page.wait_for_timeout(200)
        left, right = _edge_shades(box.screenshot(), background)
        assert left > 12 and right < 4, f"{what}, {theme}, scrolled to the end: {left}, {right}"
    finally:
        context.close()


#: Inline code that runs out of the block it sits in (where a box that hides its overflow, an
#: admonition, would cut it off); tables and signatures scroll or wrap on their own.
_CODE_OUT_OF_ITS_BLOCK = """() => [...document.querySelectorAll('article.bd-article code.literal')]
  .filter(c => !c.closest('pre, table, dt.sig, div.math'))
  .filter(c => { const block = c.closest('p, li, dd, .admonition, .c3-exercise');
                 return block && c.getBoundingClientRect().right > block.getBoundingClientRect().right + 1; })
  .map(c => c.textContent)"""

#: The general index on a phone: cut at the right (its table scrolls sideways), or its
#: columns squeezed side by side instead of one under the other at the table's width.
_INDEX_SCROLLS = """() => [...document.querySelectorAll('table.indextable')]
  .some(t => t.scrollWidth > t.clientWidth + 1 || [...t.querySelectorAll('td')]
    .some(td => td.getBoundingClientRect().width < 0.8 * t.getBoundingClientRect().width))"""

_PREV_NEXT = """() => {
  const column = document.querySelector('article.bd-article').getBoundingClientRect().width;
  return [...document.querySelectorAll('.prev-next-area a')].map(a => {
    const box = a.getBoundingClientRect();
    return [box.width / column, box.right <= window.innerWidth];
  });
}"""


@pytest.mark.parametrize("page_path", PAGES)
def test_no_page_scrolls_sideways_on_a_phone(site, browser, page_path):
    """At 390 px no page is wider than the screen, no inline name runs out of the paragraph
    or box it sits in, no index entry is cut at the screen's edge, and the "Previous" and "Next" links at its foot give a chapter's
    title the column's width rather than a sliver of it, with the arrow on the screen."""
    context, page = _themed_page(browser, "light", 390)
    try:
        page.goto(site + page_path, wait_until="networkidle")
        assert page.evaluate("document.documentElement.scrollWidth <= window.innerWidth"), \
            f"{page_path} scrolls sideways at 390 px"
        sticking_out = page.evaluate(_CODE_OUT_OF_ITS_BLOCK)
        assert not sticking_out, f"{page_path}: inline code wider than its block: {sticking_out}"
        assert not page.evaluate(_INDEX_SCROLLS), f"{page_path}: the index is cut or squeezed"
        links = page.evaluate(_PREV_NEXT) if page.locator(".prev-next-area a").count() else []
        for share, inside in links:
            assert share > 0.8, f"{page_path}: a title folded into {share:.0%} of the column"
            assert inside, f"{page_path}: a previous/next arrow past the screen's edge"
    finally:
        context.close()


def test_the_api_page_shows_no_builtin_docstrings():
    """Data documented from an object without a docstring of its own (a re-exported string,
    say) must not show Python's own help for ``str``, ``int`` or ``tuple`` instead."""
    text = " ".join(_shipped_text(SITE / "book" / "api.html").split())
    for builtin in (str, int, float, tuple, list, bool):
        # the first words of the first line of its help without quotes or brackets (which
        # the page typesets differently)
        line = next(line for line in builtin.__doc__.splitlines()
                    if line.strip() and not re.search(r"['\"()\[\]]", line))
        words = " ".join(line.split()[:5])
        assert words not in text, f"the API page shows the help of {builtin.__name__}: {words}"
