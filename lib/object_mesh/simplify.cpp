// The only CGAL translation unit of lib/object_mesh (a CGAL TU costs ~19 s and
// 1 GB to compile; keep it out of headers): simplification and the convex hull.
#include "object_mesh/simplify.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <array>
#include <vector>

#include "core/error.h"
#include "core/option_list.h"
#include "object_mesh/mesh_topology.h"

namespace tg {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
namespace SMS = CGAL::Surface_mesh_simplification;
namespace PMP = CGAL::Polygon_mesh_processing;

// Stops once the mesh has at most `target` triangles, counted as 2/3 of the
// edges (exact for closed meshes, which are what we simplify).
class TriangleCountStop {
 public:
  explicit TriangleCountStop(std::size_t target) : target_(target) {}
  template <typename Cost, typename Profile>
  bool operator()(const Cost&, const Profile&, std::size_t, std::size_t current_edge_count) const {
    return 2 * current_edge_count <= 3 * target_;
  }

 private:
  std::size_t target_;
};

// CGAL's surface mesh as ours: vertices renumbered 0..n-1 in CGAL's order.
TriangleMesh to_triangle_mesh(const SurfaceMesh& surface) {
  TriangleMesh result;
  result.vertices.reserve(surface.number_of_vertices());
  for (SurfaceMesh::Vertex_index v : surface.vertices()) {
    const Point& p = surface.point(v);
    result.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  result.triangles.reserve(surface.number_of_faces());
  for (SurfaceMesh::Face_index f : surface.faces()) {
    std::array<int, 3> tri{};
    int corner = 0;
    for (SurfaceMesh::Vertex_index v : CGAL::vertices_around_face(surface.halfedge(f), surface)) {
      TG_DEMAND(corner < 3);
      tri[corner++] = static_cast<int>(v.idx());
    }
    TG_DEMAND(corner == 3);
    result.triangles.push_back(tri);
  }
  return result;
}

}  // namespace

void SimplifyOptions::check() const { check_declared(*this, "simplification options"); }

TriangleMesh simplify_mesh(const TriangleMesh& mesh, const SimplifyOptions& options, const std::string& source) {
  options.check();
  if (mesh.triangle_count() <= options.target_triangles) return mesh;

  std::vector<Point> points;
  points.reserve(mesh.vertex_count());
  for (const Eigen::Vector3d& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(mesh.triangle_count());
  for (const auto& tri : mesh.triangles)
    polygons.push_back({static_cast<std::size_t>(tri[0]), static_cast<std::size_t>(tri[1]),
                        static_cast<std::size_t>(tri[2])});
  require_input(PMP::is_polygon_soup_a_polygon_mesh(polygons), source,
                "cannot simplify: the triangles do not form an oriented 2-manifold "
                "(an edge shared by more than two triangles, or neighbours with opposite orientation)");
  SurfaceMesh surface;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, surface);

  const SMS::LindstromTurk_cost<SurfaceMesh> cost;
  const SMS::Bounded_normal_change_placement<SMS::LindstromTurk_placement<SurfaceMesh>> placement;
  SMS::edge_collapse(surface, TriangleCountStop(options.target_triangles),
                     CGAL::parameters::get_cost(cost).get_placement(placement));
  surface.collect_garbage();

  return to_triangle_mesh(surface);
}

}  // namespace tg
