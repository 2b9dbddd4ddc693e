#pragma once
// Grasp quality from contacts: force closure and the Ferrari-Canny epsilon
// metric, L1 variant (Ferrari & Canny 1992; GraspIt!'s "epsilon" quality).
//
// Contact model: point contacts with Coulomb friction mu, each cone
// linearised by m edges, normal force component 1:
//   f_k = d + mu (cos(2 pi k / m) t1 + sin(2 pi k / m) t2),   k = 0..m-1,
// where d is the unit direction of the applied force (into the object, minus
// the outward surface normal) and (t1, t2) the tangent frame of
// tangent_frame(). A soft finger (torsional friction, optional) adds the two
// pure-torsion wrenches (d, +-torsion * d / r). The primitive wrenches are
//   w = (f ; (p - o) x f / r),
// o the torque origin (the cloud centroid: the algorithm's estimate of the
// object's centre, never the true one) and r a characteristic length (the
// cloud's bounding radius) that makes torques comparable to forces.
// L1 metric: the grasp wrench space is the convex hull of the union of all
// primitive wrenches (total normal force at most 1). Force closure holds when
// the origin lies strictly inside it; epsilon is then the distance from the
// origin to the nearest hull facet (the largest ball about the origin that
// the hull contains), else 0. The hull is computed by qhull in 6D.
//
// What is and is not force closure (3D): the hull must span all 6 wrench
// dimensions. Two opposed frictionless contacts span 1; two opposed hard
// contacts with friction span 5 (no torque about the line through them can be
// resisted), so they are not force closure either; a soft-finger model or a
// third contact off that line makes them so.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tg {

using Wrench = Eigen::Matrix<double, 6, 1>;

struct GraspContact {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, outward from the object
};

struct GraspQualityOptions {
  // Coulomb friction coefficient mu of the fingertips.
  double friction = 0.5;
  // Edges m of each linearised friction cone (>= 3).
  int cone_edges = 8;
  // Soft-finger torsional friction: largest torque about the normal per unit
  // normal force (m); 0 = hard point contacts. Default mu times a 5 mm
  // contact radius: the FRH-4's fingertips are rubber pads, and on a sparse
  // explored cloud often only the thumb and one finger target have points
  // near them, a pair that hard contacts can never hold (docs/planning.md).
  double torsional_friction = 0.0025;
  // Cloud points within this distance (m) of a planned finger target give
  // that finger's contact (mean position and mean normal).
  double contact_radius = 0.008;

  // Throws InputError naming the parameter and `source`.
  void check(const std::string& source) const;
};

class OptionList;
// The one declaration of the options above (grasp_options.cpp).
void declare_options(OptionList& list, GraspQualityOptions& options);

struct GraspQuality {
  bool force_closure = false;
  double epsilon = 0.0;   // Ferrari-Canny L1 epsilon (dimensionless); 0 without force closure
  int wrench_rank = 0;    // dimension spanned by the primitive wrenches (6 needed)
  int contact_count = 0;  // contacts the wrenches came from
};

// The tangent frame (t1, t2) of a unit direction d: t1 = normalised d x e,
// e the coordinate axis least aligned with d (the first on ties),
// t2 = d x t1. For d = -x: t1 = -z, t2 = -y.
void tangent_frame(const Eigen::Vector3d& d, Eigen::Vector3d& t1, Eigen::Vector3d& t2);

// The primitive wrenches of the header comment, m (+2 with torsion) per contact.
std::vector<Wrench> primitive_wrenches(const std::vector<GraspContact>& contacts, const Eigen::Vector3d& torque_origin,
                                       double torque_length, const GraspQualityOptions& options);

// Force closure and L1 epsilon of a set of primitive wrenches.
GraspQuality wrench_space_quality(const std::vector<Wrench>& wrenches);

// Both steps for contacts; contact_count filled in.
GraspQuality grasp_quality(const std::vector<GraspContact>& contacts, const Eigen::Vector3d& torque_origin,
                           double torque_length, const GraspQualityOptions& options);

}  // namespace tg
