#!/usr/bin/env python3
"""Renders robots/jaco/jaco.urdf (visual OBJ meshes, or collision shapes with --collision) at a
joint configuration into a PNG, with a pure-Python z-buffer rasteriser. For eyeballing the
generated meshes; not used by the build or the tests.

Usage: python3 scripts/jaco/preview.py OUT.png [--collision] [--q q1,...,q9] [--view az,el]
           [--centre x,y,z] [--span metres]
"""
import math
import os
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
URDF = os.path.join(HERE, "../../robots/jaco/jaco.urdf")


def rpy_matrix(r, p, y):
    cr, sr, cp, sp, cy, sy = (math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y),
                              math.sin(y))
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr], [-sp, cp * sr, cp * cr]]


def axis_angle(ax, a):
    x, y, z = ax
    c, s, t = math.cos(a), math.sin(a), 1 - math.cos(a)
    return [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
            [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
            [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mat_vec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def compose(t1, t2):
    r1, p1 = t1
    r2, p2 = t2
    return mat_mul(r1, r2), [a + b for a, b in zip(mat_vec(r1, p2), p1)]


def origin_of(el):
    o = el.find("origin")
    xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
    rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
    return rpy_matrix(*rpy), xyz


def forward_kinematics(root, q):
    """World pose of every link; q in URDF order of the moving joints."""
    poses = {"world": ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [0, 0, 0])}
    qi = 0
    for j in root.findall("joint"):
        x_pj = compose(poses[j.find("parent").get("link")], origin_of(j))
        if j.get("type") != "fixed":
            ax = [float(v) for v in j.find("axis").get("xyz").split()]
            x_pj = compose(x_pj, (axis_angle(ax, q[qi]), [0, 0, 0]))
            qi += 1
        poses[j.find("child").get("link")] = x_pj
    return poses


def load_obj(path):
    verts, tris = [], []
    for line in open(path):
        if line.startswith("v "):
            verts.append([float(v) for v in line.split()[1:4]])
        elif line.startswith("f "):
            idx = [int(t.split("/")[0]) - 1 for t in line.split()[1:]]
            tris.append([verts[i] for i in idx[:3]])
    return tris


def primitive_tris(geom, shape):
    """Triangles of a collision primitive in its own frame."""
    if geom.tag == "box":
        sx, sy, sz = [float(v) / 2 for v in geom.get("size").split()]
        c = [[x, y, z] for x in (-sx, sx) for y in (-sy, sy) for z in (-sz, sz)]
        quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        return [t for a, b, cc, d in quads for t in ([c[a], c[b], c[cc]], [c[a], c[cc], c[d]])]
    r, h = float(geom.get("radius")), float(geom.get("length")) / 2
    ring = [(r * math.cos(2 * math.pi * i / 24), r * math.sin(2 * math.pi * i / 24))
            for i in range(24)]
    tris = []
    for i in range(24):
        (x0, y0), (x1, y1) = ring[i], ring[(i + 1) % 24]
        tris += [[[x0, y0, -h], [x1, y1, -h], [x1, y1, h]], [[x0, y0, -h], [x1, y1, h], [x0, y0, h]]]
        for e in (-1, 1):
            tip = [0, 0, e * (h + (r if shape == "capsule" else 0))]
            tris.append([[x0, y0, e * h], [x1, y1, e * h], tip])
    return tris


def gather(root, poses, collision):
    out = []  # (triangle in world, rgb)
    base_dir = os.path.dirname(URDF)
    for link in root.findall("link"):
        name = link.get("name")
        if collision:
            for c in link.findall("collision"):
                shape = c.get("{https://skillbridge.dev/urdf}shape", "")
                geom = list(c.find("geometry"))[0]
                x = compose(poses[name], origin_of(c))
                col = (0.3, 0.6, 0.9) if "finger" in name else (0.7, 0.7, 0.75)
                out += [([[a + b for a, b in zip(mat_vec(x[0], p), x[1])] for p in t], col)
                        for t in primitive_tris(geom, shape)]
        else:
            v = link.find("visual")
            if v is None:
                continue
            mesh = v.find("geometry/mesh").get("filename")
            x = compose(poses[name], origin_of(v))
            col = (0.35, 0.35, 0.42) if name != "jaco_link_hand" else (0.5, 0.5, 0.5)
            if "finger" in name:
                col = (0.45, 0.45, 0.55)
            out += [([[a + b for a, b in zip(mat_vec(x[0], p), x[1])] for p in t], col)
                    for t in load_obj(os.path.join(base_dir, mesh))]
    return out


def render(tris, path, az, el, centre, span, w=640, h=640):
    ca, sa, ce, se = math.cos(az), math.sin(az), math.cos(el), math.sin(el)
    fwd = [-ce * ca, -ce * sa, -se]          # view direction
    right = [-sa, ca, 0]
    up = [right[1] * fwd[2] - right[2] * fwd[1], right[2] * fwd[0] - right[0] * fwd[2],
          right[0] * fwd[1] - right[1] * fwd[0]]
    s = w / span
    light = [0.4, -0.3, 0.85]
    zbuf = [1e9] * (w * h)
    img = bytearray([255] * (w * h * 3))
    for tri, col in tris:
        pts = []
        for p in tri:
            d = [p[i] - centre[i] for i in range(3)]
            pts.append((w / 2 + s * sum(d[i] * right[i] for i in range(3)),
                        h / 2 - s * sum(d[i] * up[i] for i in range(3)),
                        sum(d[i] * fwd[i] for i in range(3))))
        e1 = [tri[1][i] - tri[0][i] for i in range(3)]
        e2 = [tri[2][i] - tri[0][i] for i in range(3)]
        n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
             e1[0] * e2[1] - e1[1] * e2[0]]
        nn = math.sqrt(sum(c * c for c in n)) or 1
        shade = 0.35 + 0.65 * abs(sum(n[i] * light[i] for i in range(3)) / nn)
        rgb = bytes(min(255, int(255 * c * shade)) for c in col)
        (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) = pts
        area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        if abs(area) < 1e-12:
            continue
        for py in range(max(0, int(min(y0, y1, y2))), min(h, int(max(y0, y1, y2)) + 1)):
            for px in range(max(0, int(min(x0, x1, x2))), min(w, int(max(x0, x1, x2)) + 1)):
                a = ((x1 - px) * (y2 - py) - (x2 - px) * (y1 - py)) / area
                b = ((x2 - px) * (y0 - py) - (x0 - px) * (y2 - py)) / area
                c = 1 - a - b
                if a < 0 or b < 0 or c < 0:
                    continue
                z = a * z0 + b * z1 + c * z2
                k = py * w + px
                if z < zbuf[k]:
                    zbuf[k] = z
                    img[3 * k:3 * k + 3] = rgb
    raw = b"".join(b"\0" + bytes(img[3 * w * y:3 * w * (y + 1)]) for y in range(h))

    def chunk(tag, data):
        return (struct.pack(">I", len(data)) + tag + data +
                struct.pack(">I", zlib.crc32(tag + data) & 0xffffffff))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)


def main():
    args = sys.argv[1:]
    out = args.pop(0)
    collision = "--collision" in args
    q = [0.0] * 9
    az, el = math.radians(-60), math.radians(20)
    if "--q" in args:
        q = [float(v) for v in args[args.index("--q") + 1].split(",")]
    if "--view" in args:
        az, el = [math.radians(float(v)) for v in args[args.index("--view") + 1].split(",")]
    centre = [0.2, 0.1, 0.35]
    span = 1.1
    if "--centre" in args:
        centre = [float(v) for v in args[args.index("--centre") + 1].split(",")]
    if "--span" in args:
        span = float(args[args.index("--span") + 1])
    root = ET.parse(URDF).getroot()
    render(gather(root, forward_kinematics(root, q), collision), out, az, el, centre, span)


if __name__ == "__main__":
    main()
