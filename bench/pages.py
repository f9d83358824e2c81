"""The page figures of the issue "Fast where people wait" (``make bench``, before bench.py):
how long each content page of the built book takes to be ready to read, against the lightest.

**Ready** is the time from the start of the navigation (``performance.now()`` counts from it)
to the first moment when all three hold, measured inside the page so no driver latency is in
it:

1. the ``load`` event has fired (the HTML, its scripts, stylesheets and images are in);
2. ``document.fonts.ready`` has resolved (the text and mathematics fonts are in), and, on a
   page that still typesets in the browser, MathJax's ``startup.promise`` has resolved;
3. the layout has settled: the document's height has not changed for three animation frames
   in a row.

Each content page (every page of ``_toc.yml`` but the root's redirect) is opened in headless
Chromium at 1280 x 900, each in a new browser context (an empty cache, as a first visit), from
a local server of ``_build/html``; the pages are taken in turn, round after round, so every
page meets the same load, and each page's figure is the median of its rounds.  The verdict for
each page is its median over the lightest page's median (the smallest), target <= 1.5.

For the reader of the table, not for the verdict, each page is also timed with its 3-D
animations' frames left empty (their requests refused): an animation's frame loads meshcat's
viewer (0.9 MB of script) before the page's ``load`` event, so the difference between the two
columns is what the animations cost, and the rest is the page's own.

It prints the table of bench.py (figure, ratio, target, verdict) and exits with status 1 when
a page misses its target.  Run it with ``make bench`` (after ``make book``).
"""

import functools
import http.server
import os
import statistics
import sys
import threading

# the book's pages in the table of contents' order, and the browser, as make pdf has them
from chain3dof_cli.book.pdf import CHROMIUM, CHROMIUM_ARGS, SITE
from chain3dof_cli.book.pdf import _Quiet as QuietHandler
from chain3dof_cli.book.pdf import chapters as content_pages

ROUNDS = 5
TARGET = 1.5
ANIMATIONS = "**/_static/animations/**"

# Installed before any script of the page runs; resolves window.chain3dofReady with the time.
_READY = """window.chain3dofReady = new Promise(resolve => {
  addEventListener('load', async () => {
    await document.fonts.ready;
    const mj = window.MathJax;
    if (mj && mj.startup && mj.startup.promise) await mj.startup.promise;
    let height = -1, same = 0;
    while (same < 3) {
      await new Promise(r => requestAnimationFrame(r));
      const now = document.documentElement.scrollHeight;
      same = now === height ? same + 1 : 0;
      height = now;
    }
    await document.fonts.ready;
    resolve(performance.now());
  });
});"""


class _Server(http.server.ThreadingHTTPServer):
    daemon_threads = True

    def handle_error(self, request, client_address):
        pass   # a page closed while a file was still being sent to it: nothing to report


def ready_time(browser, url, animations=True):
    """Milliseconds from navigation start until the page at ``url`` is ready (see above);
    with ``animations=False`` the 3-D animations' frames are left empty."""
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    try:
        context.add_init_script(_READY)
        if not animations:
            context.route(ANIMATIONS, lambda route: route.abort())
        page = context.new_page()
        page.goto(url, wait_until="load", timeout=120_000)
        return page.evaluate("window.chain3dofReady")
    finally:
        context.close()


def measure(pages, rounds=ROUNDS):
    """{(page, with animations): [ready ms per round]} for ``pages`` of the built site, taken
    in turn."""
    from playwright.sync_api import sync_playwright

    server = _Server(("127.0.0.1", 0), functools.partial(QuietHandler, directory=str(SITE)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_port}/"
    times = {(name, animations): [] for name in pages for animations in (True, False)}
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
            for name in pages:               # one untimed visit each: the disk cache is warm
                ready_time(browser, base + name)
            for _ in range(rounds):
                for name, animations in times:
                    times[name, animations].append(ready_time(browser, base + name, animations))
            browser.close()
    finally:
        server.shutdown()
    return times


def main():
    pages = content_pages()
    if not all((SITE / name).is_file() for name in pages):
        print(f"no built book at {SITE}: run `make book` first", file=sys.stderr)
        return 2
    times = measure(pages)
    medians = {name: statistics.median(times[name, True]) for name in pages}
    lightest = min(medians, key=medians.get)
    size = lambda name: (SITE / name).stat().st_size / 1024
    print(f"\npages: ready to read, median of {ROUNDS} interleaved rounds, each a first visit "
          f"(1280 x 900, headless Chromium)")
    print(f"   {'page':30s} {'ready':>8s} {'range':>15s} {'no 3-D frames':>14s} {'HTML':>8s}")
    for name in pages:
        runs = times[name, True]
        print(f"   {name:30s} {medians[name]:6.0f} ms {min(runs):6.0f}-{max(runs):<6.0f} ms "
              f"{statistics.median(times[name, False]):11.0f} ms {size(name):6.0f} kB")
    print(f"   lightest: {lightest}")
    print("\nfigure                                                        ratio  target  verdict")
    missed = 0
    for name in pages:
        ratio = medians[name] / medians[lightest]
        said = "pass" if ratio <= TARGET else "FAIL"
        missed += said == "FAIL"
        figure = f"page ready: {name} / lightest"
        print(f"{figure:60s} {ratio:6.2f}  {'<= ' + str(TARGET):>6s}  {said}")
    print(f"\n{missed} page target(s) missed (load average {os.getloadavg()[0]:.1f})")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
