#include "sim/demo.h"

#include "core/error.h"
#include "core/option_list.h"

namespace tg {

void declare_options(OptionList& list, TouchDemoOptions& o) {
  list.add("--demo-speed", "speed", o.speed, "RCP speed of the touch demo (m/s)").range(0.0, 1.0, true);
}

void TouchDemoOptions::check() const { check_declared(*this, "touch demo options"); }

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
