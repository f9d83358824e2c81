"""The arm explorer: sliders for the state and a chapter's parameters, the torques live by term
and by body, and the arm's 3-D pose, all computed in the reader's browser with no server.

The numbers come from ``kernels/generated.js`` (``window.chain3dof``, made by ``make
generate`` from the same derivation and common subexpressions as the Python and C kernels),
and the pose from its joint positions (those of :mod:`chain3dof_cli.geometry`).  The 3-D view is
meshcat's viewer: the scene is recorded here with unit-sized pieces, as
:mod:`chain3dof_cli.scene.recording` records an animation, and ``explorer.js`` places and sizes
each piece from the joint positions whenever a slider moves.  The whole state is kept in the
page's URL (``?q2=60&M3=2``), so a link reproduces what the reader sees.

Two ways to use it:

- ``explorer(chapter=8)`` in a book's code cell: the explorer set up for that chapter (the
  loads chapter moves M2 and M3); the book's ``explorer`` Sphinx extension serves the scripts;
- ``write_explorer(path, arm)`` (``chain3dof explore``): one page that stands alone, offline.

>>> sorted(CHAPTERS)
[4, 5, 6, 7, 8, 9, 10]
>>> config = explorer_config(chapter=8)
>>> [s["key"] for s in config["sliders"] if s["group"] == "parameters"]
['M2', 'M3']
"""

import base64
import html
import json
import math
import os
import re
from dataclasses import dataclass
from pathlib import Path

from ..files import write_text
from ..labels import BODY_COLOURS, BODY_LABELS, series_colours, series_labels
from ..parameters import PARAMETERS, preset
from .animation import (COLOURS, COLUMN_OUT, DRAWING_DENSITY, FIELD_OF_VIEW, FRAME_MARGIN,
                        FRAMING_SCRIPT, SCENE_SIZES, THINNEST_ROD, SITE_FOLDER, book_root,
                        view_axes)
from .recording import SHARED_SCRIPT, meshcat_module, recording_visualizer, viewer_script_path

HERE = Path(__file__).resolve().parent
SCRIPT = HERE / "assets" / "explorer.js"
DYNAMICS = HERE / "assets" / "dynamics.js"
STYLE = HERE / "assets" / "explorer.css"
DEGREE = math.pi / 180

#: Slider key -> (label, unit shown, minimum, maximum, step, factor to SI).  State sliders are
#: in degrees (as ``chain3dof torques`` takes them); parameters in the CLI's units.
SLIDERS = {
    **{f"q{i}": (f"θ{s}", "deg", -180, 180, 1, DEGREE) for i, s in zip((1, 2, 3), "₁₂₃")},
    **{f"qd{i}": (f"θ̇{s}", "deg/s", -360, 360, 5, DEGREE) for i, s in zip((1, 2, 3), "₁₂₃")},
    **{f"qdd{i}": (f"θ̈{s}", "deg/s²", -720, 720, 10, DEGREE) for i, s in zip((1, 2, 3), "₁₂₃")},
    "m1": ("m₁", "kg", 0, 40, 0.5, 1.0), "R": ("R", "m", 0.02, 0.3, 0.01, 1.0),
    "H": ("H", "m", 0.1, 1.5, 0.01, 1.0),
    "m2": ("m₂", "kg", 0, 10, 0.1, 1.0), "l2": ("l₂", "m", 0.1, 1.0, 0.01, 1.0),
    "m3": ("m₃", "kg", 0, 10, 0.1, 1.0), "l3": ("l₃", "m", 0.1, 1.0, 0.01, 1.0),
    "delta2": ("δ₂", "m", -0.3, 0.3, 0.01, 1.0), "delta3": ("δ₃", "m", -0.3, 0.3, 0.01, 1.0),
    "M2": ("M₂", "kg", 0, 10, 0.1, 1.0), "M3": ("M₃", "kg", 0, 10, 0.1, 1.0),
    "gz": ("g_z", "m/s²", -20, 20, 0.1, 1.0),
}
STATE_KEYS = tuple(f"{kind}{i}" for kind in ("q", "qd", "qdd") for i in (1, 2, 3))
GROUPS = {"q": "angles", "qd": "rates", "qdd": "accelerations"}


@dataclass(frozen=True)
class Setup:
    """What one chapter's explorer moves: its sliders, the preset it starts from, the state
    it opens at (degrees, deg/s, deg/s^2; keys of :data:`STATE_KEYS`, the rest zero) and any
    parameters it changes from the preset's.

    The loads chapter (8) starts from the memo's first device carrying M2 = 1 kg and
    M3 = 2 kg, link 2 horizontal and link 3 30 degrees back, link 2 accelerating at 120 deg/s^2:

    >>> loads = CHAPTERS[8]
    >>> loads.preset, dict(loads.values), loads.state
    ('no-offsets', {'M2': 1.0, 'M3': 2.0}, {'q2': 90, 'q3': -30, 'qdd2': 120})
    >>> loads.sliders[3:]
    ('qdd2', 'qdd3', 'M2', 'M3')
    """

    title: str
    preset: str
    sliders: tuple
    state: dict
    values: tuple = ()


_ANGLES = ("q1", "q2", "q3")
CHAPTERS = {
    4: Setup("The column spinning up", "no-offsets", (*_ANGLES, "qd1", "qdd1", "m1", "R"),
             {"q2": 60, "q3": 30, "qd1": 90, "qdd1": 180}),
    5: Setup("Link 2 swinging while the column turns", "no-offsets",
             (*_ANGLES, "qd1", "qd2", "qdd2", "m2", "l2"), {"q2": 60, "qd1": 90, "qd2": 60}),
    6: Setup("Link 3 on the end of link 2", "no-offsets",
             (*_ANGLES, "qd2", "qd3", "qdd3", "m3", "l3"), {"q2": 60, "q3": 45, "qd2": 60}),
    7: Setup("Holding the arm against gravity", "no-offsets", (*_ANGLES, "m2", "m3", "gz"),
             {"q2": 90, "q3": 0}),
    8: Setup("Carrying loads", "no-offsets", (*_ANGLES, "qdd2", "qdd3", "M2", "M3"),
             {"q2": 90, "q3": -30, "qdd2": 120}, (("M2", 1.0), ("M3", 2.0))),
    9: Setup("The device with offsets", "offsets",
             (*_ANGLES, "qd1", "qdd1", "qd2", "delta2", "delta3"),
             {"q2": 60, "q3": 30, "qd1": 90, "qdd1": 180, "qd2": 45}),
    10: Setup("The whole arm", "offsets-loaded", (*STATE_KEYS, "M3"),
              {"q2": 60, "q3": 30, "qd1": 60, "qd2": 45, "qd3": -30, "qdd1": 90, "qdd2": 90}),
}
#: The standalone page (``chain3dof explore``): every state slider and every parameter.
STANDALONE = (*STATE_KEYS, *PARAMETERS.keys(), "gz")


def _slider(key, value):
    label, unit, low, high, step, factor = SLIDERS[key]
    group = GROUPS.get(key.rstrip("123"), "parameters") if key in STATE_KEYS else "parameters"
    return {"key": key, "label": label, "unit": unit, "min": low, "max": high, "step": step,
            "factor": factor, "group": group, "value": value}


def _display(arm, key):
    """The arm's value for a parameter slider, in the slider's unit."""
    return arm.gravity[2] if key == "gz" else getattr(arm, key)


def scene_commands():
    """The explorer's meshcat scene, recorded: one unit-sized piece per drawn part (cylinders
    of height and radius 1, unit spheres, a unit box) under ``/meshcat/explorer``, which
    ``explorer.js`` places and scales from the joint positions; the view as
    :func:`~chain3dof_cli.scene.animation.draw_arm` sets it.  Base64 of meshcat's packed
    commands, as :func:`~chain3dof_cli.scene.recording.scene_page` replays them.

    >>> import umsgpack
    >>> kinds = [umsgpack.unpackb(base64.b64decode(c))["type"] for c in scene_commands()]
    >>> kinds.count("set_object")   # column, stripe, two offsets, two links, two loads, floor
    9
    """
    g = meshcat_module().geometry
    vis, window = recording_visualizer()
    root = vis["explorer"]
    pieces = {"column": (g.Cylinder(1.0, 1.0), "column"), "stripe": (g.Box([1, 1, 1]), "stripe"),
              "offset2": (g.Cylinder(1.0, 1.0), "offset"), "link2": (g.Cylinder(1.0, 1.0), "link2"),
              "offset3": (g.Cylinder(1.0, 1.0), "offset"), "link3": (g.Cylinder(1.0, 1.0), "link3"),
              "load2": (g.Sphere(1.0), "load2"), "load3": (g.Sphere(1.0), "load3")}
    for name, (shape, colour) in pieces.items():
        root[name].set_object(shape, g.MeshLambertMaterial(color=COLOURS[colour]))
    root["floor"].set_object(g.Cylinder(1.0, 1.0), g.MeshLambertMaterial(
        color=COLOURS["floor"], opacity=0.6, transparent=True))
    vis["/Grid"].set_property("visible", False)
    vis["/Axes"].set_property("visible", False)
    vis["/Background"].set_property("top_color", [0.98, 0.98, 0.99])
    vis["/Background"].set_property("bottom_color", [0.80, 0.84, 0.88])
    return [base64.b64encode(c).decode("ascii") for c in window.commands()]


def explorer_config(chapter=None, arm=None):
    """Everything ``explorer.js`` needs, JSON-ready: the arm (SI), the sliders and the fixed
    state (display units), the scene and the camera.  ``chapter`` picks a setup of
    :data:`CHAPTERS`; without one every slider shows (the standalone page).

    The loads chapter's: its arm and opening state, its two parameter sliders (kg), and the
    drawing's sizes, which are :data:`~chain3dof_cli.scene.animation.SCENE_SIZES` (the page
    holds no copy of its own):

    >>> config = explorer_config(chapter=8)
    >>> config["arm"]["M3"], config["state"]["q2"], config["state"]["qdd2"]
    (2.0, 90.0, 120.0)
    >>> [(s["key"], s["unit"], s["min"], s["max"], s["value"]) for s in config["sliders"]
    ...  if s["group"] == "parameters"]
    [('M2', 'kg', 0, 10, 1.0), ('M3', 'kg', 0, 10, 2.0)]
    >>> config["drawing"]["density"], config["drawing"]["floor_reach"]
    (2000.0, 1.1)
    """
    setup = CHAPTERS[chapter] if chapter is not None else None
    if arm is None:
        arm = preset(setup.preset).with_values(dict(setup.values)) if setup else preset(
            "no-offsets")
    keys = setup.sliders if setup else STANDALONE
    state = {key: float((setup.state if setup else {}).get(key, 0)) for key in STATE_KEYS}
    sliders = [_slider(key, state[key] if key in STATE_KEYS else _display(arm, key))
               for key in keys]
    right, up, forward = view_axes(arm)
    return {"chapter": chapter, "title": setup.title if setup else "The arm explorer",
            "arm": arm.values(), "state": state, "sliders": sliders,
            "drawing": {"density": DRAWING_DENSITY, "thinnest": THINNEST_ROD,
                        "column_out": COLUMN_OUT, **SCENE_SIZES},
            "camera": {"right": right.tolist(), "up": up.tolist(), "forward": forward.tolist(),
                       "margin": FRAME_MARGIN, "fov": FIELD_OF_VIEW},
            "scene": scene_commands()}


def explorer_html(chapter=None, arm=None):
    """The explorer's element: a ``<div class="arm-explorer">`` holding its configuration,
    which ``explorer.js`` (with ``generated.js`` and meshcat's viewer loaded) fills in.

    >>> html_text = explorer_html(chapter=9)
    >>> html_text.startswith('<div class="arm-explorer"'), '"delta2"' in html_text
    (True, True)
    """
    name = f"chapter {chapter}" if chapter is not None else "the arm"
    return _element(explorer_config(chapter, arm), f"Arm explorer for {name}")


def explorer(chapter=None, arm=None):
    """The explorer in a book's code cell (IPython HTML): ``explorer(chapter=4)``.

    The page loads meshcat's viewer (after it has loaded itself: ``explorer.js`` fetches
    it) from the copy the book serves beside its animations
    (:data:`~chain3dof_cli.scene.animation.SITE_FOLDER`); ``generated.js``, ``explorer.js``
    and ``explorer.css`` come with every page (the book's ``explorer`` extension).  In a
    notebook outside a book see :func:`shown`.

    The column chapter's explorer, as a chapter in ``chapters/`` of a book shows it: the
    element with its configuration, then the viewer from the site's copy:

    >>> import os, tempfile
    >>> here, book = os.getcwd(), Path(tempfile.mkdtemp())
    >>> _ = (book / "_config.yml").write_text("title: A book\\n")
    >>> (book / "chapters").mkdir()
    >>> try:                       # a failing call must not leave the suite elsewhere
    ...     os.chdir(book / "chapters")
    ...     cell = explorer(chapter=4)
    ... finally:
    ...     os.chdir(here)
    >>> cell.data.startswith('<div class="arm-explorer"')
    True
    >>> print(cell.data[cell.data.rindex("<script"):])
    <script class="arm-explorer-viewer" type="text/plain" data-src="../_static/animations/main.min.js"></script>
    """
    name = f"Arm explorer for chapter {chapter}" if chapter is not None else "Arm explorer"
    return shown(explorer_html(chapter, arm), name, viewer=True)


def shown(element, name, viewer=False):
    """An explorer's element as a cell shows it (IPython HTML).  In a book the element goes
    in the page, which the book's ``explorer`` extension gives the scripts (``viewer``: it also
    loads the book's one copy of meshcat's viewer); in a notebook outside a book, where nothing
    serves them, the element is written as a page of its own with everything inlined, in
    ``explorers/`` beside the notebook, and shown in an iframe.

    In a notebook's folder outside any book, the offsets chapter's explorer becomes a page of
    its own (about 0.9 MB, meshcat's viewer inlined):

    >>> import os, tempfile
    >>> here, notebook = os.getcwd(), Path(tempfile.mkdtemp())
    >>> try:                       # a failing call must not leave the suite elsewhere
    ...     os.chdir(notebook)
    ...     cell = shown(explorer_html(chapter=9), "Arm explorer for chapter 9")
    ... finally:
    ...     os.chdir(here)
    >>> cell.data[:65]
    '<div><iframe src="explorers/arm-explorer-for-chapter-9.html" titl'
    >>> page = (notebook / "explorers" / "arm-explorer-for-chapter-9.html").read_text()
    >>> page.count("<script"), '"delta2":0.12' in page
    (7, True)
    """
    from IPython.display import HTML

    try:
        root = book_root()
    except FileNotFoundError:
        path = Path("explorers") / (re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-") + ".html")
        path.parent.mkdir(exist_ok=True)
        write_text(path, explorer_page(element=element, title=name), "explorer page")
        # in a div: IPython warns of a bare <iframe> (its IFrame cannot set the border)
        return HTML(f'<div><iframe src="{html.escape(path.as_posix())}" '
                    f'title="{html.escape(name)}" '
                    f'style="width: 100%; height: 760px; border: 1px solid #ccc;"></iframe></div>')
    if not viewer:
        return HTML(element)
    served = root / SITE_FOLDER / SHARED_SCRIPT
    src = Path(os.path.relpath(served, Path.cwd().resolve())).as_posix()
    # fetched by explorer.js after the page has loaded: the chapter reads first
    return HTML(element + f'<script class="arm-explorer-viewer" type="text/plain" '
                f'data-src="{html.escape(src)}"></script>')


#: The move-duration slider (:func:`move_explorer`): seconds.
DURATION = {"key": "T", "label": "T", "unit": "s", "min": 0.2, "max": 5.0, "step": 0.05,
            "factor": 1.0, "group": "duration"}


def move_config(arm, start, end, duration=0.5, samples=201):
    """What ``explorer.js`` needs to redraw a rest-to-rest move's torques for any duration:
    the move of :func:`~chain3dof_cli.motion.trajectory.rest_to_rest` sampled once for
    ``T = 1 s`` (the times, angles, rates and accelerations at u = t/T); the page runs it in
    time T by the chain rule (rates / T, accelerations / T^2) and the kernel.

    >>> from chain3dof_cli.parameters import preset
    >>> c = move_config(preset("offsets"), [0, 0.5, 1.0], [2.0, 1.5, 0.0], samples=3)
    >>> c["u"], c["qd"][1]       # halfway, the fastest: 30/16 of each joint's change per second
    ([0.0, 0.5, 1.0], [3.75, 1.875, -1.875])
    """
    from ..motion.model import rest_to_rest

    unit = rest_to_rest(start, end, 1.0, samples)
    rows = lambda a: [[float(x) for x in row] for row in a]
    return {"kind": "move", "title": "One move, any duration", "arm": arm.values(),
            "u": [float(x) for x in unit.t], "q": rows(unit.q), "qd": rows(unit.qd),
            "qdd": rows(unit.qdd), "sliders": [dict(DURATION, value=float(duration))]}


def vocabulary():
    """The labels and colours of the terms and bodies (:mod:`chain3dof_cli.labels`), as every
    explorer's configuration carries them, so the page draws what the charts and figures draw.

    >>> vocabulary()["names"]["coriolis"], vocabulary()["colours"]["link2"]
    ('Coriolis', '#D55E00')
    """
    return {"names": {**series_labels(), **BODY_LABELS},
            "colours": {**series_colours(), **BODY_COLOURS}}


def _element(config, name):
    config = {**config, "vocabulary": vocabulary()}
    text = json.dumps(config, separators=(",", ":")).replace("</", "<\\/")   # cannot end its <script>
    return (f'<div class="arm-explorer" role="group" aria-label="{html.escape(name)}">'
            f'<script type="application/json" class="arm-explorer-config">{text}</script>'
            f'<noscript>The explorer computes in the browser and needs JavaScript.</noscript>'
            f'</div>')


def move_explorer(arm, start, end, duration=0.5):
    """A book cell's move-duration slider (IPython HTML): the torques of the rest-to-rest move
    from ``start`` to ``end`` (rad) redrawn for the duration chosen, with the largest dynamic
    term and gravity at each joint and the duration below which the dynamics dominate.

    The offsets device moved from (0, 0.5, 1.0) to (2.0, 1.5, 0.0) rad, starting at 0.8 s, in
    a notebook outside a book (see :func:`shown`); the page carries the move sampled for
    T = 1 s and the slider's starting duration:

    >>> import os, tempfile
    >>> from chain3dof_cli.parameters import preset
    >>> here, notebook = os.getcwd(), Path(tempfile.mkdtemp())
    >>> try:                       # a failing call must not leave the suite elsewhere
    ...     os.chdir(notebook)
    ...     cell = move_explorer(preset("offsets"), [0, 0.5, 1.0], [2.0, 1.5, 0.0], duration=0.8)
    ... finally:
    ...     os.chdir(here)
    >>> page = (notebook / "explorers" / "move-duration-explorer.html").read_text()
    >>> config = json.loads(page.split('class="arm-explorer-config">')[1].split("</script>")[0])
    >>> config["kind"], config["q"][-1], config["sliders"][0]["value"]
    ('move', [2.0, 1.5, 0.0], 0.8)
    """
    return shown(_element(move_config(arm, start, end, duration), "Move-duration explorer"),
                 "Move-duration explorer")


#: The control explorer's speed slider: how many times faster than the demo's base duration.
SPEED = {"key": "speed", "label": "speed", "unit": "×", "min": 0.25, "max": 8.0, "step": 0.25,
         "factor": 1.0, "group": "move"}
#: What the control explorer's model may leave out: name -> (label, parameters set to zero).
MODELS = {"exact": ("the exact model", ()), "no-load": ("a model without the load M₃", ("M3",))}
CONTROLLER_NAMES = {"none": "none: free motion, dropped from the pose",
                    "hold": "hold: gravity of the model", "pd": "PD feedback alone",
                    "computed-torque": "computed torque + PD (the memo's inverse plant)"}


def control_config(arm, demo="reach", control="pd", speed=1.0, settle=0.5, least=2.0):
    """What ``explorer.js`` needs for the control chapter's explorer: the arm, the one-way
    moves of :data:`chain3dof_cli.motion.demos.DEMOS` (start, goal, base duration), the
    controllers and their gains, and the models a controller may believe in.  The page runs
    ``chain3dof simulate --demo D --speed S --control C [--model-param M3=0]`` itself
    (``dynamics.js``): the same laws on the same kernel, with a fixed-step integrator, for
    ``settle`` seconds after the move and ``least`` seconds in all at the least.

    >>> c = control_config(preset("offsets-loaded"))
    >>> sorted(c["demos"]), c["models"]["no-load"]["zero"]
    (['lift', 'reach', 'swing'], ['M3'])
    """
    from ..motion.demos import DEMOS
    from ..motion.simulation import CONTROLLERS, DEFAULT_KD, DEFAULT_KP

    return {"kind": "control", "title": "Tracking a move, computed in the page",
            "arm": arm.values(), "settle": settle, "least": least, "kp": list(DEFAULT_KP), "kd": list(DEFAULT_KD),
            "demos": {name: _move(d) for name, d in DEMOS.items() if not d.returns},
            "controllers": {name: CONTROLLER_NAMES[name] for name in CONTROLLERS},
            "models": {name: {"label": label, "zero": list(zero)}
                       for name, (label, zero) in MODELS.items()},
            "choices": {"demo": demo, "control": control, "model": "exact"},
            "sliders": [dict(SPEED, value=float(speed))]}


def _move(demo):
    """A one-way demo move (a :func:`~chain3dof_cli.motion.model.point_to_point`) as the page
    rebuilds it: its title (the menu's label: it names the move already), start and goal
    angles (rad) and duration (s), read off the motion.

    >>> from chain3dof_cli.motion.demos import DEMOS
    >>> _move(DEMOS["lift"])
    {'label': 'Lift: from hanging down to raised up', 'start': [0.0, 2.6, 0.3], 'goal': [0.0, 0.5, 1.0], 'duration': 2.0}
    """
    motion = demo.motion()
    return {"label": demo.title, "start": [float(x) for x in motion.at(motion.start)[0]],
            "goal": [float(x) for x in motion.at(motion.end)[0]], "duration": motion.duration}


def control_explorer(arm, **choices):
    """The control chapter's explorer (IPython HTML): pick a demo move, a controller, its
    model and the speed; the page simulates the arm and charts each joint's tracking error.

    ``offsets-loaded`` lifting, under computed torque, in a notebook outside a book (see
    :func:`shown`):

    >>> import os, tempfile
    >>> from chain3dof_cli.parameters import preset
    >>> here, notebook = os.getcwd(), Path(tempfile.mkdtemp())
    >>> try:                       # a failing call must not leave the suite elsewhere
    ...     os.chdir(notebook)
    ...     cell = control_explorer(preset("offsets-loaded"), demo="lift", control="computed-torque")
    ... finally:
    ...     os.chdir(here)
    >>> page = (notebook / "explorers" / "control-explorer.html").read_text()
    >>> config = json.loads(page.split('class="arm-explorer-config">')[1].split("</script>")[0])
    >>> config["choices"], config["demos"]["lift"]["duration"]
    ({'demo': 'lift', 'control': 'computed-torque', 'model': 'exact'}, 2.0)
    """
    return shown(_element(control_config(arm, **choices), "Control explorer"), "Control explorer")


def kernel_script_path():
    """The page kernel, ``kernels/generated.js``.

    >>> path = kernel_script_path()
    >>> path.name, path.read_text().startswith("/* Generated by `make generate`")
    ('generated.js', True)
    """
    return HERE.parent / "kernels" / "generated.js"


def assets():
    """File name -> source path of what a page with explorers serves from its ``_static``.

    >>> {name: path.relative_to(HERE.parent).as_posix() for name, path in assets().items()}
    {'chain3dof.js': 'kernels/generated.js', 'dynamics.js': 'scene/assets/dynamics.js', 'framing.js': 'scene/assets/framing.js', 'explorer.js': 'scene/assets/explorer.js', 'explorer.css': 'scene/assets/explorer.css'}
    """
    return {"chain3dof.js": kernel_script_path(), "dynamics.js": DYNAMICS,
            "framing.js": FRAMING_SCRIPT, "explorer.js": SCRIPT, "explorer.css": STYLE}


def explorer_page(arm=None, chapter=None, element=None, title="The arm explorer"):
    """One HTML page holding the explorer (or another explorer ``element``) and everything it
    runs on (meshcat's viewer, the kernel, the explorer's script and style): it works opened
    from disk, with no network.

    ``offsets-loaded``'s page: the style and five scripts inlined, nothing loaded by URL:

    >>> text = explorer_page(preset("offsets-loaded"))
    >>> tags = [line for line in text.splitlines() if line.startswith(("<script", "<style"))]
    >>> tags, re.search(r"<script[^>]*src=", text), '"M3":2.0' in text
    (['<style>', '<script>', '<script>', '<script>', '<script>', '<script>'], None, True)
    """
    inline = lambda path, tag: f"<{tag}>\n{path.read_text(encoding='utf-8')}\n</{tag}>"
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>chain3dof: {html.escape(title)}</title>
<link rel="icon" href="data:,">
{inline(STYLE, "style")}
</head>
<body class="arm-explorer-page">
<main>
<h1>{html.escape(title)}</h1>
<p>The three-joint arm of MIT AI Memo 478. Move a slider (or type a number) and the torque
each joint's actuator must supply is recomputed, term by term and body by body, from the
derivation's own arithmetic; the link in the address bar keeps the state.</p>
{element or explorer_html(chapter, arm)}
</main>
{inline(viewer_script_path(), "script")}
{inline(kernel_script_path(), "script")}
{inline(DYNAMICS, "script")}
{inline(FRAMING_SCRIPT, "script")}
{inline(SCRIPT, "script")}
</body>
</html>
"""


def write_explorer(path, arm=None, chapter=None):
    """Write the standalone explorer page of ``arm`` to ``path`` (atomically); returns it.

    >>> import tempfile
    >>> from chain3dof_cli.parameters import preset
    >>> page = write_explorer(Path(tempfile.mkdtemp()) / "e.html", preset("offsets"))
    >>> text = page.read_text(encoding="utf-8")
    >>> "MeshCat" in text and "window.chain3dof" in text and '"delta2":0.12' in text
    True
    """
    from ..files import write_text

    write_text(path, explorer_page(arm, chapter))
    return Path(path)
