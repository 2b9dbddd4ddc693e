// Speed of the ground-truth queries evaluate-cloud and the tests lean on:
// closest-point queries against the bunny (75k triangles) and its simulation
// copy, building the tree, and area-weighted sampling; and the simulation
// copy of the bunny as simulate-explore makes it at start-up: without the
// cache, for a seed not used before (the simplified mesh read from the
// cache, its deviation measured), and fully cached.
//   build/benchmarks/bench_surface
//   build/benchmarks/bench_surface --benchmark_filter=SimulationCopy
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/mesh_io.h"
#include "core/random.h"
#include "object_mesh/mesh_distance.h"
#include "object_mesh/sampling.h"
#include "object_mesh/simulation_copy.h"

namespace {

const tg::TriangleMesh& mesh(const std::string& file) {
  // Loaded once per file for all benchmarks (not timed).
  static std::map<std::string, tg::TriangleMesh> meshes;
  auto found = meshes.find(file);
  if (found == meshes.end())
    found = meshes.emplace(file, tg::read_mesh(std::string(TOUCHGRASP_SOURCE_DIR) + "/data/objects/" + file)).first;
  return found->second;
}

// Queries near the surface (within 1 cm), as contacts of an exploration are.
std::vector<Eigen::Vector3d> near_surface_queries(const tg::TriangleMesh& m, std::size_t count) {
  tg::SurfaceSamplingOptions options;
  options.count = count;
  options.position_noise = 0.01;
  tg::Random random(3);
  return tg::sample_surface(m, options, random).cloud.positions;
}

void BM_ClosestPoint(benchmark::State& state, const char* file) {
  const tg::MeshDistance distance(mesh(file));
  const std::vector<Eigen::Vector3d> queries = near_surface_queries(mesh(file), 4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(distance.closest(queries[i++ % queries.size()]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_ClosestPoint, bunny, "bunny.ply");
BENCHMARK_CAPTURE(BM_ClosestPoint, bunny_sim, "bunny_sim.ply");
BENCHMARK_CAPTURE(BM_ClosestPoint, sphere, "sphere.off");

void BM_BuildTree(benchmark::State& state, const char* file) {
  for (auto _ : state) {
    const tg::MeshDistance distance(mesh(file));
    benchmark::DoNotOptimize(distance.mesh().triangle_count());
  }
}
BENCHMARK_CAPTURE(BM_BuildTree, bunny, "bunny.ply")->Unit(benchmark::kMillisecond);

void BM_SampleSurface(benchmark::State& state) {
  tg::SurfaceSamplingOptions options;
  options.count = 100000;
  for (auto _ : state) {
    tg::Random random(1);
    benchmark::DoNotOptimize(tg::sample_surface(mesh("bunny.ply"), options, random));
  }
  state.SetItemsProcessed(state.iterations() * options.count);
}
BENCHMARK(BM_SampleSurface)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// Argument: 0 no cache (TOUCHGRASP_NO_CACHE), 1 a new deviation seed in every
// iteration (the mesh entry made before the timing), 2 everything cached.
// The cache is a folder of its own under the system's temporary directory.
void BM_SimulationCopy(benchmark::State& state) {
  const tg::TriangleMesh& bunny = mesh("bunny.ply");
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "tg-bench-simulation-copy";
  std::filesystem::remove_all(folder);
  ::setenv("TOUCHGRASP_CACHE_DIR", folder.c_str(), 1);
  const int mode = static_cast<int>(state.range(0));
  if (mode == 0) ::setenv("TOUCHGRASP_NO_CACHE", "1", 1);
  std::uint64_t seed = 1;
  if (mode > 0) benchmark::DoNotOptimize(tg::simulation_copy(bunny, 10000, "bunny", seed));
  for (auto _ : state) {
    if (mode == 1) ++seed;
    benchmark::DoNotOptimize(tg::simulation_copy(bunny, 10000, "bunny", seed));
  }
  ::unsetenv("TOUCHGRASP_NO_CACHE");
  ::unsetenv("TOUCHGRASP_CACHE_DIR");
  std::filesystem::remove_all(folder);
}

}  // namespace

BENCHMARK(BM_SimulationCopy)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
