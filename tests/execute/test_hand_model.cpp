#include <gtest/gtest.h>

#include <limits>

#include "execute/hand_model.h"
#include "robot/kinematics.h"
#include "scene/scene.h"

namespace tg {
namespace {

RobotModel bundled_robot() { return RobotModel::load(data_directory() + "/hands/frh4.json"); }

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

}  // namespace
}  // namespace tg
