#include "execute/execution_outcome.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

namespace tg {
namespace {

// The words docs/formats/result.md promises for `reason` and `sensed_reason`,
// in the order of the enum: the result files of every earlier run use them.
TEST(ExecutionOutcome, EachOutcomeIsSpelledAsTheResultFormatSays) {
  const char* documented[] = {"none",          "no_valid_grasp",        "unreachable",      "goal_in_collision",
                              "start_in_collision", "no_path",          "collision_on_approach", "approach_blocked",
                              "approach_timeout",   "contact_missing",  "slipped",          "lift_blocked",
                              "contact_lost",       "no_load"};
  ASSERT_EQ(std::size(documented), static_cast<std::size_t>(kExecutionOutcomeCount));
  std::set<std::string> seen;
  for (int i = 0; i < kExecutionOutcomeCount; ++i) {
    const std::string name = execution_outcome_name(static_cast<ExecutionOutcome>(i));
    EXPECT_EQ(name, documented[i]) << i;
    EXPECT_TRUE(seen.insert(name).second) << name << " names two outcomes";
  }
}

TEST(ExecutionOutcome, StreamsItsName) {
  std::ostringstream out;
  out << ExecutionOutcome::approach_blocked;
  EXPECT_EQ(out.str(), "approach_blocked");
}

}  // namespace
}  // namespace tg
