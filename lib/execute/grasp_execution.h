#pragma once
// Grasp execution on the simulation (Sec. IV-B.3, docs/execution.md): pick
// the best valid affordance (or a named one), check that the arm reaches its
// TCP pose (numerical IK), plan the hand's approach with OMPL against the
// contact cloud, follow the path with the potential field, close the
// fingers until their sensors touch, release the virtual fixture, lift, hold,
// and judge the outcome twice: from what the robot senses (the sensed
// verdict, which alone decides a fallback) and from the object's true motion
// (the ground-truth verdict, for evaluation only).
//
// How an attempt ends, and the text of each outcome: execute/execution_outcome.h.
// The result types: execute/execution_result.h; the sensed verdict:
// execute/sensed_verdict.h.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/json_io.h"
#include "execute/execution_outcome.h"
#include "execute/execution_result.h"
#include "execute/sensed_verdict.h"
#include "grasp/grasp.h"
#include "approach/approach_planner.h"
#include "approach/collision_checker.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace tg {

struct ExecutionOptions {
  // "default" (these defaults) or "paper" (Sec. IV-B.3 as written,
  // apply_preset): recorded with the result.
  std::string preset = "default";

  // --- choice of the affordance ---
  // Rank (0 = best) of the affordance to execute in the grasps file; -1 for
  // the best valid one. A named affordance must be valid.
  int affordance = -1;
  // When an attempt fails by the sensed verdict (never by the ground-truth
  // one), try the next valid affordances in rank order.
  bool fallback = false;
  // Most attempts with fallback (the first included).
  int max_attempts = 5;
  // Pass over an affordance none of whose goal variants is feasible (IK at
  // the goal, a collision-free planned approach, IK along it), before
  // anything moves, instead of counting it as a failed attempt: the best
  // candidate is then the best-ranked one the arm can execute. What the
  // robot needs for it is its kinematics and its own cloud. Not with an
  // explicit --affordance. false (the paper): the best-ranked one is tried
  // whatever its goal.
  bool skip_infeasible = true;
  // Preview in the robot's own model (issue 16): before anything moves, the
  // best `preview` candidates the arm can execute are executed in a
  // simulation whose object is the robot's model of it, the triangulated
  // contact cloud (triangulate's surface, cloud_geometry/triangulation.h) at
  // preview_density, held and released as the real one, preview_trials
  // times each; the one that lifts there most often is executed first, the
  // others keep their order. Only the cloud and the robot's own models
  // enter it. Not with an explicit --affordance. 0: off (the paper).
  int preview = 3;
  double preview_density = 500.0;        // kg/m^3, the object density the robot assumes
  // Coulomb mu between hand and object the robot assumes (the planner's
  // --friction); the scene's own friction is the world's, which the robot
  // does not know.
  double preview_friction = 0.5;
  // Trials per candidate in the preview. A hold that lifts in one
  // simulation may slip in another that differs only in the solver's
  // constraint order or by a millimetre of where the surface is, and the
  // real object is neither the model nor its one simulation: trial 0 is the
  // model as sensed, trial t > 0 draws another solver order (the seed plus
  // t) and shifts the model by preview_offset along one of the six axis
  // directions in turn. The candidate that lifts in the most trials (the
  // better-ranked among equals) is executed first; one that lifts in all
  // ends the preview, and a candidate's trials stop once it can no longer
  // lift in more than the best before it (they could not change the
  // choice). 1: the first that lifts once (docs/execution.md §21).
  int preview_trials = 3;
  double preview_offset = 0.002;  // m, the model's shift in trials after the first
  // Preview trials of a candidate simulated at the same time, each in a
  // child process (ODE's collision data is process-wide, so not threads):
  // a trial is the same simulation wherever it runs, and trials the
  // preview turns out not to need are dropped, so the result does not
  // depend on it. 1: every trial in this process, one after the other.
  int preview_jobs = 1;

  // --- reachability (numerical IK, robot/kinematics.h) ---
  IkOptions ik;
  // Also solve the IK along the planned path, warm-started from the previous
  // waypoint, every path_reachability_step of TCP travel.
  bool check_path_reachability = true;
  double path_reachability_step = 0.03;  // m
  // The path as the arm's controller follows it (docs/execution.md §25): it
  // moves the joints continuously and stalls where one reaches its limit, so
  // a waypoint counts as reached only from the previous waypoint's
  // configuration (no random restarts onto another branch of the arm) and
  // with every arm joint path_limit_margin inside its limits. false: the IK
  // of each waypoint with restarts, on the full range.
  bool path_continuous = true;
  double path_limit_margin = 0.05;  // rad

  // --- the TCP goal ---
  // Shift the TCP goal in the palm plane so that the hand's pinch point
  // (pinch_offset_in_tcp at pinch_closure) lies on the grasp's approach line
  // instead of the TCP (execute/hand_model.h explains why); false keeps the
  // paper's TCP target exactly.
  bool align_pinch = true;
  // The closure at which the pinch is taken; -1: the closure at which the
  // thumb RCP is the grasp's width plus pinch_width_margin from the fingers'
  // middle (execute/hand_model.h, closure_for_width), i.e. where the hand
  // would touch both faces.
  double pinch_closure = -1.0;
  // m added to the grasp's width for that (the RCPs lie on the pads, so 0
  // is a touch of both faces; more takes the pinch of a wider hand).
  double pinch_width_margin = 0.0;
  // true: thumb and fingers are put opposite each other across the grasp
  // centre (opposed_targets, execute/hand_model.h) instead of at the two
  // face centres as the paper does, which lie apart along the faces when
  // the faces are offset (a diagonal pinch).
  bool opposed_targets = true;
  // Which face of the pair gets the thumb is the executor's choice: when the
  // grasp's own goal (thumb on the smaller face) fails before the simulation
  // (unreachable at the goal or along the path, goal or start in collision,
  // no path), try the hand turned 180 degrees about the approach, thumb on
  // the other face (thumb_swapped, execute/hand_model.h).
  bool swap_thumb = true;
  // Order of the goal variants with align_pinch: false tries the unswapped
  // turned pinch, the unswapped paper orientation, then both swapped; true
  // tries both turned pinches (unswapped, swapped) before either paper
  // orientation (the turned pinch holds better, docs/execution.md §6).
  bool swap_before_unturned = false;
  // When none of those goals is usable, each is tried rolled about the palm
  // normal by +-roll_step, +-2 roll_step, ... up to max_roll (smallest rolls
  // first): the arm reaches the hand's roll about the approach only in
  // bands, and the goals above miss them by 5-12 mm (docs/execution.md §7).
  // A roll r puts thumb and fingers about width / 2 * sin(r) beside their
  // targets. 0: no rolls.
  double max_roll = 0.175;               // rad (10 degrees)
  double roll_step = 0.0873;             // rad (5 degrees)

  // --- planning ---
  // Plan the hand's approach with OMPL against the cloud (the open hand at
  // the goal must clear it by the safety margin); false (the paper): the
  // TCP's attractive source moves straight from the start to the goal, the
  // repulsive sources at the contacts the only avoidance.
  bool plan_approach = true;
  CollisionCheckOptions collision;
  PlannerOptions planner;

  // Compliant fingertips (SimulationOptions::fingertip_contact_stiffness):
  // N/m per contact point and N s/m of a fingertip's contact with the object
  // in the execution simulation; stiffness 0 = off, rigid contacts
  // (docs/execution.md §15).
  double fingertip_stiffness = 0.0;
  double fingertip_damping = 0.0;

  // --- controller (potential field, Sec. IV-B.3) ---
  double control_gain = 1.0;             // k_a of every attractive source
  double control_softening = 0.02;       // m, eps of the attractive potential
  double saturation_force = 600.0;       // below this |F| the commanded speed falls linearly
  double path_speed = 0.08;              // m/s, speed of the attractive source along the path
  double path_lead = 0.03;               // m, largest lead of the source over the TCP
  double tcp_max_speed = 0.12;           // m/s
  double fingertip_max_speed = 0.05;     // m/s
  double repulsive_gain = 1e-5;          // eta of the repulsive sources (the cloud's points)
  double tcp_repulsive_range = 0.02;     // m, rho_0 for the TCP
  double fingertip_repulsive_range = 0.01;  // m, rho_0 for the fingertips
  double target_plane_tolerance = 0.01;  // m: repulsive sources this close to a target face plane are deleted
  double near_distance = 0.01;           // m: TCP this close to its goal starts the fingers' approach
  double finger_reach_distance = 0.015;  // m: a fingertip this close to its target is there
  double preshape_time = 2.0;            // s: most time the fingertips get to reach their targets
  double close_speed = 0.6;              // closure per second (0 open .. 1 closed) while closing
  // The squeeze (docs/execution.md §4): from `close` on, the thumb is not
  // joint-driven but its RCP's virtual actuator drives it at squeeze_speed
  // towards a point squeeze_overshoot past its target, towards the fingers'
  // face, so that it presses with its force bound squeeze_force (the
  // simulation's fingertip_max_force for this attempt) against the fingers.
  // Joint torque alone gives the FRH-4 thumb only 1-2 N in the pinch
  // posture, far less than index and middle push. false (the paper): the
  // thumb closes by its joints like the other fingers, until it touches,
  // then fully.
  bool squeeze_thumb = true;
  double squeeze_force = 14.0;           // N, fingertip RCP force bound in the execution simulation
  // m/s, commanded fingertip RCP speed while squeezing. It must exceed the
  // jitter of the held object (2-4 cm/s measured on the sphere), or a
  // fingertip that loses its push cannot catch up: on 8 clouds sampled from
  // the sphere 0.05 lifted it in 1 run, 0.2 in 4 (docs/execution.md §6).
  double squeeze_speed = 0.2;
  double squeeze_overshoot = 0.02;       // m past a squeezing finger's target along the pinch direction
  // Once an opposing finger (index, middle, ring, pinkie) touches, squeeze it
  // too by its RCP actuator, towards a point squeeze_overshoot past its
  // target towards the thumb's face, so that every contact force acts along
  // the pinch axis (docs/execution.md §5: with joint-driven fingers the
  // contacts sat 2-3 cm nearer the palm than the thumb's and the released
  // box turned); false: driven fully closed by their joints.
  bool squeeze_fingers = true;
  // Each squeezed opposing finger presses with squeeze_force divided by the
  // number of opposing fingers, so that together they push as hard as the
  // thumb and the released object is not pushed towards the thumb (the
  // sphere, docs/execution.md §6); false: every finger with squeeze_force.
  bool balance_squeeze = true;
  // true: a squeezed fingertip's actuator presses with its force bound
  // along the direction to its aim only, and follows the command across it
  // with the bound squeeze_cross_force (N; 0: the axial bound). false: the
  // bound acts on each world axis alone (lib/sim), so that a blocked
  // fingertip pushes along the diagonal of the axes it is commanded along,
  // with up to sqrt(3) times the bound, and thumb and fingers do not
  // cancel unless their directions share the same axes. On the
  // development split the best candidate lifts 61 of 108 runs instead of
  // 56, and 53 of those lifts hold with at least 7 of 8 solver seeds
  // instead of 41 (docs/execution.md §24).
  bool axial_squeeze = true;
  double squeeze_cross_force = 0.0;
  // true: a squeezed finger aims squeeze_overshoot along the pinch
  // direction past where its RCP touched instead of past its target. A
  // finger that touched 1.4 cm beside its target (index on the explored
  // bunny) otherwise pushes the object sideways, and the fixture takes that
  // until the release; with it the thumb outpushes the fingers instead, and
  // on 16 measured clouds one run fewer lifts (docs/execution.md §7), so it
  // is off by default.
  bool squeeze_from_touch = false;
  // true: once an opposing finger is opened off its face, the squeeze is
  // aimed along the line from the thumb's target to the centre of the
  // targets of the opposing fingers left in the grasp, so that the thumb
  // and the finger left push along one line. false: the thumb keeps
  // pushing towards the centre of all the opposing fingers' targets, half
  // the finger spacing beside the one finger left, and the two forces make
  // a couple (14 N x 1.1 cm) that the fixture takes until the release. On
  // the development split the best candidate lifts 69 of 108 runs instead
  // of 66 (+4 / -1, within the intervals; docs/execution.md §26).
  bool reaim_pinch = true;
  // An opposing finger whose sensor first touches where the object's normal
  // (from the sensor's orientation) is more than this from its face's
  // outward normal is opened and left out of the squeeze (rad; pi: never).
  double off_face_angle = 1.0;
  // After the approach, the TCP moves from the planned goal by grasp_depth
  // along -approach (deeper, towards the grasp centre) and by palm_shift
  // along the TCP y axis, so that the contacts meet the faces near the
  // object's centre of mass; the planner's goal (checked against the cloud
  // with the safety margin) is the unshifted one. 3.5 cm (1.5 cm before):
  // on the development split the best candidate lifts 46 of 108 runs
  // instead of 16 (docs/execution.md §16); the hand then holds the object
  // nearer its middle, with the thumb closed onto its joint stops in half
  // of the holds (a rigid jaw against the fingers' bounded push), the palm
  // rarely touching (2 of 68 holds).
  double grasp_depth = 0.035;            // m
  double palm_shift = -0.015;            // m, along the TCP frame's y axis
  double hold_before_release = 0.5;      // s of holding, fingers closed, before the fixture goes
  // During that hold the TCP gives way to the hand's net push on the object
  // (the sum of the contact forces: a wrist force-torque sensor), at
  // unload_gain m/s per N up to unload_max_speed, so that the fixture does
  // not hand a push over to the grasp at the release (docs/execution.md §11).
  bool unload_before_release = false;
  double unload_gain = 0.004;            // m/s per N
  double unload_max_speed = 0.02;        // m/s
  double approach_timeout = 30.0;        // s for the approach along the path
  // End the approach when a tactile sensor feels the object (contacts of
  // links without a sensor are not felt, and do not end it).
  bool abort_on_approach_collision = true;
  // End the approach (approach_blocked) when the TCP's virtual actuator
  // saturates: while commanded at least approach_stall_min_speed, the TCP
  // moves along the command at less than approach_stall_ratio of it for
  // approach_stall_time (s; 0: never). The robot knows both speeds (the
  // command, and the joint velocities through its kinematics).
  double approach_stall_time = 0.5;      // s
  double approach_stall_ratio = 0.2;
  double approach_stall_min_speed = 0.02;  // m/s

  // --- the sensed verdict (judge_sensed_hold) ---
  // The modelled wrist force sensor between arm and hand: the sum of the
  // forces the hand's links exert on the object (the hand's own weight
  // compensated, tared before the approach), plus white noise of this
  // standard deviation per control step and axis (N). A carried object
  // reads its weight upwards.
  double wrist_force_noise = 0.05;       // N
  // Least vertical load (N) the wrist must carry after the lift for a
  // sensed hold: clearly above the averaged noise, below any object's
  // weight (the robot does not know the weight).
  double sensed_min_load = 0.3;
  // s over which the wrist readings are averaged (before the release, at
  // the end of the lifted hold).
  double sensed_load_window = 0.4;

  // --- lift and judgement ---
  double lift_height = 0.10;             // m; 0 = no lift
  double lift_speed = 0.05;              // m/s
  double hold_time = 2.0;                // s of holding after the lift
  // End the lift or the lifted hold (the verdict: slipped) once no link of
  // the robot has touched the object for end_when_dropped_after seconds. Set
  // for the preview's simulations, whose only use is lifted or not; the
  // real attempt runs its lift and hold to the end.
  bool end_when_dropped = false;
  double end_when_dropped_after = 0.2;   // s
  double lift_ratio = 0.8;               // success: object rise >= lift_ratio * lift_height

  // --- output ---
  bool record_trajectory = true;         // object and TCP pose at every control step
  // Called after every control step of every simulated attempt (each
  // attempt simulates from step 0 again), e.g. to record poses for view-run.
  std::function<void(const Simulation&)> control_step_observer;

  void check() const;  // InputError naming the bad option
  Json to_json() const;
};

// Sets the options of `preset` ("default": leaves them; "paper": the paper's
// executor, Sec. IV-B.3: TCP and fingertips at the grasp's targets, the
// thumb at the smaller face's centre, no pinch alignment, no thumb swap, no
// roll, no off-face check, no grasp depth or palm shift, every finger closed
// by its joints until it touches, then fully) except the options for which
// `given(key)` is true (keys as in ExecutionOptions::to_json). Returns the
// keys it set. InputError for an unknown preset.
std::vector<std::string> apply_preset(ExecutionOptions& options, const std::string& preset,
                                      const std::function<bool(const std::string&)>& given);

class OptionList;
// The one declaration of the options above (execution_options.cpp):
// command-line names, keys, descriptions, checks; execute-grasp registers
// them from it.
void declare_options(OptionList& list, ExecutionOptions& options);

// Inputs:
//   scene    the scene (object, robot base, physics)
//   robot    the robot model of scene.robot
//   cloud    the contact cloud: the only knowledge of the object the planner gets
//   grasps   the affordances, sorted by score (filter-grasps)
// The true object mesh enters only the simulation (scene.object.mesh).
ExecutionResult execute_grasp(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud,
                              const GraspSet& grasps, const ExecutionOptions& options);

// One attempt on one affordance (the building block of execute_grasp, for
// tests). `object_mesh`: the object simulated instead of the scene's (in the
// scene object's frame), for the preview; null: the scene's.
Attempt execute_affordance(const Scene& scene, const RobotModel& robot, const OrientedCloud& cloud,
                           const Grasp& grasp, const ExecutionOptions& options,
                           const TriangleMesh* object_mesh = nullptr);

// The scene of the preview's model: the robot and the physics of `scene`,
// the object at the world origin (its mesh, the triangulated cloud, is in
// the world frame already) with the assumed density and friction instead of
// the true object's.
Scene model_scene(const Scene& scene, double density, double friction);

// The `result` document, version 1 (docs/formats/result.md). Wall-clock
// timings are written only when with_timings is true, so that a run can be
// compared byte for byte with another. `inputs` and `tool_options` are
// written as given.
Json result_to_json(const ExecutionResult& result, const ExecutionOptions& options, const Json& inputs,
                    const Json& tool_options, bool with_timings);

}  // namespace tg
