#pragma once
// A fixed, controller-free motion for pictures and benchmarks: every RCP
// heads for the object's centre at a constant speed and the palm keeps its
// orientation, so the hand closes in on the object and presses on it. Not an
// exploration strategy (that is lib/explore); it exists so that
// snapshot-robot --steps N and the simulation benchmark show a hand in
// contact without depending on higher modules.

#include "sim/simulation.h"

namespace tg {

struct TouchDemoOptions {
  double speed = 0.05;   // m/s of each RCP toward the object centre
  void check() const;
};

class OptionList;
// The one declaration of the options above (demo.cpp).
void declare_options(OptionList& list, TouchDemoOptions& options);

ControlCommand touch_demo_command(const Simulation& simulation, const Eigen::Quaterniond& palm_orientation_W,
                                  const TouchDemoOptions& options = {});

// Runs `control_steps` steps of the demo from the simulation's current state
// (the palm orientation held at its value when called).
void run_touch_demo(Simulation& simulation, long control_steps, const TouchDemoOptions& options = {});

}  // namespace tg
