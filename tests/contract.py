"""The terminal's contract under hostile input, as the tests check it (shared by
tests/test_cli.py, tests/test_hostile.py and tests/test_fuzz.py).

Every run either succeeds with finite numbers or fails with one error line on stderr
(``chain3dof: error: ...``), which a usage error follows with click's hint line; the exit
statuses are those :mod:`chain3dof_cli.cli.main` lists.  :func:`run` runs the CLI in-process,
which is what lets a fuzz test try thousands of inputs in seconds.
"""

import contextlib
import io
import math
import re
from dataclasses import dataclass

from chain3dof_cli.cli.main import main

#: 0 done, 1 a wrong answer (check), 2 a user error, 3 check could not decide, 130 Ctrl-C,
#: 141 stdout closed early (chain3dof_cli.cli.main lists them).
EXIT_CODES = {0, 1, 2, 3, 130, 141}
HINT = re.compile(r"Try 'chain3dof( [\w-]+)* --help' for help\.")
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:nan|inf(?:inity)?)(?![\w])", re.IGNORECASE)


@dataclass
class Result:
    returncode: int
    stdout: str
    stderr: str


def run(*argv):
    """``chain3dof ARGV`` run in this process: its exit status, stdout and stderr."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main([str(a) for a in argv])
    return Result(status, out.getvalue(), err.getvalue())


def error_line(result):
    """The one error line of a failed run (a usage error may add click's hint line)."""
    assert result.returncode == 2, (result.returncode, result.stdout, result.stderr)
    lines = result.stderr.strip("\n").splitlines()
    assert 1 <= len(lines) <= 2, result.stderr
    assert lines[0].startswith("chain3dof: error: "), result.stderr
    if len(lines) == 2:
        assert HINT.fullmatch(lines[1]), result.stderr
    assert "Traceback" not in result.stderr, result.stderr
    assert "np.float64" not in result.stderr, f"a number not shown plainly: {result.stderr}"
    return lines[0]


def holds(result):
    """Assert the contract for any run: a known exit status, no traceback, no NaN or
    infinity printed; a failure is one error line (plus the hint)."""
    assert result.returncode in EXIT_CODES, (result.returncode, result.stderr[-2000:])
    assert "Traceback" not in result.stderr + result.stdout, result.stderr[-2000:]
    if result.returncode == 2 and not result.stderr.startswith("Usage:"):
        error_line(result)
    if result.returncode in (0, 1):
        assert not NUMBER.search(result.stdout), result.stdout[:2000]
    return result


def finite_numbers(text):
    """Every number in ``text`` as a float (for checks that they are all finite)."""
    return [float(x) for x in re.findall(r"[-+]?\d+\.?\d*(?:[eE][-+]?\d+)?", text)]


def all_finite(text):
    return all(math.isfinite(x) for x in finite_numbers(text))
