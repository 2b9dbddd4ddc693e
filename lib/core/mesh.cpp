#include "core/mesh.h"

#include <Eigen/Geometry>

#include "core/error.h"

namespace tg {

namespace {
Eigen::Vector3d triangle_cross(const TriangleMesh& mesh, std::size_t t) {
  TG_DEMAND(t < mesh.triangles.size());
  const auto& tri = mesh.triangles[t];
  const Eigen::Vector3d& a = mesh.vertices.at(tri[0]);
  const Eigen::Vector3d& b = mesh.vertices.at(tri[1]);
  const Eigen::Vector3d& c = mesh.vertices.at(tri[2]);
  return (b - a).cross(c - a);
}
}  // namespace

double triangle_area(const TriangleMesh& mesh, std::size_t t) { return 0.5 * triangle_cross(mesh, t).norm(); }

Eigen::Vector3d triangle_normal(const TriangleMesh& mesh, std::size_t t) {
  const Eigen::Vector3d n = triangle_cross(mesh, t);
  const double length = n.norm();
  // A zero-area triangle has no direction; callers test for the zero vector.
  if (!(length > 0.0)) return Eigen::Vector3d::Zero();
  return n / length;
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) area += triangle_area(mesh, t);
  return area;
}

void bounding_box(const TriangleMesh& mesh, Eigen::Vector3d& min_corner, Eigen::Vector3d& max_corner) {
  if (mesh.vertices.empty()) {
    min_corner.setZero();
    max_corner.setZero();
    return;
  }
  min_corner = max_corner = mesh.vertices.front();
  for (const Eigen::Vector3d& v : mesh.vertices) {
    min_corner = min_corner.cwiseMin(v);
    max_corner = max_corner.cwiseMax(v);
  }
}

void append_triangle_fan(TriangleMesh& mesh, const std::vector<int>& corners) {
  for (std::size_t k = 1; k + 1 < corners.size(); ++k) mesh.triangles.push_back({corners[0], corners[k], corners[k + 1]});
}

}  // namespace tg
