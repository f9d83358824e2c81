"""The book's rebuilds, for the issue "Fast where people wait" (``make bench``).

In a temporary copy of the repository (its tracked files, with the repository's own .venv and
node_modules), ``make book`` three times:

1. a full build from nothing (the build alone: the installs are already in .venv);
2. after retitling one exercise of chapter 5 (``exercises/ch05-link2.toml``): target <= 15 s,
   and exactly one notebook executed (chapter 5's);
3. after adding a sentence to one chapter's prose (``book/column.md``): target <= 15 s, and no
   notebook executed (its code cells did not change);
4. after adding a comment to a code cell of the slowest chapter to execute (``book/offsets.md``,
   which derives the model with offsets and without): target <= 15 s, and exactly that
   chapter's notebook executed.

Each build also reports how many pages Sphinx read and wrote (a numbered toctree must not make
it rewrite every page).

The copy's bank is read through ``$CHAIN3DOF_EXERCISES`` (the .venv's editable install points
at the repository's own package).  It prints each figure, its target and a verdict, in the
table of bench/bench.py, and exits with status 1 when a target is missed.  It lives outside
``tests/`` because it times things; tests/test_book_cache.py checks the mechanism untimed.
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXERCISE_FILE = "exercises/ch05-link2.toml"
CHAPTER_FILE = "book/column.md"
CODE_FILE = "book/offsets.md"
REBUILD_TARGET = 15.0


def retitle(path, title="A title edited for the rebuild"):
    """Change the first exercise's title in a bank file, as an author would."""
    text = path.read_text(encoding="utf-8")
    path.write_text(re.sub(r'(?m)^(\[\[exercise\]\]\n(?:.*\n)*?)title = ".*"',
                           rf'\1title = "{title}"', text, count=1), encoding="utf-8")


def add_prose(path, sentence="A sentence added for the rebuild."):
    """Add a paragraph at the end of a chapter."""
    with open(path, "a", encoding="utf-8") as handle:
        handle.write(f"\n{sentence}\n")


def add_code(path, line="# a line added for the rebuild"):
    """Add a comment at the end of a chapter's first code cell (its code text changes)."""
    text = path.read_text(encoding="utf-8")
    path.write_text(re.sub(r"(?ms)^(```\{code-cell\}.*?\n)(```[ \t]*$)", rf"\1{line}\n\2",
                           text, count=1), encoding="utf-8")


def copy_repository(target):
    """The tracked files of the repository, with their times, and its node_modules."""
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                            check=True).stdout.decode().split("\0")
    for name in filter(None, listed):
        source = ROOT / name
        if source.is_file():
            (target / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target / name)
    (target / "node_modules").symlink_to(ROOT / "node_modules")


def make_book(copy):
    """Run ``make book`` in the copy with the repository's .venv (never reinstalled: ``-o``);
    (seconds, notebooks executed, the "updating environment" line, pages written)."""
    venv = ROOT / ".venv"
    command = ["make", "-s", "-C", str(copy), f"VENV={venv}", "-o", f"{venv}/.installed",
               "-o", "node_modules/.package-lock.json", "book"]
    env = {**os.environ, "CHAIN3DOF_EXERCISES": str(copy / "exercises")}
    start = time.perf_counter()
    done = subprocess.run(command, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if done.returncode:
        raise SystemExit(f"bench: make book failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    log = re.sub(r"\x1b\[[0-9;]*m", "", done.stdout)
    executed = [Path(p).stem for p in re.findall(r"^(\S+): Executing notebook", log, re.M)]
    updating = re.search(r"updating environment: (.*)", log)
    written = len(re.findall(r"^writing output\.\.\. \[\s*\d+%\] \S+", log, re.M))
    return seconds, executed, updating[1].strip() if updating else "?", written


def verdict(value, target):
    """"pass", "FAIL" or "report" (no target): a time at most its target, a list of executed
    notebooks equal to it."""
    if target is None:
        return "report"
    return "pass" if (value == target if isinstance(target, list) else value <= target) \
        else "FAIL"


def main():
    print(f"machine: {os.cpu_count()} cores, Python {sys.version.split()[0]}, "
          f"load average {os.getloadavg()[0]:.1f}")
    with tempfile.TemporaryDirectory(prefix="chain3dof-book-") as folder:
        copy = Path(folder)
        copy_repository(copy)
        runs = [("make book from nothing (build only, installs done)", None, None)]
        results = [make_book(copy)]
        retitle(copy / EXERCISE_FILE)
        runs.append(("make book after one exercise retitled", REBUILD_TARGET,
                     ["second-link"]))
        results.append(make_book(copy))
        add_prose(copy / CHAPTER_FILE)
        runs.append(("make book after one chapter's prose edited", REBUILD_TARGET, []))
        results.append(make_book(copy))
        add_code(copy / CODE_FILE)
        runs.append(("make book after a code cell of the slowest chapter edited",
                     REBUILD_TARGET, ["offsets"]))
        results.append(make_book(copy))

    print(f"\nedited in turn: one exercise's title in {EXERCISE_FILE}, a sentence added to "
          f"{CHAPTER_FILE}, a comment added to a code cell of {CODE_FILE}")
    for (label, _t, _e), (seconds, executed, updating, written) in zip(runs, results):
        print(f"   {label}:\n      Sphinx read {updating}; wrote {written} pages; notebooks "
              f"executed: {', '.join(executed) or 'none'} ({len(executed)})")
    print("\nfigure                                                        value  target  verdict")
    missed = 0
    for (label, target, expected), (seconds, executed, *_rest) in zip(runs, results):
        rows = [(f"{label}, s", f"{seconds:6.1f}", verdict(seconds, target),
                 f"<= {target:g}" if target else "-")]
        if expected is not None:
            rows.append((f"   notebooks executed: {', '.join(expected) or 'none'}",
                         f"{len(executed):6d}", verdict(executed, expected), f"== {len(expected)}"))
        for name, value, said, shown in rows:
            missed += said == "FAIL"
            print(f"{name[:60]:60s} {value}  {shown:>6s}  {said}")
    print(f"\n{missed} target(s) missed (load average {os.getloadavg()[0]:.1f})")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
