#include "execute/sensed_verdict.h"

#include <algorithm>
#include <iterator>
#include <sstream>

#include "execute/grasp_execution.h"

namespace tg {

bool thumb_and_opposing(const std::vector<Sensor>& in_contact) {
  static const Sensor kOpposing[] = {Sensor::index, Sensor::middle, Sensor::ring, Sensor::pinkie};
  const auto has = [&](Sensor s) { return std::find(in_contact.begin(), in_contact.end(), s) != in_contact.end(); };
  return has(Sensor::thumb) && std::any_of(std::begin(kOpposing), std::end(kOpposing), has);
}

std::string sensor_list(const std::vector<Sensor>& sensors) {
  std::string s;
  for (Sensor sensor : sensors) s += (s.empty() ? "" : ", ") + std::string(sensor_name(sensor));
  return s.empty() ? "none" : s;
}

SensedVerdict judge_sensed_hold(const SensedHold& hold, const ExecutionOptions& options) {
  std::ostringstream detail;
  detail << "TCP rose " << hold.tcp_rise << " m of a " << hold.lift_commanded << " m lift; wrist load "
         << hold.load_lifted_z << " N up (" << hold.load_before_release_z << " N before the release); feeling the object: "
         << sensor_list(hold.fingers_in_contact);
  SensedVerdict verdict;
  verdict.detail = detail.str();
  if (hold.tcp_rise < 0.5 * hold.lift_commanded) {
    verdict.reason = ExecutionOutcome::lift_blocked;
  } else if (!thumb_and_opposing(hold.fingers_in_contact)) {
    verdict.reason = ExecutionOutcome::contact_lost;
  } else if (hold.load_lifted_z < options.sensed_min_load) {
    verdict.reason = ExecutionOutcome::no_load;
  }
  verdict.success = verdict.reason == ExecutionOutcome::none;
  return verdict;
}

}  // namespace tg
