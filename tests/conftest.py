"""Shared fixtures: the CLI run as a user runs it, and a real headless Chromium."""

import os
import shutil
import subprocess
import sys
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
