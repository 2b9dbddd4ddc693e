// triangulate_cloud against the bare CGAL call it wraps, on the same points
// (a contact-like receiver cloud of 300 to 5000 points).
#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "bench_common.h"
#include "cloud_geometry/triangulation.h"

namespace {

void BM_TriangulateCloud(benchmark::State& state) {
  const tg::OrientedCloud cloud = tg::bench::receiver_cloud(static_cast<std::size_t>(state.range(0)), 2);
  const tg::TriangulationOptions options;
  std::size_t triangles = 0;
  for (auto _ : state) {
    const tg::TriangleMesh mesh = tg::triangulate_cloud(cloud, options);
    const std::vector<tg::TriangleCentre> largest = tg::largest_triangles(mesh, 10);
    triangles = mesh.triangle_count();
    benchmark::DoNotOptimize(largest.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}

void BM_BareCgalAdvancingFront(benchmark::State& state) {
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  const tg::OrientedCloud cloud = tg::bench::receiver_cloud(static_cast<std::size_t>(state.range(0)), 2);
  std::vector<Point> points;
  for (const Eigen::Vector3d& p : cloud.positions) points.emplace_back(p.x(), p.y(), p.z());
  std::size_t triangles = 0;
  for (auto _ : state) {
    std::vector<std::array<std::size_t, 3>> facets;
    CGAL::advancing_front_surface_reconstruction(points.begin(), points.end(), std::back_inserter(facets));
    triangles = facets.size();
    benchmark::DoNotOptimize(facets.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}

BENCHMARK(BM_TriangulateCloud)->Arg(300)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareCgalAdvancingFront)->Arg(300)->Arg(1000)->Arg(5000)->Unit(benchmark::kMillisecond);

}  // namespace
