#pragma once
// The robot's own verdict of a lift (the `sensed_reason` of a result,
// execute/execution_outcome.h): from what its sensors report, never from the
// object's true pose. It alone decides a fallback.

#include <string>
#include <vector>

#include "core/cloud.h"
#include "execute/execution_outcome.h"

namespace tg {

struct ExecutionOptions;

// What the robot senses at the end of the lifted hold.
struct SensedHold {
  std::vector<Sensor> fingers_in_contact;     // sensors feeling the object
  double tcp_rise = 0.0;                      // m, from the joint angles
  double lift_commanded = 0.0;                // m
  double load_before_release_z = 0.0;         // N, wrist, upwards
  double load_lifted_z = 0.0;                 // N
};
struct SensedVerdict {
  bool success = false;
  ExecutionOutcome reason = ExecutionOutcome::none;
  std::string detail;
};
// The sensed verdict of a lift: lift_blocked, contact_lost, no_load or none.
SensedVerdict judge_sensed_hold(const SensedHold& hold, const ExecutionOptions& options);

// The thumb and at least one opposing finger (index, middle, ring, pinkie)
// are among `in_contact`: the least a pinch holds with.
bool thumb_and_opposing(const std::vector<Sensor>& in_contact);

// "thumb, index" ("none" for no sensor), for the verdicts' details.
std::string sensor_list(const std::vector<Sensor>& sensors);

}  // namespace tg
