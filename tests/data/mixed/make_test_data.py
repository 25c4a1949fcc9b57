#!/usr/bin/env python3
"""Writes the small binary inputs of the mixed test scene (scene.xml) into this directory.

    tetra_binary.ply   a tetrahedron, binary little-endian PLY with normals and uvs
    tetra_ascii.ply    the same tetrahedron with a quad base (ASCII PLY, 5 vertices, 4+2 tris)
    meshes.serialized  two meshes in Mitsuba's format (version 4): a triangle (double
                       precision) and a quad (single precision, with normals and uvs)
    meshes_v3.serialized  the same two meshes in format version 3 (32-bit offset table)
    sky.exr            a 4x2 environment map (RGB float), written with OpenImageIO's oiiotool
    checks.png         a 2x2 texture, written with oiiotool

Standard library only, apart from oiiotool (Debian package openimageio-tools).
"""
import os
import struct
import subprocess
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))

TETRA = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
TETRA_FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def write_binary_ply(path):
    header = (
        "ply\nformat binary_little_endian 1.0\ncomment Aether test data\n"
        "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        "property float u\nproperty float v\n"
        "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
    )
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        for x, y, z in TETRA:
            n = (x - 0.25, y - 0.25, z - 0.25)
            length = sum(c * c for c in n) ** 0.5
            f.write(struct.pack("<8f", x, y, z, *(c / length for c in n), x, y))
        for face in TETRA_FACES:
            f.write(struct.pack("<B3i", 3, *face))


def write_ascii_ply(path):
    vertices = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0.5, 0.5, 1)]
    faces = [(0, 3, 2, 1), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)]
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex 5\n")
        f.write("property float x\nproperty float y\nproperty float z\n")
        f.write("element face 5\nproperty list uchar int vertex_indices\nend_header\n")
        for v in vertices:
            f.write("%g %g %g\n" % v)
        for face in faces:
            f.write("%d %s\n" % (len(face), " ".join(str(i) for i in face)))


def serialized_mesh(version, name, positions, triangles, normals=None, uvs=None, double=False):
    real = "d" if double else "f"
    flags = 0x2000 if double else 0x1000  # double or single precision
    flags |= (0x0001 if normals else 0) | (0x0002 if uvs else 0)
    body = struct.pack("<I", flags)
    if version == 4:
        body += name.encode("utf-8") + b"\0"
    body += struct.pack("<QQ", len(positions), len(triangles))
    for p in positions:
        body += struct.pack("<3" + real, *p)
    for n in normals or []:
        body += struct.pack("<3" + real, *n)
    for uv in uvs or []:
        body += struct.pack("<2" + real, *uv)
    for t in triangles:
        body += struct.pack("<3I", *t)
    return struct.pack("<HH", 0x041C, version) + zlib.compress(body)


def write_serialized(path, version):
    """A triangle in double precision, then a quad in single precision with normals and uvs."""
    meshes = [
        serialized_mesh(version, "triangle", [(0, 0, 0), (2, 0, 0), (0, 2, 0)], [(0, 1, 2)],
                        double=True),
        serialized_mesh(version, "quad", [(0, 0, 1), (3, 0, 1), (3, 1, 1), (0, 1, 1)],
                        [(0, 1, 2), (2, 3, 0)], normals=[(0, 0, 1)] * 4,
                        uvs=[(0, 0), (1, 0), (1, 1), (0, 1)]),
    ]
    offsets, data = [], b""
    for mesh in meshes:
        offsets.append(len(data))
        data += mesh
    entry = "<Q" if version == 4 else "<I"
    for offset in offsets:
        data += struct.pack(entry, offset)
    data += struct.pack("<I", len(meshes))
    with open(path, "wb") as f:
        f.write(data)


def main():
    write_binary_ply(os.path.join(HERE, "tetra_binary.ply"))
    write_ascii_ply(os.path.join(HERE, "tetra_ascii.ply"))
    write_serialized(os.path.join(HERE, "meshes.serialized"), 4)
    write_serialized(os.path.join(HERE, "meshes_v3.serialized"), 3)
    subprocess.run(["oiiotool", "--pattern", "fill:topleft=1,0.5,0.25:topright=0.5,0.5,1:"
                    "bottomleft=0.1,0.1,0.1:bottomright=2,2,2", "4x2", "3", "-d", "float",
                    "-o", os.path.join(HERE, "sky.exr")], check=True)
    subprocess.run(["oiiotool", "--pattern", "checker:width=1:height=1", "2x2", "3", "-d",
                    "uint8", "-o", os.path.join(HERE, "checks.png")], check=True)


if __name__ == "__main__":
    main()
