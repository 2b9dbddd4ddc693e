#pragma once
// What the execution needs of the robot model in the planner's terms: the
// hand's collision shapes in the TCP frame, and the goal pose of the TCP for
// a grasp.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <utility>
#include <vector>

#include "grasp/grasp.h"
#include "approach/hand_shapes.h"
#include "robot/robot_model.h"

namespace tg {

// The URDF collision shapes of the hand in the TCP frame H for the joint
// vector q (fingers as in q, normally open). The hand is every link rigidly
// attached to the TCP link (through fixed joints) and everything below it:
// for the bundled robot the hand mount, the palm, the thumb and the four
// fingers, sensor geometries included. The arm's links move with the arm's
// joints, not with the hand, so they are not part of this model.
HandCollisionModel hand_collision_model(const RobotModel& robot, const Eigen::VectorXd& q);

// The links of that hand (RobotModel::links() indices, in the model's
// order): what a force sensor in the wrist, between arm and hand, carries.
std::vector<int> hand_links(const RobotModel& robot);

// The TCP pose of a grasp (Sec. IV-B.3): at grasp.tcp_target, the outward
// palm normal towards the grasp centre (-approach), and the TCP frame's x
// axis (the direction the fingers point in, towards which they oppose the
// thumb) along the thumb-to-fingers direction, i.e. from the thumb target to
// the middle of the index and middle targets, made perpendicular to the palm
// normal. For the bundled hand the y axis then runs from the index towards
// the pinkie, as the grasp's finger line does.
//
// pinch_offset_H: a point of the hand frame in the palm plane (see
// hand_pinch) that is put on the approach line through the grasp centre
// instead of the TCP; zero keeps the TCP there, as the paper does.
// pinch_direction_H: the direction of the hand frame, in the palm plane,
// that is turned onto the grasp's thumb-to-fingers direction; the TCP's x
// axis by default, as the paper does.
Eigen::Isometry3d grasp_tcp_pose(const Grasp& grasp, const Eigen::Vector3d& palm_normal_in_tcp,
                                 const Eigen::Vector3d& pinch_offset_H = Eigen::Vector3d::Zero(),
                                 const Eigen::Vector3d& pinch_direction_H = Eigen::Vector3d::UnitX());

// How the hand pinches with every finger at `closure` (0 open .. 1
// closed), in the TCP frame: the thumb RCP against the middle of the index
// and middle RCPs.
struct HandPinch {
  // Midpoint of the two, projected into the palm plane.
  Eigen::Vector3d offset_H = Eigen::Vector3d::Zero();
  // Unit direction from the thumb to the fingers in the palm plane. For the
  // FRH-4 it is 28 degrees off the TCP's x axis at half closure (the thumb
  // sits 3-4 cm towards -y of the index and middle): a TCP whose x axis is
  // put on the grasp's thumb-to-fingers line makes index and middle miss
  // their targets sideways.
  Eigen::Vector3d direction_H = Eigen::Vector3d::UnitX();
  double width = 0.0;  // m, distance of the thumb RCP from the fingers' middle
};
HandPinch hand_pinch(const RobotModel& robot, const Eigen::VectorXd& q, double closure);

// Where the hand pinches, in the TCP frame, projected into the palm plane:
// the midpoint of the thumb RCP and the middle of the index and middle RCPs
// with every finger at `closure` (0 open .. 1 closed). The grasp planner
// puts the TCP on the line through the grasp centre along the approach; for a
// hand whose thumb and fingers meet away from the TCP (the FRH-4: the thumb
// sits behind the TCP, the fingers beyond the palm's end) that leaves the
// object against the thumb. Shifting the goal by this offset centres the
// object between thumb and fingers.
Eigen::Vector3d pinch_offset_in_tcp(const RobotModel& robot, const Eigen::VectorXd& q, double closure);

// The same affordance with the hand turned 180 degrees about the approach:
// which face of the pair gets the thumb is the executor's choice, not the
// grasp planner's. The thumb goes to the finger face (the middle of the
// index and middle targets: the larger face's centroid), index and middle to
// the thumb face, on the line through its centroid along -finger_line (the
// hand's index-to-pinkie direction turns with the hand) with the grasp's
// finger spacing (|middle - index|), index at -spacing/2 along the new
// finger_line as grasp_for_pair puts it (the old line's + side). Ring
// and pinkie are dropped: their targets on the (smaller) thumb face were
// never checked against its boundary. Centre, approach, TCP target and plane
// normal are the pair's and stay; thumb_face and finger_face are exchanged.
Grasp thumb_swapped(const Grasp& grasp);

// The same affordance with thumb and fingers opposite each other across the
// grasp centre. The paper puts the thumb at the centre of the smaller face
// and the fingers around the centre of the larger one; when the two faces
// are offset along their planes those centres are too (on the explored
// receiver by 5.5 cm along its length), the squeeze is a diagonal pinch, and
// its couple twists the object out of the hand at the release. Here the
// thumb goes to the grasp centre (the midpoint of the two face centres) plus
// half the grasp's width along the plane normal, on its side; index and
// middle are shifted by the same offset along the faces, to the other side.
// Ring and pinkie are dropped: their shifted targets were never checked
// against the face's boundary. Centre, approach, TCP target, finger line and
// faces stay.
Grasp opposed_targets(const Grasp& grasp);

// The middle of the grasp's index and middle targets: where the opposing
// fingers pinch, on the finger face.
Eigen::Vector3d fingers_centre(const Grasp& grasp);

// The grasp's width: the distance of the thumb target from the middle of the
// index and middle targets along the grasp plane's normal (the faces' distance).
double grasp_width(const Grasp& grasp);

// The smallest closure at which the thumb RCP is at most `width` from the
// fingers' middle (hand_pinch().width); the closure of the narrowest pinch
// when the hand cannot close that far.
double closure_for_width(const RobotModel& robot, const Eigen::VectorXd& q, double width);

// The fingertip targets of the grasp, thumb first; ring and pinkie only when
// the grasp uses them.
std::vector<std::pair<Sensor, Eigen::Vector3d>> finger_targets_of(const Grasp& grasp);

// The unit direction from the thumb's target to the centre of the targets
// of the opposing fingers still in the grasp (`left_out[i]` true: targets[i]
// is not; the thumb's entry is ignored): the line along which thumb and
// fingers push without a couple. std::nullopt when no opposing finger is
// left or the centre is at the thumb's target.
std::optional<Eigen::Vector3d> pinch_axis_of(const std::vector<std::pair<Sensor, Eigen::Vector3d>>& targets,
                                             const std::vector<bool>& left_out);

// How far a finger is closed in q: the mean over its joints of
// (q - open) / (closed - open), in [0, 1].
double finger_closure(const RobotModel& robot, const Eigen::VectorXd& q, Sensor finger);

// A rotation that maps the TCP frame's palm normal to normal_W and its
// direction finger_H (the x axis by default; made perpendicular to the palm
// normal) to finger_W (made perpendicular to normal_W).
Eigen::Matrix3d tcp_rotation(const Eigen::Vector3d& palm_normal_in_tcp, const Eigen::Vector3d& normal_W,
                             const Eigen::Vector3d& finger_W, const Eigen::Vector3d& finger_H = Eigen::Vector3d::UnitX());

}  // namespace tg
