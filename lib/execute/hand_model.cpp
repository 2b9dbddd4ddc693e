#include "execute/hand_model.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "robot/kinematics.h"

namespace tg {
namespace {

// An orthonormal basis (first, second, first x second) from two directions.
Eigen::Matrix3d basis(const Eigen::Vector3d& first, const Eigen::Vector3d& second_hint) {
  const Eigen::Vector3d a = first.normalized();
  Eigen::Vector3d b = second_hint - second_hint.dot(a) * a;
  if (b.norm() < 1e-9) b = a.unitOrthogonal();
  b.normalize();
  Eigen::Matrix3d m;
  m.col(0) = a;
  m.col(1) = b;
  m.col(2) = a.cross(b);
  return m;
}

}  // namespace

Eigen::Matrix3d tcp_rotation(const Eigen::Vector3d& palm_normal_in_tcp, const Eigen::Vector3d& normal_W,
                             const Eigen::Vector3d& finger_W, const Eigen::Vector3d& finger_H) {
  const Eigen::Matrix3d in_tcp = basis(palm_normal_in_tcp, finger_H);
  const Eigen::Matrix3d in_world = basis(normal_W, finger_W);
  return in_world * in_tcp.transpose();
}

HandPinch hand_pinch(const RobotModel& robot, const Eigen::VectorXd& q, double closure) {
  const std::vector<Eigen::Isometry3d> X_WL = link_poses(robot, Eigen::Isometry3d::Identity(), robot.with_fingers(q, closure));
  const Eigen::Isometry3d X_HW = tcp_pose(robot, X_WL).inverse();
  const Eigen::Vector3d thumb = X_HW * rcp_position(robot, X_WL, Rcp::thumb);
  const Eigen::Vector3d fingers =
      X_HW * (0.5 * (rcp_position(robot, X_WL, Rcp::index) + rcp_position(robot, X_WL, Rcp::middle)));
  const Eigen::Vector3d n = robot.palm_normal_in_tcp().normalized();
  const auto in_palm_plane = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - v.dot(n) * n); };
  HandPinch pinch;
  pinch.offset_H = in_palm_plane(0.5 * (thumb + fingers));
  const Eigen::Vector3d direction = in_palm_plane(fingers - thumb);
  pinch.direction_H = direction.norm() > 1e-9 ? Eigen::Vector3d(direction.normalized()) : Eigen::Vector3d::UnitX();
  pinch.width = (fingers - thumb).norm();
  return pinch;
}

Eigen::Vector3d pinch_offset_in_tcp(const RobotModel& robot, const Eigen::VectorXd& q, double closure) {
  return hand_pinch(robot, q, closure).offset_H;
}

Eigen::Vector3d fingers_centre(const Grasp& grasp) { return 0.5 * (grasp.index + grasp.middle); }

Grasp thumb_swapped(const Grasp& grasp) {
  Grasp swapped = grasp;
  const Eigen::Vector3d finger_face_centre = fingers_centre(grasp);
  const double spacing = (grasp.middle - grasp.index).norm();
  swapped.finger_line = -grasp.finger_line.normalized();
  swapped.thumb = finger_face_centre;
  swapped.index = grasp.thumb - 0.5 * spacing * swapped.finger_line;
  swapped.middle = grasp.thumb + 0.5 * spacing * swapped.finger_line;
  swapped.ring.reset();
  swapped.pinkie.reset();
  swapped.thumb_face = grasp.finger_face;
  swapped.finger_face = grasp.thumb_face;
  return swapped;
}

Grasp opposed_targets(const Grasp& grasp) {
  Grasp opposed = grasp;
  const Eigen::Vector3d n = grasp.plane_normal.normalized();
  const double thumb_side = (grasp.thumb - grasp.centre).dot(n) >= 0.0 ? 1.0 : -1.0;
  const double half_width = 0.5 * grasp_width(grasp);
  opposed.thumb = grasp.centre + thumb_side * half_width * n;
  const Eigen::Vector3d finger_shift = grasp.centre - thumb_side * half_width * n - fingers_centre(grasp);
  opposed.index = grasp.index + finger_shift;
  opposed.middle = grasp.middle + finger_shift;
  opposed.ring.reset();
  opposed.pinkie.reset();
  return opposed;
}

double grasp_width(const Grasp& grasp) {
  return std::abs((grasp.thumb - fingers_centre(grasp)).dot(grasp.plane_normal.normalized()));
}

double closure_for_width(const RobotModel& robot, const Eigen::VectorXd& q, double width) {
  // The thumb-to-fingers distance falls from open to about 0.8 closed, then
  // grows again as the fingertips pass each other: search the falling part.
  constexpr int kSamples = 100;
  double closure = 0.0;
  double closure_width = 0.0;
  for (int i = 0; i <= kSamples; ++i) {
    const double c = static_cast<double>(i) / kSamples;
    const double w = hand_pinch(robot, q, c).width;
    if (i > 0 && w > closure_width) break;
    closure = c;
    closure_width = w;
    if (w <= width) break;
  }
  return closure;
}

Eigen::Isometry3d grasp_tcp_pose(const Grasp& grasp, const Eigen::Vector3d& palm_normal_in_tcp,
                                 const Eigen::Vector3d& pinch_offset_H, const Eigen::Vector3d& pinch_direction_H) {
  const Eigen::Vector3d normal_W = -grasp.approach.normalized();
  const Eigen::Vector3d fingers_W = fingers_centre(grasp) - grasp.thumb;
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  X_WH.linear() = tcp_rotation(palm_normal_in_tcp, normal_W, fingers_W, pinch_direction_H);
  const Eigen::Vector3d n_H = palm_normal_in_tcp.normalized();
  const Eigen::Vector3d in_plane_H = pinch_offset_H - pinch_offset_H.dot(n_H) * n_H;
  X_WH.translation() = grasp.tcp_target - X_WH.linear() * in_plane_H;
  return X_WH;
}

std::vector<int> hand_links(const RobotModel& robot) {
  const auto& links = robot.links();
  const auto& joints = robot.joints();
  // Up from the TCP link through fixed joints: the hand's rigid root.
  int root = robot.tcp_link();
  while (links[root].parent_joint >= 0 && joints[links[root].parent_joint].type == JointType::fixed)
    root = joints[links[root].parent_joint].parent_link;
  std::vector<int> hand;
  std::vector<int> pending{root};
  while (!pending.empty()) {
    const int l = pending.back();
    pending.pop_back();
    hand.push_back(l);
    // Children in reverse so that links are visited in the model's order.
    for (auto it = links[l].child_joints.rbegin(); it != links[l].child_joints.rend(); ++it)
      pending.push_back(joints[*it].child_link);
  }
  return hand;
}

HandCollisionModel hand_collision_model(const RobotModel& robot, const Eigen::VectorXd& q) {
  const std::vector<Eigen::Isometry3d> X_WL = link_poses(robot, Eigen::Isometry3d::Identity(), q);
  const Eigen::Isometry3d X_HW = tcp_pose(robot, X_WL).inverse();
  const auto& links = robot.links();
  HandCollisionModel hand;
  for (const int l : hand_links(robot)) {
    const Eigen::Isometry3d X_HL = X_HW * X_WL[l];
    for (const RobotShape& shape : links[l].shapes) {
      const Eigen::Isometry3d X_HS = X_HL * shape.X_LS;
      switch (shape.kind) {
        case RobotShape::Kind::box:
          hand.shapes.push_back(make_box(X_HS, 0.5 * shape.box_size, links[l].name));
          break;
        case RobotShape::Kind::sphere:
          hand.shapes.push_back(make_sphere(X_HS.translation(), shape.radius, links[l].name));
          break;
        case RobotShape::Kind::capsule: {
          const double half = std::max(0.0, 0.5 * shape.length - shape.radius);
          const Eigen::Vector3d axis = X_HS.linear().col(2);
          hand.shapes.push_back(make_capsule(X_HS.translation() - half * axis, X_HS.translation() + half * axis,
                                             shape.radius, links[l].name));
          break;
        }
      }
    }
  }
  TG_DEMAND(!hand.shapes.empty());
  return hand;
}

std::vector<std::pair<Sensor, Eigen::Vector3d>> finger_targets_of(const Grasp& grasp) {
  std::vector<std::pair<Sensor, Eigen::Vector3d>> targets{
      {Sensor::thumb, grasp.thumb}, {Sensor::index, grasp.index}, {Sensor::middle, grasp.middle}};
  if (grasp.ring) targets.emplace_back(Sensor::ring, *grasp.ring);
  if (grasp.pinkie) targets.emplace_back(Sensor::pinkie, *grasp.pinkie);
  return targets;
}

std::optional<Eigen::Vector3d> pinch_axis_of(const std::vector<std::pair<Sensor, Eigen::Vector3d>>& targets,
                                             const std::vector<bool>& left_out) {
  TG_DEMAND(left_out.size() == targets.size());
  std::optional<Eigen::Vector3d> thumb;
  Eigen::Vector3d fingers = Eigen::Vector3d::Zero();
  int count = 0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (targets[i].first == Sensor::thumb) {
      thumb = targets[i].second;
    } else if (!left_out[i]) {
      fingers += targets[i].second;
      ++count;
    }
  }
  if (!thumb || count == 0) return std::nullopt;
  const Eigen::Vector3d axis = fingers / count - *thumb;
  if (axis.norm() < 1e-9) return std::nullopt;
  return axis.normalized();
}

double finger_closure(const RobotModel& robot, const Eigen::VectorXd& q, Sensor finger) {
  const RobotFinger& f = robot.finger(finger);
  double sum = 0.0;
  int n = 0;
  for (std::size_t j = 0; j < f.dofs.size(); ++j) {
    const double span = f.closed_angles[j] - f.open_angles[j];
    if (std::abs(span) < 1e-9) continue;
    sum += (q[f.dofs[j]] - f.open_angles[j]) / span;
    ++n;
  }
  return n == 0 ? 0.0 : std::clamp(sum / n, 0.0, 1.0);
}

}  // namespace tg
