"""A meshcat scene recorded without meshcat's server, and the page that replays it.

``meshcat.Visualizer`` sends every command through a window object to a zmq server, which keeps
the scene as a tree (``meshcat.servers.tree.SceneTree``) and, asked for ``static_html()``,
writes the tree's commands into one page with meshcat's ``main.min.js`` inlined.
:class:`RecordingWindow` stands where that window stands and keeps the same tree itself, so no
server, port or network is involved; :func:`scene_page` writes the page the way
``static_html()`` does, except that the viewer's JavaScript may be loaded from one shared file
by relative path (a book with many animations carries one 0.9 MB copy, not one per page) and
the commands are decoded in order, synchronously, rather than through ``fetch`` of data URLs.
"""

import base64
import html
import json
import shutil
import warnings
from pathlib import Path

import umsgpack

#: The file name under which the viewer's JavaScript is shared beside the pages.
SHARED_SCRIPT = "main.min.js"


def meshcat_module():
    """``meshcat`` with its geometry and animation modules, imported quietly: meshcat imports
    its zmq server, whose pyzmq import warns of a deprecation that is not ours to fix.

    Link 2 of ``offsets-loaded`` (0.5 m) as the cylinder meshcat sends to three.js:

    >>> rod = meshcat_module().geometry.Cylinder(0.5, 0.0252).lower(None)
    >>> rod["type"], rod["height"], rod["radiusTop"]
    ('CylinderGeometry', 0.5, 0.0252)
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        import meshcat
        import meshcat.animation
        import meshcat.geometry
    return meshcat


def recording_visualizer():
    """A ``meshcat.Visualizer`` that records into a new :class:`RecordingWindow`:
    ``(visualizer, window)``.

    Link 2 (0.5 m long, drawn 0.0252 m thick) set up, its centre 0.25 m above joint 2; the
    window holds the two commands a viewer replays:

    >>> vis, window = recording_visualizer()
    >>> mc = meshcat_module()
    >>> vis["link2"].set_object(mc.geometry.Cylinder(0.5, 0.0252))
    >>> vis["link2"].set_transform(mc.transformations.translation_matrix([0.0, 0.0, 0.25]))
    >>> commands = [umsgpack.unpackb(c) for c in window.commands()]
    >>> [(c["type"], c["path"]) for c in commands], commands[1]["matrix"][12:15]
    ([('set_object', '/meshcat/link2'), ('set_transform', '/meshcat/link2')], [0.0, 0.0, 0.25])
    """
    window = RecordingWindow()
    return meshcat_module().Visualizer(window=window), window


def viewer_script_path():
    """meshcat's bundled viewer (``main.min.js``) as installed with the meshcat package.

    >>> path = viewer_script_path()
    >>> path.name, path.parent.name, path.stat().st_size > 500_000     # about 0.9 MB
    ('main.min.js', 'dist', True)
    """
    return Path(meshcat_module().__file__).parent / "viewer" / "dist" / "main.min.js"


class RecordingWindow:
    """A window for ``meshcat.Visualizer(window=...)`` that records instead of sending.

    It keeps the scene as meshcat's server does (the same tree, the same replacement rules), so
    :meth:`commands` gives what ``static_html()`` would have replayed.

    >>> vis, window = recording_visualizer()
    >>> g = meshcat_module().geometry
    >>> vis["box"].set_object(g.Box([1.0, 1.0, 1.0]))
    >>> vis["box"].set_object(g.Sphere(0.5))      # replaces the box, as the server would
    >>> [c["type"] for c in map(umsgpack.unpackb, window.commands())]
    ['set_object']
    """

    def __init__(self):
        meshcat_module()
        from meshcat.servers.tree import SceneTree

        self.tree = SceneTree()
        self.animation = None

    def send(self, command):
        from meshcat.servers.tree import SceneTree, find_node

        data = command.lower()
        packed = umsgpack.packb(data)
        kind = data["type"]
        path = [part for part in data["path"].split("/") if part]
        # The same bookkeeping as meshcat's server (ZMQWebSocketBridge.handle_zmq).
        if kind == "set_animation":
            self.animation = packed
        elif kind == "set_transform":
            find_node(self.tree, path).transform = packed
        elif kind == "set_object":
            node = find_node(self.tree, path)
            node.object = packed
            node.properties = []
        elif kind == "set_property":
            find_node(self.tree, path).properties.append(packed)
        elif kind == "delete":
            if path:
                parent = find_node(self.tree, path[:-1])
                parent.pop(path[-1], None)
            else:
                self.tree = SceneTree()
        else:
            raise ValueError(f"a recording cannot replay a {kind!r} command")

    def commands(self):
        """The packed commands that rebuild the scene, in the server's order, with the
        animation last so that every node it moves exists when it loads."""
        from meshcat.servers.tree import walk

        out = []
        for node in walk(self.tree):
            if node.object is not None:
                out.append(node.object)
            out.extend(node.properties)
            if node.transform is not None:
                out.append(node.transform)
        if self.animation is not None:
            out.append(self.animation)
        return out


def scene_page(commands, title, *, script_src=None, head="", body="", script=""):
    """An HTML page that builds the recorded scene in a meshcat viewer and plays it.

    ``script_src`` is the relative URL of the shared viewer script; without it the script is
    inlined and the page stands alone.  ``head``, ``body`` and ``script`` add the caller's
    styles, elements (after the 3D pane) and JavaScript (run after the scene is built, with the
    viewer in ``viewer``).  Nothing is fetched from a network or a server.

    A page of one recorded rod that loads the shared viewer: a couple of kilobytes, against
    the viewer's 0.9 MB inlined:

    >>> vis, window = recording_visualizer()
    >>> vis["link2"].set_object(meshcat_module().geometry.Cylinder(0.5, 0.0252))
    >>> shared = scene_page(window.commands(), "Link 2", script_src="main.min.js")
    >>> '<script src="main.min.js"></script>' in shared, len(shared) < 5_000
    (True, True)
    >>> len(scene_page(window.commands(), "Link 2")) > 500_000
    True
    """
    if script_src is None:
        viewer_js = f"<script>\n{viewer_script_path().read_text(encoding='utf-8')}\n</script>"
    else:
        viewer_js = f'<script src="{html.escape(script_src)}"></script>'
    encoded = json.dumps([base64.b64encode(c).decode("ascii") for c in commands])
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{html.escape(title)}</title>
<style>
html, body {{ margin: 0; height: 100%; }}
body {{ display: flex; flex-direction: column; font: 13px/1.3 system-ui, sans-serif; }}
#meshcat-pane {{ flex: 1 1 auto; min-height: 200px; overflow: hidden; position: relative; }}
</style>
{head}
</head>
<body>
<div id="meshcat-pane"></div>
{body}
{viewer_js}
<script type="application/json" id="scene-commands">{encoded}</script>
<script>
var viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));
JSON.parse(document.getElementById("scene-commands").textContent).forEach(function (text) {{
  var bytes = Uint8Array.from(atob(text), function (c) {{ return c.charCodeAt(0); }});
  viewer.handle_command_bytearray(bytes);
}});
{script}
</script>
</body>
</html>
"""


def recorded_commands(page_text):
    """The decoded commands of a page written by :func:`scene_page` (for checks and tests).

    >>> vis, window = recording_visualizer()
    >>> vis["load3"].set_object(meshcat_module().geometry.Sphere(0.062))   # M3 = 2 kg
    >>> page = scene_page(window.commands(), "Load 3", script_src="main.min.js")
    >>> [(c["type"], c["path"], c["object"]["geometries"][0]["radius"])
    ...  for c in recorded_commands(page)]
    [('set_object', '/meshcat/load3', 0.062)]
    """
    start_tag = '<script type="application/json" id="scene-commands">'
    start = page_text.index(start_tag) + len(start_tag)
    end = page_text.index("</script>", start)
    return [umsgpack.unpackb(base64.b64decode(text)) for text in json.loads(page_text[start:end])]


def share_viewer_script(folder):
    """Copy meshcat's viewer script (and its licence notice) into ``folder`` once; returns the
    copy's path.  Pages in ``folder`` then load it as :data:`SHARED_SCRIPT`.

    >>> import tempfile
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     copy = share_viewer_script(Path(folder, "animations"))
    ...     again = share_viewer_script(Path(folder, "animations"))    # already there: kept
    ...     same = copy.stat().st_size == viewer_script_path().stat().st_size
    ...     print(copy.name, copy == again, same)
    main.min.js True True
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    source = viewer_script_path()
    target = folder / SHARED_SCRIPT
    if not target.exists() or target.stat().st_size != source.stat().st_size:
        shutil.copyfile(source, target)
    licence = source.with_name("main.min.js.LICENSE.txt")
    if licence.exists():
        shutil.copyfile(licence, folder / licence.name)
    return target
