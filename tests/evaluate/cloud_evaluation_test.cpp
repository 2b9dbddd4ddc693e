#include "evaluate/cloud_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace tg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A square of edge `edge` in the plane z = 0, normal +z, centred at the origin.
TriangleMesh square(double edge) {
  TriangleMesh mesh;
  const double h = 0.5 * edge;
  mesh.vertices = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

// An octahedron subdivided `levels` times and pushed onto a sphere of radius r.
TriangleMesh sphere(double r, int levels) {
  TriangleMesh mesh;
  mesh.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  mesh.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int level = 0; level < levels; ++level) {
    std::vector<std::array<int, 3>> finer;
    for (const auto& t : mesh.triangles) {
      int m[3];
      for (int e = 0; e < 3; ++e) {
        mesh.vertices.push_back(0.5 * (mesh.vertices[static_cast<std::size_t>(t[e])] +
                                       mesh.vertices[static_cast<std::size_t>(t[(e + 1) % 3])]));
        m[e] = static_cast<int>(mesh.vertices.size()) - 1;
      }
      finer.push_back({t[0], m[0], m[2]});
      finer.push_back({m[0], t[1], m[1]});
      finer.push_back({m[2], m[1], t[2]});
      finer.push_back({m[0], m[1], m[2]});
    }
    mesh.triangles = finer;
  }
  for (Eigen::Vector3d& v : mesh.vertices) v = r * v.normalized();
  return mesh;
}

TEST(EvaluateCloud, OneContactOnAPlaneCoversADiscOfRadiusR) {
  CloudEvaluationOptions options;
  options.coverage_radius = 0.01;
  OrientedCloud cloud;
  cloud.positions = {Eigen::Vector3d(0.0, 0.0, 0.0)};
  const CloudEvaluation e = evaluate_cloud(cloud, square(0.1), options);
  EXPECT_EQ(e.contacts, 1u);
  EXPECT_NEAR(e.mesh_area, 0.01, 1e-15);
  EXPECT_EQ(e.coverage_samples, 10000u);  // area / spacing^2 = 0.01 / 1e-6
  const double expected = kPi * 0.01 * 0.01 / 0.01;
  // Binomial standard error of 10000 samples at p = 0.031 is 0.0017.
  EXPECT_NEAR(e.coverage, expected, 0.006);
  EXPECT_NEAR(e.distance.max, 0.0, 1e-12);
  EXPECT_FALSE(e.normal_error_deg.has_value());
  EXPECT_TRUE(e.coverage_curve.empty());
}

TEST(EvaluateCloud, DistancesAndNormalErrorsAgainstKnownOffsets) {
  CloudEvaluationOptions options;
  OrientedCloud cloud;
  // 1 mm and 3 mm above the plane; normals tilted by 0 and 30 degrees.
  cloud.positions = {Eigen::Vector3d(0.01, 0.0, 0.001), Eigen::Vector3d(-0.01, 0.0, 0.003)};
  cloud.normals = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(std::sin(kPi / 6), 0, std::cos(kPi / 6))};
  const CloudEvaluation e = evaluate_cloud(cloud, square(0.1), options);
  EXPECT_NEAR(e.distance.mean, 0.002, 1e-12);
  EXPECT_NEAR(e.distance.max, 0.003, 1e-12);
  EXPECT_NEAR(e.within_threshold, 0.5, 1e-12);
  ASSERT_TRUE(e.normal_error_deg.has_value());
  EXPECT_NEAR(e.normal_error_deg->mean, 15.0, 1e-9);
  EXPECT_NEAR(e.normal_error_deg->p90, 30.0, 1e-9);
  EXPECT_NEAR(e.normal_error_deg->max, 30.0, 1e-9);
}

TEST(EvaluateCloud, CoverageCurveFollowsTheSteps) {
  const double r = 0.04;
  const TriangleMesh mesh = sphere(r, 4);
  OrientedCloud cloud;
  // Upper hemisphere touched by step 150, lower by step 420.
  for (const Eigen::Vector3d& v : mesh.vertices) {
    cloud.positions.push_back(v);
    cloud.normals.push_back(v.normalized());
    cloud.steps.push_back(v.z() > 0.0 ? 150u : 420u);
  }
  CloudEvaluationOptions options;
  options.coverage_radius = 0.004;
  const CloudEvaluation e = evaluate_cloud(cloud, mesh, options);
  EXPECT_GT(e.coverage, 0.99);
  EXPECT_LT(e.distance.max, 1e-12);
  ASSERT_TRUE(e.normal_error_deg.has_value());
  // Vertex normals against face normals of a 4-times subdivided octahedron.
  EXPECT_LT(e.normal_error_deg->mean, 5.0);
  // [0, 100, ..., 500]: nothing until 100, about half from 200, all at 500.
  ASSERT_EQ(e.coverage_curve.size(), 6u);
  EXPECT_EQ(e.coverage_curve.front().first, 0u);
  EXPECT_EQ(e.coverage_curve.back().first, 500u);
  EXPECT_DOUBLE_EQ(e.coverage_curve[0].second, 0.0);
  EXPECT_DOUBLE_EQ(e.coverage_curve[1].second, 0.0);
  EXPECT_GT(e.coverage_curve[2].second, 0.45);
  EXPECT_LT(e.coverage_curve[2].second, 0.6);
  EXPECT_DOUBLE_EQ(e.coverage_curve[4].second, e.coverage_curve[2].second);
  EXPECT_DOUBLE_EQ(e.coverage_curve[5].second, e.coverage);
}

TEST(EvaluateCloud, EmptyCloudIsAValidZeroReport) {
  const CloudEvaluation e = evaluate_cloud(OrientedCloud{}, square(0.1), CloudEvaluationOptions{});
  EXPECT_EQ(e.contacts, 0u);
  EXPECT_EQ(e.coverage, 0.0);
  const Json report = cloud_report_to_json(e, CloudEvaluationOptions{}, "c.ply", "m.off", std::nullopt);
  EXPECT_EQ(report["format"], "cloud-report");
  EXPECT_EQ(report["version"], 1);
  EXPECT_TRUE(report["accuracy"]["mean"].is_null());
  EXPECT_TRUE(report["scene"].is_null());
  EXPECT_EQ(report["coverage"]["value"], 0.0);
}

TEST(EvaluateCloud, SameInputsGiveTheSameReport) {
  const TriangleMesh mesh = sphere(0.04, 3);
  OrientedCloud cloud;
  for (std::size_t i = 0; i < mesh.vertices.size(); i += 3) cloud.positions.push_back(mesh.vertices[i]);
  const Json a = cloud_report_to_json(evaluate_cloud(cloud, mesh, {}), {}, "c", "m", std::nullopt);
  const Json b = cloud_report_to_json(evaluate_cloud(cloud, mesh, {}), {}, "c", "m", std::nullopt);
  EXPECT_EQ(format_json(a), format_json(b));
}

TEST(EvaluateCloud, PosedMeshIsScaledRotatedAndMoved) {
  SceneObject object;
  object.position = Eigen::Vector3d(0.4, 0.0, 0.2);
  object.scale = 2.0;
  object.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  TriangleMesh mesh;
  mesh.vertices = {{0.01, 0, 0}, {0, 0.01, 0}, {0, 0, 0.01}};
  mesh.triangles = {{0, 1, 2}};
  const TriangleMesh posed = posed_object_mesh(mesh, object);
  EXPECT_TRUE(posed.vertices[0].isApprox(Eigen::Vector3d(0.4, 0.02, 0.2)));
  EXPECT_TRUE(posed.vertices[1].isApprox(Eigen::Vector3d(0.38, 0.0, 0.2)));
  EXPECT_TRUE(posed.vertices[2].isApprox(Eigen::Vector3d(0.4, 0.0, 0.22)));
}

TEST(EvaluateCloud, OptionsAreChecked) {
  CloudEvaluationOptions options;
  options.coverage_radius = 0.0;
  EXPECT_THROW(evaluate_cloud(OrientedCloud{}, square(0.1), options), InputError);
  options = CloudEvaluationOptions{};
  options.curve_interval = 0;
  EXPECT_THROW(options.check(), InputError);
}

}  // namespace
}  // namespace tg
