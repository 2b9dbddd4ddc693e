// The one declaration of the grasp planner's options (core/option_list.h):
// command-line name, JSON key (the flat keys of the grasps document's
// "planning" block), description and checks; filter-grasps registers them
// from it.
#include "core/option_list.h"
#include "grasp/antipodal.h"
#include "grasp/planner.h"
#include "grasp/quality.h"

namespace tg {

void declare_options(OptionList& list, GraspQualityOptions& o) {
  list.add("--friction", o.friction, "friction coefficient mu").non_negative();
  list.add("--cone-edges", o.cone_edges, "edges m of each friction cone").at_least(3);
  list.add("--torsional-friction", o.torsional_friction,
           "soft-finger torsion per unit normal force (m); 0: hard point contacts")
      .non_negative();
  list.add("--contact-radius", o.contact_radius,
           "cloud points within this distance (m) of a finger target give its contact")
      .positive();
}

void declare_options(OptionList& list, AntipodalOptions& o) {
  list.add("--patch-radius", o.patch_radius, "radius of an antipodal patch (m)").positive();
  list.add("--seed-spacing", o.seed_spacing, "distance between patch seeds (m)").positive();
  list.add("--patch-normal-angle", o.normal_angle,
           "largest angle of a member normal from the patch's smoothed normal (rad)")
      .range(0.0, 3.14159265358979323846 / 2, true);
  list.add("--patch-min-points", o.min_points, "fewest points of a patch").at_least(3);
  list.add("--patch-a-min", o.a_min, "smallest patch and patch intersection area of antipodal pairs (m^2)")
      .non_negative();
  list.add("--max-antipodal", o.max_affordances, "most antipodal affordances kept").non_negative();
}

void declare_options(OptionList& list, GraspPlanningOptions& o) {
  // On the command line as on/off/preset and with --preset (filter-grasps).
  list.add("", "antipodal", o.antipodal, "antipodal patch pairs beside the planar face pairs");
  list.add("", "quality", o.quality, "the fifth filter: force closure and epsilon");
  list.add("", "rank_by", o.rank_by, "ranking key").one_of({"score", "quality", "mass_centre"});
  list.add("--k-epsilon", o.k_epsilon, "normalisation of the fifth filter").positive();
  declare_options(list, o.quality_options);
  declare_options(list, o.antipodal_options);
  list.add("--threads", o.threads, "threads evaluating the pairs; the output is the same for every count")
      .range(1, 64)
      .not_serialised();
}

}  // namespace tg
