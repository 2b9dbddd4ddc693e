// The clouds sample-surface writes are read by PCL (pcl::io::loadPLYFile into
// pcl::PointNormal) with the same points and normals, in both encodings:
// researchers open our files in PCL, so this is part of the format's contract.
#include <gtest/gtest.h>

#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <filesystem>
#include <string>

#include "core/mesh_io.h"
#include "core/ply_io.h"
#include "core/random.h"
#include "object_mesh/sampling.h"

namespace tg {
namespace {

std::filesystem::path test_folder(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(TOUCHGRASP_BINARY_DIR) / "test-tmp" / "sample-surface" / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

void expect_same_points(const OrientedCloud& ours, const pcl::PointCloud<pcl::PointNormal>& theirs) {
  ASSERT_EQ(theirs.size(), ours.size());
  ASSERT_TRUE(ours.has_normals());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const pcl::PointNormal& p = theirs[i];
    // Both read the same float32 values: exactly equal.
    EXPECT_EQ(p.x, static_cast<float>(ours.positions[i].x())) << "point " << i;
    EXPECT_EQ(p.y, static_cast<float>(ours.positions[i].y())) << "point " << i;
    EXPECT_EQ(p.z, static_cast<float>(ours.positions[i].z())) << "point " << i;
    EXPECT_EQ(p.normal_x, static_cast<float>(ours.normals[i].x())) << "point " << i;
    EXPECT_EQ(p.normal_y, static_cast<float>(ours.normals[i].y())) << "point " << i;
    EXPECT_EQ(p.normal_z, static_cast<float>(ours.normals[i].z())) << "point " << i;
  }
}

class PclReadsOurClouds : public ::testing::TestWithParam<PlyEncoding> {};

TEST_P(PclReadsOurClouds, SamePointsAndNormals) {
  const std::string name = GetParam() == PlyEncoding::ascii ? "ascii" : "binary";
  const TriangleMesh mesh = read_mesh(std::string(TOUCHGRASP_SOURCE_DIR) + "/data/objects/receiver.off");
  SurfaceSamplingOptions options;
  options.count = 2000;
  options.position_noise = 0.0005;
  options.normal_noise_deg = 4.0;
  Random random(21);
  const SurfaceSamples samples = sample_surface(mesh, options, random);
  const std::string path = (test_folder(name) / "cloud.ply").string();
  write_cloud_ply(samples.cloud, path, GetParam());

  pcl::PointCloud<pcl::PointNormal> theirs;
  ASSERT_EQ(pcl::io::loadPLYFile(path, theirs), 0);
  expect_same_points(read_cloud_ply(path), theirs);
  // And what we read back is what we wrote, to float precision.
  const OrientedCloud ours = read_cloud_ply(path);
  ASSERT_EQ(ours.size(), samples.cloud.size());
  for (std::size_t i = 0; i < ours.size(); ++i)
    EXPECT_LT((ours.positions[i] - samples.cloud.positions[i]).norm(), 1e-7) << "point " << i;
}

INSTANTIATE_TEST_SUITE_P(Encodings, PclReadsOurClouds,
                         ::testing::Values(PlyEncoding::binary_little_endian, PlyEncoding::ascii),
                         [](const ::testing::TestParamInfo<PlyEncoding>& info) {
                           return info.param == PlyEncoding::ascii ? "ascii" : "binary";
                         });

TEST(PclReadsGoldenClouds, EveryGoldenCloudOfSampleSurface) {
  // The golden files are the tool's own output (checked by the golden tests).
  const std::filesystem::path golden = std::filesystem::path(TOUCHGRASP_SOURCE_DIR) / "tests/sample-surface/golden";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(golden)) {
    if (entry.path().extension() != ".ply") continue;
    pcl::PointCloud<pcl::PointNormal> theirs;
    ASSERT_EQ(pcl::io::loadPLYFile(entry.path().string(), theirs), 0) << entry.path();
    SCOPED_TRACE(entry.path().string());
    expect_same_points(read_cloud_ply(entry.path().string()), theirs);
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

}  // namespace
}  // namespace tg
