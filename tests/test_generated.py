"""The generated kernel is what the derivation says, and the committed file is not stale."""

import numpy as np
import pytest
import sympy as sp

from chain3dof_cli.kernels import codegen
from chain3dof_cli.symbolic import kinematics as kin
from chain3dof_cli.symbolic.derivation import derive
from chain3dof_cli.numerics import joint_torques, mass_matrix
from chain3dof_cli.torques import state_torques
from random_arms import random_arm, random_states


def test_committed_kernel_is_regenerated_source():
    committed = codegen.TARGET.read_text()
    assert committed == codegen.source(), (
        "chain3dof_cli/kernels/generated.py is stale: run `make generate` and commit it")


def test_committed_c_kernel_is_regenerated_source():
    assert codegen.C_TARGET.read_text() == codegen.c_source(), (
        "chain3dof_cli/kernels/generated.c is stale: run `make generate` and commit it")


def test_committed_js_kernel_is_regenerated_source():
    """The book's kernel (window.chain3dof); tests/test_explorer.py runs it in Chromium."""
    assert codegen.JS_TARGET.read_text() == codegen.js_source(), (
        "chain3dof_cli/kernels/generated.js is stale: run `make generate` and commit it")


@pytest.fixture(scope="module")
def derived():
    """The un-simplified derived torques T_i and inertia I_ij as numpy functions of
    (q, qd, qdd, parameters, gravity)."""
    d = derive()
    args = [*kin.theta, *kin.theta_dot, *kin.theta_ddot, *kin.parameter_symbols.values(),
            *kin.gravity_vector]
    torques = sp.lambdify(args, list(d.torques), "math")
    inertia = sp.lambdify(args, [list(row) for row in d.assembled.inertia], "math")

    def call(f, arm, q, qd, qdd):
        params = [getattr(arm, name) for name in kin.parameter_symbols]
        return np.array(f(*q, *qd, *qdd, *params, *arm.gravity))

    return (lambda *a: call(torques, *a)), (lambda *a: call(inertia, *a))


def test_kernel_equals_the_derivation(derived):
    torques, inertia = derived
    rng = np.random.default_rng(78)
    for _ in range(6):
        arm = random_arm(rng)
        q, qd, qdd = random_states(rng, 25)
        M = mass_matrix(arm, q)
        batch = joint_torques(arm, q, qd, qdd).total   # the same outputs as weighted monomials
        for n in range(len(q)):
            state = (tuple(q[n]), tuple(qd[n]), tuple(qdd[n]))
            expected = torques(arm, *state)
            for got in (state_torques(arm, *state).total, batch[n]):
                np.testing.assert_allclose(got, expected, rtol=1e-11,
                                           atol=1e-11 * max(1.0, np.max(np.abs(expected))))
            np.testing.assert_allclose(M[n], inertia(arm, *state), rtol=1e-11, atol=1e-12)



def test_labels_and_palette_name_every_row_of_the_kernel():
    """Each term and body the kernel returns has one label and one colour, and no term shares
    a colour with a body (so green, say, means one thing in every chart and the 3-D scene)."""
    from chain3dof_cli.kernels import generated as kernel
    from chain3dof_cli import labels

    assert list(labels.TERM_LABELS) == list(labels.TERM_COLOURS) == list(kernel.TERMS)
    assert list(labels.BODY_LABELS) == list(labels.BODY_COLOURS) == list(kernel.BODIES)
    assert list(kernel.ROWS) == [*kernel.TERMS, *kernel.BODIES]
    colours = [*labels.TERM_COLOURS.values(), labels.TOTAL_COLOUR,
               *labels.BODY_COLOURS.values()]
    assert len(set(colours)) == len(colours)


def test_committed_equations_are_regenerated():
    """``chain3dof equations`` prints from equations.json: it must be what the derivation gives."""
    from chain3dof_cli.kernels import equations

    assert equations.TARGET.read_text(encoding="utf-8") == equations.source(), (
        "chain3dof_cli/kernels/equations.json is stale: run `make generate` and commit it")


def test_equations_command_prints_the_live_rendering_for_every_option():
    """Byte for byte what render_equations computes live, for every combination of options,
    through the CLI as a user runs it."""
    from click.testing import CliRunner

    from chain3dof_cli.cli.main import cli
    from chain3dof_cli.cli.report import render_equations
    from chain3dof_cli.kernels.equations import OPTIONS

    runner = CliRunner()
    for offsets, loads, bodies, fmt in OPTIONS:
        args = ["equations", "--device", "offsets" if offsets else "no-offsets",
                "--format", fmt, *(["--loads"] if loads else []),
                *(["--bodies"] if bodies else [])]
        done = runner.invoke(cli, args, catch_exceptions=False)
        assert done.exit_code == 0, args
        assert done.output == render_equations(offsets, loads, bodies, fmt), args


def test_equations_command_imports_no_sympy():
    import subprocess
    import sys

    code = ("import sys; from chain3dof_cli.cli.main import main; main(['equations', "
            "'--device', 'offsets', '--loads']); assert 'sympy' not in sys.modules, 'sympy'")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("# device with offsets, with loads M2 and M3")


def test_committed_expected_answers_are_regenerated():
    """A check reads the expression exercises' answers from answers.json: it must be what the
    derivation gives for the bank as it is."""
    from chain3dof_cli.exercises import answers

    assert answers.TARGET.read_text(encoding="utf-8") == answers.source(), (
        "chain3dof_cli/exercises/answers.json is stale: run `make generate` and commit it")


def test_written_answers_check_as_the_live_derivation_does(monkeypatch):
    """For every expression exercise, the right answer, each known mistake, a multiple, a
    shifted answer and an unrelated one get the same result (status, feedback, hints) from
    the generated answers as from the derivation computed live."""
    from chain3dof_cli.exercises import answers, checking
    from chain3dof_cli.exercises.bank import exercises

    table = answers._table()
    ids = [ex.id for ex in exercises() if ex.kind == "expression"]
    assert ids and set(ids) == set(table)
    tried = []
    for exercise_id in ids:
        entry = table[exercise_id]
        texts = [entry["expected"], *entry["mistakes"], f"2*({entry['expected']})",
                 f"({entry['expected']}) + 1", "1"]
        for text in texts:
            for seed in (None, "s1"):
                fast = checking.evaluate_answer(exercise_id, text, seed)
                with monkeypatch.context() as patch:
                    patch.setattr(checking, "written_instance", lambda ex, seed: None)
                    live = checking.evaluate_answer(exercise_id, text, seed)
                got = (fast.status, fast.feedback, fast.hints, fast.seed)
                assert got == (live.status, live.feedback, live.hints, live.seed), \
                    (exercise_id, text, seed)
                tried.append(fast.status)
    assert {"correct", "wrong"} <= set(tried)


def test_written_answers_are_not_used_for_changed_tables():
    from dataclasses import replace

    from chain3dof_cli.exercises.answers import written_instance
    from chain3dof_cli.exercises.bank import exercise

    ex = exercise("counterbalanced-link2-kinetic-energy")
    assert written_instance(ex, None) is not None
    assert written_instance(replace(ex, answer={**ex.answer, "joint": 2}), None) is None
    assert written_instance(exercise("link2-share-number"), None) is None


def test_expression_check_imports_no_sympy():
    import subprocess
    import sys

    code = ("import sys; from chain3dof_cli.cli.main import main; main(['check', "
            "'counterbalanced-link2-kinetic-energy', "
            "'7*m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/80']); "
            "assert 'sympy' not in sys.modules, 'sympy'")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("✗ your answer is 6/5 times the right one")


def test_compiled_table_writer_gives_numpy_savetxt_bytes(tmp_path):
    """write_table formats through the compiled kernel's format_rows: byte for byte what
    numpy.savetxt with '%.17g' writes, for every kind of double (and column slices)."""
    import io

    from chain3dof_cli.files import write_table
    from chain3dof_cli.kernels import _compiled

    rng = np.random.default_rng(15)
    table = rng.normal(size=(3000, 7)) * 10.0 ** rng.integers(-324, 308, size=(3000, 7))
    table[0] = [np.nan, -np.nan, np.inf, -np.inf, -0.0, 0.0, 5e-324]
    table[1] = [1e16, 123456789012345678.0, 0.5, 1e-5, 1e17, -1e-320, 2.0 ** 1023]
    table[2] = rng.integers(-10 ** 6, 10 ** 6, 7)
    for block in (table, table[::3, 1::2], table[:, 4]):
        expected = io.StringIO()
        np.savetxt(expected, block, delimiter=",", fmt="%.17g")
        ncols = 1 if block.ndim == 1 else block.shape[1]
        assert _compiled.format_rows(np.ascontiguousarray(block), ncols) == expected.getvalue()
    target = tmp_path / "t.csv"
    write_table(target, table, [f"c{i}" for i in range(7)], comment="a test")
    expected = io.StringIO()
    np.savetxt(expected, table, delimiter=",", fmt="%.17g")
    assert target.read_text() == "# a test\nc0,c1,c2,c3,c4,c5,c6\n" + expected.getvalue()
    with pytest.raises(ValueError):
        _compiled.format_rows(np.zeros(5), 2)


# --- the compiled kernel's own sines and cosines -------------------------------------------

def _angles():
    """Angles the batch kernel meets and the ones that try its reduction hardest: random ones
    within a turn and within 1e3 rad, the doubles nearest each multiple of pi/2 up to 1e3 rad
    and their neighbours, +-0, subnormals, and the edge of its range (1e6 rad); then angles
    beyond it (and not finite), which take libm's sincos."""
    import math

    rng = np.random.default_rng(478)
    quarter = np.arange(-640, 641) * (math.pi / 2)
    within = np.concatenate([
        rng.uniform(-4, 4, 50_000), rng.uniform(-1e3, 1e3, 50_000),
        rng.uniform(-1e6, 1e6, 5_000), quarter, np.nextafter(quarter, np.inf),
        np.nextafter(quarter, -np.inf), [0.0, -0.0, 5e-324, -5e-324, 1e-300, 1e-8, -1e-8],
        [1e3, -1e3, 1e6, -1e6, np.nextafter(1e6, 0)]])
    beyond = np.array([np.nextafter(1e6, 2e6), -3e6, 1e20, 1.7e308, np.inf, -np.inf, np.nan])
    return within, beyond


def _ulps(got, expected):
    """|got - expected| in units of the last place of ``expected`` (0 where both are NaN)."""
    both_nan = np.isnan(got) & np.isnan(expected)
    with np.errstate(invalid="ignore"):
        u = np.abs(got - expected) / np.spacing(np.abs(expected))
    return np.where(both_nan, 0.0, u)


def test_compiled_sines_and_cosines_are_within_one_ulp_of_math():
    """The vectorised sin_cos of the batch kernel against math.sin and math.cos (glibc's,
    correctly rounded in practice): at most 1 ulp apart over its range, exact at 0, with
    sin(-0) = -0; beyond 1e6 rad and for inf and NaN the kernel takes libm's values."""
    import math

    from chain3dof_cli.kernels import _compiled

    within, beyond = _angles()
    for angles, most in ((within, 1.0), (beyond, 0.0)):
        sines, cosines = np.empty_like(angles), np.empty_like(angles)
        _compiled.sin_cos(angles, sines, cosines)
        libm = lambda f: np.array([f(x) if math.isfinite(x) else math.nan for x in angles])
        assert _ulps(sines, libm(math.sin)).max() <= most
        assert _ulps(cosines, libm(math.cos)).max() <= most
    sines, cosines = np.empty(2), np.empty(2)
    _compiled.sin_cos(np.array([0.0, -0.0]), sines, cosines)
    assert np.signbit(sines).tolist() == [False, True] and cosines.tolist() == [1.0, 1.0]


def test_compiled_kernel_agrees_with_the_pure_python_one_at_large_angles():
    """Angles of many turns (up to 1e3 rad) and exact multiples of pi/2: the compiled batch,
    read by state or by joint, gives what torques.py gives state by state."""
    import math

    from chain3dof_cli.kernels import _compiled, batch
    from chain3dof_cli.torques import kernel_parameters

    rng = np.random.default_rng(15)
    arm = random_arm(rng)
    q = np.concatenate([rng.uniform(-1e3, 1e3, (300, 3)),
                        rng.integers(-600, 600, (60, 3)) * (math.pi / 2), [[-0.0, -0.0, -0.0]]])
    qd, qdd = rng.normal(0, 3, q.shape), rng.normal(0, 10, q.shape)
    got = joint_torques(arm, q, qd, qdd).total
    by_joint = np.empty((batch.OUTPUTS, len(q)))
    _compiled.torque_batch(*(np.ascontiguousarray(a.T) for a in (q, qd, qdd)),
                           np.array(kernel_parameters(arm)), by_joint)
    assert np.array_equal(by_joint[-3:].T, got)
    for n in range(len(q)):
        expected = state_torques(arm, q[n], qd[n], qdd[n]).total
        assert np.allclose(got[n], expected, rtol=1e-9, atol=1e-9)


def test_compiled_formatter_fast_range_is_printf_exactly():
    """format_rows lays out '%.17g' itself for 1e-6 <= |x| < 1e17 (128-bit integers); at
    every decimal exponent of that range, at the powers of ten and their neighbours, at the
    range's edges and at halfway cases it gives Python's '%.17g' byte for byte."""
    from chain3dof_cli.kernels import _compiled

    rng = np.random.default_rng(17)
    powers = 10.0 ** np.arange(-7, 18)
    x = np.concatenate([
        rng.uniform(-1, 1, 60_000) * 10.0 ** rng.integers(-7, 19, 60_000), powers, -powers,
        np.nextafter(powers, 0), np.nextafter(powers, np.inf),
        rng.integers(0, 2 ** 53, 2000) * 2.0 ** -rng.integers(0, 75, 2000),   # short binaries
        [1e-6, np.nextafter(1e-6, 0), np.nextafter(1e17, 0), 0.1, 0.5, 2.5, 0.125, 2.0 ** 53,
         9.9999999999999995e16, 99999999999999999.0, 0.30000000000000004, 1 / 3]])
    got = _compiled.format_rows(x, 1).splitlines()
    assert got == ["%.17g" % v for v in x]


def test_both_kernels_read_states_by_state_as_by_joint():
    """torque_batch(..., by_state=True) on N x 3 tables gives what the 3 x N rows give, in
    the compiled kernel and in numpy's (the one joint_torques uses without a compiler)."""
    from chain3dof_cli.kernels import _compiled, batch
    from chain3dof_cli.torques import kernel_parameters

    rng = np.random.default_rng(3)
    arm = random_arm(rng)
    q, qd, qdd = random_states(rng, 700)      # more than one block of 512 states
    parameters = np.array(kernel_parameters(arm))
    for kernel in (_compiled.torque_batch, batch.numpy_torque_batch):
        by_state, by_joint = np.empty((2, batch.OUTPUTS, len(q)))
        kernel(q, qd, qdd, parameters, by_state, True)
        kernel(*(np.ascontiguousarray(a.T) for a in (q, qd, qdd)), parameters, by_joint)
        assert np.array_equal(by_state, by_joint)
