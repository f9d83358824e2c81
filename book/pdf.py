"""``make pdf``: the whole built book as one PDF, printed by the same headless Chromium the
browser tests use, with no network and no extra library.

The chapters are joined into one page in the browser: the front page of the built site is
opened, its article replaced by the articles of every chapter in the table of contents'
order (fetched from the local server, so images and links resolve as they do on the site),
every image loaded (the formulas, typeset by the build as SVG images, load lazily on screen),
and the page printed.  The print style (``book/assets/reader.css``) does the rest: each
chapter on a new page, still images in place of the 3-D animations, no answer boxes or
buttons, code wrapped rather than cut.

    python book/pdf.py [output.pdf]      (default _build/pdf/chain3dof.pdf)
"""

import functools
import http.server
import re
import sys
import threading
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SITE = ROOT / "_build" / "html"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--enable-unsafe-swiftshader"]

_JOIN = """async (pages) => {
  const article = document.querySelector('article.bd-article');
  article.replaceChildren();
  for (const url of pages) {
    const text = await (await fetch(url)).text();
    const source = new DOMParser().parseFromString(text, 'text/html');
    const chapter = document.createElement('div');
    chapter.className = 'c3-print-chapter';
    for (const node of source.querySelector('article.bd-article').childNodes)
      chapter.append(document.importNode(node, true));
    article.append(chapter);
  }
  document.title = document.querySelector('.c3-print-chapter h1').textContent
                   .replace(/[#¶]$/, '');
  const images = [...document.images];
  images.forEach(i => { i.loading = 'eager'; });
  await Promise.all(images.map(i => i.complete ? null : new Promise(r => {
    i.addEventListener('load', r); i.addEventListener('error', r); })));
  return [document.querySelectorAll('.c3-print-chapter').length,
          images.filter(i => i.classList.contains('c3-math') && !(i.naturalWidth > 0)).length];
}"""


def chapters():
    """The book's pages in the table of contents' order, relative to the site.

    >>> pages = chapters()
    >>> len(pages), pages[:3], pages[-1]
    (16, ['book/index.html', 'book/introduction.html', 'book/basic-mechanics.html'], 'book/api.html')
    """
    files = re.findall(r"^\s*(?:root|- file):\s*(\S+)", (ROOT / "_toc.yml").read_text(), re.M)
    return [f"{name}.html" for name in files]


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def write_pdf(output):
    """Print the built site (``_build/html``) to the PDF ``output``; returns its page count.
    Printing takes the built book and Chromium, a minute (tests/test_book.py prints it); before
    a build there is nothing to print, and it says so:

    >>> import tempfile
    >>> from unittest import mock
    >>> with mock.patch(f"{__name__}.SITE", Path(tempfile.mkdtemp(), "html")):
    ...     write_pdf(Path(tempfile.mkdtemp(), "chain3dof.pdf"))    # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    SystemExit: no built book at .../html: run `make book` first
    """
    from playwright.sync_api import sync_playwright

    from chain3dof_cli.files import atomic_write

    pages = chapters()
    if not (SITE / pages[0]).is_file():
        raise SystemExit(f"no built book at {SITE}: run `make book` first")
    server = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(_Quiet, directory=str(SITE)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_port}/"
    output = Path(output)
    output.parent.mkdir(parents=True, exist_ok=True)
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 1000, "height": 1400})
            page.goto(base + pages[0], wait_until="networkidle")
            joined, broken = page.evaluate(_JOIN, [base + name for name in pages])
            if joined != len(pages) or broken:
                raise SystemExit(f"joined {joined} of {len(pages)} pages, "
                                 f"{broken} formulas not shown")
            page.emulate_media(media="print")
            data = page.pdf(format="A4", print_background=True,
                     margin={"top": "18mm", "bottom": "18mm", "left": "16mm", "right": "16mm"},
                     display_header_footer=True, header_template="<span></span>",
                     footer_template='<div style="font-size: 8px; width: 100%; '
                                     'text-align: center;"><span class="pageNumber"></span>'
                                     '</div>')
            browser.close()
    finally:
        server.shutdown()
    with atomic_write(output, "PDF", mode="wb", encoding=None) as handle:
        handle.write(data)
    return len(re.findall(rb"/Type\s*/Page[^s]", data))


if __name__ == "__main__":
    target = sys.argv[1] if len(sys.argv) > 1 else ROOT / "_build" / "pdf" / "chain3dof.pdf"
    print(f"{target}: {write_pdf(target)} pages")
