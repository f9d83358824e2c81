"""The page kernel and the arm explorer, as a reader meets them: in headless Chromium.

- ``window.chain3dof`` (``kernels/generated.js``) agrees with the Python package: torques term
  by term and body by body with :func:`chain3dof_cli.numerics.joint_torques` over 1,200 random
  states on random arms (missing keys taking the no-offsets preset's values), the mass matrix
  with :func:`~chain3dof_cli.numerics.mass_matrix`, the energies with the un-simplified
  derivation, the joint positions with :func:`chain3dof_cli.geometry.joint_positions`;
- on every chapter page with an explorer, the same agreement, and: moving a slider by keyboard
  and typing in a number field change the numbers and the 3-D pose as ``joint_torques`` and
  the kinematics say; a URL with a state restores it; no console error, no outside request;
- the standalone page of ``chain3dof explore`` does the same opened from disk, and fits 390 px;
- the whole-arm chapter's move-duration slider redraws ``joint_torques`` of the move in the
  time chosen; the control chapter's in-page simulations are ``chain3dof simulate``'s to 1e-6
  rad.
"""

import math
import re

import numpy as np
import pytest
import sympy as sp

from chain3dof_cli.geometry import joint_positions
from chain3dof_cli.kernels.codegen import JS_TARGET
from chain3dof_cli.numerics import joint_torques, mass_matrix
from chain3dof_cli.parameters import PARAMETERS, Arm, preset
from chain3dof_cli.scene import explorer as ex
from chain3dof_cli.scene.animation import drawn_sizes
from chain3dof_cli.symbolic import kinematics as kin
from chain3dof_cli.symbolic.derivation import derive
from test_independent import random_arm, random_states

CHAPTER_PAGES = {4: "book/column.html", 5: "book/second-link.html", 6: "book/third-link.html",
                 7: "book/gravity.html", 8: "book/loads.html", 9: "book/offsets.html",
                 10: "book/whole-arm.html"}
TERMS = ("inertial", "centrifugal", "coriolis", "gravity", "total")
BODIES = ("column", "link2", "link3", "load2", "load3")
AGREEMENT = 1e-12

_KERNEL_CASES = """(cases) => cases.map((c) => {
  const t = window.chain3dof.torques(c.arm, c.q, c.qd, c.qdd).joints;
  return {joints: t.map((j) => [j.joint, ...%s.map((k) => j[k]), ...%s.map((b) => j.bodies[b])]),
          mass: window.chain3dof.massMatrix(c.arm, c.q),
          energy: window.chain3dof.energy(c.arm, c.q, c.qd),
          positions: window.chain3dof.positions(c.arm, c.q)};
})""" % (list(TERMS), list(BODIES))


def _cases(seed, n_arms=12, per_arm=100):
    """Random arms (some keys left out, to take the preset's values) and states."""
    rng = np.random.default_rng(seed)
    cases = []
    for k in range(n_arms):
        arm = random_arm(rng)
        given = arm.values()
        dropped = rng.choice(list(PARAMETERS), size=k % 4, replace=False)
        for name in dropped:
            given.pop(name)
        if k % 5 == 4:
            given.pop("gravity")
        arm = preset("no-offsets").with_values(given)
        q, qd, qdd = random_states(rng, per_arm)
        cases.append((arm, given, q, qd, qdd))
    return cases


@pytest.fixture(scope="module")
def energies():
    """The whole arm's K and P straight from the derivation, as numpy functions."""
    d = derive()
    args = [*kin.theta, *kin.theta_dot, *kin.parameter_symbols.values(), *kin.gravity_vector]
    total = lambda kind: sum((getattr(b, kind) for b in d.bodies.values()), sp.S.Zero)
    f = sp.lambdify(args, [total("kinetic_energy"), total("potential_energy")], "numpy")

    def call(arm, q, qd):
        params = [getattr(arm, name) for name in kin.parameter_symbols]
        return np.array(f(*q.T, *qd.T, *params, *arm.gravity)).T

    return call


def _close(got, expected, what):
    """Agreement to AGREEMENT relative to the size of the quantity compared (per state)."""
    got, expected = np.asarray(got, dtype=float), np.asarray(expected, dtype=float)
    scale = np.maximum(1.0, np.max(np.abs(expected), axis=-1, keepdims=True))
    worst = np.max(np.abs(got - expected) / scale)
    assert worst <= AGREEMENT, f"{what}: worst relative difference {worst:.3g}"


def check_kernel(page, seed, energies=None):
    """Run the page's window.chain3dof on 1,200 random states (one evaluate call) and hold it
    against the package."""
    cases = _cases(seed)
    payload = [{"arm": given, "q": q.tolist(), "qd": qd.tolist(), "qdd": qdd.tolist()}
               for arm, given, qs, qds, qdds in cases for q, qd, qdd in zip(qs, qds, qdds)]
    out = iter(page.evaluate(_KERNEL_CASES, payload))
    for arm, _given, q, qd, qdd in cases:
        results = [next(out) for _ in range(len(q))]
        t = joint_torques(arm, q, qd, qdd)
        expected = np.stack([np.stack([getattr(t, k)[:, i] for k in TERMS]
                                      + [t.bodies[b][:, i] for b in BODIES], -1)
                             for i in range(3)], 1)
        got = np.array([[row[1:] for row in r["joints"]] for r in results])
        assert [row[0] for row in results[0]["joints"]] == [1, 2, 3]
        _close(got.reshape(len(q), -1), expected.reshape(len(q), -1), "torques")
        _close(np.array([r["mass"] for r in results]).reshape(len(q), -1),
               mass_matrix(arm, q).reshape(len(q), -1), "mass matrix")
        p = joint_positions(arm, q)
        for name in ("shoulder", "elbow", "forearm", "tip", "radial", "sideways"):
            _close([r["positions"][name] for r in results], getattr(p, name), name)
        if energies is not None:
            _close([[r["energy"]["kinetic"], r["energy"]["potential"]] for r in results],
                   energies(arm, q, qd), "energy")
    return len(payload)


def test_kernel_agrees_with_the_package(browser, energies):
    page = browser.new_page()
    try:
        page.add_script_tag(path=str(JS_TARGET))
        assert check_kernel(page, 1977, energies) >= 1000
        # a missing key is the preset's; an unknown one or a bad value is refused
        same = page.evaluate("""() => JSON.stringify(chain3dof.torques({}, [0, 1.2, 0.4],
            [0.5, 0, 0], [0, 1, 0])) === JSON.stringify(chain3dof.torques(chain3dof.PRESET,
            [0, 1.2, 0.4], [0.5, 0, 0], [0, 1, 0]))""")
        assert same
        # the comparison is sharp: a kernel whose load shares are off by 1e-10 fails it
        page.evaluate("""() => { const exact = chain3dof.torques;
          chain3dof.torques = (...a) => { const t = exact(...a);
            t.joints.forEach((j) => { j.bodies.load3 *= 1 + 1e-10; }); return t; }; }""")
        with pytest.raises(AssertionError, match="torques"):
            check_kernel(page, 1977)
        page.evaluate("() => { delete window.chain3dof; }")
        page.add_script_tag(path=str(JS_TARGET))
        for bad in ("{m9: 1}", "{m2: -1}", "{l2: NaN}", "{gravity: [0, 0]}"):
            message = page.evaluate(f"""() => {{ try {{ chain3dof.torques({bad}, [0, 0, 0],
                [0, 0, 0], [0, 0, 0]); return null; }} catch (e) {{ return e.message; }} }}""")
            assert message, f"{bad} was accepted"
    finally:
        page.close()


# --- the explorer in a page -------------------------------------------------------------

def _watch(page, allowed):
    """Console errors, failed responses and requests outside ``allowed`` (URL prefixes)."""
    problems = []
    page.on("console", lambda m: m.type == "error" and problems.append(m.text))
    page.on("pageerror", lambda e: problems.append(str(e)))
    page.on("response", lambda r: r.status >= 400 and problems.append(f"{r.status} {r.url}"))
    page.on("request", lambda r: r.url.startswith((*allowed, "data:", "blob:", "about:"))
            or problems.append(f"outside request {r.url}"))
    return problems


ARM_EXPLORER = "chain3dof.explorers.find((e) => !e.config.kind)"
MOVE_EXPLORER = "chain3dof.explorers.find((e) => e.config.kind === 'move')"

_SHOWN = """() => { const e = %s, v = e.viewer;
  const node = (name) => v.scene_tree.find(["meshcat", "explorer", name]).object;
  const end = (name) => { node(name).updateMatrixWorld(true);
    const m = node(name).matrixWorld.elements;   // the rod's far end: centre + half its y-axis
    const far = [m[12] + m[4] / 2, m[13] + m[5] / 2, m[14] + m[6] / 2];
    return [far[0], -far[2], far[1]]; };   // three.js's world is y-up: (x, z, -y) of the memo's
  const scale = (name) => { const m = node(name).matrixWorld.elements;   // its axes' lengths
    return [Math.hypot(m[0], m[1], m[2]), Math.hypot(m[4], m[5], m[6]),
            Math.hypot(m[8], m[9], m[10])]; };
  const sizes = {};
  for (const name of ["link2", "link3", "load2", "load3", "floor", "stripe"])
    sizes[name] = node(name).visible ? scale(name) : null;
  return {values: e.values, sliders: e.config.sliders.map((s) => s.key), sizes: sizes,
          numbers: [...e.root.querySelectorAll(".ax-value")].map((x) => [Number(x.dataset.value),
                                                                  x.textContent]),
          elbow: end("link2"), tip: end("link3"), url: location.href}; }""" % ARM_EXPLORER


def _expected(config, values):
    """(arm, q, qd, qdd, shown numbers) the package gives for an explorer's values."""
    arm = Arm(**{k: v for k, v in config["arm"].items()})
    changes = {s["key"]: values[s["key"]] for s in config["sliders"] if s["group"] == "parameters"}
    gz = changes.pop("gz", None)
    arm = arm.with_values(changes)
    if gz is not None:
        arm = arm.with_values({"gravity": (arm.gravity[0], arm.gravity[1], gz)})
    state = [[math.radians(values[f"{kind}{i}"]) for i in (1, 2, 3)] for kind in ("q", "qd", "qdd")]
    t = joint_torques(arm, *state)
    numbers = [value for i in range(3) for value in
               [getattr(t, k)[i] for k in TERMS] + [t.bodies[b][i] for b in BODIES]]
    return arm, state, numbers


def check_explorer(page, config):
    """What the explorer shows is what the package computes for the state it shows."""
    # on a book page the viewer's script comes after the page has loaded, as the reader
    # nears an explorer (explorer.js)
    page.evaluate(f"{ARM_EXPLORER}.root.scrollIntoView()")
    page.wait_for_function(f"() => !!{ARM_EXPLORER}.viewer")
    shown = page.evaluate(_SHOWN)
    arm, (q, _qd, _qdd), numbers = _expected(config, shown["values"])
    got = np.array([value for value, _text in shown["numbers"]])
    _close(got, numbers, "explorer's bars")
    for (value, text), expected in zip(shown["numbers"], numbers):
        sign = "\u2212" if round(expected, 3) < 0 else "+" if round(expected, 3) > 0 else ""
        assert text == sign + f"{abs(expected):.3f}"   # zero unsigned: 0.000
    p = joint_positions(arm, q)
    np.testing.assert_allclose(shown["elbow"], p.elbow, atol=1e-6)   # float32 in three.js
    np.testing.assert_allclose(shown["tip"], p.tip, atol=1e-6)
    check_sizes(shown["sizes"], arm)
    return shown


def check_sizes(drawn, arm):
    """explorer.js draws the arm at the sizes animation.drawn_sizes gives (it restates only the
    formulas; every number comes from the configuration)."""
    sizes = drawn_sizes(arm)
    expected = {"link2": [sizes["rod2"], arm.l2, sizes["rod2"]],
                "link3": [sizes["rod3"], arm.l3, sizes["rod3"]],
                "load2": [sizes["load2"]] * 3 if arm.M2 > 0 else None,
                "load3": [sizes["load3"]] * 3 if arm.M3 > 0 else None,
                "floor": [sizes["floor_radius"], sizes["floor_thickness"], sizes["floor_radius"]],
                "stripe": sizes["stripe"]}
    for name, want in expected.items():
        if want is None:
            assert drawn[name] is None, f"{name} drawn on an arm without it"
        else:
            np.testing.assert_allclose(drawn[name], want, rtol=1e-6, err_msg=name)


def exercise_explorer(page, config):
    """Keyboard on an angle slider, typing in a parameter's field, then the URL restores."""
    before = check_explorer(page, config)
    angle = page.locator(".arm-explorer input[type=range][data-key=q2]")
    angle.focus()
    for _ in range(7):
        page.keyboard.press("ArrowLeft")
    moved = check_explorer(page, config)
    step = next(s["step"] for s in config["sliders"] if s["key"] == "q2")
    assert moved["values"]["q2"] == pytest.approx(before["values"]["q2"] - 7 * step)
    assert moved["numbers"] != before["numbers"] and moved["tip"] != before["tip"]
    number_field = page.locator(".arm-explorer input[type=number][data-key=q2]")
    assert number_field.input_value() == str(int(moved["values"]["q2"]))
    parameter = next(s for s in config["sliders"] if s["group"] == "parameters")
    field = page.locator(f".arm-explorer input[type=number][data-key={parameter['key']}]")
    field.fill(str(parameter["value"] + 2 * parameter["step"] + 0.5))
    typed = check_explorer(page, config)
    assert typed["values"][parameter["key"]] == pytest.approx(
        parameter["value"] + 2 * parameter["step"] + 0.5)
    page.wait_for_function("() => location.hash.indexOf('q2=') >= 0")
    page.wait_for_timeout(300)
    return page.evaluate("location.href"), typed


def restore(browser, url, typed, config, allowed, width=1280):
    page = browser.new_page(viewport={"width": width, "height": 900})
    problems = _watch(page, allowed)
    try:
        page.goto(url, wait_until="load")
        page.wait_for_function("() => window.chain3dof && chain3dof.explorers && "
                               "chain3dof.explorers.length > 0")
        shown = check_explorer(page, config)
        assert shown["values"] == typed["values"]
        for key, value in typed["values"].items():
            if key in shown["sliders"]:
                assert float(page.locator(f".arm-explorer input[type=number][data-key={key}]")
                             .input_value()) == value
        overflow = page.evaluate("document.documentElement.scrollWidth")
        assert overflow <= width, f"wider than the {width} px window: {overflow}"
        assert not problems, problems
    finally:
        page.close()


@pytest.mark.parametrize("chapter", sorted(CHAPTER_PAGES))
def test_chapter_explorer(site, browser, chapter):
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    problems = _watch(page, (site,))
    try:
        page.goto(site + CHAPTER_PAGES[chapter], wait_until="networkidle")
        kinds = page.evaluate("chain3dof.explorers.map((e) => e.config.kind || 'arm')")
        assert kinds == (["move", "arm"] if chapter == 10 else ["arm"])
        config = page.evaluate(f"{ARM_EXPLORER}.config")
        assert config["chapter"] == chapter
        assert [s["key"] for s in config["sliders"]] == list(ex.CHAPTERS[chapter].sliders)
        assert check_kernel(page, chapter) >= 1000
        url, typed = exercise_explorer(page, config)
        assert not problems, problems
    finally:
        page.close()
    restore(browser, url, typed, config, (site,), width=390)


def test_every_chapter_page_has_the_kernel(site, browser):
    """window.chain3dof is on every chapter, with an explorer or without, and agrees with the
    package there (1,200 random states a page)."""
    toc = re.findall(r"^\s*- file:\s*(\S+)", (ex.HERE.parents[1] / "_toc.yml").read_text(), re.M)
    page = browser.new_page()
    try:
        for k, name in enumerate(toc):
            page.goto(f"{site}{name}.html", wait_until="domcontentloaded")
            assert page.evaluate("[typeof chain3dof.torques, typeof chain3dof.simulate]") == [
                "function", "function"], name
            assert check_kernel(page, 100 + k) >= 1000, name
    finally:
        page.close()


def test_standalone_page_from_disk(browser, cli, tmp_path):
    out = tmp_path / "explorer.html"
    result = cli("explore", "--preset", "offsets-loaded", "--param", "M3=1.25",
                 "--output", out)
    assert result.returncode == 0, result.stderr
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    problems = _watch(page, ("file:",))
    try:
        page.goto(out.as_uri() + "#q2=75&qd1=40&M3=2.5")
        page.wait_for_function("() => window.chain3dof && chain3dof.explorers && "
                               "chain3dof.explorers.length > 0")
        config = page.evaluate(f"{ARM_EXPLORER}.config")
        assert config["arm"]["M3"] == 1.25 and config["arm"]["delta2"] == 0.12
        shown = check_explorer(page, config)
        assert (shown["values"]["q2"], shown["values"]["qd1"], shown["values"]["M3"]) == (75, 40, 2.5)
        url, typed = exercise_explorer(page, config)
        assert not problems, problems
    finally:
        page.close()
    restore(browser, url, typed, config, ("file:",), width=390)


_SWEEP = """(poses) => {
  // The arm explorer's meshes (not the floor) at each pose, every vertex projected with the
  // camera to normalised device coordinates: the farthest |x| or |y| (1 is the view's edge)
  // and the extent of all of them, as fractions of the view's width and height.
  const e = %s, camera = e.viewer.camera, Vector = camera.position.constructor;
  const meshes = [];
  e.viewer.scene_tree.find(["meshcat", "explorer"]).object.traverse(o => {
    if (o.geometry && !(o.parent && o.parent.name === "floor")) meshes.push(o); });
  let worst = 0, where = "", low = [Infinity, Infinity], high = [-Infinity, -Infinity];
  const v = new Vector();
  for (const pose of poses) {
    ["q1", "q2", "q3"].forEach((key, i) => { e.values[key] = pose[i]; });
    e.update();
    e.viewer.scene.updateMatrixWorld(true);
    camera.updateMatrixWorld(true);
    for (const mesh of meshes) {
      if (!mesh.visible || !mesh.parent.visible) continue;
      const position = mesh.geometry.attributes.position;
      for (let i = 0; i < position.count; i++) {
        const p = v.fromBufferAttribute(position, i).applyMatrix4(mesh.matrixWorld).project(camera);
        const out = Math.max(Math.abs(p.x), Math.abs(p.y));
        if (out > worst) { worst = out; where = `${mesh.parent.name} at ${pose}`; }
        low = [Math.min(low[0], p.x), Math.min(low[1], p.y)];
        high = [Math.max(high[0], p.x), Math.max(high[1], p.y)];
      }
    }
  }
  return {meshes: meshes.length, worst: worst, where: where,
          filled: [(high[0] - low[0]) / 2, (high[1] - low[1]) / 2]};
}""" % ARM_EXPLORER

#: The angles (degrees) the view is checked at: every 45 degrees of each joint.
_POSES = [[q1, q2, q3] for q1 in range(-180, 180, 45) for q2 in range(-180, 180, 45)
          for q3 in range(-180, 180, 45)]


@pytest.mark.parametrize("width", [390, 1280])
def test_the_explorer_keeps_the_arm_in_view(browser, tmp_path, width):
    """Whatever the angle sliders say, the arm stays inside the 3-D view, and over all the
    poses they reach it fills the view in its tighter direction (the camera as near as that
    allows: >= 80 %, as the book's animations); after a parameter lengthens the arm, again."""
    out = ex.write_explorer(tmp_path / "explorer.html", preset("offsets-loaded"), chapter=None)
    page = browser.new_page(viewport={"width": width, "height": 900})
    try:
        page.goto(out.as_uri())
        page.wait_for_function(f"() => window.chain3dof && chain3dof.explorers && "
                               f"chain3dof.explorers.length > 0 && !!{ARM_EXPLORER}.viewer")
        page.evaluate(f"{ARM_EXPLORER}.view.scrollIntoView()")
        page.wait_for_timeout(300)
        for change in ({}, {"l2": 0.9, "H": 0.2}):
            for key, value in change.items():
                page.evaluate(f"{ARM_EXPLORER}.set({key!r}, {value})")
            seen = page.evaluate(_SWEEP, _POSES)
            assert seen["meshes"] >= 8, "the explorer's meshes were not found"
            assert seen["worst"] < 1.0, f"{change}: {seen['where']} leaves the view at {width} px"
            assert max(seen["filled"]) >= 0.8, (
                f"{change}: at {width} px the arm fills only {seen['filled'][0]:.0%} of the "
                f"view's width and {seen['filled'][1]:.0%} of its height")
    finally:
        page.close()


def test_explore_bad_input_is_one_line(cli, tmp_path):
    result = cli("explore", "--param", "m2=-1", "--output", tmp_path / "x.html")
    assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1
    assert "m2" in result.stderr and not (tmp_path / "x.html").exists()


def test_move_duration_slider(site, browser):
    """The whole-arm chapter's move, redrawn for the duration chosen: the page's curves and
    peaks are joint_torques of rest_to_rest in that time, the dynamic peaks scale as 1/T^2,
    and the crossing is where the largest dynamic term equals gravity's peak."""
    from chain3dof_cli.motion.model import rest_to_rest

    page = browser.new_page(viewport={"width": 1280, "height": 900})
    problems = _watch(page, (site,))
    try:
        page.goto(site + CHAPTER_PAGES[10] + "#T=2", wait_until="networkidle")
        config = page.evaluate(f"{MOVE_EXPLORER}.config")
        arm = Arm(**config["arm"])
        start, end = np.array(config["q"][0]), np.array(config["q"][-1])
        seen = {}
        for T in (2.0, 1.0, 0.35):
            if T != 2.0:
                page.locator("input[type=number][data-key=T]").fill(str(T))
            last = page.evaluate(f"{MOVE_EXPLORER}.last")
            assert last["T"] == T
            move = rest_to_rest(start, end, T, len(config["u"]))
            t = joint_torques(arm, move.q, move.qd, move.qdd)
            for i in range(3):
                for term in TERMS:
                    _close([last["series"][i][term]], [getattr(t, term)[:, i]], f"{term} at {T} s")
            seen[T] = last
        for i in range(3):
            dynamic = lambda T: max(seen[T]["peaks"][i][k] for k in TERMS[:3])
            assert dynamic(1.0) == pytest.approx(dynamic(2.0) * 4, rel=1e-9)
            assert seen[0.35]["peaks"][i]["gravity"] == pytest.approx(seen[2.0]["peaks"][i]["gravity"])
            crossing = seen[1.0]["crossing"][i]
            if crossing is not None:
                assert crossing == pytest.approx(math.sqrt(dynamic(1.0) / seen[1.0]["peaks"][i]["gravity"]))
        assert "overtake gravity" in page.locator(".ax-readout").inner_text()
        page.wait_for_function("() => location.hash.indexOf('T=0.35') >= 0")
        assert not problems, problems
    finally:
        page.close()


CONTROL_RUNS = [("reach", "none", "exact", 1.0), ("reach", "pd", "exact", 2.0),
                ("swing", "computed-torque", "no-load", 4.0), ("lift", "hold", "no-load", 1.0)]


def test_control_explorer_matches_simulate(site, browser, cli, tmp_path):
    """The control chapter's in-page runs are `chain3dof simulate`'s to 1e-6 rad: set through
    the page's own controls for the first run, through the URL for the others."""
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    problems = _watch(page, (site,))
    control = "chain3dof.explorers.find((e) => e.config.kind === 'control')"
    try:
        for k, (demo_name, kind, model, speed) in enumerate(CONTROL_RUNS):
            if k == 0:
                page.goto(site + "book/control.html", wait_until="networkidle")
                page.locator(".arm-explorer select[data-key=control]").select_option(kind)
                page.locator(".arm-explorer input[type=number][data-key=speed]").fill(str(speed))
            else:   # from another page: a new hash alone would not reload this one
                page.goto("about:blank")
                page.goto(site + f"book/control.html#demo={demo_name}&control={kind}"
                          f"&model={model}&speed={speed:g}", wait_until="networkidle")
            page.wait_for_function(f"() => {control}.last && {control}.last.values.control === "
                                   f"'{kind}' && {control}.last.values.speed === {speed}")
            run = page.evaluate(f"{control}.last.run")
            duration = page.evaluate(f"{control}.last.spec.duration")
            assert duration >= 2.0
            out = tmp_path / f"run{k}.csv"
            args = ["simulate", "--preset", "offsets-loaded", "--demo", demo_name, "--speed",
                    speed, "--control", kind, "--duration", duration, "--output", out]
            if model == "no-load":
                args += ["--model-param", "M3=0"]
            result = cli(*args)
            assert result.returncode == 0, result.stderr
            table = np.loadtxt(out, delimiter=",", skiprows=2)   # the units line, the header
            np.testing.assert_allclose(run["t"], table[:, 0], atol=1e-12)
            worst = np.max(np.abs(np.array(run["q"]) - table[:, 1:4]))
            assert worst < 1e-6, f"{demo_name} {kind} {model} x{speed}: {worst:.2e} rad"
        assert not problems, problems
    finally:
        page.close()
