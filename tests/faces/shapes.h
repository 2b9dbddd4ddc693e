#pragma once
// Closed, outward-oriented test meshes built in code (the bundled models of
// data/objects are used by the golden tests of the tools), and clouds drawn
// on them with the shared sampler (surface/sampling.h).

#include <Eigen/Core>
#include <cmath>

#include "core/mesh.h"
#include "core/random.h"
#include "surface/sampling.h"

namespace tg::test {

// Box with edges (sx, sy, sz) centred at `centre`.
inline TriangleMesh box_mesh(double sx, double sy, double sz, const Eigen::Vector3d& centre) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.push_back(centre + Eigen::Vector3d((i & 1 ? 0.5 : -0.5) * sx, (i & 2 ? 0.5 : -0.5) * sy,
                                                     (i & 4 ? 0.5 : -0.5) * sz));
  }
  // Quads, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

// Cylinder of radius r and height h along Z, centred at `centre`, with
// `segments` side quads.
inline TriangleMesh cylinder_mesh(double r, double h, int segments, const Eigen::Vector3d& centre) {
  TriangleMesh mesh;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / segments;
    mesh.vertices.push_back(centre + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), -0.5 * h));
    mesh.vertices.push_back(centre + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.5 * h));
  }
  const int bottom = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(centre - Eigen::Vector3d(0, 0, 0.5 * h));
  const int top = bottom + 1;
  mesh.vertices.push_back(centre + Eigen::Vector3d(0, 0, 0.5 * h));
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    mesh.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
    mesh.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
    mesh.triangles.push_back({bottom, 2 * j, 2 * i});
    mesh.triangles.push_back({top, 2 * i + 1, 2 * j + 1});
  }
  return mesh;
}

inline OrientedCloud sample(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed,
                            double position_noise = 0.0, double normal_noise_deg = 0.0) {
  SurfaceSamplingOptions options;
  options.count = count;
  options.position_noise = position_noise;
  options.normal_noise_deg = normal_noise_deg;
  Random random(seed);
  return sample_surface(mesh, options, random).cloud;
}

inline double degrees(double radians) { return radians * 180.0 / 3.14159265358979323846; }

}  // namespace tg::test
