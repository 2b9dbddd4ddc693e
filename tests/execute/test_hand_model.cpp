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

TEST(GraspTcpPose, PalmFacesTheCentreAndFingersOpposeTheThumb) {
  Grasp grasp;
  grasp.centre = Eigen::Vector3d(0.4, 0.0, 0.2);
  grasp.approach = Eigen::Vector3d(0.0, 0.0, 1.0);
  grasp.tcp_target = grasp.centre + 0.09 * grasp.approach;
  grasp.thumb = grasp.centre + Eigen::Vector3d(0.0, -0.03, 0.0);
  grasp.index = grasp.centre + Eigen::Vector3d(-0.011, 0.03, 0.0);
  grasp.middle = grasp.centre + Eigen::Vector3d(0.011, 0.03, 0.0);
  const Eigen::Isometry3d X = grasp_tcp_pose(grasp, Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(X.translation().isApprox(grasp.tcp_target));
  EXPECT_TRUE((X.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE((X.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_NEAR(X.linear().determinant(), 1.0, 1e-12);
}

}  // namespace
}  // namespace tg
