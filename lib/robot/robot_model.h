#pragma once
// The robot as a constant model: the URDF (parsed with urdfdom) joined with
// its hand profile, loaded once and shared by the simulation, the planner's
// reachability checks and the snapshot writer (docs/robot.md). Nothing here
// changes after loading; all state lives in tg::Simulation.
//
// Conventions: links and joints keep the URDF's names; "DoF" means the
// movable (revolute) joints in the order of `dof_joints()`: depth first from
// the root, the children of a link in joint-name order (as urdfdom keeps
// them). For the bundled robot: waist, shoulder, elbow, wrist_pitch,
// wrist_roll, wrist_yaw, index_mcp, index_pip, middle_mcp, middle_pip,
// pinkie_mcp, ring_mcp, thumb_rotation, thumb_mcp, thumb_ip. Joint vectors
// (Eigen::VectorXd q) always use that order; look DoFs up by name
// (find_dof) rather than relying on it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "hand/hand_profile.h"
#include "scene/scene.h"

namespace tg {

// The robot control points of Sec. III, what the controller moves: the five
// fingertips and the TCP. Not the list of tg::Sensor (core/cloud.h), what
// feels: the five fingertip pads and the palm. Both lists start with the
// fingers in the same order, but their sixth entries are different things (the
// TCP is a frame of the hand, the palm a sensor pad on it): index per-RCP
// arrays with Rcp, per-sensor arrays with Sensor, and go from one list to the
// other only through the functions below, never by a cast.
enum class Rcp : std::uint8_t { thumb = 0, index = 1, middle = 2, ring = 3, pinkie = 4, tcp = 5 };
constexpr int kRcpCount = 6;
constexpr int kFingerCount = 5;
// "thumb" ... "pinkie", "tcp".
const char* rcp_name(Rcp rcp);
// Inverse of rcp_name; std::nullopt for an unknown name (also "palm").
std::optional<Rcp> rcp_from_name(const std::string& name);
// The finger with index 0 (thumb) ... kFingerCount - 1 (pinkie) of the
// per-finger arrays (ControlCommand::finger_joint_targets).
Sensor finger_sensor(int finger_index);
// The RCP at a finger's tip; the palm is no finger (a programming error).
Rcp fingertip_rcp(Sensor finger);
// The RCP that moves a sensor: a fingertip's for its pad, the TCP for the palm.
Rcp rcp_at(Sensor sensor);
// The sensor an RCP carries: a fingertip's pad, the palm for the TCP.
Sensor sensor_at(Rcp rcp);

// A collision shape of a link. URDF <cylinder> elements become capsules
// inscribed in the cylinder (same radius and overall length, rounded ends):
// ODE collides capsules robustly with trimeshes and with each other, and the
// hand's phalanges are rounded anyway. A URDF cylinder shorter than its
// diameter is refused.
struct RobotShape {
  enum class Kind { box, sphere, capsule };
  Kind kind = Kind::box;
  std::string name;                 // the URDF collision element's name
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  // shape frame in the link frame
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();      // box: full edge lengths
  double radius = 0.0;              // sphere, capsule
  double length = 0.0;              // capsule: overall length along the shape's z, caps included
  std::optional<Sensor> sensor;     // set when this is a tactile sensor geometry (<sensor>_sensor)
};

enum class JointType { revolute, fixed };

struct RobotJoint {
  std::string name;
  JointType type = JointType::fixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // joint frame in the parent link frame (URDF origin)
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();       // unit, joint (= child link) frame
  double lower = 0.0, upper = 0.0;  // rad (revolute)
  double effort = 0.0;              // Nm: torque bound of direct joint control
  double velocity = 0.0;            // rad/s: speed bound of direct joint control
  double friction = 0.0;            // Nm: Coulomb joint friction (URDF <dynamics friction>)
  double damping = 0.0;             // Nm s/rad (URDF <dynamics damping>)
  int dof = -1;                     // index into joint vectors; -1 for fixed joints
};

struct RobotLink {
  std::string name;
  int parent_joint = -1;            // -1 for the root
  std::vector<int> child_joints;
  double mass = 0.0;                // kg; 0 for a massless link (e.g. the TCP frame)
  Eigen::Vector3d com_L = Eigen::Vector3d::Zero();              // centre of mass, link frame
  Eigen::Matrix3d inertia_L = Eigen::Matrix3d::Zero();          // about the COM, link axes
  std::vector<RobotShape> shapes;
};

// A sensor area resolved against the URDF.
struct RobotSensor {
  Sensor sensor;
  int link = -1;
  Eigen::Vector3d pad_center_L;
  Eigen::Vector3d pad_normal_L;
};

// A control point resolved against the URDF.
struct RobotControlPoint {
  Rcp rcp;
  int link = -1;
  Eigen::Vector3d offset_L;
};

// A finger's joints resolved to DoF indices.
struct RobotFinger {
  Sensor finger;
  std::vector<int> dofs;
  std::vector<double> open_angles;
  std::vector<double> closed_angles;
};

class RobotModel {
 public:
  // Parses the URDF with urdfdom and joins the hand profile. InputError
  // (naming the file) when the URDF does not parse, a link or joint the
  // profile names is missing, a sensor link lacks its `<sensor>_sensor`
  // collision element, a joint type other than revolute/fixed appears, a
  // limit is empty, an inertia is not positive definite, or an initial angle
  // lies outside its limits.
  static RobotModel load(const std::string& urdf_path, const HandProfile& hand);
  // Reads the profile and its URDF (the profile's `urdf` field).
  static RobotModel load(const std::string& hand_profile_path);

  const std::string& name() const { return name_; }
  const std::string& urdf_path() const { return urdf_path_; }
  const HandProfile& hand() const { return hand_; }
  // Warnings and errors urdfdom logged while parsing (empty for a clean file).
  const std::vector<std::string>& urdf_messages() const { return urdf_messages_; }

  const std::vector<RobotLink>& links() const { return links_; }
  const std::vector<RobotJoint>& joints() const { return joints_; }
  // Joint index of every DoF, in DoF order.
  const std::vector<int>& dof_joints() const { return dof_joints_; }
  int dof_count() const { return static_cast<int>(dof_joints_.size()); }
  int root_link() const { return 0; }
  // Index or -1.
  int find_link(const std::string& link_name) const;
  int find_joint(const std::string& joint_name) const;
  // DoF index of a revolute joint, or -1.
  int find_dof(const std::string& joint_name) const;
  const RobotJoint& dof_joint(int dof) const { return joints_[dof_joints_[dof]]; }

  // DoFs of the arm (every DoF that belongs to no finger), in DoF order.
  const std::vector<int>& arm_dofs() const { return arm_dofs_; }
  const RobotFinger& finger(Sensor finger) const { return fingers_[static_cast<int>(finger)]; }
  const RobotSensor& sensor(Sensor sensor) const { return sensors_[static_cast<int>(sensor)]; }
  const RobotControlPoint& control_point(Rcp rcp) const { return control_points_[static_cast<int>(rcp)]; }
  int tcp_link() const { return tcp_link_; }
  int palm_link() const { return sensor(Sensor::palm).link; }
  const Eigen::Vector3d& palm_normal_in_tcp() const { return hand_.palm_normal_in_tcp; }

  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;
  // The profile's initial configuration (unnamed joints at 0), inside the limits.
  const Eigen::VectorXd& initial_configuration() const { return initial_configuration_; }
  // Joint vector with every finger at `closure` between its open (0) and
  // closed (1) angles and the arm DoFs taken from `q`.
  Eigen::VectorXd with_fingers(const Eigen::VectorXd& q, double closure) const;

  // Link frame of the child link in its parent's frame for joint angle `angle`.
  Eigen::Isometry3d joint_transform(int joint, double angle) const;

 private:
  // The steps of load() after the URDF's tree is read; `where` starts the
  // messages ("<urdf> with its hand profile: ").
  void number_dofs();
  void join_sensors(const std::string& where);
  void join_control_points(const std::string& where);
  void join_fingers(const std::string& where);
  void join_initial_configuration(const std::string& where);

  std::string name_;
  std::string urdf_path_;
  HandProfile hand_;
  std::vector<std::string> urdf_messages_;
  std::vector<RobotLink> links_;    // root first, then depth-first
  std::vector<RobotJoint> joints_;  // in the order their child links appear
  std::vector<int> dof_joints_;
  std::vector<int> arm_dofs_;
  std::array<RobotFinger, kFingerCount> fingers_;
  std::array<RobotSensor, kSensorCount> sensors_;
  std::array<RobotControlPoint, kRcpCount> control_points_;
  int tcp_link_ = -1;
  Eigen::VectorXd initial_configuration_;
};

// The robot a scene names: its URDF (scene.robot.urdf) joined with its hand
// profile (scene.robot.hand_profile). Every tool that reads a scene loads its
// robot through this, so a scene's "urdf" is never silently ignored.
RobotModel load_scene_robot(const Scene& scene);

}  // namespace tg
