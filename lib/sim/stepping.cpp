// One physics step (paper Sec. V: a control step is steps_per_control_step
// of them): command, speed limits, warm start, collision, the solve with its
// joint-stop re-solves, then the contact forces and tactile readings of the
// step; after it the stability watchdog and, when it fires, one recovery.

#include <ode/ode.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "sim/sim_world.h"

namespace tg {

namespace {

bool finite(const dReal* v, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

// "" when every body's state is finite and its speeds are inside the
// watchdog's bounds; otherwise what is wrong and where.
std::string state_problem(const SimModel& model) {
  auto check_body = [&](dBodyID body, const std::string& name) -> std::string {
    const dReal* p = dBodyGetPosition(body);
    const dReal* q = dBodyGetQuaternion(body);
    const dReal* v = dBodyGetLinearVel(body);
    const dReal* w = dBodyGetAngularVel(body);
    std::string problem;
    if (!finite(p, 3) || !finite(q, 4) || !finite(v, 3) || !finite(w, 3)) {
      problem = "non-finite state";
    } else if (to_vector(v).norm() > model.options.max_linear_speed) {
      problem = "speed " + number_text(to_vector(v).norm()) + " m/s > max_linear_speed " +
                number_text(model.options.max_linear_speed);
    } else if (to_vector(w).norm() > model.options.max_angular_speed) {
      problem = "angular speed " + number_text(to_vector(w).norm()) + " rad/s > max_angular_speed " +
                number_text(model.options.max_angular_speed);
    }
    return problem.empty() ? problem : name + ": " + problem;
  };
  for (std::size_t body = 0; body < model.bodies.size(); ++body) {
    std::string problem = check_body(model.bodies[body], "link \"" + model.body_names[body] + "\"");
    if (!problem.empty()) return problem;
  }
  return model.object_body != nullptr ? check_body(model.object_body, "the object") : std::string();
}

// The watchdog caught the step (a body too fast, or a non-finite state): a
// run that dies loses a whole exploration, so the step is solved once more
// from the state before it with the robot brought to rest (what a real
// robot's controller does on a velocity fault; the object keeps its motion)
// and stop_resolve_iterations. Counted (Simulation::recoveries()); only when
// that step too fails the watchdog has the run diverged.
void recover_step(const SimModel& model, SimData& data, const std::vector<BodyState>& before,
                  unsigned long random_before, const std::string& problem) {
  restore_bodies(before);
  data.random_state = random_before;
  for (dBodyID body : model.bodies) {
    dBodySetLinearVel(body, 0, 0, 0);
    dBodySetAngularVel(body, 0, 0, 0);
  }
  dWorldSetQuickStepNumIterations(model.world, model.options.stop_resolve_iterations);
  solve_step(model, data);
  dWorldSetQuickStepNumIterations(model.world, model.options.solver_iterations);
  if (const std::string again = state_problem(model); !again.empty()) {
    data.diverged = true;
    throw WorkError("simulation diverged at step " + std::to_string(data.physics_steps) + " (control step " +
                    std::to_string(data.control_steps) + "): " + problem + "; solved again from rest: " + again);
  }
  ++data.recoveries;
}

// Each robot-object contact's force from its joint's feedback.
void record_contact_forces(SimData& data) {
  auto feedback = data.contact_feedback.cbegin();
  for (const SimData::PendingForce& pending : data.pending_forces) {
    // The force on the robot's body, reversed; with a static object the
    // object has no body, so its side of the feedback is not set.
    const dReal* on_robot = pending.robot_is_first ? feedback->f1 : feedback->f2;
    data.object_contacts[pending.contact].force_on_object_W = -to_vector(on_robot);
    ++feedback;
  }
}

}  // namespace

std::vector<BodyState> save_bodies(const SimModel& model) {
  std::vector<BodyState> saved;
  saved.reserve(model.bodies.size() + 1);
  for (dBodyID body : model.bodies) saved.push_back(BodyState{body, {}});
  if (model.object_body != nullptr) saved.push_back(BodyState{model.object_body, {}});
  for (BodyState& s : saved) {
    const dReal* parts[6] = {dBodyGetPosition(s.body), dBodyGetQuaternion(s.body), dBodyGetLinearVel(s.body),
                             dBodyGetAngularVel(s.body), dBodyGetForce(s.body), dBodyGetTorque(s.body)};
    const int sizes[6] = {3, 4, 3, 3, 3, 3};
    for (int part = 0, k = 0; part < 6; ++part) {
      for (int i = 0; i < sizes[part]; ++i) s.x[k++] = parts[part][i];
    }
  }
  return saved;
}

void restore_bodies(const std::vector<BodyState>& saved) {
  for (const BodyState& s : saved) {
    const dReal* x = s.x.data();
    dBodySetPosition(s.body, x[0], x[1], x[2]);
    const dQuaternion quaternion = {x[3], x[4], x[5], x[6]};
    dBodySetQuaternion(s.body, quaternion);
    dBodySetLinearVel(s.body, x[7], x[8], x[9]);
    dBodySetAngularVel(s.body, x[10], x[11], x[12]);
    dBodySetForce(s.body, x[13], x[14], x[15]);
    dBodySetTorque(s.body, x[16], x[17], x[18]);
  }
}

void physics_step(const SimModel& model, SimData& data, const ControlCommand& command) {
  apply_command(model, command);
  limit_joint_speeds(model);
  warm_start_hinges(model, data);
  collide(model, data);
  const std::vector<BodyState> before = save_bodies(model);
  const unsigned long random_before = data.random_state;
  solve_step(model, data);
  if (const std::string problem = state_problem(model); !problem.empty()) {
    recover_step(model, data, before, random_before, problem);
  }
  record_contact_forces(data);
  finish_readings(model, data);
  ++data.physics_steps;
}

}  // namespace tg
