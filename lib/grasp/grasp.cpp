// Filters (Sec. IV-B.2) and grasp geometry (IV-B.3); see grasp/grasp.h.
#include "grasp/grasp.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/constants.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/radix_sort.h"
#include "cloud_geometry/polygon.h"

namespace tg {
namespace {

// Below this length a cross product of unit vectors counts as zero.
constexpr double kParallelTolerance = 1e-9;

void require_parameter(bool ok, const std::string& source, const std::string& name, const std::string& what) {
  if (!ok) throw InputError(source + ": parameter " + name + ": " + what);
}

// Largest distance of a boundary corner from the face centroid: the
// projection of the face lies within this radius of the projected centroid.
double boundary_radius(const Face& face) {
  double radius = 0.0;
  for (const Eigen::Vector3d& p : face.boundary) radius = std::max(radius, (p - face.centroid).norm());
  return radius;
}

// What the filters need of a face that does not depend on its partner,
// computed once per face rather than once per pair (bit for bit the same
// values as computing them in each pair).
struct PreparedFace {
  explicit PreparedFace(const Face& f) : face(&f), unit_normal(f.normal.normalized()), radius(boundary_radius(f)) {
    for (const Eigen::Vector3d& p : f.boundary)
      out_of_plane = std::max(out_of_plane, std::abs((p - f.centroid).dot(unit_normal)));
    for (std::size_t i = 0, j = f.boundary.size() - 1; i < f.boundary.size(); j = i++)
      vector_area += 0.5 * (f.boundary[j] - f.centroid).cross(f.boundary[i] - f.centroid);
  }
  const Face* face;
  Eigen::Vector3d unit_normal;
  double radius;
  double out_of_plane = 0.0;  // largest distance of a boundary corner from the face's plane
  // Half the sum of the boundary's edge cross products: the signed area of
  // the boundary's projection into a plane of unit normal n is
  // vector_area . n (for any closed polygon, planar or not).
  Eigen::Vector3d vector_area = Eigen::Vector3d::Zero();
};

// A face's boundary in the plane of `frame`, counter-clockwise, into
// `polygon`. The boundary is convex (faces.h), and so is its projection; only
// its orientation flips when the face looks away from the frame's normal.
// The orientation is read off vector_area . n where that is far from zero:
// the projected coordinates are within `reach` of the origin, so their
// summed signed area is off by about boundary size * reach^2 * 1e-16 and
// the product by less; a margin of 1e-9 of that leaves the sign of the sum
// beyond doubt. Nearer to zero (a face seen almost edge-on) the sum
// decides.
void project_prepared(const PreparedFace& prepared, const PlaneFrame& frame, Polygon2& polygon) {
  const Face& face = *prepared.face;
  polygon.resize(face.boundary.size());
  Eigen::Vector2d* projected = polygon.data();
  for (const Eigen::Vector3d& p : face.boundary) *projected++ = frame.to_plane(p);
  const double reach = (face.centroid - frame.origin).norm() + prepared.radius;
  const double margin = 1e-9 * static_cast<double>(face.boundary.size()) * reach * reach;
  const double along = prepared.vector_area.dot(frame.normal);
  const bool clockwise = along > margin ? false : along < -margin ? true : signed_area(polygon) < 0.0;
  if (clockwise) std::reverse(polygon.begin(), polygon.end());
}

Polygon2 projected_boundary(const Face& face, const PlaneFrame& frame) {
  Polygon2 polygon;
  project_prepared(PreparedFace(face), frame, polygon);
  return polygon;
}

// Where the projection of a face into the plane of `frame` can lie: the
// boundary is within `radius` of the centroid and within `out_of_plane` of
// the face's plane, so its projection lies in the ellipse of semi-axes
// radius (along n x n_frame, which the projection keeps) and
// radius * |n . n_frame| (across), widened across by out_of_plane times
// the projected length of n.
PolygonBound projection_bound(const PreparedFace& prepared, const PlaneFrame& frame) {
  PolygonBound bound;
  bound.centre = frame.to_plane(prepared.face->centroid);
  const double cosine = prepared.unit_normal.dot(frame.normal);
  const Eigen::Vector3d kept = frame.normal.cross(prepared.unit_normal);
  const double kept_length = kept.norm();
  bound.major = prepared.radius;
  if (kept_length > 1e-6) {
    bound.axis = Eigen::Vector2d(kept.dot(frame.u), kept.dot(frame.v)) / kept_length;
    bound.minor = prepared.radius * std::abs(cosine);
  } else {
    bound.minor = prepared.radius;  // the face lies in the plane: a disc
  }
  bound.slab = prepared.out_of_plane * std::sqrt(std::max(0.0, 1.0 - cosine * cosine));
  return bound;
}

// The polygons of one visibility computation, reused from pair to pair so
// the filter loop does not allocate.
struct VisibilityBuffers {
  Polygon2 first, second, intersection;
  ClipBuffers clip;
};

double opposition_angle_of_units(const Eigen::Vector3d& u1, const Eigen::Vector3d& u2) {
  return std::acos(std::clamp(-u1.dot(u2), -1.0, 1.0));
}

Eigen::Vector3d plane_normal_of_units(const Eigen::Vector3d& u1, const Eigen::Vector3d& u2) {
  const Eigen::Vector3d sum = u1 - u2;
  if (sum.norm() < kParallelTolerance) return u1;
  return sum.normalized();
}

// The plane the two faces are projected into: through the centroids'
// midpoint, normal to the grasping plane's normal.
PlaneFrame visibility_frame(const PreparedFace& a, const PreparedFace& b) {
  const Eigen::Vector3d midpoint = 0.5 * (a.face->centroid + b.face->centroid);
  return make_plane_frame(midpoint, plane_normal_of_units(a.unit_normal, b.unit_normal));
}

// What the filters of a pair compute first, each a chain of square roots,
// divisions or an arc cosine: the pairs of a row get theirs in a loop of
// their own, where the chains of neighbouring pairs run side by side in the
// processor instead of one after another.
struct PairGeometry {
  PlaneFrame frame;          // visibility_frame
  PolygonBound first_bound;  // where the first face's projection lies in it
  double phi = 0.0;          // the opposition angle
  double distance = 0.0;     // between the centroids
};

PairGeometry pair_geometry(const PreparedFace& a, const PreparedFace& b) {
  PairGeometry g;
  g.frame = visibility_frame(a, b);
  g.first_bound = projection_bound(a, g.frame);
  g.phi = opposition_angle_of_units(a.unit_normal, b.unit_normal);
  g.distance = (a.face->centroid - b.face->centroid).norm();
  return g;
}

// One thread's buffers, on cache lines of their own: the polygons' sizes
// change with every pair, and two threads writing one line would take it
// from each other at every write.
struct alignas(64) ThreadBuffers {
  VisibilityBuffers visibility;
  std::vector<PairGeometry> row;  // of one row's pairs
};

double visibility_area_in(const PreparedFace& a, const PreparedFace& b, const PairGeometry& geometry,
                          VisibilityBuffers& buffers) {
  const PlaneFrame& frame = geometry.frame;
  // Exact shortcut: projections whose bounding discs are apart do not meet.
  const double reach = a.radius + b.radius;
  if ((frame.to_plane(a.face->centroid) - frame.to_plane(b.face->centroid)).squaredNorm() > reach * reach) return 0.0;
  project_prepared(a, frame, buffers.first);
  project_prepared(b, frame, buffers.second);
  intersect_convex(buffers.first, buffers.second, buffers.intersection, buffers.clip, &geometry.first_bound);
  return polygon_area(buffers.intersection);
}

double visibility_area(const PreparedFace& a, const PreparedFace& b, VisibilityBuffers& buffers) {
  return visibility_area_in(a, b, pair_geometry(a, b), buffers);
}

// The filters of one pair, given its pair_geometry.
FilterOutputs evaluate_prepared_in(const PreparedFace& a, const PreparedFace& b, const PairGeometry& geometry,
                                   const GraspFilterParameters& p, VisibilityBuffers& buffers) {
  const Face& face_1 = *a.face;
  const Face& face_2 = *b.face;
  FilterOutputs o;
  o.phi = geometry.phi;
  o.parallelism = parallelism_filter(o.phi, p);
  o.smaller_area = std::min(face_1.area, face_2.area);
  o.face_size = face_size_filter(face_1.area, face_2.area, p);
  o.intersection_area = visibility_area_in(a, b, geometry, buffers);
  o.mutual_visibility = mutual_visibility_filter(o.intersection_area, p);
  o.distance = geometry.distance;
  o.face_distance = face_distance_filter(o.distance, p);
  o.score = o.parallelism + o.face_size + o.mutual_visibility + o.face_distance;
  o.valid = o.score >= 4.0;
  return o;
}

FilterOutputs evaluate_prepared(const PreparedFace& a, const PreparedFace& b, const GraspFilterParameters& p,
                                VisibilityBuffers& buffers) {
  return evaluate_prepared_in(a, b, pair_geometry(a, b), p, buffers);
}

}  // namespace

void check_filter_parameters(const GraspFilterParameters& p, const std::string& source) {
  require_parameter(p.phi_max > 0.0 && p.phi_max <= kPi, source, "phi_max", "must be an angle in (0, pi] radians");
  require_parameter(p.a_min >= 0.0 && std::isfinite(p.a_min), source, "a_min", "must be >= 0 (m^2)");
  require_parameter(p.k_a > 0.0 && std::isfinite(p.k_a), source, "k_a", "must be > 0 (m^2)");
  require_parameter(p.k_mv > 0.0 && std::isfinite(p.k_mv), source, "k_mv", "must be > 0 (m^2)");
  require_parameter(p.d_min >= 0.0 && std::isfinite(p.d_min), source, "d_min", "must be >= 0 (m)");
  require_parameter(p.d_max >= p.d_min && std::isfinite(p.d_max), source, "d_max", "must be >= d_min (m)");
}

void check_geometry_parameters(const GraspGeometryParameters& p, const std::string& source) {
  require_parameter(p.approach_distance >= 0.0 && std::isfinite(p.approach_distance), source,
                    "approach_distance", "must be >= 0 (m)");
  require_parameter(p.finger_spacing >= 0.0 && std::isfinite(p.finger_spacing), source, "finger_spacing",
                    "must be >= 0 (m)");
}

double parallelism_filter(double phi, const GraspFilterParameters& p) {
  if (phi > p.phi_max) return 0.0;
  return 1.0 + (p.phi_max - phi) / p.phi_max * 0.1;
}

double face_size_filter(double area_1, double area_2, const GraspFilterParameters& p) {
  if (area_1 < p.a_min || area_2 < p.a_min) return 0.0;
  return 1.0 + std::min(std::min(area_1 / p.k_a, area_2 / p.k_a), 0.1);
}

double mutual_visibility_filter(double intersection_area, const GraspFilterParameters& p) {
  if (intersection_area < p.a_min) return 0.0;
  return 1.0 + std::min(intersection_area / p.k_mv, 0.1);
}

double face_distance_filter(double distance, const GraspFilterParameters& p) {
  if (distance < p.d_min || distance > p.d_max) return 0.0;
  return 1.0;
}

double opposition_angle(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2) {
  return opposition_angle_of_units(n1.normalized(), n2.normalized());
}

Eigen::Vector3d grasping_plane_normal(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2) {
  return plane_normal_of_units(n1.normalized(), n2.normalized());
}

double mutual_visibility_area(const Face& face_1, const Face& face_2) {
  VisibilityBuffers buffers;
  return visibility_area(PreparedFace(face_1), PreparedFace(face_2), buffers);
}

FilterOutputs evaluate_pair(const Face& face_1, const Face& face_2, const GraspFilterParameters& p) {
  VisibilityBuffers buffers;
  return evaluate_prepared(PreparedFace(face_1), PreparedFace(face_2), p, buffers);
}

Grasp grasp_for_pair(const Face& face_1, const Face& face_2, const Eigen::Vector3d& principal_component,
                     const GraspGeometryParameters& parameters) {
  Grasp g;
  g.centre = 0.5 * (face_1.centroid + face_2.centroid);
  g.plane_normal = grasping_plane_normal(face_1.normal, face_2.normal);
  Eigen::Vector3d approach = g.plane_normal.cross(principal_component);
  if (approach.norm() < kParallelTolerance) {
    // n_gp parallel to pc: take the upward direction in the grasping plane.
    g.approach_fallback = true;
    approach = Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(g.plane_normal) * g.plane_normal;
    if (approach.norm() < kParallelTolerance) approach = make_plane_frame(g.centre, g.plane_normal).u;
  }
  g.approach = approach.normalized();
  g.tcp_target = g.centre + g.approach * parameters.approach_distance;
  if (g.tcp_target.z() < g.centre.z()) {
    g.mirrored = true;
    g.approach = -g.approach;
    g.tcp_target = g.centre + g.approach * parameters.approach_distance;
  }

  const bool first_is_smaller = face_1.area < face_2.area;
  const Face& thumb_face = first_is_smaller ? face_1 : face_2;
  const Face& finger_face = first_is_smaller ? face_2 : face_1;
  g.thumb_face = thumb_face.id;
  g.finger_face = finger_face.id;
  g.thumb = thumb_face.centroid;

  const PlaneFrame frame = make_plane_frame(finger_face.centroid, finger_face.normal);
  Eigen::Vector3d line = finger_face.normal.cross(g.approach);
  if (line.norm() < kParallelTolerance) line = frame.u;
  g.finger_line = line.normalized();
  const double s = parameters.finger_spacing;
  const Eigen::Vector3d& c = finger_face.centroid;
  g.index = c - g.finger_line * (0.5 * s);
  g.middle = c + g.finger_line * (0.5 * s);
  const Eigen::Vector3d ring = c + g.finger_line * (1.5 * s);
  const Eigen::Vector3d pinkie = c + g.finger_line * (2.5 * s);
  const Polygon2 boundary = projected_boundary(finger_face, frame);
  // A target on the boundary line (within a micrometre) counts as inside.
  constexpr double kOnBoundary = 1e-6;
  if (convex_contains(boundary, frame.to_plane(ring), kOnBoundary)) g.ring = ring;
  if (convex_contains(boundary, frame.to_plane(pinkie), kOnBoundary)) g.pinkie = pinkie;
  return g;
}

std::size_t GraspSet::valid_count() const {
  return static_cast<std::size_t>(
      std::count_if(affordances.begin(), affordances.end(), [](const Affordance& a) { return a.filters.valid; }));
}

GraspSet plan_grasps(const FaceSet& faces, const GraspFilterParameters& filters,
                     const GraspGeometryParameters& geometry, int threads) {
  TG_DEMAND(threads >= 1);
  GraspSet set;
  set.source_faces = faces.source;
  set.filters = filters;
  set.geometry = geometry;
  set.cloud_centroid = faces.cloud_centroid;
  set.principal_component = faces.principal_component;
  set.face_count = faces.faces.size();
  const std::size_t n = faces.faces.size();
  TG_DEMAND(n <= UINT32_MAX);  // a pair's faces are ranked by 32-bit indices
  // Filters for all pairs first; grasps only for the valid ones, once sorted.
  std::vector<PreparedFace> prepared;
  prepared.reserve(n);
  for (const Face& face : faces.faces) prepared.emplace_back(face);
  // The ranking sorts small keys, not the filter outputs: the score's key
  // (descending_key_of_non_negative) and the pair's faces (i < j).
  struct Ranked {
    std::uint64_t score_key;
    std::uint32_t i, j;
  };
  // Every pair has its own slot (row i's pairs start at first_of_row(i)), so
  // the result does not depend on which thread evaluated which row.
  const std::size_t pair_count = n * (n > 0 ? n - 1 : 0) / 2;
  std::vector<FilterOutputs> outputs(pair_count);
  std::vector<Ranked> ranked(pair_count);
  const auto first_of_row = [n](std::size_t i) { return i * n - i * (i + 1) / 2; };
  const std::size_t thread_count = std::min<std::size_t>(static_cast<std::size_t>(threads), n > 1 ? n - 1 : 1);
  // Rows are taken by whichever thread is free: a row's cost varies with its
  // first face (a large one is cut by nearly every edge of its partners), so
  // a fixed share of rows leaves one thread waiting for the other.
  std::vector<ThreadBuffers> buffers(thread_count);
  on_threads_taking_items(thread_count, n, [&](std::size_t t, std::size_t i) {
    std::vector<PairGeometry>& row = buffers[t].row;
    row.resize(n - 1 - i);
    for (std::size_t j = i + 1; j < n; ++j) row[j - i - 1] = pair_geometry(prepared[i], prepared[j]);
    std::size_t pair = first_of_row(i);
    for (std::size_t j = i + 1; j < n; ++j, ++pair) {
      outputs[pair] = evaluate_prepared_in(prepared[i], prepared[j], row[j - i - 1], filters, buffers[t].visibility);
      // A NaN score (from non-finite input only) ranks last.
      const double score = outputs[pair].score;
      ranked[pair] = Ranked{score >= 0.0 ? descending_key_of_non_negative(score) : ~std::uint64_t{0},
                            static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)};
    }
  });

  // By decreasing score, then by (face_1, face_2) ids, then by pair slot
  // (where ids repeat), which is (i, j) order: a strict total order, so the
  // ranking is unique. The sort by score keeps the pair order, and only runs
  // of equal score are sorted by the rest.
  stable_sort_by_key(ranked, [](const Ranked& r) { return r.score_key; });
  const auto id_of = [&](std::uint32_t index) { return faces.faces[index].id; };
  const auto before_among_equal_scores = [&](const Ranked& x, const Ranked& y) {
    if (id_of(x.i) != id_of(y.i)) return id_of(x.i) < id_of(y.i);
    if (id_of(x.j) != id_of(y.j)) return id_of(x.j) < id_of(y.j);
    return x.i != y.i ? x.i < y.i : x.j < y.j;
  };
  for (auto run = ranked.begin(); run != ranked.end();) {
    const auto end = std::find_if(run, ranked.end(), [&](const Ranked& r) { return r.score_key != run->score_key; });
    if (end - run > 1) std::sort(run, end, before_among_equal_scores);
    run = end;
  }
  set.affordances.resize(ranked.size());
  // The ranking in chunks taken in turn, not in one block per thread: the
  // valid pairs, which get their grasps, are all at its top.
  constexpr std::size_t kChunk = 512;
  on_threads_taking_items(thread_count, (ranked.size() + kChunk - 1) / kChunk, [&](std::size_t, std::size_t chunk) {
    for (std::size_t k = chunk * kChunk; k < std::min(ranked.size(), (chunk + 1) * kChunk); ++k) {
      Affordance& affordance = set.affordances[k];
      const Ranked& r = ranked[k];
      affordance.face_1 = id_of(r.i);
      affordance.face_2 = id_of(r.j);
      affordance.filters = outputs[first_of_row(r.i) + (r.j - r.i - 1)];
      if (affordance.filters.valid) {
        affordance.grasp = grasp_for_pair(faces.faces[r.i], faces.faces[r.j], faces.principal_component, geometry);
      }
    }
  });
  return set;
}

}  // namespace tg
