#pragma once
// Grasp planning beyond the paper (issue 16): antipodal affordances on
// curved surfaces (grasp/antipodal.h) beside the planar face pairs (on by
// default), the grasp quality of the planned finger contacts as a fifth
// filter (grasp/quality.h; off by default), and the ranking key. Preset
// "paper" switches all of them off: plan_grasps alone, the paper's Sec. IV-B.
//
// Quality of an affordance's grasp: for each planned finger target (thumb,
// index, middle, and ring / pinkie when present) the cloud points within
// contact_radius give the contact: their mean position and normalised mean
// normal; a finger with no point near its target gives no contact. Torques
// about the cloud centroid, divided by the cloud's bounding radius (largest
// distance of a point from the centroid). The fifth filter is
//   0 without force closure, else 1 + min(epsilon / k_epsilon, 0.1),
// added to the score; valid when all five accept (score >= 5).
//
// Ranking: "score" sorts by decreasing score (planar pairs before antipodal
// ones of equal score); "quality" puts the valid affordances first by
// decreasing epsilon, then by score; "mass_centre" by increasing lever arm
// of the weight at the estimated centre of mass about the grasp's pinch axis
// (grasp/mass_centre.h; every planned grasp beyond the paper records it),
// then by score. The order of the document is the order in which
// execute-grasp tries the affordances.

#include <string>

#include "core/cloud.h"
#include "core/json_io.h"
#include "grasp/antipodal.h"
#include "grasp/grasp.h"
#include "grasp/quality.h"
#include "hand/hand_profile.h"

namespace tg {

struct GraspPlanningOptions {
  // Antipodal patch pairs beside the planar face pairs.
  bool antipodal = true;
  // The fifth filter: force closure and epsilon at the planned contacts.
  // Off by default: on explored clouds of dev seeds it did not raise the
  // lifted rate (docs/planning.md).
  bool quality = false;
  // "score", "quality" (needs quality on) or "mass_centre". Score by default:
  // on explored clouds of dev seeds neither other key raised the lifted rate
  // (docs/planning.md).
  std::string rank_by = "score";
  // Normalisation k_epsilon of the fifth filter.
  double k_epsilon = 1.0;
  GraspQualityOptions quality_options;
  AntipodalOptions antipodal_options;
  // Threads evaluating the face pairs (plan_grasps); the result is the same
  // for every count, so it is not part of to_json().
  int threads = 1;

  // The paper's pipeline: every mechanism off.
  static GraspPlanningOptions paper();
  bool beyond_paper() const { return antipodal || quality || rank_by != "score"; }
  // Throws InputError naming the option and `source`.
  void check(const std::string& source) const;
  Json to_json() const;
};

class OptionList;
// The one declaration of the options above (grasp_options.cpp).
void declare_options(OptionList& list, GraspPlanningOptions& options);

// Fifth filter of the header comment.
double quality_filter(const GraspQuality& quality, double k_epsilon);

// The contacts at the grasp's planned finger targets (header comment).
std::vector<GraspContact> contacts_at_targets(const OrientedCloud& cloud, const Grasp& grasp, double contact_radius);

// plan_grasps on the faces, then the mechanisms of `options` on the cloud
// (with normals) the faces were extracted from; `planning` records options.
GraspSet plan_grasps_on_cloud(const FaceSet& faces, const OrientedCloud& cloud, const GraspFilterParameters& filters,
                              const GraspGeometryParameters& geometry, const GraspPlanningOptions& options);

// The planning stages in one call, as the pipeline runs them with default
// parameters (extract-faces, then filter-grasps with the hand's filters and
// geometry): the robot's own look at a cloud during exploration (the
// adaptive budget of simulate-explore). The cloud must have normals.
GraspSet plan_grasps_from_cloud(const OrientedCloud& cloud, const HandProfile& hand,
                                const FaceExtractionOptions& faces = {}, const GraspPlanningOptions& options = {});

}  // namespace tg
