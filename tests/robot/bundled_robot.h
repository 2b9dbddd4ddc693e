#pragma once
// The bundled robot (data/hands/frh4.json with its URDF), loaded once per test
// binary: for the tests of lib/robot, lib/sim and their users.

#include <string>

#include "robot/robot_model.h"

namespace tg {

inline const RobotModel& bundled_robot() {
  static const RobotModel model = RobotModel::load(std::string(TOUCHGRASP_SOURCE_DIR) + "/data/hands/frh4.json");
  return model;
}

}  // namespace tg
