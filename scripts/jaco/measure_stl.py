#!/usr/bin/env python3
"""Measures the reference Jaco STL meshes (read-only) so that our own collision primitives can be
placed: per mesh, the vertex bounding box and the volume centroid in the link frame (the reference
mesh geoms have no pos/quat, so STL coordinates are link-frame coordinates), and optional slices.

Usage: python3 scripts/jaco/measure_stl.py [MESHDIR] [--slices MESH AXIS N]
Pure Python (no numpy). Prints numbers only; writes nothing."""
import os
import struct
import sys

MESHES = ["jaco_link_base", "jaco_link_1", "jaco_link_2", "jaco_link_3", "jaco_link_4",
          "jaco_link_5", "jaco_link_hand", "jaco_link_finger_1", "jaco_link_finger_2",
          "jaco_link_finger_3"]


def read_stl(path):
    """Returns a list of triangles ((x,y,z), (x,y,z), (x,y,z)) from a binary STL."""
    with open(path, "rb") as f:
        data = f.read()
    n = struct.unpack_from("<I", data, 80)[0]
    if 84 + 50 * n != len(data):
        raise ValueError(f"{path}: not a binary STL ({n} triangles, {len(data)} bytes)")
    tris = []
    for i in range(n):
        v = struct.unpack_from("<12f", data, 84 + 50 * i)
        tris.append((v[3:6], v[6:9], v[9:12]))
    return tris


def volume_centroid(tris):
    """Signed-tetrahedron volume and centroid of a closed triangle mesh."""
    vol = 0.0
    cx = cy = cz = 0.0
    for a, b, c in tris:
        v = (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
             a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
        vol += v
        cx += v * (a[0] + b[0] + c[0]) / 4.0
        cy += v * (a[1] + b[1] + c[1]) / 4.0
        cz += v * (a[2] + b[2] + c[2]) / 4.0
    return vol, (cx / vol, cy / vol, cz / vol)


def bbox(points):
    lo = [min(p[i] for p in points) for i in range(3)]
    hi = [max(p[i] for p in points) for i in range(3)]
    return lo, hi


def main():
    args = sys.argv[1:]
    meshdir = os.path.join(os.path.dirname(__file__), "../../../shared/reference/mjcf/meshes")
    if args and not args[0].startswith("--"):
        meshdir = args.pop(0)
    if args and args[0] == "--slices":
        name, axis, n = args[1], "xyz".index(args[2]), int(args[3])
        pts = {v for t in read_stl(os.path.join(meshdir, name + ".stl")) for v in t}
        lo, hi = bbox(pts)
        step = (hi[axis] - lo[axis]) / n
        for k in range(n):
            a, b = lo[axis] + k * step, lo[axis] + (k + 1) * step
            sl = [p for p in pts if a <= p[axis] <= b]
            if not sl:
                continue
            slo, shi = bbox(sl)
            print(f"{'xyz'[axis]} in [{a:+.4f},{b:+.4f}] n={len(sl):4d} "
                  f"lo=({slo[0]:+.4f},{slo[1]:+.4f},{slo[2]:+.4f}) "
                  f"hi=({shi[0]:+.4f},{shi[1]:+.4f},{shi[2]:+.4f})")
        return
    for name in MESHES:
        tris = read_stl(os.path.join(meshdir, name + ".stl"))
        pts = {v for t in tris for v in t}
        lo, hi = bbox(pts)
        vol, c = volume_centroid(tris)
        print(f"{name:20s} tris={len(tris):5d} verts={len(pts):5d} vol={vol:.6e} m3 "
              f"mass@1000={vol*1000:.6f} kg")
        print(f"  bbox lo=({lo[0]:+.5f},{lo[1]:+.5f},{lo[2]:+.5f}) "
              f"hi=({hi[0]:+.5f},{hi[1]:+.5f},{hi[2]:+.5f})")
        print(f"  centroid=({c[0]:+.7f},{c[1]:+.7f},{c[2]:+.7f})")


if __name__ == "__main__":
    main()
