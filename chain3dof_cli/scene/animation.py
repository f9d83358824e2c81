"""The arm moving in 3D: a meshcat scene drawn from an :class:`~chain3dof_cli.parameters.Arm`,
animated along a joint trajectory, with the actuator torques of each joint, term by term,
charted in step with the motion; written as a page that plays with no server and no network.

The scene follows the memo's figures: the column (figure 4) a cylinder of the arm's ``R`` and
``H`` from z = -H to 0, with a stripe so its turning shows; links 2 and 3 thin rods; in a
device with offsets (figures 9 to 13) the sideways members from the column's axis to link 2
and from link 2 to link 3 drawn as rods too; the loads ``M2``, ``M3`` spheres whose volume is
proportional to their mass; each joint's axis an arrow pointing the way its angle increases.
Every pose is taken from :func:`chain3dof_cli.geometry.joint_positions`.

Three ways to use it:

- ``write_animation(path, arm, trajectory)``: one page; standalone (viewer inlined) by default;
- ``embed(demo_or_trajectory, arm, name)`` in a book's code cell: writes the page beside the
  book's pages, sharing one copy of meshcat's script, and returns an ``<iframe>``;
- ``live_view(arm, demo_or_trajectory)`` in a notebook: the same scene in a live meshcat
  viewer (starts meshcat's local server; show it with ``vis.jupyter_cell()``).
"""

import html
import json
import math
import os
from pathlib import Path

import numpy as np

from ..motion.demos import DEMOS, demo
from ..files import write_text
from ..geometry import joint_positions
from .recording import (SHARED_SCRIPT, meshcat_module, recording_visualizer, scene_page,
                              share_viewer_script)
from ..labels import BODY_COLOURS, as_integer
from .torque_panel import PANEL_SCRIPT, PANEL_STYLE, panel_body, panel_data
from ..motion.trajectory import Trajectory

#: Density (kg/m^3) at which rods and loads are drawn, so that size shows mass.
DRAWING_DENSITY = 2000.0
THINNEST_ROD = 0.008   # m: a massless link is still drawn
#: The sizes of the scene's own pieces, relative to the arm: the column's stripe (width and depth
#: as fractions of the column's radius R, its centre that far out) and the floor disc at the
#: column's foot (its thickness in m, its radius as a multiple of the arm's reach).  The explorer
#: is given this table (and the density) in its configuration, so explorer.js holds no copy.
SCENE_SIZES = {"stripe_width": 0.25, "stripe_depth": 0.3, "stripe_out": 0.92,
               "floor_thickness": 0.004, "floor_reach": 1.1}
AXIS_RADIUS = 0.006   # m: the shaft of each joint axis's arrow
ARROW_HEAD = 2.5      # an arrow head's radius, in shaft radii
#: How far the column's stripe stands from its axis at most, in column radii R.
COLUMN_OUT = max(1.0, math.hypot(SCENE_SIZES["stripe_out"] + SCENE_SIZES["stripe_width"] / 2,
                                 SCENE_SIZES["stripe_depth"] / 2))
FRAME_RATE = 60.0      # keyframes per second at most
MAX_FRAMES = 1500      # long trajectories are thinned to this many keyframes

#: Colours of the scene: each body as in every chart (:mod:`chain3dof_cli.labels`), then the
#: scene's own pieces (the column's stripe that shows it turning, offsets, axes, the floor).
COLOURS = {**{name: as_integer(colour) for name, colour in BODY_COLOURS.items()},
           "stripe": 0xe0a030, "offset": 0x7a7a7a, "axis": 0x303030, "floor": 0xc8ccd0}
#: The page script that places the camera (:func:`framing`, and the explorer's view).
FRAMING_SCRIPT = Path(__file__).resolve().parent / "assets" / "framing.js"
#: The nodes whose transforms are animated: one frame per moving body.
BODIES = ("column", "link2", "link3")


def body_frames(arm, q):
    """World transforms (4x4, float64) of the column, link 2 and link 3 at angles ``q`` (rad,
    ``(3,)`` or ``(N, 3)``), built from the joint positions.

    Column: x radial, y sideways, z up, origin at joint 2.  Links: origin where the link starts
    (shoulder, forearm), y along the link, x sideways (the joint's axis), z = x cross y.

    >>> from chain3dof_cli.parameters import Arm
    >>> f = body_frames(Arm(l2=0.5), [0.0, math.pi / 2, 0.0])
    >>> (f["link2"] @ [0.0, 0.5, 0.0, 1.0]).round(12).tolist()   # link 2's end, straight out
    [0.5, 0.0, 0.0, 1.0]
    """
    p = joint_positions(arm, q)
    shape = p.shoulder.shape[:-1]

    def frame(x, y, z, origin):
        out = np.zeros(shape + (4, 4))
        out[..., :3, 0], out[..., :3, 1], out[..., :3, 2], out[..., :3, 3] = x, y, z, origin
        out[..., 3, 3] = 1.0
        return out

    up = np.broadcast_to([0.0, 0.0, 1.0], p.radial.shape)
    along2 = (p.elbow - p.shoulder) / arm.l2
    along3 = (p.tip - p.forearm) / arm.l3
    return {
        "column": frame(p.radial, p.sideways, up, np.zeros_like(p.radial)),
        "link2": frame(p.sideways, along2, np.cross(p.sideways, along2), p.shoulder),
        "link3": frame(p.sideways, along3, np.cross(p.sideways, along3), p.forearm),
    }


def _placing(a, b):
    """The transform that puts a y-axis cylinder of height |b - a| centred at the origin (as
    three.js draws one) between local points ``a`` and ``b``."""
    tf = meshcat_module().transformations
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    d = (b - a) / np.linalg.norm(b - a)
    y = np.array([0.0, 1.0, 0.0])
    axis = np.cross(y, d)
    if np.linalg.norm(axis) < 1e-12:
        turn = tf.identity_matrix() if d[1] > 0 else tf.rotation_matrix(math.pi, [1.0, 0, 0])
    else:
        turn = tf.rotation_matrix(math.atan2(np.linalg.norm(axis), d @ y), axis)
    return tf.translation_matrix((a + b) / 2) @ turn


def _rod(node, a, b, radius, colour, opacity=1.0):
    g = meshcat_module().geometry
    length = float(np.linalg.norm(np.subtract(b, a)))
    node.set_object(g.Cylinder(length, radius),
                    g.MeshLambertMaterial(color=colour, opacity=opacity,
                                          transparent=opacity < 1.0))
    node.set_transform(_placing(a, b))


def _arrow(node, a, b, radius, colour):
    """A shaft from ``a`` to ``b`` with a cone at ``b``."""
    g = meshcat_module().geometry
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    head = min(0.3 * np.linalg.norm(b - a), 6 * radius)
    neck = b - head * (b - a) / np.linalg.norm(b - a)
    _rod(node["shaft"], a, neck, radius, colour)
    node["head"].set_object(g.Cylinder(head, radiusTop=0.0, radiusBottom=ARROW_HEAD * radius),
                            g.MeshLambertMaterial(color=colour))
    node["head"].set_transform(_placing(neck, b))


def rod_radius(mass, length):
    """Drawn radius (m) of a rod of ``mass`` (kg) and ``length`` (m) at the drawing density.

    Link 2 of the memo's first device (2 kg, 0.5 m):

    >>> round(rod_radius(2.0, 0.5), 4)
    0.0252
    """
    return max(THINNEST_ROD, math.sqrt(mass / (DRAWING_DENSITY * math.pi * length)))


def load_radius(mass):
    """Drawn radius (m) of a load of ``mass`` (kg): its volume is mass / drawing density.

    The loads of ``offsets-loaded``, M2 = 1 kg and M3 = 2 kg:

    >>> round(load_radius(1.0), 4), round(load_radius(2.0), 4)
    (0.0492, 0.062)
    """
    return (3 * mass / (4 * math.pi * DRAWING_DENSITY)) ** (1 / 3)


def drawn_sizes(arm):
    """The sizes (m) at which ``arm`` is drawn, in the scene and in the explorer: the rods'
    and loads' radii (size shows mass, :func:`rod_radius`, :func:`load_radius`), the stripe
    box on the column (x radial, y sideways, z up) and the floor disc.

    ``offsets-loaded``: R = 0.1 m, H = 0.5 m, links of 2 kg and 1.5 kg, each 0.5 m long,
    loads M2 = 1 kg and M3 = 2 kg, offsets 0.12 m and 0.06 m (reach 1.18 m):

    >>> from chain3dof_cli.parameters import preset
    >>> sizes = drawn_sizes(preset("offsets-loaded"))
    >>> [round(sizes[name], 4) for name in ("rod2", "rod3", "load2", "load3")]
    [0.0252, 0.0219, 0.0492, 0.062]
    >>> round(sizes["floor_radius"], 4), sizes["floor_thickness"]     # 1.1 times the reach
    (1.298, 0.004)
    >>> [round(x, 3) for x in sizes["stripe"]]     # the stripe: 2.5 cm by 3 cm, the column's height
    [0.025, 0.03, 0.5]
    """
    reach = arm.l2 + arm.l3 + abs(arm.delta2) + abs(arm.delta3)
    return {"rod2": rod_radius(arm.m2, arm.l2), "rod3": rod_radius(arm.m3, arm.l3),
            "load2": load_radius(arm.M2), "load3": load_radius(arm.M3),
            "floor_radius": SCENE_SIZES["floor_reach"] * reach,
            "floor_thickness": SCENE_SIZES["floor_thickness"],
            "stripe": [SCENE_SIZES["stripe_width"] * arm.R, SCENE_SIZES["stripe_depth"] * arm.R,
                       arm.H]}


def draw_arm(vis, arm):
    """Set the arm's objects into meshcat visualizer ``vis`` (under ``vis["arm"]``), each body
    in its own frame (see :func:`body_frames`), and the view: the grid as the floor at the
    column's foot, the camera looking at the arm from outside its reach.

    >>> from chain3dof_cli.parameters import preset
    >>> arm = preset("offsets-loaded")
    >>> from chain3dof_cli.scene.recording import recording_visualizer
    >>> import umsgpack
    >>> vis, window = recording_visualizer()          # records; no server, no browser
    >>> draw_arm(vis, arm)
    >>> commands = [umsgpack.unpackb(c) for c in window.commands()]
    >>> len(commands), commands[0]["type"], commands[0]["path"]
    (35, 'set_object', '/meshcat/arm/column/cylinder')
    """
    g = meshcat_module().geometry
    root = vis["arm"]
    sizes = drawn_sizes(arm)
    r2, r3 = sizes["rod2"], sizes["rod3"]

    column = root["column"]
    _rod(column["cylinder"], [0.0, 0.0, -arm.H], [0.0, 0.0, 0.0], arm.R, COLOURS["column"])
    column["stripe"].set_object(g.Box(sizes["stripe"]),
                                g.MeshLambertMaterial(color=COLOURS["stripe"]))
    column["stripe"].set_transform(meshcat_module().transformations.translation_matrix(
        [SCENE_SIZES["stripe_out"] * arm.R, 0.0, -arm.H / 2]))
    for name, (body, tail, head) in _axis_ends(arm).items():
        _arrow((root if body is None else root[body])[name], tail, head, AXIS_RADIUS,
               COLOURS["axis"])

    link2 = root["link2"]
    _rod(link2["rod"], [0.0, 0.0, 0.0], [0.0, arm.l2, 0.0], r2, COLOURS["link2"])
    if arm.delta2:
        _rod(link2["offset"], [-arm.delta2, 0.0, 0.0], [0.0, 0.0, 0.0], r2, COLOURS["offset"])
    step = arm.delta3 - arm.delta2
    if arm.M2 > 0:
        link2["load"].set_object(g.Sphere(sizes["load2"]),
                                 g.MeshLambertMaterial(color=COLOURS["load2"]))
        link2["load"].set_transform(
            meshcat_module().transformations.translation_matrix([0.0, arm.l2, 0.0]))

    link3 = root["link3"]
    _rod(link3["rod"], [0.0, 0.0, 0.0], [0.0, arm.l3, 0.0], r3, COLOURS["link3"])
    if step:
        _rod(link3["offset"], [-step, 0.0, 0.0], [0.0, 0.0, 0.0], r3, COLOURS["offset"])
    if arm.M3 > 0:
        link3["load"].set_object(g.Sphere(sizes["load3"]),
                                 g.MeshLambertMaterial(color=COLOURS["load3"]))
        link3["load"].set_transform(
            meshcat_module().transformations.translation_matrix([0.0, arm.l3, 0.0]))

    tf = meshcat_module().transformations
    # A floor disc at the column's foot, the size of the arm's reach, instead of meshcat's
    # 20 m grid, which from a camera this close is seen only as lines at the horizon.
    vis["/Grid"].set_property("visible", False)
    floor = root["floor"]
    floor.set_object(g.Cylinder(sizes["floor_thickness"], sizes["floor_radius"]),
                     g.MeshLambertMaterial(color=COLOURS["floor"], opacity=0.6,
                                           transparent=True))
    floor.set_transform(tf.translation_matrix([0.0, 0.0, -arm.H - sizes["floor_thickness"] / 2])
                        @ tf.rotation_matrix(math.pi / 2, [1.0, 0.0, 0.0]))
    vis["/Axes"].set_property("visible", False)
    vis["/Background"].set_property("top_color", [0.98, 0.98, 0.99])
    vis["/Background"].set_property("bottom_color", [0.80, 0.84, 0.88])
    eye, _target = camera_view(arm)
    vis["/Cameras/default/rotated/<object>"].set_property("position", _rotated(eye))


def camera_view(arm):
    """Where the camera is and what it looks at (world coordinates, m): outside the arm's
    reach, a little above joint 2, aimed at the middle of the column-and-arm's extent.

    >>> from chain3dof_cli.parameters import preset
    >>> arm = preset("offsets-loaded")
    >>> eye, target = camera_view(arm)
    >>> eye.round(3).tolist(), target.round(3).tolist()
    ([1.446, 1.112, 0.609], [0.0, 0.0, -0.225])
    """
    reach = arm.l2 + arm.l3 + abs(arm.delta2) + abs(arm.delta3)
    target = np.array([0.0, 0.0, -0.45 * arm.H])
    direction = np.array([1.3, 1.0, 0.75])
    eye = target + 1.7 * max(reach, arm.H) * direction / np.linalg.norm(direction)
    return eye, target


def body_points(arm, q):
    """World points (m) that bound the drawn bodies at angles ``q`` (rad, ``(N, 3)``), shaped
    ``(N, 8, 3)``: the column's foot and top, link 2's ends and its offset's start, link 3's
    ends and its offset's start (the loads sit at the links' ends)

    >>> from chain3dof_cli.parameters import Arm
    >>> tip = body_points(Arm(l2=0.5, l3=0.4), [[0.0, math.pi / 2, 0.0]])[0, 6]
    >>> tip.round(12).tolist()                     # the arm straight out along x
    [0.9, 0.0, 0.0]
    """
    frames = body_frames(arm, np.atleast_2d(np.asarray(q, dtype=np.float64)))
    step = arm.delta3 - arm.delta2
    local = {"column": [(0.0, 0.0, -arm.H), (0.0, 0.0, 0.0)],
             "link2": [(0.0, 0.0, 0.0), (0.0, arm.l2, 0.0), (-arm.delta2, 0.0, 0.0)],
             "link3": [(0.0, 0.0, 0.0), (0.0, arm.l3, 0.0), (-step, 0.0, 0.0)]}
    points = [frames[body][..., :3, :3] @ np.asarray(p) + frames[body][..., :3, 3]
              for body, ps in local.items() for p in ps]
    return np.stack(points, axis=-2)


def view_axes(arm):
    """The camera's right, up and forward unit vectors (world coordinates): it looks along
    :func:`camera_view`'s direction, the world's z up in its picture.

    >>> from chain3dof_cli.parameters import preset
    >>> [v.round(3).tolist() for v in view_axes(preset("offsets-loaded"))]
    [[-0.61, 0.793, 0.0], [-0.33, -0.254, 0.909], [-0.721, -0.554, -0.416]]
    """
    eye, target = camera_view(arm)
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    return right, np.cross(right, forward), forward


def _axis_ends(arm):
    """Each joint axis's arrow as drawn: (the body it is fixed to, or None for the world; its
    tail; its head), in that body's frame (m)."""
    spread2 = sorted((0.0, arm.delta2))
    spread3 = sorted((0.0, arm.delta3 - arm.delta2))
    return {"axis1": (None, [0.0, 0.0, -arm.H - 0.1], [0.0, 0.0, 0.2]),
            "axis2": ("column", [0.0, spread2[0] - 0.12, 0.0], [0.0, spread2[1] + 0.12, 0.0]),
            "axis3": ("link2", [spread3[0] - 0.1, arm.l2, 0.0], [spread3[1] + 0.1, arm.l2, 0.0])}


def column_radius(arm):
    """Radius (m) about the column's axis that holds the column and its stripe, which stands
    a little proud of it (:data:`SCENE_SIZES`).

    >>> from chain3dof_cli.parameters import preset
    >>> round(column_radius(preset("offsets-loaded")), 4)        # R = 0.1 m
    0.1056
    """
    return arm.R * COLUMN_OUT


def drawn_spheres(arm, q):
    """Spheres that hold every drawn piece of the arm (not the floor) at angles ``q`` (rad,
    ``(N, 3)``): ``(centres (N, 14, 3), radii (14,))`` in m.  The centres are
    :func:`body_points` and the ends of the three axis arrows; each rod, load, column and
    arrow lies inside the convex hull of the spheres at its ends, so a view that holds the
    spheres holds the drawing.

    ``offsets-loaded`` straight out: the tip's sphere is load 3's (M3 = 2 kg), the column's a
    little wider than R for its stripe:

    >>> from chain3dof_cli.parameters import preset
    >>> centres, radii = drawn_spheres(preset("offsets-loaded"), [[0.0, math.pi / 2, 0.0]])
    >>> centres.shape, centres[0, 6].round(3).tolist(), radii[[6, 0]].round(4).tolist()
    ((1, 14, 3), [1.0, 0.06, 0.0], [0.062, 0.1056])
    """
    q = np.atleast_2d(np.asarray(q, dtype=np.float64))
    sizes, frames = drawn_sizes(arm), body_frames(arm, q)
    r2, r3, column = sizes["rod2"], sizes["rod3"], column_radius(arm)
    radii = [column, column, r2, max(r2, sizes["load2"]), r2,
             r3, max(r3, sizes["load3"]), r3]
    ends = []
    for body, tail, head in _axis_ends(arm).values():
        for local in (tail, head):
            if body is None:
                ends.append(np.broadcast_to(local, (len(q), 3)))
            else:
                ends.append(frames[body][..., :3, :3] @ local + frames[body][..., :3, 3])
            radii.append(ARROW_HEAD * AXIS_RADIUS)
    centres = np.concatenate([body_points(arm, q), np.stack(ends, axis=-2)], axis=-2)
    return centres, np.array(radii)


#: The side planes of the view, each named by the camera axis it faces (see :func:`framing`).
SIDES = ("right", "left", "up", "down")
#: The angles (degrees) at which :func:`framing` tabulates how far the motion reaches.
FRAMING_ANGLES = np.arange(90)


def framing(arm, q):
    """How far every drawn body, at every pose ``q`` (rad, ``(N, 3)``), reaches toward each
    side of the camera's view: the page (``framing.js``) places the camera, for the view's
    field and aspect of the moment, where all of it is inside the view (see
    :func:`animation_page`).

    The camera looks along :func:`view_axes`; ``centre`` is the middle of the motion's
    extent.  A side plane of the view, tilted by an angle a from the viewing direction, has
    the unit normal n = cos(a) s - sin(a) f, where s is the side's direction (right, -right,
    up, -up) and f the forward one.  ``support[side][i]`` is the farthest any of
    :func:`drawn_spheres` reaches along that normal at a = i degrees, from ``centre``:
    max over the spheres of n . (c - centre) + r.  ``aspect`` is the motion's width over its
    height, seen straight on (the book sizes an animation's pane by it).  A camera at
    ``centre + x right + y up - d f`` holds every sphere when ``support`` at the half field
    a, right plus left, is at most 2 d sin(a), and likewise up and down; at a = 0 the
    supports are the half-widths of the motion as seen straight on.

    ``offsets-loaded`` at two poses: seen straight on, 0.943 m across (0.375 m right of the
    centre, 0.568 m left) and 0.932 m high; its nearest point about 0.5 m before the centre:

    >>> from chain3dof_cli.parameters import preset
    >>> view = framing(preset("offsets-loaded"), np.array([[0.0, 1.0, 0.5], [1.0, 0.5, 1.0]]))
    >>> side = view["support"]
    >>> [round(float(side[s][0]), 3) for s in SIDES]
    [0.375, 0.568, 0.614, 0.318]
    >>> round(float(side["right"][89]), 3)         # nearly along -f: how far before the centre
    0.498
    >>> round(view["aspect"], 3)                   # 0.943 m by 0.932 m
    1.012
    """
    right, up, forward = view_axes(arm)
    centres, radii = drawn_spheres(arm, q)
    points = centres.reshape(-1, 3)
    centre = (points.min(axis=0) + points.max(axis=0)) / 2
    rho = np.tile(radii, len(centres))
    depth = (points - centre) @ forward
    angle = np.radians(FRAMING_ANGLES)[:, None]
    support = {}
    for name, direction in zip(SIDES, (right, -right, up, -up)):
        across = (points - centre) @ direction
        reach = np.cos(angle) * across - np.sin(angle) * depth + rho
        support[name] = reach.max(axis=1)
    aspect = (support["right"][0] + support["left"][0]) / (support["up"][0] + support["down"][0])
    return {"centre": centre, "right": right, "up": up, "forward": forward, "support": support,
            "aspect": float(aspect)}


def _page_framing(view):
    """:func:`framing`'s result as the page reads it: meshcat's y-up frame, the supports to
    0.1 mm rounded outward (never nearer than the motion reaches)."""
    out = {key: _rotated(view[key]) for key in ("centre", "right", "up", "forward")}
    out["support"] = {side: [math.ceil(h * 1e4) / 1e4 for h in values.tolist()]
                      for side, values in view["support"].items()}
    return out


#: How much of the view the framed motion may fill at most, in normalised device coordinates
#: (1 is the view's edge): a small margin all round.
FRAME_MARGIN = 0.94
#: The camera's vertical field of view (degrees) in an animation and in the explorer: narrower
#: than meshcat's 75, so the camera stands farther back and the near and far ends of a motion
#: are drawn at nearer the same scale.
FIELD_OF_VIEW = 40.0
#: The page script that keeps the whole motion in view (framing.js, :func:`framing`), again
#: whenever the camera's aspect changes (the canvas sized to the pane, where meshcat would
#: size it to the window); and meshcat's developer controls ("Open Controls") are hidden.
_FRAME_SCRIPT = """(function () {
  var view = %s;
  document.head.insertAdjacentHTML("beforeend",
    "<style>.dg.main { display: none; }</style>");
  // meshcat sizes its canvas to the window's height, taller than the pane above the chart,
  // which cuts off the lower part of the view: size it to the pane.
  var paneSize = viewer.set_3d_pane_size;
  viewer.set_3d_pane_size = function (width, height) {
    var pane = document.getElementById("meshcat-pane");
    paneSize.call(viewer, width === undefined ? pane.clientWidth : width,
                  height === undefined ? pane.clientHeight : height);
  };
  viewer.set_3d_pane_size();
  var support = chain3dofFraming.fromTable(view.support);
  // meshcat sets the camera's aspect after the page's scripts have run, and again when the
  // window is resized: frame again whenever it changes.
  var framedAt = null;
  (function watch() {
    if (viewer.camera.aspect !== framedAt) {
      framedAt = viewer.camera.aspect;
      chain3dofFraming.fit(viewer, view, support, %r, %r);
    }
    window.requestAnimationFrame(watch);
  })();
})();
"""


def _rotated(point):
    # meshcat's camera lives in a y-up frame: world (x, y, z) is (x, z, -y) there.
    return [float(point[0]), float(point[2]), float(-point[1])]


def pose_arm(vis, arm, q):
    """Move the arm in ``vis`` to joint angles ``q`` (rad) at once.

    >>> from chain3dof_cli.parameters import preset
    >>> arm = preset("offsets-loaded")
    >>> from chain3dof_cli.scene.recording import recording_visualizer
    >>> import umsgpack
    >>> vis, window = recording_visualizer()          # records; no server, no browser
    >>> draw_arm(vis, arm)
    >>> def transforms():
    ...     return {c["path"]: c["matrix"] for c in map(umsgpack.unpackb, window.commands())
    ...             if c["type"] == "set_transform"}
    >>> before = transforms()
    >>> pose_arm(vis, arm, [0.0, 1.0, 0.5])                       # theta2 = 1 rad
    >>> after = transforms()
    >>> sorted(path for path in after if after[path] != before.get(path))
    ['/meshcat/arm/column', '/meshcat/arm/link2', '/meshcat/arm/link3']
    >>> [round(x, 3) for x in after["/meshcat/arm/link2"][4:7]]      # its frame turned by cos 1, sin 1
    [0.841, 0.0, 0.54]
    """
    for name, frame in body_frames(arm, q).items():
        vis["arm"][name].set_transform(frame)


def displayed(trajectory):
    """The samples shown: all of them, or a subset no denser than :data:`FRAME_RATE` and no
    more than :data:`MAX_FRAMES` (each kept sample is a state of the original).

    The 2 s reach at 60 Hz is shown whole:

    >>> from chain3dof_cli.motion.demos import DEMOS
    >>> displayed(DEMOS["reach"].trajectory()).t.size
    121
    """
    interval = max(1.0 / FRAME_RATE, trajectory.duration / (MAX_FRAMES - 1))
    return trajectory.every(interval)


def animate_arm(vis, arm, trajectory):
    """Give ``vis`` a looping meshcat animation of ``arm`` along ``trajectory`` (times from its
    first sample), one keyframe per sample.

    The reach sampled at 2 Hz: one clip per moving body, five keyframes each.

    >>> from chain3dof_cli.parameters import preset
    >>> arm = preset("offsets-loaded")
    >>> from chain3dof_cli.scene.recording import recording_visualizer
    >>> import umsgpack
    >>> vis, window = recording_visualizer()          # records; no server, no browser
    >>> from chain3dof_cli.motion.demos import DEMOS
    >>> draw_arm(vis, arm)
    >>> animate_arm(vis, arm, DEMOS["reach"].trajectory(rate=2.0))
    >>> clips = umsgpack.unpackb(window.animation)["animations"]
    >>> [c["path"] for c in clips], len(clips[0]["clip"]["tracks"][0]["keys"])
    (['/meshcat/arm/column', '/meshcat/arm/link2', '/meshcat/arm/link3'], 5)
    """
    mc = meshcat_module()
    animation = mc.animation.Animation(default_framerate=FRAME_RATE)
    frames = body_frames(arm, trajectory.q)
    for k, time in enumerate(trajectory.t - trajectory.t[0]):
        with animation.at_frame(vis, float(time) * FRAME_RATE) as frame:
            for name in BODIES:
                frame["arm"][name].set_transform(frames[name][k])
    pose_arm(vis, arm, trajectory.q[0])
    vis.set_animation(animation, play=True, repetitions=math.inf)


def resolve(motion, arm=None):
    """``(arm, trajectory, title)`` for a demo name or a :class:`Trajectory`; a demo without an
    arm uses the demo's preset.

    >>> arm, trajectory, title = resolve("load-swing")
    >>> arm.M3, trajectory.duration, trajectory.t.size, title
    (2.0, 6.0, 361, 'A load swinging at the tip')
    """
    if isinstance(motion, Trajectory):
        if arm is None:
            raise ValueError("a trajectory needs the arm that moves along it")
        return arm, motion, "Trajectory"
    chosen = demo(motion)
    arm = chosen.arm() if arm is None else arm
    return arm, chosen.trajectory(arm), chosen.title


def animation_page(arm, trajectory, title, script_src=None):
    """The HTML of an animation page: the scene, its animation and the torque panel.

    ``script_src`` is the shared viewer script's relative URL; ``None`` inlines it.

    >>> from chain3dof_cli.parameters import preset
    >>> arm = preset("offsets-loaded")
    >>> from chain3dof_cli.motion.demos import DEMOS
    >>> page = animation_page(arm, DEMOS["reach"].trajectory(rate=2.0), "Reach",
    ...                       script_src="main.min.js")   # the viewer's script not inlined
    >>> page.startswith("<!DOCTYPE html>"), "<title>Reach</title>" in page, 'src="main.min.js"' in page
    (True, True, True)
    """
    shown = displayed(trajectory)
    vis, window = recording_visualizer()
    draw_arm(vis, arm)
    animate_arm(vis, arm, shown)
    aim = FRAMING_SCRIPT.read_text(encoding="utf-8") + _FRAME_SCRIPT % (
        json.dumps(_page_framing(framing(arm, shown.q))), FRAME_MARGIN, FIELD_OF_VIEW)
    return scene_page(window.commands(), title, script_src=script_src, head=PANEL_STYLE,
                      body=panel_body(title, panel_data(arm, shown)),
                      script=aim + PANEL_SCRIPT)


def write_animation(path, arm, motion, title=None, script_src=None):
    """Write an animation page of ``arm`` doing ``motion`` (a demo name or a Trajectory) to
    ``path``; self-contained unless ``script_src`` names a shared viewer script.

    >>> import tempfile
    >>> from chain3dof_cli.parameters import preset
    >>> page = Path(tempfile.mkdtemp()) / "reach.html"
    >>> write_animation(page, preset("offsets-loaded"), "reach", script_src="main.min.js") == page
    True
    >>> "<title>Reach: turn the column and stretch the arm out and down</title>" in page.read_text()
    True
    """
    arm, trajectory, default_title = resolve(motion, arm)
    text = animation_page(arm, trajectory, title or default_title, script_src)
    write_text(path, text, "animation")  # atomic: a failure leaves the old file, no partial one
    return Path(path)


#: Where a built book serves its animations, relative to the site's root.  The folder is
#: under ``_static`` in the *output* only: Jupyter Book 1 would add every script found in a
#: source ``_static`` folder to every page, and meshcat's script must load only in the frames.
SITE_FOLDER = "_static/animations"


def book_root(start=None):
    """The nearest folder, from ``start`` (default: the working directory) up, that holds a
    book's ``_config.yml``.

    >>> import tempfile
    >>> book = Path(tempfile.mkdtemp())
    >>> _ = (book / "_config.yml").write_text("title: The three-joint arm\\n")
    >>> (book / "chapters").mkdir()
    >>> book_root(book / "chapters") == book.resolve()
    True
    """
    here = Path(start or os.getcwd()).resolve()
    for folder in (here, *here.parents):
        if (folder / "_config.yml").exists():
            return folder
    raise FileNotFoundError(f"no _config.yml in {here} or above: not inside a book")


def book_staging(root):
    """Where :func:`embed` writes a book's animations while its chapters execute: in the
    book's ``_build``, beside the cache of executed chapters, so the two stay together; the
    book's ``animations`` Sphinx extension copies it to :data:`SITE_FOLDER` of the site.

    >>> book_staging("book").as_posix()
    'book/_build/animations'
    """
    return Path(root) / "_build" / "animations"


def embed(motion, arm=None, name=None, *, height=640, folder=None, title=None):
    """Write an animation page for a book and return the IPython ``<iframe>`` that shows it.

    ``motion`` is a demo name (see :data:`chain3dof_cli.motion.demos.DEMOS`) or a
    :class:`~chain3dof_cli.motion.trajectory.Trajectory`; ``arm`` defaults to the demo's preset;
    ``name`` (the file's stem) defaults to the demo's name.  Pages go beside one shared copy
    of meshcat's script.  In a book (a ``_config.yml`` above the working directory, which is
    the chapter's folder when the book executes it) they go to :func:`book_staging` and the
    iframe points to where the site serves them, :data:`SITE_FOLDER` (and carries the
    motion's width over its height as seen, ``data-aspect``, by which the book sizes it);
    with ``folder`` (or, outside a book, in ``animations`` beside the notebook) they go there
    and the iframe points to them, relative to the working directory.  ``title`` (the demo's, or "Trajectory")
    heads the page.  Beside the page goes a still of the motion
    (:mod:`chain3dof_cli.scene.still`), which a printed page shows in its place.

    ``offsets-loaded`` reaching from (0, 0.5, 1.0) to (1.5, 1.0, 0.5) rad in 1 s, written to a
    folder: the page, its still, and one shared copy of meshcat's viewer:

    >>> import tempfile
    >>> from chain3dof_cli.motion.model import rest_to_rest
    >>> from chain3dof_cli.parameters import preset
    >>> folder = Path(tempfile.mkdtemp())
    >>> move = rest_to_rest([0.0, 0.5, 1.0], [1.5, 1.0, 0.5], 1.0, samples=31)
    >>> cell = embed(move, preset("offsets-loaded"), name="reach", folder=folder, title="A reach")
    >>> sorted(path.name for path in folder.iterdir())
    ['main.min.js', 'main.min.js.LICENSE.txt', 'reach.html', 'reach.svg']
    >>> import re
    >>> [Path(src).name for src in re.findall(r'src="([^"]+)"', cell.data)]
    ['reach.html', 'reach.svg']
    """
    from IPython.display import HTML

    from .still import write_still

    if name is None:
        if not isinstance(motion, str):
            raise ValueError("give a name for the page of a trajectory")
        name = motion
    here = Path.cwd().resolve()
    if folder is None:
        try:
            root = book_root()
        except FileNotFoundError:  # a notebook outside a book: the pages go beside it
            folder = "animations"
    if folder is None:
        folder = book_staging(root)
        served = root / SITE_FOLDER / f"{name}.html"
    else:
        folder = Path(folder)
        served = folder.resolve() / f"{name}.html"
    share_viewer_script(folder)
    arm, trajectory, default_title = resolve(motion, arm)
    title = title or default_title
    write_animation(folder / f"{name}.html", arm, trajectory, title=title,
                    script_src=SHARED_SCRIPT)
    write_still(folder / f"{name}.svg", arm, trajectory.q)
    aspect = framing(arm, displayed(trajectory).q)["aspect"]
    src = Path(os.path.relpath(served, here)).as_posix()
    still = src.removesuffix(".html") + ".svg"
    label = html.escape(title)
    return HTML(f'<div class="arm-animation-frame"><iframe class="arm-animation" '
                f'src="{html.escape(src)}" loading="lazy" title="{label}" '
                f'data-aspect="{aspect:.3f}" '
                f'style="width: 100%; height: {int(height)}px; border: 1px solid #ccc;">'
                f'</iframe><img class="arm-animation-still" src="{html.escape(still)}" '
                f'alt="{label}: the arm at five moments of the motion, the latest darkest">'
                f'</div>')


def live_view(arm, motion=None, vis=None):
    """The arm in a live meshcat viewer for a notebook: ``vis = live_view(arm, "fast-move")``,
    then ``vis.jupyter_cell()`` as a cell's last line shows it.  Starts meshcat's local server
    unless ``vis`` is given; with ``motion`` (a demo name or Trajectory) the arm loops along it,
    and :func:`pose_arm` moves it by hand.

    Given a recording visualizer instead of a live one (no server): ``offsets-loaded`` drawn,
    and the ``fast-move`` demo set to loop:

    >>> import umsgpack
    >>> from chain3dof_cli.parameters import preset
    >>> vis, window = recording_visualizer()
    >>> live_view(preset("offsets-loaded"), "fast-move", vis=vis) is vis
    True
    >>> last = umsgpack.unpackb(window.commands()[-1])
    >>> last["type"], last["options"]["repetitions"], last["animations"][0]["path"]
    ('set_animation', inf, '/meshcat/arm/column')
    """
    mc = meshcat_module()
    vis = mc.Visualizer() if vis is None else vis
    vis["arm"].delete()
    draw_arm(vis, arm)
    if motion is not None:
        arm, trajectory, _title = resolve(motion, arm)
        animate_arm(vis, arm, displayed(trajectory))
    return vis


__all__ = ["DEMOS", "animation_page", "body_frames", "draw_arm", "embed", "live_view",
           "pose_arm", "write_animation"]
