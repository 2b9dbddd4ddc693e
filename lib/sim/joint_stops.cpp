// Joint stops that hold (docs/robot.md, "Joint stops"): ODE engages a stop
// only once a joint has passed it, one step too late. Two remedies around
// dWorldQuickStep: fast joints are braked before they overrun a stop
// (limit_joint_speeds), and a step in which a joint hit or broke through a
// stop is solved again (solve_step, SimulationOptions::stop_resolves).

#include <ode/ode.h>

#include <algorithm>
#include <cmath>

#include "sim/sim_world.h"

namespace tg {

namespace {

// One dWorldQuickStep from ODE's random state in data, which it advances.
// ODE's constraint reordering draws from ODE's global dRand; each
// simulation keeps its own state so that runs are reproducible, and a
// re-solve starts from the same state.
void quick_step(const SimModel& model, SimData& data, unsigned long seed) {
  dRandSetSeed(seed);
  dWorldQuickStep(model.world, model.scene.physics.time_step);
  data.random_state = dRandGetSeed();
}

// What a solve did to the stops, judged against the angles q0 at the start.
struct StopVerdict {
  bool again = false;     // solve the step again
  bool not_held = false;  // a stop engaged at the start, or a driven joint, did not hold
};

// Judges the last solve; a joint that hit a stop during the step gets its
// hinge's motor driving it to arrive there in the next solve (driven[dof]).
StopVerdict judge_stops(const SimModel& model, const std::vector<double>& q0, std::vector<bool>& driven) {
  const double h = model.scene.physics.time_step;
  const double t = model.options.stop_resolve_threshold;
  StopVerdict verdict;
  for (int dof = 0; dof < model.robot.dof_count(); ++dof) {
    const RobotJoint& joint = model.robot.dof_joint(dof);
    const double q = model.joint_angle(dof);
    const bool below = q < joint.lower - t, above = q > joint.upper + t;
    if (!below && !above) continue;
    // Past the stop at the start (ODE's stop was engaged) and pushed deeper:
    // the solve did not hold it.
    if (q0[dof] <= joint.lower || q0[dof] >= joint.upper) {
      if (std::abs(q - q0[dof]) > t && (below ? q < q0[dof] : q > q0[dof])) verdict.again = verdict.not_held = true;
      continue;
    }
    verdict.again = true;
    if (driven[dof]) {
      verdict.not_held = true;
      continue;
    }
    // Inside at the start: the joint hit the stop during the step. Solve
    // again with its hinge's motor (unused otherwise; no stop is engaged
    // inside the range) driving it to arrive at the stop, half the
    // threshold past it so that ODE's stop is engaged in the next step (a
    // joint left exactly at its stop hit it again in every step).
    driven[dof] = true;
    const double arrival = below ? joint.lower - 0.5 * t : joint.upper + 0.5 * t;
    dJointSetHingeParam(model.hinges[dof], dParamVel, (arrival - q0[dof]) / h);
    dJointSetHingeParam(model.hinges[dof], dParamFMax, model.options.stop_impact_max_torque);
  }
  return verdict;
}

}  // namespace

void limit_joint_speeds(const SimModel& model) {
  // VMC pushes a fingertip with a bounded force; near a stretched (singular)
  // finger that force folds the joints at tens of rad/s, and ODE engages a
  // stop only after the joint has passed it (0.08 rad per 4 ms step at
  // 20 rad/s). A joint faster than its drive's speed limit is braked by its
  // motor, with the drive's torque bound, to that limit, but never toward
  // the stop ahead faster than reaches it in one step: braking "to the
  // limit" at a stop pushed the joint into it with the full drive torque.
  const double h = model.scene.physics.time_step;
  for (int dof = 0; dof < model.robot.dof_count(); ++dof) {
    const RobotJoint& joint = model.robot.dof_joint(dof);
    const double limit = model.options.joint_speed_limit_factor * joint.velocity;
    const double rate = dJointGetHingeAngleRate(model.hinges[dof]);
    if (std::abs(rate) <= limit) continue;
    const double q = model.joint_angle(dof);
    const double target = rate > 0.0 ? std::min(limit, std::max(0.0, (joint.upper - q) / h))
                                     : -std::min(limit, std::max(0.0, (q - joint.lower) / h));
    dJointSetAMotorParam(model.joint_motors[dof], dParamVel, target);
    dJointSetAMotorParam(model.joint_motors[dof], dParamFMax, joint.effort);
  }
}

// One dWorldQuickStep, solved again when a joint stop was hit or did not
// hold (SimulationOptions::stop_resolves), every solve from the same state
// and the same random state.
void solve_step(const SimModel& model, SimData& data) {
  const unsigned long seed = data.random_state;
  if (model.options.stop_resolves == 0) {
    quick_step(model, data, seed);
    return;
  }
  // The state a re-solve starts from; the contact joints stay.
  const std::vector<BodyState> saved = save_bodies(model);
  const int dofs = model.robot.dof_count();
  std::vector<double> q0(dofs);
  for (int dof = 0; dof < dofs; ++dof) q0[dof] = model.joint_angle(dof);
  std::vector<bool> driven(dofs, false);
  bool resolved = false;
  for (int solve = 0;; ++solve) {
    quick_step(model, data, seed);
    if (solve == model.options.stop_resolves) break;
    const StopVerdict verdict = judge_stops(model, q0, driven);
    if (!verdict.again) break;
    // A joint newly driven to its stop needs no more iterations than the
    // step; a stop or a drive that did not hold gets stop_resolve_iterations.
    if (verdict.not_held) dWorldSetQuickStepNumIterations(model.world, model.options.stop_resolve_iterations);
    resolved = true;
    restore_bodies(saved);
  }
  if (resolved) dWorldSetQuickStepNumIterations(model.world, model.options.solver_iterations);
  for (int dof = 0; dof < dofs; ++dof) {
    if (driven[dof]) dJointSetHingeParam(model.hinges[dof], dParamFMax, 0.0);
  }
}

}  // namespace tg
