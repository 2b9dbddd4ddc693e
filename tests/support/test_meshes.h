#pragma once
// Small closed, outward-oriented meshes built in code, so that unit tests do
// not depend on files (the bundled models of data/objects serve the golden
// tests of the tools).

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "core/mesh.h"

namespace tg::testing {

// Axis-aligned box with edges (sx, sy, sz) centred at `centre`, outward, 12
// triangles; the two triangles of face f are 2f and 2f + 1, faces in the order
// -z, +z, -y, +y, -x, +x.
inline TriangleMesh box_mesh(double sx, double sy, double sz,
                             const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  TriangleMesh mesh;
  for (int k = 0; k < 8; ++k) {
    mesh.vertices.push_back(centre + Eigen::Vector3d((k & 1 ? 0.5 : -0.5) * sx, (k & 2 ? 0.5 : -0.5) * sy,
                                                     (k & 4 ? 0.5 : -0.5) * sz));
  }
  // Quads, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

// Cylinder of radius r and height h along Z, centred at `centre`, with
// `segments` side quads.
inline TriangleMesh cylinder_mesh(double r, double h, int segments, const Eigen::Vector3d& centre) {
  TriangleMesh mesh;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / segments;
    mesh.vertices.push_back(centre + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), -0.5 * h));
    mesh.vertices.push_back(centre + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.5 * h));
  }
  const int bottom = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(centre - Eigen::Vector3d(0, 0, 0.5 * h));
  const int top = bottom + 1;
  mesh.vertices.push_back(centre + Eigen::Vector3d(0, 0, 0.5 * h));
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    mesh.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
    mesh.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
    mesh.triangles.push_back({bottom, 2 * j, 2 * i});
    mesh.triangles.push_back({top, 2 * i + 1, 2 * j + 1});
  }
  return mesh;
}

// The corner tetrahedron: the origin and the points at `leg` on the three axes.
inline TriangleMesh tetrahedron_mesh(double leg) {
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {leg, 0, 0}, {0, leg, 0}, {0, 0, leg}};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return mesh;
}

// Octahedron subdivided `levels` times and projected on the sphere of `radius`.
inline TriangleMesh sphere_mesh(double radius, int levels) {
  TriangleMesh mesh;
  mesh.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  mesh.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int level = 0; level < levels; ++level) {
    std::vector<std::array<int, 3>> refined;
    std::vector<std::pair<std::pair<int, int>, int>> cache;
    const auto middle = [&](int a, int b) {
      const std::pair<int, int> key(std::min(a, b), std::max(a, b));
      for (const auto& entry : cache)
        if (entry.first == key) return entry.second;
      mesh.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]).normalized());
      cache.push_back({key, static_cast<int>(mesh.vertices.size()) - 1});
      return static_cast<int>(mesh.vertices.size()) - 1;
    };
    for (const auto& t : mesh.triangles) {
      const int ab = middle(t[0], t[1]);
      const int bc = middle(t[1], t[2]);
      const int ca = middle(t[2], t[0]);
      refined.push_back({t[0], ab, ca});
      refined.push_back({t[1], bc, ab});
      refined.push_back({t[2], ca, bc});
      refined.push_back({ab, bc, ca});
    }
    mesh.triangles = refined;
  }
  for (Eigen::Vector3d& v : mesh.vertices) v *= radius;
  return mesh;
}

}  // namespace tg::testing
