#pragma once
// Antipodal affordances on curved surfaces: pairs of cloud patches whose
// contacts can squeeze each other inside both friction cones, scored by the
// paper's four filters (Sec. IV-B.2) as if the patches were faces.
//
// Patches (faces that tolerate curvature): seeds are cloud points taken in
// cloud order, each farther than seed_spacing from every earlier seed. A
// seed's smoothed normal is the normalised mean normal of the points within
// patch_radius (robust to the sensor's orientation noise); the patch's
// members are those points whose normal lies within normal_angle of it. A
// patch with at least min_points members becomes a Face (faces/faces.h, id
// -1): centroid = mean of the members, normal = normalised mean member
// normal ("mean_normal": on a curved patch the mean normal is the normal at
// its centre, a least-squares plane only approximates it), boundary = the
// disc about the centroid, in the plane through it, whose radius is the
// largest distance of a projected member (a 16-gon), area = its area. A disc
// and not the convex hull of the members: exploration leaves contacts in
// tracks of a finger's sweep, nearly collinear within a fingertip's reach,
// and their hull has almost no area though the finger touched that region
// (with hulls, 0 of 96 antipodal candidates of bunny seed 1 passed the size
// filter; docs/planning.md). On a sphere of radius R a patch of radius rho spans
// normals up to asin(rho / R) from its centre, so normal_angle bounds the
// curvature a patch accepts.
//
// A pair (P1, P2) of patches, l = unit direction from c1 to c2, is
// antipodal when the force of each contact (minus its outward normal) points
// at the other contact within the friction cone half-angle atan(mu):
//   -n1 . l >= cos(atan(mu))  and  n2 . l >= cos(atan(mu)).
// Its filters are evaluate_pair(P1, P2) (parallelism of n1 and -n2, size of
// both patches, mutual visibility in the grasping plane, centroid distance
// within d_min..d_max) with the hand's parameters, a_min excepted
// (AntipodalOptions::a_min, by default the FRH-4's 1 cm^2). Valid when
// antipodal and all four accept. The grasp
// is grasp_for_pair's (IV-B.3), thumb on the smaller patch. Of near-duplicate
// pairs (both seeds within patch_radius of an already kept pair's seeds,
// either way round) only the best-scored is kept; at most max_affordances.

#include <optional>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "grasp/grasp.h"

namespace tg {

struct AntipodalOptions {
  // Radius (m) of a patch about its seed: about a fingertip.
  double patch_radius = 0.01;
  // Smallest distance (m) between two patch seeds.
  double seed_spacing = 0.005;
  // Largest angle (rad) between a member's normal and the seed's smoothed normal (25 degrees).
  double normal_angle = 0.4363323129985824;
  // Fewest member points of a patch.
  int min_points = 5;
  // Smallest patch area and patch intersection area (m^2): a_min of the
  // four filters for patch pairs.
  double a_min = 1e-4;
  // Most antipodal affordances kept (the best-scored).
  int max_affordances = 50;

  // Throws InputError naming the option and `source`.
  void check(const std::string& source) const;
};

class OptionList;
// The one declaration of the options above (grasp_options.cpp).
void declare_options(OptionList& list, AntipodalOptions& options);

// The patches of the header comment (cloud with normals).
std::vector<Face> antipodal_patches(const OrientedCloud& cloud, const AntipodalOptions& options,
                                    std::vector<int>* seeds = nullptr);

// Mean normal curvature (1/m) of a patch from its members' normals: the
// least-squares kappa of n_i - n ~ kappa (p_i - c) in the patch's tangent
// plane (both differences projected into it), kappa = sum(dn . dp) / sum(dp . dp).
// On a sphere n(p) = (p - o) / R, so kappa = 1 / R; a plane gives 0. Zero-mean
// normal noise averages out of the numerator. 0 for a patch without extent.
double patch_curvature(const OrientedCloud& cloud, const Face& patch);

// Valid antipodal affordances with their grasps, by decreasing score, equal
// scores by seed indices; source antipodal, faces -1, points the seeds.
// With `prefer_near`, by increasing lever arm of a weight there about the
// grasp's pinch axis instead (grasp/mass_centre.h), then by score: the ranking by the estimated centre of
// mass (grasp/planner.h) then also decides which max_affordances pairs are kept.
std::vector<Affordance> antipodal_affordances(const OrientedCloud& cloud, const Eigen::Vector3d& principal_component,
                                              const GraspFilterParameters& filters,
                                              const GraspGeometryParameters& geometry, double friction,
                                              const AntipodalOptions& options,
                                              const std::optional<Eigen::Vector3d>& prefer_near = std::nullopt);

}  // namespace tg
