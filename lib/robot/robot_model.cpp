#include "robot/robot_model.h"

#include <console_bridge/console.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <set>
#include <urdf_parser/urdf_parser.h>

#include "core/error.h"
#include "core/file_io.h"

namespace tg {

namespace {

// Angles in the profile may sit on a limit up to rounding.
constexpr double kLimitTolerance = 1e-9;

// Collects what urdfdom logs through console_bridge while it parses, so that
// warnings end up in the model (and in tests) instead of on stderr.
class UrdfLogCollector : public console_bridge::OutputHandler {
 public:
  explicit UrdfLogCollector(std::vector<std::string>& messages) : messages_(messages) {
    console_bridge::useOutputHandler(this);
  }
  ~UrdfLogCollector() override { console_bridge::restorePreviousOutputHandler(); }
  UrdfLogCollector(const UrdfLogCollector&) = delete;
  UrdfLogCollector& operator=(const UrdfLogCollector&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages_.push_back(text);
  }

 private:
  std::vector<std::string>& messages_;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

RobotShape to_shape(const urdf::Collision& collision, const std::string& source, const std::string& link) {
  RobotShape shape;
  shape.name = collision.name;
  shape.X_LS = to_isometry(collision.origin);
  const std::string where = source + ": link \"" + link + "\" collision \"" + collision.name + "\": ";
  if (!collision.geometry) throw InputError(where + "has no geometry");
  switch (collision.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(*collision.geometry);
      shape.kind = RobotShape::Kind::box;
      shape.box_size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      if (!(shape.box_size.minCoeff() > 0.0)) throw InputError(where + "box size must be positive");
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& sphere = static_cast<const urdf::Sphere&>(*collision.geometry);
      shape.kind = RobotShape::Kind::sphere;
      shape.radius = sphere.radius;
      if (!(shape.radius > 0.0)) throw InputError(where + "sphere radius must be positive");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*collision.geometry);
      shape.kind = RobotShape::Kind::capsule;
      shape.radius = cylinder.radius;
      shape.length = cylinder.length;
      if (!(shape.radius > 0.0)) throw InputError(where + "cylinder radius must be positive");
      if (shape.length < 2.0 * shape.radius) {
        throw InputError(where + "cylinder shorter than its diameter (length " + number_text(shape.length) +
                         ", radius " + number_text(shape.radius) +
                         "): cylinders are simulated as inscribed capsules; use a box or a sphere");
      }
      break;
    }
    default:
      throw InputError(where + "mesh collision geometry is not supported (box, sphere, cylinder)");
  }
  return shape;
}

}  // namespace

const char* rcp_name(Rcp rcp) {
  switch (rcp) {
    case Rcp::thumb: return "thumb";
    case Rcp::index: return "index";
    case Rcp::middle: return "middle";
    case Rcp::ring: return "ring";
    case Rcp::pinkie: return "pinkie";
    case Rcp::tcp: return "tcp";
  }
  return "?";
}

std::optional<Rcp> rcp_from_name(const std::string& name) {
  for (const Rcp rcp : {Rcp::thumb, Rcp::index, Rcp::middle, Rcp::ring, Rcp::pinkie, Rcp::tcp}) {
    if (name == rcp_name(rcp)) return rcp;
  }
  return std::nullopt;
}

Sensor finger_sensor(int finger_index) {
  TG_DEMAND(finger_index >= 0 && finger_index < kFingerCount);
  return static_cast<Sensor>(finger_index);   // Sensor lists the fingers first, thumb to pinkie
}

Rcp fingertip_rcp(Sensor finger) {
  TG_DEMAND(finger != Sensor::palm);
  return rcp_at(finger);
}

Rcp rcp_at(Sensor sensor) {
  switch (sensor) {
    case Sensor::thumb: return Rcp::thumb;
    case Sensor::index: return Rcp::index;
    case Sensor::middle: return Rcp::middle;
    case Sensor::ring: return Rcp::ring;
    case Sensor::pinkie: return Rcp::pinkie;
    case Sensor::palm: return Rcp::tcp;
  }
  TG_DEMAND(false);
  return Rcp::tcp;
}

Sensor sensor_at(Rcp rcp) {
  switch (rcp) {
    case Rcp::thumb: return Sensor::thumb;
    case Rcp::index: return Sensor::index;
    case Rcp::middle: return Sensor::middle;
    case Rcp::ring: return Sensor::ring;
    case Rcp::pinkie: return Sensor::pinkie;
    case Rcp::tcp: return Sensor::palm;
  }
  TG_DEMAND(false);
  return Sensor::palm;
}

RobotModel RobotModel::load(const std::string& hand_profile_path) {
  const HandProfile hand = read_hand_profile(hand_profile_path);
  return load(hand.urdf, hand);
}

RobotModel load_scene_robot(const Scene& scene) {
  return RobotModel::load(scene.robot.urdf, read_hand_profile(scene.robot.hand_profile));
}

namespace {

// Parses the URDF text; urdfdom's log goes to `messages`. InputError when it
// does not parse.
urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& urdf_path, std::vector<std::string>& messages) {
  const std::string xml = read_file(urdf_path, std::size_t(64) << 20);
  urdf::ModelInterfaceSharedPtr urdf_model;
  {
    UrdfLogCollector collector(messages);
    urdf_model = urdf::parseURDF(xml);
  }
  if (!urdf_model) {
    std::string detail;
    for (const std::string& message : messages) detail += (detail.empty() ? "" : "; ") + message;
    throw InputError(urdf_path + ": not a valid URDF" + (detail.empty() ? "" : ": " + detail));
  }
  return urdf_model;
}

// A link with its mass properties (about the centre of mass, link axes) and
// collision shapes.
RobotLink read_link(const urdf::Link& urdf_link, int parent_joint, const std::string& source) {
  RobotLink link;
  link.name = urdf_link.name;
  link.parent_joint = parent_joint;
  if (urdf_link.inertial) {
    const urdf::Inertial& inertial = *urdf_link.inertial;
    link.mass = inertial.mass;
    const Eigen::Isometry3d X_LI = to_isometry(inertial.origin);
    link.com_L = X_LI.translation();
    Eigen::Matrix3d inertia_I;
    inertia_I << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz,
        inertial.ixz, inertial.iyz, inertial.izz;
    link.inertia_L = X_LI.linear() * inertia_I * X_LI.linear().transpose();
    if (!(link.mass > 0.0)) throw InputError(source + ": link \"" + link.name + "\": mass must be positive");
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(link.inertia_L);
    if (!(eigen.eigenvalues().minCoeff() > 0.0)) {
      throw InputError(source + ": link \"" + link.name + "\": inertia is not positive definite");
    }
  }
  for (const urdf::CollisionSharedPtr& collision : urdf_link.collision_array) {
    link.shapes.push_back(to_shape(*collision, source, link.name));
  }
  return link;
}

// A revolute joint's axis, limits and dynamics, checked.
void read_revolute(const urdf::Joint& urdf_joint, const std::string& where, RobotJoint& joint) {
  joint.type = JointType::revolute;
  joint.axis_J = Eigen::Vector3d(urdf_joint.axis.x, urdf_joint.axis.y, urdf_joint.axis.z);
  if (!(joint.axis_J.norm() > 0.5)) throw InputError(where + "axis must be a unit vector");
  joint.axis_J.normalize();
  if (!urdf_joint.limits) throw InputError(where + "revolute joint without <limit>");
  joint.lower = urdf_joint.limits->lower;
  joint.upper = urdf_joint.limits->upper;
  joint.effort = urdf_joint.limits->effort;
  joint.velocity = urdf_joint.limits->velocity;
  if (!(joint.lower < joint.upper)) throw InputError(where + "limit lower must be below upper");
  if (!(joint.effort > 0.0) || !(joint.velocity > 0.0)) {
    throw InputError(where + "limit effort and velocity must be positive");
  }
  if (joint.lower <= -M_PI || joint.upper >= M_PI) {
    throw InputError(where + "limits must lie inside (-pi, pi) (ODE measures hinge angles there)");
  }
  if (urdf_joint.dynamics) {
    joint.friction = urdf_joint.dynamics->friction;
    joint.damping = urdf_joint.dynamics->damping;
    if (joint.friction < 0.0 || joint.damping < 0.0) {
      throw InputError(where + "dynamics friction and damping must be >= 0");
    }
  }
}

// A joint from `parent_link`; its child link is set when the walk reaches it.
RobotJoint read_joint(const urdf::Joint& urdf_joint, int parent_link, const std::string& source) {
  RobotJoint joint;
  joint.name = urdf_joint.name;
  joint.parent_link = parent_link;
  joint.X_PJ = to_isometry(urdf_joint.parent_to_joint_origin_transform);
  const std::string where = source + ": joint \"" + joint.name + "\": ";
  if (urdf_joint.type == urdf::Joint::REVOLUTE) {
    read_revolute(urdf_joint, where, joint);
  } else if (urdf_joint.type == urdf::Joint::FIXED) {
    joint.type = JointType::fixed;
  } else {
    throw InputError(where + "joint type not supported (revolute and fixed only)");
  }
  return joint;
}

// The tree as read from the URDF: links root first, depth first; joints in
// the order the walk meets them.
struct UrdfTree {
  std::vector<RobotLink> links;
  std::vector<RobotJoint> joints;
};

// Depth-first walk from the root: parents always precede their children.
// urdfdom accepts some broken trees (e.g. a joint whose child is its own
// parent): every link must be reached exactly once from the root.
UrdfTree read_tree(const urdf::ModelInterface& urdf_model, const std::string& source) {
  UrdfTree tree;
  std::vector<urdf::LinkConstSharedPtr> pending{urdf_model.getRoot()};
  std::vector<int> pending_parent_joint{-1};
  std::set<std::string> reached_links;
  while (!pending.empty()) {
    const urdf::LinkConstSharedPtr urdf_link = pending.back();
    const int parent_joint = pending_parent_joint.back();
    pending.pop_back();
    pending_parent_joint.pop_back();
    if (!urdf_link) throw InputError(source + ": a joint names a child link that does not exist");
    if (!reached_links.insert(urdf_link->name).second) {
      throw InputError(source + ": link \"" + urdf_link->name +
                       "\" is reached twice from the root (a cycle, or a link with two parent joints)");
    }
    const int link_index = static_cast<int>(tree.links.size());
    tree.links.push_back(read_link(*urdf_link, parent_joint, source));
    if (parent_joint >= 0) tree.joints[parent_joint].child_link = link_index;
    // Children pushed in reverse so that they are visited in urdfdom's order.
    const auto& child_joints = urdf_link->child_joints;
    const int first_child = static_cast<int>(tree.joints.size());
    for (const urdf::JointSharedPtr& urdf_joint : child_joints) {
      tree.links[link_index].child_joints.push_back(static_cast<int>(tree.joints.size()));
      tree.joints.push_back(read_joint(*urdf_joint, link_index, source));
    }
    for (std::size_t k = child_joints.size(); k-- > 0;) {
      const std::string& child = child_joints[k]->child_link_name;
      pending.push_back(child.empty() ? nullptr : urdf_model.getLink(child));
      pending_parent_joint.push_back(first_child + static_cast<int>(k));
    }
  }
  if (reached_links.size() != urdf_model.links_.size()) {
    std::string unreached;
    for (const auto& entry : urdf_model.links_) {
      if (reached_links.count(entry.first) == 0) unreached += (unreached.empty() ? "" : ", ") + entry.first;
    }
    throw InputError(source + ": links not connected to the root \"" + urdf_model.getRoot()->name + "\": " + unreached);
  }
  return tree;
}

}  // namespace

RobotModel RobotModel::load(const std::string& urdf_path, const HandProfile& hand) {
  RobotModel model;
  model.urdf_path_ = urdf_path;
  model.hand_ = hand;
  const urdf::ModelInterfaceSharedPtr urdf_model = parse_urdf(urdf_path, model.urdf_messages_);
  model.name_ = urdf_model->getName();
  UrdfTree tree = read_tree(*urdf_model, urdf_path);
  model.links_ = std::move(tree.links);
  model.joints_ = std::move(tree.joints);
  model.number_dofs();
  // A link moved by a revolute joint needs mass somewhere in its rigid group;
  // the simulation checks the lumped masses. Here: join the hand profile.
  const std::string profile_where = urdf_path + " with its hand profile: ";
  model.join_sensors(profile_where);
  model.join_control_points(profile_where);
  model.join_fingers(profile_where);
  model.join_initial_configuration(profile_where);
  return model;
}

// DoFs in the order the walk reaches their child links.
void RobotModel::number_dofs() {
  std::vector<std::pair<int, int>> child_of_joint;
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (joints_[j].type == JointType::revolute) child_of_joint.emplace_back(joints_[j].child_link, static_cast<int>(j));
  }
  std::sort(child_of_joint.begin(), child_of_joint.end());
  for (const auto& entry : child_of_joint) {
    joints_[entry.second].dof = static_cast<int>(dof_joints_.size());
    dof_joints_.push_back(entry.second);
  }
}

// Each sensor area on its link, marking the link's `<sensor>_sensor` shape.
void RobotModel::join_sensors(const std::string& where) {
  for (const SensorArea& area : hand_.sensors) {
    const int link = find_link(area.link);
    if (link < 0) throw InputError(where + "sensor link \"" + area.link + "\" is not in the URDF");
    const std::string geometry = std::string(sensor_name(area.sensor)) + "_sensor";
    int found = 0;
    for (RobotShape& shape : links_[link].shapes) {
      if (shape.name == geometry) {
        shape.sensor = area.sensor;
        ++found;
      }
    }
    if (found != 1) {
      throw InputError(where + "link \"" + area.link + "\" needs exactly one collision element named \"" + geometry +
                       "\" (found " + std::to_string(found) + ")");
    }
    sensors_[static_cast<int>(area.sensor)] = RobotSensor{area.sensor, link, area.pad_center, area.pad_normal};
  }
}

void RobotModel::join_control_points(const std::string& where) {
  for (const ControlPoint& point : hand_.control_points) {
    const int link = find_link(point.link);
    if (link < 0) throw InputError(where + "control point link \"" + point.link + "\" is not in the URDF");
    const std::optional<Rcp> rcp = rcp_from_name(point.name);
    TG_DEMAND(rcp.has_value());   // read_hand_profile accepts only the six names
    control_points_[static_cast<int>(*rcp)] = RobotControlPoint{*rcp, link, point.offset};
  }
  tcp_link_ = find_link(hand_.tcp_link);
  if (tcp_link_ < 0) throw InputError(where + "tcp_link \"" + hand_.tcp_link + "\" is not in the URDF");
}

// Each finger's joints as DoFs, their open and closed angles inside the
// limits; the arm DoFs are the rest.
void RobotModel::join_fingers(const std::string& where) {
  std::vector<bool> in_finger(dof_joints_.size(), false);
  for (const FingerJoints& finger : hand_.fingers) {
    RobotFinger resolved;
    resolved.finger = finger.finger;
    resolved.open_angles = finger.open_angles;
    resolved.closed_angles = finger.closed_angles;
    for (std::size_t k = 0; k < finger.joints.size(); ++k) {
      const int dof = find_dof(finger.joints[k]);
      if (dof < 0) throw InputError(where + "finger joint \"" + finger.joints[k] + "\" is not a revolute URDF joint");
      const RobotJoint& joint = dof_joint(dof);
      for (const double angle : {finger.open_angles[k], finger.closed_angles[k]}) {
        if (angle < joint.lower - kLimitTolerance || angle > joint.upper + kLimitTolerance) {
          throw InputError(where + "finger joint \"" + joint.name + "\": angle " + number_text(angle) +
                           " outside its limits [" + number_text(joint.lower) + ", " + number_text(joint.upper) + "]");
        }
      }
      in_finger[dof] = true;
      resolved.dofs.push_back(dof);
    }
    fingers_[static_cast<int>(finger.finger)] = resolved;
  }
  for (int dof = 0; dof < dof_count(); ++dof) {
    if (!in_finger[dof]) arm_dofs_.push_back(dof);
  }
}

// The profile's initial angles (unnamed joints at 0), inside the limits.
void RobotModel::join_initial_configuration(const std::string& where) {
  initial_configuration_ = Eigen::VectorXd::Zero(dof_count());
  std::vector<bool> named(dof_joints_.size(), false);
  for (const JointAngle& entry : hand_.initial_configuration) {
    const int dof = find_dof(entry.joint);
    if (dof < 0) {
      throw InputError(where + "initial_configuration names \"" + entry.joint + "\", which is not a revolute URDF joint");
    }
    initial_configuration_[dof] = entry.angle;
    named[dof] = true;
  }
  for (int dof = 0; dof < dof_count(); ++dof) {
    const RobotJoint& joint = dof_joint(dof);
    const double angle = initial_configuration_[dof];
    if (angle < joint.lower - kLimitTolerance || angle > joint.upper + kLimitTolerance) {
      throw InputError(where + "initial angle " + number_text(angle) + " of joint \"" + joint.name + "\"" +
                       (named[dof] ? "" : " (not named, so 0)") + " outside its limits [" + number_text(joint.lower) +
                       ", " + number_text(joint.upper) + "]");
    }
  }
}

int RobotModel::find_link(const std::string& link_name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::find_joint(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == joint_name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::find_dof(const std::string& joint_name) const {
  const int joint = find_joint(joint_name);
  return joint < 0 ? -1 : joints_[joint].dof;
}

Eigen::VectorXd RobotModel::lower_limits() const {
  Eigen::VectorXd lower(dof_count());
  for (int dof = 0; dof < dof_count(); ++dof) lower[dof] = dof_joint(dof).lower;
  return lower;
}

Eigen::VectorXd RobotModel::upper_limits() const {
  Eigen::VectorXd upper(dof_count());
  for (int dof = 0; dof < dof_count(); ++dof) upper[dof] = dof_joint(dof).upper;
  return upper;
}

Eigen::VectorXd RobotModel::with_fingers(const Eigen::VectorXd& q, double closure) const {
  TG_DEMAND(q.size() == dof_count());
  Eigen::VectorXd result = q;
  for (const RobotFinger& f : fingers_) {
    for (std::size_t k = 0; k < f.dofs.size(); ++k) {
      result[f.dofs[k]] = f.open_angles[k] + closure * (f.closed_angles[k] - f.open_angles[k]);
    }
  }
  return result;
}

Eigen::Isometry3d RobotModel::joint_transform(int joint_index, double angle) const {
  const RobotJoint& joint = joints_[joint_index];
  if (joint.type == JointType::fixed) return joint.X_PJ;
  Eigen::Isometry3d X = joint.X_PJ;
  X.rotate(Eigen::AngleAxisd(angle, joint.axis_J));
  return X;
}

}  // namespace tg
