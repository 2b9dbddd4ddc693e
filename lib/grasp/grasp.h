#pragma once
// Grasp affordances from planar faces (Sec. IV-B.2 and IV-B.3) and the
// `grasps` document (docs/formats/grasps.md).
//
// Every unordered pair of faces is an affordance. Four filters, exactly the
// paper's formulas, each 0 (rejects) or in [1, 1.1] (accepts):
//   parallelism        phi = angle between n1 and -n2 (outward normals of
//                      opposing faces are anti-parallel: such faces are the
//                      paper's "parallel faces");
//                      0 if phi > phi_max, else 1 + (phi_max - phi) / phi_max * 0.1
//   face size          0 if a1 < a_min or a2 < a_min, else 1 + min(min(a1/k_a, a2/k_a), 0.1)
//   mutual visibility  both boundary polygons projected into the grasping
//                      plane (normal n_gp = normalised n1 - n2, the mean of n1
//                      and -n2, through the midpoint of the face centres),
//                      a_int = area of the intersection of the two convex
//                      projections; 0 if a_int < a_min, else 1 + min(a_int/k_mv, 0.1)
//   face distance      d = |c1 - c2|; 0 if d outside [d_min, d_max], else 1
// score = sum; valid when score >= 4 (so when all four accept).
//
// The grasp of a valid affordance (IV-B.3):
//   centre gp = (c1 + c2) / 2, plane normal n_gp as above;
//   approach  = normalised n_gp x pc (pc: the cloud's first principal
//               component); when n_gp and pc are parallel the product
//               vanishes and the upward direction perpendicular to n_gp is
//               used instead ("approach_fallback");
//   TCP target = gp + approach * d; when it lies below gp (lower z) it is
//               mirrored through gp to the top: approach -> -approach
//               ("mirrored"). `approach` points from gp to the TCP target:
//               the hand moves along -approach to reach the object.
//   thumb at the centroid of the smaller face (of equal areas: the second);
//   the four opposing fingers on the line through the larger face's centroid
//   along u = normalised n_L x approach (in that face's plane, perpendicular
//   to the approach), spaced by finger_spacing s, in hand order with the
//   centre between index and middle:
//     index  = c_L - u s/2, middle = c_L + u s/2,
//     ring   = c_L + u 3s/2, pinkie = c_L + u 5s/2
//   (for a right hand, u points from the index towards the pinkie);
//   ring and pinkie are dropped (null) when outside the larger face's
//   boundary polygon.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/boxed.h"
#include "core/json_io.h"
#include "faces/faces.h"
#include "grasp/quality.h"
#include "hand/hand_profile.h"

namespace tg {

// Throws InputError naming the parameter unless phi_max in (0, pi],
// a_min >= 0, k_a > 0, k_mv > 0, 0 <= d_min <= d_max.
void check_filter_parameters(const GraspFilterParameters& parameters, const std::string& source);
// Throws InputError unless approach_distance >= 0 and finger_spacing >= 0.
void check_geometry_parameters(const GraspGeometryParameters& parameters, const std::string& source);

// The four filters of Sec. IV-B.2 on their measured inputs.
double parallelism_filter(double phi, const GraspFilterParameters& parameters);
double face_size_filter(double area_1, double area_2, const GraspFilterParameters& parameters);
double mutual_visibility_filter(double intersection_area, const GraspFilterParameters& parameters);
double face_distance_filter(double distance, const GraspFilterParameters& parameters);

// angle(n1, -n2) in [0, pi].
double opposition_angle(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2);
// Normalised n1 - n2 (n1 when n1 = n2).
Eigen::Vector3d grasping_plane_normal(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2);
// Area of the intersection of both faces' boundaries (convex, as faces.h
// makes them) projected into the grasping plane of the pair.
double mutual_visibility_area(const Face& face_1, const Face& face_2);

struct FilterOutputs {
  double phi = 0.0;                // rad
  double parallelism = 0.0;
  double smaller_area = 0.0;       // m^2, min(a1, a2)
  double face_size = 0.0;
  double intersection_area = 0.0;  // m^2, a_int
  double mutual_visibility = 0.0;
  double distance = 0.0;           // m, between the face centroids
  double face_distance = 0.0;
  double score = 0.0;
  bool valid = false;              // score >= 4
};

FilterOutputs evaluate_pair(const Face& face_1, const Face& face_2, const GraspFilterParameters& parameters);

struct Grasp {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();        // gp
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitX(); // n_gp
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();     // unit, from gp to the TCP target
  Eigen::Vector3d tcp_target = Eigen::Vector3d::Zero();
  bool mirrored = false;
  bool approach_fallback = false;
  int thumb_face = 0;     // id of the smaller face
  int finger_face = 0;    // id of the larger face
  Eigen::Vector3d finger_line = Eigen::Vector3d::UnitY();  // u
  Eigen::Vector3d thumb = Eigen::Vector3d::Zero();
  Eigen::Vector3d index = Eigen::Vector3d::Zero();
  Eigen::Vector3d middle = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> ring;
  std::optional<Eigen::Vector3d> pinkie;
};

// The grasp of IV-B.3 for the pair (face_1, face_2).
Grasp grasp_for_pair(const Face& face_1, const Face& face_2, const Eigen::Vector3d& principal_component,
                     const GraspGeometryParameters& parameters);

// Where an affordance comes from: a pair of planar faces (the paper) or an
// antipodal pair of cloud patches (grasp/antipodal.h).
enum class AffordanceSource { planar_faces, antipodal };
const char* affordance_source_name(AffordanceSource source);  // "planar_faces", "antipodal"

struct Affordance {
  AffordanceSource source = AffordanceSource::planar_faces;
  int face_1 = 0;  // id; face_1 comes before face_2 in the faces' order (larger area); -1 for antipodal
  int face_2 = 0;
  int point_1 = -1;  // antipodal: cloud indices of the two patch seeds; -1 for planar faces
  int point_2 = -1;
  FilterOutputs filters;       // with quality on, score and valid include the fifth filter
  Boxed<Grasp> grasp;  // for valid affordances only (on the heap: most pairs are not)
  // The fifth filter (grasp/planner.h): quality of the contacts at the
  // planned finger targets, for the affordances it was computed for.
  std::optional<GraspQuality> quality;
  double quality_filter = 0.0;  // 0 without force closure, else 1 + min(epsilon / k_epsilon, 0.1)
  // Lever arm (m) of the weight at the estimated centre of mass about the
  // grasp's pinch axis (grasp/mass_centre.h), for the planned grasps beyond
  // the paper.
  std::optional<double> mass_centre_offset;
};

struct GraspSet {
  std::string source_faces;      // the faces file
  std::string hand;              // hand name, e.g. "FRH-4"
  std::string hand_profile;      // the profile file
  GraspFilterParameters filters;
  GraspGeometryParameters geometry;
  Eigen::Vector3d cloud_centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d principal_component = Eigen::Vector3d::UnitX();
  std::size_t face_count = 0;
  std::vector<Affordance> affordances;  // by decreasing score, equal scores by (face_1, face_2) ids
  // Set when a mechanism beyond the paper was used (grasp/planner.h): the
  // options, written as "planning"; the affordances then carry source and
  // quality fields. Null for the paper's pipeline, whose document is unchanged.
  Json planning;
  // Beyond the paper: the centre of mass estimated from the cloud (the
  // centroid of its convex hull, grasp/mass_centre.h), written in "cloud".
  std::optional<Eigen::Vector3d> mass_centre_estimate;

  std::size_t valid_count() const;
};

// All pairs, filtered and scored, with the grasps of the valid ones. The
// pairs' filters are evaluated on `threads` threads (>= 1); the result is the
// same, bit for bit, for every thread count.
GraspSet plan_grasps(const FaceSet& faces, const GraspFilterParameters& filters,
                     const GraspGeometryParameters& geometry, int threads = 1);

// The `grasps` document, version 1.
Json grasps_to_json(const GraspSet& grasps);
GraspSet grasps_from_json(const JsonDocument& document);
GraspSet read_grasps(const std::string& path);

}  // namespace tg
