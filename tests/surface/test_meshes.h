#pragma once
// Small meshes built in code, so the tests of lib/surface do not depend on files.

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "core/mesh.h"

namespace tg::test {

// Axis-aligned box centred at the origin, outward, 12 triangles; the two
// triangles of face f are 2f and 2f + 1, faces in the order -z, +z, -y, +y, -x, +x.
inline TriangleMesh box_mesh(double sx, double sy, double sz) {
  TriangleMesh mesh;
  for (int k = 0; k < 8; ++k)
    mesh.vertices.emplace_back((k & 1 ? 0.5 : -0.5) * sx, (k & 2 ? 0.5 : -0.5) * sy, (k & 4 ? 0.5 : -0.5) * sz);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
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

}  // namespace tg::test
