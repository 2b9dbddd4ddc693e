#include "object_mesh/shapes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "core/constants.h"
#include "core/error.h"
#include "core/random.h"
#include "core/text.h"

namespace tg {

namespace {

// ---------------------------------------------------------------- topologies

// A sphere's topology: a bottom pole, `rings` rings of `segments` vertices
// from bottom to top, a top pole. point(ring, segment) gives the ring
// vertices; rings run upward and segments counter-clockwise seen from
// above, so (east x north) is the outward normal and every triangle is
// wound counter-clockwise seen from outside.
TriangleMesh sphere_topology(int rings, int segments, const Eigen::Vector3d& bottom, const Eigen::Vector3d& top,
                             const std::function<Eigen::Vector3d(int, int)>& point) {
  TriangleMesh mesh;
  mesh.vertices.push_back(bottom);
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) mesh.vertices.push_back(point(i, j));
  }
  mesh.vertices.push_back(top);
  const auto ring_vertex = [&](int i, int j) { return 1 + i * segments + (j % segments); };
  const int top_index = 1 + rings * segments;
  for (int j = 0; j < segments; ++j) {
    mesh.triangles.push_back({0, ring_vertex(0, j + 1), ring_vertex(0, j)});
    for (int i = 0; i + 1 < rings; ++i) {
      mesh.triangles.push_back({ring_vertex(i, j), ring_vertex(i, j + 1), ring_vertex(i + 1, j + 1)});
      mesh.triangles.push_back({ring_vertex(i, j), ring_vertex(i + 1, j + 1), ring_vertex(i + 1, j)});
    }
    mesh.triangles.push_back({top_index, ring_vertex(rings - 1, j), ring_vertex(rings - 1, j + 1)});
  }
  return mesh;
}

// A surface of revolution about Z: the profile runs from a point on the axis
// (radius 0) at the bottom to one at the top, radii > 0 in between.
TriangleMesh revolve(const std::vector<Eigen::Vector2d>& profile_rz, int segments, double angle_offset = 0.0) {
  const int rings = static_cast<int>(profile_rz.size()) - 2;
  return sphere_topology(rings, segments, Eigen::Vector3d(0, 0, profile_rz.front().y()),
                         Eigen::Vector3d(0, 0, profile_rz.back().y()), [&](int i, int j) {
                           const Eigen::Vector2d& rz = profile_rz[i + 1];
                           const double phi = angle_offset + 2.0 * kPi * j / segments;
                           return Eigen::Vector3d(rz.x() * std::cos(phi), rz.x() * std::sin(phi), rz.y());
                         });
}

// Latitude of ring i of `rings` (poles excluded), from -pi/2 to pi/2.
double latitude(int i, int rings) { return -kPi / 2 + kPi * (i + 1) / (rings + 1); }

// sign(w) |w|^e: the superquadric's signed power.
double signed_power(double w, double e) { return std::copysign(std::pow(std::abs(w), e), w); }

// The boundary of a solid of voxels: a 2D mask (x by y cells) extruded by
// `layers` cells, each cell `cell` metres. Quads on shared grid vertices,
// wound outward; closed and manifold when no two cells touch along an edge
// only (the L, T and U masks below).
TriangleMesh extruded_voxels(const std::vector<std::string>& mask_rows, int layers, double cell) {
  const int ny = static_cast<int>(mask_rows.size());
  const int nx = static_cast<int>(mask_rows.front().size());
  const auto filled = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= layers) return false;
    return mask_rows[ny - 1 - y][x] == '#';  // the first row is the top (largest y), as drawn
  };
  TriangleMesh mesh;
  std::map<std::array<int, 3>, int> indices;
  const auto vertex = [&](const std::array<int, 3>& g) {
    const auto [it, inserted] = indices.emplace(g, static_cast<int>(mesh.vertices.size()));
    if (inserted) mesh.vertices.emplace_back(g[0] * cell, g[1] * cell, g[2] * cell);
    return it->second;
  };
  for (int z = 0; z < layers; ++z) {
    for (int y = 0; y < ny; ++y) {
      for (int x = 0; x < nx; ++x) {
        if (!filled(x, y, z)) continue;
        const std::array<int, 3> cell_index{x, y, z};
        for (int axis = 0; axis < 3; ++axis) {
          for (int side : {-1, 1}) {
            std::array<int, 3> neighbour = cell_index;
            neighbour[axis] += side;
            if (filled(neighbour[0], neighbour[1], neighbour[2])) continue;
            // Corners in the face plane, counter-clockwise about the outward
            // normal: e_b x e_c = e_a for (b, c) = (a+1, a+2).
            const int b = (axis + 1) % 3, c = (axis + 2) % 3;
            std::array<std::array<int, 2>, 4> square{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
            if (side < 0) std::reverse(square.begin(), square.end());
            std::array<int, 4> corner{};
            for (int k = 0; k < 4; ++k) {
              std::array<int, 3> g = cell_index;
              if (side > 0) g[axis] += 1;
              g[b] += square[k][0];
              g[c] += square[k][1];
              corner[k] = vertex(g);
            }
            mesh.triangles.push_back({corner[0], corner[1], corner[2]});
            mesh.triangles.push_back({corner[0], corner[2], corner[3]});
          }
        }
      }
    }
  }
  return mesh;
}

void centre_on_bounding_box(TriangleMesh& mesh) {
  Eigen::Vector3d low, high;
  bounding_box(mesh, low, high);
  const Eigen::Vector3d centre = 0.5 * (low + high);
  for (Eigen::Vector3d& v : mesh.vertices) v -= centre;
}

std::string metres(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", value);
  return buffer;
}

// ---------------------------------------------------------------- kinds

constexpr int kRings = 24;     // latitude rings of the sphere-like kinds
constexpr int kSegments = 48;  // longitude segments

// The half extents, one draw a statement: the order in which a call's
// arguments are evaluated is unspecified (GCC goes right to left, clang left
// to right), so three draws as one constructor's arguments gave a seed other
// shapes under clang. z, y, x is the order GCC drew them in, which made the
// shapes of data/objects/dev.
Eigen::Vector3d random_half_extents(Random& random, double low, double high, double low_z) {
  const double z = random.uniform(low_z, high);
  const double y = random.uniform(low, high);
  const double x = random.uniform(low, high);
  return Eigen::Vector3d(x, y, z);
}

Shape superquadric(Random& random, double e1, double e2, const std::string& kind) {
  const Eigen::Vector3d half = random_half_extents(random, 0.025, 0.045, 0.022);
  Shape shape;
  shape.mesh = sphere_topology(kRings, kSegments, Eigen::Vector3d(0, 0, -half.z()), Eigen::Vector3d(0, 0, half.z()),
                               [&](int i, int j) {
                                 const double v = latitude(i, kRings);
                                 const double u = 2.0 * kPi * (j + 0.5) / kSegments;
                                 const double cv = signed_power(std::cos(v), e1);
                                 return Eigen::Vector3d(half.x() * cv * signed_power(std::cos(u), e2),
                                                        half.y() * cv * signed_power(std::sin(u), e2),
                                                        half.z() * signed_power(std::sin(v), e1));
                               });
  shape.description = kind + " " + metres(2 * half.x()) + " x " + metres(2 * half.y()) + " x " + metres(2 * half.z()) +
                      " m, exponents " + metres(e1) + " " + metres(e2);
  return shape;
}

Shape rounded_box(Random& random) {
  const Eigen::Vector3d half = random_half_extents(random, 0.02, 0.045, 0.02);
  const double radius = random.uniform(0.003, 0.012);
  const Eigen::Vector3d inner = half.array() - radius;
  // A sphere of the corner radius split along the three mid-planes and
  // pulled apart to the box: an even ring count and segments offset by half
  // a step keep every vertex off the mid-planes, so the flat sides are the
  // bands that straddle them.
  const auto split = [&](const Eigen::Vector3d& n) {
    Eigen::Vector3d offset;
    for (int k = 0; k < 3; ++k) offset[k] = n[k] > 0 ? inner[k] : (n[k] < 0 ? -inner[k] : 0.0);
    return Eigen::Vector3d(radius * n + offset);
  };
  constexpr int rings = 16, segments = 32;
  Shape shape;
  shape.mesh = sphere_topology(rings, segments, split(Eigen::Vector3d(0, 0, -1)), split(Eigen::Vector3d(0, 0, 1)),
                               [&](int i, int j) {
                                 const double v = latitude(i, rings);
                                 const double u = 2.0 * kPi * (j + 0.5) / segments;
                                 return split(Eigen::Vector3d(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u),
                                                              std::sin(v)));
                               });
  shape.description = "rounded box " + metres(2 * half.x()) + " x " + metres(2 * half.y()) + " x " +
                      metres(2 * half.z()) + " m, corner radius " + metres(radius) + " m";
  return shape;
}

Shape revolved(const std::vector<Eigen::Vector2d>& profile, const std::string& description, int segments = kSegments) {
  Shape shape;
  shape.mesh = revolve(profile, segments, kPi / segments);
  shape.description = description;
  return shape;
}

Shape cylinder(Random& random) {
  const double r = random.uniform(0.02, 0.04), h = random.uniform(0.025, 0.05);
  return revolved({{0, -h}, {r, -h}, {r, h}, {0, h}},
                  "cylinder radius " + metres(r) + " m, height " + metres(2 * h) + " m");
}

Shape prism(Random& random) {
  const int sides = 3 + static_cast<int>(random.index(6));  // 3 to 8
  const double r = random.uniform(0.025, 0.04), h = random.uniform(0.025, 0.05);
  return revolved({{0, -h}, {r, -h}, {r, h}, {0, h}},
                  std::to_string(sides) + "-sided prism circumradius " + metres(r) + " m, height " + metres(2 * h) + " m",
                  sides);
}

Shape cone(Random& random, bool truncated) {
  const double r = random.uniform(0.025, 0.04), h = random.uniform(0.03, 0.05);
  if (!truncated) return revolved({{0, -h}, {r, -h}, {0, h}}, "cone radius " + metres(r) + " m, height " + metres(2 * h) + " m");
  const double top = random.uniform(0.3, 0.7) * r;
  return revolved({{0, -h}, {r, -h}, {top, h}, {0, h}}, "truncated cone radii " + metres(r) + " and " + metres(top) +
                                                             " m, height " + metres(2 * h) + " m");
}

Shape capsule(Random& random) {
  const double r = random.uniform(0.015, 0.03), half_length = random.uniform(0.01, 0.035);
  std::vector<Eigen::Vector2d> profile;
  constexpr int cap_rings = 8;
  for (int k = 0; k <= cap_rings; ++k) {  // bottom hemisphere, from the pole to the equator
    const double a = -kPi / 2 + (kPi / 2) * k / cap_rings;
    profile.emplace_back(r * std::cos(a), -half_length + r * std::sin(a));
  }
  for (int k = 0; k <= cap_rings; ++k) {  // top hemisphere, from the equator to the pole
    const double a = (kPi / 2) * k / cap_rings;
    profile.emplace_back(r * std::cos(a), half_length + r * std::sin(a));
  }
  profile.front().x() = profile.back().x() = 0.0;
  return revolved(profile, "capsule radius " + metres(r) + " m, length " + metres(2 * (half_length + r)) + " m");
}

Shape bottle(Random& random) {
  const double body = random.uniform(0.025, 0.037), neck = random.uniform(0.009, 0.015);
  const double height = random.uniform(0.12, 0.18);
  const double shoulder_start = random.uniform(0.5, 0.65) * height, shoulder_end = shoulder_start + 0.15 * height;
  std::vector<Eigen::Vector2d> profile{{0, 0}, {body, 0}};
  constexpr int shoulder_rings = 8;
  for (int k = 0; k <= shoulder_rings; ++k) {  // a cosine shoulder from the body to the neck
    const double t = double(k) / shoulder_rings;
    profile.emplace_back(neck + (body - neck) * 0.5 * (1 + std::cos(kPi * t)),
                         shoulder_start + t * (shoulder_end - shoulder_start));
  }
  profile.emplace_back(neck, height);
  profile.emplace_back(0, height);
  return revolved(profile, "bottle body radius " + metres(body) + " m, neck radius " + metres(neck) + " m, height " +
                               metres(height) + " m");
}

Shape torus(Random& random) {
  const double major = random.uniform(0.025, 0.035), minor = random.uniform(0.008, 0.015);
  constexpr int around = 48, tube = 16;
  Shape shape;
  for (int i = 0; i < around; ++i) {
    const double u = 2.0 * kPi * i / around;
    for (int j = 0; j < tube; ++j) {
      const double v = 2.0 * kPi * j / tube;
      shape.mesh.vertices.emplace_back((major + minor * std::cos(v)) * std::cos(u),
                                       (major + minor * std::cos(v)) * std::sin(u), minor * std::sin(v));
    }
  }
  const auto index = [&](int i, int j) { return (i % around) * tube + (j % tube); };
  for (int i = 0; i < around; ++i) {
    for (int j = 0; j < tube; ++j) {  // d/du x d/dv points out of the tube
      shape.mesh.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      shape.mesh.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  }
  shape.description = "torus radius " + metres(major) + " m, tube radius " + metres(minor) + " m";
  return shape;
}

// L, T and U outlines on a 1 cm grid, extruded 2 to 4 cm.
Shape letter(Random& random, char letter) {
  const int length = 6 + static_cast<int>(random.index(4));  // 6 to 9 cells
  const int height = 5 + static_cast<int>(random.index(4));
  const int width = 2 + static_cast<int>(random.index(2));   // arm width 2 or 3
  const int layers = 2 + static_cast<int>(random.index(3));
  std::vector<std::string> rows(height, std::string(length, '.'));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < length; ++x) {
      const bool bottom_bar = y >= height - width;
      const bool top_bar = y < width;
      const bool left_bar = x < width;
      const bool right_bar = x >= length - width;
      const int middle_start = (length - width) / 2;
      const bool middle_bar = x >= middle_start && x < middle_start + width;
      bool on = false;
      if (letter == 'L') on = left_bar || bottom_bar;
      if (letter == 'T') on = top_bar || middle_bar;
      if (letter == 'U') on = left_bar || right_bar || bottom_bar;
      if (on) rows[y][x] = '#';
    }
  }
  Shape shape;
  shape.mesh = extruded_voxels(rows, layers, 0.01);
  shape.description = std::string(1, letter) + "-shape " + metres(0.01 * length) + " x " + metres(0.01 * height) +
                      " x " + metres(0.01 * layers) + " m, arms " + metres(0.01 * width) + " m wide";
  return shape;
}

// One builder per kind, in the order of shape_kinds(); each draws the kind's
// dimensions from `random`.
struct ShapeBuilder {
  const char* kind;
  Shape (*build)(Random& random);
};

const std::vector<ShapeBuilder>& shape_builders() {
  static const std::vector<ShapeBuilder> builders{
      {"superquadric",
       [](Random& random) {
         // From box-like (exponent 0.2) to rounder than an ellipsoid (1.0), each
         // exponent on its own: cylinder- and pillow-like shapes in between.
         const double e1 = random.uniform(0.2, 1.0), e2 = random.uniform(0.2, 1.0);
         return superquadric(random, e1, e2, "superquadric");
       }},
      {"ellipsoid", [](Random& random) { return superquadric(random, 1.0, 1.0, "ellipsoid"); }},
      {"rounded-box", rounded_box},
      {"cylinder", cylinder},
      {"prism", prism},
      {"cone", [](Random& random) { return cone(random, false); }},
      {"truncated-cone", [](Random& random) { return cone(random, true); }},
      {"capsule", capsule},
      {"bottle", bottle},
      {"torus", torus},
      {"l-shape", [](Random& random) { return letter(random, 'L'); }},
      {"t-shape", [](Random& random) { return letter(random, 'T'); }},
      {"u-shape", [](Random& random) { return letter(random, 'U'); }},
  };
  return builders;
}

}  // namespace

const std::vector<std::string>& shape_kinds() {
  static const std::vector<std::string> kinds = [] {
    std::vector<std::string> names;
    for (const ShapeBuilder& builder : shape_builders()) names.push_back(builder.kind);
    return names;
  }();
  return kinds;
}

Shape make_shape(const std::string& kind, std::uint64_t seed) {
  const std::vector<ShapeBuilder>& builders = shape_builders();
  const auto builder = std::find_if(builders.begin(), builders.end(),
                                    [&](const ShapeBuilder& b) { return kind == b.kind; });
  if (builder == builders.end()) {
    throw InputError("unknown shape kind \"" + kind + "\" (known: " + join(shape_kinds()) + ")");
  }
  // The kind's name is mixed into the stream (FNV-1a), so kinds that draw
  // alike (the L, T and U outlines) do not get the same dimensions.
  std::uint64_t stream = 0xcbf29ce484222325ULL;
  for (const char c : kind) stream = (stream ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  Random random(seed ^ stream);
  Shape shape = builder->build(random);
  centre_on_bounding_box(shape.mesh);
  return shape;
}

}  // namespace tg
