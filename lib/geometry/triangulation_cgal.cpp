// The CGAL part of the triangulation (one translation unit: CGAL headers are
// expensive). See geometry/triangulation.h for the choice of algorithm.
#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <sstream>
#include <unordered_map>

#include "geometry/pca.h"
#include "geometry/polygon.h"
#include "geometry/triangulation.h"

namespace tg {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Point2 = Kernel::Point_2;
using VertexBase2 = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using Tds2 = CGAL::Triangulation_data_structure_2<VertexBase2>;
using Delaunay2 = CGAL::Delaunay_triangulation_2<Kernel, Tds2>;

struct DistinctPoints {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;  // summed normals of the merged points, or empty
};

// Merges points that fall into one grid cell of edge merge_distance (exact
// duplicates when it is 0), keeping the first point's position, in input
// order. Non-finite points are dropped.
DistinctPoints distinct_points(const OrientedCloud& cloud, double merge_distance) {
  struct CellHash {
    std::size_t operator()(const std::array<double, 3>& k) const {
      std::size_t h = 0;
      for (double x : k) h = h * 1000003u ^ std::hash<double>()(x);
      return h;
    }
  };
  const bool with_normals = cloud.has_normals() && cloud.normals.size() == cloud.size();
  std::unordered_map<std::array<double, 3>, std::size_t, CellHash> cells;
  cells.reserve(cloud.size());
  DistinctPoints out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d& p = cloud.positions[i];
    if (!p.allFinite()) continue;
    std::array<double, 3> key{p.x(), p.y(), p.z()};
    if (merge_distance > 0.0) {
      for (int c = 0; c < 3; ++c) key[static_cast<std::size_t>(c)] = std::floor(p[c] / merge_distance);
    }
    const auto [it, inserted] = cells.emplace(key, out.positions.size());
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    if (with_normals && cloud.normals[i].allFinite()) n = cloud.normals[i];
    if (inserted) {
      out.positions.push_back(p);
      if (with_normals) out.normals.push_back(n);
    } else if (with_normals) {
      out.normals[it->second] += n;
    }
  }
  return out;
}

std::vector<std::array<int, 3>> advancing_front(const std::vector<Eigen::Vector3d>& points,
                                                const TriangulationOptions& options) {
  std::vector<Point3> cgal_points;
  cgal_points.reserve(points.size());
  for (const Eigen::Vector3d& p : points) cgal_points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::array<std::size_t, 3>> facets;
  CGAL::advancing_front_surface_reconstruction(cgal_points.begin(), cgal_points.end(),
                                               std::back_inserter(facets), options.radius_ratio_bound,
                                               options.beta);
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(facets.size());
  for (const auto& f : facets) {
    if (f[0] >= points.size() || f[1] >= points.size() || f[2] >= points.size()) continue;
    triangles.push_back({static_cast<int>(f[0]), static_cast<int>(f[1]), static_cast<int>(f[2])});
  }
  return triangles;
}

std::vector<std::array<int, 3>> delaunay_in_plane(const std::vector<Eigen::Vector3d>& points,
                                                  const PlaneFrame& frame) {
  std::vector<std::pair<Point2, int>> projected;
  projected.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d q = frame.to_plane(points[i]);
    projected.emplace_back(Point2(q.x(), q.y()), static_cast<int>(i));
  }
  Delaunay2 delaunay(projected.begin(), projected.end());
  std::vector<std::array<int, 3>> triangles;
  for (auto face = delaunay.finite_faces_begin(); face != delaunay.finite_faces_end(); ++face) {
    // CGAL's faces are counter-clockwise in (u, v): their normal is frame.normal.
    triangles.push_back({face->vertex(0)->info(), face->vertex(1)->info(), face->vertex(2)->info()});
  }
  return triangles;
}

// Orients every triangle by the mean normal of its corners (or away from the
// centroid) and drops triangles of zero or non-finite area.
void orient_and_clean(TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& corner_normals,
                      const Eigen::Vector3d& centroid) {
  std::vector<std::array<int, 3>> kept;
  kept.reserve(mesh.triangles.size());
  for (std::array<int, 3> t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(n.norm() > 0.0) || !n.allFinite()) continue;
    Eigen::Vector3d reference = (a + b + c) / 3.0 - centroid;
    if (!corner_normals.empty()) {
      const Eigen::Vector3d sum = corner_normals[static_cast<std::size_t>(t[0])] +
                                  corner_normals[static_cast<std::size_t>(t[1])] +
                                  corner_normals[static_cast<std::size_t>(t[2])];
      if (sum.squaredNorm() > 0.0) reference = sum;
    }
    if (n.dot(reference) < 0.0) std::swap(t[1], t[2]);
    kept.push_back(t);
  }
  mesh.triangles = std::move(kept);
}

}  // namespace

TriangleMesh triangulate_cloud(const OrientedCloud& cloud, const TriangulationOptions& options,
                               TriangulationInfo* info) {
  TriangulationInfo local;
  TriangulationInfo& out = info ? *info : local;
  out = TriangulationInfo{};
  out.method = "none";
  out.input_points = cloud.size();

  DistinctPoints distinct = distinct_points(cloud, options.merge_distance);
  out.distinct_points = distinct.positions.size();
  TriangleMesh mesh;
  mesh.vertices = distinct.positions;
  if (distinct.positions.size() < 4) {
    out.reason = "only " + std::to_string(distinct.positions.size()) +
                 " distinct finite points (at least 4 are needed)";
    return mesh;
  }
  const PrincipalAxes axes = principal_axes(distinct.positions);
  const double tolerance_squared = options.planar_tolerance * options.planar_tolerance;
  if (axes.variances[1] <= tolerance_squared) {
    std::ostringstream reason;
    reason << "all points lie on one line (spread across it " << std::sqrt(axes.variances[1])
           << " m, planar tolerance " << options.planar_tolerance << " m)";
    out.reason = reason.str();
    return mesh;
  }
  try {
    if (axes.variances[2] <= tolerance_squared) {
      out.method = "delaunay_2d";
      mesh.triangles = delaunay_in_plane(distinct.positions, make_plane_frame(axes.centroid, axes.smallest()));
    } else {
      out.method = "advancing_front";
      mesh.triangles = advancing_front(distinct.positions, options);
    }
  } catch (const std::exception& e) {
    // CGAL reports violated preconditions as exceptions (CGAL::Failure_exception).
    mesh.triangles.clear();
    out.reason = std::string("CGAL failed: ") + e.what();
    return mesh;
  }
  orient_and_clean(mesh, distinct.normals, axes.centroid);
  // CGAL's output order follows memory addresses; a canonical order (each
  // triangle starting at its smallest corner, orientation kept, then sorted)
  // makes the output depend on the input only.
  for (auto& t : mesh.triangles) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(mesh.triangles.begin(), mesh.triangles.end());
  if (mesh.triangles.empty()) out.reason = "the reconstruction produced no triangle";
  return mesh;
}

}  // namespace tg
