#include "object_mesh/deviation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/option_list.h"
#include "core/random.h"
#include "object_mesh/mesh_distance.h"
#include "object_mesh/sampling.h"

namespace tg {

namespace {

DirectedDeviation directed(const TriangleMesh& from, const MeshDistance& to, std::size_t samples, Random& random) {
  std::vector<Eigen::Vector3d> points = from.vertices;
  if (samples > 0) {
    SurfaceSamplingOptions sampling;
    sampling.count = samples;
    const SurfaceSamples drawn = sample_surface(from, sampling, random);
    points.insert(points.end(), drawn.cloud.positions.begin(), drawn.cloud.positions.end());
  }
  DirectedDeviation result;
  result.points = points.size();
  double sum = 0.0;
  double sum_squared = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const double d = to.distance(p);
    result.max = std::max(result.max, d);
    sum += d;
    sum_squared += d * d;
  }
  if (!points.empty()) {
    result.mean = sum / points.size();
    result.rms = std::sqrt(sum_squared / points.size());
  }
  return result;
}

Json directed_json(const DirectedDeviation& d) {
  return Json{{"points", d.points}, {"max", d.max}, {"mean", d.mean}, {"rms", d.rms}};
}
}  // namespace

void DeviationOptions::check() const { check_declared(*this, "deviation options"); }

MeshDeviation measure_deviation(const TriangleMesh& a, const TriangleMesh& b, const DeviationOptions& options) {
  options.check();
  const MeshDistance distance_a(a);
  const MeshDistance distance_b(b);
  Random random(options.seed);
  MeshDeviation deviation;
  deviation.a_to_b = directed(a, distance_b, options.samples, random);
  deviation.b_to_a = directed(b, distance_a, options.samples, random);
  return deviation;
}

Json to_json(const MeshDeviation& deviation) {
  return Json{{"a_to_b", directed_json(deviation.a_to_b)},
              {"b_to_a", directed_json(deviation.b_to_a)},
              {"hausdorff", deviation.hausdorff()}};
}

}  // namespace tg
