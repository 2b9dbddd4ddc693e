#pragma once
// The bundled robot (arm and FRH-4 hand of data/hands/frh4.json), loaded once
// per test program. Link touchgrasp_robot.

#include "robot/robot_model.h"
#include "support/data_path.h"

namespace tg::testing {

inline const RobotModel& bundled_robot() {
  static const RobotModel model = RobotModel::load(data_path("hands/frh4.json"));
  return model;
}

}  // namespace tg::testing
