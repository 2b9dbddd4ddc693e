#pragma once
// The ODE world of touchgrasp (paper Sec. III, V; docs/robot.md): the robot
// from its URDF + hand profile, the object from the scene, gravity and
// Coulomb friction, a control step of `steps_per_control_step` (10) physics
// steps. Controllers (exploration, grasp execution) talk to it only through
// ControlCommand and the queries below.
//
// Virtual Model Control: a commanded RCP velocity is realised by an ODE
// linear motor between the RCP's link and the world, whose force is bounded
// (SimulationOptions::fingertip_max_force / tcp_max_force); the palm's
// orientation by an angular motor. The joint angles follow from the
// constrained rigid-body solve: joint stops hold, joint friction (a
// zero-velocity hinge motor with the URDF's friction as force bound) shares
// the load along the serial chains, contacts stop the links. No IK.
//
// Tactile sensing: only contacts between a sensor geometry (the collision
// element `<sensor>_sensor` of a sensor link) and the object are sensed,
// through the scene's TactileSensorModel (scene/scene.h, docs/robot.md): a
// contact point of the physics is projected onto the sensor's own shape (the
// pressed point of the pad; the object's mesh is never consulted), snapped to
// its taxel, disturbed by the model's noise; it is reported only when the
// normal force of its contact joint in the step's solve reaches the
// activation threshold and it is not dropped. The reading of a physics step
// is final after that step's solve. A contact reports the sensor, the
// position, the sensor surface's outward normal there and the sensor's pad
// normal (no force). With TactileSensorModel::ideal the old exact contacts:
// the nearest point of the touched object triangle, every contact sensed.
//
// The linear motor drives the centre of mass of the RCP's rigid body; the
// robot description must put that centre of mass at the RCP (docs/robot.md,
// checked for the bundled robot by tests/robot).
//
// Typical use (exploration):
//   tg::RobotModel robot = tg::RobotModel::load(scene.robot.hand_profile);
//   tg::Simulation sim(scene, robot, tg::SimulationOptions{});
//   for (int i = 0; i < 2000; ++i) {
//     tg::ControlCommand command;
//     command.rcp_velocity_W[int(tg::Rcp::index)] = v;   // m/s
//     sim.step_control(command);
//     for (const tg::TactileContact& c : sim.contacts()) ...
//   }
//
// Determinism: same scene, options and commands give identical trajectories
// (bit for bit on one build). ODE's constraint reordering draws from ODE's
// global random state; every Simulation saves and restores its own copy of
// it, so several simulations in one process (on one thread) do not disturb
// each other. A Simulation is not thread safe; ODE's collision library is
// used from the constructing thread only.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/json_io.h"
#include "core/mesh.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "sim/control_command.h"
#include "sim/tactile_contact.h"

namespace tg {

// How the object takes part in the physics.
enum class ObjectMode {
  fixed,    // a static trimesh (exploration: "fixated floating above the ground")
  fixture,  // a dynamic body held in place by a fixed joint, the virtual
            // fixture, until release_fixture() (grasp execution)
};

struct SimulationOptions {
  ObjectMode object_mode = ObjectMode::fixed;

  // --- virtual actuators (Virtual Model Control) ---
  double fingertip_max_force = 2.0;    // N: force bound of a fingertip RCP's linear motor
  double tcp_max_force = 20.0;         // N: force bound of the TCP's linear motor
  double palm_max_torque = 8.0;        // Nm: torque bound of the palm's angular motor
  double palm_orientation_gain = 4.0;  // 1/s: commanded palm angular velocity = gain * orientation error
  double max_palm_angular_speed = 1.5; // rad/s: bound of that angular velocity
  // Direct joint control (fingers opened/closed, ControlCommand::joint_targets):
  // joint speed = gain * (target - angle), bounded by the URDF's <limit velocity>,
  // with the URDF's <limit effort> as torque bound.
  double joint_position_gain = 8.0;    // 1/s

  // --- robot dynamics ---
  // True: every robot link is exempt from gravity (an ideal gravity-compensating
  // arm and hand controller); the object still falls. False: gravity acts on
  // the robot, and only joint friction and the virtual actuators hold it.
  bool robot_gravity_compensation = true;
  // Rotor inertia a joint drive reflects onto its link (kg m^2), added about
  // each joint axis; it also conditions the light fingers against the arm in
  // the iterative solve (a finger link alone has ~1e-6 kg m^2).
  double joint_armature = 2e-5;
  // Inertia (kg m^2) added about every axis of each finger body (not the
  // palm): conditions ODE's iterative solve, in which a 20 g finger link
  // (4e-6 kg m^2 about its centre of mass) against the kilogram arm lets the
  // hinges twist and the stops be overrun by 0.1 rad (docs/robot.md).
  double finger_inertia = 3e-5;
  // Inertia (kg m^2) added about every axis of each arm body (not the hand).
  // It matters for the two 0.2 kg wrist links only (8.8e-5 kg m^2 in the
  // URDF, 3.9e-4 with it: 0.2 kg at a 4 cm radius, a wrist housing with its
  // drives): between the 0.8 kg forearm and the hand they let the wrist
  // hinges twist off their axes by up to 0.13 rad; with it 0.03 rad
  // (docs/robot.md, "Joint stops"). The heavier links gain < 3 %.
  double arm_inertia = 3e-4;
  // A joint never turns faster than this factor times its URDF <limit
  // velocity>: its motor brakes it (with the URDF effort) beyond that.
  double joint_speed_limit_factor = 2.0;
  double joint_stop_erp = 0.8;         // ERP of the hinge stops (how fast a violated stop is corrected)
  double joint_stop_cfm = 1e-7;        // CFM of the hinge stops (their softness)

  // --- contacts ---
  int max_contacts_per_geom_pair = 3;  // contact points ODE generates per touching geom pair
  double contact_erp = 0.3;            // ERP of contacts (penetration correction per step)
  double contact_cfm = 1e-5;           // CFM of contacts (soft contacts for a stable solve)
  double contact_surface_layer = 0.0005;        // m: penetration allowed without correction
  double contact_max_correcting_speed = 0.5;    // m/s: bound of the penetration correction
  // Compliant fingertips (the paper's rubber fingertips, Sec. VI): a contact
  // of a fingertip sensor link with the object is a spring-damper of this
  // stiffness (N/m per contact point) and damping (N s/m), ODE's soft_erp =
  // h k / (h k + c) and soft_cfm = 1 / (h k + c) at time step h. The pad
  // yields under the squeeze instead of the rigid contact's solver jitter.
  // Stiffness 0: off, fingertips touch like every other contact
  // (contact_erp, contact_cfm). Not recorded by to_json(): execution records
  // it in its own options (ExecutionOptions::fingertip_stiffness).
  double fingertip_contact_stiffness = 0.0;
  double fingertip_contact_damping = 0.0;
  // Print the object's mass warnings (a mesh that is not closed gets its
  // convex hull's mass) on stderr. Not recorded by to_json(). false for the
  // executor's preview, whose object is the robot's own open model.
  bool report_mass_warnings = true;
  bool hand_self_collision = true;     // hand links collide with each other (never adjacent links)
  bool ground = true;                  // a ground plane at z = 0 collides with robot and object

  // --- solver ---
  int solver_iterations = 40;          // dWorldQuickStep iterations
  double solver_over_relaxation = 1.3; // SOR factor of dWorldQuickStep
  // Warm start of the hinges' five bilateral rows: this fraction of their
  // last constraint force is applied as a force pair before the step, so the
  // solver only finds the change (QuickStep itself starts from zero). The
  // stops, motors and contacts are one-sided or bounded and start from zero.
  double hinge_warm_start = 1.0;
  // Joint stops hit during a step: ODE engages a stop only once a joint has
  // passed it, one step too late (a finger at 16 rad/s overran by 0.064 rad).
  // When a joint ends a step more than stop_resolve_threshold beyond a stop
  // it was inside of at the start, the step is solved again from the same
  // state with the joint driven to arrive at the stop (half the threshold
  // past it, so that ODE's stop takes over; its hinge's motor, torque bound
  // stop_impact_max_torque). When a joint already past its stop is pushed
  // more than stop_resolve_threshold deeper, or a driven joint still ends
  // beyond, the step is solved again with stop_resolve_iterations. At most
  // stop_resolves re-solves per step (0: ODE's stops alone).
  int stop_resolves = 3;
  double stop_resolve_threshold = 0.002;  // rad
  int stop_resolve_iterations = 160;      // dWorldQuickStep iterations of a re-solve
  double stop_impact_max_torque = 100.0;  // Nm

  // --- stability watchdog (checked after every physics step) ---
  double max_linear_speed = 5.0;       // m/s: any body faster means the run diverged
  double max_angular_speed = 100.0;    // rad/s

  // --- object collision geometry ---
  // Object meshes with more triangles than this are collided as a simplified
  // copy (lib/object_mesh's edge collapse); 0 keeps the original. The
  // simplification's distance to the original is reported by
  // object_simplification_error(). Collision with a trimesh costs per
  // triangle near the link: the hand on the 75k-triangle bunny runs at 10-11x
  // real time, on its 10k copy at 24-26x (docs/robot.md, "Speed"). Every
  // bundled object but the bunny has fewer triangles and is collided as it is.
  int max_object_triangles = 10000;

  // Throws InputError naming the option when a value is out of range.
  void check() const;
  Json to_json() const;
};

class OptionList;
// The one declaration of the options above (simulation_options.cpp).
void declare_options(OptionList& list, SimulationOptions& options);

// Pose of the palm: the TCP frame.
struct PalmPose {
  Eigen::Vector3d p_W;              // TCP position
  Eigen::Quaterniond orientation_W; // TCP frame
  Eigen::Vector3d normal_W;         // outward palm normal (palm_normal_in_tcp rotated)
};

struct SimModel;
struct SimData;

class Simulation {
 public:
  // Builds the world: the robot at its initial configuration (from the hand
  // profile), the object mesh from scene.object (scaled, posed), gravity and
  // friction from scene.physics. The simulation keeps its own copy of the
  // scene, the robot model and the options (robot() returns that copy).
  // InputError for an unreadable mesh, bad options, a robot link that moves
  // but has no mass, (fixture mode) a mesh that encloses no volume, or an
  // object that intersects or encloses a robot geometry at the initial
  // configuration ("<scene>: the object intersects the robot at its initial
  // configuration (link palm; object ...)").
  Simulation(const Scene& scene, const RobotModel& robot, const SimulationOptions& options);
  // Same with the object mesh given (in the object frame, before scale and pose).
  Simulation(const Scene& scene, const RobotModel& robot, const TriangleMesh& object_mesh,
             const SimulationOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Advances one control step (steps_per_control_step physics steps) under
  // `command` and records the contacts. After every physics step the state
  // must be finite and speeds bounded (the watchdog); a step that fails it is
  // solved once more from the state before it with the robot at rest and
  // stop_resolve_iterations (counted by recoveries()); when that fails too,
  // throws WorkError("simulation diverged at step N: ...") (the simulation
  // is unusable afterwards).
  void step_control(const ControlCommand& command);
  // Physics steps the watchdog caught and the re-solve from rest saved.
  long recoveries() const;

  // Teleports the robot to its initial configuration at rest (no physics in
  // between), e.g. to start a new run. A physical return (the paper's large
  // reconfiguration) is ControlCommand::joint_targets = initial_configuration().
  void reset_to_initial_configuration();
  // Teleports the robot to q at rest; use for tests and set-ups only.
  void set_configuration(const Eigen::VectorXd& q);

  // --- time ---
  double time() const;                 // simulated seconds since the start
  long control_step_index() const;     // control steps done
  long physics_step_index() const;     // physics steps done
  double control_period() const;       // s per control step

  // --- robot state ---
  Eigen::Vector3d rcp_position_W(Rcp rcp) const;
  Eigen::Vector3d rcp_velocity_W(Rcp rcp) const;
  Eigen::VectorXd joint_angles() const;       // DoF order (rad)
  Eigen::VectorXd joint_velocities() const;   // rad/s
  PalmPose palm_pose() const;
  Eigen::Vector3d sensor_center_W(Sensor sensor) const;
  Eigen::Vector3d sensor_normal_W(Sensor sensor) const;
  // World pose of every link (RobotModel::links() order).
  std::vector<Eigen::Isometry3d> link_poses_W() const;
  const Eigen::VectorXd& initial_configuration() const;
  const Eigen::Isometry3d& base_pose_W() const;

  // --- touch ---
  // Sensed contacts of the last control step, in the order ODE produced them.
  const std::vector<TactileContact>& contacts() const;
  // Whether the sensor sensed a contact in the last physics step.
  bool in_contact(Sensor sensor) const;
  // Every robot-object contact of the last control step.
  const std::vector<RobotObjectContact>& robot_object_contacts() const;
  // Robot geometry touching anything but the object (ground, other links) in
  // the last control step: number of contact points.
  int other_contact_count() const;

  // --- object ---
  ObjectMode object_mode() const;
  Eigen::Isometry3d object_pose_W() const;    // pose of the mesh frame
  Eigen::Vector3d object_velocity_W() const;  // of its centre of mass; zero when fixed
  bool fixture_active() const;
  // Removes the virtual fixture (fixture mode only; once).
  void release_fixture();
  // The object mesh as collided, in world coordinates (the simplified copy
  // when one is used).
  TriangleMesh object_mesh_W() const;
  // Largest distance of a simplified-copy vertex to the original mesh (m); 0
  // without simplification.
  double object_simplification_error() const;

  const RobotModel& robot() const;
  const Scene& scene() const;
  const SimulationOptions& options() const;

 private:
  // The world as built, and its state (sim/sim_world.h). data_ is declared
  // first so that it outlives the model: ODE's joints point into it.
  std::unique_ptr<SimData> data_;
  std::unique_ptr<const SimModel> model_;
};

}  // namespace tg
