#include "object_mesh/simplify.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_meshes.h"
#include "object_mesh/deviation.h"
#include "object_mesh/mesh_topology.h"

namespace tg {
namespace {

TEST(SimplifyMesh, SphereStaysAClosedOutwardSphereNearTheOriginal) {
  const TriangleMesh sphere = testing::sphere_mesh(0.04, 5);  // 8192 triangles
  SimplifyOptions options;
  options.target_triangles = 1000;
  const TriangleMesh simple = simplify_mesh(sphere, options);
  EXPECT_LE(simple.triangle_count(), 1000u);
  EXPECT_GE(simple.triangle_count(), 900u);
  const MeshTopology topology = mesh_topology(simple);
  EXPECT_TRUE(topology.outward());
  EXPECT_EQ(topology.unused_vertices, 0u);
  DeviationOptions deviation_options;
  deviation_options.samples = 20000;
  const MeshDeviation deviation = measure_deviation(sphere, simple, deviation_options);
  // 1000 triangles on r = 4 cm: facets of about 5.6 degrees, sagitta ~0.2 mm.
  EXPECT_LT(deviation.hausdorff(), 0.5e-3);
  EXPECT_GT(deviation.hausdorff(), 0.0);
  for (const Eigen::Vector3d& v : simple.vertices) EXPECT_NEAR(v.norm(), 0.04, 0.5e-3);
}

TEST(SimplifyMesh, SameInputSameOutput) {
  const TriangleMesh sphere = testing::sphere_mesh(1.0, 4);
  SimplifyOptions options;
  options.target_triangles = 300;
  const TriangleMesh a = simplify_mesh(sphere, options);
  const TriangleMesh b = simplify_mesh(sphere, options);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(SimplifyMesh, SmallMeshIsReturnedUnchanged) {
  const TriangleMesh box = testing::box_mesh(1, 2, 3);
  const TriangleMesh same = simplify_mesh(box, SimplifyOptions());
  EXPECT_EQ(same.vertices, box.vertices);
  EXPECT_EQ(same.triangles, box.triangles);
}

TEST(SimplifyMesh, RefusesNonManifoldInputNamingIt) {
  TriangleMesh fin = testing::sphere_mesh(1.0, 2);
  fin.vertices.push_back({0, 0, 5});
  fin.triangles.push_back({fin.triangles[0][0], fin.triangles[0][1], static_cast<int>(fin.vertices.size()) - 1});
  SimplifyOptions options;
  options.target_triangles = 20;
  try {
    simplify_mesh(fin, options, "fin.off");
    FAIL() << "no exception";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("fin.off"), std::string::npos) << error.what();
  }
  options.target_triangles = 2;
  EXPECT_THROW(options.check(), InputError);
}

TEST(MeasureDeviation, ZeroForTheSameMeshAndExactForAScaledBox) {
  const TriangleMesh box = testing::box_mesh(0.05, 0.07, 0.15);
  DeviationOptions options;
  options.samples = 5000;
  // Zero up to the rounding of barycentric sample points.
  EXPECT_LT(measure_deviation(box, box, options).hausdorff(), 1e-15);
  TriangleMesh larger = box;
  for (Eigen::Vector3d& v : larger.vertices) v *= 1.01;
  const MeshDeviation deviation = measure_deviation(box, larger, options);
  // The larger box's corners are the farthest points: 1% of the half-diagonal.
  EXPECT_NEAR(deviation.hausdorff(), 0.01 * Eigen::Vector3d(0.025, 0.035, 0.075).norm(), 1e-12);
  EXPECT_NEAR(deviation.b_to_a.max, deviation.hausdorff(), 1e-15);
  // Points of the smaller box are at most one face offset (0.75 mm on the z faces) away.
  EXPECT_NEAR(deviation.a_to_b.max, 0.01 * 0.075, 1e-12);
  EXPECT_GT(deviation.a_to_b.mean, 0.01 * 0.025);
  EXPECT_LT(deviation.a_to_b.mean, deviation.a_to_b.max);
  EXPECT_EQ(deviation.a_to_b.points, 8u + 5000u);
}

}  // namespace
}  // namespace tg
