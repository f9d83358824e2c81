"""Animations: the poses a page carries are the model's forward kinematics, its torque chart is
the model's torques, the demos' rates are the derivatives of their angles, the CLI writes a
file or fails in one line, and a real browser renders and plays the pages."""

import base64
import io
import math
import re

import numpy as np
import pytest
import sympy as sp

from conftest import ROOT, serving

from chain3dof_cli.symbolic import kinematics as k
from chain3dof_cli.scene.animation import FRAME_RATE, animation_page, displayed, embed
from chain3dof_cli.motion.demos import DEMOS
from chain3dof_cli.geometry import joint_positions
from chain3dof_cli.numerics import joint_torques
from chain3dof_cli.parameters import Arm, preset
from chain3dof_cli.scene.recording import SHARED_SCRIPT, recorded_commands
from chain3dof_cli.scene.torque_panel import SERIES
from chain3dof_cli.motion.model import Motion, sinusoid
from chain3dof_cli.motion.trajectory import write_trajectory

OFFSET_ARM = preset("offsets-loaded")


def quaternion_matrix(x, y, z, w):
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def animated_frames(page):
    """body name -> (times in s, list of 4x4 world transforms) as the viewer will play them
    (three.js keyframes: position and quaternion x, y, z, w; times in frames at ``fps``)."""
    commands = recorded_commands(page)
    animation = next(c for c in commands if c["type"] == "set_animation")
    assert animation["options"]["repetitions"] == math.inf
    out = {}
    for entry in animation["animations"]:
        clip = entry["clip"]
        tracks = {track["name"]: track for track in clip["tracks"]}
        times = np.array([key["time"] for key in tracks[".position"]["keys"]]) / clip["fps"]
        frames = []
        for pos, quat in zip(tracks[".position"]["keys"], tracks[".quaternion"]["keys"]):
            frame = np.eye(4)
            frame[:3, :3] = quaternion_matrix(*quat["value"])
            frame[:3, 3] = pos["value"]
            frames.append(frame)
        out[entry["path"].split("/")[-1]] = (times, frames)
    return out


def check_poses(page, arm, trajectory):
    shown = displayed(trajectory)
    frames = animated_frames(page)
    assert set(frames) == {"column", "link2", "link3"}
    p = joint_positions(arm, shown.q)
    for name, (times, transforms) in frames.items():
        assert np.allclose(times, shown.t - shown.t[0], atol=1e-9)
        assert len(transforms) == shown.t.size
    for n in range(shown.t.size):
        column, link2, link3 = (frames[b][1][n] for b in ("column", "link2", "link3"))
        assert np.allclose(column[:3, 0], p.radial[n], atol=1e-9)
        assert np.allclose(column[:3, 2], [0, 0, 1], atol=1e-9)
        assert np.allclose(link2 @ [0, 0, 0, 1], [*p.shoulder[n], 1], atol=1e-9)
        assert np.allclose(link2 @ [0, arm.l2, 0, 1], [*p.elbow[n], 1], atol=1e-9)
        assert np.allclose(link3 @ [0, 0, 0, 1], [*p.forearm[n], 1], atol=1e-9)
        assert np.allclose(link3 @ [0, arm.l3, 0, 1], [*p.tip[n], 1], atol=1e-9)
    # and, at a few frames, straight from the sympy positions, not through geometry
    values = {k.l2: arm.l2, k.l3: arm.l3, k.delta2: arm.delta2, k.delta3: arm.delta3}
    for n in (0, shown.t.size // 3, shown.t.size - 1):
        at = {**values, **dict(zip(k.theta, shown.q[n]))}
        tip = np.array([float(c) for c in k.link3_particle(k.l3).subs(at)], dtype=float)
        elbow = np.array([float(c) for c in k.link2_particle(k.l2).subs(at)], dtype=float)
        assert np.allclose(frames["link3"][1][n] @ [0, arm.l3, 0, 1], [*tip, 1], atol=1e-9)
        assert np.allclose(frames["link2"][1][n] @ [0, arm.l2, 0, 1], [*elbow, 1], atol=1e-9)


def chart_data(page):
    import json

    start = page.index('<script type="application/json" id="torque-data">')
    start = page.index(">", start) + 1
    return json.loads(page[start:page.index("</script>", start)])


@pytest.mark.parametrize("name", list(DEMOS))
def test_demo_pages_carry_the_models_poses_and_torques(name):
    demo = DEMOS[name]
    arm = demo.arm()
    trajectory = demo.trajectory(arm)
    page = animation_page(arm, trajectory, demo.title, script_src=SHARED_SCRIPT)
    check_poses(page, arm, trajectory)
    shown = displayed(trajectory)
    torques = joint_torques(arm, shown.q, shown.qd, shown.qdd)
    data = chart_data(page)
    for j in range(3):
        for series in SERIES:
            assert np.allclose(data["joints"][j][series], getattr(torques, series)[:, j],
                               rtol=1e-5, atol=1e-9), (j, series)
    assert f'src="{SHARED_SCRIPT}"' in page and "MeshCat.Viewer=" not in page


def test_offset_members_and_loads_are_drawn_where_the_model_puts_them():
    page = animation_page(OFFSET_ARM, DEMOS["offsets"].trajectory(OFFSET_ARM), "t",
                          script_src=SHARED_SCRIPT)
    objects, transforms = {}, {}
    for c in recorded_commands(page):
        if c["type"] == "set_object":
            objects[c["path"]] = c["object"]
        elif c["type"] == "set_transform":
            transforms[c["path"]] = np.array(c["matrix"]).reshape(4, 4).T
    height = {path: o["geometries"][0].get("height") for path, o in objects.items()}
    a = OFFSET_ARM
    assert height["/meshcat/arm/link2/rod"] == pytest.approx(a.l2)
    assert height["/meshcat/arm/link3/rod"] == pytest.approx(a.l3)
    assert height["/meshcat/arm/link2/offset"] == pytest.approx(abs(a.delta2))
    assert height["/meshcat/arm/link3/offset"] == pytest.approx(abs(a.delta3 - a.delta2))
    # the offset members run along the joint axis (link-frame x) back to the column's axis
    # and to link 2; the rods run along y from the frame's origin
    assert np.allclose(transforms["/meshcat/arm/link2/offset"][:3, 3], [-a.delta2 / 2, 0, 0])
    assert np.allclose(np.abs(transforms["/meshcat/arm/link2/offset"][:3, 1]), [1, 0, 0])
    assert np.allclose(transforms["/meshcat/arm/link3/offset"][:3, 3],
                       [-(a.delta3 - a.delta2) / 2, 0, 0])
    assert np.allclose(transforms["/meshcat/arm/link2/rod"][:3, 3], [0, a.l2 / 2, 0])
    column = objects["/meshcat/arm/column/cylinder"]["geometries"][0]
    assert (column["radiusTop"], column["height"]) == pytest.approx((a.R, a.H))
    radii = {n: objects[f"/meshcat/arm/{n}/load"]["geometries"][0]["radius"]
             for n in ("link2", "link3")}
    assert radii["link3"] ** 3 / radii["link2"] ** 3 == pytest.approx(a.M3 / a.M2)
    assert np.allclose(transforms["/meshcat/arm/link3/load"][:3, 3], [0, a.l3, 0])
    no_loads = animation_page(Arm(), DEMOS["offsets"].trajectory(Arm()), "t", script_src="x.js")
    paths = {c.get("path") for c in recorded_commands(no_loads)}
    assert not any("load" in p or "offset" in p for p in paths)


@pytest.mark.parametrize("name", list(DEMOS))
def test_demo_rates_and_accelerations_are_the_derivatives_of_the_angles(name):
    demo = DEMOS[name]
    tr = demo.trajectory(rate=4000.0)   # fine enough for the kinks between moves
    h = np.diff(tr.t)
    assert np.allclose(h, h[0])
    # Simpson's rule over each pair of steps: q(t+2h) - q(t) = h/3 (qd + 4 qd' + qd''), with
    # an error of order h^5 where the motion is smooth and of order jerk-jump * h^2 / 6 where
    # one quintic move starts or stops (at most 2.4e-6 here); the same between qd and qdd
    def simpson_step(f):
        return h[0] / 3 * (f[:-2] + 4 * f[1:-1] + f[2:])

    for angle, rate in ((tr.q, tr.qd), (tr.qd, tr.qdd)):
        scale = np.abs(angle).max() + 1.0
        assert np.abs(angle[2:] - angle[:-2] - simpson_step(rate)).max() < 1e-5 * scale
    # a looping demo ends where it began, the column a whole number of turns on, so loops
    # are smooth; the one-way moves say they are not loops
    turns = (tr.q[-1, 0] - tr.q[0, 0]) / (2 * math.pi)
    loops = (abs(turns - round(turns)) < 1e-9 and np.allclose(tr.q[-1, 1:], tr.q[0, 1:], atol=1e-9)
             and np.allclose(tr.qd[-1], tr.qd[0], atol=1e-9))
    assert loops == demo.returns


def test_ice_skater_column_needs_no_torque_and_spins_faster_pulled_in():
    arm = DEMOS["ice-skater"].arm()
    tr = DEMOS["ice-skater"].trajectory(arm)
    t = joint_torques(arm, tr.q, tr.qd, tr.qdd)
    assert np.abs(t.total[:, 0]).max() < 1e-9
    # the inertial and Coriolis terms cancel, and neither is small
    assert np.abs(t.inertial[:, 0]).max() > 1.0
    inside = np.argmin(np.abs(tr.t - 4.0))
    assert tr.qd[inside, 0] > 4 * tr.qd[0, 0]


def test_offsets_demo_twists_the_column_only_because_of_the_offsets():
    tr = DEMOS["offsets"].trajectory(OFFSET_ARM)
    with_offsets = joint_torques(preset("offsets"), tr.q, tr.qd, tr.qdd).total[:, 0]
    without = joint_torques(preset("no-offsets"), tr.q, tr.qd, tr.qdd).total[:, 0]
    assert np.abs(with_offsets).max() > 0.1 and np.abs(without).max() < 1e-12


# --- the command line -------------------------------------------------------------------

def test_cli_demo_writes_a_standalone_page(cli, tmp_path):
    out = tmp_path / "arm.html"
    r = cli("animate", "--demo", "load-swing", "--output", out)
    assert r.returncode == 0, r.stderr
    page = out.read_text()
    assert "<script src=" not in page and "MeshCat" in page and "http" not in page.split(
        '<script type="application/json" id="scene-commands">')[1][:200]
    check_poses(page, preset("offsets-loaded"), DEMOS["load-swing"].trajectory(
        preset("offsets-loaded")))


def test_cli_reads_a_trajectory_csv(cli, tmp_path):
    tr = Motion.of_joints((sinusoid(0.2, 1.0, 2.0), sinusoid(1.0, 0.4, 1.0),
                           sinusoid(0.5, 0.8, 0.5)), 2.0).sample(rate=200.0)
    # denser than the page's keyframes: it is thinned
    path = tmp_path / "run.csv"
    write_trajectory(tr, path)
    out = tmp_path / "run.html"
    r = cli("animate", "--input", path, "--output", out, "--preset", "offsets",
            "--param", "M3=0.5")
    assert r.returncode == 0, r.stderr
    arm = preset("offsets").with_values({"M3": 0.5})
    page = out.read_text()
    check_poses(page, arm, tr)
    assert len(animated_frames(page)["link2"][0]) == pytest.approx(2.0 * FRAME_RATE + 1, abs=2)


HEADER = "t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n"
ROW = ",0,1,0,0,0,0,0,0,0\n"
BAD = [
    (("--demo", "moonwalk"), None, "not one of"),
    ((), None, "exactly one of"),
    (("--demo", "offsets", "--input", "{csv}"), HEADER + "0" + ROW + "1" + ROW,
     "exactly one of"),
    (("--input", "{dir}/missing.csv"), None, "not found"),
    (("--input", "{csv}"), "t,q1,q2\n0,1,2\n", "lacks column"),
    (("--input", "{csv}"), HEADER + "0" + ROW + "x" + ROW, "t is not a number"),
    (("--input", "{csv}"), HEADER + "0" + ROW + "0.5,0,nan,0,0,0,0,0,0,0\n", "not finite"),
    (("--input", "{csv}"), HEADER + "0" + ROW + "1" + ROW + "1" + ROW, "times must increase"),
    (("--input", "{csv}"), HEADER + "0" + ROW, "at least two samples"),
    (("--input", "{csv}"), HEADER + "0,1,2\n", "expected 10 values"),
    (("--input", "{csv}"), "", "empty"),
    (("--demo", "offsets", "--output", "{dir}/no/such/folder/a.html"), None, "cannot write"),
    (("--demo", "offsets", "--param", "l2=0"), None, "must be positive"),
]


@pytest.mark.parametrize("args, content, needle", BAD, ids=[b[2] for b in BAD])
def test_cli_bad_input_is_one_line_and_exit_2(cli, tmp_path, args, content, needle):
    csv = tmp_path / "t.csv"
    if content is not None:
        csv.write_text(content)
    args = [a.format(csv=csv, dir=tmp_path) for a in args]
    if "--output" not in args:
        args += ["--output", str(tmp_path / "out.html")]
    r = cli("animate", *args)
    assert r.returncode == 2, (r.stdout, r.stderr)
    # One error line; a usage error adds click's "Try 'chain3dof animate --help'" line.
    lines = [x for x in r.stderr.splitlines() if x and not x.startswith("Try 'chain3dof")]
    assert len(lines) == 1 and lines[0].startswith("chain3dof: error:"), r.stderr
    assert needle in lines[0] and "Traceback" not in r.stderr


# --- in a browser -----------------------------------------------------------------------

@pytest.fixture(scope="module")
def served(tmp_path_factory):
    """A folder served over HTTP on localhost (as the built book is), and its base URL."""
    root = tmp_path_factory.mktemp("site")
    with serving(root) as url:
        yield root, url


def check_frame_plays(frame, element=None):
    """The frame's viewer has a WebGL canvas with something drawn on it, and its animation
    clock advances."""
    from PIL import Image

    if element is not None:
        element.scroll_into_view_if_needed()
    frame.wait_for_function("window.armAnimation !== undefined", timeout=20000)
    assert frame.evaluate("(c => c instanceof WebGLRenderingContext || c instanceof WebGL2RenderingContext)(viewer.renderer.getContext())")
    canvas = frame.locator("#meshcat-pane canvas")
    assert canvas.count() == 1
    box = canvas.bounding_box()
    assert box["width"] > 100 and box["height"] > 100
    first = frame.evaluate("window.armAnimation.time()")
    frame.page.wait_for_timeout(700)
    second = frame.evaluate("window.armAnimation.time()")
    assert second != first and frame.evaluate("viewer.animator.playing")
    # what the renderer draws, read back through meshcat's own capture (faster than a
    # screenshot under software WebGL)
    url = frame.evaluate("viewer.capture_image()")
    picture = Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGB")
    assert len(picture.getcolors(1 << 20)) > 50     # shaded solids, not a blank canvas
    assert frame.evaluate("document.querySelectorAll('#torques polyline').length") == 15


def test_standalone_page_plays_offline(browser, cli, tmp_path):
    out = tmp_path / "arm.html"
    assert cli("animate", "--demo", "fast-move", "--output", out).returncode == 0
    page = browser.new_page(viewport={"width": 900, "height": 700})
    requests = []
    page.on("request", lambda request: requests.append(request.url))
    errors = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.goto(out.as_uri())
    check_frame_plays(page.main_frame)
    page.close()
    assert not errors
    assert all(url.startswith(("file:", "data:", "blob:")) for url in requests), requests


def test_embedded_pages_share_one_script_and_play_in_iframes(browser, served, monkeypatch):
    import shutil

    from chain3dof_cli.scene.animation import SITE_FOLDER, book_staging

    site, base = served
    book = site.parent / "book-source"
    (book / "chapters").mkdir(parents=True)
    (book / "_config.yml").write_text("title: test\n")
    monkeypatch.chdir(book / "chapters")
    frames = [embed("ice-skater"), embed("centrifugal", Arm(m2=3.0), name="spin-heavy")]
    staging = book_staging(book)
    assert sorted(p.name for p in staging.iterdir()) == [
        "ice-skater.html", "ice-skater.svg", "main.min.js", "main.min.js.LICENSE.txt",
        "spin-heavy.html", "spin-heavy.svg"]     # each page with its still for print
    assert all(f'src="../{SITE_FOLDER}/' in f.data for f in frames)
    # the site as the book's extension lays it out; the second frame sits below a tall gap,
    # off-screen until scrolled to
    shutil.copytree(staging, site / SITE_FOLDER)
    (site / "chapters").mkdir()
    (site / "chapters" / "page.html").write_text(
        "<!DOCTYPE html><html><body>" + frames[0].data
        + '<div style="height: 2500px"></div>' + frames[1].data + "</body></html>")
    page = browser.new_page(viewport={"width": 1000, "height": 800})
    errors = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.goto(f"{base}chapters/page.html")
    iframes = page.locator("iframe.arm-animation")
    assert iframes.count() == 2
    for n in range(2):
        element = iframes.nth(n)
        element.scroll_into_view_if_needed()
        check_frame_plays(element.element_handle().content_frame(), element)
    page.close()
    assert not errors


def test_embed_with_a_folder_points_at_it(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    frame = embed("offsets", folder="out")
    assert 'src="out/offsets.html"' in frame.data
    assert (tmp_path / "out" / "main.min.js").stat().st_size > 500_000


def test_live_view_draws_and_animates_the_same_scene():
    import umsgpack

    from chain3dof_cli.scene.animation import live_view, pose_arm
    from chain3dof_cli.scene.recording import recording_visualizer

    recorder, window = recording_visualizer()
    vis = live_view(OFFSET_ARM, "offsets", vis=recorder)
    kinds = [c["type"] for c in map(umsgpack.unpackb, window.commands())]
    assert kinds.count("set_animation") == 1 and "set_object" in kinds
    pose_arm(vis, OFFSET_ARM, [0.3, 1.0, -0.4])
    frame = window.tree["meshcat"]["arm"]["link3"].transform
    matrix = np.array(umsgpack.unpackb(frame)["matrix"]).reshape(4, 4).T
    p = joint_positions(OFFSET_ARM, [0.3, 1.0, -0.4])
    assert np.allclose(matrix @ [0, OFFSET_ARM.l3, 0, 1], [*p.tip, 1])


#: The chapters that must show the arm moving (issue 4), as built pages of the site.
ANIMATED_CHAPTERS = ("column", "second-link", "third-link", "loads", "offsets", "whole-arm")


def test_every_animation_in_the_built_book_renders_and_plays(site, browser):
    from chain3dof_cli.scene.animation import SITE_FOLDER

    built = ROOT / "_build" / "html"
    for chapter in ANIMATED_CHAPTERS:
        shipped = (built / "book" / f"{chapter}.html").read_text()
        assert '<iframe class="arm-animation" data-src="' in shipped
        assert '<iframe class="arm-animation" src="' not in shipped, chapter
    scripts = [p.relative_to(built).as_posix() for p in built.rglob("main.min.js")]
    assert scripts == [f"{SITE_FOLDER}/main.min.js"]      # one shared copy for the whole site
    page = browser.new_page(viewport={"width": 1100, "height": 900})
    errors = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    seen = 0
    for chapter in ANIMATED_CHAPTERS:
        page.goto(f"{site}book/{chapter}.html")
        # the chapter carries no copy of the viewer: at most the explorer's reference to the
        # site's one shared file (chain3dof_cli/scene/explorer.py)
        content = page.content()
        sources = re.findall(r'<script[^>]*\bsrc="([^"]*main\.min\.js)"', content)
        assert all(src.endswith(f"{SITE_FOLDER}/main.min.js") for src in sources)
        assert content.count("main.min.js") == len(sources)
        iframes = page.locator("iframe.arm-animation")
        assert iframes.count() >= 1, f"{chapter} has no animation"
        # the frames wait for the chapter (book/_ext/animations.py): each gets its page once
        # the chapter has loaded and the reader scrolls near it
        for n in range(iframes.count()):
            element = iframes.nth(n)
            element.scroll_into_view_if_needed()
            page.wait_for_function(
                "f => f.getAttribute('src') && f.contentDocument"
                " && f.contentDocument.readyState === 'complete'"
                " && f.contentWindow.location.href !== 'about:blank'",
                arg=element.element_handle(), timeout=20000)
            check_frame_plays(element.element_handle().content_frame(), element)
            seen += 1
    page.close()
    assert not errors and seen >= len(ANIMATED_CHAPTERS)
