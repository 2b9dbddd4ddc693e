// Google Benchmark of the exploration (docs/exploration.md, "Speed"):
// 2000 control steps of 40 ms on the bundled bunny scene, and the field
// evaluation with thousands of repulsive sources, indexed against a loop.
// Run: build/benchmarks/bench_explore --benchmark_counters_tabular=true
// Target: real_time_factor >= 10 (2000 steps in under 8 s) on 2 cores.
#include <benchmark/benchmark.h>

#include <string>

#include "core/mesh_io.h"
#include "core/random.h"
#include "explore/estimate.h"
#include "explore/explorer.h"
#include "explore/potential_field.h"
#include "robot/robot_model.h"
#include "scene/scene.h"

namespace {

void explore_scene(benchmark::State& state, const std::string& scene_name) {
  const tg::Scene scene = tg::read_scene(tg::data_directory() + "/scenes/" + scene_name + ".json");
  const tg::RobotModel robot = tg::RobotModel::load(scene.robot.hand_profile);
  const tg::TriangleMesh mesh = tg::read_mesh(scene.object.mesh);
  const tg::ObjectEstimate estimate = tg::rough_estimate(scene, mesh, scene.seed);
  tg::ExplorerOptions options;
  options.steps = static_cast<int>(state.range(0));
  double simulated = 0.0;
  double wall = 0.0;
  std::size_t contacts = 0;
  for (auto _ : state) {
    const tg::ExplorationResult result = tg::explore_object(scene, robot, mesh, estimate, options);
    simulated += result.simulated_time;
    wall += result.wall_time;
    contacts = result.cloud.size();
  }
  state.counters["real_time_factor"] = simulated / wall;
  state.counters["steps_per_second"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(options.steps) / wall);
  state.counters["contacts"] = static_cast<double>(contacts);
}

void BM_ExploreBunny(benchmark::State& state) { explore_scene(state, "bunny"); }
BENCHMARK(BM_ExploreBunny)->Arg(2000)->Unit(benchmark::kSecond)->Iterations(1);

void BM_ExploreSphere(benchmark::State& state) { explore_scene(state, "sphere"); }
BENCHMARK(BM_ExploreSphere)->Arg(2000)->Unit(benchmark::kSecond)->Iterations(1);

// One field evaluation among N repulsive sources on a sphere shell of 4 cm
// (contacts 2 mm apart) and 200 attractive ones: indexed (arg 1) or by a
// loop over every source (arg 0).
void BM_FieldForce(benchmark::State& state) {
  tg::PotentialField field(tg::PotentialFieldOptions{});
  tg::Random random(1);
  const int repulsive = static_cast<int>(state.range(0));
  for (int i = 0; i < repulsive; ++i) field.add(tg::SourceOrigin::contact, 0.04 * random.unit_vector());
  for (int i = 0; i < 200; ++i) field.add(tg::SourceOrigin::estimate, 0.05 * random.unit_vector());
  tg::FieldQuery query;
  query.repulsive_gain = 2e-4;
  query.repulsive_range = 0.015;
  const bool indexed = state.range(1) == 1;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (auto _ : state) {
    const Eigen::Vector3d p = 0.045 * random.unit_vector();
    sum += indexed ? field.force(p, query) : field.force_brute_force(p, query);
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_FieldForce)->Args({1000, 1})->Args({1000, 0})->Args({5000, 1})->Args({5000, 0})->Args({20000, 1})->Args({20000, 0});

}  // namespace

BENCHMARK_MAIN();
