#pragma once
// The inside of tg::Simulation (lib/sim only; callers include sim/simulation.h).
//
// Split as MuJoCo splits mjModel and mjData:
//   SimModel: what building the world made, constant afterwards: the scene,
//     the robot model (an own copy, so nothing can dangle), the options, the
//     grouping of links into rigid bodies, the geometry table, the object's
//     collision mesh, and the handles of the ODE objects.
//   SimData: what every step changes: the step counters, the contacts of the
//     step, the hinges' warm start, the random streams, the fixture until it
//     is released.
// ODE keeps each body's pose and velocity inside its world, behind the
// model's handles; the functions that advance or reset that state take
// SimData& (their state lives in both), the pure queries take the model alone.
//
// Where each step of the physics lives:
//   robot_building.cpp   bodies, joints, actuators and geometry of the robot
//   object_building.cpp  the object's collision mesh, body and fixture
//   actuation.cpp        a ControlCommand onto the virtual actuators and joint motors
//   joint_stops.cpp      joint speed limit and the stop re-solve around dWorldQuickStep
//   hinge_warm_start.cpp the hinges' force carried into the next step
//   contacts.cpp         collision, contact joints and their normals
//   tactile_sensing.cpp  the tactile readings of sensor contacts
//   stepping.cpp         one physics step, the watchdog and its recovery

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <list>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/random.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "sim/simulation.h"

// ODE's handle and record types as ODE's common.h and contact.h declare
// them, so that <ode/ode.h> stays in the .cpp files (docs/architecture.md:
// no heavy third-party header in a header); every .cpp of lib/sim that uses
// ODE includes it. ODE is built in double precision (dReal is double;
// sim_world.cpp checks).
struct dxWorld;
struct dxSpace;
struct dxBody;
struct dxGeom;
struct dxJoint;
struct dxJointGroup;
struct dxTriMeshData;
struct dJointFeedback;
struct dContact;
typedef struct dxWorld* dWorldID;
typedef struct dxSpace* dSpaceID;
typedef struct dxBody* dBodyID;
typedef struct dxGeom* dGeomID;
typedef struct dxJoint* dJointID;
typedef struct dxJointGroup* dJointGroupID;
typedef struct dxTriMeshData* dTriMeshDataID;

namespace tg {

// --- ODE <-> Eigen (ODE's vectors are dReal[3], its rotations dMatrix3: 3x4 row-major) ---
Eigen::Isometry3d to_isometry(const double* position, const double* rotation);
void to_ode_rotation(const Eigen::Matrix3d& R, double rotation[12]);
inline Eigen::Vector3d to_vector(const double* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// The force bound of an RCP's linear motor when the command sets none.
inline double default_rcp_max_force(const SimulationOptions& options, Rcp rcp) {
  return rcp == Rcp::tcp ? options.tcp_max_force : options.fingertip_max_force;
}

enum class GeomKind : std::uint8_t { robot, object, ground };

// What a geometry is (dGeomSetData holds its index in SimModel::geom_info + 1).
struct GeomInfo {
  GeomKind kind = GeomKind::robot;
  int link = -1;
  int body = -1;                 // robot body index, -1 for static geometry
  std::optional<Sensor> sensor;
  const RobotShape* shape = nullptr;   // robot geometry: its shape in SimModel::robot
};

struct SimModel {
  Scene scene;
  RobotModel robot;
  SimulationOptions options;
  Eigen::Isometry3d X_WBase = Eigen::Isometry3d::Identity();

  dWorldID world = nullptr;
  dSpaceID robot_space = nullptr;
  dJointGroupID contact_group = nullptr;   // emptied and refilled every physics step

  // Robot: links grouped into rigid bodies (links joined by fixed joints share one).
  std::vector<int> link_body;                      // link -> body index, -1 = static (welded to the world)
  std::vector<Eigen::Isometry3d> X_BodyLink;       // link frame in its body frame (or world for static links)
  std::vector<dBodyID> bodies;
  std::vector<std::string> body_names;             // the group's first link, for messages
  std::vector<bool> hand_body;                     // body in the hand (palm and fingers)
  std::vector<std::vector<bool>> adjacent;         // bodies joined by a hinge
  std::vector<dJointID> hinges;                    // per DoF: the revolute joint and its stops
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
  std::vector<GeomInfo> geom_info;
  dGeomID ground = nullptr;
  dTriMeshDataID object_data = nullptr;
  dGeomID object_geom = nullptr;
  // Object frame (scaled), or COM frame for a dynamic object. Single
  // precision: OPCODE works in floats and would convert doubles on every
  // triangle fetch (3e-8 m resolution at 0.5 m is far below contact accuracy).
  std::vector<float> object_vertices;
  std::vector<std::uint32_t> object_indices;       // ODE's dTriIndex (object_building.cpp checks)
  TriangleMesh object_mesh_O;                      // as collided, object (mesh) frame, scaled
  // Unit normal of each triangle of object_mesh_O (object frame), outward
  // when object_normals_outward; see use_surface_normal() in contacts.cpp.
  std::vector<Eigen::Vector3d> object_triangle_normals_O;
  bool object_normals_outward = false;
  double simplification_error = 0.0;
  dBodyID object_body = nullptr;
  Eigen::Vector3d object_com_O = Eigen::Vector3d::Zero();

  SimModel(const Scene& scene_in, const RobotModel& robot_in, const SimulationOptions& options_in)
      : scene(scene_in), robot(robot_in), options(options_in) {}
  ~SimModel();   // destroys the ODE objects
  SimModel(const SimModel&) = delete;
  SimModel& operator=(const SimModel&) = delete;

  const GeomInfo& info(dGeomID geom) const;
  Eigen::Isometry3d body_pose(int body) const;
  Eigen::Isometry3d link_pose(int link) const {
    const int body = link_body[link];
    return body < 0 ? X_BodyLink[link] : body_pose(body) * X_BodyLink[link];
  }
  dBodyID link_ode_body(int link) const { return link_body[link] < 0 ? nullptr : bodies[link_body[link]]; }
  Eigen::Vector3d rcp_position(Rcp rcp) const;
  Eigen::Vector3d rcp_velocity(Rcp rcp) const;
  Eigen::Vector3d sensor_normal(Sensor sensor) const;
  double joint_angle(int dof) const;
  // The object triangle a robot-object contact touches (ODE's
  // dContactGeom::side1/2 for the trimesh), or -1 when ODE names none.
  int touched_triangle(const dContact& contact, bool object_is_first) const;
};

struct SimData {
  unsigned long random_state = 0;        // ODE's dRand state, owned per simulation
  long physics_steps = 0;
  long control_steps = 0;
  bool diverged = false;
  long recoveries = 0;                   // steps the watchdog caught and recover_step() saved
  dJointID fixture = nullptr;            // the virtual fixture until release_fixture()

  // Warm start of the hinges (SimulationOptions::hinge_warm_start), per DoF:
  // ODE's feedback of the last step (the solver's share of the hinge force)
  // and the force pair applied before it (the rest), on the child body.
  std::vector<dJointFeedback> hinge_feedback;
  std::vector<Eigen::Vector3d> preload_force_W;    // at the hinge anchor
  std::vector<Eigen::Vector3d> preload_torque_W;   // perpendicular to the hinge axis

  // Contacts of the current control step.
  std::vector<TactileContact> contacts;
  std::vector<RobotObjectContact> object_contacts;
  // ODE writes each robot-object contact joint's forces here during the step
  // (a list: ODE keeps the pointers); pending_forces[i] says which
  // object_contacts entry the i-th feedback belongs to and in which of the
  // feedback's slots the robot's body is.
  std::list<dJointFeedback> contact_feedback;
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
  std::vector<dContact> contact_buffer;  // dCollide's output, max_contacts_per_geom_pair long
};

// Every dynamic body's pose, velocity and accumulated force (the hinge warm
// start): the state a step is solved from.
struct BodyState {
  dBodyID body;
  std::array<double, 19> x;   // position, quaternion, linear and angular velocity, force, torque
};
std::vector<BodyState> save_bodies(const SimModel& model);
void restore_bodies(const std::vector<BodyState>& saved);

// --- building (robot_building.cpp, object_building.cpp) ---
// The robot's bodies, joints, virtual actuators and geometry; the hinges'
// feedback goes to data.
void build_robot(SimModel& model, SimData& data);
// The object as collided (mesh in its own frame, before scale and pose), its
// body and fixture in fixture mode.
void build_object(SimModel& model, SimData& data, const TriangleMesh& mesh);
// The object's mesh frame where the scene places it (a fixed object's pose,
// a fixture's at the start).
Eigen::Isometry3d scene_object_pose(const Scene& scene);
// InputError when the object intersects or encloses a robot geometry.
void check_object_clear_of_robot(const SimModel& model);
// Teleports the robot to q at rest.
void teleport_robot(const SimModel& model, SimData& data, const Eigen::VectorXd& q);

// --- one physics step (stepping.cpp and the files it calls) ---
void physics_step(const SimModel& model, SimData& data, const ControlCommand& command);
void apply_command(const SimModel& model, const ControlCommand& command);
void limit_joint_speeds(const SimModel& model);
void warm_start_hinges(const SimModel& model, SimData& data);
void collide(const SimModel& model, SimData& data);
void solve_step(const SimModel& model, SimData& data);
// The tactile reading of one contact point of a sensor geometry, pending
// until finish_readings() after the solve (ideal sensing: sensed at once).
void sense(const SimModel& model, SimData& data, dGeomID sensor_geom, const GeomInfo& info, const dContact& contact,
           bool object_is_first);
void finish_readings(const SimModel& model, SimData& data);

}  // namespace tg
