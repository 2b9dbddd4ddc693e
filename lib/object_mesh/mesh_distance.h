#pragma once
// Closest-point and distance queries against a fixed triangle mesh, through a
// bounding-volume hierarchy (axis-aligned boxes, built once, O(log n) per
// query on well-shaped meshes). The mesh is copied, so the object stays valid
// on its own; queries are const and safe from several threads.
//
//   tg::MeshDistance distance(mesh);
//   const tg::ClosestPoint c = distance.closest(p_M);   // p_M in the mesh frame
//   c.distance, c.point, c.triangle, c.normal

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace tg {

struct ClosestPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // nearest point on the mesh
  double distance = 0.0;                              // |query - point| (m), unsigned
  int triangle = -1;                                  // triangle that holds `point`
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit normal of that triangle (outward for outward meshes)
};

class MeshDistance {
 public:
  // Throws InputError when the mesh has no triangles.
  explicit MeshDistance(const TriangleMesh& mesh);

  ClosestPoint closest(const Eigen::Vector3d& query) const;
  double distance(const Eigen::Vector3d& query) const { return closest(query).distance; }

  const TriangleMesh& mesh() const { return mesh_; }

 private:
  struct Node {
    Eigen::Vector3d min_corner;
    Eigen::Vector3d max_corner;
    // Inner node: child node indices left and right; leaf (left < 0):
    // triangles order_[first, first + count).
    std::int32_t left = -1;
    std::int32_t right = -1;
    std::int32_t first = 0;
    std::int32_t count = 0;
  };

  std::int32_t build(std::int32_t first, std::int32_t count, std::vector<Eigen::Vector3d>& centroids);

  TriangleMesh mesh_;
  std::vector<Eigen::Vector3d> normals_;  // one per triangle
  std::vector<std::int32_t> order_;       // triangle indices, grouped by leaf
  std::vector<Node> nodes_;               // nodes_[0] is the root
};

// Closest point to p on triangle (a, b, c), exact for degenerate triangles too
// (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c);

}  // namespace tg
