#pragma once
// What the execution needs of the robot model in the planner's terms: the
// hand's collision shapes in the TCP frame, and the goal pose of the TCP for
// a grasp.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "grasp/grasp.h"
#include "plan/hand_shapes.h"
#include "robot/robot_model.h"

namespace tg {

// The URDF collision shapes of the hand in the TCP frame H for the joint
// vector q (fingers as in q, normally open). The hand is every link rigidly
// attached to the TCP link (through fixed joints) and everything below it:
// for the bundled robot the hand mount, the palm, the thumb and the four
// fingers, sensor geometries included. The arm's links move with the arm's
// joints, not with the hand, so they are not part of this model.
HandCollisionModel hand_collision_model(const RobotModel& robot, const Eigen::VectorXd& q);

// The TCP pose of a grasp (Sec. IV-B.3): at grasp.tcp_target, the outward
// palm normal towards the grasp centre (-approach), and the TCP frame's x
// axis (the direction the fingers point in, towards which they oppose the
// thumb) along the thumb-to-fingers direction, i.e. from the thumb target to
// the middle of the index and middle targets, made perpendicular to the palm
// normal. For the bundled hand the y axis then runs from the index towards
// the pinkie, as the grasp's finger line does.
//
// pinch_offset_H: a point of the hand frame in the palm plane (see
// pinch_offset_in_tcp) that is put on the approach line through the grasp
// centre instead of the TCP; zero keeps the TCP there, as the paper does.
Eigen::Isometry3d grasp_tcp_pose(const Grasp& grasp, const Eigen::Vector3d& palm_normal_in_tcp,
                                 const Eigen::Vector3d& pinch_offset_H = Eigen::Vector3d::Zero());

// Where the hand pinches, in the TCP frame, projected into the palm plane:
// the midpoint of the thumb RCP and the middle of the index and middle RCPs
// with every finger at `closure` (0 open .. 1 closed). The grasp planner
// puts the TCP on the line through the grasp centre along the approach; for a
// hand whose thumb and fingers meet away from the TCP (the FRH-4: the thumb
// sits behind the TCP, the fingers beyond the palm's end) that leaves the
// object against the thumb. Shifting the goal by this offset centres the
// object between thumb and fingers.
Eigen::Vector3d pinch_offset_in_tcp(const RobotModel& robot, const Eigen::VectorXd& q, double closure);

// A rotation whose columns map the TCP frame's palm normal to normal_W and
// its x axis (made perpendicular to the palm normal) to finger_W.
Eigen::Matrix3d tcp_rotation(const Eigen::Vector3d& palm_normal_in_tcp, const Eigen::Vector3d& normal_W,
                             const Eigen::Vector3d& finger_W);

}  // namespace tg
