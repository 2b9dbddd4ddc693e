#include <gtest/gtest.h>

#include <limits>
#include <utility>

#include "execute/hand_model.h"
#include "robot/kinematics.h"
#include "scene/scene.h"

namespace tg {
namespace {

RobotModel bundled_robot() { return RobotModel::load(data_directory() + "/hands/frh4.json"); }

// Thumb at the origin, index and middle 4 cm across, 2.2 cm apart.
std::vector<std::pair<Sensor, Eigen::Vector3d>> pinch_targets() {
  return {{Sensor::thumb, Eigen::Vector3d::Zero()},
          {Sensor::index, Eigen::Vector3d(0.04, 0.011, 0.0)},
          {Sensor::middle, Eigen::Vector3d(0.04, -0.011, 0.0)}};
}

TEST(PinchAxisOf, RunsFromTheThumbToTheCentreOfTheFingers) {
  const std::optional<Eigen::Vector3d> axis = pinch_axis_of(pinch_targets(), {false, false, false});
  ASSERT_TRUE(axis);
  EXPECT_NEAR((*axis - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
}

TEST(PinchAxisOf, RunsToTheFingerLeftWhenTheOtherIsLeftOut) {
  // The index opened: the axis turns onto the middle's target, atan(1.1 / 4)
  // = 15.4 degrees off the line to both fingers' centre.
  const std::optional<Eigen::Vector3d> axis = pinch_axis_of(pinch_targets(), {false, true, false});
  ASSERT_TRUE(axis);
  EXPECT_NEAR((*axis - Eigen::Vector3d(0.04, -0.011, 0.0).normalized()).norm(), 0.0, 1e-12);
  // The thumb's own flag does not count.
  EXPECT_EQ(pinch_axis_of(pinch_targets(), {true, true, false}), axis);
}

TEST(PinchAxisOf, IsUnsetWithNoOpposingFingerLeft) {
  EXPECT_FALSE(pinch_axis_of(pinch_targets(), {false, true, true}));
  auto on_the_thumb = pinch_targets();
  on_the_thumb[2].second = Eigen::Vector3d::Zero();
  EXPECT_FALSE(pinch_axis_of(on_the_thumb, {false, true, false}));
}

TEST(HandCollisionModel, HoldsTheHandLinksInTheTcpFrame) {
  const RobotModel robot = bundled_robot();
  const Eigen::VectorXd q = robot.with_fingers(robot.initial_configuration(), 0.0);
  const HandCollisionModel hand = hand_collision_model(robot, q);
  // The palm, the hand mount and every finger link are in; no arm link is.
  bool palm = false, thumb = false, pinkie = false;
  for (const CollisionShape& s : hand.shapes) {
    palm = palm || s.link == "palm";
    thumb = thumb || s.link == "thumb_distal";
    pinkie = pinkie || s.link == "pinkie_finger";
    EXPECT_NE(s.link, "forearm");
    EXPECT_NE(s.link, "wrist_roll_link");
  }
  EXPECT_TRUE(palm && thumb && pinkie);

  // Each fingertip RCP (on its pad) lies on the surface of some shape, in
  // the TCP frame as FK puts it: the shapes are where the URDF says.
  const auto X_WL = link_poses(robot, Eigen::Isometry3d::Identity(), q);
  const Eigen::Isometry3d X_HW = tcp_pose(robot, X_WL).inverse();
  for (Rcp rcp : {Rcp::thumb, Rcp::index, Rcp::middle, Rcp::ring, Rcp::pinkie}) {
    const Eigen::Vector3d p_H = X_HW * rcp_position(robot, X_WL, rcp);
    double nearest = std::numeric_limits<double>::infinity();
    for (const CollisionShape& s : hand.shapes)
      nearest = std::min(nearest, std::abs(s.signed_distance(s.X_HS.inverse() * p_H)));
    EXPECT_LT(nearest, 1e-4) << rcp_name(rcp);  // the URDF prints 6 digits
  }
}

// A pinch of a 6 cm wide object from above: thumb at -y, index and middle at +y.
Grasp pinch_from_above() {
  Grasp grasp;
  grasp.centre = Eigen::Vector3d(0.4, 0.0, 0.2);
  grasp.approach = Eigen::Vector3d(0.0, 0.0, 1.0);
  grasp.plane_normal = Eigen::Vector3d(0.0, 1.0, 0.0);
  grasp.tcp_target = grasp.centre + 0.09 * grasp.approach;
  grasp.thumb = grasp.centre + Eigen::Vector3d(0.0, -0.03, 0.0);
  grasp.index = grasp.centre + Eigen::Vector3d(-0.011, 0.03, 0.0);
  grasp.middle = grasp.centre + Eigen::Vector3d(0.011, 0.03, 0.0);
  return grasp;
}

TEST(GraspWidth, IsTheDistanceOfTheFacesAlongThePlaneNormal) {
  EXPECT_NEAR(grasp_width(pinch_from_above()), 0.06, 1e-12);
}

TEST(GraspTcpPose, PalmFacesTheCentreAndFingersOpposeTheThumb) {
  const Grasp grasp = pinch_from_above();
  const Eigen::Isometry3d X = grasp_tcp_pose(grasp, Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(X.translation().isApprox(grasp.tcp_target));
  EXPECT_TRUE((X.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE((X.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
}

TEST(GraspTcpPose, TurnsTheHandsPinchDirectionOntoTheThumbToFingersLine) {
  const Grasp grasp = pinch_from_above();
  const Eigen::Vector3d direction_H = Eigen::Vector3d(1.0, 0.5, 0.0).normalized();
  const Eigen::Vector3d offset_H(0.05, -0.03, 0.0);
  const Eigen::Isometry3d X = grasp_tcp_pose(grasp, Eigen::Vector3d::UnitZ(), offset_H, direction_H);
  EXPECT_TRUE((X.linear() * direction_H).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE((X.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE((X * offset_H).isApprox(grasp.tcp_target));  // the pinch point on the approach line
  EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
}

TEST(HandPinch, LiesInThePalmPlaneAndNarrowsAsTheHandCloses) {
  const RobotModel robot = bundled_robot();
  const Eigen::VectorXd q = robot.initial_configuration();
  const Eigen::Vector3d n = robot.palm_normal_in_tcp().normalized();
  double previous_width = std::numeric_limits<double>::infinity();
  for (const double closure : {0.0, 0.2, 0.4, 0.6}) {
    const HandPinch pinch = hand_pinch(robot, q, closure);
    EXPECT_NEAR(pinch.direction_H.norm(), 1.0, 1e-12);
    EXPECT_NEAR(pinch.direction_H.dot(n), 0.0, 1e-12);
    EXPECT_NEAR(pinch.offset_H.dot(n), 0.0, 1e-12);
    EXPECT_LT(pinch.width, previous_width) << closure;
    previous_width = pinch.width;
    EXPECT_TRUE(pinch.offset_H.isApprox(pinch_offset_in_tcp(robot, q, closure)));
  }
}

TEST(ClosureForWidth, IsTheFirstClosureThatSpansTheWidth) {
  const RobotModel robot = bundled_robot();
  const Eigen::VectorXd q = robot.initial_configuration();
  for (const double width : {0.12, 0.09, 0.06}) {
    const double closure = closure_for_width(robot, q, width);
    EXPECT_LE(hand_pinch(robot, q, closure).width, width) << width;
    EXPECT_GT(hand_pinch(robot, q, closure - 0.01).width, width) << width;
  }
  // Narrower than the hand can pinch: the narrowest pinch.
  const double narrowest = closure_for_width(robot, q, 0.001);
  EXPECT_GT(hand_pinch(robot, q, narrowest).width, 0.001);
  EXPECT_LE(hand_pinch(robot, q, narrowest).width, hand_pinch(robot, q, narrowest + 0.05).width);
  EXPECT_LE(hand_pinch(robot, q, narrowest).width, hand_pinch(robot, q, narrowest - 0.05).width);
  // Wider than the open hand: open.
  EXPECT_EQ(closure_for_width(robot, q, 1.0), 0.0);
}

TEST(ThumbSwapped, PutsTheThumbOnTheOtherFaceAndTurnsTheHandAboutTheApproach) {
  Grasp grasp = pinch_from_above();
  grasp.finger_line = Eigen::Vector3d::UnitX();  // index -> middle, as grasp_for_pair puts them
  grasp.ring = grasp.middle + Eigen::Vector3d(0.022, 0.0, 0.0);
  grasp.thumb_face = 3;
  grasp.finger_face = 5;
  const Grasp swapped = thumb_swapped(grasp);
  EXPECT_TRUE(swapped.thumb.isApprox(0.5 * (grasp.index + grasp.middle)));
  EXPECT_TRUE((0.5 * (swapped.index + swapped.middle)).isApprox(grasp.thumb));
  EXPECT_NEAR((swapped.middle - swapped.index).norm(), (grasp.middle - grasp.index).norm(), 1e-12);
  EXPECT_NEAR(grasp_width(swapped), grasp_width(grasp), 1e-12);
  EXPECT_FALSE(swapped.ring.has_value());
  EXPECT_FALSE(swapped.pinkie.has_value());
  EXPECT_EQ(swapped.thumb_face, 5);
  EXPECT_EQ(swapped.finger_face, 3);
  EXPECT_TRUE(swapped.tcp_target.isApprox(grasp.tcp_target));
  EXPECT_TRUE(swapped.approach.isApprox(grasp.approach));

  // The goal turns 180 degrees about the palm normal, and in each hand the
  // thumb target lies towards -x of the fingers' and the index target
  // towards -y of the middle's (the FRH-4's y axis runs from the index to
  // the pinkie): every finger closes onto the face it faces.
  const Eigen::Vector3d n_H = Eigen::Vector3d::UnitZ();
  const Eigen::Isometry3d X = grasp_tcp_pose(grasp, n_H);
  const Eigen::Isometry3d X_swapped = grasp_tcp_pose(swapped, n_H);
  EXPECT_TRUE(X_swapped.translation().isApprox(X.translation()));
  EXPECT_TRUE((X_swapped.linear() * n_H).isApprox(X.linear() * n_H));
  EXPECT_TRUE((X_swapped.linear() * Eigen::Vector3d::UnitX()).isApprox(-(X.linear() * Eigen::Vector3d::UnitX())));
  for (const auto& [g, X_WH] : {std::pair{grasp, X}, std::pair{swapped, X_swapped}}) {
    const Eigen::Isometry3d X_HW = X_WH.inverse();
    EXPECT_LT((X_HW * g.thumb).x(), (X_HW * g.index).x());
    EXPECT_LT((X_HW * g.index).y(), (X_HW * g.middle).y());
  }
}

// Two faces of a 6 cm slab (x = +-0.03) whose centres lie 5 cm apart along
// the faces (y): the paper's targets make a diagonal pinch; the opposed ones
// lie on one line along the plane normal, through the grasp centre.
TEST(OpposedTargets, PutsThumbAndFingersOnOneLineThroughTheCentre) {
  Grasp grasp;
  grasp.plane_normal = Eigen::Vector3d::UnitX();
  grasp.approach = Eigen::Vector3d::UnitZ();
  grasp.finger_line = Eigen::Vector3d::UnitY();
  grasp.thumb = Eigen::Vector3d(0.43, 0.025, 0.2);
  grasp.index = Eigen::Vector3d(0.37, -0.036, 0.2);
  grasp.middle = Eigen::Vector3d(0.37, -0.014, 0.2);
  grasp.ring = Eigen::Vector3d(0.37, 0.008, 0.2);
  grasp.centre = 0.5 * (grasp.thumb + 0.5 * (grasp.index + grasp.middle));
  grasp.tcp_target = grasp.centre + 0.09 * grasp.approach;
  const Grasp opposed = opposed_targets(grasp);
  const Eigen::Vector3d fingers = 0.5 * (opposed.index + opposed.middle);
  EXPECT_TRUE(opposed.thumb.isApprox(Eigen::Vector3d(0.43, 0.0, 0.2), 1e-12)) << opposed.thumb.transpose();
  EXPECT_TRUE(fingers.isApprox(Eigen::Vector3d(0.37, 0.0, 0.2), 1e-12)) << fingers.transpose();
  EXPECT_NEAR((opposed.middle - opposed.index).norm(), 0.022, 1e-12);
  EXPECT_NEAR(grasp_width(opposed), grasp_width(grasp), 1e-12);
  EXPECT_FALSE(opposed.ring.has_value());
  EXPECT_TRUE(opposed.centre.isApprox(grasp.centre));
  EXPECT_TRUE(opposed.tcp_target.isApprox(grasp.tcp_target));
  // The thumb-to-fingers direction is the plane normal: no diagonal.
  EXPECT_TRUE((fingers - opposed.thumb).normalized().isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  // Targets that already oppose each other stay.
  const Grasp again = opposed_targets(opposed);
  EXPECT_TRUE(again.thumb.isApprox(opposed.thumb, 1e-12));
  EXPECT_TRUE(again.index.isApprox(opposed.index, 1e-12));
}

// A 6 cm pinch from the robot's side of an object at the scenes' default
// position, thumb below and fingers above: the arm cannot roll the hand so
// far (55 mm off with the hand's pinch on the grasp, 85 mm with the TCP's x
// axis, measured), but the same pair with the thumb on top is in reach.
TEST(ThumbSwapped, ReachesAPinchTheArmCannotReachUnswapped) {
  const RobotModel robot = bundled_robot();
  const Eigen::VectorXd q0 = robot.with_fingers(robot.initial_configuration(), 0.0);
  const Eigen::Isometry3d X_WB = base_pose(Eigen::Vector3d::Zero(), 0.0);
  Grasp grasp;
  grasp.centre = Eigen::Vector3d(0.4, 0.0, 0.2);
  grasp.approach = Eigen::Vector3d(-1.0, 0.0, 0.0);
  grasp.plane_normal = Eigen::Vector3d::UnitZ();
  grasp.tcp_target = grasp.centre + 0.09 * grasp.approach;
  grasp.finger_line = Eigen::Vector3d::UnitZ().cross(grasp.approach);  // finger face normal x approach
  grasp.thumb = grasp.centre - 0.03 * Eigen::Vector3d::UnitZ();
  grasp.index = grasp.centre + 0.03 * Eigen::Vector3d::UnitZ() - 0.011 * grasp.finger_line;
  grasp.middle = grasp.centre + 0.03 * Eigen::Vector3d::UnitZ() + 0.011 * grasp.finger_line;
  const HandPinch pinch = hand_pinch(robot, q0, closure_for_width(robot, q0, grasp_width(grasp)));
  const auto reach = [&](const Grasp& g, const Eigen::Vector3d& direction_H) {
    const Eigen::Isometry3d X = grasp_tcp_pose(g, robot.palm_normal_in_tcp(), pinch.offset_H, direction_H);
    TcpTarget target;
    target.p_W = X.translation();
    target.palm_normal_W = X.linear() * robot.palm_normal_in_tcp().normalized();
    target.finger_direction_W = X.linear().col(0);
    return solve_tcp_ik(robot, X_WB, target, q0, IkOptions{});
  };
  const IkResult turned = reach(grasp, pinch.direction_H);
  const IkResult unturned = reach(grasp, Eigen::Vector3d::UnitX());
  EXPECT_FALSE(turned.reached);
  EXPECT_GT(turned.position_error, 0.02);
  EXPECT_FALSE(unturned.reached);
  EXPECT_GT(unturned.position_error, 0.02);
  const Grasp swapped = thumb_swapped(grasp);
  EXPECT_GT(swapped.thumb.z(), swapped.index.z());
  EXPECT_TRUE(reach(swapped, pinch.direction_H).reached);
}

}  // namespace
}  // namespace tg
