#!/usr/bin/env python3
"""Generates the bundled object models in data/objects/ (see data/objects/README.md).

    python3 scripts/make_objects.py --simplify-mesh BUILD/bin/simplify-mesh

writes sphere.off, box.off, cylinder.off, receiver.off, bunny.ply and, with
the simplify-mesh tool, bunny_sim.ply + bunny_sim.deviation.json. Every mesh
is checked before it is written: closed (every edge shared by exactly two
triangles traversing it in opposite directions), outward (signed volume > 0),
origin at its bounding-box centre. Pure Python 3 standard library, so the
output is the same on every machine with the same inputs.
"""

import argparse
import math
import os
import struct
import subprocess
import sys
import tarfile

CGAL_DATA = "/usr/share/doc/libcgal-dev/data.tar.gz"   # Debian package libcgal-demo
BUNNY_MEMBER = "data/meshes/bunny00.off"


# --- mesh helpers -------------------------------------------------------------

def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def signed_volume(vertices, triangles):
    return sum(dot(vertices[a], cross(vertices[b], vertices[c])) for a, b, c in triangles) / 6.0


def check_solid(name, vertices, triangles):
    """Refuses a mesh that is not a closed, consistently and outward oriented solid."""
    directed = {}
    for tri in triangles:
        if len(set(tri)) != 3:
            sys.exit(f"{name}: degenerate triangle {tri}")
        for k in range(3):
            edge = (tri[k], tri[(k + 1) % 3])
            directed[edge] = directed.get(edge, 0) + 1
    for (a, b), count in directed.items():
        if count != 1 or directed.get((b, a), 0) != 1:
            sys.exit(f"{name}: edge {a}-{b} is not shared by exactly two opposite triangles")
    volume = signed_volume(vertices, triangles)
    if not volume > 0:
        sys.exit(f"{name}: signed volume {volume} is not positive (inward orientation)")
    used = {i for tri in triangles for i in tri}
    if len(used) != len(vertices):
        sys.exit(f"{name}: {len(vertices) - len(used)} unused vertices")
    return volume


def centred(vertices):
    """Moves the bounding-box centre to the origin."""
    lo = [min(v[k] for v in vertices) for k in range(3)]
    hi = [max(v[k] for v in vertices) for k in range(3)]
    centre = [(lo[k] + hi[k]) / 2.0 for k in range(3)]
    # + 0.0 turns -0.0 into 0.0, so the text is the same whatever the rounding path.
    return [tuple(v[k] - centre[k] + 0.0 for k in range(3)) for v in vertices]


def extent(vertices):
    return [max(v[k] for v in vertices) - min(v[k] for v in vertices) for k in range(3)]


def write_off(path, vertices, triangles):
    lines = ["OFF", f"{len(vertices)} {len(triangles)} 0"]
    lines += [" ".join(repr(c + 0.0) for c in v) for v in vertices]
    lines += [f"3 {a} {b} {c}" for a, b, c in triangles]
    with open(path, "w", newline="\n") as out:
        out.write("\n".join(lines) + "\n")


def write_binary_ply(path, vertices, triangles, comment):
    header = (
        "ply\nformat binary_little_endian 1.0\n"
        f"comment {comment}\n"
        f"element vertex {len(vertices)}\n"
        "property float x\nproperty float y\nproperty float z\n"
        f"element face {len(triangles)}\n"
        "property list uchar int vertex_indices\nend_header\n"
    )
    body = bytearray()
    for v in vertices:
        body += struct.pack("<3f", *v)
    for tri in triangles:
        body += struct.pack("<B3i", 3, *tri)
    with open(path, "wb") as out:
        out.write(header.encode("ascii") + bytes(body))


def float32(vertices):
    """The vertices as they will be stored in a float PLY, so checks see what readers get."""
    return [struct.unpack("<3f", struct.pack("<3f", *v)) for v in vertices]


# --- primitives ---------------------------------------------------------------

def icosphere(radius, subdivisions):
    """Icosahedron subdivided `subdivisions` times (20 * 4^n triangles), projected on the sphere."""
    t = (1.0 + math.sqrt(5.0)) / 2.0
    vertices = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
                (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    vertices = [tuple(c / math.sqrt(1.0 + t * t) for c in v) for v in vertices]
    triangles = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
                 (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
                 (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        midpoint = {}

        def middle(a, b):
            key = (min(a, b), max(a, b))
            if key not in midpoint:
                m = [(vertices[a][k] + vertices[b][k]) / 2.0 for k in range(3)]
                length = math.sqrt(sum(c * c for c in m))
                vertices.append(tuple(c / length for c in m))
                midpoint[key] = len(vertices) - 1
            return midpoint[key]

        refined = []
        for a, b, c in triangles:
            ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
            refined += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        triangles = refined
    return [tuple(radius * c for c in v) for v in vertices], triangles


def box(size_x, size_y, size_z):
    hx, hy, hz = size_x / 2.0, size_y / 2.0, size_z / 2.0
    vertices = [(sx * hx, sy * hy, sz * hz) for sz in (-1, 1) for sy in (-1, 1) for sx in (-1, 1)]
    # Index = x_bit + 2 y_bit + 4 z_bit; each face counter-clockwise seen from outside.
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    triangles = []
    for a, b, c, d in quads:
        triangles += [(a, b, c), (a, c, d)]
    return vertices, triangles


def cylinder(radius, height, segments):
    """Axis along z; side of 2 * segments triangles, caps fanned from their centres."""
    vertices = [(0.0, 0.0, -height / 2.0), (0.0, 0.0, height / 2.0)]
    for z in (-height / 2.0, height / 2.0):
        for i in range(segments):
            angle = 2.0 * math.pi * i / segments
            vertices.append((radius * math.cos(angle), radius * math.sin(angle), z))
    bottom = lambda i: 2 + i % segments
    top = lambda i: 2 + segments + i % segments
    triangles = []
    for i in range(segments):
        triangles += [(0, bottom(i + 1), bottom(i)), (1, top(i), top(i + 1)),
                      (bottom(i), bottom(i + 1), top(i + 1)), (bottom(i), top(i + 1), top(i))]
    return vertices, triangles


# --- telephone receiver ---------------------------------------------------------

# Side profile in the x-z plane (m), counter-clockwise: the earpiece cup at -x,
# the mouthpiece at +x, both hanging below a flat bar handle, their mouths
# tilted about 15 degrees outward (asymmetric on purpose: the paper notes the
# receiver is not symmetric). Extruded 5 cm along y with 4 mm chamfers on the
# side edges, so the model consists of large planar faces as in Fig. 4.
RECEIVER_PROFILE = [
    (-0.100, -0.022),  # earpiece mouth, outer edge
    (-0.052, -0.035),  # earpiece mouth, inner edge
    (-0.040, -0.005),  # earpiece inner wall meets the handle
    (0.038, -0.005),   # handle underside
    (0.050, -0.037),   # mouthpiece mouth, inner edge
    (0.100, -0.024),   # mouthpiece mouth, outer edge
    (0.100, 0.008),    # mouthpiece end
    (0.088, 0.020),    # end chamfer
    (-0.088, 0.020),   # handle top
    (-0.100, 0.008),   # earpiece end chamfer
]
RECEIVER_WIDTH = 0.050
RECEIVER_CHAMFER = 0.004


def polygon_area(points):
    return sum(points[i][0] * points[(i + 1) % len(points)][1] - points[(i + 1) % len(points)][0] * points[i][1]
               for i in range(len(points))) / 2.0


def inset_polygon(points, distance):
    """Counter-clockwise polygon moved inward by `distance` with mitred corners (edges stay parallel)."""
    n = len(points)
    result = []
    for i in range(n):
        p_prev, p, p_next = points[i - 1], points[i], points[(i + 1) % n]
        normals = []
        for a, b in ((p_prev, p), (p, p_next)):
            dx, dz = b[0] - a[0], b[1] - a[1]
            length = math.hypot(dx, dz)
            normals.append((-dz / length, dx / length))  # left of the edge = inside for CCW
        n1, n2 = normals
        scale = distance / (1.0 + n1[0] * n2[0] + n1[1] * n2[1])
        result.append((p[0] + scale * (n1[0] + n2[0]), p[1] + scale * (n1[1] + n2[1])))
    return result


def ear_clip(points):
    """Triangulates a simple counter-clockwise polygon; returns index triples, counter-clockwise."""
    def cross2(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    remaining = list(range(len(points)))
    triangles = []
    while len(remaining) > 3:
        for k in range(len(remaining)):
            i, j, l = remaining[k - 1], remaining[k], remaining[(k + 1) % len(remaining)]
            a, b, c = points[i], points[j], points[l]
            if cross2(a, b, c) <= 0:
                continue  # reflex corner: not an ear
            inside = any(cross2(a, b, points[m]) >= 0 and cross2(b, c, points[m]) >= 0 and cross2(c, a, points[m]) >= 0
                         for m in remaining if m not in (i, j, l))
            if not inside:
                triangles.append((i, j, l))
                remaining.pop(k)
                break
        else:
            sys.exit("receiver: profile is not a simple polygon")
    triangles.append(tuple(remaining))
    return triangles


def receiver():
    outer = RECEIVER_PROFILE
    assert polygon_area(outer) > 0, "profile must be counter-clockwise"
    inner = inset_polygon(outer, RECEIVER_CHAMFER)
    n = len(outer)
    half = RECEIVER_WIDTH / 2.0
    # Four layers along y: the inset cap, the full profile twice, the inset cap.
    layers = [(inner, -half), (outer, -half + RECEIVER_CHAMFER), (outer, half - RECEIVER_CHAMFER), (inner, half)]
    vertices = [(p[0], y, p[1]) for profile, y in layers for p in profile]
    index = lambda layer, i: layer * n + i % n

    triangles = []

    def add_oriented(tri, outward):
        a, b, c = (vertices[k] for k in tri)
        if dot(cross(sub(b, a), sub(c, a)), outward) < 0:
            tri = (tri[0], tri[2], tri[1])
        triangles.append(tri)

    for a, b, c in ear_clip(inner):
        add_oriented((index(0, a), index(0, b), index(0, c)), (0.0, -1.0, 0.0))
        add_oriented((index(3, a), index(3, b), index(3, c)), (0.0, 1.0, 0.0))
    for i in range(n):
        dx, dz = outer[(i + 1) % n][0] - outer[i][0], outer[(i + 1) % n][1] - outer[i][1]
        edge_out = (dz, 0.0, -dx)  # right of a counter-clockwise edge = outside
        for layer, y_side in ((0, -1.0), (1, 0.0), (2, 1.0)):
            outward = (edge_out[0], y_side * math.hypot(dx, dz), edge_out[2])
            quad = (index(layer, i), index(layer, i + 1), index(layer + 1, i + 1), index(layer + 1, i))
            add_oriented((quad[0], quad[1], quad[2]), outward)
            add_oriented((quad[0], quad[2], quad[3]), outward)
    return vertices, triangles


# --- Stanford bunny -----------------------------------------------------------------

def read_off(text):
    words = text.split()
    if words[0] != "OFF":
        sys.exit("bunny: not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    at = 4
    vertices = []
    for _ in range(nv):
        vertices.append(tuple(float(w) for w in words[at:at + 3]))
        at += 3
    triangles = []
    for _ in range(nf):
        count = int(words[at])
        if count != 3:
            sys.exit("bunny: non-triangular face")
        triangles.append(tuple(int(w) for w in words[at + 1:at + 4]))
        at += 4
    return vertices, triangles


def bunny(longest_extent):
    with tarfile.open(CGAL_DATA) as archive:
        text = archive.extractfile(BUNNY_MEMBER).read().decode("ascii")
    vertices, triangles = read_off(text)
    # bunny00.off is y-up like the Stanford original; +90 degrees about x makes it z-up
    # (a proper rotation: the orientation of the triangles is kept).
    vertices = [(x, -z, y) for x, y, z in vertices]
    scale = longest_extent / max(extent(vertices))
    return centred([tuple(scale * c for c in v) for v in vertices]), triangles


# --- main ---------------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--output", default=os.path.join(os.path.dirname(__file__), "..", "data", "objects"),
                        help="folder to write into (default: data/objects of this tree)")
    parser.add_argument("--simplify-mesh", help="the simplify-mesh tool, to make bunny_sim.ply")
    parser.add_argument("--bunny-sim-triangles", type=int, default=6000,
                        help="target triangle count of bunny_sim.ply (default 6000)")
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)

    made = {
        "sphere.off": icosphere(0.04, 4),
        "box.off": box(0.05, 0.07, 0.15),
        "cylinder.off": cylinder(0.03, 0.12, 64),
        "receiver.off": receiver(),
    }
    for name, (vertices, triangles) in made.items():
        vertices = centred(vertices)
        volume = check_solid(name, vertices, triangles)
        write_off(os.path.join(args.output, name), vertices, triangles)
        size = " x ".join(f"{e * 100:.2f}" for e in extent(vertices))
        print(f"{name}: {len(vertices)} vertices, {len(triangles)} triangles, {size} cm, volume {volume * 1e6:.2f} cm^3")

    vertices, triangles = bunny(0.12)
    stored = float32(vertices)
    volume = check_solid("bunny.ply", stored, triangles)
    bunny_path = os.path.join(args.output, "bunny.ply")
    write_binary_ply(bunny_path, vertices, triangles,
                     "Stanford bunny (bunny00.off of CGAL's data, Debian libcgal-demo), z-up, scaled, centred")
    size = " x ".join(f"{e * 100:.2f}" for e in extent(stored))
    print(f"bunny.ply: {len(vertices)} vertices, {len(triangles)} triangles, {size} cm, volume {volume * 1e6:.2f} cm^3")

    if args.simplify_mesh:
        # Run inside the output folder with relative names, so the report holds no machine's paths.
        subprocess.run([os.path.abspath(args.simplify_mesh), "bunny.ply", "-o", "bunny_sim.ply",
                        "--report", "bunny_sim.deviation.json",
                        "--target-triangles", str(args.bunny_sim_triangles), "--seed", "1"],
                       check=True, cwd=args.output)
        print("bunny_sim.ply: see bunny_sim.deviation.json")
    else:
        print("bunny_sim.ply: not made (give --simplify-mesh BUILD/bin/simplify-mesh)")


if __name__ == "__main__":
    main()
