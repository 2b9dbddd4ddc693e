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

// Area of triangle t.
double triangle_area(const TriangleMesh& mesh, std::size_t t);
// Unit normal of triangle t (right-hand rule); zero for a degenerate triangle.
Eigen::Vector3d triangle_normal(const TriangleMesh& mesh, std::size_t t);
// Sum of all triangle areas.
double surface_area(const TriangleMesh& mesh);
// Axis-aligned bounds; both zero for an empty mesh.
void bounding_box(const TriangleMesh& mesh, Eigen::Vector3d& min_corner, Eigen::Vector3d& max_corner);

}  // namespace tg
