#pragma once
// What the planner and the controller must know about a hand that URDF cannot
// say (docs/formats.md, "hand-profile"): which links carry tactile sensor
// areas and their outward pad normals, the robot control points (RCPs: one
// per fingertip, plus the TCP), the finger spacing used to place finger
// targets, and the grasp filter parameters of Sec. IV-B.2. A second hand is a
// second URDF + profile pair, not new code.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/cloud.h"

namespace tg {

// A tactile sensor area on one link.
struct SensorArea {
  Sensor sensor;
  std::string link;               // URDF link that carries the pad
  Eigen::Vector3d pad_center;     // in the link frame, metres
  Eigen::Vector3d pad_normal;     // unit, outward, in the link frame
};

// A point the potential-field controller commands a velocity for.
struct ControlPoint {
  std::string name;               // "thumb" ... "pinkie", or "tcp"
  std::string link;
  Eigen::Vector3d offset;         // in the link frame
};

// One finger: its joints from base to tip, and their open and closed angles.
struct FingerJoints {
  Sensor finger;
  std::vector<std::string> joints;
  std::vector<double> open_angles;    // radians, one per joint
  std::vector<double> closed_angles;  // radians, one per joint
};

// A named joint angle (radians), e.g. one entry of the initial configuration.
struct JointAngle {
  std::string joint;
  double angle = 0.0;
};

// Parameters of the four geometric filters (Sec. IV-B.2), SI units.
struct GraspFilterParameters {
  double phi_max = 0.35;   // parallelism: largest accepted angle between face normals (rad)
  double a_min = 1e-4;     // minimum face area and minimum mutual-visibility area (m^2)
  double k_a = 0.02;       // face-size normalisation (m^2): o = 1 + min(min(a1, a2) / k_a, 0.1)
  double k_mv = 0.02;      // mutual-visibility normalisation (m^2)
  double d_min = 0.01;     // smallest admitted distance between face centres (m)
  double d_max = 0.10;     // largest admitted distance: the hand's span (m)
};

// Parameters of the grasp geometry (Sec. IV-B.3).
struct GraspGeometryParameters {
  double approach_distance = 0.09;  // d: TCP target = gp + approach * d (m), about a finger length
  double finger_spacing = 0.022;    // distance between neighbouring opposing finger targets (m)
};

struct HandProfile {
  std::string name;                 // e.g. "FRH-4"
  std::string urdf;                 // path of the URDF, relative to the profile's folder
  std::string tcp_link;             // link whose origin is the TCP
  Eigen::Vector3d palm_normal_in_tcp = Eigen::Vector3d::UnitZ();  // outward palm normal, TCP frame
  std::vector<SensorArea> sensors;
  std::vector<ControlPoint> control_points;
  std::vector<FingerJoints> fingers;
  // The robot's initial configuration (Sec. IV-A: exploration starts there,
  // a large reconfiguration returns there); joints not named start at 0.
  std::vector<JointAngle> initial_configuration;
  GraspFilterParameters filters;
  GraspGeometryParameters geometry;

  const SensorArea* find_sensor(Sensor sensor) const;
  const ControlPoint* find_control_point(const std::string& name) const;
  const FingerJoints* find_finger(Sensor finger) const;
};

// Reads and checks a hand-profile document; InputError names the file and
// field. `urdf` is resolved against the profile's folder.
HandProfile read_hand_profile(const std::string& path);
// The profile shipped in data/hands/ used when a tool gets no --hand.
std::string default_hand_profile_path();

}  // namespace tg
