#!/usr/bin/env python3
"""Writes the tiny meshes of the test robots (tests/data/robots/*/meshes). Every mesh is an
axis-aligned box, so a test can check its extents by hand: STL (binary and ASCII), COLLADA (with a
<unit> and a node transform, which a loader must apply) and OBJ. Run from anywhere; it rewrites
the files in place."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# the 12 triangles of a box, as corner indices; corner i has bits (x, y, z)
TRIANGLES = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
             (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]


def corners(lo, hi):
    return [(hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2])
            for i in range(8)]


def write(path, data, mode="w"):
    path = os.path.join(HERE, path)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, mode) as f:
        f.write(data)


def stl_binary(path, lo, hi):
    c = corners(lo, hi)
    out = bytearray(b"skillbridge test box".ljust(80, b" "))
    out += struct.pack("<I", len(TRIANGLES))
    for t in TRIANGLES:
        out += struct.pack("<3f", 0, 0, 0)  # readers recompute normals
        for i in t:
            out += struct.pack("<3f", *c[i])
        out += struct.pack("<H", 0)
    write(path, bytes(out), "wb")


def stl_ascii(path, lo, hi):
    c = corners(lo, hi)
    lines = ["solid box"]
    for t in TRIANGLES:
        lines += ["  facet normal 0 0 0", "    outer loop"]
        lines += ["      vertex %g %g %g" % c[i] for i in t]
        lines += ["    endloop", "  endfacet"]
    lines.append("endsolid box")
    write(path, "\n".join(lines) + "\n")


def obj(path, lo, hi):
    c = corners(lo, hi)
    lines = ["# skillbridge test box"] + ["v %g %g %g" % p for p in c]
    lines += ["f %d %d %d" % (a + 1, b + 1, d + 1) for a, b, d in TRIANGLES]
    write(path, "\n".join(lines) + "\n")


def dae(path, lo, hi, meter=1.0, translate=(0, 0, 0)):
    c = corners(lo, hi)
    floats = " ".join("%g %g %g" % p for p in c)
    indices = " ".join("%d %d %d" % t for t in TRIANGLES)
    write(path, f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="unit" meter="{meter:g}"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="box" name="box">
      <mesh>
        <source id="box-pos">
          <float_array id="box-pos-array" count="24">{floats}</float_array>
          <technique_common>
            <accessor source="#box-pos-array" count="8" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="box-vtx"><input semantic="POSITION" source="#box-pos"/></vertices>
        <triangles count="12"><input semantic="VERTEX" source="#box-vtx" offset="0"/><p>{indices}</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="box-node" name="box-node">
        <translate>{translate[0]:g} {translate[1]:g} {translate[2]:g}</translate>
        <instance_geometry url="#box"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
""")


# arm6: millimetre STL (scaled in the URDF), centimetre COLLADA with a node offset
dae("arm6/meshes/base.dae", (-8, -8, 0), (8, 8, 10), meter=0.01)
dae("arm6/meshes/shoulder.dae", (-6, -6, -6), (6, 6, 6), meter=0.01, translate=(0, 0, 4))
stl_binary("arm6/meshes/upper_arm.stl", (-50, -50, 0), (50, 50, 425))
stl_ascii("arm6/meshes/forearm.stl", (-40, -40, 0), (40, 40, 392))
# quad: OBJ in metres
obj("quad/meshes/trunk.obj", (-0.19, -0.05, -0.05), (0.19, 0.05, 0.05))
obj("quad/meshes/thigh.obj", (-0.02, -0.0125, -0.2), (0.02, 0.0125, 0))
obj("quad/meshes/calf.obj", (-0.01, -0.01, -0.2), (0.01, 0.01, 0))
