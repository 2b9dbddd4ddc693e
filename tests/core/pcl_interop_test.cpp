// Clouds we write must load in PCL (docs/design.md: researchers open our PLY files
// in PCL, MeshLab, Open3D, CloudCompare), with the same points and normals.

#include <gtest/gtest.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include "core/ply_io.h"
#include "core/random.h"
#include "support/temp_folder.h"

namespace tg {
namespace {

OrientedCloud random_cloud(std::size_t n) {
  Random random(11);
  OrientedCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    cloud.positions.push_back(Eigen::Vector3d(random.uniform(-0.2, 0.2), random.uniform(-0.2, 0.2), random.uniform(0, 0.4)));
    cloud.normals.push_back(random.unit_vector());
    cloud.sensors.push_back(static_cast<std::uint8_t>(random.index(kSensorCount)));
    cloud.steps.push_back(static_cast<std::uint32_t>(i * 3));
  }
  return cloud;
}

void expect_pcl_reads(const std::string& path, const OrientedCloud& cloud) {
  pcl::PointCloud<pcl::PointNormal> loaded;
  ASSERT_EQ(pcl::io::loadPLYFile<pcl::PointNormal>(path, loaded), 0) << path;
  ASSERT_EQ(loaded.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const pcl::PointNormal& p = loaded[i];
    // PCL holds floats, and so does the file: the values are exactly equal.
    EXPECT_EQ(p.x, static_cast<float>(cloud.positions[i].x())) << i;
    EXPECT_EQ(p.y, static_cast<float>(cloud.positions[i].y())) << i;
    EXPECT_EQ(p.z, static_cast<float>(cloud.positions[i].z())) << i;
    EXPECT_EQ(p.normal_x, static_cast<float>(cloud.normals[i].x())) << i;
    EXPECT_EQ(p.normal_y, static_cast<float>(cloud.normals[i].y())) << i;
    EXPECT_EQ(p.normal_z, static_cast<float>(cloud.normals[i].z())) << i;
  }
}

TEST(CorePclInterop, BinaryCloudLoadsInPcl) {
  testing::TempFolder folder;
  const OrientedCloud cloud = random_cloud(257);
  write_cloud_ply(cloud, folder.file("binary.ply"), PlyEncoding::binary_little_endian);
  expect_pcl_reads(folder.file("binary.ply"), cloud);
}

TEST(CorePclInterop, AsciiCloudLoadsInPcl) {
  testing::TempFolder folder;
  const OrientedCloud cloud = random_cloud(64);
  write_cloud_ply(cloud, folder.file("ascii.ply"), PlyEncoding::ascii);
  expect_pcl_reads(folder.file("ascii.ply"), cloud);
}

TEST(CorePclInterop, PclWrittenCloudLoadsInTouchgrasp) {
  testing::TempFolder folder;
  const OrientedCloud cloud = random_cloud(50);
  pcl::PointCloud<pcl::PointNormal> points;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    pcl::PointNormal p;
    p.x = static_cast<float>(cloud.positions[i].x());
    p.y = static_cast<float>(cloud.positions[i].y());
    p.z = static_cast<float>(cloud.positions[i].z());
    p.normal_x = static_cast<float>(cloud.normals[i].x());
    p.normal_y = static_cast<float>(cloud.normals[i].y());
    p.normal_z = static_cast<float>(cloud.normals[i].z());
    p.curvature = 0.5f;
    points.push_back(p);
  }
  for (const bool binary : {true, false}) {
    const std::string path = folder.file(binary ? "pcl-binary.ply" : "pcl-ascii.ply");
    ASSERT_EQ(pcl::io::savePLYFile(path, points, binary), 0);
    const OrientedCloud read = read_cloud_ply(path);
    ASSERT_EQ(read.size(), cloud.size()) << path;
    ASSERT_TRUE(read.has_normals()) << path;
    // PCL's ascii writer prints 8 significant digits: exact only in binary.
    const double tolerance = binary ? 0.0 : 1e-7;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(read.positions[i][k], static_cast<double>(points[i].data[k]), tolerance) << path << " " << i;
        EXPECT_NEAR(read.normals[i][k], static_cast<double>(points[i].normal[k]), tolerance) << path << " " << i;
      }
    }
  }
}

}  // namespace
}  // namespace tg
