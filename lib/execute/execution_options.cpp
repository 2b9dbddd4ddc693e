// The one declaration of the executor's options (core/option_list.h):
// command-line name, JSON key, description and checks of each field, and
// the paper preset. execute-grasp registers them from it; check(), to_json()
// and apply_preset() come from it.
#include <cmath>

#include "core/error.h"
#include "core/option_list.h"
#include "execute/grasp_execution.h"

namespace tg {

void declare_options(OptionList& list, ExecutionOptions& o) {
  list.add("--preset", o.preset,
           "default: the executor with its improvements; paper: Sec. IV-B.3 as written (docs/execution.md); "
           "options given explicitly override the preset's")
      .one_of({"default", "paper"});
  list.add("--affordance", o.affordance, "rank of the affordance to execute (0 = best); -1: best valid")
      .require([](double rank) { return rank >= -1.0; }, "a rank >= 0 (or -1: the best valid one)");
  list.add("--fallback", o.fallback,
           "on a sensed failure (never the ground truth's), try the next valid affordances in rank order")
      .flag();
  list.add("--max-attempts", o.max_attempts, "most attempts with --fallback").at_least(1);
  list.add("--skip-infeasible", o.skip_infeasible,
           "pass over affordances with no reachable, planned goal before anything moves (not with --affordance); "
           "the result lists them as skipped");
  list.add("--preview", o.preview,
           "before moving, execute the best N feasible candidates in a simulation of the robot's own model of the "
           "object (the triangulated cloud), --preview-trials times each, and execute first the one that lifts "
           "there most often (not with --affordance); 0: off")
      .non_negative();
  list.add("--preview-density", o.preview_density, "object density the preview's model assumes (kg/m^3)").positive();
  list.add("--preview-friction", o.preview_friction,
           "Coulomb friction between hand and object the preview's model assumes (not the scene's)")
      .non_negative();
  list.add("--preview-trials", o.preview_trials,
           "simulations of each previewed candidate (the seed plus the trial, the model shifted by "
           "--preview-offset along an axis after the first); the candidate lifting in most is executed first, and a "
           "candidate's trials stop once they cannot change that")
      .at_least(1);
  list.add("--preview-offset", o.preview_offset, "m the preview's model is shifted in the trials after the first")
      .non_negative();
  list.add("--preview-jobs", o.preview_jobs,
           "preview trials simulated at once, each in a child process (the result is the same for every value; "
           "1: one after the other in this process)")
      .range(1, 64)
      .not_serialised();
  list.add("--plan-approach", o.plan_approach,
           "plan the approach with OMPL against the cloud (false: the TCP's source runs straight to the goal, as "
           "in the paper)");
  declare_options(list.group("planner"), o.planner);
  declare_options(list.group("collision"), o.collision);
  declare_options(list.group("ik"), o.ik);
  list.add("--align-pinch", o.align_pinch,
           "shift the TCP goal so the hand's pinch point, not the TCP, is on the approach line");
  list.add("--pinch-closure", o.pinch_closure,
           "finger closure at which the pinch point and direction are taken (-1: where the hand spans the grasp's "
           "width)")
      .require([](double closure) { return closure == -1.0 || (closure >= 0.0 && closure <= 1.0); },
               "in [0, 1] (or -1: from the grasp's width)");
  list.add("--pinch-width-margin", o.pinch_width_margin, "m added to the grasp's width for --pinch-closure -1")
      .non_negative();
  list.add("--opposed-targets", o.opposed_targets,
           "put thumb and fingers opposite each other across the grasp centre (false: at the two face centres, as "
           "the paper does)");
  list.add("--swap-thumb", o.swap_thumb,
           "when the grasp's goal fails before the simulation, try the hand turned 180 degrees about the approach "
           "(thumb on the other face)");
  list.add("--swap-before-unturned", o.swap_before_unturned,
           "try the swapped turned pinch before the unswapped paper orientation");
  list.add("--max-roll", o.max_roll,
           "rad: when no goal is usable, also roll the hand about the palm normal up to this (0: never)")
      .range(0.0, EIGEN_PI);
  list.add("--roll-step", o.roll_step, "rad between the tried rolls").positive();
  list.add("--check-path-reachability", o.check_path_reachability, "IK along the planned path too");
  list.add("--path-reachability-step", o.path_reachability_step, "TCP travel between IK checks (m)").positive();
  list.add("--path-continuous", o.path_continuous,
           "a path waypoint counts as reachable only from the previous one's arm configuration, every arm joint "
           "--path-limit-margin inside its limits (false: IK with random restarts on the full range)");
  list.add("--path-limit-margin", o.path_limit_margin, "rad kept from every arm joint's limits along the path")
      .non_negative();
  list.add("--path-speed", o.path_speed, "speed of the attractive source along the path (m/s)").positive();
  list.add("--path-lead", o.path_lead, "largest lead of that source over the TCP (m)").positive();
  list.add("--tcp-max-speed", o.tcp_max_speed, "m/s").positive();
  list.add("--fingertip-max-speed", o.fingertip_max_speed, "m/s").positive();
  list.add("--control-gain", o.control_gain, "gain of the attractive sources").positive();
  list.add("--control-softening", o.control_softening, "softening of the attractive potential (m)").positive();
  list.add("--saturation-force", o.saturation_force, "field force below which the speed falls").positive();
  list.add("--repulsive-gain", o.repulsive_gain, "gain of the repulsive sources at the contacts").non_negative();
  list.add("--tcp-repulsive-range", o.tcp_repulsive_range, "m").non_negative();
  list.add("--fingertip-repulsive-range", o.fingertip_repulsive_range, "m").non_negative();
  list.add("--target-plane-tolerance", o.target_plane_tolerance,
           "repulsive sources this close to a target face plane are deleted (m)")
      .non_negative();
  list.add("--near-distance", o.near_distance, "TCP this close to its goal starts the fingers (m)").positive();
  list.add("--finger-reach-distance", o.finger_reach_distance, "fingertip this close to its target is there (m)")
      .positive();
  list.add("--preshape-time", o.preshape_time, "most time for the fingertips to reach their targets (s)")
      .non_negative();
  list.add("--close-speed", o.close_speed, "finger closure per second while closing").positive();
  list.add("--squeeze-thumb", o.squeeze_thumb,
           "squeeze the thumb by its RCP actuator (false: close its joints until it touches, then fully)");
  list.add("--squeeze-force", o.squeeze_force, "N, force bound of the squeeze (fingertip RCP actuators)").positive();
  list.add("--squeeze-speed", o.squeeze_speed, "m/s, commanded fingertip RCP speed while squeezing").positive();
  list.add("--squeeze-overshoot", o.squeeze_overshoot,
           "m, squeeze aim past a finger's target along the pinch direction")
      .non_negative();
  list.add("--squeeze-fingers", o.squeeze_fingers,
           "squeeze the touching opposing fingers by their RCP actuators too (false: by their joints)");
  list.add("--balance-squeeze", o.balance_squeeze,
           "opposing fingers share the thumb's squeeze force (false: each presses with --squeeze-force)");
  list.add("--axial-squeeze", o.axial_squeeze,
           "a squeezed fingertip presses with its force bound along the direction to its aim only (false: on "
           "each world axis alone, as before 18 Dec 2026)");
  list.add("--reaim-pinch", o.reaim_pinch,
           "once an opposing finger is opened off its face, squeeze along the line from the thumb's target to the "
           "remaining fingers' targets (false: towards all the opposing fingers' targets)");
  list.add("--squeeze-cross-force", o.squeeze_cross_force,
           "N, with --axial-squeeze: force bound across the squeeze direction (0: the squeeze's own bound)")
      .non_negative();
  list.add("--fingertip-stiffness", o.fingertip_stiffness,
           "N/m per contact point: compliant fingertip contacts with the object (0: off, rigid)")
      .non_negative();
  list.add("--fingertip-damping", o.fingertip_damping, "N s/m of the compliant fingertip contacts").non_negative();
  list.add("--off-face-angle", o.off_face_angle,
           "rad: an opposing finger that first touches where the object's normal is farther than this from its "
           "face's is opened and left out (pi: never)")
      .range(0.0, EIGEN_PI, true);
  list.add("--squeeze-from-touch", o.squeeze_from_touch,
           "a squeezed finger aims past where it touched along the pinch direction (false: past its target)");
  list.add("--grasp-depth", o.grasp_depth, "m, TCP moved from the planned goal towards the grasp centre")
      .non_negative();
  list.add("--palm-shift", o.palm_shift, "m, TCP moved from the planned goal along the TCP y axis").finite();
  list.add("--hold-before-release", o.hold_before_release, "s").non_negative();
  list.add("--unload-before-release", o.unload_before_release,
           "during that hold, the TCP gives way to the hand's net push on the object (wrist force sensor)");
  list.add("--unload-gain", o.unload_gain, "m/s of giving way per N of push").non_negative();
  list.add("--unload-max-speed", o.unload_max_speed, "m/s").non_negative();
  list.add("--approach-timeout", o.approach_timeout, "s").positive();
  list.add("--abort-on-approach-collision", o.abort_on_approach_collision,
           "stop with collision_on_approach when a tactile sensor feels the object on the path");
  list.add("--approach-stall-time", o.approach_stall_time,
           "s: stop with approach_blocked when the TCP moves slower than --approach-stall-ratio of its command this "
           "long (0: never)")
      .non_negative();
  list.add("--approach-stall-ratio", o.approach_stall_ratio, "fraction of the commanded TCP speed")
      .range(0.0, 1.0, true, true);
  list.add("--approach-stall-min-speed", o.approach_stall_min_speed, "m/s: slower commands are not judged").positive();
  list.add("--wrist-force-noise", o.wrist_force_noise,
           "N, standard deviation per axis and control step of the modelled wrist force sensor")
      .non_negative();
  list.add("--sensed-min-load", o.sensed_min_load, "N: least vertical wrist load after the lift of a sensed hold")
      .non_negative();
  list.add("--sensed-load-window", o.sensed_load_window, "s over which wrist readings are averaged").positive();
  list.add("--lift-height", o.lift_height, "m (0: no lift)").non_negative();
  list.add("--lift-speed", o.lift_speed, "m/s").positive();
  list.add("--hold-time", o.hold_time, "holding after the lift (s)").non_negative();
  list.add("--lift-ratio", o.lift_ratio, "success: object rise >= ratio * lift height").range(0.0, 1.0, true);
  list.add("--record-trajectory", o.record_trajectory, "object and TCP pose at every control step");
}

void ExecutionOptions::check() const {
  check_declared(*this, "execution options");
  require_input(tcp_repulsive_range > 0.0 || fingertip_repulsive_range > 0.0, "options --tcp-repulsive-range and "
                "--fingertip-repulsive-range", "cannot both be 0 (use --repulsive-gain 0)");
}

Json ExecutionOptions::to_json() const { return declared_to_json(*this); }

namespace {

// Every option in which the default executor departs from Sec. IV-B.3
// (docs/execution.md, "The two presets"), with the paper's value.
Json paper_preset() {
  return {
      {"plan_approach", false},  // potential field control from the start pose
      {"check_path_reachability", false},
      {"align_pinch", false},      // the TCP, not the hand's pinch, at the TCP target
      {"opposed_targets", false},  // thumb and fingers at the face centres
      {"swap_thumb", false},       // the thumb on the smaller face only
      {"max_roll", 0.0},           // no roll about the palm normal
      {"off_face_angle", EIGEN_PI},  // no off-face check
      {"grasp_depth", 0.0},        // the TCP at its target
      {"palm_shift", 0.0},
      {"squeeze_thumb", false},    // close the joints, no squeeze
      {"squeeze_fingers", false},
      {"balance_squeeze", false},
      {"squeeze_from_touch", false},
      {"axial_squeeze", false},
      {"reaim_pinch", false},
      {"skip_infeasible", false},
      {"preview", 0},
      {"unload_before_release", false},
      // The paper ends no approach on a contact (its open thumb, 2.5 cm
      // behind the TCP, brushes the thumb face on the way in); a saturated
      // TCP actuator still ends it.
      {"abort_on_approach_collision", false},
  };
}

}  // namespace

std::vector<std::string> apply_preset(ExecutionOptions& options, const std::string& preset,
                                      const std::function<bool(const std::string&)>& given) {
  require_input(preset == "default" || preset == "paper", "option --preset",
                "must be one of default, paper, got " + preset);
  options.preset = preset;
  if (preset == "default") return {};
  OptionList list("execution options");
  declare_options(list, options);
  return list.apply_preset(paper_preset(), given);
}

}  // namespace tg
