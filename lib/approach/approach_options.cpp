// The one declaration of the approach planner's and the collision checker's
// options (core/option_list.h): command-line name, JSON key, description and
// checks of each field; check() and to_json() come from it.
#include "core/option_list.h"
#include "approach/approach_planner.h"
#include "approach/collision_checker.h"

namespace tg {

void declare_options(OptionList& list, PlannerOptions& o) {
  list.add("--planner", o.planner,
           "OMPL planner: rrtconnect, rrt, rrtstar, informedrrtstar, prm, prmstar, lazyprm, bitstar, kpiece, "
           "bkpiece, est, sbl")
      .one_of(planner_names());
  list.add("--plan-time", "time_limit", o.time_limit, "planning time bound (s)").range(0.0, 3600.0, true);
  list.add("--optimize", o.optimize,
           "asymptotically optimal planners use the whole --plan-time instead of stopping at the first path")
      .flag();
  list.add("--bounds-padding", o.bounds_padding, "planning box around start and goal (m)").non_negative();
  list.add("--rotation-weight", o.rotation_weight, "m per rad in the SE(3) metric").positive();
  list.add("--motion-resolution", o.motion_resolution, "largest step between checked states").greater_than(1e-5);
  list.add("", "range", o.range, "the planner's extension length (0: OMPL's default)").non_negative();
  list.add("--simplify-rounds", o.simplify_rounds, "path simplification rounds (0 = none)").range(0, 1000);
}

void PlannerOptions::check() const { check_declared(*this, "planner options"); }
Json PlannerOptions::to_json() const { return declared_to_json(*this); }

void declare_options(OptionList& list, CollisionCheckOptions& o) {
  list.add("--safety-margin", o.safety_margin, "smallest hand-to-cloud distance (m)").non_negative();
  list.add("--inside-test", o.inside_test, "refuse poses inside the cloud by its normals");
  list.add("--inside-neighbours", o.inside_neighbours, "neighbours voting in the inside test").range(1, 64);
  list.add("", "inside_range", o.inside_range, "points farther from the cloud are outside (m)").positive();
  list.add("", "check_ground", o.check_ground, "keep the hand above the ground plane");
  list.add("", "ground_height", o.ground_height, "height of the ground plane (m)").finite();
  list.add("", "surface_spacing", o.surface_spacing, "sample spacing of a triangulated surface (m)").at_least(1e-4);
}

void CollisionCheckOptions::check() const { check_declared(*this, "collision options"); }
Json CollisionCheckOptions::to_json() const { return declared_to_json(*this); }

}  // namespace tg
