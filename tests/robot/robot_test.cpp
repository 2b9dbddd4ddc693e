#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <functional>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "core/error.h"
#include "core/json_io.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"

#include "support/bundled_robot.h"
#include "support/data_path.h"

namespace tg {
namespace {

using testing::bundled_robot;
using testing::data_path;


std::vector<Eigen::Isometry3d> poses(const Eigen::VectorXd& q) {
  return link_poses(bundled_robot(), Eigen::Isometry3d::Identity(), q);
}

int link(const std::string& name) {
  const int index = bundled_robot().find_link(name);
  EXPECT_GE(index, 0) << name;
  return index;
}

// The chain of revolute joint names from the root to `link_name`.
std::vector<std::string> revolute_chain(const std::string& link_name) {
  const RobotModel& robot = bundled_robot();
  std::vector<std::string> chain;
  for (int l = robot.find_link(link_name); robot.links()[l].parent_joint >= 0;) {
    const RobotJoint& joint = robot.joints()[robot.links()[l].parent_joint];
    if (joint.type == JointType::revolute) chain.insert(chain.begin(), joint.name);
    l = joint.parent_link;
  }
  return chain;
}

// Signed distance of p from the surface of a shape (negative inside) and the
// outward surface normal at the closest surface point; shape in world.
double shape_distance(const RobotShape& shape, const Eigen::Isometry3d& X_WS, const Eigen::Vector3d& p_W,
                      Eigen::Vector3d* normal_W) {
  const Eigen::Vector3d p = X_WS.inverse() * p_W;
  if (shape.kind == RobotShape::Kind::capsule) {
    const double half = shape.length / 2 - shape.radius;
    const Eigen::Vector3d axis_point(0, 0, std::clamp(p.z(), -half, half));
    const Eigen::Vector3d radial = p - axis_point;
    *normal_W = X_WS.linear() * radial.normalized();
    return radial.norm() - shape.radius;
  }
  if (shape.kind == RobotShape::Kind::sphere) {
    *normal_W = X_WS.linear() * p.normalized();
    return p.norm() - shape.radius;
  }
  // Box: distance to the face the point is nearest to (the point lies on a face here).
  const Eigen::Vector3d half = shape.box_size / 2;
  int axis = 0;
  double best = -1e9;
  for (int k = 0; k < 3; ++k) {
    const double d = std::abs(p[k]) - half[k];
    if (d > best) {
      best = d;
      axis = k;
    }
  }
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[axis] = p[axis] > 0 ? 1.0 : -1.0;
  *normal_W = X_WS.linear() * n;
  return best;
}

TEST(RobotModelTest, UrdfLoadsWithoutWarnings) {
  const RobotModel& robot = bundled_robot();
  EXPECT_TRUE(robot.urdf_messages().empty());
  for (const std::string& message : robot.urdf_messages()) ADD_FAILURE() << message;
  EXPECT_EQ(robot.name(), "rm501_frh4");
  EXPECT_EQ(robot.dof_count(), 15);
  EXPECT_EQ(robot.arm_dofs().size(), 6u);
}

TEST(RobotModelTest, KinematicTreeIsTheRm501WithAnFrh4Hand) {
  // Sec. III: the five RM-501 axes (waist, shoulder, elbow, wrist pitch, wrist
  // roll) plus a sixth before the TCP; Fig. 1: a 9-DoF five-finger hand.
  const std::vector<std::string> arm{"waist", "shoulder", "elbow", "wrist_pitch", "wrist_roll", "wrist_yaw"};
  EXPECT_EQ(revolute_chain("palm"), arm);
  EXPECT_EQ(revolute_chain("tcp"), arm);
  auto with_arm = [&](std::vector<std::string> finger) {
    finger.insert(finger.begin(), arm.begin(), arm.end());
    return finger;
  };
  EXPECT_EQ(revolute_chain("thumb_distal"), with_arm({"thumb_rotation", "thumb_mcp", "thumb_ip"}));
  EXPECT_EQ(revolute_chain("index_distal"), with_arm({"index_mcp", "index_pip"}));
  EXPECT_EQ(revolute_chain("middle_distal"), with_arm({"middle_mcp", "middle_pip"}));
  EXPECT_EQ(revolute_chain("ring_finger"), with_arm({"ring_mcp"}));
  EXPECT_EQ(revolute_chain("pinkie_finger"), with_arm({"pinkie_mcp"}));
  // The tcp frame is welded to the palm.
  const RobotJoint& tcp_joint = bundled_robot().joints()[bundled_robot().links()[link("tcp")].parent_joint];
  EXPECT_EQ(tcp_joint.type, JointType::fixed);
  EXPECT_EQ(tcp_joint.parent_link, link("palm"));

  // Axes in the zero configuration (arm pointing up): waist vertical, shoulder,
  // elbow and wrist pitch parallel and horizontal, wrist roll along the
  // forearm, the sixth axis perpendicular to both.
  const RobotModel& robot = bundled_robot();
  const std::vector<Eigen::Isometry3d> X_WL = poses(Eigen::VectorXd::Zero(robot.dof_count()));
  auto axis_W = [&](const std::string& joint_name) {
    const RobotJoint& joint = robot.joints()[robot.find_joint(joint_name)];
    return Eigen::Vector3d(X_WL[joint.child_link].linear() * joint.axis_J);
  };
  EXPECT_NEAR(std::abs(axis_W("waist").z()), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(axis_W("shoulder").dot(axis_W("elbow"))), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(axis_W("shoulder").dot(axis_W("wrist_pitch"))), 1.0, 1e-9);
  EXPECT_NEAR(axis_W("shoulder").z(), 0.0, 1e-9);
  const Eigen::Vector3d forearm =
      (X_WL[link("wrist_pitch_link")].translation() - X_WL[link("forearm")].translation()).normalized();
  EXPECT_NEAR(std::abs(axis_W("wrist_roll").dot(forearm)), 1.0, 1e-9);
  EXPECT_NEAR(axis_W("wrist_yaw").dot(axis_W("wrist_roll")), 0.0, 1e-9);
  EXPECT_NEAR(axis_W("wrist_yaw").dot(axis_W("wrist_pitch")), 0.0, 1e-9);
  // The index, middle, ring and pinkie flex about parallel axes; the thumb's
  // rotation turns it about the palm's long axis.
  for (const char* joint : {"index_pip", "middle_mcp", "middle_pip", "ring_mcp", "pinkie_mcp"}) {
    EXPECT_NEAR(axis_W("index_mcp").dot(axis_W(joint)), 1.0, 1e-9) << joint;
  }
  const Eigen::Vector3d palm_long = X_WL[link("palm")].linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::abs(axis_W("thumb_rotation").dot(palm_long)), 1.0, 1e-9);
}

TEST(RobotModelTest, MassesAndInertiasArePlausible) {
  const RobotModel& robot = bundled_robot();
  double hand_mass = 0.0;
  for (const RobotLink& l : robot.links()) {
    // Massless links are frames welded to a massive link (their mass is counted there).
    if (l.name == "tcp" || l.name == "hand_mount") {
      EXPECT_EQ(l.mass, 0.0);
      EXPECT_FALSE(l.child_joints.empty() && l.name != "tcp");
      continue;
    }
    EXPECT_GT(l.mass, 0.0) << l.name;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(l.inertia_L);
    const Eigen::Vector3d I = eigen.eigenvalues();
    EXPECT_GT(I.minCoeff(), 0.0) << l.name;
    // Triangle inequality of principal moments: a physical rigid body.
    EXPECT_LE(I.maxCoeff(), I.sum() - I.maxCoeff() + 1e-15) << l.name;
    EXPECT_FALSE(l.shapes.empty()) << l.name;
  }
  for (int f = 0; f < kFingerCount; ++f) {
    for (const int dof : robot.finger(finger_sensor(f)).dofs) {
      const double m = robot.links()[robot.dof_joint(dof).child_link].mass;
      EXPECT_GE(m, 0.01) << robot.dof_joint(dof).name;   // tens of grams
      EXPECT_LE(m, 0.1) << robot.dof_joint(dof).name;
      hand_mass += m;
    }
  }
  hand_mass += robot.links()[link("palm")].mass;
  EXPECT_GT(hand_mass, 0.3);
  EXPECT_LT(hand_mass, 1.0);
}

TEST(RobotModelTest, JointLimitsFrictionAndInitialConfiguration) {
  const RobotModel& robot = bundled_robot();
  for (int dof = 0; dof < robot.dof_count(); ++dof) {
    const RobotJoint& joint = robot.dof_joint(dof);
    EXPECT_LT(joint.lower, joint.upper) << joint.name;
    EXPECT_GT(joint.friction, 0.0) << joint.name;
    EXPECT_GT(joint.effort, 0.0) << joint.name;
    const double q0 = robot.initial_configuration()[dof];
    EXPECT_GE(q0, joint.lower) << joint.name;
    EXPECT_LE(q0, joint.upper) << joint.name;
  }
  // Fingers yield before the arm: every finger joint has less friction than any arm joint.
  double finger_friction = 0.0, arm_friction = 1e9;
  for (int dof = 0; dof < robot.dof_count(); ++dof) {
    const bool arm = std::find(robot.arm_dofs().begin(), robot.arm_dofs().end(), dof) != robot.arm_dofs().end();
    (arm ? arm_friction : finger_friction) = arm ? std::min(arm_friction, robot.dof_joint(dof).friction)
                                                 : std::max(finger_friction, robot.dof_joint(dof).friction);
  }
  EXPECT_LT(finger_friction * 10, arm_friction);
}

TEST(RobotModelTest, SensorPadsLieOnTheirSensorGeometry) {
  const RobotModel& robot = bundled_robot();
  const std::vector<Eigen::Isometry3d> X_WL = poses(robot.initial_configuration());
  for (int s = 0; s < kSensorCount; ++s) {
    const Sensor sensor = static_cast<Sensor>(s);
    const RobotSensor& area = robot.sensor(sensor);
    int sensor_shapes = 0;
    for (const RobotShape& shape : robot.links()[area.link].shapes) {
      if (shape.sensor != sensor) continue;
      ++sensor_shapes;
      EXPECT_EQ(shape.name, std::string(sensor_name(sensor)) + "_sensor");
      Eigen::Vector3d surface_normal;
      const double distance =
          shape_distance(shape, X_WL[area.link] * shape.X_LS, sensor_center(robot, X_WL, sensor), &surface_normal);
      EXPECT_NEAR(distance, 0.0, 2e-4) << sensor_name(sensor);
      // The pad normal is the sensor surface's own normal at the pad centre.
      EXPECT_GT(surface_normal.dot(sensor_normal(robot, X_WL, sensor)), std::cos(2.0 * M_PI / 180)) << sensor_name(sensor);
    }
    EXPECT_EQ(sensor_shapes, 1) << sensor_name(sensor);
  }
  // The palm's pad faces along the palm normal.
  const Eigen::Isometry3d X_WT = tcp_pose(robot, X_WL);
  EXPECT_GT(sensor_normal(robot, X_WL, Sensor::palm).dot(X_WT.linear() * robot.palm_normal_in_tcp()), 0.9999);
}

TEST(RobotModelTest, FingertipControlPointsAreThePadCentres) {
  const RobotModel& robot = bundled_robot();
  const std::vector<Eigen::Isometry3d> X_WL = poses(robot.initial_configuration());
  for (int f = 0; f < kFingerCount; ++f) {
    const Sensor finger = finger_sensor(f);
    EXPECT_LT((rcp_position(robot, X_WL, fingertip_rcp(finger)) - sensor_center(robot, X_WL, finger)).norm(), 1e-12)
        << sensor_name(finger);
  }
  EXPECT_EQ(robot.control_point(Rcp::tcp).link, robot.tcp_link());
}

TEST(RobotModelTest, RcpsAndSensorsCorrespondThroughTheMappingOnly) {
  // Each finger is a sensor and an RCP of the same name.
  for (int f = 0; f < kFingerCount; ++f) {
    const Sensor finger = finger_sensor(f);
    EXPECT_NE(finger, Sensor::palm);
    EXPECT_EQ(std::string(rcp_name(fingertip_rcp(finger))), sensor_name(finger));
    EXPECT_EQ(rcp_at(finger), fingertip_rcp(finger));
    EXPECT_EQ(sensor_at(fingertip_rcp(finger)), finger);
  }
  // The sixth entries differ: the palm is moved by the TCP, the TCP carries the palm.
  EXPECT_EQ(rcp_at(Sensor::palm), Rcp::tcp);
  EXPECT_EQ(sensor_at(Rcp::tcp), Sensor::palm);
  for (int r = 0; r < kRcpCount; ++r) {
    const Rcp rcp = static_cast<Rcp>(r);
    EXPECT_EQ(rcp_from_name(rcp_name(rcp)), rcp) << rcp_name(rcp);
    EXPECT_EQ(rcp_at(sensor_at(rcp)), rcp) << rcp_name(rcp);
  }
  EXPECT_FALSE(rcp_from_name("palm").has_value());
  EXPECT_FALSE(rcp_from_name("wrist").has_value());
  // The palm sensor sits on the TCP's rigid group: the palm link carries both.
  const RobotModel& robot = bundled_robot();
  EXPECT_EQ(robot.sensor(Sensor::palm).link, robot.palm_link());
  EXPECT_EQ(robot.control_point(rcp_at(Sensor::palm)).link, robot.tcp_link());
}

TEST(RobotModelTest, EachRcpSitsAtTheCentreOfMassOfItsRigidBody) {
  // ODE's linear motor (the virtual actuator) drives a body's centre of mass;
  // the simulation relies on the RCP being there (docs/robot.md).
  const RobotModel& robot = bundled_robot();
  const std::vector<Eigen::Isometry3d> X_WL = poses(robot.initial_configuration());
  for (int r = 0; r < kRcpCount; ++r) {
    const Rcp rcp = static_cast<Rcp>(r);
    // The rigid body: the RCP's link and every link welded to it.
    int root = robot.control_point(rcp).link;
    while (robot.links()[root].parent_joint >= 0 &&
           robot.joints()[robot.links()[root].parent_joint].type == JointType::fixed) {
      root = robot.joints()[robot.links()[root].parent_joint].parent_link;
    }
    double mass = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (std::size_t l = 0; l < robot.links().size(); ++l) {
      int up = static_cast<int>(l);
      while (up != root && robot.links()[up].parent_joint >= 0 &&
             robot.joints()[robot.links()[up].parent_joint].type == JointType::fixed) {
        up = robot.joints()[robot.links()[up].parent_joint].parent_link;
      }
      if (up != root) continue;
      mass += robot.links()[l].mass;
      moment += robot.links()[l].mass * (X_WL[l] * robot.links()[l].com_L);
    }
    EXPECT_LT((moment / mass - rcp_position(robot, X_WL, rcp)).norm(), 1e-4) << rcp_name(rcp);
  }
}

// The largest distance between the thumb pad and a finger pad over the
// fingers' range from open to closed while the pads face each other (each
// pad normal within 45 degrees of the line to the other pad): what the hand
// can span in a grasp.
double opposed_span(Sensor finger) {
  const RobotModel& robot = bundled_robot();
  double span = 0.0;
  for (int a = 0; a <= 20; ++a) {
    for (int b = 0; b <= 20; ++b) {
      Eigen::VectorXd q = robot.initial_configuration();
      const RobotFinger& thumb = robot.finger(Sensor::thumb);
      const RobotFinger& other = robot.finger(finger);
      for (std::size_t k = 0; k < thumb.dofs.size(); ++k) {
        q[thumb.dofs[k]] = thumb.open_angles[k] + a / 20.0 * (thumb.closed_angles[k] - thumb.open_angles[k]);
      }
      for (std::size_t k = 0; k < other.dofs.size(); ++k) {
        q[other.dofs[k]] = other.open_angles[k] + b / 20.0 * (other.closed_angles[k] - other.open_angles[k]);
      }
      const std::vector<Eigen::Isometry3d> X_WL = poses(q);
      const Eigen::Vector3d p_thumb = sensor_center(robot, X_WL, Sensor::thumb);
      const Eigen::Vector3d p_finger = sensor_center(robot, X_WL, finger);
      const Eigen::Vector3d towards = (p_finger - p_thumb).normalized();
      if (sensor_normal(robot, X_WL, Sensor::thumb).dot(towards) > std::cos(M_PI / 4) &&
          sensor_normal(robot, X_WL, finger).dot(-towards) > std::cos(M_PI / 4)) {
        span = std::max(span, (p_finger - p_thumb).norm());
      }
    }
  }
  return span;
}

TEST(RobotModelTest, HandProfileParametersFitTheHand) {
  const RobotModel& robot = bundled_robot();
  const HandProfile& hand = robot.hand();
  // d_max: the hand's span bounds the face distance the planner admits.
  const double index_span = opposed_span(Sensor::index);
  const double middle_span = opposed_span(Sensor::middle);
  EXPECT_GE(std::min(index_span, middle_span), hand.filters.d_max) << index_span << " " << middle_span;
  // ... and is not far below it (the box's 15 cm side must not fit).
  EXPECT_LT(std::max(index_span, middle_span), 0.15);
  EXPECT_LT(hand.filters.d_min, hand.filters.d_max);

  // finger_spacing: the distance between neighbouring opposing fingers.
  const std::vector<Eigen::Isometry3d> X_WL = poses(robot.initial_configuration());
  auto base = [&](const char* joint) {
    return X_WL[robot.joints()[robot.find_joint(joint)].child_link].translation();
  };
  EXPECT_NEAR((base("index_mcp") - base("middle_mcp")).norm(), hand.geometry.finger_spacing, 1e-3);
  EXPECT_NEAR((base("middle_mcp") - base("ring_mcp")).norm(), hand.geometry.finger_spacing, 2e-3);

  // approach_distance: about a finger length (middle finger, MCP to tip).
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.dof_count());
  const std::vector<Eigen::Isometry3d> X_zero = poses(zero);
  const double finger_length =
      (rcp_position(robot, X_zero, Rcp::middle) - X_zero[link("middle_proximal")].translation()).norm();
  EXPECT_GT(hand.geometry.approach_distance, 0.7 * finger_length);
  EXPECT_LT(hand.geometry.approach_distance, 1.3 * finger_length);
}

TEST(KinematicsTest, ZeroConfigurationPointsUp) {
  const RobotModel& robot = bundled_robot();
  const std::vector<Eigen::Isometry3d> X_WL = poses(Eigen::VectorXd::Zero(robot.dof_count()));
  const Eigen::Isometry3d X_WT = tcp_pose(robot, X_WL);
  // Shoulder 0.30, upper arm 0.35, forearm 0.30, wrist 0.04 + 0.05 + 0.03, palm to TCP 0.05 (docs/robot.md).
  EXPECT_NEAR(X_WT.translation().z(), 1.12, 1e-9);
  EXPECT_NEAR(X_WT.translation().x(), 0.015, 1e-9);
  EXPECT_NEAR((X_WT.linear() * Eigen::Vector3d::UnitX()).z(), 1.0, 1e-9);   // fingers point up
  EXPECT_NEAR((X_WT.linear() * robot.palm_normal_in_tcp()).x(), 1.0, 1e-9);  // palm faces +X
}

TEST(KinematicsTest, BasePoseMovesEveryLink) {
  const RobotModel& robot = bundled_robot();
  const Eigen::Isometry3d X_WB = base_pose(Eigen::Vector3d(0.1, 0.2, 0.0), M_PI / 2);
  const std::vector<Eigen::Isometry3d> moved = link_poses(robot, X_WB, robot.initial_configuration());
  const std::vector<Eigen::Isometry3d> at_origin = poses(robot.initial_configuration());
  for (std::size_t l = 0; l < moved.size(); ++l) {
    EXPECT_TRUE(moved[l].isApprox(X_WB * at_origin[l], 1e-12)) << robot.links()[l].name;
  }
}

TEST(KinematicsTest, InitialConfigurationHoldsTheHandAboveTheWorkspace) {
  const RobotModel& robot = bundled_robot();
  const std::vector<Eigen::Isometry3d> X_WL = poses(robot.initial_configuration());
  const Eigen::Isometry3d X_WT = tcp_pose(robot, X_WL);
  // Above a 20 cm object at (0.4, 0, 0.2) with clearance, palm facing down.
  EXPECT_GT(X_WT.translation().z(), 0.45);
  EXPECT_LT((X_WT.linear() * robot.palm_normal_in_tcp()).z(), -0.99);
  for (int r = 0; r < kRcpCount; ++r) EXPECT_GT(rcp_position(robot, X_WL, static_cast<Rcp>(r)).z(), 0.40);
}

TEST(KinematicsTest, IkReachesAllAroundATwentyCentimetreObject) {
  const RobotModel& robot = bundled_robot();
  const Eigen::Vector3d centre(0.40, 0.0, 0.20);
  const double half = 0.10, approach = robot.hand().geometry.approach_distance;
  const Eigen::Vector3d directions[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                        Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY()};
  for (const Eigen::Vector3d& direction : directions) {
    TcpTarget target;
    target.p_W = centre + direction * (half + approach);
    target.palm_normal_W = -direction;
    const IkResult result = solve_tcp_ik(robot, Eigen::Isometry3d::Identity(), target, robot.initial_configuration());
    EXPECT_TRUE(result.reached) << direction.transpose() << " error " << result.position_error;
    // Verify independently by forward kinematics, and the limits.
    const Eigen::Isometry3d X_WT = tcp_pose(robot, poses(result.q));
    EXPECT_LT((X_WT.translation() - target.p_W).norm(), IkOptions().position_tolerance + 1e-12);
    EXPECT_GT((X_WT.linear() * robot.palm_normal_in_tcp()).dot(-direction), std::cos(IkOptions().angle_tolerance) - 1e-12);
    EXPECT_TRUE((result.q.array() >= robot.lower_limits().array()).all());
    EXPECT_TRUE((result.q.array() <= robot.upper_limits().array()).all());
    // Fingers untouched.
    for (int f = 0; f < kFingerCount; ++f) {
      for (const int dof : robot.finger(finger_sensor(f)).dofs) {
        EXPECT_EQ(result.q[dof], robot.initial_configuration()[dof]);
      }
    }
  }
}

// The reach stated in docs/robot.md: a sphere of radius 4 cm at (x, 0, 0.2),
// the TCP at the approach distance outside it with the palm facing its centre.
bool reachable(double x, const Eigen::Vector3d& direction) {
  const RobotModel& robot = bundled_robot();
  TcpTarget target;
  target.p_W = Eigen::Vector3d(x, 0.0, 0.2) + direction * (0.04 + robot.hand().geometry.approach_distance);
  target.palm_normal_W = -direction;
  return solve_tcp_ik(robot, Eigen::Isometry3d::Identity(), target, robot.initial_configuration()).reached;
}

TEST(KinematicsTest, ReachIsAsDocumented) {
  const Eigen::Vector3d top = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d sides[] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                   -Eigen::Vector3d::UnitY()};
  // From above: centre x in [0.30, 0.80] m, and not at 0.25 or 0.85.
  for (double x = 0.30; x <= 0.80 + 1e-9; x += 0.05) EXPECT_TRUE(reachable(x, top)) << x;
  EXPECT_FALSE(reachable(0.25, top));
  EXPECT_FALSE(reachable(0.85, top));
  // All around (above and the four sides): x in [0.35, 0.50] m.
  for (double x = 0.35; x <= 0.50 + 1e-9; x += 0.05) {
    for (const Eigen::Vector3d& side : sides) EXPECT_TRUE(reachable(x, side)) << x << " " << side.transpose();
  }
  EXPECT_FALSE(reachable(0.30, -Eigen::Vector3d::UnitX()));   // too close for the near side
  EXPECT_FALSE(reachable(0.55, Eigen::Vector3d::UnitX()));    // too far for the far side
}

TEST(KinematicsTest, IkReportsAnUnreachableTarget) {
  const RobotModel& robot = bundled_robot();
  TcpTarget target;
  target.p_W = Eigen::Vector3d(1.5, 0.0, 0.3);
  IkOptions options;
  options.restarts = 3;
  const IkResult result = solve_tcp_ik(robot, Eigen::Isometry3d::Identity(), target, robot.initial_configuration(), options);
  EXPECT_FALSE(result.reached);
  EXPECT_GT(result.position_error, 0.5);
}

// The TCP pose of a configuration with the wrist pitch 0.01 rad off its
// lower limit: reached where it is without a margin; with a 0.05 rad
// margin and no restarts the arm cannot hold that pose on the same branch,
// and whatever the solver returns keeps every arm joint inside the narrowed
// limits. A margin that closes a joint's range is refused.
TEST(KinematicsTest, ALimitMarginKeepsTheArmThatFarInsideItsLimits) {
  const RobotModel& robot = bundled_robot();
  const int wrist_pitch = robot.find_dof("wrist_pitch");
  ASSERT_GE(wrist_pitch, 0);
  Eigen::VectorXd q = robot.initial_configuration();
  q[wrist_pitch] = robot.lower_limits()[wrist_pitch] + 0.01;
  const Eigen::Isometry3d X_WT = tcp_pose(robot, poses(q));
  TcpTarget target;
  target.p_W = X_WT.translation();
  target.palm_normal_W = X_WT.linear() * robot.palm_normal_in_tcp();
  target.finger_direction_W = X_WT.linear().col(0);

  IkOptions options;
  options.restarts = 0;
  const IkResult free = solve_tcp_ik(robot, Eigen::Isometry3d::Identity(), target, q, options);
  EXPECT_TRUE(free.reached);
  EXPECT_EQ(free.iterations, 0);

  options.limit_margin = 0.05;
  const IkResult narrowed = solve_tcp_ik(robot, Eigen::Isometry3d::Identity(), target, q, options);
  EXPECT_FALSE(narrowed.reached) << "position error " << narrowed.position_error << " m, angle error "
                                 << narrowed.angle_error << " rad";
  for (const int dof : robot.arm_dofs()) {
    EXPECT_GE(narrowed.q[dof], robot.lower_limits()[dof] + options.limit_margin) << robot.dof_joint(dof).name;
    EXPECT_LE(narrowed.q[dof], robot.upper_limits()[dof] - options.limit_margin) << robot.dof_joint(dof).name;
  }

  options.limit_margin = 1.6;  // the shoulder's range is 2.8 rad
  try {
    solve_tcp_ik(robot, Eigen::Isometry3d::Identity(), target, q, options);
    ADD_FAILURE() << "no error for a margin that closes a joint's range";
  } catch (const InputError& error) {
    EXPECT_TRUE(std::regex_search(std::string(error.what()),
                                  std::regex("ik options: limit_margin: 1.6 rad on both sides closes the range of arm "
                                             "joint shoulder \\(-0.9 to 1.9 rad\\)")))
        << error.what();
  }
}

class RobotModelErrorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::path(::testing::TempDir()) /
              ("tg-robot-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  void expect_error(const std::function<void(std::string&)>& edit_urdf, const std::function<void(Json&)>& edit_profile,
                    const std::string& pattern) {
    std::ifstream in(data_path("robots/rm501_frh4.urdf"));
    std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    edit_urdf(urdf);
    std::ofstream(folder_ / "robot.urdf") << urdf;
    Json profile = JsonDocument::read(data_path("hands/frh4.json"), "hand-profile", 1).json();
    profile["urdf"] = "robot.urdf";
    edit_profile(profile);
    std::ofstream(folder_ / "hand.json") << profile.dump(2);
    try {
      RobotModel::load((folder_ / "hand.json").string());
      ADD_FAILURE() << "no error, expected " << pattern;
    } catch (const InputError& error) {
      EXPECT_TRUE(std::regex_search(std::string(error.what()), std::regex(pattern))) << error.what();
    }
  }

  std::filesystem::path folder_;
};

void keep(std::string&) {}
void keep_profile(Json&) {}

// Replaces every occurrence (the generator writes each shape as <visual> and <collision>).
void replace(std::string& text, const std::string& from, const std::string& to) {
  ASSERT_NE(text.find(from), std::string::npos) << from;
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

TEST_F(RobotModelErrorTest, RefusesInconsistentFiles) {
  expect_error([](std::string& u) { replace(u, "<robot name", "<robut name"); }, keep_profile, "robot.urdf.*not a valid URDF");
  expect_error([](std::string& u) { replace(u, "name=\"index_sensor\"", "name=\"index_pad\""); }, keep_profile,
               "index_distal.*index_sensor");
  expect_error(keep, [](Json& p) { p["sensors"][2]["link"] = "nose"; }, "sensor link \"nose\"");
  expect_error(keep, [](Json& p) { p["control_points"][0]["link"] = "nose"; }, "control point link \"nose\"");
  expect_error(keep, [](Json& p) { p["tcp_link"] = "nose"; }, "tcp_link \"nose\"");
  expect_error(keep, [](Json& p) { p["fingers"][1]["joints"][0] = "knee"; }, "finger joint \"knee\"");
  expect_error(keep, [](Json& p) { p["fingers"][1]["closed_angles"][0] = 3.0; }, "outside its limits");
  expect_error(keep, [](Json& p) { p["initial_configuration"]["elbow"] = -1.0; }, "initial angle -1 of joint \"elbow\"");
  expect_error(keep, [](Json& p) { p["initial_configuration"]["knee"] = 0.0; }, "\"knee\"");
  expect_error([](std::string& u) { replace(u, "type=\"revolute\"", "type=\"prismatic\""); }, keep_profile,
               "not supported");
  expect_error([](std::string& u) { replace(u, "<cylinder radius=\"0.06\" length=\"0.26\"", "<cylinder radius=\"0.06\" length=\"0.05\""); },
               keep_profile, "shorter than its diameter");
}

}  // namespace
}  // namespace tg
