// The explorer on the simulation: short runs on the bundled sphere scene.
#include "explore/explorer.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "core/mesh_io.h"
#include "evaluate/cloud_evaluation.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "support/check_refuses.h"
#include "object_mesh/mesh_distance.h"

namespace tg {
namespace {

struct SphereScene {
  Scene scene;
  TriangleMesh mesh_M;
};

SphereScene sphere_setup(const std::string& position = "[0.40, 0.0, 0.20]") {
  const std::string data = data_directory();
  const std::string text = R"({"format": "scene", "version": 1,
    "object": {"mesh": ")" + data + R"(/objects/sphere.off", "position": )" + position + "}}";
  SphereScene s;
  s.scene = parse_scene(text, "sphere-test.json", data + "/scenes");
  s.mesh_M = read_mesh(s.scene.object.mesh);
  return s;
}

ExplorationResult run(const SphereScene& s, const ExplorerOptions& options) {
  const RobotModel robot = RobotModel::load(s.scene.robot.hand_profile);
  return explore_object(s.scene, robot, s.mesh_M, rough_estimate(s.scene, s.mesh_M, s.scene.seed), options);
}

ExplorerOptions short_run(int steps) {
  ExplorerOptions o;
  o.steps = steps;
  o.log_interval = 50;
  o.placement.gap_interval = 50;
  return o;
}

TEST(Explorer, CountsAgreeWithTheCloudAndContactsLieOnTheSurface) {
  const SphereScene s = sphere_setup();
  const ExplorerOptions o = short_run(300);
  const ExplorationResult r = run(s, o);
  EXPECT_EQ(r.status, ExplorationStatus::completed);
  EXPECT_EQ(r.steps_done, 300u);
  ASSERT_GT(r.cloud.size(), 5u) << "the hand should reach the sphere within 300 control steps";
  ASSERT_TRUE(r.cloud.consistent());
  ASSERT_TRUE(r.cloud.has_normals() && r.cloud.has_sensors() && r.cloud.has_steps());
  ASSERT_FALSE(r.intervals.empty());
  const ExplorationCounts& last = r.intervals.back();
  EXPECT_EQ(last.step, 300u);
  EXPECT_EQ(last.contacts, r.cloud.size());
  // One repulsive source per contact of the cloud, never deleted.
  EXPECT_EQ(last.added[static_cast<int>(SourceOrigin::contact)], r.cloud.size());
  EXPECT_EQ(last.live[static_cast<int>(SourceOrigin::contact)], r.cloud.size());
  std::array<std::size_t, kSensorCount> per_sensor{};
  for (const std::uint8_t sensor : r.cloud.sensors) ++per_sensor[sensor];
  EXPECT_EQ(last.contacts_per_sensor, per_sensor);
  // At most one point per sensor per control step, steps within the run.
  for (std::size_t i = 0; i < r.cloud.size(); ++i) {
    EXPECT_GE(r.cloud.steps[i], 1u);
    EXPECT_LE(r.cloud.steps[i], 300u);
    for (std::size_t j = i + 1; j < r.cloud.size(); ++j) {
      EXPECT_FALSE(r.cloud.steps[i] == r.cloud.steps[j] && r.cloud.sensors[i] == r.cloud.sensors[j]);
      EXPECT_GE((r.cloud.positions[i] - r.cloud.positions[j]).norm(), o.contacts.min_spacing);
    }
  }
  // The intervals are at every log_interval steps.
  for (std::size_t k = 0; k + 1 < r.intervals.size(); ++k) EXPECT_EQ(r.intervals[k].step, 50u * (k + 1));
  // Contacts lie on the true surface (the sensors touch it); a few
  // millimetres of penetration of a pressing finger are the simulation's.
  const MeshDistance distance(posed_object_mesh(s.mesh_M, s.scene.object));
  for (const Eigen::Vector3d& p : r.cloud.positions) EXPECT_LT(distance.distance(p), 0.005) << p.transpose();
}

TEST(Explorer, SameInputsGiveTheSameRun) {
  const SphereScene s = sphere_setup();
  const ExplorationResult a = run(s, short_run(150));
  const ExplorationResult b = run(s, short_run(150));
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    EXPECT_EQ(a.cloud.positions[i], b.cloud.positions[i]);
    EXPECT_EQ(a.cloud.normals[i], b.cloud.normals[i]);
  }
  EXPECT_EQ(format_json(explore_log_to_json(a, short_run(150), Json::object(), Json::object())["intervals"]),
            format_json(explore_log_to_json(b, short_run(150), Json::object(), Json::object())["intervals"]));
}

TEST(Explorer, ObjectOutOfReachEndsEarlyWithAnEmptyCloud) {
  // 1.5 m from the arm's base: far beyond its reach of about 0.7 m.
  const SphereScene s = sphere_setup("[1.5, 0.0, 0.2]");
  ExplorerOptions o = short_run(2000);
  o.unreachable_budget = 150;
  const ExplorationResult r = run(s, o);
  EXPECT_EQ(r.status, ExplorationStatus::unreachable);
  EXPECT_STREQ(exploration_status_name(r.status), "unreachable");
  EXPECT_NE(r.message.find("out of reach"), std::string::npos);
  EXPECT_TRUE(r.cloud.empty());
  EXPECT_LT(r.steps_done, 2000u);
  EXPECT_GE(r.steps_done, 150u);
  ASSERT_FALSE(r.intervals.empty());
  EXPECT_EQ(r.intervals.back().step, r.steps_done);
}

// The adaptive budget: a run that goes on past `steps` is the fixed run
// up to `steps`, then looks at its cloud every check_interval steps and
// stops at the first look that is enough.
ExplorationResult run_with_test(const SphereScene& s, const ExplorerOptions& options, const CloudTest& enough) {
  const RobotModel robot = RobotModel::load(s.scene.robot.hand_profile);
  return explore_object(s.scene, robot, s.mesh_M, rough_estimate(s.scene, s.mesh_M, s.scene.seed), options, {},
                        enough);
}

void expect_same_points(const OrientedCloud& a, const OrientedCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.positions[i], b.positions[i]);
    EXPECT_EQ(a.normals[i], b.normals[i]);
    EXPECT_EQ(a.steps[i], b.steps[i]);
  }
}

TEST(Explorer, AdaptiveBudgetGoesOnUntilTheCloudIsEnough) {
  const SphereScene s = sphere_setup();
  const ExplorationResult fixed = run(s, short_run(200));
  ASSERT_GT(fixed.cloud.size(), 3u);
  ExplorerOptions o = short_run(200);
  o.max_steps = 500;
  o.check_interval = 50;
  // Enough once the cloud has grown by 5 points past the fixed run's.
  const std::size_t wanted = fixed.cloud.size() + 5;
  const ExplorationResult r = run_with_test(s, o, [&](const OrientedCloud& cloud) {
    return CloudVerdict{cloud.size(), cloud.size() >= wanted};
  });
  expect_same_points(r.cloud_at_steps, fixed.cloud);
  ASSERT_GE(r.budget_checks.size(), 2u);
  for (std::size_t k = 0; k < r.budget_checks.size(); ++k) EXPECT_EQ(r.budget_checks[k].step, 200u + 50u * k);
  EXPECT_FALSE(r.budget_checks.front().enough);
  EXPECT_EQ(r.budget_checks.front().count, fixed.cloud.size());
  for (std::size_t k = 0; k + 1 < r.budget_checks.size(); ++k) EXPECT_FALSE(r.budget_checks[k].enough);
  EXPECT_TRUE(r.budget_checks.back().enough);
  EXPECT_EQ(r.steps_done, r.budget_checks.back().step);
  EXPECT_GE(r.cloud.size(), wanted);
  EXPECT_EQ(r.intervals.back().step, r.steps_done);
  // The fixed run's points come first, unchanged; the later ones are later.
  for (std::size_t i = 0; i < fixed.cloud.size(); ++i) EXPECT_EQ(r.cloud.positions[i], fixed.cloud.positions[i]);
  for (std::size_t i = fixed.cloud.size(); i < r.cloud.size(); ++i) EXPECT_GT(r.cloud.steps[i], 200u);
}

TEST(Explorer, AdaptiveBudgetStopsAtStepsWhenEnoughAndAtMaxStepsWhenNever) {
  const SphereScene s = sphere_setup();
  ExplorerOptions o = short_run(150);
  o.max_steps = 250;
  o.check_interval = 40;
  const ExplorationResult fixed = run(s, short_run(150));
  const ExplorationResult at_once = run_with_test(s, o, [](const OrientedCloud& c) { return CloudVerdict{c.size(), true}; });
  EXPECT_EQ(at_once.steps_done, 150u);
  ASSERT_EQ(at_once.budget_checks.size(), 1u);
  expect_same_points(at_once.cloud, fixed.cloud);
  const ExplorationResult never = run_with_test(s, o, [](const OrientedCloud& c) { return CloudVerdict{c.size(), false}; });
  EXPECT_EQ(never.steps_done, 250u);
  // Looks at 150, 190, 230; none at the last step, which ends the run anyway.
  ASSERT_EQ(never.budget_checks.size(), 3u);
  EXPECT_EQ(never.budget_checks.back().step, 230u);
  expect_same_points(never.cloud_at_steps, fixed.cloud);
  // Without a test, max_steps changes nothing.
  const ExplorationResult untested = run(s, o);
  EXPECT_EQ(untested.steps_done, 150u);
  EXPECT_TRUE(untested.budget_checks.empty());
  expect_same_points(untested.cloud, fixed.cloud);
}

TactileContact contact_at(Sensor sensor, double x, long physics_step) {
  return TactileContact{sensor, Eigen::Vector3d(x, 0.0, 0.2), Eigen::Vector3d::UnitZ(), physics_step};
}

// A field that runs dry: eight goals on a box half again as large as the
// sphere's estimate, no gap sources, no isolated charges. Without refill the
// robot has nothing left to go to and records little more; with it, new goals
// go where it has not been, the run is the same until the first refill, and
// it records more.
TEST(Explorer, AFieldThatRunsDryIsRefilledWhereTheRobotHasNotBeen) {
  const SphereScene s = sphere_setup();
  ExplorerOptions o = short_run(500);
  o.placement.estimate_grid = 2;
  o.placement.estimate_grid_scale = 1.5;
  o.placement.gap_sources = false;
  o.placement.isolated_charges = false;
  o.placement.refill_sources = false;
  const ExplorationResult dry = run(s, o);
  o.placement.refill_sources = true;
  const ExplorationResult refilled = run(s, o);

  EXPECT_TRUE(dry.refills.empty());
  ASSERT_FALSE(refilled.refills.empty());
  const RefillUpdate& first = refilled.refills.front();
  EXPECT_EQ(first.round, 1);
  EXPECT_GT(first.sources_added, 0u);
  EXPECT_NE(first.grid, "none");
  // The dry run's field is empty from then on.
  ASSERT_FALSE(dry.intervals.empty());
  for (const ExplorationCounts& c : dry.intervals) {
    if (c.step < first.step) continue;
    EXPECT_EQ(c.live[static_cast<int>(SourceOrigin::estimate)], 0u) << "step " << c.step;
  }
  // The same run until the first refill: the same points recorded up to its step.
  std::size_t before = 0;
  while (before < dry.cloud.size() && dry.cloud.steps[before] <= first.step) ++before;
  ASSERT_GT(before, 0u);
  ASSERT_GE(refilled.cloud.size(), before);
  for (std::size_t i = 0; i < before; ++i) {
    EXPECT_EQ(refilled.cloud.positions[i], dry.cloud.positions[i]) << "point " << i;
    EXPECT_EQ(refilled.cloud.steps[i], dry.cloud.steps[i]);
  }
  // What the refill gains: more contacts over the same budget.
  EXPECT_GT(refilled.cloud.size(), dry.cloud.size() + 10);
  // Rounds are numbered in order; refilling ends after a round that found no place.
  for (std::size_t i = 0; i < refilled.refills.size(); ++i) {
    EXPECT_EQ(refilled.refills[i].round, static_cast<int>(i) + 1);
    if (i + 1 < refilled.refills.size()) EXPECT_GT(refilled.refills[i].sources_added, 0u);
  }
}

TEST(Explorer, RepresentativeContactIsTheMedoidOfTheSensorsLastPhysicsStep) {
  // Index: an older step far away, then a line contact of four points of
  // which three agree (x = 0.400, 0.401, 0.402) and one lies 8 mm off, as
  // ODE's capsule-trimesh points at a clipped segment's end do; it came last.
  const std::vector<TactileContact> contacts = {
      contact_at(Sensor::index, 0.300, 7),   contact_at(Sensor::index, 0.401, 8),
      contact_at(Sensor::thumb, 0.500, 8),   contact_at(Sensor::index, 0.400, 8),
      contact_at(Sensor::index, 0.402, 8),   contact_at(Sensor::index, 0.410, 8),
  };
  const auto chosen = representative_contacts(contacts);
  ASSERT_TRUE(chosen[static_cast<std::size_t>(Sensor::index)].has_value());
  EXPECT_NEAR(chosen[static_cast<std::size_t>(Sensor::index)]->p_W.x(), 0.401, 1e-12);
  EXPECT_EQ(chosen[static_cast<std::size_t>(Sensor::index)]->physics_step, 8);
  ASSERT_TRUE(chosen[static_cast<std::size_t>(Sensor::thumb)].has_value());
  EXPECT_NEAR(chosen[static_cast<std::size_t>(Sensor::thumb)]->p_W.x(), 0.500, 1e-12);
  EXPECT_FALSE(chosen[static_cast<std::size_t>(Sensor::middle)].has_value());
  EXPECT_FALSE(chosen[static_cast<std::size_t>(Sensor::palm)].has_value());
}

TEST(Explorer, OptionsAreChecked) {
  using testing::check_refuses;
  EXPECT_TRUE(check_refuses<ExplorerOptions>([](auto& o) { o.fingertip_max_speed = 0.0; }));
  EXPECT_TRUE(check_refuses<ExplorerOptions>([](auto& o) { o.placement.gap_count = -1; }));
  EXPECT_TRUE(check_refuses<ExplorerOptions>([](auto& o) { o.placement.estimate_reach_fraction = -0.1; }));
  EXPECT_TRUE(check_refuses<ExplorerOptions>([](auto& o) { o.trap_deletions_tcp = -1; }));
  EXPECT_TRUE(check_refuses<ExplorerOptions>([](auto& o) { o.trap_deletions_fingertip = -1; }));
  EXPECT_TRUE(check_refuses<ExplorerOptions>([](auto& o) { o.max_steps = 1999; }));
  EXPECT_TRUE(check_refuses<ExplorerOptions>([](auto& o) { o.check_interval = 0; }));
  EXPECT_EQ(normal_source_from_name("pad"), NormalSource::pad);
  EXPECT_FALSE(normal_source_from_name("pads").has_value());
}

}  // namespace
}  // namespace tg
