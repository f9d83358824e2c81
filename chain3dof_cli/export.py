"""The arm for other tools: URDF (Pinocchio, Drake, the Robotics Toolbox, ROS) and MJCF (MuJoCo).

Both files describe the same rigid bodies as the derivation, in the memo's coordinates:

- **Frames.** The world frame is the memo's: origin at joint 2 on the column's axis, ``z`` up
  along the column, ``x`` the direction of the arm's plane when theta1 = 0, ``y`` normal to it
  (the direction of the offsets).  Each body's frame is its joint's frame: ``column`` turns
  about the world's ``z``; ``link2``'s frame sits at the origin and ``link3``'s at the end of
  link 2, ``(0, delta2, l2)`` in link 2's frame.
- **Axes.** Joint 1 turns about ``+z``; joints 2 and 3 about ``+y``; a positive angle turns
  the right-handed way about its axis, as the memo's angles do.
- **Zero pose.** All three angles zero is the arm **upright**: theta2 is link 2's angle from
  the vertical (not from the horizontal), theta3 link 3's angle from link 2's direction, and
  theta1 = 0 puts the arm's plane through ``+x``.  Positive theta2 tips link 2 from ``+z``
  towards ``+x``.
- **Bodies.** The column a solid cylinder (mass ``m1``, radius ``R``, height ``H``, from
  ``z = -H`` to ``0``); links 2 and 3 thin uniform rods (no inertia about their own axis) of
  mass ``m2``, ``m3`` and length ``l2``, ``l3``, ``delta2`` and ``delta3`` sideways of the
  column's axis; the offset members that carry them there massless (drawn only); the point
  loads ``M2``, ``M3`` at the rods' ends, bodies fixed to them.
- **Gravity.** MJCF carries the arm's gravity vector (``<option gravity>``); URDF has no place
  for it: it is written in a comment, and Pinocchio and Drake take it from the program
  (``model.gravity``).  The joints are URDF ``continuous`` (the memo states no limits):
  Pinocchio represents each by ``(cos, sin)`` in its configuration vector.

Every number is written to full precision (``repr``), so a tool reading the file computes the
same inverse dynamics as :func:`chain3dof_cli.numerics.joint_torques` (the tests check it with
Pinocchio and MuJoCo at random states of random arms).

>>> from chain3dof_cli.parameters import Arm
>>> text = urdf(Arm(delta2=0.1))
>>> text.count("<link "), text.count('type="continuous"'), text.count('type="fixed"')
(6, 3, 2)
>>> '<body name="link3" pos="0.0 0.1 0.5">' in mjcf(Arm(delta2=0.1))
True
"""

import html
from dataclasses import dataclass

FORMATS = ("urdf", "mjcf")
#: Drawn radius of the massless offset members (m): drawing only, like the animation's.
MEMBER_RADIUS = 0.006
#: MuJoCo's least mass (kg) and principal moment (kg m^2) of a moving body (see :func:`mjcf`).
MUJOCO_FLOOR = 1e-12


@dataclass(frozen=True)
class Body:
    """One rigid body: where its frame is in its parent's, how it moves, what it weighs.

    ``inertia`` holds the principal moments about the centre of mass ``com``, along the body
    frame's axes; ``shapes`` are drawing only: ``(kind, size, from, to)`` cylinders and spheres
    in the body's frame.

    Link 3 of the memo's first device with its load (m, kg, kg m^2): its frame at the end of
    link 2, (0, delta2, l2); its centre of mass half-way along, delta3 - delta2 sideways.

    >>> from chain3dof_cli.parameters import preset
    >>> link3 = bodies(preset("offsets-loaded"))[3]
    >>> link3.name, link3.parent, link3.joint, link3.origin, link3.mass
    ('link3', 'link2', 'joint3', (0.0, 0.12, 0.5), 1.5)
    >>> link3.com, link3.inertia      # a thin rod: m3 l3^2 / 12 across, 0 along
    ((0.0, -0.06, 0.25), (0.03125, 0.03125, 0.0))
    """

    name: str
    parent: str
    joint: str          # the joint that moves it, or "" for a body fixed to its parent
    axis: tuple
    origin: tuple
    mass: float
    com: tuple
    inertia: tuple
    shapes: tuple = ()


def bodies(arm):
    """The arm's bodies, from the column out (the parent of the column is ``base``).

    >>> from chain3dof_cli.parameters import Arm
    >>> [(b.name, b.parent, b.joint) for b in bodies(Arm())][:3]
    [('column', 'base', 'joint1'), ('link2', 'column', 'joint2'), ('load2', 'link2', '')]
    >>> bodies(Arm(m2=3.0, l2=0.5))[1].inertia   # a thin rod: m l^2 / 12 across, 0 along
    (0.0625, 0.0625, 0.0)
    """
    from .scene.animation import load_radius, rod_radius

    across = arm.m1 * (3 * arm.R ** 2 + arm.H ** 2) / 12
    d2, d3 = arm.delta2, arm.delta3 - arm.delta2   # link 3's offset from link 2's frame

    def rod(mass, length):
        return (mass * length ** 2 / 12, mass * length ** 2 / 12, 0.0)

    def drawn(offset, mass, length):
        rod_shape = ("cylinder", rod_radius(mass, length), (0.0, offset, 0.0),
                     (0.0, offset, length))
        member = ("cylinder", MEMBER_RADIUS, (0.0, 0.0, 0.0), (0.0, offset, 0.0))
        return (rod_shape, member) if offset else (rod_shape,)

    def load(mass):
        return (("sphere", load_radius(mass), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),) if mass else ()

    zero = (0.0, 0.0, 0.0)
    return [
        Body("column", "base", "joint1", (0.0, 0.0, 1.0), zero, arm.m1, (0.0, 0.0, -arm.H / 2),
             (across, across, arm.m1 * arm.R ** 2 / 2),
             (("cylinder", arm.R, (0.0, 0.0, -arm.H), zero),)),
        Body("link2", "column", "joint2", (0.0, 1.0, 0.0), zero, arm.m2,
             (0.0, d2, arm.l2 / 2), rod(arm.m2, arm.l2), drawn(d2, arm.m2, arm.l2)),
        Body("load2", "link2", "", zero, (0.0, d2, arm.l2), arm.M2, zero, zero, load(arm.M2)),
        Body("link3", "link2", "joint3", (0.0, 1.0, 0.0), (0.0, d2, arm.l2), arm.m3,
             (0.0, d3, arm.l3 / 2), rod(arm.m3, arm.l3), drawn(d3, arm.m3, arm.l3)),
        Body("load3", "link3", "", zero, (0.0, d3, arm.l3), arm.M3, zero, zero, load(arm.M3)),
    ]


def _v(values):
    return " ".join(repr(float(v)) for v in values)


def _midpoint(a, b):
    return tuple((x + y) / 2 for x, y in zip(a, b))


def _length(a, b):
    return sum((x - y) ** 2 for x, y in zip(a, b)) ** 0.5


def _heading(arm, comment):
    values = ", ".join(f"{name}={getattr(arm, name)!r}" for name in
                       ("m1", "R", "H", "m2", "l2", "m3", "l3", "delta2", "delta3", "M2", "M3"))
    return (f"<!-- {comment}, written by `chain3dof export`. {html.escape(values)}; gravity "
            f"{_v(arm.gravity)} m/s^2. Frames: the memo's (origin at joint 2 on the column's "
            "axis, z up); all angles zero is the arm upright (theta2 from the vertical). -->")


# --- URDF --------------------------------------------------------------------------------

def _urdf_visual(shape):
    kind, size, a, b = shape
    if kind == "sphere":
        geometry = f'<sphere radius="{size!r}"/>'
    else:   # cylinders lie along z in URDF; the ones drawn here lie along z or along y
        geometry = f'<cylinder radius="{size!r}" length="{_length(a, b)!r}"/>'
    along_y = kind == "cylinder" and a[2] == b[2]
    rpy = "1.5707963267948966 0.0 0.0" if along_y else "0.0 0.0 0.0"
    return (f'    <visual><origin xyz="{_v(_midpoint(a, b))}" rpy="{rpy}"/>'
            f"<geometry>{geometry}</geometry></visual>")


def _urdf_link(body):
    ixx, iyy, izz = body.inertia
    return "\n".join([
        f'  <link name="{body.name}">',
        f'    <inertial><origin xyz="{_v(body.com)}" rpy="0.0 0.0 0.0"/>'
        f'<mass value="{float(body.mass)!r}"/>'
        f'<inertia ixx="{ixx!r}" ixy="0.0" ixz="0.0" iyy="{iyy!r}" iyz="0.0" izz="{izz!r}"/>'
        "</inertial>",
        *(_urdf_visual(shape) for shape in body.shapes),
        "  </link>"])


def _urdf_joint(body):
    name = body.joint or f"{body.name}_fixed"
    kind = "continuous" if body.joint else "fixed"
    axis = f'<axis xyz="{_v(body.axis)}"/>' if body.joint else ""
    return (f'  <joint name="{name}" type="{kind}"><parent link="{body.parent}"/>'
            f'<child link="{body.name}"/><origin xyz="{_v(body.origin)}" rpy="0.0 0.0 0.0"/>'
            f"{axis}</joint>")


def urdf(arm):
    """The arm as URDF text (see the module's description of frames, axes and zero pose).

    >>> from chain3dof_cli.parameters import preset
    >>> lines = urdf(preset("offsets-loaded")).splitlines()
    >>> print(next(line for line in lines if 'name="joint3"' in line).strip())
    <joint name="joint3" type="continuous"><parent link="link2"/><child link="link3"/><origin xyz="0.0 0.12 0.5" rpy="0.0 0.0 0.0"/><axis xyz="0.0 1.0 0.0"/></joint>
    """
    parts = ['<?xml version="1.0"?>', _heading(arm, "AI Memo 478's three-joint arm, URDF"),
             '<robot name="chain3dof">', '  <link name="base"/>']
    for body in bodies(arm):
        parts += [_urdf_link(body), _urdf_joint(body)]
    return "\n".join(parts + ["</robot>", ""])


# --- MJCF --------------------------------------------------------------------------------

def _mjcf_geom(shape):
    kind, size, a, b = shape
    if kind == "sphere":
        return f'<geom type="sphere" size="{size!r}" pos="{_v(a)}"/>'
    return f'<geom type="cylinder" size="{size!r}" fromto="{_v(a)} {_v(b)}"/>'


def _mjcf_body(body, children, depth):
    pad = "  " * depth
    lines = [f'{pad}<body name="{body.name}" pos="{_v(body.origin)}">']
    if body.joint:
        lines.append(f'{pad}  <joint name="{body.joint}" type="hinge" axis="{_v(body.axis)}"/>')
    if body.mass:
        lines.append(f'{pad}  <inertial pos="{_v(body.com)}" mass="{float(body.mass)!r}" '
                     f'diaginertia="{_v(body.inertia)}"/>')
    lines += [f"{pad}  {_mjcf_geom(shape)}" for shape in body.shapes]
    for child in children.get(body.name, ()):
        lines += _mjcf_body(child, children, depth + 1)
    return lines + [f"{pad}</body>"]


def mjcf(arm):
    """The arm as MuJoCo's MJCF text: the same bodies as :func:`urdf`, with the arm's gravity.

    Contacts are off (the memo's arm touches nothing) and the inertias are explicit (the drawn
    shapes weigh nothing).  MuJoCo wants every moving body's mass and principal moments
    positive, while a thin rod has no moment about its own axis (and a link may be massless):
    the compiler's ``boundmass``/``boundinertia`` floor them at :data:`MUJOCO_FLOOR`, which
    changes the torques by about that much in kg m^2 (relative 1e-10 for the presets).

    >>> from chain3dof_cli.parameters import preset
    >>> lines = [line.strip() for line in mjcf(preset("offsets-loaded")).splitlines()]
    >>> print(lines[3])
    <option gravity="0.0 0.0 -9.81"><flag contact="disable"/></option>
    >>> print(next(line for line in lines if 'mass="2.0"' in line))     # link 2, kg and kg m^2
    <inertial pos="0.0 0.12 0.25" mass="2.0" diaginertia="0.041666666666666664 0.041666666666666664 0.0"/>
    """
    children = {}
    for body in bodies(arm):
        children.setdefault(body.parent, []).append(body)
    lines = [_heading(arm, "AI Memo 478's three-joint arm, MJCF"),
             '<mujoco model="chain3dof">',
             f'  <compiler angle="radian" inertiafromgeom="false" boundmass="{MUJOCO_FLOOR!r}" '
             f'boundinertia="{MUJOCO_FLOOR!r}"/>',
             f'  <option gravity="{_v(arm.gravity)}"><flag contact="disable"/></option>',
             '  <default><geom contype="0" conaffinity="0"/></default>',
             "  <worldbody>"]
    for body in children["base"]:
        lines += _mjcf_body(body, children, 2)
    return "\n".join(lines + ["  </worldbody>", "</mujoco>", ""])


def export(arm, fmt):
    """The arm as text in ``fmt`` (one of :data:`FORMATS`).

    >>> from chain3dof_cli.parameters import Arm
    >>> export(Arm(), "mjcf").splitlines()[1]
    '<mujoco model="chain3dof">'
    """
    return {"urdf": urdf, "mjcf": mjcf}[fmt](arm)
