#include "execute/execution_outcome.h"

#include <ostream>

#include "core/error.h"

namespace tg {
namespace {

// In the order of ExecutionOutcome.
constexpr const char* kExecutionOutcomeNames[kExecutionOutcomeCount] = {
    "none",          "no_valid_grasp",        "unreachable",      "goal_in_collision", "start_in_collision",
    "no_path",       "collision_on_approach", "approach_blocked", "approach_timeout",  "contact_missing",
    "slipped",       "lift_blocked",          "contact_lost",     "no_load",
};

}  // namespace

const char* execution_outcome_name(ExecutionOutcome outcome) {
  const auto i = static_cast<int>(outcome);
  TG_DEMAND(i >= 0 && i < kExecutionOutcomeCount);
  return kExecutionOutcomeNames[i];
}

std::ostream& operator<<(std::ostream& out, ExecutionOutcome outcome) {
  return out << execution_outcome_name(outcome);
}

}  // namespace tg
