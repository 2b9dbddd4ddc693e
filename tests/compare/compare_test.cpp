// The comparator itself: it must fail on the changes a regression makes and
// pass within its tolerances, or no golden test means anything.
#include "compare/compare.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/check_refuses.h"
#include "support/test_meshes.h"

namespace tg {
namespace {

OrientedCloud small_cloud() {
  OrientedCloud cloud;
  cloud.positions = {{0, 0, 0}, {0.01, 0, 0}, {0, 0.01, 0}, {0.01, 0.01, 0.005}};
  cloud.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}};
  return cloud;
}

TriangleMesh tetrahedron() { return testing::tetrahedron_mesh(0.1); }

// Success when `result` counts exactly one difference and reports it with `text`.
::testing::AssertionResult one_difference_naming(const Comparison& result, const std::string& text) {
  if (result.difference_count != 1 || result.differences.size() != 1) {
    return ::testing::AssertionFailure() << result.difference_count << " differences, " << result.differences.size()
                                         << " reported, expected one";
  }
  if (result.differences[0].find(text) == std::string::npos) {
    return ::testing::AssertionFailure() << "\"" << result.differences[0] << "\" lacks \"" << text << "\"";
  }
  return ::testing::AssertionSuccess();
}

Json scores() {
  return Json::parse(R"({"format": "grasps", "version": 1,
    "grasps": [{"faces": [0, 3], "score": 4.0512, "valid": true}, {"faces": [1, 2], "score": 3.2, "valid": false}],
    "timings": {"total_s": 0.25}})");
}

TEST(CompareClouds, IdenticalCloudsAreTheSame) {
  EXPECT_TRUE(compare_clouds(small_cloud(), small_cloud(), {}).same());
}

TEST(CompareClouds, MovedPointIsADifferenceNamingItsIndex) {
  OrientedCloud actual = small_cloud();
  actual.positions[2].z() += 1e-3;
  EXPECT_TRUE(one_difference_naming(compare_clouds(small_cloud(), actual, {}), "point 2"));
}

TEST(CompareClouds, MovedPointIsADifferenceInOrderedModeToo) {
  OrientedCloud actual = small_cloud();
  actual.positions[2].z() += 1e-3;
  CompareOptions options;
  options.ordered = true;
  EXPECT_EQ(compare_clouds(small_cloud(), actual, options).difference_count, 1u);
}

TEST(CompareClouds, PassesWithinPositionToleranceAndFailsJustOutside) {
  OrientedCloud actual = small_cloud();
  actual.positions[0].x() += 0.9e-6;
  EXPECT_TRUE(compare_clouds(small_cloud(), actual, {}).same());
  actual.positions[0].x() += 0.2e-6;
  EXPECT_FALSE(compare_clouds(small_cloud(), actual, {}).same());
}

TEST(CompareClouds, OrderDoesNotMatterUnlessOrdered) {
  OrientedCloud actual = small_cloud();
  std::swap(actual.positions[0], actual.positions[3]);
  std::swap(actual.normals[0], actual.normals[3]);
  EXPECT_TRUE(compare_clouds(small_cloud(), actual, {}).same());
  CompareOptions ordered;
  ordered.ordered = true;
  EXPECT_EQ(compare_clouds(small_cloud(), actual, ordered).difference_count, 2u);
}

TEST(CompareClouds, TurnedNormalIsADifference) {
  OrientedCloud actual = small_cloud();
  actual.normals[1] = Eigen::Vector3d(0, 0.0998334, 0.9950042);  // about 0.1 rad
  EXPECT_TRUE(one_difference_naming(compare_clouds(small_cloud(), actual, {}), "normal"));
}

TEST(CompareClouds, CountsAreComparedFirst) {
  OrientedCloud actual = small_cloud();
  actual.positions.pop_back();
  actual.normals.pop_back();
  EXPECT_TRUE(one_difference_naming(compare_clouds(small_cloud(), actual, {}), "point count: 4 vs 3"));
}

TEST(CompareClouds, SensorsAndStepsCompareExactly) {
  OrientedCloud golden = small_cloud();
  golden.sensors = {0, 1, 2, 5};
  golden.steps = {10, 20, 30, 40};
  OrientedCloud actual = golden;
  EXPECT_TRUE(compare_clouds(golden, actual, {}).same());
  actual.sensors[3] = 4;
  EXPECT_EQ(compare_clouds(golden, actual, {}).difference_count, 1u);
  actual = golden;
  actual.steps.clear();
  EXPECT_FALSE(compare_clouds(golden, actual, {}).same());
}

TEST(CompareClouds, ReportsAreCappedButAllDifferencesCounted) {
  OrientedCloud golden;
  OrientedCloud actual;
  for (int i = 0; i < 50; ++i) {
    golden.positions.emplace_back(0.01 * i, 0, 0);
    actual.positions.emplace_back(0.01 * i, 0.001, 0);
  }
  CompareOptions options;
  options.max_differences = 5;
  const Comparison result = compare_clouds(golden, actual, options);
  EXPECT_EQ(result.difference_count, 50u);
  EXPECT_EQ(result.differences.size(), 5u);
}

TEST(CompareMeshes, MissingFaceIsADifference) {
  TriangleMesh actual = tetrahedron();
  actual.triangles.pop_back();
  EXPECT_TRUE(one_difference_naming(compare_meshes(tetrahedron(), actual, {}), "face count: 4 vs 3"));
}

TEST(CompareMeshes, MovedVertexAndChangedFaceAreDifferences) {
  TriangleMesh actual = tetrahedron();
  EXPECT_TRUE(compare_meshes(tetrahedron(), actual, {}).same());
  actual.vertices[3].z() += 5e-7;
  EXPECT_TRUE(compare_meshes(tetrahedron(), actual, {}).same());
  actual.vertices[3].z() += 1e-3;
  EXPECT_EQ(compare_meshes(tetrahedron(), actual, {}).difference_count, 1u);
  actual = tetrahedron();
  actual.triangles[2] = {0, 2, 3};
  EXPECT_TRUE(one_difference_naming(compare_meshes(tetrahedron(), actual, {}), "face 2"));
}

TEST(CompareJson, ChangedScoreIsADifferenceWithItsPointer) {
  Json actual = scores();
  actual["grasps"][0]["score"] = 4.0612;
  const Comparison result = compare_json(scores(), actual, {});
  ASSERT_EQ(result.difference_count, 1u);
  EXPECT_EQ(result.differences[0].rfind("/grasps/0/score: ", 0), 0u) << result.differences[0];
}

TEST(CompareJson, PassesWithinRelativeTolerance) {
  Json actual = scores();
  actual["grasps"][0]["score"] = 4.0512 * (1.0 + 1e-10);
  EXPECT_TRUE(compare_json(scores(), actual, {}).same());
  actual["grasps"][0]["score"] = 4.0512 * (1.0 + 1e-8);
  EXPECT_FALSE(compare_json(scores(), actual, {}).same());
}

TEST(CompareJson, MissingAndUnexpectedKeysAreDifferences) {
  Json actual = scores();
  actual["grasps"][1].erase("valid");
  Comparison result = compare_json(scores(), actual, {});
  ASSERT_EQ(result.difference_count, 1u);
  EXPECT_EQ(result.differences[0], "/grasps/1/valid: missing key in actual");
  actual = scores();
  actual["extra"] = 1;
  result = compare_json(scores(), actual, {});
  ASSERT_EQ(result.difference_count, 1u);
  EXPECT_EQ(result.differences[0], "/extra: unexpected key in actual");
}

TEST(CompareJson, StructureIsExact) {
  Json actual = scores();
  actual["grasps"].push_back(actual["grasps"][0]);
  EXPECT_FALSE(compare_json(scores(), actual, {}).same());  // array length
  actual = scores();
  actual["grasps"][0]["valid"] = false;
  EXPECT_FALSE(compare_json(scores(), actual, {}).same());  // boolean
  actual = scores();
  actual["grasps"][0]["faces"][1] = 4;
  EXPECT_FALSE(compare_json(scores(), actual, {}).same());  // integer: exact
  actual = scores();
  actual["grasps"][0]["score"] = "4.0512";
  EXPECT_FALSE(compare_json(scores(), actual, {}).same());  // type
}

TEST(CompareJson, IntegerAndFloatOfTheSameValueAgree) {
  EXPECT_TRUE(compare_json(Json::parse(R"({"a": 1})"), Json::parse(R"({"a": 1.0})"), {}).same());
}

TEST(CompareJson, IgnoredFieldsAreSkippedWithWildcards) {
  Json actual = scores();
  actual["timings"]["total_s"] = 9.0;
  actual["grasps"][1]["score"] = 0.0;
  EXPECT_EQ(compare_json(scores(), actual, {}).difference_count, 2u);
  CompareOptions options;
  options.ignore = {"/timings", "/grasps/*/score"};
  EXPECT_TRUE(compare_json(scores(), actual, options).same());
  actual.erase("timings");
  EXPECT_TRUE(compare_json(scores(), actual, options).same());
}

TEST(CompareOptionsCheck, RefusesNegativeToleranceAndBadPointer) {
  EXPECT_TRUE(testing::check_refuses<CompareOptions>([](auto& o) { o.tolerance_position = -1.0; }));
  EXPECT_TRUE(testing::check_refuses<CompareOptions>([](auto& o) { o.ignore = {"timings"}; }));
}

TEST(DetectKind, FromContent) {
  EXPECT_EQ(detect_kind("ply\nformat ascii 1.0\nelement vertex 1\nend_header\n", "a.ply"), CompareKind::cloud);
  EXPECT_EQ(detect_kind("ply\nformat ascii 1.0\nelement vertex 3\nelement face 1\nend_header\n", "a.ply"),
            CompareKind::mesh);
  EXPECT_EQ(detect_kind("OFF\n0 0 0\n", "x"), CompareKind::mesh);
  EXPECT_EQ(detect_kind("  {\"a\": 1}", "x"), CompareKind::json);
  EXPECT_EQ(detect_kind("hello", "x.txt"), CompareKind::bytes);
}

TEST(CompareBytes, FirstDifferenceIsLocated) {
  EXPECT_TRUE(one_difference_naming(compare_bytes("line one\nline two\n", "line one\nline 2\n", {}), "line 2"));
}

}  // namespace
}  // namespace tg
