"""Shared fixtures: the CLI run as a user runs it, a real headless Chromium, and the built
book served from localhost."""

import contextlib
import functools
import http.server
import os
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu",
                 "--disable-background-networking", "--enable-unsafe-swiftshader",
                 "--disable-component-update", "--no-first-run", "--disable-sync"]


def run_cli(*args, input=None):
    """Run the installed ``chain3dof`` console script; returns the CompletedProcess."""
    exe = Path(sys.executable).with_name("chain3dof")
    return subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True,
                          input=input, timeout=120)


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture(scope="session")
def browser():
    """A headless Debian Chromium driven by playwright (no browser download)."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@contextlib.contextmanager
def serving(folder):
    """Serve ``folder`` over HTTP on localhost (as a reader's web server would); yields the
    base URL, ending in ``/``."""
    handler = functools.partial(_QuietHandler, directory=str(folder))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}/"
    finally:
        server.shutdown()


@pytest.fixture(scope="session")
def site():
    """Build the book (jupyter-cache and Sphinx skip what has not changed) and serve it.
    Shared by the book's page checks and the animations' checks (tests/test_book.py,
    tests/test_animation.py)."""
    build = subprocess.run(["make", "-s", "book"], cwd=ROOT, capture_output=True, text=True,
                           timeout=900)
    assert build.returncode == 0, f"make book failed:\n{build.stdout[-4000:]}\n{build.stderr[-4000:]}"
    with serving(ROOT / "_build" / "html") as url:
        yield url
