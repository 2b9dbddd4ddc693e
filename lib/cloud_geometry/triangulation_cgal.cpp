// The CGAL part of the triangulation (one translation unit: CGAL headers are
// expensive). See cloud_geometry/triangulation.h for the choice of algorithm.
#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <sstream>
#include <type_traits>
#include <unordered_map>
#include <utility>

#include "cloud_geometry/pca.h"
#include "cloud_geometry/polygon.h"
#include "cloud_geometry/triangulation.h"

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

// --- Advancing front without dependence on memory addresses ---------------
//
// CGAL's advancing front (5.5) gives different surfaces for the same points
// depending on where the heap puts its objects (seen on the flat faces of the
// box: the same 94 contacts gave 168 or 166 triangles depending on the tool's
// command line). Two places compare addresses:
//   1. Handles of the 3D Delaunay triangulation: its vertex and cell bases
//      carry no time stamp, so CGAL orders and hashes handles by address
//      (Compact_container's No_time_stamp), e.g. in the std::map of vertex
//      triples with which Delaunay_triangulation_3::remove retriangulates the
//      hole of a point the reconstruction's post-processing drops. With time
//      stamps (creation order, the way CGAL's Mesh_3 is made deterministic)
//      every handle comparison and hash follows the input instead.
//   2. The front's priority queue, std::set<std::pair<double, IO_edge_type*>>
//      (Radius_ptr_type): equal priorities fall back to comparing the
//      pointers into the reconstruction's std::list of border elements.
//      Equal priorities arise when two border edges propose the same
//      candidate triangle (its priority -(1 + 1/r^2) depends on the
//      candidate's Delaunay radius r only); on the box contacts (tests/
//      explore/data) 32 distinct priorities tied so, r from 1.6 mm to 1.6 cm,
//      and their order changed the surface (time stamps alone still left
//      two different surfaces over 40 heap layouts). The queue's
//      entries may outlive their border element (CGAL then reuses the slot
//      for another edge), so no key can be read through the pointer; instead
//      each pointer gets a serial number, the first time it is compared with
//      an equal priority, from a table that lives for one reconstruction.
//      The order of comparisons follows the (then address-free) algorithm, so
//      the serials do too. The comparison is an operator< for exactly that
//      pair type, found by argument-dependent lookup through the vertex base
//      below (a type of this file), so it replaces std::pair's operator<
//      inside std::less for this queue only; CGAL's source is unchanged.
// Measured with tests/explore/triangulation_determinism_test.cpp: before, 2-4
// different surfaces over 40 heap layouts on the box contacts; after, one.

// Time stamps for the Delaunay triangulation's vertices and cells (CGAL's
// Compact_container assigns them in creation order).
class TimeStamp {
 public:
  using Has_timestamp = CGAL::Tag_true;
  std::size_t time_stamp() const { return stamp_; }
  void set_time_stamp(const std::size_t& stamp) { stamp_ = stamp; }

 private:
  std::size_t stamp_ = static_cast<std::size_t>(-1);
};

// A vertex or cell base of CGAL's triangulation data structure (`Base`) with
// a time stamp; Rebind_TDS is how CGAL hands it the final structure.
template <template <class> class Base, class Tds = void>
class Stamped : public Base<Tds>, public TimeStamp {
 public:
  template <class Tds2>
  struct Rebind_TDS {
    using Other = Stamped<Base, Tds2>;
  };
  using Parent = Base<Tds>;
  using Parent::Parent;
};

using AfsrVertexBase = CGAL::Advancing_front_surface_reconstruction_vertex_base_3<
    Kernel, CGAL::Triangulation_vertex_base_3<Kernel, Stamped<CGAL::Triangulation_ds_vertex_base_3>>>;
using AfsrCellBase = CGAL::Advancing_front_surface_reconstruction_cell_base_3<
    Kernel, CGAL::Triangulation_cell_base_3<Kernel, Stamped<CGAL::Triangulation_ds_cell_base_3>>>;
using AfsrTds = CGAL::Triangulation_data_structure_3<AfsrVertexBase, AfsrCellBase>;
using AfsrDelaunay = CGAL::Delaunay_triangulation_3<Kernel, AfsrTds>;
using AfsrReconstruction = CGAL::Advancing_front_surface_reconstruction<AfsrDelaunay>;
using FrontEntry = AfsrDelaunay::Vertex::Radius_ptr_type;  // (priority, border element)
static_assert(std::is_same<FrontEntry, std::pair<double, AfsrDelaunay::Vertex::IO_edge_type*>>::value,
              "CGAL's advancing-front queue entry changed: revisit the tie-break below");

// Serial numbers of the border elements of the reconstruction running on this
// thread (nullptr when none runs). Set only by FrontSerialsScope. The one
// mutable global of the module, on purpose: std::set default-constructs its
// std::less, so the queue's order cannot be handed any state; thread_local and
// scoped to one run, it keeps triangulate_cloud reentrant and thread-safe.
thread_local std::unordered_map<const void*, std::size_t>* t_front_serials = nullptr;

class FrontSerialsScope {
 public:
  FrontSerialsScope() { t_front_serials = &serials_; }
  ~FrontSerialsScope() { t_front_serials = nullptr; }
  FrontSerialsScope(const FrontSerialsScope&) = delete;
  FrontSerialsScope& operator=(const FrontSerialsScope&) = delete;

 private:
  std::unordered_map<const void*, std::size_t> serials_;
};

std::size_t front_serial(const void* element) {
  return t_front_serials->emplace(element, t_front_serials->size()).first->second;
}

// The advancing front's queue order: by priority, equal priorities by serial.
// Found by argument-dependent lookup (FrontEntry's types involve
// the Stamped vertex base) and preferred to std::pair's operator< template.
bool operator<(const FrontEntry& a, const FrontEntry& b) {
  if (a.first < b.first) return true;
  if (b.first < a.first || a.second == b.second) return false;
  if (t_front_serials == nullptr) return a.second < b.second;  // only inside advancing_front
  return front_serial(a.second) < front_serial(b.second);
}

std::vector<std::array<int, 3>> advancing_front(const std::vector<Eigen::Vector3d>& points,
                                                const TriangulationOptions& options) {
  // Each point carries its index as the vertex id (what CGAL's function
  // advancing_front_surface_reconstruction does), inserted in input order.
  std::vector<std::pair<Point3, std::size_t>> indexed;
  indexed.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    indexed.emplace_back(Point3(points[i].x(), points[i].y(), points[i].z()), i);
  }
  AfsrDelaunay delaunay(indexed.begin(), indexed.end());
  std::vector<std::array<std::size_t, 3>> facets;
  {
    const FrontSerialsScope serials;
    AfsrReconstruction reconstruction(delaunay);
    reconstruction.run(options.radius_ratio_bound, options.beta);
    CGAL::write_triple_indices(std::back_inserter(facets), reconstruction);
  }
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
