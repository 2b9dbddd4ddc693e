// plan_grasps over F faces: F (F - 1) / 2 affordances, each with all four
// filters and, when valid, its grasp. Arguments: faces, threads.
//   bench_grasps --benchmark_filter='faces:200/'

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/random.h"
#include "cloud_geometry/polygon.h"
#include "grasp/grasp.h"

namespace {

// F faces tangent to a 5 cm sphere, facing outward, each a 12-gon of radius
// 0.5 to 2.5 cm: many opposing pairs, many overlaps, as on a real object.
tg::FaceSet random_faces(int count) {
  tg::Random random(7);
  tg::FaceSet set;
  set.principal_component = Eigen::Vector3d::UnitZ();
  for (int i = 0; i < count; ++i) {
    tg::Face face;
    face.id = i;
    face.normal = random.unit_vector();
    face.centroid = Eigen::Vector3d(0.4, 0.0, 0.2) + 0.05 * face.normal;
    const tg::PlaneFrame frame = tg::make_plane_frame(face.centroid, face.normal);
    const double radius = random.uniform(0.005, 0.025);
    for (int k = 0; k < 12; ++k) {
      const double a = 2.0 * 3.14159265358979 * k / 12.0;
      face.boundary.push_back(frame.to_world(Eigen::Vector2d(radius * std::cos(a), radius * std::sin(a))));
    }
    face.area = 0.5 * 12 * radius * radius * std::sin(2.0 * 3.14159265358979 / 12.0);
    set.faces.push_back(std::move(face));
  }
  return set;
}

void BM_PlanGrasps(benchmark::State& state) {
  const tg::FaceSet faces = random_faces(static_cast<int>(state.range(0)));
  const tg::GraspFilterParameters filters;
  const tg::GraspGeometryParameters geometry;
  std::size_t valid = 0;
  for (auto _ : state) {
    const tg::GraspSet grasps = tg::plan_grasps(faces, filters, geometry, static_cast<int>(state.range(1)));
    valid = grasps.valid_count();
    benchmark::DoNotOptimize(valid);
  }
  state.counters["pairs"] = static_cast<double>(state.range(0) * (state.range(0) - 1) / 2);
  state.counters["valid"] = static_cast<double>(valid);
}

BENCHMARK(BM_PlanGrasps)
    ->ArgsProduct({{50, 100, 200, 400, 800, 3200}, {1, 2}})
    ->ArgNames({"faces", "threads"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
