#include "sim/simulation.h"

#include <ode/ode.h>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/option_list.h"
#include "robot/kinematics.h"
#include "sim/sim_world.h"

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

// The ODE world's global parameters (gravity, solver, contact correction).
dWorldID create_ode_world(const Scene& scene, const SimulationOptions& options) {
  const dWorldID world = dWorldCreate();
  dWorldSetGravity(world, 0, 0, -scene.physics.gravity);
  dWorldSetQuickStepNumIterations(world, options.solver_iterations);
  dWorldSetQuickStepW(world, options.solver_over_relaxation);
  dWorldSetContactMaxCorrectingVel(world, options.contact_max_correcting_speed);
  dWorldSetContactSurfaceLayer(world, options.contact_surface_layer);
  dWorldSetAutoDisableFlag(world, 0);
  return world;
}

}  // namespace

void SimulationOptions::check() const { check_declared(*this, "simulation options"); }

Json SimulationOptions::to_json() const { return declared_to_json(*this); }

// ---------------------------------------------------------------------------

Simulation::Simulation(const Scene& scene, const RobotModel& robot, const SimulationOptions& options)
    : Simulation(scene, robot, read_mesh(scene.object.mesh), options) {}

Simulation::Simulation(const Scene& scene, const RobotModel& robot, const TriangleMesh& object_mesh,
                       const SimulationOptions& options) {
  options.check();
  scene.sensor_model.check(scene.source);
  ensure_ode_initialised();
  // Built into locals first: a refused scene (InputError below) destroys
  // the model, and with it the ODE world, before the data ODE points into.
  auto data = std::make_unique<SimData>();
  auto model = std::make_unique<SimModel>(scene, robot, options);
  // Its own stream: the scene's seed mixed with a constant, so that no other
  // seeded draw of the run (the estimate's error, ODE's) shares it.
  data->sensor_random = Random(scene.seed ^ 0x7ac71e5e45ed5eedULL);
  model->X_WBase = base_pose(scene.robot.base_position, scene.robot.base_yaw);
  data->random_state = static_cast<unsigned long>(scene.seed);
  model->world = create_ode_world(scene, options);
  model->contact_group = dJointGroupCreate(0);
  data->contact_buffer.resize(options.max_contacts_per_geom_pair);
  build_robot(*model, *data);
  build_object(*model, *data, object_mesh);
  teleport_robot(*model, *data, model->robot.initial_configuration());
  check_object_clear_of_robot(*model);
  data_ = std::move(data);
  model_ = std::move(model);
}

Simulation::~Simulation() = default;

void Simulation::step_control(const ControlCommand& command) {
  SimData& data = *data_;
  if (data.diverged) throw WorkError("simulation diverged earlier; it cannot continue");
  data.contacts.clear();
  data.object_contacts.clear();
  data.other_contacts = 0;
  for (int i = 0; i < model_->scene.physics.steps_per_control_step; ++i) physics_step(*model_, data, command);
  ++data.control_steps;
}

void Simulation::reset_to_initial_configuration() { set_configuration(model_->robot.initial_configuration()); }

void Simulation::set_configuration(const Eigen::VectorXd& q) {
  TG_DEMAND(q.size() == model_->robot.dof_count());
  teleport_robot(*model_, *data_, q);
}

long Simulation::recoveries() const { return data_->recoveries; }
double Simulation::time() const { return data_->physics_steps * model_->scene.physics.time_step; }
long Simulation::control_step_index() const { return data_->control_steps; }
long Simulation::physics_step_index() const { return data_->physics_steps; }
double Simulation::control_period() const { return model_->scene.control_period(); }

Eigen::Vector3d Simulation::rcp_position_W(Rcp rcp) const { return model_->rcp_position(rcp); }
Eigen::Vector3d Simulation::rcp_velocity_W(Rcp rcp) const { return model_->rcp_velocity(rcp); }

Eigen::VectorXd Simulation::joint_angles() const {
  Eigen::VectorXd q(model_->robot.dof_count());
  for (int dof = 0; dof < q.size(); ++dof) q[dof] = model_->joint_angle(dof);
  return q;
}

Eigen::VectorXd Simulation::joint_velocities() const {
  Eigen::VectorXd rate(model_->robot.dof_count());
  for (int dof = 0; dof < rate.size(); ++dof) rate[dof] = dJointGetHingeAngleRate(model_->hinges[dof]);
  return rate;
}

PalmPose Simulation::palm_pose() const {
  const SimModel& model = *model_;
  const Eigen::Isometry3d X_WT = model.link_pose(model.robot.tcp_link());
  PalmPose pose;
  pose.p_W = model.rcp_position(Rcp::tcp);
  pose.orientation_W = Eigen::Quaterniond(X_WT.linear());
  pose.normal_W = X_WT.linear() * model.robot.palm_normal_in_tcp();
  return pose;
}

Eigen::Vector3d Simulation::sensor_center_W(Sensor sensor) const {
  const RobotSensor& area = model_->robot.sensor(sensor);
  return model_->link_pose(area.link) * area.pad_center_L;
}

Eigen::Vector3d Simulation::sensor_normal_W(Sensor sensor) const { return model_->sensor_normal(sensor); }

std::vector<Eigen::Isometry3d> Simulation::link_poses_W() const {
  std::vector<Eigen::Isometry3d> poses(model_->robot.links().size());
  for (std::size_t link = 0; link < poses.size(); ++link) poses[link] = model_->link_pose(static_cast<int>(link));
  return poses;
}

const Eigen::VectorXd& Simulation::initial_configuration() const { return model_->robot.initial_configuration(); }
const Eigen::Isometry3d& Simulation::base_pose_W() const { return model_->X_WBase; }

const std::vector<TactileContact>& Simulation::contacts() const { return data_->contacts; }
bool Simulation::in_contact(Sensor sensor) const { return data_->touching[static_cast<int>(sensor)]; }
const std::vector<RobotObjectContact>& Simulation::robot_object_contacts() const { return data_->object_contacts; }
int Simulation::other_contact_count() const { return data_->other_contacts; }

ObjectMode Simulation::object_mode() const { return model_->options.object_mode; }

Eigen::Isometry3d Simulation::object_pose_W() const {
  const SimModel& model = *model_;
  if (model.object_body == nullptr) return scene_object_pose(model.scene);
  const Eigen::Isometry3d X_WCom =
      to_isometry(dBodyGetPosition(model.object_body), dBodyGetRotation(model.object_body));
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = X_WCom.linear();
  X_WO.translation() = X_WCom * (-model.object_com_O);
  return X_WO;
}

Eigen::Vector3d Simulation::object_velocity_W() const {
  if (model_->object_body == nullptr) return Eigen::Vector3d::Zero();
  return to_vector(dBodyGetLinearVel(model_->object_body));
}

bool Simulation::fixture_active() const { return data_->fixture != nullptr; }

void Simulation::release_fixture() {
  TG_DEMAND(model_->options.object_mode == ObjectMode::fixture);
  TG_DEMAND(data_->fixture != nullptr);
  dJointDestroy(data_->fixture);
  data_->fixture = nullptr;
}

TriangleMesh Simulation::object_mesh_W() const {
  TriangleMesh mesh = model_->object_mesh_O;
  const Eigen::Isometry3d X_WO = object_pose_W();
  for (Eigen::Vector3d& v : mesh.vertices) v = X_WO * v;
  return mesh;
}

double Simulation::object_simplification_error() const { return model_->simplification_error; }
const RobotModel& Simulation::robot() const { return model_->robot; }
const Scene& Simulation::scene() const { return model_->scene; }
const SimulationOptions& Simulation::options() const { return model_->options; }

}  // namespace tg
