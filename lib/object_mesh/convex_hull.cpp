// The convex hull of a mesh's vertices (object_mesh/simplify.h), by qhull;
// in a file of its own, away from CGAL's headers (qhull's macros).
#include <array>
#include <vector>

#include <Eigen/Geometry>

#include "core/qhull_hull.h"
#include "object_mesh/mesh_topology.h"
#include "object_mesh/simplify.h"

namespace tg {

TriangleMesh convex_hull(const TriangleMesh& mesh) {
  // qhull, not CGAL's convex_hull_3: that one lists the same hull in another
  // order from call to call and triangulates coplanar facets differently (its
  // choices follow the memory it was given), so the mass properties summed
  // over it (an open mesh's mass, the executor's preview model) differed in
  // their last bits between runs, which a simulated grasp can amplify into
  // another outcome. qhull's triangulated hull follows the input's order only.
  if (mesh.vertices.size() < 4) return TriangleMesh();
  std::vector<coordT> coordinates;
  coordinates.reserve(3 * mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices) coordinates.insert(coordinates.end(), {v.x(), v.y(), v.z()});
  // Hull vertices by input index, numbered in input order below.
  std::vector<int> hull_index(mesh.vertices.size(), -1);
  std::vector<std::array<int, 3>> corners;  // input indices, outward winding
  const bool ok = for_each_hull_facet(3, coordinates, [&](const facetT& facet) {
    std::array<int, 3> tri{};
    int count = 0;
    vertexT* vertex;
    vertexT** vertexp;
    FOREACHvertex_(facet.vertices) {
      if (count < 3) tri[count] = static_cast<int>((vertex->point - coordinates.data()) / 3);
      ++count;
    }
    if (count != 3) return;
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d normal((mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a));
    const Eigen::Vector3d outward(facet.normal[0], facet.normal[1], facet.normal[2]);
    if (normal.dot(outward) < 0.0) std::swap(tri[1], tri[2]);
    corners.push_back(tri);
  });
  if (!ok || corners.empty()) return TriangleMesh();
  TriangleMesh result;
  for (const std::array<int, 3>& t : corners)
    for (int v : t) hull_index[v] = 0;
  for (std::size_t v = 0; v < hull_index.size(); ++v) {
    if (hull_index[v] < 0) continue;
    hull_index[v] = static_cast<int>(result.vertices.size());
    result.vertices.push_back(mesh.vertices[v]);
  }
  for (const std::array<int, 3>& t : corners)
    result.triangles.push_back({hull_index[t[0]], hull_index[t[1]], hull_index[t[2]]});
  // Points on a plane make no solid.
  if (!(signed_volume(result) > 0.0)) return TriangleMesh();
  return result;
}

}  // namespace tg
