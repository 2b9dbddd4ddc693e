// Simulation speed with the hand touching an object (issue: at least 20x real
// time on one core, contacts included). Each benchmark iteration is one
// control step (10 physics steps of 4 ms); the counters report physics steps
// per second and the real-time factor (simulated seconds per second), both
// per CPU second of this process (Google Benchmark's default time) and per
// wall second.
//
//   build/benchmarks/bench_sim --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <string>

#include "robot/robot_model.h"
#include "scene/scene.h"
#include "sim/demo.h"
#include "sim/simulation.h"

namespace {

std::string scene_path(const std::string& name) { return std::string(TOUCHGRASP_SOURCE_DIR) + "/data/scenes/" + name; }

// Arguments: solver iterations (SimulationOptions::solver_iterations, default
// 40) and max_object_triangles (-1: the default, 10000; 0: the original mesh).
void touching(benchmark::State& state, const std::string& scene_name) {
  const tg::Scene scene = tg::read_scene(scene_path(scene_name));
  const tg::RobotModel robot = tg::RobotModel::load(scene.robot.hand_profile);
  tg::SimulationOptions options;
  options.solver_iterations = static_cast<int>(state.range(0));
  if (state.range(1) >= 0) options.max_object_triangles = static_cast<int>(state.range(1));
  tg::Simulation sim(scene, robot, options);
  const Eigen::Quaterniond palm = sim.palm_pose().orientation_W;
  // Close in until the hand touches (about 5 s of simulated time).
  for (int i = 0; i < 400 && sim.robot_object_contacts().empty(); ++i) {
    sim.step_control(tg::touch_demo_command(sim, palm));
  }
  if (sim.robot_object_contacts().empty()) {
    state.SkipWithError("the hand never touched the object");
    return;
  }
  long contacts = 0;
  long steps = 0;
  for (auto _ : state) {
    sim.step_control(tg::touch_demo_command(sim, palm));
    contacts += static_cast<long>(sim.robot_object_contacts().size());
    steps += scene.physics.steps_per_control_step;
  }
  const double step = scene.physics.time_step;
  state.counters["physics_steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] = benchmark::Counter(static_cast<double>(steps) * step, benchmark::Counter::kIsRate);
  state.counters["contacts_per_control_step"] =
      benchmark::Counter(static_cast<double>(contacts), benchmark::Counter::kAvgIterations);
  state.counters["object_triangles"] = static_cast<double>(sim.object_mesh_W().triangle_count());
  state.counters["simplification_error_mm"] = 1000.0 * sim.object_simplification_error();
}

}  // namespace

BENCHMARK_CAPTURE(touching, bunny_sim, std::string("bunny_sim.json"))
    ->Args({40, -1})->Args({20, -1})->Unit(benchmark::kMillisecond)->MinTime(3.0);
// The full bunny (75k triangles): its default 10k simulation copy, and the original.
BENCHMARK_CAPTURE(touching, bunny_full, std::string("bunny.json"))
    ->Args({40, -1})->Args({40, 0})->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_CAPTURE(touching, sphere, std::string("sphere.json"))->Args({40, -1})->Unit(benchmark::kMillisecond)->MinTime(3.0);


