#include "sim/demo.h"

#include "core/error.h"

namespace tg {

void TouchDemoOptions::check() const {
  require_input(speed > 0.0 && speed <= 1.0, "touch demo options", "speed must be in (0, 1] m/s");
}

ControlCommand touch_demo_command(const Simulation& simulation, const Eigen::Quaterniond& palm_orientation_W,
                                  const TouchDemoOptions& options) {
  const Eigen::Vector3d centre = simulation.object_pose_W().translation();
  ControlCommand command;
  for (int r = 0; r < kRcpCount; ++r) {
    const Eigen::Vector3d towards = centre - simulation.rcp_position_W(static_cast<Rcp>(r));
    const double distance = towards.norm();
    command.rcp_velocity_W[r] = distance > 1e-9 ? Eigen::Vector3d(options.speed * towards / distance)
                                                : Eigen::Vector3d::Zero();
  }
  command.palm_orientation_W = palm_orientation_W;
  return command;
}

void run_touch_demo(Simulation& simulation, long control_steps, const TouchDemoOptions& options) {
  options.check();
  const Eigen::Quaterniond palm = simulation.palm_pose().orientation_W;
  for (long i = 0; i < control_steps; ++i) simulation.step_control(touch_demo_command(simulation, palm, options));
}

}  // namespace tg
