#pragma once
// The explorer (paper Sec. IV-A): the dynamic-potential-field controller that
// drives the five fingertip RCPs and the TCP over the unknown object in the
// simulation and records the contacts as an oriented point set.
//
// Each control step:
//   1. the reconfiguration observer takes the measured speeds (net
//      displacement over the last speed_window steps) and decides the mode
//      (explore, small or large reconfiguration);
//   2. explore / small: every RCP gets v = bounded_velocity(F(p)) from the
//      field (attractive sources inverted in a small reconfiguration); an RCP
//      whose sensor touched the object in the last step moves tangentially
//      (the field force's component into the surface is dropped before the
//      speed bound: it slides at full speed); at a repeated stall the
//      attractive sources nearest the TCP and fingertips are deleted (the
//      trap's unreachable goals); while no sensor touches, the palm turns to face the
//      centre of the rough estimate;
//      large: the robot is driven back to its initial configuration by joint
//      motors;
//   3. the simulation advances one control step;
//   4. contacts: one sensed contact of each sensor in the step
//      (representative_contacts) goes to the recorder (none within
//      min_spacing of the cloud) with the sensor's orientation there, each
//      one added gets a repulsive source (and eight charges when isolated);
//   5. attractive sources reached by an RCP without contact are deleted;
//   6. every gap_interval steps: gap sources from the triangulation.
//
// The explorer knows the object only through the ObjectEstimate; the true
// mesh goes to the simulation's collision and nowhere else.
//
// Out of reach: when no contact has been made and no attractive source has
// been deleted for unreachable_budget control steps in a row, the object is
// declared out of reach and the run ends early with an empty cloud (status
// "unreachable"); with contacts the run always goes on to `steps`.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/json_io.h"
#include "core/mesh.h"
#include "explore/contact_recorder.h"
#include "explore/estimate.h"
#include "explore/exploration_field.h"
#include "explore/potential_field.h"
#include "explore/reconfiguration.h"
#include "cloud_geometry/triangulation.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "sim/simulation.h"

namespace tg {

// Which sensor orientation a contact's normal is averaged from.
enum class NormalSource : std::uint8_t {
  surface,  // outward normal of the touched part of the sensor shape (explore/sensor_normal.h)
  pad,      // the sensor's pad normal from the hand profile (the paper's flat pads)
};
// "surface", "pad"; and back (nullopt for another name).
const char* normal_source_name(NormalSource source);
std::optional<NormalSource> normal_source_from_name(const std::string& name);

struct ExplorerOptions {
  // Control steps of the exploration (the paper's 2000 of 40 ms).
  int steps = 2000;
  // Adaptive budget (exploration that serves the grasp, issue 16): when
  // max_steps > steps and the caller gives a cloud test (explore_object's
  // `enough`), the test runs on the cloud after `steps` and every
  // check_interval steps after it, and the run goes on to at most max_steps
  // until the test passes. The first `steps` steps are the fixed-budget run
  // exactly; result.cloud_at_steps is its cloud. 0: exactly `steps`.
  int max_steps = 0;
  int check_interval = 250;
  // Speed bound of a fingertip RCP (m/s).
  double fingertip_max_speed = 0.05;
  // Speed bound of the TCP (m/s).
  double tcp_max_speed = 0.04;
  // Field magnitude below which an RCP slows down linearly (near an
  // equilibrium); in the units of attractive_gain / m^2.
  double saturation_force = 10.0;
  // eta and rho_0 of the repulsive sources as the fingertips feel them.
  double fingertip_repulsive_gain = 2e-4;
  double fingertip_repulsive_range = 0.015;
  // eta and rho_0 as the TCP feels them: a longer reach keeps the palm about
  // a finger's length off the explored surface.
  double tcp_repulsive_gain = 2e-3;
  double tcp_repulsive_range = 0.06;
  // The TCP feels the attractive sources scaled by this (0 = only repulsion).
  double tcp_attractive_weight = 1.0;
  // The TCP is also pulled by the mean of the fingertips' field forces,
  // scaled by this (0 = not at all).
  double tcp_fingertip_weight = 0.0;
  // The TCP's motion is made tangential to the surface each touching
  // fingertip feels too (the hand would otherwise press that finger in).
  bool tcp_tangential_to_fingertips = true;
  // The TCP's contact constraints (its own and its touching fingertips')
  // act on the field force before the speed bound: held by a contact, it
  // slides along the surface at up to tcp_max_speed in the direction of the
  // field's tangential part (false: the bound first, then the constraint,
  // which leaves v_max |F_t| / |F|).
  bool tcp_slides = true;
  // The same for a touching fingertip RCP.
  bool fingertips_slide = true;
  // A touching fingertip also moves away from the surface at this speed
  // (m/s), so it slides instead of pressing into the object.
  double contact_lift_speed = 0.0;
  // Turn the palm to face the centre of the rough estimate.
  bool palm_faces_estimate = true;
  // ... also while a sensor touches the object (false: only on the way to it;
  // in contact the palm's orientation is left to the contacts and the RCPs).
  bool palm_faces_estimate_in_contact = false;
  // At a repeated stall (one within the observer's escape_distance of the
  // previous stall: the small reconfiguration in between did not free the
  // robot), this many live attractive sources nearest to the TCP are
  // deleted: the goals the hand stalls in front of are out of its reach from
  // there (on the receiver: grid sources 3 cm under the palm while the thumb
  // stands on the handle 9 cm below it), and left alive they pull it back
  // into the same trap after every reconfiguration. An extension of the
  // paper's rule (a source goes when its surroundings are reached); 0: none.
  int trap_deletions_tcp = 5;
  // ... and this many nearest to each fingertip RCP (on the receiver those
  // hold the curled fingers above the handle: inside it or under it). 0:
  // none (mean coverage about the same with the 2009 improvements on, but
  // lower with them off: docs/exploration.md).
  int trap_deletions_fingertip = 3;
  // The sensor orientation averaged into contact normals.
  NormalSource normal_source = NormalSource::surface;
  // The observer's speeds are net displacements over this many control
  // steps, divided by their duration.
  int speed_window = 25;
  // Control steps between two entries of the log's per-interval counts.
  int log_interval = 100;
  // Without any contact and without deleting an attractive source for this
  // many control steps in a row, the object is out of reach.
  int unreachable_budget = 400;

  PotentialFieldOptions field;
  SourcePlacementOptions placement;
  ContactRecorderOptions contacts;
  ReconfigurationOptions reconfiguration;
  TriangulationOptions triangulation;
  // The simulation; exploration asks for 8 contact points per touching geom
  // pair instead of the simulation's 3: with 3, a capsule lying on the
  // object's triangles sinks in by millimetres, which moves the sensed
  // contacts off the surface and tilts their sensor normals (measured in
  // docs/exploration.md).
  SimulationOptions simulation = exploration_simulation_options();

  // The simulation options exploration starts from.
  static SimulationOptions exploration_simulation_options();

  // Throws InputError naming the bad field (and checks the nested options).
  void check() const;
  Json to_json() const;
};

class OptionList;
// The one declaration of the options above and of the options it holds
// (explorer_options.cpp); simulate-explore registers them from it.
void declare_options(OptionList& list, ExplorerOptions& options);

// Counts at one control step (the log's "intervals").
struct ExplorationCounts {
  std::uint32_t step = 0;                              // control steps done
  std::size_t contacts = 0;                            // points of the cloud
  std::size_t sensed = 0;                              // sensed contacts handed to the recorder
  std::array<std::size_t, kSensorCount> contacts_per_sensor{};
  std::array<std::size_t, kSourceOriginCount> live{};     // live sources by origin
  std::array<std::size_t, kSourceOriginCount> added{};    // ever added, by origin
  std::array<std::size_t, kSourceOriginCount> deleted{};  // ever deleted, by origin
  std::size_t small_reconfigurations = 0;
  std::size_t large_reconfigurations = 0;
};

// How an exploration ended (the log's "status").
enum class ExplorationStatus : std::uint8_t {
  completed,    // ran all steps
  unreachable,  // ended early, empty cloud: the object is out of reach
};
// "completed", "unreachable".
const char* exploration_status_name(ExplorationStatus status);

// One look of the adaptive budget at the cloud (the log's "budget").
struct BudgetCheck {
  std::uint32_t step = 0;    // control steps done when the test ran
  std::size_t count = 0;     // what the test counted (simulate-explore: valid affordances)
  bool enough = false;
};

struct ExplorationResult {
  ExplorationStatus status = ExplorationStatus::completed;
  std::string message;                                 // why, for unreachable
  OrientedCloud cloud;
  // The cloud after options.steps (the fixed budget); equal to `cloud` when
  // the run did not go beyond it.
  OrientedCloud cloud_at_steps;
  std::vector<BudgetCheck> budget_checks;              // in step order; empty without the adaptive budget
  ObjectEstimate estimate;
  std::vector<ExplorationCounts> intervals;            // every log_interval steps, and the last step
  std::vector<ReconfigurationEvent> reconfigurations;
  std::vector<GapUpdate> gap_updates;
  std::vector<RefillUpdate> refills;                   // in step order; empty when the field never ran dry
  std::uint32_t steps_done = 0;
  double simulated_time = 0.0;                         // s
  double wall_time = 0.0;                              // s (not deterministic)
  // Physics steps the simulation's watchdog caught and its re-solve from rest
  // saved (Simulation::recoveries()); the run went on.
  long physics_recoveries = 0;
  std::size_t max_live_attractive = 0;
  std::size_t max_live_repulsive = 0;
};

// Called after every control step with the counts so far and the simulation
// in its state after the step (progress display, snapshots, traces).
using ExplorationProgress = std::function<void(const ExplorationCounts&, const Simulation&)>;

// The adaptive budget's test of the cloud so far: how many of what the
// caller needs it has (simulate-explore: valid grasp affordances of the
// default planner) and whether that is enough to stop. It sees only the
// cloud, what the robot itself sensed.
struct CloudVerdict {
  std::size_t count = 0;
  bool enough = false;
};
using CloudTest = std::function<CloudVerdict(const OrientedCloud&)>;

// One contact per sensor: among the sensor's contacts of the last physics
// step in which it touched, the medoid (least summed distance to the others).
// ODE's capsule-trimesh collider reports a touching capsule as pairs of
// points at the ends of its axis segment clipped by each triangle, and on a
// curved object some of them lie millimetres off the surface (measured on
// the bunny: points 4-8 mm outside the mesh in the same physics step as
// points on it within 0.1 mm); the medoid is where most of them agree. Same
// bunny trajectory, every third control step: mean distance to the mesh
// 0.16 mm (medoid) vs 0.30 mm (the step's last contact, used before),
// beyond 2 mm 0.5 % vs 2.7 % (docs/exploration.md).
// Unset for a sensor without contacts.
std::array<std::optional<TactileContact>, kSensorCount> representative_contacts(
    const std::vector<TactileContact>& contacts);

// Runs the exploration of `scene` in a new simulation. `object_mesh_M` is
// the object as the simulation collides it (object frame); the controller
// sees only `estimate`. Throws WorkError when the simulation diverges.
ExplorationResult explore_object(const Scene& scene, const RobotModel& robot, const TriangleMesh& object_mesh_M,
                                 const ObjectEstimate& estimate, const ExplorerOptions& options,
                                 const ExplorationProgress& progress = {}, const CloudTest& enough = {});

// The "explore-log" document, version 1 (docs/formats/explore-log.md).
// `resolved_options`: the tool's options as given; `scene_json`: the scene
// with its defaults filled in.
Json explore_log_to_json(const ExplorationResult& result, const ExplorerOptions& options,
                         const Json& resolved_options, const Json& scene_json);

}  // namespace tg
