"""The book's rebuilds, for the issue "Fast where people wait" (``make bench``).

In a temporary copy of the repository (its tracked files, with the repository's own .venv and
node_modules), ``make book`` three times:

1. a full build from nothing (the build alone: the installs are already in .venv);
2. after retitling one exercise of chapter 5 (``exercises/ch05-link2.toml``): target <= 15 s,
   and exactly one notebook executed (chapter 5's);
3. after adding a sentence to one chapter's prose (``book/column.md``): target <= 15 s, and no
   notebook executed (its code cells did not change).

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
    (seconds, notebooks executed, the "updating environment" line)."""
    venv = ROOT / ".venv"
    command = ["make", "-s", "-C", str(copy), f"VENV={venv}", "-o", f"{venv}/.installed",
               "-o", "node_modules/.package-lock.json", "book"]
    env = {**os.environ, "CHAIN3DOF_EXERCISES": str(copy / "exercises")}
    start = time.perf_counter()
    done = subprocess.run(command, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if done.returncode:
        raise SystemExit(f"bench: make book failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    executed = [Path(p).stem for p in re.findall(r"^(\S+): Executing notebook", done.stdout, re.M)]
    updating = re.search(r"updating environment: (.*)", re.sub(r"\x1b\[[0-9;]*m", "", done.stdout))
    return seconds, executed, updating[1].strip() if updating else "?"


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

    print(f"\nedited: one exercise's title in {EXERCISE_FILE}, then a sentence added to "
          f"{CHAPTER_FILE}")
    print("build                                                   Sphinx read; notebooks run")
    for (label, _t, _e), (seconds, executed, updating) in zip(runs, results):
        print(f"   {label:52s} {updating}; {', '.join(executed) or 'none'} "
              f"({len(executed)})")
    print("\nfigure                                                        value  target  verdict")
    missed = 0
    for (label, target, expected), (seconds, executed, _u) in zip(runs, results):
        rows = [(f"{label}, s", seconds, target, f"<= {target:g}" if target else "-")]
        if expected is not None:
            rows.append((f"   notebooks executed: {', '.join(expected) or 'none'}",
                         len(executed), expected, f"== {len(expected)}"))
        for name, value, bound, shown in rows:
            said = verdict(executed if isinstance(bound, list) else value, bound)
            missed += said == "FAIL"
            print(f"{name[:60]:60s} {value:6.1f}  {shown:>6s}  {said}")
    print(f"\n{missed} target(s) missed (load average {os.getloadavg()[0]:.1f})")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
