// Physical-property tests of the simulation on small fixtures (issue: "What
// it must show"), plus the API's bookkeeping.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/random.h"
#include "robot/kinematics.h"
#include "scene/scene.h"
#include "sim/object_mass.h"
#include "sim/simulation.h"
#include "sim/snapshot.h"
#include "object_mesh/mesh_distance.h"

#include "support/bundled_robot.h"
#include "support/data_path.h"

namespace tg {
namespace {

using testing::bundled_robot;
using testing::data_path;


const TriangleMesh& sphere_mesh() {
  static const TriangleMesh mesh = read_mesh(data_path("objects/sphere.off"));
  return mesh;
}

double sphere_radius() {
  Eigen::Vector3d low, high;
  bounding_box(sphere_mesh(), low, high);
  return (high - low).maxCoeff() / 2;
}

// The bundled sphere scene with the sphere at `centre`, scaled by `scale`.
Scene sphere_scene(const Eigen::Vector3d& centre, double scale = 1.0) {
  Scene scene = read_scene(data_path("scenes/sphere.json"));
  scene.object.position = centre;
  scene.object.scale = scale;
  return scene;
}

// A sphere far away from the robot: free space.
Scene free_space() { return sphere_scene(Eigen::Vector3d(2.0, 2.0, 2.0)); }

double max_limit_violation(const Eigen::VectorXd& q) {
  const Eigen::VectorXd below = bundled_robot().lower_limits() - q;
  const Eigen::VectorXd above = q - bundled_robot().upper_limits();
  return std::max({0.0, below.maxCoeff(), above.maxCoeff()});
}

// How far no joint may pass its stop (rad), over every physics step; stated
// in docs/robot.md (worst over push seeds 1-8 and random seeds 11, 1, 2, 3:
// 0.012 rad).
constexpr double kStopTolerance = 0.02;

// The scene with one physics step per control step, so that a test sees
// every physics step: the trajectory is the same as with 10 (a command
// applies to each of its physics steps alike), stepped 10 times per command.
Scene per_physics_step(Scene scene) {
  scene.physics.steps_per_control_step = 1;
  return scene;
}
constexpr int kPhysicsStepsPerCommand = 10;

// Steps one control period under `command` and returns the worst stop
// violation over its physics steps.
double step_and_measure_stops(Simulation& sim, const ControlCommand& command) {
  double worst = 0.0;
  for (int k = 0; k < kPhysicsStepsPerCommand; ++k) {
    sim.step_control(command);
    worst = std::max(worst, max_limit_violation(sim.joint_angles()));
  }
  return worst;
}

// Largest angle (rad) between a hinge's axis in the parent and in the child
// link, over all joints: how far the solver lets the hinges twist.
double max_axis_misalignment(const Simulation& sim) {
  const std::vector<Eigen::Isometry3d> X_WL = sim.link_poses_W();
  double worst = 0.0;
  for (int dof = 0; dof < bundled_robot().dof_count(); ++dof) {
    const RobotJoint& joint = bundled_robot().dof_joint(dof);
    const Eigen::Vector3d in_parent = (X_WL[joint.parent_link] * joint.X_PJ).linear() * joint.axis_J;
    const Eigen::Vector3d in_child = X_WL[joint.child_link].linear() * joint.axis_J;
    worst = std::max(worst, std::acos(std::clamp(in_parent.dot(in_child), -1.0, 1.0)));
  }
  return worst;
}

// Random bounded commands as a controller might give them: RCP velocities
// up to 0.15 m/s, palm angular velocities up to 1 rad/s, fingers opened or
// closed past their limits, now and then a drive back to the initial configuration.
ControlCommand random_command(Random& random, const Eigen::Vector3d& towards, const Simulation& sim) {
  ControlCommand command;
  for (int r = 0; r < kRcpCount; ++r) {
    if (random.uniform() < 0.7) {
      // Biased toward the object so that contacts happen.
      const Eigen::Vector3d to_object = (towards - sim.rcp_position_W(static_cast<Rcp>(r))).normalized();
      command.rcp_velocity_W[r] = 0.15 * random.uniform() * (0.5 * random.unit_vector() + 0.5 * to_object);
    }
  }
  const double palm = random.uniform();
  if (palm < 0.3) command.palm_angular_velocity_W = random.uniform() * random.unit_vector();
  if (palm > 0.7) {
    command.palm_orientation_W = Eigen::Quaterniond(Eigen::AngleAxisd(random.uniform(-1.0, 1.0), random.unit_vector())) *
                                 sim.palm_pose().orientation_W;
  }
  for (int f = 0; f < kFingerCount; ++f) {
    if (random.uniform() < 0.3) {
      command.finger_joint_targets[f] = finger_targets(bundled_robot(), finger_sensor(f), random.uniform(-0.5, 1.5));
    }
  }
  if (random.uniform() < 0.02) command.joint_targets = bundled_robot().initial_configuration();
  return command;
}

TEST(SimulationTest, StartsAtTheInitialConfiguration) {
  Simulation sim(free_space(), bundled_robot(), SimulationOptions{});
  EXPECT_LT((sim.joint_angles() - bundled_robot().initial_configuration()).cwiseAbs().maxCoeff(), 1e-9);
  const std::vector<Eigen::Isometry3d> X_WL = link_poses(bundled_robot(), sim.base_pose_W(), bundled_robot().initial_configuration());
  for (int r = 0; r < kRcpCount; ++r) {
    EXPECT_LT((sim.rcp_position_W(static_cast<Rcp>(r)) - rcp_position(bundled_robot(), X_WL, static_cast<Rcp>(r))).norm(), 1e-9);
  }
  EXPECT_EQ(sim.time(), 0.0);
  EXPECT_EQ(sim.control_step_index(), 0);
  EXPECT_DOUBLE_EQ(sim.control_period(), 0.04);
  // Teleporting reads back: ODE's hinge angles follow the URDF's sign and zero.
  Eigen::VectorXd q = bundled_robot().initial_configuration();
  q[bundled_robot().find_dof("elbow")] = 1.0;
  q[bundled_robot().find_dof("wrist_roll")] = -0.5;
  q[bundled_robot().find_dof("thumb_mcp")] = 0.7;
  sim.set_configuration(q);
  EXPECT_LT((sim.joint_angles() - q).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(SimulationTest, HoldsStillWithoutCommands) {
  Simulation sim(free_space(), bundled_robot(), SimulationOptions{});
  for (int i = 0; i < 100; ++i) sim.step_control(ControlCommand{});
  EXPECT_LT((sim.joint_angles() - bundled_robot().initial_configuration()).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(sim.control_step_index(), 100);
  EXPECT_EQ(sim.physics_step_index(), 1000);
  EXPECT_NEAR(sim.time(), 4.0, 1e-12);
}

// Mean velocity of an RCP over 0.4 s after 0.2 s of settling.
Eigen::Vector3d measured_velocity(Simulation& sim, Rcp rcp, const ControlCommand& command) {
  for (int i = 0; i < 5; ++i) sim.step_control(command);
  const Eigen::Vector3d start = sim.rcp_position_W(rcp);
  for (int i = 0; i < 10; ++i) sim.step_control(command);
  return (sim.rcp_position_W(rcp) - start) / (10 * sim.control_period());
}

TEST(SimulationTest, FingertipTracksFiveCentimetresPerSecondInFreeSpace) {
  for (const Sensor finger : {Sensor::index, Sensor::middle, Sensor::ring, Sensor::pinkie, Sensor::thumb}) {
    Simulation sim(free_space(), bundled_robot(), SimulationOptions{});
    // A direction the finger can move on its own (an arm-free motion): the
    // fingertip's path when its last joint flexes, taken anew every control
    // step (a fixed straight line would need the arm to give way, which its
    // 2 Nm joint friction does not against a 2 N fingertip actuator).
    const RobotJoint& last = bundled_robot().dof_joint(bundled_robot().finger(finger).dofs.back());
    double along = 0.0;
    int measured = 0;
    for (int i = 0; i < 15; ++i) {
      const Eigen::Isometry3d X_WC = sim.link_poses_W()[last.child_link];
      const Eigen::Vector3d start = sim.rcp_position_W(fingertip_rcp(finger));
      const Eigen::Vector3d direction = (X_WC.linear() * last.axis_J).cross(start - X_WC.translation()).normalized();
      ControlCommand command;
      command.rcp_velocity_W[static_cast<int>(finger)] = 0.05 * direction;
      sim.step_control(command);
      if (i < 5) continue;  // 0.2 s of settling
      const Eigen::Vector3d v = (sim.rcp_position_W(fingertip_rcp(finger)) - start) / sim.control_period();
      EXPECT_NEAR(v.dot(direction), 0.05, 0.005) << sensor_name(finger) << " control step " << i << ": " << v.transpose();
      EXPECT_LT((v - v.dot(direction) * direction).norm(), 0.005) << sensor_name(finger) << " control step " << i;
      along += v.dot(direction);
      ++measured;
    }
    RecordProperty(std::string(sensor_name(finger)) + "_speed_along_command", std::to_string(along / measured));
  }
}

TEST(SimulationTest, TcpTracksItsVelocityAndThePalmItsOrientation) {
  Simulation sim(free_space(), bundled_robot(), SimulationOptions{});
  const Eigen::Quaterniond start = sim.palm_pose().orientation_W;
  ControlCommand command;
  command.rcp_velocity_W[static_cast<int>(Rcp::tcp)] = Eigen::Vector3d(0.05, 0.0, -0.02);
  command.palm_orientation_W = start;
  const Eigen::Vector3d v = measured_velocity(sim, Rcp::tcp, command);
  EXPECT_LT((v - Eigen::Vector3d(0.05, 0.0, -0.02)).norm(), 0.005) << v.transpose();
  EXPECT_LT(sim.palm_pose().orientation_W.angularDistance(start), 0.02);

  // Turning to a new orientation.
  const Eigen::Quaterniond target = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY())) * start;
  ControlCommand turn;
  turn.palm_orientation_W = target;
  turn.rcp_velocity_W[static_cast<int>(Rcp::tcp)] = Eigen::Vector3d::Zero();
  for (int i = 0; i < 50; ++i) sim.step_control(turn);
  EXPECT_LT(sim.palm_pose().orientation_W.angularDistance(target), 0.03);
  EXPECT_NEAR(sim.palm_pose().normal_W.norm(), 1.0, 1e-9);
}

TEST(SimulationTest, DirectJointControlOpensAndClosesFingers) {
  // Without hand self-collision: closed, the index and the thumb press on
  // each other (10-20 contact points) and stop 0.06-0.09 rad short of their
  // targets, now that their hinges hold (they used to slide past each other
  // with the hinges twisted by 0.02 rad).
  SimulationOptions options;
  options.hand_self_collision = false;
  Simulation sim(free_space(), bundled_robot(), options);
  ControlCommand close;
  for (int f = 0; f < kFingerCount; ++f) close.finger_joint_targets[f] = finger_targets(bundled_robot(), finger_sensor(f), 1.0);
  // It overrides an RCP velocity of the same finger.
  close.rcp_velocity_W[static_cast<int>(Rcp::index)] = Eigen::Vector3d(0.0, 0.0, 0.1);
  for (int i = 0; i < 50; ++i) sim.step_control(close);
  const Eigen::VectorXd closed = bundled_robot().with_fingers(bundled_robot().initial_configuration(), 1.0);
  for (int f = 0; f < kFingerCount; ++f) {
    for (const int dof : bundled_robot().finger(finger_sensor(f)).dofs) {
      EXPECT_NEAR(sim.joint_angles()[dof], closed[dof], 0.05) << bundled_robot().dof_joint(dof).name;
    }
  }
  // Controller-free return to the initial configuration (large reconfiguration).
  ControlCommand home;
  home.joint_targets = sim.initial_configuration();
  for (int i = 0; i < 75; ++i) sim.step_control(home);
  EXPECT_LT((sim.joint_angles() - sim.initial_configuration()).cwiseAbs().maxCoeff(), 0.02);
}

TEST(SimulationTest, NoJointPassesItsStop) {
  // Every command pushes hard into the limits: RCPs at 0.5 m/s, fingers
  // driven far beyond their ranges, the palm turned at speed.
  for (const int seed : {7, 1, 2}) {
    Simulation sim(per_physics_step(sphere_scene(Eigen::Vector3d(0.40, 0.0, 0.20))), bundled_robot(), SimulationOptions{});
    Random random(seed);
    double worst = 0.0;
    double twist = 0.0;
    for (int i = 0; i < 750; ++i) {
      ControlCommand command;
      const Eigen::Vector3d push = random.unit_vector();
      for (int r = 0; r < kRcpCount; ++r) command.rcp_velocity_W[r] = 0.5 * (i % 50 < 25 ? push : random.unit_vector());
      command.palm_angular_velocity_W = 1.5 * random.unit_vector();
      if (i % 100 >= 50) {
        for (int f = 0; f < kFingerCount; ++f) {
          command.finger_joint_targets[f] = finger_targets(bundled_robot(), finger_sensor(f), i % 2 ? 3.0 : -2.0);
        }
      }
      if (i % 150 == 149) {
        Eigen::VectorXd beyond = bundled_robot().upper_limits().array() + 1.0;
        command.joint_targets = beyond;
      }
      worst = std::max(worst, step_and_measure_stops(sim, command));
      twist = std::max(twist, max_axis_misalignment(sim));
    }
    RecordProperty("worst_stop_violation_seed_" + std::to_string(seed), std::to_string(worst));
    RecordProperty("worst_axis_misalignment_seed_" + std::to_string(seed), std::to_string(twist));
    EXPECT_LT(worst, kStopTolerance) << "seed " << seed << ": worst " << worst;
    // The hinges stay on their axes (docs/robot.md: up to 0.47 rad before the
    // warm start and the wrist inertia; worst over seeds 1-8 now 0.03).
    EXPECT_LT(twist, 0.06) << "seed " << seed;
  }
}

struct PressResult {
  int contacts = 0;
  double max_distance = 0.0;      // of a contact from the true surface (m)
  double max_angle = 0.0;         // between the reported pad normal and the surface's inward normal (rad)
  double max_from_pad = 0.0;      // of a contact from the sensor's pad centre at that moment (m)
  int other_sensors = 0;          // contacts reported by other sensors
  // Contact forces on the object through the pressing link (sum over the
  // contacts of the last physics step), and the largest angle of a single
  // contact's force to the surface's inward normal there (rad).
  Eigen::Vector3d last_force_on_object = Eigen::Vector3d::Zero();
  double max_force_angle = 0.0;
  int forces = 0;
};

// Presses `sensor` along its pad normal onto a sphere placed 3 mm in front
// of the pad, for 5 control steps after the first touch. Fingertips get the
// sphere at half size (r 2 cm): the 4 cm one in front of the ring finger
// would overlap the middle finger at the start, which the simulation refuses.
TactileSensorModel ideal_sensing() {
  TactileSensorModel model;
  model.ideal = true;
  return model;
}

// The sensor model without noise or dropout (taxels and threshold as default).
TactileSensorModel noiseless_sensing() {
  TactileSensorModel model;
  model.position_noise = 0.0;
  model.orientation_noise_deg = 0.0;
  model.dropout = 0.0;
  return model;
}

// push_along_command: the RCP's actuator bounded along its commanded
// direction only (ControlCommand::rcp_push_axis_W).
PressResult press_onto_sphere(Sensor sensor, std::optional<double> max_force = std::nullopt,
                              const TactileSensorModel& model = ideal_sensing(), bool push_along_command = false) {
  Simulation probe(free_space(), bundled_robot(), SimulationOptions{});
  const Eigen::Vector3d pad = probe.sensor_center_W(sensor);
  const Eigen::Vector3d normal = probe.sensor_normal_W(sensor);
  const double scale = sensor == Sensor::palm ? 1.0 : 0.5;
  const Eigen::Vector3d centre = pad + normal * (scale * sphere_radius() + 0.003);
  Scene scene = sphere_scene(centre, scale);
  scene.sensor_model = model;
  Simulation sim(scene, bundled_robot(), SimulationOptions{});
  const MeshDistance surface(sim.object_mesh_W());
  ControlCommand command;
  command.rcp_velocity_W[static_cast<int>(rcp_at(sensor))] = 0.05 * normal;
  if (sensor == Sensor::palm) command.palm_orientation_W = sim.palm_pose().orientation_W;
  if (max_force) command.rcp_max_force[static_cast<int>(rcp_at(sensor))] = *max_force;
  if (push_along_command) command.rcp_push_axis_W[static_cast<int>(rcp_at(sensor))] = normal;
  PressResult result;
  int first = -1;
  for (int i = 0; i < 40 && (first < 0 || i <= first + 5); ++i) {
    sim.step_control(command);
    for (const TactileContact& contact : sim.contacts()) {
      if (contact.sensor != sensor) {
        ++result.other_sensors;
        continue;
      }
      if (first < 0) first = i;
      ++result.contacts;
      const ClosestPoint closest = surface.closest(contact.p_W);
      result.max_distance = std::max(result.max_distance, closest.distance);
      result.max_from_pad = std::max(result.max_from_pad, (contact.p_W - sim.sensor_center_W(sensor)).norm());
      const Eigen::Vector3d outward = (contact.p_W - centre).normalized();
      result.max_angle = std::max(result.max_angle, std::acos(std::clamp(-contact.pad_normal_W.dot(outward), -1.0, 1.0)));
      EXPECT_NEAR(contact.pad_normal_W.norm(), 1.0, 1e-9);
      EXPECT_GT(contact.physics_step, 0);
      EXPECT_LE(contact.physics_step, sim.physics_step_index());
    }
    result.last_force_on_object.setZero();
    for (const RobotObjectContact& contact : sim.robot_object_contacts()) {
      // Contacts that carry (almost) nothing have no meaningful direction.
      if (contact.physics_step != sim.physics_step_index() - 1 || contact.force_on_object_W.norm() < 0.05) continue;
      const Eigen::Vector3d inward = (centre - contact.p_W).normalized();
      const double cosine = contact.force_on_object_W.normalized().dot(inward);
      result.max_force_angle = std::max(result.max_force_angle, std::acos(std::clamp(cosine, -1.0, 1.0)));
      result.last_force_on_object += contact.force_on_object_W;
      ++result.forces;
    }
  }
  return result;
}

// Ideal sensing (the ablation's exact contacts).
TEST(SimulationTest, FingertipContactsLieOnTheSurfaceWithThePadNormal) {
  for (const Sensor finger : {Sensor::thumb, Sensor::index, Sensor::middle, Sensor::ring, Sensor::pinkie}) {
    const PressResult result = press_onto_sphere(finger);
    RecordProperty(std::string(sensor_name(finger)) + "_max_distance_mm", std::to_string(1000 * result.max_distance));
    RecordProperty(std::string(sensor_name(finger)) + "_max_angle_deg", std::to_string(result.max_angle * 180 / M_PI));
    RecordProperty(std::string(sensor_name(finger)) + "_max_from_pad_mm", std::to_string(1000 * result.max_from_pad));
    EXPECT_GT(result.contacts, 0) << sensor_name(finger);
    // Where the pad touches (with ideal sensing the reported point is on the
    // surface by construction, lib/sim moves it there; this checks it is the pad's).
    EXPECT_LT(result.max_from_pad, 0.005) << sensor_name(finger);
    EXPECT_LT(result.max_distance, 0.001) << sensor_name(finger);
    EXPECT_LT(result.max_angle, 10.0 * M_PI / 180) << sensor_name(finger);
  }
}

// The contact force readout: a fingertip pressed onto the sphere pushes it
// into the surface (each contact carrying at least 0.05 N of the 2 N push),
// inside the friction pyramid around the true normal (mu = 0.5, ODE's
// Approx1: |tangential| up to mu sqrt(2) times the normal force).
TEST(SimulationTest, ContactForcesPushIntoTheSurfaceWithinTheFrictionPyramid) {
  const double pyramid = std::atan(0.5 * std::sqrt(2.0));
  for (const Sensor finger : {Sensor::thumb, Sensor::index, Sensor::middle, Sensor::ring, Sensor::pinkie}) {
    const PressResult result = press_onto_sphere(finger);
    RecordProperty(std::string(sensor_name(finger)) + "_max_force_angle_deg", std::to_string(result.max_force_angle * 180 / M_PI));
    EXPECT_GT(result.forces, 0) << sensor_name(finger);
    EXPECT_LT(result.max_force_angle, pyramid) << sensor_name(finger);
  }
}

// A command's force bound replaces the default one: a blocked fingertip
// pushes harder with a larger bound, never beyond the bound on each motor axis.
TEST(SimulationTest, CommandedForceBoundLimitsThePush) {
  const PressResult weak = press_onto_sphere(Sensor::index, 0.5);
  const PressResult strong = press_onto_sphere(Sensor::index, 4.0);
  ASSERT_GT(weak.forces, 0);
  ASSERT_GT(strong.forces, 0);
  RecordProperty("weak_push_N", std::to_string(weak.last_force_on_object.norm()));
  RecordProperty("strong_push_N", std::to_string(strong.last_force_on_object.norm()));
  EXPECT_GT(strong.last_force_on_object.norm(), 3.0 * weak.last_force_on_object.norm());
  EXPECT_LT(weak.last_force_on_object.norm(), 0.5 * std::sqrt(3.0) + 0.3);  // + the finger joints' share
}

// With a push axis the bound acts along the commanded direction: the
// fingertip pushes the sphere with at most the bound (plus the finger joints'
// share), not with up to sqrt(3) times it along the diagonal of the world
// axes the command has a share in, and along the command.
TEST(SimulationTest, APushAxisBoundsTheForceAlongTheCommand) {
  const double bound = 2.0;
  const PressResult per_axis = press_onto_sphere(Sensor::index, bound);
  const PressResult along = press_onto_sphere(Sensor::index, bound, ideal_sensing(), true);
  ASSERT_GT(per_axis.forces, 0);
  ASSERT_GT(along.forces, 0);
  const Eigen::Vector3d normal = Simulation(free_space(), bundled_robot(), SimulationOptions{}).sensor_normal_W(Sensor::index);
  RecordProperty("per_axis_push_N", std::to_string(per_axis.last_force_on_object.norm()));
  RecordProperty("along_push_N", std::to_string(along.last_force_on_object.norm()));
  const auto angle_to_command = [&normal](const Eigen::Vector3d& force) {
    return std::acos(std::clamp(force.normalized().dot(normal), -1.0, 1.0));
  };
  RecordProperty("per_axis_angle_deg", std::to_string(angle_to_command(per_axis.last_force_on_object) * 180 / M_PI));
  RecordProperty("along_angle_deg", std::to_string(angle_to_command(along.last_force_on_object) * 180 / M_PI));
  EXPECT_LT(along.last_force_on_object.norm(), bound + 0.3);  // + the finger joints' share, as above
  EXPECT_GT(per_axis.last_force_on_object.norm(), along.last_force_on_object.norm());
  EXPECT_LT(angle_to_command(along.last_force_on_object), 10.0 * M_PI / 180);
  EXPECT_LT(angle_to_command(along.last_force_on_object), angle_to_command(per_axis.last_force_on_object));
}

TEST(SimulationTest, PalmContactIsReportedAsThePalm) {
  for (const TactileSensorModel& model : {ideal_sensing(), TactileSensorModel{}}) {
    const PressResult result = press_onto_sphere(Sensor::palm, std::nullopt, model);
    const std::string name = model.ideal ? "ideal" : "default";
    RecordProperty("palm_max_distance_mm_" + name, std::to_string(1000 * result.max_distance));
    RecordProperty("palm_max_angle_deg_" + name, std::to_string(result.max_angle * 180 / M_PI));
    EXPECT_GT(result.contacts, 0) << name;
    EXPECT_EQ(result.other_sensors, 0) << name;
    // The default model: the palm's plate and its taxel, 0.5 mm noise.
    EXPECT_LT(result.max_distance, model.ideal ? 0.001 : 0.003) << name;
    EXPECT_LT(result.max_angle, 10.0 * M_PI / 180) << name;
  }
}

// --- the tactile sensor model (scene/scene.h TactileSensorModel) ---

// A 3 cm square plate 1 cm thick, its top face z = 0 of its frame.
TriangleMesh plate_mesh() {
  TriangleMesh mesh;
  const double h = 0.015, t = 0.01;
  for (int k = 0; k < 8; ++k) {
    mesh.vertices.emplace_back(k & 1 ? h : -h, k & 2 ? h : -h, k & 4 ? 0.0 : -t);
  }
  // Outward-wound faces of the box (corner k: bit 0 x, bit 1 y, bit 2 z).
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

struct PlatePress {
  std::vector<TactileContact> sensed;             // the index's readings
  std::vector<std::vector<Eigen::Isometry3d>> poses;  // link poses before each reading's physics step
  int physics_contacts = 0;                       // robot-object contacts of the index's sensor
  int steps_in_contact = 0;                       // physics steps with in_contact(index)
  Eigen::Vector3d plate_origin_W, plate_normal_W;
};

// Presses the index fingertip along its pad normal onto a flat plate set
// 3 mm in front of its pad, facing it, for 60 physics steps (one physics
// step per control step, so that each reading's pre-step pose is known).
PlatePress press_index_onto_plate(const TactileSensorModel& model, std::uint64_t seed = 1, double max_force = 2.0) {
  Simulation probe(free_space(), bundled_robot(), SimulationOptions{});
  const Eigen::Vector3d pad = probe.sensor_center_W(Sensor::index);
  const Eigen::Vector3d normal = probe.sensor_normal_W(Sensor::index);
  Scene scene = per_physics_step(free_space());
  scene.object.position = pad + 0.003 * normal;
  scene.object.orientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), -normal);
  scene.sensor_model = model;
  scene.seed = seed;
  Simulation sim(scene, bundled_robot(), plate_mesh(), SimulationOptions{});
  PlatePress press;
  press.plate_origin_W = scene.object.position;
  press.plate_normal_W = -normal;
  ControlCommand command;
  command.rcp_velocity_W[static_cast<int>(Rcp::index)] = 0.05 * normal;
  command.rcp_max_force[static_cast<int>(Rcp::index)] = max_force;
  for (int i = 0; i < 60 * kPhysicsStepsPerCommand; ++i) {
    const std::vector<Eigen::Isometry3d> before = sim.link_poses_W();
    sim.step_control(command);
    for (const TactileContact& c : sim.contacts()) {
      if (c.sensor != Sensor::index) continue;
      press.sensed.push_back(c);
      press.poses.push_back(before);
    }
    for (const RobotObjectContact& c : sim.robot_object_contacts()) press.physics_contacts += c.sensor == Sensor::index;
    press.steps_in_contact += sim.in_contact(Sensor::index);
  }
  return press;
}

double plate_distance(const PlatePress& press, const Eigen::Vector3d& p_W) {
  return std::abs((p_W - press.plate_origin_W).dot(press.plate_normal_W));
}

const RobotShape& index_sensor_shape() {
  for (const RobotShape& shape : bundled_robot().links()[bundled_robot().sensor(Sensor::index).link].shapes) {
    if (shape.sensor == Sensor::index) return shape;
  }
  throw std::logic_error("no index sensor shape");
}

TEST(TactileSensorModelTest, FingertipOnAPlateReportsPointsNearButNotOnIt) {
  const TactileSensorModel model;  // the defaults
  const PlatePress press = press_index_onto_plate(model);
  ASSERT_GT(press.sensed.size(), 20u);
  std::vector<double> distances;
  for (const TactileContact& c : press.sensed) {
    distances.push_back(plate_distance(press, c.p_W));
    // Its orientation is the sensor's, near the plate's inward normal
    // (taxel sector of 360/17 degrees, 2 degrees of noise per axis).
    EXPECT_NEAR(c.surface_normal_W.norm(), 1.0, 1e-9);
    EXPECT_LT(std::acos(std::clamp(c.surface_normal_W.dot(-press.plate_normal_W), -1.0, 1.0)), 20.0 * M_PI / 180);
  }
  std::sort(distances.begin(), distances.end());
  const double median = distances[distances.size() / 2];
  RecordProperty("median_distance_mm", std::to_string(1000 * median));
  RecordProperty("max_distance_mm", std::to_string(1000 * distances.back()));
  // Within the model's error: the penetration (< 1 mm), the taxel's gap to
  // the plate on the 9 mm capsule (< 0.2 mm) and 5 sd of the noise.
  EXPECT_LT(distances.back(), 0.001 + 0.0002 + 5.0 * std::sqrt(3.0) * model.position_noise);
  // Not exactly on it.
  EXPECT_GT(median, 5e-5);
}

TEST(TactileSensorModelTest, WithoutNoiseThePointLiesOnTheSensorsOwnSurface) {
  TactileSensorModel model = noiseless_sensing();
  model.taxel_pitch = 0.0;
  const PlatePress press = press_index_onto_plate(model);
  ASSERT_GT(press.sensed.size(), 20u);
  const RobotShape& shape = index_sensor_shape();
  const double half = 0.5 * shape.length - shape.radius;
  double deepest = 0.0;
  for (std::size_t i = 0; i < press.sensed.size(); ++i) {
    const TactileContact& c = press.sensed[i];
    const Eigen::Isometry3d X_WS = press.poses[i][bundled_robot().sensor(Sensor::index).link] * shape.X_LS;
    const Eigen::Vector3d p_S = X_WS.inverse() * c.p_W;
    const Eigen::Vector3d axis_point(0.0, 0.0, std::clamp(p_S.z(), -half, half));
    EXPECT_NEAR((p_S - axis_point).norm(), shape.radius, 1e-9);
    // The normal is the capsule's radial direction there.
    EXPECT_LT((X_WS.linear() * (p_S - axis_point).normalized() - c.surface_normal_W).norm(), 1e-9);
    // The plate presses into the pad: the pad's point lies at or behind the plate's surface.
    deepest = std::max(deepest, -(c.p_W - press.plate_origin_W).dot(press.plate_normal_W));
  }
  RecordProperty("deepest_mm", std::to_string(1000 * deepest));
  EXPECT_GT(deepest, 1e-5);
  EXPECT_LT(deepest, 0.001);
}

TEST(TactileSensorModelTest, TaxelQuantisationPutsPositionsOnTheSensorsGrid) {
  const TactileSensorModel model = noiseless_sensing();
  const PlatePress press = press_index_onto_plate(model);
  ASSERT_GT(press.sensed.size(), 20u);
  const RobotShape& shape = index_sensor_shape();
  const double r = shape.radius;
  const double half = 0.5 * shape.length - r;
  const double sector = 2.0 * M_PI / std::round(2.0 * M_PI * r / model.taxel_pitch);
  for (std::size_t i = 0; i < press.sensed.size(); ++i) {
    const Eigen::Isometry3d X_WS = press.poses[i][bundled_robot().sensor(Sensor::index).link] * shape.X_LS;
    const Eigen::Vector3d p_S = X_WS.inverse() * press.sensed[i].p_W;
    const Eigen::Vector3d d = (p_S - Eigen::Vector3d(0.0, 0.0, std::clamp(p_S.z(), -half, half))) / r;
    // Arc length along the meridian: the axis, then over the cap.
    const double s = std::clamp(p_S.z(), -half, half) +
                     (d.z() >= 0 ? 1.0 : -1.0) * r * std::atan2(std::abs(d.z()), std::hypot(d.x(), d.y()));
    const double along = s / model.taxel_pitch;
    EXPECT_NEAR(along, std::round(along), 1e-6) << "contact " << i;
    const double around = std::atan2(d.y(), d.x()) / sector;
    EXPECT_NEAR(around, std::round(around), 1e-6) << "contact " << i;
  }
}

TEST(TactileSensorModelTest, ContactBelowTheActivationForceIsNotSensed) {
  // A push of at most 0.3 N per motor axis: the plate is touched (the
  // physics has contacts) but no contact point reaches 5 N.
  TactileSensorModel model;
  model.activation_force = 5.0;
  const PlatePress light = press_index_onto_plate(model, 1, 0.3);
  EXPECT_GT(light.physics_contacts, 0);
  EXPECT_TRUE(light.sensed.empty());
  EXPECT_EQ(light.steps_in_contact, 0);
  // The same push is felt with the default threshold.
  const PlatePress felt = press_index_onto_plate(TactileSensorModel{}, 1, 0.3);
  EXPECT_GT(felt.sensed.size(), 0u);
  EXPECT_GT(felt.steps_in_contact, 0);
}

TEST(TactileSensorModelTest, DropoutOneSensesNothing) {
  TactileSensorModel model;
  model.dropout = 1.0;
  const PlatePress press = press_index_onto_plate(model);
  EXPECT_GT(press.physics_contacts, 0);
  EXPECT_TRUE(press.sensed.empty());
  EXPECT_EQ(press.steps_in_contact, 0);
}

TEST(TactileSensorModelTest, IdealSensingGivesTheExactContactOnTheSurface) {
  const PlatePress press = press_index_onto_plate(ideal_sensing());
  ASSERT_GT(press.sensed.size(), 20u);
  // Every contact point of the physics is sensed.
  EXPECT_EQ(static_cast<int>(press.sensed.size()), press.physics_contacts);
  for (const TactileContact& c : press.sensed) EXPECT_LT(plate_distance(press, c.p_W), 1e-7);
}

TEST(TactileSensorModelTest, SameSeedSameReadingsOtherSeedOtherNoise) {
  const PlatePress a = press_index_onto_plate(TactileSensorModel{}, 3);
  const PlatePress b = press_index_onto_plate(TactileSensorModel{}, 3);
  ASSERT_EQ(a.sensed.size(), b.sensed.size());
  ASSERT_GT(a.sensed.size(), 0u);
  for (std::size_t i = 0; i < a.sensed.size(); ++i) {
    EXPECT_EQ(a.sensed[i].p_W, b.sensed[i].p_W);
    EXPECT_EQ(a.sensed[i].surface_normal_W, b.sensed[i].surface_normal_W);
  }
  const PlatePress c = press_index_onto_plate(TactileSensorModel{}, 4);
  ASSERT_GT(c.sensed.size(), 0u);
  EXPECT_NE(a.sensed.front().p_W, c.sensed.front().p_W);
}

TEST(TactileSensorModelTest, SceneReadsAndChecksTheModel) {
  TactileSensorModel bad;
  bad.dropout = 1.5;
  EXPECT_THROW(bad.check("test"), InputError);
  Scene scene = per_physics_step(free_space());
  scene.sensor_model.taxel_pitch = -1.0;
  EXPECT_THROW(Simulation(scene, bundled_robot(), SimulationOptions{}), InputError);
}

TEST(SimulationTest, ContactsWithAnythingButTheObjectAreNotSensed) {
  // The object far away; the fingertips driven into the ground and into each other.
  Simulation sim(free_space(), bundled_robot(), SimulationOptions{});
  ControlCommand down;
  for (int r = 0; r < kRcpCount; ++r) down.rcp_velocity_W[r] = Eigen::Vector3d(0.0, 0.0, -0.15);
  int other = 0;
  for (int i = 0; i < 120; ++i) {
    sim.step_control(down);
    EXPECT_TRUE(sim.contacts().empty());
    EXPECT_TRUE(sim.robot_object_contacts().empty());
    other += sim.other_contact_count();
  }
  EXPECT_GT(other, 0);  // it did touch the ground
  for (int s = 0; s < kSensorCount; ++s) EXPECT_FALSE(sim.in_contact(static_cast<Sensor>(s)));
}

TEST(SimulationTest, StaysFiniteForOneHundredThousandStepsOfRandomCommands) {
  const Eigen::Vector3d centre(0.40, 0.0, 0.20);
  Simulation sim(per_physics_step(sphere_scene(centre)), bundled_robot(), SimulationOptions{});
  Random random(11);
  ControlCommand command;
  long sensed = 0;
  double worst = 0.0;
  for (int i = 0; i < 10000 * kPhysicsStepsPerCommand; ++i) {
    if (i % (5 * kPhysicsStepsPerCommand) == 0) command = random_command(random, centre, sim);
    ASSERT_NO_THROW(sim.step_control(command)) << "physics step " << i;
    sensed += static_cast<long>(sim.contacts().size());
    worst = std::max(worst, max_limit_violation(sim.joint_angles()));
  }
  EXPECT_EQ(sim.physics_step_index(), 100000);
  EXPECT_TRUE(sim.joint_angles().allFinite());
  for (int r = 0; r < kRcpCount; ++r) EXPECT_TRUE(sim.rcp_position_W(static_cast<Rcp>(r)).allFinite());
  EXPECT_GT(sensed, 0);        // the fixture really exercised contacts
  RecordProperty("worst_stop_violation", std::to_string(worst));
  RecordProperty("sensed_contacts", std::to_string(sensed));
  EXPECT_LT(worst, kStopTolerance) << "worst stop violation " << worst;
}

// A step the watchdog catches is solved again from rest and the run goes
// on. The TCP's 20 N actuator gains ~0.04 m/s per physics step from rest
// (measured below), so with a "runaway" threshold of 0.06 m/s the second
// step of a 0.1 m/s command trips it; re-solved from rest it passes.
TEST(SimulationTest, CaughtStepIsSolvedAgainFromRestAndTheRunGoesOn) {
  SimulationOptions options;
  options.max_linear_speed = 0.06;
  Simulation sim(per_physics_step(free_space()), bundled_robot(), options);
  const Eigen::Vector3d start = sim.rcp_position_W(Rcp::tcp);
  ControlCommand command;
  command.rcp_velocity_W[static_cast<int>(Rcp::tcp)] = Eigen::Vector3d(0.1, 0.0, 0.0);
  double fastest = 0.0;
  for (int i = 0; i < 40; ++i) {
    ASSERT_NO_THROW(sim.step_control(command)) << "physics step " << i;
    fastest = std::max(fastest, sim.rcp_velocity_W(Rcp::tcp).norm());
  }
  RecordProperty("recoveries", std::to_string(sim.recoveries()));
  EXPECT_GT(sim.recoveries(), 0);
  EXPECT_LE(fastest, options.max_linear_speed);
  // It still moved the way it was commanded.
  EXPECT_GT((sim.rcp_position_W(Rcp::tcp) - start).x(), 0.02 * 40 * 0.004);
}

TEST(SimulationTest, SameSeedGivesIdenticalTrajectories) {
  // The sphere just below the fingers, so that contacts come early.
  const Simulation probe(free_space(), bundled_robot(), SimulationOptions{});
  const Eigen::Vector3d centre = probe.sensor_center_W(Sensor::middle) + Eigen::Vector3d(0, 0, -sphere_radius() - 0.02);
  // Stepped side by side: the two must not disturb each other either.
  Simulation a(sphere_scene(centre), bundled_robot(), SimulationOptions{});
  Simulation b(sphere_scene(centre), bundled_robot(), SimulationOptions{});
  Random commands_a(5), commands_b(5);
  long contacts = 0;
  for (int i = 0; i < 400; ++i) {
    a.step_control(random_command(commands_a, centre, a));
    b.step_control(random_command(commands_b, centre, b));
    ASSERT_EQ(a.joint_angles(), b.joint_angles()) << "control step " << i;
    ASSERT_EQ(a.rcp_position_W(Rcp::tcp), b.rcp_position_W(Rcp::tcp));
    ASSERT_EQ(a.contacts().size(), b.contacts().size());
    for (std::size_t k = 0; k < a.contacts().size(); ++k) {
      ASSERT_EQ(a.contacts()[k].p_W, b.contacts()[k].p_W);
      ASSERT_EQ(a.contacts()[k].pad_normal_W, b.contacts()[k].pad_normal_W);
      ASSERT_EQ(a.contacts()[k].sensor, b.contacts()[k].sensor);
    }
    contacts += static_cast<long>(a.contacts().size());
  }
  EXPECT_GT(contacts, 0);
}

TEST(SimulationTest, KeepsItsOwnRobotModelWhenTheCallersIsGone) {
  const Eigen::Vector3d centre(0.40, 0.0, 0.20);
  auto callers_robot = std::make_unique<RobotModel>(bundled_robot());
  Simulation sim(sphere_scene(centre), *callers_robot, SimulationOptions{});
  EXPECT_NE(&sim.robot(), callers_robot.get());
  callers_robot.reset();
  Simulation reference(sphere_scene(centre), bundled_robot(), SimulationOptions{});
  Random commands(9), reference_commands(9);
  for (int i = 0; i < 50; ++i) {
    sim.step_control(random_command(commands, centre, sim));
    reference.step_control(random_command(reference_commands, centre, reference));
    ASSERT_EQ(sim.joint_angles(), reference.joint_angles()) << "control step " << i;
  }
  EXPECT_EQ(sim.robot().links().size(), bundled_robot().links().size());
  EXPECT_EQ(sim.robot().urdf_path(), bundled_robot().urdf_path());
}

TEST(SimulationTest, DivergenceEndsTheRunWithAClearError) {
  SimulationOptions options;
  options.max_linear_speed = 0.01;  // a "runaway" threshold below the commanded speed
  Simulation sim(free_space(), bundled_robot(), options);
  ControlCommand command;
  command.rcp_velocity_W[static_cast<int>(Rcp::tcp)] = Eigen::Vector3d(0.1, 0.0, 0.0);
  try {
    for (int i = 0; i < 10; ++i) sim.step_control(command);
    ADD_FAILURE() << "no divergence detected";
  } catch (const WorkError& error) {
    EXPECT_NE(std::string(error.what()).find("simulation diverged at step"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("max_linear_speed"), std::string::npos) << error.what();
  }
  EXPECT_THROW(sim.step_control(command), WorkError);
}

TEST(SimulationTest, FixtureHoldsTheObjectUntilReleased) {
  SimulationOptions options;
  options.object_mode = ObjectMode::fixture;
  // High and away from the hand, so that it falls freely for 0.2 s.
  const Eigen::Vector3d centre(0.40, 0.40, 0.60);
  Simulation sim(sphere_scene(centre), bundled_robot(), options);
  EXPECT_TRUE(sim.fixture_active());
  for (int i = 0; i < 10; ++i) sim.step_control(ControlCommand{});
  EXPECT_LT((sim.object_pose_W().translation() - centre).norm(), 1e-4);
  sim.release_fixture();
  EXPECT_FALSE(sim.fixture_active());
  for (int i = 0; i < 5; ++i) sim.step_control(ControlCommand{});
  // Free fall for 0.2 s: v = g t, drop = g t^2 / 2.
  EXPECT_NEAR(sim.object_velocity_W().z(), -9.81 * 0.2, 0.05);
  EXPECT_NEAR(sim.object_pose_W().translation().z(), centre.z() - 9.81 * 0.2 * 0.2 / 2, 0.01);
}

// Compliant fingertips (fingertip_contact_stiffness): the index pad pressed
// onto the fixed sphere with its 2 N force bound carries about that force in
// every setting, and sinks deeper the softer its contacts are (measured:
// rigid 0.56 mm, 3000 N/m 4.1 mm, 1000 N/m 7.2 mm; softer than the nominal
// spring per contact point, docs/execution.md §15).
struct PadPress {
  double depth = 0.0;  // m, of the pad centre below the undisturbed surface
  double force = 0.0;  // N, summed normal force of the last physics step's contacts
  int points = 0;      // contact points of that step
};
PadPress press_index_pad(const SimulationOptions& options) {
  Simulation probe(free_space(), bundled_robot(), SimulationOptions{});
  const Eigen::Vector3d pad = probe.sensor_center_W(Sensor::index);
  const Eigen::Vector3d normal = probe.sensor_normal_W(Sensor::index);
  const double radius = 0.5 * sphere_radius();
  const Eigen::Vector3d centre = pad + normal * (radius + 0.003);
  Simulation sim(sphere_scene(centre, 0.5), bundled_robot(), options);
  ControlCommand command;
  command.rcp_velocity_W[static_cast<int>(Rcp::index)] = 0.05 * normal;
  command.rcp_max_force[static_cast<int>(Rcp::index)] = 2.0;
  for (int i = 0; i < 60; ++i) sim.step_control(command);
  PadPress press;
  press.depth = radius - (sim.sensor_center_W(Sensor::index) - centre).norm();
  for (const RobotObjectContact& contact : sim.robot_object_contacts()) {
    if (contact.physics_step != sim.physics_step_index() - 1) continue;
    press.force += contact.force_on_object_W.dot((centre - contact.p_W).normalized());
    ++press.points;
  }
  return press;
}

TEST(SimulationTest, CompliantFingertipsYieldLikeASpring) {
  const auto compliant = [](double stiffness) {
    SimulationOptions options;
    options.fingertip_contact_stiffness = stiffness;
    options.fingertip_contact_damping = 0.004 * stiffness;
    return options;
  };
  const PadPress rigid = press_index_pad(SimulationOptions{});
  const PadPress stiff = press_index_pad(compliant(3000.0));
  const PadPress soft = press_index_pad(compliant(1000.0));
  RecordProperty("rigid_depth_mm", std::to_string(1000 * rigid.depth));
  RecordProperty("stiff_depth_mm", std::to_string(1000 * stiff.depth));
  RecordProperty("soft_depth_mm", std::to_string(1000 * soft.depth));
  for (const PadPress& press : {rigid, stiff, soft}) {
    EXPECT_GT(press.points, 0);
    EXPECT_NEAR(press.force, 2.0, 0.5);
  }
  EXPECT_LT(rigid.depth, 0.001);
  EXPECT_GT(stiff.depth, rigid.depth + 0.001);
  EXPECT_GT(soft.depth, stiff.depth + 0.002);
}

TEST(SimulationTest, OptionsAreChecked) {
  const std::vector<std::function<void(SimulationOptions&)>> out_of_range = {
      [](SimulationOptions& o) { o.solver_iterations = 0; },
      [](SimulationOptions& o) { o.finger_inertia = -1e-5; },
      [](SimulationOptions& o) { o.hinge_warm_start = 1.5; },
      [](SimulationOptions& o) { o.stop_resolves = -1; },
      [](SimulationOptions& o) { o.fingertip_contact_stiffness = -1.0; },
  };
  for (const auto& spoil : out_of_range) {
    SimulationOptions options;
    spoil(options);
    EXPECT_THROW(options.check(), InputError);
  }
  // The constructor checks them too.
  SimulationOptions bad_erp;
  bad_erp.contact_erp = 2.0;
  EXPECT_THROW(Simulation(free_space(), bundled_robot(), bad_erp), InputError);
  EXPECT_NO_THROW(SimulationOptions{}.check());
  EXPECT_EQ(SimulationOptions{}.to_json().at("max_contacts_per_geom_pair"), 3);
  EXPECT_EQ(SimulationOptions{}.to_json().at("finger_inertia"), 3e-5);
  EXPECT_EQ(SimulationOptions{}.to_json().at("stop_resolves"), 3);
  EXPECT_EQ(SimulationOptions{}.to_json().at("max_object_triangles"), 10000);
}

TEST(SimulationTest, SimplifiedObjectCopyStaysCloseToTheOriginal) {
  SimulationOptions options;
  options.max_object_triangles = 1000;
  Simulation sim(sphere_scene(Eigen::Vector3d(0.4, 0, 0.2)), bundled_robot(), options);
  EXPECT_LE(sim.object_mesh_W().triangle_count(), 1000u);
  EXPECT_GT(sim.object_simplification_error(), 0.0);
  EXPECT_LT(sim.object_simplification_error(), 0.002);
}

// Physics faults (docs/reliability.md): a scene whose object overlaps the
// robot at the start is refused with the scene file and the link named.
std::string construction_error(const Scene& scene, const SimulationOptions& options = {}) {
  try {
    Simulation sim(scene, bundled_robot(), options);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(SimulationFaultTest, ObjectIntersectingTheRobotAtTheStartIsRefused) {
  const Simulation probe(free_space(), bundled_robot(), SimulationOptions{});
  // The sphere centred on the TCP, in the palm.
  const Scene in_palm = sphere_scene(probe.palm_pose().p_W);
  const std::string message = construction_error(in_palm);
  EXPECT_EQ(message.rfind(in_palm.source + ": the object intersects the robot at its initial configuration (link ", 0), 0u)
      << message;
  // Grasp execution (fixture mode) refuses it too.
  SimulationOptions fixture;
  fixture.object_mode = ObjectMode::fixture;
  EXPECT_NE(construction_error(in_palm, fixture).find("intersects the robot"), std::string::npos);
  // A sphere around a fingertip pad.
  const std::string at_thumb = construction_error(sphere_scene(probe.sensor_center_W(Sensor::thumb), 0.25));
  EXPECT_NE(at_thumb.find("intersects the robot at its initial configuration (link thumb"), std::string::npos) << at_thumb;
  // The sphere at the arm's base.
  const std::string at_base = construction_error(sphere_scene(Eigen::Vector3d(0.0, 0.0, 0.05)));
  EXPECT_NE(at_base.find("(link base"), std::string::npos) << at_base;
  // Close but clear (1 cm below the lowest fingertip pad) is fine.
  double lowest = 1e9;
  for (const Sensor finger : {Sensor::thumb, Sensor::index, Sensor::middle, Sensor::ring, Sensor::pinkie}) {
    lowest = std::min(lowest, probe.sensor_center_W(finger).z());
  }
  const Eigen::Vector3d below(probe.palm_pose().p_W.x(), 0.0, lowest - 0.02 - sphere_radius());
  EXPECT_EQ(construction_error(sphere_scene(below)), "");
}

TEST(SimulationFaultTest, MeshHundredTimesTooLargeIsRefused) {
  // The 4 cm sphere read as if in centimetres: r 4 m around the whole robot,
  // no triangle near any link.
  const Scene huge = sphere_scene(Eigen::Vector3d(0.40, 0.0, 0.20), 100.0);
  const std::string message = construction_error(huge);
  EXPECT_EQ(message.rfind(huge.source + ": the object encloses the robot at its initial configuration (link ", 0), 0u)
      << message;
  EXPECT_NE(message.find("8.00 x 8.00 x 8.00 m"), std::string::npos) << message;
  // Ten times too large (r 40 cm at the default position) cuts through the arm.
  const std::string ten = construction_error(sphere_scene(Eigen::Vector3d(0.40, 0.0, 0.20), 10.0));
  EXPECT_NE(ten.find("the object intersects the robot"), std::string::npos) << ten;
}

TEST(ObjectMassTest, CubeOfUnitDensity) {
  TriangleMesh cube;
  for (int i = 0; i < 8; ++i) cube.vertices.emplace_back(i & 1 ? 0.1 : 0.0, i & 2 ? 0.1 : 0.0, i & 4 ? 0.1 : 0.0);
  cube.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                    {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  const MassProperties mass = mass_properties(cube, 1000.0);
  EXPECT_NEAR(mass.volume, 1e-3, 1e-15);
  EXPECT_NEAR(mass.mass, 1.0, 1e-12);
  EXPECT_LT((mass.com - Eigen::Vector3d(0.05, 0.05, 0.05)).norm(), 1e-12);
  EXPECT_NEAR(mass.inertia(0, 0), 1.0 * 0.01 / 6, 1e-12);   // m a^2 / 6
  EXPECT_NEAR(mass.inertia(1, 1), 1.0 * 0.01 / 6, 1e-12);
  EXPECT_NEAR(mass.inertia(0, 1), 0.0, 1e-12);
  // Inside out: no volume.
  for (auto& t : cube.triangles) std::swap(t[1], t[2]);
  EXPECT_LT(mass_properties(cube, 1000.0).volume, 0.0);
}

// A closed mesh gives its own mass; an open one (a scan with a hole) its
// convex hull's, with a warning; the scene's mass wins over the density.
TEST(ObjectMassTest, OpenMeshFallsBackToTheHullAndSceneMassWins) {
  TriangleMesh cube;
  for (int i = 0; i < 8; ++i) cube.vertices.emplace_back(i & 1 ? 0.1 : 0.0, i & 2 ? 0.1 : 0.0, i & 4 ? 0.1 : 0.0);
  cube.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                    {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  SceneObject object;
  object.mesh = "cube.obj";
  object.density = 1000.0;
  const ObjectMass closed = object_mass(cube, object);
  EXPECT_EQ(closed.basis, "mesh");
  EXPECT_TRUE(closed.warnings.empty());
  EXPECT_NEAR(closed.properties.mass, 1.0, 1e-12);

  TriangleMesh open = cube;
  open.triangles.resize(10);  // the +x side removed
  const ObjectMass hull = object_mass(open, object);
  EXPECT_EQ(hull.basis, "convex hull");
  EXPECT_NEAR(hull.properties.mass, 1.0, 1e-12);
  EXPECT_LT((hull.properties.com - Eigen::Vector3d(0.05, 0.05, 0.05)).norm(), 1e-12);
  ASSERT_EQ(hull.warnings.size(), 1u);
  EXPECT_NE(hull.warnings[0].find("cube.obj: not closed: 4 boundary edges (holes); its mass, centre of mass and inertia "
                                  "are the convex hull's at the scene's density"),
            std::string::npos) << hull.warnings[0];

  object.mass = 0.25;
  const ObjectMass given = object_mass(open, object);
  EXPECT_NEAR(given.properties.mass, 0.25, 1e-15);
  EXPECT_NEAR(given.properties.inertia(0, 0), 0.25 * 0.01 / 6, 1e-12);
  EXPECT_NE(given.warnings[0].find("scaled to the scene's mass"), std::string::npos);

  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}};
  flat.triangles = {{0, 1, 2}};
  EXPECT_THROW(object_mass(flat, object), InputError);
}

TEST(SnapshotTest, MeshCoversRobotAndObject) {
  Simulation sim(sphere_scene(Eigen::Vector3d(0.4, 0, 0.2)), bundled_robot(), SimulationOptions{});
  const ColoredMesh picture = robot_mesh(sim);
  EXPECT_EQ(picture.colors.rgb.size(), picture.mesh.vertex_count());
  SnapshotOptions no_object;
  no_object.include_object = false;
  const ColoredMesh robot_only = robot_mesh(sim, no_object);
  EXPECT_EQ(picture.mesh.triangle_count(), robot_only.mesh.triangle_count() + sim.object_mesh_W().triangle_count());
  for (const auto& t : picture.mesh.triangles) {
    for (const int v : t) {
      ASSERT_GE(v, 0);
      ASSERT_LT(v, static_cast<int>(picture.mesh.vertex_count()));
    }
  }
  // The robot mesh reaches from the ground to above the TCP, and the TCP and
  // every pad centre lie inside its bounds.
  Eigen::Vector3d low, high;
  bounding_box(robot_only.mesh, low, high);
  EXPECT_NEAR(low.z(), 0.0, 1e-9);
  for (int s = 0; s < kSensorCount; ++s) {
    const Eigen::Vector3d p = sim.sensor_center_W(static_cast<Sensor>(s));
    EXPECT_TRUE((p.array() >= low.array() - 1e-9).all() && (p.array() <= high.array() + 1e-9).all());
  }
  // Closed shapes: every edge is shared by exactly two triangles of one shape,
  // so the mesh's signed volume is positive (outward orientation).
  double volume = 0.0;
  for (const auto& t : robot_only.mesh.triangles) {
    const Eigen::Vector3d& a = robot_only.mesh.vertices[t[0]];
    volume += a.dot(robot_only.mesh.vertices[t[1]].cross(robot_only.mesh.vertices[t[2]])) / 6;
  }
  EXPECT_GT(volume, 0.0);
}

}  // namespace
}  // namespace tg
