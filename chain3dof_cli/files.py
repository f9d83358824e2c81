"""Reading the user's files within bounds, and writing outputs so that a failure leaves no
half-written file.

Every reader here takes only regular files (a FIFO or ``/dev/zero`` would block or never end),
reads at most a stated number of bytes, decodes UTF-8 (a byte-order mark is dropped), and
bounds the structure it parses: nesting depth and the digits of an integer.  Every failure is
a :class:`FileError` whose one line names the file.

Every writer writes to a temporary file in the destination's folder and renames it into place
(:func:`atomic_write`): on a full disk, an interrupt or any error the old file is left as it
was and no partial file is left beside it.

This module imports only the standard library at load time, so the terminal query can read an
arm file without importing numpy.
"""

import contextlib
import os
import stat
import sys
import tempfile

from .errors import NUMBER_CHARACTERS, UserError, expected_number, plain, read_float

#: Default bounds; a reader may pass tighter or looser ones for its kind of file.
KIB, MIB = 1024, 1024 * 1024
MAX_SMALL_FILE = 1 * MIB    # a student's answers, an assignment (an arm file: 64 KiB)
MAX_TABLE_FILE = 256 * MIB  # a CSV of states or a trajectory (some 3 million rows)
MAX_DEPTH = 20              # nesting of tables, arrays, JSON objects
MAX_DIGITS = 40             # digits of one integer (a float64 carries 17)


class FileError(UserError):
    """A file that cannot be read or written as asked (one line naming the file); a
    :class:`~chain3dof_cli.errors.UserError`, so the CLI prints it and exits with status 2.

    >>> read_text("/nonexistent/arm.toml", "arm file")
    Traceback (most recent call last):
    ...
    chain3dof_cli.files.FileError: arm file not found: /nonexistent/arm.toml
    """


def read_bytes(path, what, limit=MAX_SMALL_FILE):
    """The bytes of regular file ``path``, at most ``limit`` of them; ``what`` names the file
    in messages ("arm file", "states file").

    >>> import tempfile, os
    >>> folder = tempfile.mkdtemp()
    >>> read_bytes(folder, "arm file")
    Traceback (most recent call last):
    ...
    chain3dof_cli.files.FileError: arm file ... is a folder, not a file
    """
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise FileError(f"{what} not found: {path}") from None
    except OSError as error:
        raise FileError(f"cannot read {what} {path}: {error.strerror}") from None
    if stat.S_ISDIR(info.st_mode):
        raise FileError(f"{what} {path} is a folder, not a file")
    if not stat.S_ISREG(info.st_mode):
        raise FileError(f"{what} {path} is not a regular file (a device, pipe or socket)")
    if info.st_size > limit:
        raise FileError(f"{what} {path} is too large: {info.st_size} bytes, "
                        f"at most {limit} are read")
    try:
        with open(path, "rb") as handle:
            data = handle.read(limit + 1)
    except OSError as error:
        raise FileError(f"cannot read {what} {path}: {error.strerror}") from None
    if len(data) > limit:
        raise FileError(f"{what} {path} is too large: more than {limit} bytes")
    return data


def decode(data, path, what):
    """``data`` as UTF-8 text, a leading byte-order mark dropped.

    >>> decode(b"\\xef\\xbb\\xbfm2 = 3.0", "arm.toml", "arm file")
    'm2 = 3.0'
    >>> decode(b"m2 = \\xb3", "arm.toml", "arm file")
    Traceback (most recent call last):
    ...
    chain3dof_cli.files.FileError: arm file arm.toml is not UTF-8 text (byte 5 is 0xb3)
    """
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise FileError(f"{what} {path} is not UTF-8 text (byte {error.start} is "
                        f"0x{data[error.start]:02x})") from None


def read_text(path, what, limit=MAX_SMALL_FILE):
    """The text of regular file ``path`` (UTF-8, at most ``limit`` bytes).

    >>> import tempfile, pathlib
    >>> arm = pathlib.Path(tempfile.mkdtemp()) / "arm.toml"
    >>> _ = arm.write_text("m2 = 3.0  # kg\\n")
    >>> read_text(arm, "arm file")
    'm2 = 3.0  # kg\\n'
    >>> read_text(arm, "arm file", limit=4)   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    chain3dof_cli.files.FileError: arm file .../arm.toml is too large: 15 bytes, at most 4 are read
    """
    return decode(read_bytes(path, what, limit), path, what)


def check_structure(data, path, what, depth=MAX_DEPTH, digits=MAX_DIGITS):
    """Refuse parsed data nested deeper than ``depth`` or holding an integer of more than
    ``digits`` digits.

    >>> check_structure({"a": [[1]]}, "x.toml", "arm file", depth=2)
    Traceback (most recent call last):
    ...
    chain3dof_cli.files.FileError: arm file x.toml is nested too deeply (more than 2 levels)
    """
    stack = [(data, 0)]
    while stack:
        item, level = stack.pop()
        if isinstance(item, (dict, list)):
            if level >= depth:
                raise FileError(f"{what} {path} is nested too deeply (more than {depth} levels)")
            children = item.values() if isinstance(item, dict) else item
            stack.extend((child, level + 1) for child in children)
        elif isinstance(item, int) and not isinstance(item, bool):
            # compared by size, not by str(), which itself refuses very long integers
            if abs(item).bit_length() > digits * 3.33:
                raise FileError(f"{what} {path} holds an integer of more than {digits} digits")
    return data


def nesting(text, opening="[{", closing="]}"):
    """An upper bound on the bracket nesting of ``text``, read before any parser recurses.

    >>> nesting('{"a": [[1], {"b": 2}]}'), nesting("-(a*(b+c))", "(", ")")
    (3, 2)
    """
    deepest = level = 0
    for char in text:
        if char in opening:
            level += 1
            deepest = max(deepest, level)
        elif char in closing:
            level = max(level - 1, 0)
    return deepest


def load_toml(path, what, limit=MAX_SMALL_FILE, depth=MAX_DEPTH, max_lines=10_000):
    """The TOML table of file ``path``, read within bounds (size, lines, depth, digits).

    >>> import tempfile, pathlib
    >>> arm = pathlib.Path(tempfile.mkdtemp()) / "arm.toml"
    >>> _ = arm.write_text("m2 = 3.0\\n")
    >>> load_toml(arm, "arm file")
    {'m2': 3.0}
    """
    try:
        import tomllib
    except ModuleNotFoundError:  # Python 3.10
        import tomli as tomllib
    text = read_text(path, what, limit)
    if text.count("\n") > max_lines:
        raise FileError(f"{what} {path} is too long: more than {max_lines} lines")
    return _parsed(text, tomllib.loads, tomllib.TOMLDecodeError, "TOML", path, what, depth)


def _parsed(text, parse, invalid, language, path, what, depth):
    """``parse(text)`` within bounds: the nesting counted before the parser can recurse, its
    own errors (``invalid``) and its giving up each one line, the result's depth and digits
    checked after."""
    if nesting(text) > depth:
        raise FileError(f"{what} {path} is nested too deeply (more than {depth} levels)")
    try:
        data = parse(text)
    except invalid as error:
        raise FileError(f"{what} {path} is not valid {language}: {error}") from None
    except (ValueError, RecursionError, MemoryError) as error:
        raise _unreadable(path, what, error) from None
    return check_structure(data, path, what, depth)


def _unreadable(path, what, error):
    """The one line for a parser that gave up: too many digits is said in our words."""
    if "integer string conversion" in str(error):
        return FileError(f"{what} {path} holds an integer of more than {MAX_DIGITS} digits")
    return FileError(f"{what} {path} cannot be read: {error}")


def load_json(path, what, limit=MAX_SMALL_FILE, depth=MAX_DEPTH):
    """The JSON value of file ``path``, read within bounds (size, depth, digits).

    >>> import tempfile, pathlib
    >>> answers = pathlib.Path(tempfile.mkdtemp()) / "answers.json"
    >>> _ = answers.write_text('{"tau2": "-15.9 N m"}')
    >>> load_json(answers, "answers file")
    {'tau2': '-15.9 N m'}
    >>> _ = answers.write_text("[" * 30 + "]" * 30)
    >>> load_json(answers, "answers file")   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    chain3dof_cli.files.FileError: answers file .../answers.json is nested too deeply (more than 20 levels)
    """
    import json

    return _parsed(read_text(path, what, limit), json.loads, json.JSONDecodeError, "JSON", path,
                   what, depth)


def read_csv_rows(path, what, limit=MAX_TABLE_FILE, progress=None):
    """The non-blank rows of CSV file ``path`` (a list of lists of strings), read a block at
    a time; ``progress(count, total)`` is called after each block of ``count`` of the file's
    ``total`` lines.

    A states file for ``torques --input`` holding the arm straight out (degrees), with a
    blank line that is skipped:

    >>> import tempfile, pathlib
    >>> states = pathlib.Path(tempfile.mkdtemp()) / "states.csv"
    >>> _ = states.write_text("q1,q2,q3\\n0,90,0\\n\\n0,45,-30\\n")
    >>> read_csv_rows(states, "states file")
    [['q1', 'q2', 'q3'], ['0', '90', '0'], ['0', '45', '-30']]
    """
    import csv
    import io
    import itertools

    text = read_text(path, what, limit)
    total = text.count("\n") + 1
    reader = csv.reader(io.StringIO(text, newline=""))
    rows = []
    try:
        while block := list(itertools.islice(reader, TABLE_BLOCK)):
            rows.extend(row for row in block if any(cell.strip() for cell in row))
            if progress is not None:
                progress(len(block), total)
    except csv.Error as error:
        raise FileError(f"cannot read {what} {path}: {error}") from None
    return rows


def number_table(rows, index, names, path, first_line):
    """A ``(len(rows), len(names))`` float array of the cells ``row[index[k]]``, each a finite
    number in ASCII decimal or scientific notation (:func:`~chain3dof_cli.errors.read_float`);
    a bad cell or a short row is a :class:`FileError` naming ``path``, its line (the rows
    start at line ``first_line``) and its column ``names[k]``.  The rows are converted a block
    at a time, one cell at a time only to name a bad one.

    >>> number_table([["1", "2.5"]], [1, 0], ["b", "a"], "x.csv", 2).tolist()
    [[2.5, 1.0]]
    >>> number_table([["1", "nan"]], [1], ["b"], "x.csv", 2)
    Traceback (most recent call last):
    ...
    chain3dof_cli.files.FileError: x.csv, line 2: b is not finite: 'nan'
    >>> number_table([["1", "1_0"]], [1], ["b"], "x.csv", 2)
    Traceback (most recent call last):
    ...
    chain3dof_cli.files.FileError: x.csv, line 2: b is not a number: '1_0'
    """
    import operator

    import numpy as np

    table = np.empty((len(rows), len(names)))
    pick = operator.itemgetter(*index) if len(index) > 1 else (lambda row: (row[index[0]],))
    for start in range(0, len(rows), TABLE_BLOCK):
        block = rows[start:start + TABLE_BLOCK]
        try:
            cells = [pick(row) for row in block]
            values = np.array(cells, dtype=np.float64).reshape(len(block), len(names))
            strict = NUMBER_CHARACTERS.issuperset("".join(cell for row in cells for cell in row))
        except (IndexError, ValueError):
            values, strict = None, False
        if not strict or not np.isfinite(values).all():
            _refuse_block(block, index, names, path, first_line + start)
        table[start:start + len(block)] = values
    return table


#: Rows converted (and written) at a time by :func:`number_table` (and :func:`write_table`).
TABLE_BLOCK = 65536


def _refuse_block(rows, index, names, path, first_line):
    """The error for the first bad cell of ``rows``, found one cell at a time."""
    import math

    for n, row in enumerate(rows):
        where = f"{path}, line {n + first_line}"
        if len(row) <= max(index):
            raise FileError(f"{where}: expected {max(index) + 1} values, found {len(row)}")
        for k, column in enumerate(index):
            value = read_float(row[column])
            if value is None or not math.isfinite(value):
                wrong = "finite" if expected_number(row[column]) != "a number" else "a number"
                raise FileError(f"{where}: {names[k]} is not {wrong}: {plain(row[column])}")
    raise AssertionError("a block was refused but every cell is a finite number")


#: The most of a .npy header read (numpy.load's own default bound).
MAX_NPY_HEADER = 10_000


def load_npy_table(path, what, names, limit=MAX_TABLE_FILE):
    """A ``(N, len(names))`` float64 array from the ``.npy`` file ``path``: what
    ``numpy.load(path, allow_pickle=False)`` gives, with every part of the file checked first,
    each fault a :class:`FileError` of one line.  The file must be regular and within
    ``limit`` bytes, its header within :data:`MAX_NPY_HEADER`; it must hold a C-ordered 2-D
    array of real numbers (floats, or integers, read as float64) with one column per name and
    at least one row, exactly as many bytes as its header says, and every value finite (the
    first that is not is named by row and column).

    >>> import numpy as np, tempfile, pathlib
    >>> target = pathlib.Path(tempfile.mkdtemp()) / "s.npy"
    >>> np.save(target, np.array([[1.0, 2.5]]))
    >>> load_npy_table(target, "states file", ["a", "b"]).tolist()
    [[1.0, 2.5]]
    >>> np.save(target, np.array([[1.0, 2.5], [np.nan, 0.0]]))
    >>> load_npy_table(target, "states file", ["a", "b"])   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    chain3dof_cli.files.FileError: states file ...s.npy, row 2: a is not finite: nan
    """
    import io

    import numpy as np

    data = read_bytes(path, what, limit)
    handle = io.BytesIO(data)
    shape, fortran, dtype = _npy_header(handle, path, what)
    where = f"{what} {path}"
    if dtype.hasobject:
        raise FileError(f"{where} holds Python objects (an object array); only numbers are "
                        f"read, never pickles")
    if dtype.fields is not None or dtype.kind not in "fiu":
        raise FileError(f"{where} holds {dtype} values, not real numbers (float64 expected)")
    if fortran and len(shape) > 1:
        raise FileError(f"{where} is in Fortran order; save it C-ordered "
                        f"(numpy.save(path, numpy.ascontiguousarray(table)))")
    if len(shape) != 2 or shape[1] != len(names):
        raise FileError(f"{where} holds an array of shape {tuple(shape)}; expected "
                        f"(N, {len(names)}), the columns {' '.join(names)} in order")
    if shape[0] == 0:
        raise FileError(f"{where} has no rows (shape {tuple(shape)})")
    expected, held = shape[0] * shape[1] * dtype.itemsize, len(data) - handle.tell()
    if held != expected:
        raise FileError(f"{where} is {'truncated' if held < expected else 'too long'}: its "
                        f"header says {shape[0]} x {shape[1]} {dtype} ({expected} bytes of "
                        f"data), it holds {held}")
    table = np.frombuffer(data, dtype, shape[0] * shape[1], handle.tell()).reshape(shape)
    table = table.astype(np.float64)
    bad = np.argwhere(~np.isfinite(table))
    if len(bad):
        row, column = bad[0]
        raise FileError(f"{where}, row {row + 1}: {names[column]} is not finite: "
                        f"{plain(float(table[row, column]))}")
    return table


def _npy_header(handle, path, what):
    """(shape, fortran_order, dtype) of the .npy file open in ``handle``, within bounds."""
    from numpy.lib import format as npy

    try:
        major, _minor = npy.read_magic(handle)
        read = {1: npy.read_array_header_1_0, 2: npy.read_array_header_2_0}.get(major)
        if read is None:
            raise ValueError(f"version {major} of the .npy format is not read")
        return read(handle, max_header_size=MAX_NPY_HEADER)
    except (ValueError, EOFError, SyntaxError, TypeError) as error:
        reason = str(error).splitlines()[0] if str(error) else type(error).__name__
        if "is large" in reason:
            reason = f"its header is longer than {MAX_NPY_HEADER} bytes"
        raise FileError(f"{what} {path} is not a .npy file numpy can read safely: "
                        f"{reason[:120]}") from None


def write_npy(path, table, what="output"):
    """Write a float64 table as a ``.npy`` file (``numpy.save``, no pickles), atomically.

    >>> import numpy as np, tempfile, pathlib
    >>> target = pathlib.Path(tempfile.mkdtemp()) / "t.npy"
    >>> write_npy(target, np.array([[0.1, 2.0]]))
    >>> np.load(target, allow_pickle=False).tolist()
    [[0.1, 2.0]]
    """
    import numpy as np

    with atomic_write(path, what, mode="wb") as handle:
        np.save(handle, np.ascontiguousarray(table, dtype=np.float64), allow_pickle=False)


@contextlib.contextmanager
def atomic_write(path, what="output", mode="w", encoding="utf-8", newline=None):
    """A file handle whose contents replace ``path`` only when the ``with`` block ends
    without error; otherwise the old file (if any) is left as it was and the temporary file
    is removed.  ``path`` may be ``"-"`` or ``None`` for standard output.  A symbolic link is
    kept (its target is replaced) and an old file's permissions are kept.  A destination that
    is a stream, not a file (``/dev/null``, ``/dev/stdout``, a FIFO), is written to directly:
    it cannot be replaced, and must not be (as root, replacing ``/dev/null`` would break it).

    >>> import tempfile, pathlib
    >>> target = pathlib.Path(tempfile.mkdtemp()) / "out.csv"
    >>> with atomic_write(target) as handle:
    ...     _ = handle.write("a,b\\n")
    >>> target.read_text()
    'a,b\\n'
    """
    if path is None or str(path) == "-":
        yield sys.stdout
        return
    shown = path = os.fspath(path)
    kwargs = {} if "b" in mode else {"encoding": encoding, "newline": newline}
    old = _destination(path, what)
    if old is not None and not stat.S_ISREG(old.st_mode):
        with _writing(path, what), open(path, mode, **kwargs) as handle:
            yield handle
        return
    path = os.path.realpath(path)
    try:
        descriptor, temporary = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.",
                                                 suffix=".part", dir=os.path.dirname(path))
    except OSError as error:
        raise FileError(f"cannot write {what} {shown}: {error.strerror}") from None
    try:
        with _writing(shown, what):
            with os.fdopen(descriptor, mode, **kwargs) as handle:
                yield handle
                handle.flush()
                os.fsync(handle.fileno())
            os.chmod(temporary, stat.S_IMODE(old.st_mode) if old else 0o666 & ~_umask())
            os.replace(temporary, path)
    except BaseException:
        _remove(temporary)
        raise


def _destination(path, what):
    """``os.stat`` of an existing destination (``None`` if there is none); a folder is an
    error."""
    try:
        info = os.stat(path)
    except FileNotFoundError:
        return None
    except OSError as error:
        raise FileError(f"cannot write {what} {path}: {error.strerror}") from None
    if stat.S_ISDIR(info.st_mode):
        raise FileError(f"cannot write {what} {path}: it is a folder")
    return info


@contextlib.contextmanager
def _writing(path, what):
    """An ``OSError`` while writing ``path`` as the one line naming it."""
    try:
        yield
    except OSError as error:
        raise FileError(f"cannot write {what} {path}: {error.strerror or error}") from None


def write_text(path, text, what="output"):
    """Write ``text`` to ``path`` atomically (see :func:`atomic_write`).

    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> write_text(folder / "arm.toml", "m3 = 1.0\\n", "arm file")
    >>> (folder / "arm.toml").read_text(), sorted(p.name for p in folder.iterdir())
    ('m3 = 1.0\\n', ['arm.toml'])
    >>> write_text(folder, "m3 = 1.0\\n", "arm file")   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    chain3dof_cli.files.FileError: cannot write arm file ...: it is a folder
    """
    with atomic_write(path, what) as handle:
        handle.write(text)


def write_table(path, table, columns, what="output", progress=None, comment=None):
    """Write a float table as CSV with a header row, every value to full precision (17
    significant digits, so reading it back gives the same float64), atomically; a ``comment``
    (one line, such as what the file is and its units) goes first, after ``# ``; a block of
    rows at a time, calling ``progress(count, total)`` after each block of ``count`` rows.

    >>> import numpy as np, tempfile, pathlib
    >>> target = pathlib.Path(tempfile.mkdtemp()) / "t.csv"
    >>> write_table(target, np.array([[0.1, 2.0]]), ["a", "b"])
    >>> target.read_text()
    'a,b\\n0.10000000000000001,2\\n'
    """
    rows = _row_writer()
    with atomic_write(path, what, newline="") as handle:
        if comment is not None:
            handle.write(f"# {comment}\n")
        handle.write(",".join(columns) + "\n")
        for start in range(0, len(table), TABLE_BLOCK):
            block = table[start:start + TABLE_BLOCK]
            rows(handle, block)
            if progress is not None:
                progress(len(block), len(table))


def _row_writer():
    """``write(handle, block)``: a block of a float table's rows as CSV, each value as
    ``'%.17g'`` formats it; through the compiled kernel's formatter (Python's own conversion,
    in C: several times faster) when it is built, else ``numpy.savetxt`` (the same bytes).

    >>> import io, numpy as np
    >>> out = io.StringIO()
    >>> _row_writer()(out, np.array([[0.1, -0.0, float("nan")], [1e300, -float("inf"), 5e-324]]))
    >>> out.getvalue()
    '0.10000000000000001,-0,nan\\n1.0000000000000001e+300,-inf,4.9406564584124654e-324\\n'
    """
    import numpy as np

    try:
        from .kernels._compiled import format_rows
    except ImportError:
        return lambda handle, block: np.savetxt(handle, block, delimiter=",", fmt="%.17g")

    def write(handle, block):
        block = np.ascontiguousarray(block, dtype=np.float64)
        if block.ndim == 1:          # as numpy.savetxt: one column
            block = block[:, None]
        if block.size:
            handle.write(format_rows(block, block.shape[1]))

    return write


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _remove(path):
    with contextlib.suppress(OSError):
        os.remove(path)
