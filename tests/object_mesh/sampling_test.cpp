#include "object_mesh/sampling.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "core/error.h"
#include "support/test_meshes.h"

namespace tg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// `count` samples of `mesh` without noise, drawn with `seed`.
SurfaceSamples noiseless_samples(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed) {
  SurfaceSamplingOptions options;
  options.count = count;
  Random random(seed);
  return sample_surface(mesh, options, random);
}

TEST(SampleSurface, CountsPerFaceAreProportionalToArea) {
  // 5 x 7 x 15 cm box: face areas 35, 75 and 105 cm^2 differ a lot, so uniform
  // per-triangle sampling would fail by far.
  const TriangleMesh box = testing::box_mesh(0.05, 0.07, 0.15);
  const std::size_t count = 200000;
  const SurfaceSamples samples = noiseless_samples(box, count, 42);
  ASSERT_EQ(samples.cloud.size(), count);
  ASSERT_EQ(samples.triangles.size(), count);
  std::vector<double> counts(box.triangle_count(), 0.0);
  for (int t : samples.triangles) counts.at(t) += 1.0;
  const double total_area = surface_area(box);
  for (std::size_t t = 0; t < box.triangle_count(); ++t) {
    const double p = triangle_area(box, t) / total_area;
    const double expected = p * count;
    const double sigma = std::sqrt(count * p * (1.0 - p));
    // 4.5 sigma: a correct sampler fails this with probability ~1e-5 per triangle.
    EXPECT_NEAR(counts[t], expected, 4.5 * sigma) << "triangle " << t;
  }
}

TEST(SampleSurface, PointsLieOnTheirTriangleAndNormalsAreTheFaceNormals) {
  const TriangleMesh box = testing::box_mesh(0.05, 0.07, 0.15);
  const SurfaceSamples samples = noiseless_samples(box, 5000, 3);
  const Eigen::Vector3d half(0.025, 0.035, 0.075);
  for (std::size_t i = 0; i < samples.cloud.size(); ++i) {
    const Eigen::Vector3d& p = samples.cloud.positions[i];
    const Eigen::Vector3d& n = samples.cloud.normals[i];
    const Eigen::Vector3d face_normal = triangle_normal(box, samples.triangles[i]);
    EXPECT_EQ(n, face_normal) << "point " << i;
    // The box normal is an axis; the point lies in that face's plane, inside its rectangle.
    int axis = 0;
    n.cwiseAbs().maxCoeff(&axis);
    EXPECT_NEAR(n.norm(), 1.0, 1e-15);
    EXPECT_NEAR(p[axis], n[axis] * half[axis], 1e-15) << "point " << i;
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(p[k]), half[k] + 1e-15);
  }
}

TEST(SampleSurface, UniformWithinATriangle) {
  // One right triangle: the mean of uniform samples is its centroid, and a
  // quarter of them fall in the corner sub-triangle at vertex a.
  TriangleMesh triangle;
  triangle.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  triangle.triangles = {{0, 1, 2}};
  const std::size_t count = 100000;
  const SurfaceSamples samples = noiseless_samples(triangle, count, 9);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::size_t corner = 0;
  for (const Eigen::Vector3d& p : samples.cloud.positions) {
    mean += p;
    if (p.x() + p.y() < 0.5) ++corner;
  }
  mean /= static_cast<double>(count);
  // Standard error of each coordinate: sqrt(1/18 / n) ~ 7.5e-4.
  EXPECT_NEAR(mean.x(), 1.0 / 3.0, 4e-3);
  EXPECT_NEAR(mean.y(), 1.0 / 3.0, 4e-3);
  EXPECT_NEAR(static_cast<double>(corner) / count, 0.25, 0.006);
}

TEST(SampleSurface, PositionNoiseIsAlongTheNormalWithTheGivenSpread) {
  const TriangleMesh sphere = testing::sphere_mesh(0.04, 3);
  SurfaceSamplingOptions clean;
  clean.count = 40000;
  SurfaceSamplingOptions noisy = clean;
  noisy.position_noise = 0.002;
  Random random_clean(5);
  Random random_noisy(5);
  const SurfaceSamples a = sample_surface(sphere, clean, random_clean);
  const SurfaceSamples b = sample_surface(sphere, noisy, random_noisy);
  double sum_squared = 0.0;
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    const Eigen::Vector3d offset = b.cloud.positions[i] - a.cloud.positions[i];
    // Same seed: the same surface point, moved along its (unchanged) normal only.
    EXPECT_EQ(a.cloud.normals[i], b.cloud.normals[i]);
    EXPECT_LT(offset.cross(a.cloud.normals[i]).norm(), 1e-15);
    sum_squared += offset.squaredNorm();
  }
  const double sigma = std::sqrt(sum_squared / a.cloud.size());
  EXPECT_NEAR(sigma, 0.002, 0.002 * 0.03);
}

TEST(SampleSurface, NormalNoiseTiltsByAHalfNormalAngle) {
  const TriangleMesh box = testing::box_mesh(0.05, 0.07, 0.15);
  SurfaceSamplingOptions options;
  options.count = 40000;
  options.normal_noise_deg = 10.0;
  Random random(6);
  const SurfaceSamples samples = sample_surface(box, options, random);
  double sum = 0.0;
  for (std::size_t i = 0; i < samples.cloud.size(); ++i) {
    const Eigen::Vector3d& n = samples.cloud.normals[i];
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    const double cosine = std::clamp(n.dot(triangle_normal(box, samples.triangles[i])), -1.0, 1.0);
    sum += std::acos(cosine) * 180.0 / kPi;
  }
  // E|g| = sigma * sqrt(2 / pi) for g ~ N(0, sigma^2).
  EXPECT_NEAR(sum / samples.cloud.size(), 10.0 * std::sqrt(2.0 / kPi), 0.1);
}

TEST(SampleSurface, TiltNormalRotatesByTheAngle) {
  const Eigen::Vector3d n(0, 0, 1);
  const Eigen::Vector3d tilted = tilt_normal(n, Eigen::Vector3d(1, 0, 0), 0.3);
  EXPECT_NEAR(std::acos(tilted.dot(n)), 0.3, 1e-12);
  EXPECT_NEAR(tilted.x(), 0.0, 1e-15);
  EXPECT_NEAR(tilted.y(), -std::sin(0.3), 1e-12);
}

TEST(SampleSurface, SameSeedSamePointsOtherSeedOtherPoints) {
  const TriangleMesh sphere = testing::sphere_mesh(0.04, 2);
  SurfaceSamplingOptions options;
  options.count = 100;
  options.position_noise = 0.001;
  options.normal_noise_deg = 3.0;
  Random r1(11), r2(11), r3(12);
  const SurfaceSamples a = sample_surface(sphere, options, r1);
  const SurfaceSamples b = sample_surface(sphere, options, r2);
  const SurfaceSamples c = sample_surface(sphere, options, r3);
  EXPECT_EQ(a.cloud.positions, b.cloud.positions);
  EXPECT_EQ(a.cloud.normals, b.cloud.normals);
  EXPECT_NE(a.cloud.positions, c.cloud.positions);
}

TEST(SampleSurface, RefusesBadOptionsAndMeshesWithoutArea) {
  const TriangleMesh box = testing::box_mesh(1, 1, 1);
  Random random(1);
  SurfaceSamplingOptions options;
  options.count = 0;
  EXPECT_THROW(sample_surface(box, options, random), InputError);
  options = SurfaceSamplingOptions();
  options.position_noise = -1.0;
  EXPECT_THROW(sample_surface(box, options, random), InputError);
  options = SurfaceSamplingOptions();
  options.normal_noise_deg = std::nan("");
  EXPECT_THROW(sample_surface(box, options, random), InputError);

  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  try {
    sample_surface(flat, SurfaceSamplingOptions(), random, "flat.off");
    FAIL() << "no exception";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("flat.off"), std::string::npos);
  }
  EXPECT_THROW(sample_surface(TriangleMesh(), SurfaceSamplingOptions(), random), InputError);
}

TEST(SampleSurface, SkipsZeroAreaTriangles) {
  TriangleMesh mesh = testing::box_mesh(1, 1, 1);
  mesh.vertices.push_back({5, 5, 5});
  mesh.triangles.push_back({8, 8, 8});  // degenerate, last: the clamp path
  mesh.triangles.insert(mesh.triangles.begin(), {0, 0, 1});  // degenerate, first
  const SurfaceSamples samples = noiseless_samples(mesh, 20000, 2);
  for (int t : samples.triangles) {
    EXPECT_NE(t, 0);
    EXPECT_NE(t, static_cast<int>(mesh.triangle_count()) - 1);
  }
}

}  // namespace
}  // namespace tg
