#!/usr/bin/env python3
"""Writes robots/jaco/jaco.urdf: skillbridge's own URDF of the Kinova Jaco arm (9 DOF).

The numbers are those of the authors' MuJoCo model as MuJoCo 2.2.2 compiles jaco_pick.xml
(docs: ../shared/docs/reference/tasks.md section 5.3; printed at full precision by
scripts/jaco/check_against_mujoco.cc). Body pos/quat become joint origins (xyz/rpy, URDF's
fixed-axis roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll)); the compiled inertia is written
in its principal frame (origin rpy = compiled iquat, diagonal ixx/iyy/izz). Collision shapes
are primitives fitted by hand to the extents that scripts/jaco/measure_stl.py prints; visual
meshes are our own (scripts/jaco/make_meshes.py).

Usage: python3 scripts/jaco/make_urdf.py [OUT]   (default robots/jaco/jaco.urdf)
Deterministic: same output on every run.
"""
import math
import os
import sys

# --------------------------------------------------------------------------------------------
# Kinematic tree: (body, parent, pos, quat (w,x,y,z), joint name, joint axis, limited).
# From the reference XML bodies (tasks.md 5.3); every joint is a hinge at the body origin.
BODIES = [
    ("jaco_link_base", "world", (0, 0, 0.25), (1, 0, 0, 0), None, None, False),
    ("jaco_link_1", "jaco_link_base", (0, 0, 0.1535), (0, 0, 1, 0),
     "jaco_joint_1", (0, 0, -1), False),
    ("jaco_link_2", "jaco_link_1", (0, 0, -0.1185), (0, 0, 0.707107, 0.707107),
     "jaco_joint_2", (0, 0, 1), False),
    ("jaco_link_3", "jaco_link_2", (0.41, 0, 0), (0, 0.707107, 0.707107, 0),
     "jaco_joint_3", (0, 0, -1), False),
    ("jaco_link_4", "jaco_link_3", (0.207, 0, -0.01125), (0, 0.707107, 0, -0.707107),
     "jaco_joint_4", (0, 0, -1), False),
    ("jaco_link_5", "jaco_link_4", (0.0343, 0, -0.06588), (0.887011, 0, -0.461749, 0),
     "jaco_joint_5", (0, 0, -1), False),
    ("jaco_link_hand", "jaco_link_5", (0.0343, 0, -0.06588),
     (0.627211, -0.326506, -0.326506, 0.627211), "jaco_joint_6", (0, 0, -1), False),
    ("jaco_link_finger_1", "jaco_link_hand", (-0.03978, 0, -0.10071),
     (-0.414818, -0.329751, -0.663854, 0.52772), "jaco_joint_finger_1", (0, 0, 1), True),
    ("jaco_link_finger_2", "jaco_link_hand", (0.03569, -0.0216, -0.10071),
     (0.625248, -0.567602, 0.434845, 0.312735), "jaco_joint_finger_2", (0, 0, 1), True),
    ("jaco_link_finger_3", "jaco_link_hand", (0.03569, 0.0216, -0.10071),
     (0.561254, -0.620653, 0.321748, 0.443014), "jaco_joint_finger_3", (0, 0, 1), True),
]

# Actuator gear per joint (reference actuator order = joint order above), ctrl range [-1, 1].
GEAR = {"jaco_joint_1": 50, "jaco_joint_2": 100, "jaco_joint_3": 100, "jaco_joint_4": 50,
        "jaco_joint_5": 50, "jaco_joint_6": 50, "jaco_joint_finger_1": 10,
        "jaco_joint_finger_2": 10, "jaco_joint_finger_3": 10}
FINGER_RANGE = (0.0, 0.698132)  # rad
DAMPING = 0.2                    # N*m*s/rad
ARMATURE = 0.01                  # kg*m^2
FRICTION = 1.0                   # MuJoCo default sliding friction (condim 3: no roll/spin)

# Compiled mass (kg), ipos (m), iquat (w,x,y,z), principal inertia (kg*m^2), MuJoCo 2.2.2,
# jaco_pick.xml (inertiafromgeom="true"; equal to the XML <inertial> for every moving link,
# the base adds the pedestal capsule).
_FINGER_INERTIA = (0.0379076852182, (0.0485761109968, -0.000715511164796, 2.09499415276e-08),
                   (0.507589143429, 0.50734786279, 0.492542532298, 0.492293877143),
                   (4.00708801412e-05, 4.00527857642e-05, 2.15600282281e-06))
_WRIST_INERTIA = (0.22740843398, (0.00914824439067, 4.53140528356e-08, -0.0370940555587),
                  (0.971237042135, -1.92988699041e-05, -0.23811469204, 3.2364559285e-05),
                  (0.000176463411208, 0.000172250428151, 0.000108303280027))
INERTIA = {
    "jaco_link_base": (2.759638514, (-8.96079666027e-09, 0.000128961728846, -0.0673362058325),
                       (0.999999766732, -0.000683034828893, 0, 0),
                       (0.0418264358108, 0.0418150925725, 0.00259648934238)),
    "jaco_link_1": (0.613150623607, (-1.14316530979e-06, 0.0102140605305, -0.0637044797848),
                    (0.70279243427, 0.0778988387522, -0.077899406981, 0.702813095813),
                    (0.00149347623196, 0.00144012051786, 0.000401632438997)),
    "jaco_link_2": (1.8503091626, (0.206657124736, -1.55186841602e-07, -0.0306750221893),
                    (8.9741106451e-06, 0.70733086643, 5.06695634694e-06, 0.706882624831),
                    (0.0402752931443, 0.0398125342136, 0.00121953020865)),
    "jaco_link_3": (0.703720377971, (0.0847978671394, -1.18468700967e-07, -0.0202829887418),
                    (2.33798965963e-05, 0.694869229294, 1.96996243915e-05, 0.719136115937),
                    (0.00386732125546, 0.00373180535691, 0.000358773350754)),
    "jaco_link_4": _WRIST_INERTIA,
    "jaco_link_5": _WRIST_INERTIA,
    "jaco_link_hand": (0.580740399241, (0.00361319978389, -6.22410242369e-05, -0.058374923362),
                       (0.66911436088, -0.237618401138, -0.237989892121, 0.662709799801),
                       (0.000817145911863, 0.000671191559087, 0.00060680672106)),
    "jaco_link_finger_1": _FINGER_INERTIA,
    "jaco_link_finger_2": _FINGER_INERTIA,
    "jaco_link_finger_3": _FINGER_INERTIA,
}

# Mesh-geom centres in their link frames (compiled geom_pos of the mesh geoms, MuJoCo 2.2.2):
# the reference's _get_pos of these geom names returns them. hand_pos = mean of the hand and
# the three finger points (tasks.md 1.6 and 6).
POINTS = [
    ("hand_point_hand", "jaco_link_hand",
     (0.00361319978389, -6.22410242369e-05, -0.058374923362)),
    ("hand_point_finger_1", "jaco_link_finger_1",
     (0.0485761109968, -0.000715511164796, 2.09499415276e-08)),
    ("hand_point_finger_2", "jaco_link_finger_2",
     (0.0485761109968, -0.000715511164796, 2.09499415276e-08)),
    ("hand_point_finger_3", "jaco_link_finger_3",
     (0.0485761109968, -0.000715511164796, 2.09499415276e-08)),
    # geom centre of jaco_link_base, the aim point of the Catch throw (tasks.md 7.2)
    ("base_point", "jaco_link_base", (-3.14011969372e-08, 0.000451918819094, 0.0770704436724)),
]

# --------------------------------------------------------------------------------------------
# Collision primitives in link frames, fitted to the reference mesh extents (measure_stl.py).
# ("box", centre, rpy, (sx, sy, sz) full sizes) | ("cylinder"|"capsule", centre, rpy, r, length)
# A capsule's length is that of its cylindrical part. Cylinders/capsules lie along local z.
HALF_PI = math.pi / 2


def _capsule_between(p0, p1, r):
    """A capsule whose segment runs from p0 to p1 (in the x-z plane of the link)."""
    d = [b - a for a, b in zip(p0, p1)]
    length = math.sqrt(sum(c * c for c in d))
    assert abs(d[1]) < 1e-12, "segment must lie in the x-z plane"
    pitch = math.atan2(d[0], d[2])  # Ry(pitch) maps z onto the segment direction
    centre = tuple((a + b) / 2 for a, b in zip(p0, p1))
    return ("capsule", centre, (0, pitch, 0), r, length)


# link_4 and link_5 (one mesh): vertical barrel r 0.0315 from z 0 down, elbowing toward the next
# joint at (0.0343, 0, -0.06588) whose axis is (0.819, 0, -0.574).
_WRIST = [
    ("cylinder", (0, 0, -0.0175), (0, 0, 0), 0.0315, 0.035),
    _capsule_between((0, 0, -0.035), (0.0214, 0, -0.0569), 0.0315),
]


def _finger():
    # finger frame: long axis +x from -0.005 to 0.1137, closing side (facing the object) +y,
    # thickness y -0.0109..+0.0106, width z +-0.0095; the inner face tapers toward the tip.
    def box(x0, x1, y0, y1):
        return ("box", ((x0 + x1) / 2, (y0 + y1) / 2, 0.0), (0, 0, 0),
                (x1 - x0, y1 - y0, 0.019))
    # the pad's inner face is a plane sloping from y 0.0106 (knuckle, x 0.005) to 0.0089
    # (x 0.0745): y = 0.0108 - 0.025 x; an inner plate (4 mm thick, its top face on that plane,
    # edges 0.5 mm in from the finger's rounded sides) sits on a core box.
    yaw = math.atan(-0.025)
    x0, x1, thick = -0.005, 0.0745, 0.004
    xc = (x0 + x1) / 2
    plate = ("box", (xc, 0.0108 - 0.025 * xc - thick / 2 / math.cos(yaw), 0.0), (0, 0, yaw),
             ((x1 - x0) / math.cos(yaw), thick, 0.018))
    # distal boxes: inner-face heights are the means of the hull's over each box's x range
    return [box(x0, x1, -0.0103, 0.0085),           # pad core, outer face flat at -0.0103
            plate,
            box(0.0745, 0.090, -0.0108, 0.0081),    # distal, inner face 0.0089..0.0071
            box(0.090, 0.100, -0.0109, 0.0054),     # inner face 0.0071..0.0033
            box(0.100, 0.107, -0.0105, 0.0020),     # inner face 0.0033..0.0002
            box(0.107, 0.1137, -0.0088, -0.0015)]   # tip, inner face 0.0002..-0.0049


COLLISIONS = {
    "jaco_link_base": [
        # the reference's own pedestal capsule: r 0.045, half-length 0.125, at z -0.125
        ("capsule", (0, 0, -0.125), (0, 0, 0), 0.045, 0.25),
        # base housing: r 0.0413, z 0..0.1538
        ("cylinder", (0, 0, 0.0769), (0, 0, 0), 0.0413, 0.1538),
    ],
    "jaco_link_1": [("cylinder", (0, 0, -0.0792), (0, 0, 0), 0.0413, 0.1584)],
    "jaco_link_2": [
        ("cylinder", (0, 0, -0.02755), (0, 0, 0), 0.0413, 0.0551),      # joint-2 housing
        ("cylinder", (0.41, 0, -0.02755), (0, 0, 0), 0.0413, 0.0551),   # joint-3 housing
        ("box", (0.205, 0, -0.04005), (0, 0, 0), (0.41, 0.0826, 0.0301)),  # tube
    ],
    "jaco_link_3": [
        ("cylinder", (0, 0, -0.02275), (0, 0, 0), 0.0413, 0.0455),      # joint-3 housing
        ("box", (0.07, 0, -0.0258), (0, 0, 0), (0.08, 0.078, 0.0394)),  # tube, thick end
        ("box", (0.15, 0, -0.0170), (0, 0, 0), (0.08, 0.070, 0.0500)),  # tube, thin end
        ("cylinder", (0.197, 0, -0.01125), (0, HALF_PI, 0), 0.0315, 0.02),  # joint-4 housing
    ],
    "jaco_link_4": _WRIST,
    "jaco_link_5": _WRIST,
    "jaco_link_hand": [
        ("cylinder", (0, 0, -0.024), (0, 0, 0), 0.038, 0.048),          # wrist ring
        ("box", (0.0002, -0.0002, -0.0725), (0, 0, 0), (0.1166, 0.0928, 0.049)),  # palm
        ("box", (-0.001, 0, -0.1042), (0, 0, 0), (0.1, 0.0792, 0.0142)),  # finger mount face
    ],
    "jaco_link_finger_1": _finger(),
    "jaco_link_finger_2": _finger(),
    "jaco_link_finger_3": _finger(),
}

ARM_RGBA = (0.07, 0.07, 0.1, 1.0)
HAND_RGBA = (0.13, 0.13, 0.13, 1.0)


# --------------------------------------------------------------------------------------------
def quat_normalize(q):
    n = math.sqrt(sum(c * c for c in q))
    return tuple(c / n for c in q)


def quat_to_matrix(q):
    w, x, y, z = quat_normalize(q)
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def rpy_to_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = (math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y),
                              math.sin(y))
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def matrix_to_rpy(m):
    """URDF rpy of R = Rz(y) Ry(p) Rx(r); exact up to rounding, also at gimbal lock."""
    cp = math.hypot(m[0][0], m[1][0])
    p = math.atan2(-m[2][0], cp)
    if cp > 1e-9:
        r = math.atan2(m[2][1], m[2][2])
        y = math.atan2(m[1][0], m[0][0])
    else:  # pitch = +-pi/2: only r -+ y is defined; take y = 0
        r = math.atan2(-m[1][2], m[1][1])
        y = 0.0
    return r, p, y


def quat_to_rpy(q):
    m = quat_to_matrix(q)
    rpy = matrix_to_rpy(m)
    back = rpy_to_matrix(*rpy)
    err = max(abs(back[i][j] - m[i][j]) for i in range(3) for j in range(3))
    assert err < 1e-12, f"rpy round trip error {err} for quat {q}"
    return rpy


def fmt(v):
    """Shortest repr that round-trips, with -0 and tiny noise cleaned."""
    if abs(v) < 1e-15:
        v = 0.0
    s = repr(float(v))
    return s[:-2] if s.endswith(".0") else s


def vec(vs):
    return " ".join(fmt(v) for v in vs)


def inertial_xml(name, ind):
    if name not in INERTIA:
        return (f'{ind}<inertial>\n{ind}  <mass value="0"/>\n'
                f'{ind}  <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>\n'
                f'{ind}</inertial>\n')
    mass, ipos, iquat, diag = INERTIA[name]
    return (f'{ind}<inertial>\n'
            f'{ind}  <origin xyz="{vec(ipos)}" rpy="{vec(quat_to_rpy(iquat))}"/>\n'
            f'{ind}  <mass value="{fmt(mass)}"/>\n'
            f'{ind}  <inertia ixx="{fmt(diag[0])}" ixy="0" ixz="0" iyy="{fmt(diag[1])}" iyz="0" '
            f'izz="{fmt(diag[2])}"/>\n'
            f'{ind}</inertial>\n')


def geometry_xml(shape):
    kind = shape[0]
    if kind == "box":
        return f'<box size="{vec(shape[3])}"/>', ""
    attr = ' skillbridge:shape="capsule"' if kind == "capsule" else ""
    return f'<cylinder radius="{fmt(shape[3])}" length="{fmt(shape[4])}"/>', attr


def link_xml(name):
    ind = "    "
    out = [f'  <link name="{name}">\n', inertial_xml(name, ind)]
    if name in COLLISIONS:
        rgba = HAND_RGBA if name == "jaco_link_hand" else ARM_RGBA
        out.append(f'{ind}<visual>\n{ind}  <origin xyz="0 0 0" rpy="0 0 0"/>\n'
                   f'{ind}  <geometry><mesh filename="meshes/{name}.obj"/></geometry>\n'
                   f'{ind}  <material name="{name}_material"><color rgba="{vec(rgba)}"/>'
                   f'</material>\n{ind}</visual>\n')
        for shape in COLLISIONS[name]:
            geom, attr = geometry_xml(shape)
            out.append(f'{ind}<collision{attr}>\n'
                       f'{ind}  <origin xyz="{vec(shape[1])}" rpy="{vec(shape[2])}"/>\n'
                       f'{ind}  <geometry>{geom}</geometry>\n{ind}</collision>\n')
        out.append(f'{ind}<contact>\n'
                   f'{ind}  <lateral_friction value="{fmt(FRICTION)}"/>\n'
                   f'{ind}  <rolling_friction value="0"/>\n'
                   f'{ind}  <spinning_friction value="0"/>\n'
                   f'{ind}  <restitution value="0"/>\n'
                   f'{ind}</contact>\n')
    out.append("  </link>\n")
    return "".join(out)


def joint_xml(body):
    name, parent, pos, quat, jname, axis, limited = body
    rpy = quat_to_rpy(quat)
    ind = "    "
    if jname is None:
        return (f'  <joint name="{name}_fixed" type="fixed">\n{ind}<parent link="{parent}"/>\n'
                f'{ind}<child link="{name}"/>\n'
                f'{ind}<origin xyz="{vec(pos)}" rpy="{vec(rpy)}"/>\n  </joint>\n')
    kind = "revolute" if limited else "continuous"
    out = [f'  <joint name="{jname}" type="{kind}">\n', f'{ind}<parent link="{parent}"/>\n',
           f'{ind}<child link="{name}"/>\n',
           f'{ind}<origin xyz="{vec(pos)}" rpy="{vec(rpy)}"/>\n',
           f'{ind}<axis xyz="{vec(axis)}"/>\n']
    if limited:
        out.append(f'{ind}<limit lower="{fmt(FINGER_RANGE[0])}" upper="{fmt(FINGER_RANGE[1])}" '
                   f'effort="{GEAR[jname]}" velocity="100"/>\n')
    out.append(f'{ind}<dynamics damping="{fmt(DAMPING)}" skillbridge:armature="{fmt(ARMATURE)}" '
               f'skillbridge:ref="0"/>\n')
    out.append(f'{ind}<skillbridge:actuator gear="{GEAR[jname]}" ctrl_range="-1 1"/>\n')
    out.append("  </joint>\n")
    return "".join(out)


def point_xml(point):
    name, parent, pos = point
    return (f'  <joint name="{name}_fixed" type="fixed">\n    <parent link="{parent}"/>\n'
            f'    <child link="{name}"/>\n    <origin xyz="{vec(pos)}" rpy="0 0 0"/>\n'
            f'  </joint>\n' + link_xml(name))


HEADER = """<?xml version="1.0"?>
<!-- Kinova Jaco arm, 6 arm hinges + 3 finger hinges: skillbridge's own model.
     GENERATED by scripts/jaco/make_urdf.py; edit the script, not this file.
     Kinematics, masses and inertias: the authors' MuJoCo model (jaco_pick.xml) as MuJoCo 2.2.2
     compiles it. Collision shapes: our primitives fitted to the reference mesh extents.
     Visual meshes: our own (scripts/jaco/make_meshes.py). Verified against MuJoCo by
     scripts/jaco/check_against_mujoco.cc (robots/jaco/README.md).
     Arm links never collide with each other in the reference (conaffinity 0), hence
     self_collision="false". The <mujoco> element only tells MuJoCo's URDF reader (used by the
     checker) to keep every link as its own body. -->
<robot name="jaco" xmlns:skillbridge="https://skillbridge.dev/urdf" skillbridge:self_collision="false">
  <mujoco><compiler fusestatic="false" discardvisual="true"/></mujoco>
  <link name="world"/>
"""


def main():
    out_path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "../../robots/jaco/jaco.urdf")
    parts = [HEADER]
    points_by_parent = {}
    for p in POINTS:
        points_by_parent.setdefault(p[1], []).append(p)
    for body in BODIES:
        parts.append(joint_xml(body))
        parts.append(link_xml(body[0]))
        for p in points_by_parent.get(body[0], []):
            parts.append(point_xml(p))
    parts.append("</robot>\n")
    text = "".join(parts)
    tmp = out_path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, out_path)
    print(f"wrote {os.path.normpath(out_path)} ({len(text)} bytes)")


if __name__ == "__main__":
    main()
