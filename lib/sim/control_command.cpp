#include "sim/control_command.h"

#include "core/error.h"

namespace tg {

std::vector<double> finger_targets(const RobotModel& robot, Sensor finger, double closure) {
  TG_DEMAND(finger != Sensor::palm);
  const RobotFinger& joints = robot.finger(finger);
  std::vector<double> angles(joints.dofs.size());
  for (std::size_t k = 0; k < angles.size(); ++k) {
    angles[k] = joints.open_angles[k] + closure * (joints.closed_angles[k] - joints.open_angles[k]);
  }
  return angles;
}

}  // namespace tg
