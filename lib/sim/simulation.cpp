#include "sim/simulation.h"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/option_list.h"
#include "core/random.h"
#include "robot/kinematics.h"
#include "sim/object_mass.h"
#include "sim/sensor_surface.h"
#include "surface/mesh_distance.h"
#include "surface/mesh_topology.h"
#include "surface/simplify.h"
#include "surface/simulation_copy.h"

namespace tg {

namespace {

// ODE needs one process-wide initialisation; a function-local static does it
// once (thread-safe in C++11) and is no mutable global of ours.
void ensure_ode_initialised() {
  struct OdeLibrary {
    OdeLibrary() {
      dInitODE2(0);
      dAllocateODEDataForThread(dAllocateMaskAll);
    }
    ~OdeLibrary() { dCloseODE(); }
  };
  static const OdeLibrary library;
  (void)library;
}

Eigen::Isometry3d to_isometry(const dReal* position, const dReal* rotation) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(position[0], position[1], position[2]);
  // ODE stores a 3x4 row-major rotation.
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = rotation[r * 4 + c];
  }
  return X;
}

void to_ode_rotation(const Eigen::Matrix3d& R, dMatrix3 rotation) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) rotation[r * 4 + c] = R(r, c);
    rotation[r * 4 + 3] = 0.0;
  }
}

Eigen::Vector3d to_vector(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

bool finite(const dReal* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

// Orientation error as a rotation vector (world): the rotation that takes
// `current` to `target`.
Eigen::Vector3d rotation_error(const Eigen::Quaterniond& current, const Eigen::Quaterniond& target) {
  Eigen::Quaterniond delta = target * current.conjugate();
  if (delta.w() < 0.0) delta.coeffs() = -delta.coeffs();
  const Eigen::AngleAxisd angle_axis(delta.normalized());
  return angle_axis.angle() * angle_axis.axis();
}

// Generalised winding number of `mesh` at `p` (Jacobson et al. 2013): the sum
// of the triangles' signed solid angles over 4 pi. About +-1 inside a closed
// mesh (the sign is its orientation), 0 outside; for an open mesh a fraction.
double winding_number(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double solid_angle = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - p;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - p;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    // Van Oosterom and Strackee: tan(omega / 2) = a.(b x c) / denominator.
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    solid_angle += 2.0 * std::atan2(numerator, denominator);
  }
  return solid_angle / (4.0 * M_PI);
}

enum class GeomKind : std::uint8_t { robot, object, ground };

struct GeomInfo {
  GeomKind kind = GeomKind::robot;
  int link = -1;
  int body = -1;                 // robot body index, -1 for static geometry
  std::optional<Sensor> sensor;
  const RobotShape* shape = nullptr;   // robot geometry: its shape in the robot model
};

}  // namespace

void SimulationOptions::check() const { check_declared(*this, "simulation options"); }

Json SimulationOptions::to_json() const { return declared_to_json(*this); }

std::vector<double> finger_targets(const RobotModel& robot, Sensor finger, double closure) {
  TG_DEMAND(finger != Sensor::palm);
  const RobotFinger& joints = robot.finger(finger);
  std::vector<double> angles(joints.dofs.size());
  for (std::size_t k = 0; k < angles.size(); ++k) {
    angles[k] = joints.open_angles[k] + closure * (joints.closed_angles[k] - joints.open_angles[k]);
  }
  return angles;
}

// ---------------------------------------------------------------------------

struct Simulation::World {
  Scene scene;
  const RobotModel& robot;
  SimulationOptions options;
  Eigen::Isometry3d X_WBase = Eigen::Isometry3d::Identity();

  dWorldID world = nullptr;
  dSpaceID robot_space = nullptr;
  dJointGroupID contact_group = nullptr;
  unsigned long random_state = 0;   // ODE's dRand state, owned per simulation

  // Robot: links grouped into rigid bodies (links joined by fixed joints share one).
  std::vector<int> link_body;                      // link -> body index, -1 = static (welded to the world)
  std::vector<Eigen::Isometry3d> X_BodyLink;       // link frame in its body frame (or world for static links)
  std::vector<dBodyID> bodies;
  std::vector<std::string> body_names;             // the group's first link, for messages
  std::vector<bool> hand_body;                     // body in the hand (palm and fingers)
  std::vector<std::vector<bool>> adjacent;         // bodies joined by a hinge
  std::vector<dJointID> hinges;                    // per DoF: the revolute joint and its stops
  // Warm start of the hinges (SimulationOptions::hinge_warm_start), per DoF:
  // ODE's feedback of the last step (the solver's share of the hinge force)
  // and the force pair applied before it (the rest), on the child body.
  std::vector<dJointFeedback> hinge_feedback;
  std::vector<Eigen::Vector3d> preload_force_W;    // at the hinge anchor
  std::vector<Eigen::Vector3d> preload_torque_W;   // perpendicular to the hinge axis
  // Per DoF: a one-axis angular motor along the hinge for joint friction and
  // direct joint control. Kept apart from the hinge's own motor because ODE
  // handles "at a stop and powered away from it" with a one-step raw torque
  // (dParamFudgeFactor) that flings the light finger links; as a separate
  // constraint row the solver treats stop and motor together.
  std::vector<dJointID> joint_motors;
  std::array<dJointID, kRcpCount> rcp_motors{};
  dJointID palm_motor = nullptr;

  // Geometry.
  std::vector<dGeomID> geoms;
  std::vector<GeomInfo> geom_info;                 // dGeomSetData holds the index + 1
  dGeomID ground = nullptr;
  dTriMeshDataID object_data = nullptr;
  dGeomID object_geom = nullptr;
  // Object frame (scaled), or COM frame for a dynamic object. Single
  // precision: OPCODE works in floats and would convert doubles on every
  // triangle fetch (3e-8 m resolution at 0.5 m is far below contact accuracy).
  std::vector<float> object_vertices;
  std::vector<dTriIndex> object_indices;
  TriangleMesh object_mesh_O;                      // as collided, object (mesh) frame, scaled
  // Unit normal of each triangle of object_mesh_O (object frame), outward
  // when object_normals_outward; see use_surface_normal().
  std::vector<Eigen::Vector3d> object_triangle_normals_O;
  bool object_normals_outward = false;
  double simplification_error = 0.0;
  dBodyID object_body = nullptr;
  dJointID fixture = nullptr;
  Eigen::Vector3d object_com_O = Eigen::Vector3d::Zero();

  // State.
  long physics_steps = 0;
  long control_steps = 0;
  bool diverged = false;
  long recoveries = 0;                   // steps the watchdog caught and recover_step() saved
  std::vector<TactileContact> contacts;
  std::vector<RobotObjectContact> object_contacts;
  // ODE writes each robot-object contact joint's forces here during the step
  // (a deque: ODE keeps the pointers); pending_forces[i] says which
  // object_contacts entry contact_feedback[i] belongs to and in which of the
  // feedback's slots the robot's body is.
  std::deque<dJointFeedback> contact_feedback;
  struct PendingForce {
    std::size_t contact;
    bool robot_is_first;
  };
  std::vector<PendingForce> pending_forces;
  // Tactile readings of the current physics step, sensed or not once the
  // solve has given their contact's normal force (TactileSensorModel).
  struct PendingReading {
    TactileContact reading;
    std::size_t contact;                 // object_contacts entry (its force)
    Eigen::Vector3d out_of_object_W;     // the contact normal, out of the object
    bool dropped;
  };
  std::vector<PendingReading> pending_readings;
  Random sensor_random{0};               // the sensor model's own stream (seeded from the scene's seed)
  std::array<bool, kSensorCount> touching{};
  int other_contacts = 0;
  std::vector<dContact> contact_buffer;

  World(const Scene& scene_in, const RobotModel& robot_in, const SimulationOptions& options_in)
      : scene(scene_in), robot(robot_in), options(options_in) {}

  ~World() {
    if (contact_group != nullptr) dJointGroupDestroy(contact_group);
    for (dGeomID geom : geoms) dGeomDestroy(geom);
    if (object_geom != nullptr) dGeomDestroy(object_geom);
    if (object_data != nullptr) dGeomTriMeshDataDestroy(object_data);
    if (ground != nullptr) dGeomDestroy(ground);
    if (robot_space != nullptr) dSpaceDestroy(robot_space);
    if (world != nullptr) dWorldDestroy(world);   // destroys bodies and joints
  }

  void build_bodies();
  void build_joints();
  void build_geoms();
  void build_object(const TriangleMesh& mesh);
  void check_object_clear_of_robot();

  Eigen::Isometry3d body_pose(int body) const {
    return to_isometry(dBodyGetPosition(bodies[body]), dBodyGetRotation(bodies[body]));
  }
  Eigen::Isometry3d link_pose(int link) const {
    const int body = link_body[link];
    return body < 0 ? X_BodyLink[link] : body_pose(body) * X_BodyLink[link];
  }
  dBodyID link_ode_body(int link) const { return link_body[link] < 0 ? nullptr : bodies[link_body[link]]; }
  Eigen::Vector3d rcp_position(Rcp rcp) const {
    const RobotControlPoint& point = robot.control_point(rcp);
    return link_pose(point.link) * point.offset_L;
  }
  Eigen::Vector3d rcp_velocity(Rcp rcp) const {
    const RobotControlPoint& point = robot.control_point(rcp);
    const dBodyID body = link_ode_body(point.link);
    if (body == nullptr) return Eigen::Vector3d::Zero();
    const Eigen::Vector3d p = rcp_position(rcp);
    dVector3 velocity;
    dBodyGetPointVel(body, p.x(), p.y(), p.z(), velocity);
    return to_vector(velocity);
  }
  Eigen::Vector3d sensor_normal(Sensor sensor) const {
    const RobotSensor& area = robot.sensor(sensor);
    return link_pose(area.link).linear() * area.pad_normal_L;
  }
  double joint_angle(int dof) const { return dJointGetHingeAngle(hinges[dof]); }

  void set_configuration(const Eigen::VectorXd& q);
  void apply_command(const ControlCommand& command);
  void limit_joint_speeds();
  void warm_start_hinges();
  // Every dynamic body's pose, velocity and accumulated force (the hinge
  // warm start): the state a step is solved from.
  struct BodyState {
    dBodyID body;
    std::array<dReal, 19> x;
  };
  std::vector<BodyState> save_bodies() const;
  static void restore_bodies(const std::vector<BodyState>& saved);
  void solve_step();
  void recover_step(const std::vector<BodyState>& before, unsigned long random_before, const std::string& problem);
  std::string state_problem() const;
  void collide();
  void physics_step(const ControlCommand& command);
  static void near_callback(void* data, dGeomID a, dGeomID b);
  void handle_pair(dGeomID a, dGeomID b);
  void use_surface_normal(dContact& contact, bool object_is_first, bool sensor_pad) const;
  Eigen::Vector3d on_touched_triangle(const dContact& contact, bool object_is_first) const;
  void sense(dGeomID sensor_geom, const GeomInfo& info, const dContact& contact, bool object_is_first);
  void finish_readings();
  int touched_triangle(const dContact& contact, bool object_is_first) const;
};

void Simulation::World::build_bodies() {
  const std::vector<RobotLink>& links = robot.links();
  const int link_count = static_cast<int>(links.size());
  // Build at the zero configuration: ODE measures hinge angles from the
  // configuration at joint creation, so zero there means zero in the URDF.
  const std::vector<Eigen::Isometry3d> X_WL = link_poses(robot, X_WBase, Eigen::VectorXd::Zero(robot.dof_count()));
  link_body.assign(link_count, -1);
  X_BodyLink.assign(link_count, Eigen::Isometry3d::Identity());
  std::vector<int> group_root(link_count, 0);
  for (int link = 1; link < link_count; ++link) {
    const RobotJoint& joint = robot.joints()[links[link].parent_joint];
    group_root[link] = joint.type == JointType::fixed ? group_root[joint.parent_link] : link;
  }
  // Bodies in link order; the root's group is welded to the world.
  std::vector<int> body_of_root(link_count, -1);
  for (int link = 0; link < link_count; ++link) {
    const int root = group_root[link];
    if (root == robot.root_link()) continue;
    if (body_of_root[root] < 0) {
      body_of_root[root] = static_cast<int>(bodies.size());
      bodies.push_back(nullptr);
      body_names.push_back(links[root].name);
    }
    link_body[link] = body_of_root[root];
  }
  // Lumped mass of each body about its centre of mass, in the group root's axes.
  const int body_count = static_cast<int>(bodies.size());
  std::vector<double> mass(body_count, 0.0);
  std::vector<Eigen::Vector3d> com_W(body_count, Eigen::Vector3d::Zero());
  for (int link = 0; link < link_count; ++link) {
    const int body = link_body[link];
    if (body < 0) continue;
    mass[body] += links[link].mass;
    com_W[body] += links[link].mass * (X_WL[link] * links[link].com_L);
  }
  std::vector<Eigen::Isometry3d> X_WBody(body_count, Eigen::Isometry3d::Identity());
  for (int link = 0; link < link_count; ++link) {
    const int body = link_body[link];
    if (body < 0 || group_root[link] != link) continue;
    if (!(mass[body] > 0.0)) {
      throw InputError(robot.urdf_path() + ": link \"" + links[link].name +
                       "\" moves on a revolute joint but has no mass (nor any link welded to it)");
    }
    X_WBody[body].linear() = X_WL[link].linear();
    X_WBody[body].translation() = com_W[body] / mass[body];
  }
  std::vector<Eigen::Matrix3d> inertia_B(body_count, Eigen::Matrix3d::Zero());
  for (int link = 0; link < link_count; ++link) {
    const int body = link_body[link];
    if (body < 0) {
      X_BodyLink[link] = X_WL[link];
      continue;
    }
    X_BodyLink[link] = X_WBody[body].inverse() * X_WL[link];
    const Eigen::Matrix3d R_BL = X_BodyLink[link].linear();
    const Eigen::Vector3d d = X_BodyLink[link] * links[link].com_L;   // link COM relative to the body COM
    inertia_B[body] += R_BL * links[link].inertia_L * R_BL.transpose() +
                       links[link].mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  // Armature: the rotor inertia a joint drive reflects onto its link, about
  // the joint axis. It also keeps the light finger links from being
  // ill-conditioned against the heavy arm in the iterative solve.
  for (int dof = 0; dof < robot.dof_count(); ++dof) {
    const RobotJoint& joint = robot.dof_joint(dof);
    const int body = link_body[joint.child_link];
    const Eigen::Vector3d axis_B = X_BodyLink[joint.child_link].linear() * joint.axis_J;
    inertia_B[body] += options.joint_armature * axis_B * axis_B.transpose();
  }
  // Which bodies belong to the hand: the palm's and everything below it.
  hand_body.assign(body_count, false);
  const int palm = robot.palm_link();
  for (int link = 0; link < link_count; ++link) {
    for (int up = link; up >= 0;) {
      if (up == palm) {
        if (link_body[link] >= 0) hand_body[link_body[link]] = true;
        break;
      }
      const int joint = links[up].parent_joint;
      up = joint < 0 ? -1 : robot.joints()[joint].parent_link;
    }
  }
  // Finger inertia: a 20 g distal link has ~4e-6 kg m^2 about its centre of
  // mass (at the fingertip), two orders of magnitude less than the palm.
  // Against the heavy arm such links make ODE's iterative solve converge
  // badly (QuickStep has no warm start): the hinges twist off their axes and
  // the stops are overrun. An inertia added about every axis of each finger
  // body conditions the solve (docs/robot.md, "Joint stops").
  for (int body = 0; body < body_count; ++body) {
    if (hand_body[body] && body != link_body[palm]) {
      inertia_B[body] += options.finger_inertia * Eigen::Matrix3d::Identity();
    }
    // The light wrist links, likewise (SimulationOptions::arm_inertia).
    if (!hand_body[body]) inertia_B[body] += options.arm_inertia * Eigen::Matrix3d::Identity();
  }
  for (int body = 0; body < body_count; ++body) {
    dBodyID id = dBodyCreate(world);
    dMass m;
    dMassSetZero(&m);
    const Eigen::Matrix3d& I = inertia_B[body];
    dMassSetParameters(&m, mass[body], 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    dBodySetMass(id, &m);
    const Eigen::Vector3d p = X_WBody[body].translation();
    dBodySetPosition(id, p.x(), p.y(), p.z());
    dMatrix3 rotation;
    to_ode_rotation(X_WBody[body].linear(), rotation);
    dBodySetRotation(id, rotation);
    dBodySetAutoDisableFlag(id, 0);
    dBodySetGravityMode(id, options.robot_gravity_compensation ? 0 : 1);
    // Finite rotation mode keeps fast-spinning light fingers accurate.
    dBodySetFiniteRotationMode(id, 1);
    bodies[body] = id;
  }
}

void Simulation::World::build_joints() {
  const int body_count = static_cast<int>(bodies.size());
  adjacent.assign(body_count, std::vector<bool>(body_count, false));
  hinges.assign(robot.dof_count(), nullptr);
  hinge_feedback.assign(robot.dof_count(), dJointFeedback{});
  preload_force_W.assign(robot.dof_count(), Eigen::Vector3d::Zero());
  preload_torque_W.assign(robot.dof_count(), Eigen::Vector3d::Zero());
  joint_motors.assign(robot.dof_count(), nullptr);
  for (int dof = 0; dof < robot.dof_count(); ++dof) {
    const RobotJoint& joint = robot.dof_joint(dof);
    const int child = link_body[joint.child_link];
    const int parent = link_body[joint.parent_link];
    TG_DEMAND(child >= 0);
    dJointID hinge = dJointCreateHinge(world, nullptr);
    dJointAttach(hinge, bodies[child], parent < 0 ? nullptr : bodies[parent]);
    const Eigen::Isometry3d X_WC = link_pose(joint.child_link);
    const Eigen::Vector3d anchor = X_WC.translation();
    const Eigen::Vector3d axis = X_WC.linear() * joint.axis_J;
    dJointSetHingeAnchor(hinge, anchor.x(), anchor.y(), anchor.z());
    dJointSetHingeAxis(hinge, axis.x(), axis.y(), axis.z());
    dJointSetHingeParam(hinge, dParamLoStop, joint.lower);
    dJointSetHingeParam(hinge, dParamHiStop, joint.upper);
    dJointSetHingeParam(hinge, dParamStopERP, options.joint_stop_erp);
    dJointSetHingeParam(hinge, dParamStopCFM, options.joint_stop_cfm);
    dJointSetHingeParam(hinge, dParamBounce, 0.0);
    hinges[dof] = hinge;
    dJointSetFeedback(hinge, &hinge_feedback[dof]);
    dJointID motor = dJointCreateAMotor(world, nullptr);
    dJointAttach(motor, bodies[child], parent < 0 ? nullptr : bodies[parent]);
    dJointSetAMotorMode(motor, dAMotorUser);
    dJointSetAMotorNumAxes(motor, 1);
    dJointSetAMotorAxis(motor, 0, 1, axis.x(), axis.y(), axis.z());   // fixed in the child body
    dJointSetAMotorParam(motor, dParamVel, 0.0);
    dJointSetAMotorParam(motor, dParamFMax, joint.friction);
    joint_motors[dof] = motor;
    if (parent >= 0) {
      adjacent[child][parent] = true;
      adjacent[parent][child] = true;
    }
  }
  // Virtual actuators, enabled only while commanded.
  for (int r = 0; r < kRcpCount; ++r) {
    const int link = robot.control_point(static_cast<Rcp>(r)).link;
    const dBodyID body = link_ode_body(link);
    if (body == nullptr) {
      throw InputError(robot.urdf_path() + ": control point " + rcp_name(static_cast<Rcp>(r)) + " sits on link \"" +
                       robot.links()[link].name + "\", which is welded to the world");
    }
    dJointID motor = dJointCreateLMotor(world, nullptr);
    dJointAttach(motor, body, nullptr);
    dJointSetLMotorNumAxes(motor, 3);
    dJointSetLMotorAxis(motor, 0, 0, 1, 0, 0);
    dJointSetLMotorAxis(motor, 1, 0, 0, 1, 0);
    dJointSetLMotorAxis(motor, 2, 0, 0, 0, 1);
    const double force = r == static_cast<int>(Rcp::tcp) ? options.tcp_max_force : options.fingertip_max_force;
    dJointSetLMotorParam(motor, dParamFMax, force);
    dJointSetLMotorParam(motor, dParamFMax2, force);
    dJointSetLMotorParam(motor, dParamFMax3, force);
    dJointDisable(motor);
    rcp_motors[r] = motor;
  }
  palm_motor = dJointCreateAMotor(world, nullptr);
  dJointAttach(palm_motor, link_ode_body(robot.tcp_link()), nullptr);
  dJointSetAMotorMode(palm_motor, dAMotorUser);
  dJointSetAMotorNumAxes(palm_motor, 3);
  dJointSetAMotorAxis(palm_motor, 0, 0, 1, 0, 0);
  dJointSetAMotorAxis(palm_motor, 1, 0, 0, 1, 0);
  dJointSetAMotorAxis(palm_motor, 2, 0, 0, 0, 1);
  dJointSetAMotorParam(palm_motor, dParamFMax, options.palm_max_torque);
  dJointSetAMotorParam(palm_motor, dParamFMax2, options.palm_max_torque);
  dJointSetAMotorParam(palm_motor, dParamFMax3, options.palm_max_torque);
  dJointDisable(palm_motor);
}

void Simulation::World::build_geoms() {
  robot_space = dSimpleSpaceCreate(nullptr);
  const std::vector<RobotLink>& links = robot.links();
  for (std::size_t link = 0; link < links.size(); ++link) {
    for (const RobotShape& shape : links[link].shapes) {
      dGeomID geom = nullptr;
      switch (shape.kind) {
        case RobotShape::Kind::box:
          geom = dCreateBox(robot_space, shape.box_size.x(), shape.box_size.y(), shape.box_size.z());
          break;
        case RobotShape::Kind::sphere:
          geom = dCreateSphere(robot_space, shape.radius);
          break;
        case RobotShape::Kind::capsule:
          geom = dCreateCapsule(robot_space, shape.radius, shape.length - 2.0 * shape.radius);
          break;
      }
      const int body = link_body[link];
      const Eigen::Isometry3d X = X_BodyLink[link] * shape.X_LS;   // in the body frame, or the world
      dMatrix3 rotation;
      to_ode_rotation(X.linear(), rotation);
      if (body >= 0) {
        dGeomSetBody(geom, bodies[body]);
        dGeomSetOffsetPosition(geom, X.translation().x(), X.translation().y(), X.translation().z());
        dGeomSetOffsetRotation(geom, rotation);
      } else {
        dGeomSetPosition(geom, X.translation().x(), X.translation().y(), X.translation().z());
        dGeomSetRotation(geom, rotation);
      }
      geom_info.push_back(GeomInfo{GeomKind::robot, static_cast<int>(link), body, shape.sensor, &shape});
      dGeomSetData(geom, reinterpret_cast<void*>(geom_info.size()));
      geoms.push_back(geom);
    }
  }
  if (options.ground) {
    ground = dCreatePlane(nullptr, 0, 0, 1, 0);
    geom_info.push_back(GeomInfo{GeomKind::ground, -1, -1, std::nullopt});
    dGeomSetData(ground, reinterpret_cast<void*>(geom_info.size()));
  }
}

void Simulation::World::build_object(const TriangleMesh& mesh_in) {
  TriangleMesh mesh = mesh_in;
  for (Eigen::Vector3d& v : mesh.vertices) v *= scene.object.scale;
  if (options.max_object_triangles > 0 && static_cast<int>(mesh.triangle_count()) > options.max_object_triangles) {
    SimulationCopy copy = simulation_copy(mesh, static_cast<std::size_t>(options.max_object_triangles),
                                          scene.object.mesh, scene.seed);
    simplification_error = copy.hausdorff;
    if (!copy.note.empty()) std::fprintf(stderr, "note: %s\n", copy.note.c_str());
    mesh = std::move(copy.mesh);
  }
  object_mesh_O = mesh;
  object_triangle_normals_O.clear();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n =
        (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    object_triangle_normals_O.push_back(n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero());
  }
  const MeshTopology topology = mesh_topology(mesh);
  object_normals_outward = topology.closed();
  if (topology.closed() && topology.signed_volume < 0.0) {
    for (Eigen::Vector3d& n : object_triangle_normals_O) n = -n;
  }

  const Eigen::Matrix3d R_WO = scene.object.orientation.toRotationMatrix();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();   // vertex shift into the geom frame
  MassProperties mass;
  if (options.object_mode == ObjectMode::fixture) {
    const ObjectMass object = object_mass(mesh, scene.object);
    for (const std::string& warning : object.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    mass = object.properties;
    object_com_O = mass.com;
    offset = -mass.com;
  }
  object_vertices.clear();
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) object_vertices.push_back(static_cast<float>(v[k] + offset[k]));
  }
  object_indices.clear();
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) object_indices.push_back(static_cast<dTriIndex>(t[k]));
  }
  object_data = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildSingle(object_data, object_vertices.data(), 3 * sizeof(float),
                              static_cast<int>(mesh.vertex_count()), object_indices.data(),
                              static_cast<int>(object_indices.size()), 3 * sizeof(dTriIndex));
  object_geom = dCreateTriMesh(nullptr, object_data, nullptr, nullptr, nullptr);
  geom_info.push_back(GeomInfo{GeomKind::object, -1, -1, std::nullopt});
  dGeomSetData(object_geom, reinterpret_cast<void*>(geom_info.size()));
  dMatrix3 rotation;
  to_ode_rotation(R_WO, rotation);
  if (options.object_mode == ObjectMode::fixed) {
    const Eigen::Vector3d& p = scene.object.position;
    dGeomSetPosition(object_geom, p.x(), p.y(), p.z());
    dGeomSetRotation(object_geom, rotation);
    return;
  }
  object_body = dBodyCreate(world);
  dMass m;
  dMassSetZero(&m);
  const Eigen::Matrix3d& I = mass.inertia;
  dMassSetParameters(&m, mass.mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
  dBodySetMass(object_body, &m);
  const Eigen::Vector3d com_W = scene.object.position + R_WO * mass.com;
  dBodySetPosition(object_body, com_W.x(), com_W.y(), com_W.z());
  dBodySetRotation(object_body, rotation);
  dBodySetAutoDisableFlag(object_body, 0);
  dGeomSetBody(object_geom, object_body);
  fixture = dJointCreateFixed(world, nullptr);
  dJointAttach(fixture, object_body, nullptr);
  dJointSetFixed(fixture);
}

// A scene whose object overlaps the robot at the start (a wrong position, or a
// mesh in the wrong unit: 100 times too large it surrounds the arm) would run
// without a single contact, or with the links stuck in the object: refused.
void Simulation::World::check_object_clear_of_robot() {
  const std::string source = scene.source.empty() ? scene.object.mesh : scene.source;
  Eigen::Vector3d low_O, high_O;
  bounding_box(object_mesh_O, low_O, high_O);
  const Eigen::Vector3d size = high_O - low_O;
  std::ostringstream size_text;
  size_text << std::fixed << std::setprecision(2) << size.x() << " x " << size.y() << " x " << size.z() << " m";
  // The mesh frame as the scene places it (also the fixture's pose at the start).
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = scene.object.orientation.toRotationMatrix();
  X_WO.translation() = scene.object.position;
  dContactGeom contact;
  for (std::size_t g = 0; g < geoms.size(); ++g) {
    const GeomInfo& info = geom_info[reinterpret_cast<std::uintptr_t>(dGeomGetData(geoms[g])) - 1];
    const std::string link = "link " + robot.links()[info.link].name;
    if (dCollide(object_geom, geoms[g], 1, &contact, sizeof(dContactGeom)) > 0) {
      throw InputError(source + ": the object intersects the robot at its initial configuration (" + link +
                       "; object " + size_text.str() + ")");
    }
    // A link wholly inside the object touches no triangle: test its centre.
    const Eigen::Vector3d p_O = X_WO.inverse() * to_vector(dGeomGetPosition(geoms[g]));
    const bool in_box = (p_O.array() >= low_O.array()).all() && (p_O.array() <= high_O.array()).all();
    if (in_box && std::abs(winding_number(object_mesh_O, p_O)) > 0.5) {
      throw InputError(source + ": the object encloses the robot at its initial configuration (" + link + "; object " +
                       size_text.str() + ": a mesh in the wrong unit or scale?)");
    }
  }
}

void Simulation::World::set_configuration(const Eigen::VectorXd& q) {
  TG_DEMAND(q.size() == robot.dof_count());
  const std::vector<Eigen::Isometry3d> X_WL = link_poses(robot, X_WBase, q);
  for (std::size_t link = 0; link < X_WL.size(); ++link) {
    const int body = link_body[link];
    if (body < 0) continue;
    // Any link of the body fixes its pose; take each (they agree).
    const Eigen::Isometry3d X_WBody = X_WL[link] * X_BodyLink[link].inverse();
    const Eigen::Vector3d p = X_WBody.translation();
    dBodySetPosition(bodies[body], p.x(), p.y(), p.z());
    dMatrix3 rotation;
    to_ode_rotation(X_WBody.linear(), rotation);
    dBodySetRotation(bodies[body], rotation);
    dBodySetLinearVel(bodies[body], 0, 0, 0);
    dBodySetAngularVel(bodies[body], 0, 0, 0);
  }
  // At rest: no hinge force to carry over.
  for (int dof = 0; dof < robot.dof_count(); ++dof) {
    hinge_feedback[dof] = dJointFeedback{};
    preload_force_W[dof].setZero();
    preload_torque_W[dof].setZero();
  }
}

void Simulation::World::apply_command(const ControlCommand& command) {
  TG_DEMAND(!(command.palm_orientation_W && command.palm_angular_velocity_W));
  if (command.joint_targets) {
    // Controller-free motion: joint motors only.
    TG_DEMAND(command.joint_targets->size() == robot.dof_count());
    for (dJointID motor : rcp_motors) dJointDisable(motor);
    dJointDisable(palm_motor);
    for (int dof = 0; dof < robot.dof_count(); ++dof) {
      const RobotJoint& joint = robot.dof_joint(dof);
      const double target = std::clamp((*command.joint_targets)[dof], joint.lower, joint.upper);
      const double speed = std::clamp(options.joint_position_gain * (target - joint_angle(dof)), -joint.velocity,
                                      joint.velocity);
      dJointSetAMotorParam(joint_motors[dof], dParamVel, speed);
      dJointSetAMotorParam(joint_motors[dof], dParamFMax, joint.effort);
    }
    return;
  }
  // Joint friction and damping everywhere, replaced by position control on
  // commanded fingers. Damping goes into the zero-velocity motor's force
  // bound (Coulomb + viscous, b |w|): implicit, so stable for any damping,
  // where an explicit torque -b w on a light finger link is not.
  for (int dof = 0; dof < robot.dof_count(); ++dof) {
    const RobotJoint& joint = robot.dof_joint(dof);
    dJointSetAMotorParam(joint_motors[dof], dParamVel, 0.0);
    dJointSetAMotorParam(joint_motors[dof], dParamFMax,
                         joint.friction + joint.damping * std::abs(dJointGetHingeAngleRate(hinges[dof])));
  }
  std::array<bool, kRcpCount> direct{};
  for (int f = 0; f < kFingerCount; ++f) {
    const auto& targets = command.finger_joint_targets[f];
    if (!targets) continue;
    const RobotFinger& finger = robot.finger(static_cast<Sensor>(f));
    TG_DEMAND(targets->size() == finger.dofs.size());
    direct[f] = true;
    for (std::size_t k = 0; k < finger.dofs.size(); ++k) {
      const int dof = finger.dofs[k];
      const RobotJoint& joint = robot.dof_joint(dof);
      const double target = std::clamp((*targets)[k], joint.lower, joint.upper);
      const double speed = std::clamp(options.joint_position_gain * (target - joint_angle(dof)), -joint.velocity,
                                      joint.velocity);
      dJointSetAMotorParam(joint_motors[dof], dParamVel, speed);
      dJointSetAMotorParam(joint_motors[dof], dParamFMax, joint.effort);
    }
  }
  for (int r = 0; r < kRcpCount; ++r) {
    const auto& velocity = command.rcp_velocity_W[r];
    dJointID motor = rcp_motors[r];
    if (!velocity || direct[r]) {
      dJointDisable(motor);
      continue;
    }
    // ODE's linear motor drives the body's centre of mass; the robot
    // description puts the centre of mass of each RCP's body at the RCP
    // (docs/robot.md), so the RCP moves at the command. (Feeding the motor
    // v - w x r for an offset RCP makes a positive feedback through w that
    // spins the light fingers.)
    const Eigen::Vector3d& v_com = *velocity;
    dJointEnable(motor);
    const double force = command.rcp_max_force[r].value_or(
        r == static_cast<int>(Rcp::tcp) ? options.tcp_max_force : options.fingertip_max_force);
    TG_DEMAND(force > 0.0);
    dJointSetLMotorParam(motor, dParamFMax, force);
    dJointSetLMotorParam(motor, dParamFMax2, force);
    dJointSetLMotorParam(motor, dParamFMax3, force);
    dJointSetLMotorParam(motor, dParamVel, v_com.x());
    dJointSetLMotorParam(motor, dParamVel2, v_com.y());
    dJointSetLMotorParam(motor, dParamVel3, v_com.z());
  }
  std::optional<Eigen::Vector3d> omega_W = command.palm_angular_velocity_W;
  if (command.palm_orientation_W) {
    const Eigen::Quaterniond current(link_pose(robot.tcp_link()).linear());
    Eigen::Vector3d omega = options.palm_orientation_gain * rotation_error(current, command.palm_orientation_W->normalized());
    if (omega.norm() > options.max_palm_angular_speed) omega *= options.max_palm_angular_speed / omega.norm();
    omega_W = omega;
  }
  if (omega_W) {
    dJointEnable(palm_motor);
    dJointSetAMotorParam(palm_motor, dParamVel, omega_W->x());
    dJointSetAMotorParam(palm_motor, dParamVel2, omega_W->y());
    dJointSetAMotorParam(palm_motor, dParamVel3, omega_W->z());
  } else {
    dJointDisable(palm_motor);
  }
}

void Simulation::World::limit_joint_speeds() {
  // VMC pushes a fingertip with a bounded force; near a stretched (singular)
  // finger that force folds the joints at tens of rad/s, and ODE engages a
  // stop only after the joint has passed it (0.08 rad per 4 ms step at
  // 20 rad/s). A joint faster than its drive's speed limit is braked by its
  // motor, with the drive's torque bound, to that limit, but never toward
  // the stop ahead faster than reaches it in one step: braking "to the
  // limit" at a stop pushed the joint into it with the full drive torque.
  const double h = scene.physics.time_step;
  for (int dof = 0; dof < robot.dof_count(); ++dof) {
    const RobotJoint& joint = robot.dof_joint(dof);
    const double limit = options.joint_speed_limit_factor * joint.velocity;
    const double rate = dJointGetHingeAngleRate(hinges[dof]);
    if (std::abs(rate) <= limit) continue;
    const double q = joint_angle(dof);
    const double target = rate > 0.0 ? std::min(limit, std::max(0.0, (joint.upper - q) / h))
                                     : -std::min(limit, std::max(0.0, (q - joint.lower) / h));
    dJointSetAMotorParam(joint_motors[dof], dParamVel, target);
    dJointSetAMotorParam(joint_motors[dof], dParamFMax, joint.effort);
  }
}

// QuickStep starts every step's constraint forces from zero, and 40
// iterations do not carry them through the arm and finger chains: the hinges
// twisted off their axes. A hinge's five bilateral rows (anchor and axis
// direction) take any force, so the force they carried in the last step can
// be applied beforehand as an equal and opposite pair on the two bodies; the
// solver then finds only the change, and the total is the same solution.
// ODE's feedback reports the solver's share only, so the pair accumulates.
void Simulation::World::warm_start_hinges() {
  if (options.hinge_warm_start <= 0.0) return;
  for (int dof = 0; dof < robot.dof_count(); ++dof) {
    const dJointID hinge = hinges[dof];
    const dBodyID child = dJointGetBody(hinge, 0);
    const dBodyID parent = dJointGetBody(hinge, 1);
    dVector3 anchor_child, anchor_parent, axis_ode;
    dJointGetHingeAnchor(hinge, anchor_child);
    dJointGetHingeAnchor2(hinge, anchor_parent);
    dJointGetHingeAxis(hinge, axis_ode);
    const Eigen::Vector3d p_child = to_vector(anchor_child), p_parent = to_vector(anchor_parent);
    const Eigen::Vector3d axis = to_vector(axis_ode);
    // The last step's force on the child: f at the anchor plus a torque t
    // about the child's centre of mass. Without the moment of f, t is the
    // angular rows' torque (perpendicular to the axis) plus the stop's (along
    // it, one-sided: not carried over).
    const dJointFeedback& feedback = hinge_feedback[dof];
    const Eigen::Vector3d f = to_vector(feedback.f1);
    const Eigen::Vector3d r = p_child - to_vector(dBodyGetPosition(child));
    const Eigen::Vector3d t = to_vector(feedback.t1) - r.cross(f);
    Eigen::Vector3d& F = preload_force_W[dof];
    Eigen::Vector3d& T = preload_torque_W[dof];
    F = options.hinge_warm_start * (F + f);
    T = options.hinge_warm_start * (T + t);
    T -= T.dot(axis) * axis;
    dBodyAddForceAtPos(child, F.x(), F.y(), F.z(), p_child.x(), p_child.y(), p_child.z());
    dBodyAddTorque(child, T.x(), T.y(), T.z());
    if (parent != nullptr) {
      dBodyAddForceAtPos(parent, -F.x(), -F.y(), -F.z(), p_parent.x(), p_parent.y(), p_parent.z());
      dBodyAddTorque(parent, -T.x(), -T.y(), -T.z());
    }
  }
}

std::vector<Simulation::World::BodyState> Simulation::World::save_bodies() const {
  std::vector<BodyState> saved;
  saved.reserve(bodies.size() + 1);
  for (dBodyID body : bodies) saved.push_back(BodyState{body, {}});
  if (object_body != nullptr) saved.push_back(BodyState{object_body, {}});
  for (BodyState& s : saved) {
    const dReal* parts[6] = {dBodyGetPosition(s.body), dBodyGetQuaternion(s.body), dBodyGetLinearVel(s.body),
                             dBodyGetAngularVel(s.body), dBodyGetForce(s.body), dBodyGetTorque(s.body)};
    const int sizes[6] = {3, 4, 3, 3, 3, 3};
    for (int part = 0, k = 0; part < 6; ++part) {
      for (int i = 0; i < sizes[part]; ++i) s.x[k++] = parts[part][i];
    }
  }
  return saved;
}

void Simulation::World::restore_bodies(const std::vector<BodyState>& saved) {
  for (const BodyState& s : saved) {
    const dReal* x = s.x.data();
    dBodySetPosition(s.body, x[0], x[1], x[2]);
    const dQuaternion quaternion = {x[3], x[4], x[5], x[6]};
    dBodySetQuaternion(s.body, quaternion);
    dBodySetLinearVel(s.body, x[7], x[8], x[9]);
    dBodySetAngularVel(s.body, x[10], x[11], x[12]);
    dBodySetForce(s.body, x[13], x[14], x[15]);
    dBodySetTorque(s.body, x[16], x[17], x[18]);
  }
}

// One dWorldQuickStep, solved again when a joint stop was hit or did not
// hold (SimulationOptions::stop_resolves). ODE's constraint reordering draws
// from ODE's global dRand; each simulation keeps its own state so that runs
// are reproducible, and a re-solve starts from the same state.
void Simulation::World::solve_step() {
  const double h = scene.physics.time_step;
  const unsigned long seed = random_state;
  if (options.stop_resolves == 0) {
    dRandSetSeed(seed);
    dWorldQuickStep(world, h);
    random_state = dRandGetSeed();
    return;
  }
  // The state a re-solve starts from; the contact joints stay.
  const std::vector<BodyState> saved = save_bodies();
  const int dofs = robot.dof_count();
  std::vector<double> q0(dofs);
  for (int dof = 0; dof < dofs; ++dof) q0[dof] = joint_angle(dof);
  const double t = options.stop_resolve_threshold;
  std::vector<bool> driven(dofs, false);
  bool resolved = false;
  for (int solve = 0;; ++solve) {
    dRandSetSeed(seed);
    dWorldQuickStep(world, h);
    random_state = dRandGetSeed();
    if (solve == options.stop_resolves) break;
    bool again = false;
    bool not_held = false;  // a stop engaged at the start, or a driven joint, did not hold
    for (int dof = 0; dof < dofs; ++dof) {
      const RobotJoint& joint = robot.dof_joint(dof);
      const double q = joint_angle(dof);
      const bool below = q < joint.lower - t, above = q > joint.upper + t;
      if (!below && !above) continue;
      // Past the stop at the start (ODE's stop was engaged) and pushed deeper:
      // the solve did not hold it.
      if (q0[dof] <= joint.lower || q0[dof] >= joint.upper) {
        if (std::abs(q - q0[dof]) > t && (below ? q < q0[dof] : q > q0[dof])) again = not_held = true;
        continue;
      }
      again = true;
      if (driven[dof]) {
        not_held = true;
        continue;
      }
      // Inside at the start: the joint hit the stop during the step. Solve
      // again with its hinge's motor (unused otherwise; no stop is engaged
      // inside the range) driving it to arrive at the stop, half the
      // threshold past it so that ODE's stop is engaged in the next step (a
      // joint left exactly at its stop hit it again in every step).
      driven[dof] = true;
      const double arrival = below ? joint.lower - 0.5 * t : joint.upper + 0.5 * t;
      dJointSetHingeParam(hinges[dof], dParamVel, (arrival - q0[dof]) / h);
      dJointSetHingeParam(hinges[dof], dParamFMax, options.stop_impact_max_torque);
    }
    if (!again) break;
    // A joint newly driven to its stop needs no more iterations than the
    // step; a stop or a drive that did not hold gets stop_resolve_iterations.
    if (not_held) dWorldSetQuickStepNumIterations(world, options.stop_resolve_iterations);
    resolved = true;
    restore_bodies(saved);
  }
  if (resolved) dWorldSetQuickStepNumIterations(world, options.solver_iterations);
  for (int dof = 0; dof < dofs; ++dof) {
    if (driven[dof]) dJointSetHingeParam(hinges[dof], dParamFMax, 0.0);
  }
}

void Simulation::World::near_callback(void* data, dGeomID a, dGeomID b) {
  static_cast<World*>(data)->handle_pair(a, b);
}

void Simulation::World::handle_pair(dGeomID a, dGeomID b) {
  const GeomInfo& info_a = geom_info[reinterpret_cast<std::uintptr_t>(dGeomGetData(a)) - 1];
  const GeomInfo& info_b = geom_info[reinterpret_cast<std::uintptr_t>(dGeomGetData(b)) - 1];
  const dBodyID body_a = dGeomGetBody(a);
  const dBodyID body_b = dGeomGetBody(b);
  if (body_a == nullptr && body_b == nullptr) return;  // static against static
  if (info_a.kind == GeomKind::robot && info_b.kind == GeomKind::robot) {
    if (info_a.body < 0 || info_b.body < 0 || info_a.body == info_b.body) return;
    if (!options.hand_self_collision || !hand_body[info_a.body] || !hand_body[info_b.body]) return;
    if (adjacent[info_a.body][info_b.body]) return;
  }
  if (info_a.kind == GeomKind::robot && info_a.body < 0 && info_b.kind == GeomKind::ground) return;
  if (info_b.kind == GeomKind::robot && info_b.body < 0 && info_a.kind == GeomKind::ground) return;

  const int n = dCollide(a, b, options.max_contacts_per_geom_pair, &contact_buffer[0].geom, sizeof(dContact));
  if (n <= 0) return;
  const bool robot_object = (info_a.kind == GeomKind::robot && info_b.kind == GeomKind::object) ||
                            (info_b.kind == GeomKind::robot && info_a.kind == GeomKind::object);
  const GeomInfo& robot_info = info_a.kind == GeomKind::robot ? info_a : info_b;
  const dGeomID robot_geom = info_a.kind == GeomKind::robot ? a : b;
  for (int i = 0; i < n; ++i) {
    dContact& contact = contact_buffer[i];
    if (robot_object) use_surface_normal(contact, info_a.kind == GeomKind::object, robot_info.sensor.has_value());
    contact.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    contact.surface.mu = scene.physics.friction;
    contact.surface.soft_erp = options.contact_erp;
    contact.surface.soft_cfm = options.contact_cfm;
    if (robot_object && robot_info.sensor && *robot_info.sensor != Sensor::palm && options.fingertip_contact_stiffness > 0.0) {
      const double h = scene.physics.time_step;
      const double spring = h * options.fingertip_contact_stiffness + options.fingertip_contact_damping;
      contact.surface.soft_erp = h * options.fingertip_contact_stiffness / spring;
      contact.surface.soft_cfm = 1.0 / spring;
    }
    dJointID joint = dJointCreateContact(world, contact_group, &contact);
    dJointAttach(joint, body_a, body_b);
    if (robot_object) {
      object_contacts.push_back(
          RobotObjectContact{robot_info.link, robot_info.sensor, to_vector(contact.geom.pos), physics_steps});
      dJointSetFeedback(joint, &contact_feedback.emplace_back());
      // ODE reports forces per internal body slot: a joint with one body
      // (the static object) always has it in the first slot.
      const dBodyID object_body_here = info_a.kind == GeomKind::object ? body_a : body_b;
      const bool robot_is_first = object_body_here == nullptr || info_a.kind == GeomKind::robot;
      pending_forces.push_back(PendingForce{object_contacts.size() - 1, robot_is_first});
      if (robot_info.sensor) sense(robot_geom, robot_info, contact, info_a.kind == GeomKind::object);
    } else if (info_a.kind == GeomKind::robot || info_b.kind == GeomKind::robot) {
      ++other_contacts;
    }
  }
}

// The object triangle a robot-object contact touches (ODE's
// dContactGeom::side1/2 for the trimesh), or -1 when ODE names none.
int Simulation::World::touched_triangle(const dContact& contact, bool object_is_first) const {
  const int triangle = object_is_first ? contact.geom.side1 : contact.geom.side2;
  return triangle >= 0 && triangle < static_cast<int>(object_triangle_normals_O.size()) ? triangle : -1;
}

// Ideal sensing only (the ablation; it reads the object's mesh, which no
// sensor can): where a contact touches the object's surface. ODE's contact
// point lies inside the object by up to the penetration (measured: 2-5 mm
// for 0.4-2 % of the contacts on the receiver and the bunny, at fast
// impacts); it is moved to the nearest point of the touched triangle (the
// physics keeps ODE's point).
Eigen::Vector3d Simulation::World::on_touched_triangle(const dContact& contact, bool object_is_first) const {
  const Eigen::Vector3d p_W = to_vector(contact.geom.pos);
  const int triangle = touched_triangle(contact, object_is_first);
  if (triangle < 0) return p_W;
  // The trimesh's vertices are in the geom frame G (the COM frame for a dynamic object).
  const Eigen::Isometry3d X_WG = to_isometry(dGeomGetPosition(object_geom), dGeomGetRotation(object_geom));
  Eigen::Vector3d corners_W[3];
  for (int k = 0; k < 3; ++k) {
    const std::size_t v = object_indices[3 * static_cast<std::size_t>(triangle) + k];
    corners_W[k] = X_WG * Eigen::Vector3d(object_vertices[3 * v], object_vertices[3 * v + 1], object_vertices[3 * v + 2]);
  }
  return closest_point_on_triangle(p_W, corners_W[0], corners_W[1], corners_W[2]);
}

// The tactile reading of one contact point of a sensor geometry (the
// scene's TactileSensorModel). Ideal: the nearest point of the touched
// triangle, sensed at once. Otherwise ODE's contact point (between the two
// surfaces, by the penetration) projected onto the sensor's own surface and
// its taxel, with the model's noise; sensed in finish_readings() after the
// solve, when its normal force reaches the activation threshold. Every
// contact point draws the same numbers from the model's stream, so the
// threshold and the dropout do not shift later draws.
void Simulation::World::sense(dGeomID sensor_geom, const GeomInfo& info, const dContact& contact, bool object_is_first) {
  const TactileSensorModel& model = scene.sensor_model;
  const Sensor sensor = *info.sensor;
  // The sensor's geometry where ODE collided it (the shape's frame).
  const Eigen::Isometry3d X_WS = to_isometry(dGeomGetPosition(sensor_geom), dGeomGetRotation(sensor_geom));
  TactileContact reading{sensor, Eigen::Vector3d::Zero(), sensor_normal(sensor), physics_steps};
  if (model.ideal) {
    reading.p_W = on_touched_triangle(contact, object_is_first);
    const std::optional<SensorSurfacePoint> touched = sensor_surface_point(*info.shape, X_WS, reading.p_W);
    reading.surface_normal_W = touched ? touched->normal_W : reading.pad_normal_W;
    contacts.push_back(reading);
    touching[static_cast<int>(sensor)] = true;
    return;
  }
  // ODE's normal points into the first geom.
  const Eigen::Vector3d out_of_object_W = (object_is_first ? -1.0 : 1.0) * to_vector(contact.geom.normal);
  // A point on the capsule's axis (the object 9 mm deep in the finger) has
  // no direction: that candidate is not sensed, but draws like the others.
  const std::optional<SensorSurfacePoint> touched =
      sensor_surface_point(*info.shape, X_WS, to_vector(contact.geom.pos), model.taxel_pitch);
  const SensorSurfacePoint pressed = touched ? *touched : SensorSurfacePoint{X_WS.translation(), reading.pad_normal_W};
  const bool dropped = sensor_random.uniform() < model.dropout || !touched;
  // One draw per statement: the order of a call's arguments is unspecified
  // (z, y, x is the order GCC gave the recorded runs).
  Eigen::Vector3d offset;
  offset.z() = sensor_random.normal();
  offset.y() = sensor_random.normal();
  offset.x() = sensor_random.normal();
  const double tilt_1 = sensor_random.normal();
  const double tilt_2 = sensor_random.normal();
  reading.p_W = pressed.p_W + model.position_noise * offset;
  const Eigen::Vector3d tangent_1 = pressed.normal_W.unitOrthogonal();
  const Eigen::Vector3d tangent_2 = pressed.normal_W.cross(tangent_1);
  const double sd = model.orientation_noise_deg * M_PI / 180.0;
  reading.surface_normal_W = (pressed.normal_W + sd * (tilt_1 * tangent_1 + tilt_2 * tangent_2)).normalized();
  pending_readings.push_back(PendingReading{reading, object_contacts.size() - 1, out_of_object_W, dropped});
}

// After the solve: the readings whose contact pressed the sensor with at
// least the activation force (the normal part of the contact joint's force
// on the robot) and were not dropped are sensed.
void Simulation::World::finish_readings() {
  for (const PendingReading& pending : pending_readings) {
    const double normal_force = -object_contacts[pending.contact].force_on_object_W.dot(pending.out_of_object_W);
    if (pending.dropped || !(normal_force >= scene.sensor_model.activation_force)) continue;
    contacts.push_back(pending.reading);
    touching[static_cast<int>(pending.reading.sensor)] = true;
  }
  pending_readings.clear();
}

// ODE's capsule-trimesh collider returns contact normals that can be tens of
// degrees off the touched surface (measured on the 5120-triangle sphere: 30-70
// degrees at the fingertips while grasping), so a pressing fingertip pushed
// the object sideways and a pinched sphere squirted out of the hand. A
// fingertip (convex) on the object's surface touches a triangle: that
// triangle's normal is the contact normal. ODE's convention: the normal points
// out of the second geom into the first.
//
// A link's box (any robot geometry but a sensor pad) also meets the object's
// edges and corners, and there the touched triangle's normal is not the
// direction that separates the two: ODE's is. Measured on the receiver (seed
// 103): the thumb base pressed on its edge got triangle normals 80-86 degrees
// off ODE's, nearly tangent to the penetration; the contact then pushed the
// thumb base sideways instead of out, every step's penetration correction
// along that normal added speed, and the thumb rotation joint spun up from 5
// to 60 rad/s in 8 steps until the watchdog stopped the run. So a box keeps
// ODE's normal when the triangle's is more than kBoxContactNormalMaxDeviationDeg
// off it (a face contact agrees within a few degrees).
constexpr double kBoxContactNormalMaxDeviationDeg = 60.0;

void Simulation::World::use_surface_normal(dContact& contact, bool object_is_first, bool sensor_pad) const {
  const int triangle = touched_triangle(contact, object_is_first);
  if (triangle < 0) return;
  const Eigen::Vector3d& n_O = object_triangle_normals_O[triangle];
  if (n_O.squaredNorm() == 0.0) return;
  const Eigen::Vector3d n_W = to_isometry(dGeomGetPosition(object_geom), dGeomGetRotation(object_geom)).linear() * n_O;
  // Out of the object into the robot.
  Eigen::Vector3d out_of_object_W = n_W;
  // An open or inconsistently wound mesh has no outside: take the side ODE chose.
  if (!object_normals_outward) {
    const Eigen::Vector3d ode_out_of_object_W = (object_is_first ? -1.0 : 1.0) * to_vector(contact.geom.normal);
    if (n_W.dot(ode_out_of_object_W) < 0.0) out_of_object_W = -n_W;
  }
  const Eigen::Vector3d normal_W = object_is_first ? Eigen::Vector3d(-out_of_object_W) : out_of_object_W;
  if (!sensor_pad &&
      normal_W.dot(to_vector(contact.geom.normal)) < std::cos(kBoxContactNormalMaxDeviationDeg * M_PI / 180.0)) {
    return;
  }
  for (int k = 0; k < 3; ++k) contact.geom.normal[k] = normal_W[k];
}

void Simulation::World::collide() {
  dJointGroupEmpty(contact_group);
  contact_feedback.clear();
  pending_forces.clear();
  pending_readings.clear();
  touching.fill(false);
  dSpaceCollide(robot_space, this, &World::near_callback);
  dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space), object_geom, this, &World::near_callback);
  if (ground != nullptr) {
    dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space), ground, this, &World::near_callback);
    if (object_body != nullptr) handle_pair(object_geom, ground);
  }
}

void Simulation::World::physics_step(const ControlCommand& command) {
  apply_command(command);
  limit_joint_speeds();
  warm_start_hinges();
  collide();
  const std::vector<BodyState> before = save_bodies();
  const unsigned long random_before = random_state;
  solve_step();
  if (const std::string problem = state_problem(); !problem.empty()) recover_step(before, random_before, problem);
  for (std::size_t i = 0; i < pending_forces.size(); ++i) {
    const dJointFeedback& feedback = contact_feedback[i];
    // The force on the robot's body, reversed; with a static object the
    // object has no body, so its side of the feedback is not set.
    const dReal* on_robot = pending_forces[i].robot_is_first ? feedback.f1 : feedback.f2;
    object_contacts[pending_forces[i].contact].force_on_object_W = -to_vector(on_robot);
  }
  finish_readings();
  ++physics_steps;
}

// The watchdog caught the step (a body too fast, or a non-finite state): a
// run that dies loses a whole exploration, so the step is solved once more
// from the state before it with the robot brought to rest (what a real
// robot's controller does on a velocity fault; the object keeps its motion)
// and stop_resolve_iterations. Counted (Simulation::recoveries()); only when
// that step too fails the watchdog has the run diverged.
void Simulation::World::recover_step(const std::vector<BodyState>& before, unsigned long random_before,
                                     const std::string& problem) {
  restore_bodies(before);
  random_state = random_before;
  for (dBodyID body : bodies) {
    dBodySetLinearVel(body, 0, 0, 0);
    dBodySetAngularVel(body, 0, 0, 0);
  }
  dWorldSetQuickStepNumIterations(world, options.stop_resolve_iterations);
  solve_step();
  dWorldSetQuickStepNumIterations(world, options.solver_iterations);
  if (const std::string again = state_problem(); !again.empty()) {
    diverged = true;
    throw WorkError("simulation diverged at step " + std::to_string(physics_steps) + " (control step " +
                    std::to_string(control_steps) + "): " + problem + "; solved again from rest: " + again);
  }
  ++recoveries;
}

std::string Simulation::World::state_problem() const {
  auto check_body = [&](dBodyID body, const std::string& name) -> std::string {
    const dReal* p = dBodyGetPosition(body);
    const dReal* q = dBodyGetQuaternion(body);
    const dReal* v = dBodyGetLinearVel(body);
    const dReal* w = dBodyGetAngularVel(body);
    std::string problem;
    if (!finite(p, 3) || !finite(q, 4) || !finite(v, 3) || !finite(w, 3)) {
      problem = "non-finite state";
    } else if (to_vector(v).norm() > options.max_linear_speed) {
      problem = "speed " + number_text(to_vector(v).norm()) + " m/s > max_linear_speed " +
                number_text(options.max_linear_speed);
    } else if (to_vector(w).norm() > options.max_angular_speed) {
      problem = "angular speed " + number_text(to_vector(w).norm()) + " rad/s > max_angular_speed " +
                number_text(options.max_angular_speed);
    }
    return problem.empty() ? problem : name + ": " + problem;
  };
  for (std::size_t body = 0; body < bodies.size(); ++body) {
    std::string problem = check_body(bodies[body], "link \"" + body_names[body] + "\"");
    if (!problem.empty()) return problem;
  }
  return object_body != nullptr ? check_body(object_body, "the object") : std::string();
}

// ---------------------------------------------------------------------------

Simulation::Simulation(const Scene& scene, const RobotModel& robot, const SimulationOptions& options)
    : Simulation(scene, robot, read_mesh(scene.object.mesh), options) {}

Simulation::Simulation(const Scene& scene, const RobotModel& robot, const TriangleMesh& object_mesh,
                       const SimulationOptions& options) {
  options.check();
  scene.sensor_model.check(scene.source);
  ensure_ode_initialised();
  world_ = std::make_unique<World>(scene, robot, options);
  World& w = *world_;
  // Its own stream: the scene's seed mixed with a constant, so that no other
  // seeded draw of the run (the estimate's error, ODE's) shares it.
  w.sensor_random = Random(scene.seed ^ 0x7ac71e5e45ed5eedULL);
  w.X_WBase = base_pose(scene.robot.base_position, scene.robot.base_yaw);
  w.random_state = static_cast<unsigned long>(scene.seed);
  w.world = dWorldCreate();
  dWorldSetGravity(w.world, 0, 0, -scene.physics.gravity);
  dWorldSetQuickStepNumIterations(w.world, options.solver_iterations);
  dWorldSetQuickStepW(w.world, options.solver_over_relaxation);
  dWorldSetContactMaxCorrectingVel(w.world, options.contact_max_correcting_speed);
  dWorldSetContactSurfaceLayer(w.world, options.contact_surface_layer);
  dWorldSetAutoDisableFlag(w.world, 0);
  w.contact_group = dJointGroupCreate(0);
  w.contact_buffer.resize(options.max_contacts_per_geom_pair);
  w.build_bodies();
  w.build_joints();
  w.build_geoms();
  w.build_object(object_mesh);
  w.set_configuration(robot.initial_configuration());
  w.check_object_clear_of_robot();
}

Simulation::~Simulation() = default;

void Simulation::step_control(const ControlCommand& command) {
  World& w = *world_;
  if (w.diverged) throw WorkError("simulation diverged earlier; it cannot continue");
  w.contacts.clear();
  w.object_contacts.clear();
  w.other_contacts = 0;
  for (int i = 0; i < w.scene.physics.steps_per_control_step; ++i) w.physics_step(command);
  ++w.control_steps;
}

void Simulation::reset_to_initial_configuration() { set_configuration(world_->robot.initial_configuration()); }

void Simulation::set_configuration(const Eigen::VectorXd& q) {
  TG_DEMAND(q.size() == world_->robot.dof_count());
  world_->set_configuration(q);
}

long Simulation::recoveries() const { return world_->recoveries; }
double Simulation::time() const { return world_->physics_steps * world_->scene.physics.time_step; }
long Simulation::control_step_index() const { return world_->control_steps; }
long Simulation::physics_step_index() const { return world_->physics_steps; }
double Simulation::control_period() const { return world_->scene.control_period(); }

Eigen::Vector3d Simulation::rcp_position_W(Rcp rcp) const { return world_->rcp_position(rcp); }
Eigen::Vector3d Simulation::rcp_velocity_W(Rcp rcp) const { return world_->rcp_velocity(rcp); }

Eigen::VectorXd Simulation::joint_angles() const {
  Eigen::VectorXd q(world_->robot.dof_count());
  for (int dof = 0; dof < q.size(); ++dof) q[dof] = world_->joint_angle(dof);
  return q;
}

Eigen::VectorXd Simulation::joint_velocities() const {
  Eigen::VectorXd rate(world_->robot.dof_count());
  for (int dof = 0; dof < rate.size(); ++dof) rate[dof] = dJointGetHingeAngleRate(world_->hinges[dof]);
  return rate;
}

PalmPose Simulation::palm_pose() const {
  const World& w = *world_;
  const Eigen::Isometry3d X_WT = w.link_pose(w.robot.tcp_link());
  PalmPose pose;
  pose.p_W = w.rcp_position(Rcp::tcp);
  pose.orientation_W = Eigen::Quaterniond(X_WT.linear());
  pose.normal_W = X_WT.linear() * w.robot.palm_normal_in_tcp();
  return pose;
}

Eigen::Vector3d Simulation::sensor_center_W(Sensor sensor) const {
  const RobotSensor& area = world_->robot.sensor(sensor);
  return world_->link_pose(area.link) * area.pad_center_L;
}

Eigen::Vector3d Simulation::sensor_normal_W(Sensor sensor) const { return world_->sensor_normal(sensor); }

std::vector<Eigen::Isometry3d> Simulation::link_poses_W() const {
  std::vector<Eigen::Isometry3d> poses(world_->robot.links().size());
  for (std::size_t link = 0; link < poses.size(); ++link) poses[link] = world_->link_pose(static_cast<int>(link));
  return poses;
}

const Eigen::VectorXd& Simulation::initial_configuration() const { return world_->robot.initial_configuration(); }
const Eigen::Isometry3d& Simulation::base_pose_W() const { return world_->X_WBase; }

const std::vector<TactileContact>& Simulation::contacts() const { return world_->contacts; }
bool Simulation::in_contact(Sensor sensor) const { return world_->touching[static_cast<int>(sensor)]; }
const std::vector<RobotObjectContact>& Simulation::robot_object_contacts() const { return world_->object_contacts; }
int Simulation::other_contact_count() const { return world_->other_contacts; }

ObjectMode Simulation::object_mode() const { return world_->options.object_mode; }

Eigen::Isometry3d Simulation::object_pose_W() const {
  const World& w = *world_;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  if (w.object_body == nullptr) {
    X_WO.linear() = w.scene.object.orientation.toRotationMatrix();
    X_WO.translation() = w.scene.object.position;
    return X_WO;
  }
  const Eigen::Isometry3d X_WCom = to_isometry(dBodyGetPosition(w.object_body), dBodyGetRotation(w.object_body));
  X_WO.linear() = X_WCom.linear();
  X_WO.translation() = X_WCom * (-w.object_com_O);
  return X_WO;
}

Eigen::Vector3d Simulation::object_velocity_W() const {
  if (world_->object_body == nullptr) return Eigen::Vector3d::Zero();
  return to_vector(dBodyGetLinearVel(world_->object_body));
}

bool Simulation::fixture_active() const { return world_->fixture != nullptr; }

void Simulation::release_fixture() {
  World& w = *world_;
  TG_DEMAND(w.options.object_mode == ObjectMode::fixture);
  TG_DEMAND(w.fixture != nullptr);
  dJointDestroy(w.fixture);
  w.fixture = nullptr;
}

TriangleMesh Simulation::object_mesh_W() const {
  TriangleMesh mesh = world_->object_mesh_O;
  const Eigen::Isometry3d X_WO = object_pose_W();
  for (Eigen::Vector3d& v : mesh.vertices) v = X_WO * v;
  return mesh;
}

double Simulation::object_simplification_error() const { return world_->simplification_error; }
const RobotModel& Simulation::robot() const { return world_->robot; }
const Scene& Simulation::scene() const { return world_->scene; }
const SimulationOptions& Simulation::options() const { return world_->options; }

}  // namespace tg
