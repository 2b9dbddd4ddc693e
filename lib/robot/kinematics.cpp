#include "robot/kinematics.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/option_list.h"
#include "core/random.h"

namespace tg {

namespace {

// Largest joint change per iteration (rad): keeps the linearisation honest.
constexpr double kMaxStep = 0.3;

struct IkError {
  Eigen::VectorXd residual;   // weighted: position (m), then directions (m-equivalents)
  double position = 0.0;
  double angle = 0.0;
};

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Residual and its Jacobian with respect to the arm DoFs.
IkError evaluate(const RobotModel& robot, const Eigen::Isometry3d& X_WB, const TcpTarget& target,
                 const Eigen::VectorXd& q, const IkOptions& options, Eigen::MatrixXd* jacobian) {
  const std::vector<Eigen::Isometry3d> X_WL = link_poses(robot, X_WB, q);
  const Eigen::Isometry3d X_WT = tcp_pose(robot, X_WL);
  const Eigen::Vector3d p = X_WT.translation();
  const Eigen::Vector3d normal = X_WT.linear() * robot.palm_normal_in_tcp();
  const Eigen::Vector3d finger = X_WT.linear() * Eigen::Vector3d::UnitX();
  const bool use_normal = target.palm_normal_W.has_value();
  const bool use_finger = use_normal && target.finger_direction_W.has_value();
  const int rows = 3 + (use_normal ? 3 : 0) + (use_finger ? 3 : 0);

  IkError error;
  error.residual.resize(rows);
  error.residual.head<3>() = p - target.p_W;
  error.position = (p - target.p_W).norm();
  const double w = options.orientation_weight;
  if (use_normal) {
    error.residual.segment<3>(3) = w * (normal - *target.palm_normal_W);
    error.angle = angle_between(normal, *target.palm_normal_W);
  }
  if (use_finger) {
    error.residual.segment<3>(6) = w * (finger - *target.finger_direction_W);
    error.angle = std::max(error.angle, angle_between(finger, *target.finger_direction_W));
  }
  if (jacobian != nullptr) {
    const std::vector<int>& arm = robot.arm_dofs();
    jacobian->setZero(rows, static_cast<int>(arm.size()));
    // Which arm DoFs move the TCP: those on the path from the root.
    for (int link = robot.tcp_link(); robot.links()[link].parent_joint >= 0;) {
      const RobotJoint& joint = robot.joints()[robot.links()[link].parent_joint];
      if (joint.type == JointType::revolute) {
        const auto column = std::find(arm.begin(), arm.end(), joint.dof);
        if (column != arm.end()) {
          const int c = static_cast<int>(column - arm.begin());
          const Eigen::Isometry3d& X_WC = X_WL[joint.child_link];
          const Eigen::Vector3d axis_W = X_WC.linear() * joint.axis_J;
          const Eigen::Vector3d origin_W = X_WC.translation();
          jacobian->block<3, 1>(0, c) = axis_W.cross(p - origin_W);
          if (use_normal) jacobian->block<3, 1>(3, c) = w * axis_W.cross(normal);
          if (use_finger) jacobian->block<3, 1>(6, c) = w * axis_W.cross(finger);
        }
      }
      link = joint.parent_link;
    }
  }
  return error;
}

double cost(const IkError& error) { return error.residual.squaredNorm(); }

bool reached(const IkError& error, const IkOptions& options) {
  return error.position <= options.position_tolerance && error.angle <= options.angle_tolerance;
}

}  // namespace

Eigen::Isometry3d base_pose(const Eigen::Vector3d& base_position, double base_yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = base_position;
  X.linear() = Eigen::AngleAxisd(base_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

std::vector<Eigen::Isometry3d> link_poses(const RobotModel& robot, const Eigen::Isometry3d& X_WB,
                                          const Eigen::VectorXd& q) {
  TG_DEMAND(q.size() == robot.dof_count());
  std::vector<Eigen::Isometry3d> X_WL(robot.links().size(), Eigen::Isometry3d::Identity());
  X_WL[robot.root_link()] = X_WB;
  // Links are stored parents first.
  for (std::size_t link = 1; link < robot.links().size(); ++link) {
    const RobotJoint& joint = robot.joints()[robot.links()[link].parent_joint];
    const double angle = joint.dof >= 0 ? q[joint.dof] : 0.0;
    X_WL[link] = X_WL[joint.parent_link] * robot.joint_transform(robot.links()[link].parent_joint, angle);
  }
  return X_WL;
}

Eigen::Vector3d rcp_position(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL, Rcp rcp) {
  const RobotControlPoint& point = robot.control_point(rcp);
  return X_WL[point.link] * point.offset_L;
}

Eigen::Vector3d sensor_center(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL, Sensor sensor) {
  const RobotSensor& area = robot.sensor(sensor);
  return X_WL[area.link] * area.pad_center_L;
}

Eigen::Vector3d sensor_normal(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL, Sensor sensor) {
  const RobotSensor& area = robot.sensor(sensor);
  return X_WL[area.link].linear() * area.pad_normal_L;
}

Eigen::Isometry3d tcp_pose(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_WL) {
  Eigen::Isometry3d X = X_WL[robot.tcp_link()];
  X.translation() = X * robot.control_point(Rcp::tcp).offset_L;
  return X;
}

// The one declaration of the IK options (core/option_list.h); none is on a
// command line (execute-grasp records them in its options).
void declare_options(OptionList& list, IkOptions& o) {
  list.add("", "position_tolerance", o.position_tolerance, "m: reached when the TCP is this close").positive();
  list.add("", "angle_tolerance", o.angle_tolerance, "rad: and the directions this close").positive();
  list.add("", "max_iterations", o.max_iterations, "damped least-squares iterations per start").at_least(1);
  list.add("", "restarts", o.restarts, "extra starts from seeded random arm configurations").non_negative();
  list.add("", "damping", o.damping, "Levenberg-Marquardt damping (m)").positive();
  list.add("", "orientation_weight", o.orientation_weight, "m per rad of direction errors").positive();
  list.add("", "seed", o.seed, "seed of the restarts");
  list.add("", "limit_margin", o.limit_margin, "rad: the joint limits narrowed by this on both sides").non_negative();
}

void IkOptions::check() const { check_declared(*this, "ik options"); }

void check_limit_margin(const RobotModel& robot, double margin, const std::string& source) {
  for (const int dof : robot.arm_dofs()) {
    const RobotJoint& joint = robot.dof_joint(dof);
    if (joint.lower + margin <= joint.upper - margin) continue;  // every IK call checks: no message unless needed
    std::ostringstream what;
    what << margin << " rad on both sides closes the range of arm joint " << joint.name << " (" << joint.lower
         << " to " << joint.upper << " rad)";
    throw InputError(source + ": " + what.str());
  }
}

IkResult solve_tcp_ik(const RobotModel& robot, const Eigen::Isometry3d& X_WB, const TcpTarget& target,
                      const Eigen::VectorXd& q_start, const IkOptions& options) {
  options.check();
  TG_DEMAND(q_start.size() == robot.dof_count());
  const std::vector<int>& arm = robot.arm_dofs();
  check_limit_margin(robot, options.limit_margin, "ik options: limit_margin");
  const Eigen::VectorXd lower = robot.lower_limits().array() + options.limit_margin;
  const Eigen::VectorXd upper = robot.upper_limits().array() - options.limit_margin;
  Random random(options.seed);

  IkResult best;
  best.q = q_start;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int start = 0; start <= options.restarts; ++start) {
    Eigen::VectorXd q = q_start;
    if (start > 0) {
      for (const int dof : arm) q[dof] = random.uniform(lower[dof], upper[dof]);
    }
    for (const int dof : arm) q[dof] = std::clamp(q[dof], lower[dof], upper[dof]);
    Eigen::MatrixXd jacobian;
    IkError error = evaluate(robot, X_WB, target, q, options, &jacobian);
    for (int iteration = 0; iteration < options.max_iterations && !reached(error, options); ++iteration) {
      ++best.iterations;
      // Damped least squares: dq = J^T (J J^T + lambda^2 I)^-1 (-r).
      const Eigen::MatrixXd JJt = jacobian * jacobian.transpose() +
                                  options.damping * options.damping *
                                      Eigen::MatrixXd::Identity(jacobian.rows(), jacobian.rows());
      Eigen::VectorXd dq = jacobian.transpose() * JJt.ldlt().solve(-error.residual);
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest > kMaxStep) dq *= kMaxStep / largest;
      Eigen::VectorXd q_next = q;
      for (std::size_t c = 0; c < arm.size(); ++c) {
        q_next[arm[c]] = std::clamp(q[arm[c]] + dq[static_cast<int>(c)], lower[arm[c]], upper[arm[c]]);
      }
      Eigen::MatrixXd jacobian_next;
      const IkError next = evaluate(robot, X_WB, target, q_next, options, &jacobian_next);
      if (cost(next) >= cost(error) && dq.norm() < 1e-9) break;  // stuck
      q = q_next;
      error = next;
      jacobian = jacobian_next;
    }
    if (cost(error) < best_cost) {
      best_cost = cost(error);
      best.q = q;
      best.position_error = error.position;
      best.angle_error = error.angle;
      best.reached = reached(error, options);
    }
    if (best.reached) break;
  }
  return best;
}

}  // namespace tg
