// Filters (Sec. IV-B.2) and grasp geometry (IV-B.3); see grasp/grasp.h.
#include "grasp/grasp.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "geometry/polygon.h"

namespace tg {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Below this length a cross product of unit vectors counts as zero.
constexpr double kParallelTolerance = 1e-9;

void require_parameter(bool ok, const std::string& source, const std::string& name, const std::string& what) {
  if (!ok) throw InputError(source + ": parameter " + name + ": " + what);
}

// A face's boundary in the plane of `frame`, counter-clockwise. The boundary
// is convex (faces.h), and so is its projection; only its orientation flips
// when the face looks away from the frame's normal.
Polygon2 projected_boundary(const Face& face, const PlaneFrame& frame) {
  Polygon2 polygon;
  polygon.reserve(face.boundary.size());
  for (const Eigen::Vector3d& p : face.boundary) polygon.push_back(frame.to_plane(p));
  if (signed_area(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

// Largest distance of a boundary corner from the face centroid: the
// projection of the face lies within this radius of the projected centroid.
double boundary_radius(const Face& face) {
  double radius = 0.0;
  for (const Eigen::Vector3d& p : face.boundary) radius = std::max(radius, (p - face.centroid).norm());
  return radius;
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
  return std::acos(std::clamp(-n1.normalized().dot(n2.normalized()), -1.0, 1.0));
}

Eigen::Vector3d grasping_plane_normal(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2) {
  const Eigen::Vector3d sum = n1.normalized() - n2.normalized();
  if (sum.norm() < kParallelTolerance) return n1.normalized();
  return sum.normalized();
}

double mutual_visibility_area(const Face& face_1, const Face& face_2) {
  const Eigen::Vector3d midpoint = 0.5 * (face_1.centroid + face_2.centroid);
  const PlaneFrame frame = make_plane_frame(midpoint, grasping_plane_normal(face_1.normal, face_2.normal));
  // Exact shortcut: projections whose bounding discs are apart do not meet.
  const double reach = boundary_radius(face_1) + boundary_radius(face_2);
  if ((frame.to_plane(face_1.centroid) - frame.to_plane(face_2.centroid)).squaredNorm() > reach * reach) return 0.0;
  return polygon_area(intersect_convex(projected_boundary(face_1, frame), projected_boundary(face_2, frame)));
}

FilterOutputs evaluate_pair(const Face& face_1, const Face& face_2, const GraspFilterParameters& p) {
  FilterOutputs o;
  o.phi = opposition_angle(face_1.normal, face_2.normal);
  o.parallelism = parallelism_filter(o.phi, p);
  o.smaller_area = std::min(face_1.area, face_2.area);
  o.face_size = face_size_filter(face_1.area, face_2.area, p);
  o.intersection_area = mutual_visibility_area(face_1, face_2);
  o.mutual_visibility = mutual_visibility_filter(o.intersection_area, p);
  o.distance = (face_1.centroid - face_2.centroid).norm();
  o.face_distance = face_distance_filter(o.distance, p);
  o.score = o.parallelism + o.face_size + o.mutual_visibility + o.face_distance;
  o.valid = o.score >= 4.0;
  return o;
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
                     const GraspGeometryParameters& geometry) {
  GraspSet set;
  set.source_faces = faces.source;
  set.filters = filters;
  set.geometry = geometry;
  set.cloud_centroid = faces.cloud_centroid;
  set.principal_component = faces.principal_component;
  set.face_count = faces.faces.size();
  const std::size_t n = faces.faces.size();
  // Filters for all pairs first; grasps only for the valid ones, once sorted.
  struct Scored {
    double score;
    int face_1, face_2;
    std::size_t i, j;
    FilterOutputs filters;
  };
  std::vector<Scored> scored;
  scored.reserve(n * (n > 0 ? n - 1 : 0) / 2);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const FilterOutputs o = evaluate_pair(faces.faces[i], faces.faces[j], filters);
      scored.push_back(Scored{o.score, faces.faces[i].id, faces.faces[j].id, i, j, o});
    }
  }
  std::sort(scored.begin(), scored.end(), [](const Scored& x, const Scored& y) {
    if (x.score != y.score) return x.score > y.score;
    if (x.face_1 != y.face_1) return x.face_1 < y.face_1;
    return x.face_2 < y.face_2;
  });
  set.affordances.resize(scored.size());
  for (std::size_t k = 0; k < scored.size(); ++k) {
    Affordance& affordance = set.affordances[k];
    const Scored& s = scored[k];
    affordance.face_1 = s.face_1;
    affordance.face_2 = s.face_2;
    affordance.filters = s.filters;
    if (s.filters.valid) {
      affordance.grasp = grasp_for_pair(faces.faces[s.i], faces.faces[s.j], faces.principal_component, geometry);
    }
  }
  return set;
}

}  // namespace tg
