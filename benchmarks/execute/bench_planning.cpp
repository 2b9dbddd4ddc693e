// OMPL approach planning per bundled object (not a test: no assertions on
// time). For each scene, a cloud of surface samples of the object stands in
// for the contact cloud, the planning stages turn it into the best valid
// grasp, and the approach from the robot's initial pose to that grasp's TCP
// pose is planned once per repetition, each with its own OMPL seed.
//
//   bench_execute_planning
//
// plans with OMPL seeds 1..20 per object and reports the median and largest
// planning time (plan_approach wall clock, simplification included) as
// counters (the planner selected with TOUCHGRASP_BENCH_PLANNER, default
// rrtconnect).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>
#include <memory>
#include <string>

#include "core/mesh_io.h"
#include "core/random.h"
#include "execute/hand_model.h"
#include "faces/faces.h"
#include "grasp/grasp.h"
#include "approach/approach_planner.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "object_mesh/sampling.h"

namespace {

struct Case {
  std::unique_ptr<tg::CloudCollisionChecker> checker;
  Eigen::Isometry3d start, goal;
  bool has_grasp = false;
};

Case make_case(const std::string& scene_name) {
  const tg::Scene scene = tg::read_scene(tg::data_directory() + "/scenes/" + scene_name + ".json");
  const tg::RobotModel robot =
      tg::RobotModel::load(scene.robot.urdf, tg::read_hand_profile(scene.robot.hand_profile));
  const tg::TriangleMesh mesh = tg::read_mesh(scene.object.mesh);
  tg::Random random(1);
  tg::SurfaceSamplingOptions sampling;
  sampling.count = 1000;
  tg::OrientedCloud cloud = tg::sample_surface(mesh, sampling, random).cloud;
  const Eigen::Matrix3d R = scene.object.orientation.toRotationMatrix();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    cloud.positions[i] = R * (scene.object.scale * cloud.positions[i]) + scene.object.position;
    cloud.normals[i] = R * cloud.normals[i];
  }
  const tg::GraspSet grasps = tg::plan_grasps(tg::extract_faces(cloud, tg::FaceExtractionOptions{}),
                                              robot.hand().filters, robot.hand().geometry);
  Case c;
  const Eigen::VectorXd q0 = robot.with_fingers(robot.initial_configuration(), 0.0);
  const Eigen::Isometry3d X_WB = tg::base_pose(scene.robot.base_position, scene.robot.base_yaw);
  c.start = tg::tcp_pose(robot, tg::link_poses(robot, X_WB, q0));
  c.checker = std::make_unique<tg::CloudCollisionChecker>(cloud, tg::hand_collision_model(robot, q0),
                                                          tg::CollisionCheckOptions{});
  for (const tg::Affordance& a : grasps.affordances) {
    if (!a.grasp) continue;
    c.goal = tg::grasp_tcp_pose(*a.grasp, robot.palm_normal_in_tcp(), tg::pinch_offset_in_tcp(robot, q0, 0.5));
    c.has_grasp = true;
    break;
  }
  return c;
}

void BM_PlanApproach(benchmark::State& state, const std::string& scene_name) {
  const Case c = make_case(scene_name);
  if (!c.has_grasp) {
    state.SkipWithError("no valid grasp from the sampled cloud");
    return;
  }
  tg::PlannerOptions options;
  if (const char* planner = std::getenv("TOUCHGRASP_BENCH_PLANNER")) options.planner = planner;
  constexpr int kSeeds = 20;
  std::vector<double> times;
  double states = 0.0, length = 0.0, solved = 0.0;
  for (auto _ : state) {
    for (int seed = 1; seed <= kSeeds; ++seed) {
      tg::seed_planner(static_cast<std::uint64_t>(seed));
      const auto start = std::chrono::steady_clock::now();
      const tg::PlanResult result = tg::plan_approach(*c.checker, c.start, c.goal, options);
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      states += result.statistics.planner_states;
      length += result.statistics.path_length;
      solved += result.status == tg::PlanStatus::solved ? 1.0 : 0.0;
    }
  }
  std::sort(times.begin(), times.end());
  const std::size_t n = times.size();
  state.counters["median_s"] = n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
  state.counters["max_s"] = times.back();
  state.counters["planner_states"] = states / n;
  state.counters["path_length"] = length / n;
  state.counters["solved"] = solved / n;
  state.counters["goal_valid"] = c.checker->is_valid(c.goal) ? 1.0 : 0.0;
}

}  // namespace

BENCHMARK_CAPTURE(BM_PlanApproach, sphere, std::string("sphere"))->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanApproach, box, std::string("box"))->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanApproach, cylinder, std::string("cylinder"))->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanApproach, receiver, std::string("receiver"))->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlanApproach, bunny, std::string("bunny"))->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
