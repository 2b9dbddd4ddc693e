#include "object_mesh/sampling.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "core/constants.h"
#include "core/error.h"
#include "core/option_list.h"

namespace tg {

namespace {

// A unit vector perpendicular to n (n unit).
Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d helper = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(helper).normalized();
}
}  // namespace

void SurfaceSamplingOptions::check() const { check_declared(*this, "surface sampling options"); }

Eigen::Vector3d tilt_normal(const Eigen::Vector3d& normal, const Eigen::Vector3d& axis, double angle) {
  // For axis perpendicular to normal: R n = n cos(a) + (axis x n) sin(a).
  return (normal * std::cos(angle) + axis.cross(normal) * std::sin(angle)).normalized();
}

SurfaceSamples sample_surface(const TriangleMesh& mesh, const SurfaceSamplingOptions& options, Random& random,
                              const std::string& source) {
  options.check();
  // Cumulative areas; a triangle of zero area gets no points (its normal is undefined).
  std::vector<double> cumulative(mesh.triangle_count());
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    total += triangle_area(mesh, t);
    cumulative[t] = total;
  }
  require_input(total > 0.0 && std::isfinite(total), source, "mesh has no surface area to sample");

  SurfaceSamples samples;
  OrientedCloud& cloud = samples.cloud;
  cloud.positions.reserve(options.count);
  cloud.normals.reserve(options.count);
  samples.triangles.reserve(options.count);
  for (std::size_t i = 0; i < options.count; ++i) {
    const double target = random.uniform() * total;
    // First triangle whose cumulative area exceeds the target: zero-area
    // triangles have the same cumulative value as their predecessor and are skipped.
    std::size_t t = std::upper_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin();
    t = std::min(t, cumulative.size() - 1);
    while (triangle_area(mesh, t) <= 0.0 && t > 0) --t;
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d& b = mesh.vertices[tri[1]];
    const Eigen::Vector3d& c = mesh.vertices[tri[2]];
    const double s = std::sqrt(random.uniform());
    const double r = random.uniform();
    cloud.positions.push_back((1.0 - s) * a + s * (1.0 - r) * b + s * r * c);
    cloud.normals.push_back(triangle_normal(mesh, t));
    samples.triangles.push_back(static_cast<int>(t));
  }

  if (options.position_noise > 0.0) {
    for (std::size_t i = 0; i < cloud.size(); ++i)
      cloud.positions[i] += cloud.normals[i] * (options.position_noise * random.normal());
  }
  if (options.normal_noise_deg > 0.0) {
    const double sigma = options.normal_noise_deg * kPi / 180.0;
    for (Eigen::Vector3d& n : cloud.normals) {
      const double angle = std::abs(random.normal()) * sigma;
      const Eigen::Vector3d u = any_perpendicular(n);
      const Eigen::Vector3d v = n.cross(u);
      const double azimuth = 2.0 * kPi * random.uniform();
      const Eigen::Vector3d axis = std::cos(azimuth) * u + std::sin(azimuth) * v;
      n = tilt_normal(n, axis, angle);
    }
  }
  return samples;
}

}  // namespace tg
