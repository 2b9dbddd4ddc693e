#!/usr/bin/env python3
"""Writes the malformed-input catalogue into tests/malformed/files/ (run once;
the files are committed). Each file breaks one rule of its format; the
manifest (manifest.txt) says which tool reads it. Standard library only."""

import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "files")

CLOUD_HEADER = ("ply\nformat {encoding} 1.0\nelement vertex {count}\n"
                "property float x\nproperty float y\nproperty float z\n"
                "property float nx\nproperty float ny\nproperty float nz\nend_header\n")


def write(name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(HERE, name), mode, **({} if mode == "wb" else {"newline": "\n"})) as out:
        out.write(data)


def cloud_ascii(rows, header=None):
    header = header or CLOUD_HEADER.format(encoding="ascii", count=len(rows))
    return header + "".join(row + "\n" for row in rows)


def binary_points(points):
    return b"".join(struct.pack("<6f", *p) for p in points)


GOOD_ROWS = ["0 0 0 0 0 1", "0.01 0 0 0 0 1", "0 0.01 0 0 0 1"]
GOOD_POINTS = [(0, 0, 0, 0, 0, 1), (0.01, 0, 0, 0, 0, 1), (0, 0.01, 0, 0, 0, 1)]


def main():
    os.makedirs(HERE, exist_ok=True)
    # --- PLY clouds ----------------------------------------------------------
    write("cloud_bad_magic.ply", "plx\n" + cloud_ascii(GOOD_ROWS)[4:])
    write("cloud_big_endian.ply",
          CLOUD_HEADER.format(encoding="binary_big_endian", count=3).encode() +
          b"".join(struct.pack(">6f", *p) for p in GOOD_POINTS))
    write("cloud_truncated_binary.ply",
          CLOUD_HEADER.format(encoding="binary_little_endian", count=10).encode() + binary_points(GOOD_POINTS))
    # Long rows around the short one, so the file is big enough and the row itself is what fails.
    write("cloud_ascii_row_short.ply", cloud_ascii(["0.000000 0.000000 0.000000 0.000000 0.000000 1.000000",
                                                    "0.010000 0.000000",
                                                    "0.000000 0.010000 0.000000 0.000000 0.000000 1.000000"]))
    write("cloud_missing_x.ply",
          "ply\nformat ascii 1.0\nelement vertex 2\nproperty float y\nproperty float z\nend_header\n0 0\n1 1\n")
    write("cloud_nonfinite.ply", cloud_ascii(["0 0 0 0 0 1", "nan 0 0 0 0 1", "0 0.01 0 0 0 1"]))
    write("cloud_nonfinite_binary.ply",
          CLOUD_HEADER.format(encoding="binary_little_endian", count=3).encode() +
          binary_points([GOOD_POINTS[0], (float("inf"), 0, 0, 0, 0, 1), GOOD_POINTS[2]]))
    write("cloud_huge_count.ply",
          CLOUD_HEADER.format(encoding="binary_little_endian", count=4000000000).encode() + binary_points(GOOD_POINTS))
    write("cloud_missing_end_header.ply", cloud_ascii(GOOD_ROWS).replace("end_header\n", ""))
    write("cloud_two_normal_components.ply",
          "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
          "property float nx\nproperty float ny\nend_header\n0 0 0 0 1\n1 1 1 0 1\n")
    write("cloud_bad_property_type.ply", cloud_ascii(GOOD_ROWS).replace("property float x", "property float128 x"))
    write("cloud_negative_count.ply", cloud_ascii(GOOD_ROWS, CLOUD_HEADER.format(encoding="ascii", count=-3)))
    write("cloud_empty_file.ply", "")

    # --- meshes read by sample-surface ------------------------------------------
    write("mesh_off_bad_counts.off", "OFF\n4 four 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n")
    write("mesh_off_index_out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
    write("mesh_off_truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1")
    write("mesh_off_nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")
    write("mesh_off_empty.off", "OFF\n0 0 0\n")
    write("mesh_ply_index_out_of_range.ply",
          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")
    triangle = struct.pack("<12f", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0) + b"\0\0"
    write("mesh_stl_truncated_binary.stl", b"binary STL".ljust(80, b" ") + struct.pack("<I", 100) + triangle * 2)
    write("mesh_stl_bad_ascii.stl",
          "solid broken\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0\n"
          "   vertex 0 1 0\n  endloop\n endfacet\nendsolid broken\n")

    # Wavefront OBJ: a tetrahedron with one thing wrong each (the valid forms,
    # quads, n-gons, v/vt/vn, negative indices, CRLF, no .mtl, are unit tests
    # in tests/core/mesh_io_test.cpp).
    tetra = "mtllib absent.mtl\nv 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0 0 0.1\n"
    faces = "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
    write("mesh_obj_index_out_of_range.obj", tetra + faces.replace("f 2 3 4", "f 2 3 5"))
    write("mesh_obj_negative_out_of_range.obj", tetra + "f -4 -2 -3\nf -4 -3 -1\nf -4 -1 -2\nf -3 -2 -5\n")
    write("mesh_obj_nan.obj", tetra.replace("v 0.1 0 0", "v 0.1 nan 0") + faces)
    write("mesh_obj_zero_index.obj", tetra + faces.replace("f 1 3 2", "f 0 3 2"))
    write("mesh_obj_two_corners.obj", tetra + faces.replace("f 1 3 2", "f 1 3"))
    write("mesh_obj_bad_corner.obj", tetra + faces.replace("f 1 3 2", "f 1/x 3 2"))
    write("mesh_obj_texcoord_out_of_range.obj", tetra + "vt 0 0\n" + faces.replace("f 1 3 2", "f 1/1 3/2 2/1"))
    write("mesh_obj_short_vertex.obj", tetra.replace("v 0 0 0.1", "v 0 0") + faces)
    write("mesh_obj_no_faces.obj", tetra + "l 1 2\nl 2 3\n")
    write("mesh_obj_crlf_nan.obj", (tetra.replace("v 0 0 0.1", "v 0 0 NaN") + faces).replace("\n", "\r\n"))

    # --- scenes read by inspect --kind scene ---------------------------------------
    write("scene_syntax_error.json",
          '{"format": "scene", "version": 1,\n "object": {"mesh": "../../../data/objects/box.off",\n'
          '  "position": [0.4, 0.0, 0.2],}\n}\n')
    write("scene_wrong_format.json",
          '{"format": "faces", "version": 1,\n "object": {"mesh": "../../../data/objects/box.off", '
          '"position": [0.4, 0.0, 0.2]}}\n')
    write("scene_newer_version.json",
          '{"format": "scene", "version": 99,\n "object": {"mesh": "../../../data/objects/box.off", '
          '"position": [0.4, 0.0, 0.2]}}\n')
    write("scene_missing_mesh.json", '{"format": "scene", "version": 1,\n "object": {"position": [0.4, 0.0, 0.2]}}\n')
    write("scene_mistyped_position.json",
          '{"format": "scene", "version": 1,\n "object": {"mesh": "../../../data/objects/box.off", '
          '"position": "0.4, 0.0, 0.2"}}\n')
    write("scene_unknown_key.json",
          '{"format": "scene", "version": 1,\n "object": {"mesh": "../../../data/objects/box.off", '
          '"positon": [0.4, 0.0, 0.2]}}\n')
    write("scene_mesh_not_found.json",
          '{"format": "scene", "version": 1,\n "object": {"mesh": "no_such_mesh.off", "position": [0.4, 0.0, 0.2]}}\n')
    write("scene_deep_nesting.json",
          '{"format": "scene", "version": 1, "object": {"mesh": "../../../data/objects/box.off", '
          '"position": [0.4, 0.0, 0.2]}, "seed": ' + "[" * 300 + "]" * 300 + "}\n")
    write("scene_negative_scale.json",
          '{"format": "scene", "version": 1,\n "object": {"mesh": "../../../data/objects/box.off", '
          '"position": [0.4, 0.0, 0.2], "scale": -1}}\n')

    # --- hand profiles read by inspect --kind hand-profile ----------------------------
    write("hand_syntax_error.json", '{"format": "hand-profile", "version": 1, "name": "FRH-4"\n')
    write("hand_wrong_format.json", '{"format": "scene", "version": 1, "name": "FRH-4"}\n')
    write("hand_newer_version.json", '{"format": "hand-profile", "version": 2, "name": "FRH-4"}\n')

    # --- --params files (any tool; sample-surface here) ---------------------------------
    write("params_syntax_error.json", '{"count": 100,,}\n')
    write("params_unknown_option.json", '{"no-such-option": 1}\n')
    write("params_wrong_type.json", '{"count": "many"}\n')
    write("params_not_an_object.json", '[100, 200]\n')


if __name__ == "__main__":
    main()
