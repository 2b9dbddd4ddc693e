#include "explore/reconfiguration.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace tg {
namespace {

ReconfigurationOptions small_options() {
  ReconfigurationOptions o;
  o.tcp_speed_min = 0.01;
  o.rcp_speed_min = 0.01;
  o.stall_steps = 3;
  o.inversion_steps = 4;
  o.escape_distance = 0.02;
  o.small_before_large = 2;
  o.large_steps = 5;
  o.settle_steps = 2;
  return o;
}

// Feeds `steps` control steps with the given speeds and TCP position;
// returns the mode after each.
std::vector<ControlMode> run(ReconfigurationObserver& observer, std::uint32_t& step, int steps, double tcp,
                             double rcp, const Eigen::Vector3d& p) {
  std::vector<ControlMode> modes;
  for (int i = 0; i < steps; ++i) modes.push_back(observer.update(step++, tcp, rcp, p));
  return modes;
}

TEST(ReconfigurationObserver, MovingRobotIsLeftAlone) {
  ReconfigurationObserver observer(small_options());
  std::uint32_t step = 0;
  for (const ControlMode m : run(observer, step, 100, 0.05, 0.05, Eigen::Vector3d::Zero())) {
    EXPECT_EQ(m, ControlMode::explore);
  }
  // Only one of the two speeds low is no stall either (the paper needs both).
  for (const ControlMode m : run(observer, step, 100, 0.001, 0.05, Eigen::Vector3d::Zero())) {
    EXPECT_EQ(m, ControlMode::explore);
  }
  EXPECT_TRUE(observer.events().empty());
}

TEST(ReconfigurationObserver, StallGivesSmallThenRepeatedStallsGiveLarge) {
  const ReconfigurationOptions o = small_options();
  ReconfigurationObserver observer(o);
  std::uint32_t step = 0;
  const Eigen::Vector3d here(0.4, 0.0, 0.3);
  // Settle steps first, then stall_steps slow steps make the first stall.
  std::vector<ControlMode> modes = run(observer, step, o.settle_steps + o.stall_steps, 0.0, 0.0, here);
  EXPECT_EQ(modes.back(), ControlMode::small_reconfiguration);
  ASSERT_EQ(observer.events().size(), 1u);
  EXPECT_EQ(observer.events()[0].kind, ReconfigurationKind::small);
  EXPECT_EQ(observer.events()[0].step, static_cast<std::uint32_t>(o.settle_steps + o.stall_steps - 1));
  // The inversion lasts inversion_steps control steps (this one included).
  modes = run(observer, step, o.inversion_steps, 0.0, 0.0, here);
  for (int i = 0; i + 1 < o.inversion_steps; ++i) EXPECT_EQ(modes[static_cast<std::size_t>(i)], ControlMode::small_reconfiguration);
  EXPECT_EQ(modes.back(), ControlMode::explore);
  // Stuck at the same place again: a second small one (1 ineffective)...
  run(observer, step, o.settle_steps + o.stall_steps, 0.0, 0.0, here);
  ASSERT_EQ(observer.events().size(), 2u);
  EXPECT_EQ(observer.events()[1].kind, ReconfigurationKind::small);
  run(observer, step, o.inversion_steps, 0.0, 0.0, here);
  // ...and the next stall there (2 ineffective in a row) is a large one.
  modes = run(observer, step, o.settle_steps + o.stall_steps, 0.0, 0.0, here);
  EXPECT_EQ(modes.back(), ControlMode::large_reconfiguration);
  ASSERT_EQ(observer.events().size(), 3u);
  EXPECT_EQ(observer.events()[2].kind, ReconfigurationKind::large);
  // The stalls after the first were at the same place: repeated.
  EXPECT_FALSE(observer.events()[0].repeated);
  EXPECT_TRUE(observer.events()[1].repeated);
  EXPECT_TRUE(observer.events()[2].repeated);
  modes = run(observer, step, o.large_steps, 0.0, 0.0, here);
  EXPECT_EQ(modes[static_cast<std::size_t>(o.large_steps - 2)], ControlMode::large_reconfiguration);
  EXPECT_EQ(modes.back(), ControlMode::explore);
  EXPECT_EQ(observer.count(ReconfigurationKind::small), 2u);
  EXPECT_EQ(observer.count(ReconfigurationKind::large), 1u);
}

TEST(ReconfigurationObserver, AStallElsewhereMeansTheSmallOneWorked) {
  const ReconfigurationOptions o = small_options();
  ReconfigurationObserver observer(o);
  std::uint32_t step = 0;
  Eigen::Vector3d p(0.4, 0.0, 0.3);
  for (int round = 0; round < 6; ++round) {
    run(observer, step, o.settle_steps + o.stall_steps, 0.0, 0.0, p);
    run(observer, step, o.inversion_steps, 0.0, 0.0, p);
    p.x() += 0.05;  // each stall far from the one before
  }
  EXPECT_EQ(observer.count(ReconfigurationKind::small), 6u);
  EXPECT_EQ(observer.count(ReconfigurationKind::large), 0u);
  for (const ReconfigurationEvent& e : observer.events()) EXPECT_FALSE(e.repeated);
}

TEST(ReconfigurationObserver, OptionsAreChecked) {
  ReconfigurationOptions o;
  o.stall_steps = 0;
  EXPECT_THROW(ReconfigurationObserver{o}, InputError);
}

}  // namespace
}  // namespace tg
