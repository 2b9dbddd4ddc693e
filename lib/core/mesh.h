#pragma once
// An indexed triangle mesh: object models, triangulated surfaces, robot
// snapshots.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace tg {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside

  std::size_t vertex_count() const { return vertices.size(); }
  std::size_t triangle_count() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }
};

// Appends the polygon `corners` (vertex indices, at least 3) fanned into
// triangles (c0, c1, c2), (c0, c2, c3), ..., which keeps its winding.
void append_triangle_fan(TriangleMesh& mesh, const std::vector<int>& corners);

// Area of triangle t.
double triangle_area(const TriangleMesh& mesh, std::size_t t);
// Unit normal of triangle t (right-hand rule); zero for a degenerate triangle.
Eigen::Vector3d triangle_normal(const TriangleMesh& mesh, std::size_t t);
// Sum of all triangle areas.
double surface_area(const TriangleMesh& mesh);
// Axis-aligned bounds; both zero for an empty mesh.
void bounding_box(const TriangleMesh& mesh, Eigen::Vector3d& min_corner, Eigen::Vector3d& max_corner);

}  // namespace tg
