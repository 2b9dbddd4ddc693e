#include "scene/mesh_scene.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace tg {
namespace {

// A 50 x 70 x 150 mm box from (100, 200, 300) mm, plus a small tab on its
// top that pulls the surface centroid up but hardly moves the bounding box.
TriangleMesh offset_box_mm() {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i) mesh.vertices.emplace_back(i & 1 ? 150 : 100, i & 2 ? 270 : 200, i & 4 ? 450 : 300);
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

class MeshSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One file per test: ctest -j runs the tests of this fixture at once, and
    // one's TearDown must not remove the file another is reading.
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    path_ = (std::filesystem::path(::testing::TempDir()) / ("tg-mesh-scene-box-" + test + ".off")).string();
    std::ofstream(path_) << "OFF\n0 0 0\n";  // the scene only needs the file to exist
  }
  void TearDown() override { std::filesystem::remove(path_); }
  // Where the scene puts a point of the mesh (p_W = R s p_M + t).
  static Eigen::Vector3d world(const Scene& scene, const Eigen::Vector3d& p_M) {
    return scene.object.orientation * (scene.object.scale * p_M) + scene.object.position;
  }
  std::string path_;
};

TEST_F(MeshSceneTest, BoundingBoxCentreGoesToTheDefaultPosition) {
  MeshPlacement placement;
  placement.scale = 0.001;
  const MeshScene made = scene_from_mesh(offset_box_mm(), path_, placement, 0.10);
  EXPECT_TRUE((world(made.scene, Eigen::Vector3d(125, 235, 375)) - Eigen::Vector3d(0.40, 0, 0.20)).norm() < 1e-12);
  EXPECT_TRUE((made.extent - Eigen::Vector3d(0.05, 0.07, 0.15)).norm() < 1e-12);
  EXPECT_DOUBLE_EQ(made.scene.object.scale, 0.001);
  EXPECT_TRUE(made.warnings.empty());
  EXPECT_FALSE(made.scene.robot.urdf.empty());  // every other field at its default
}

TEST_F(MeshSceneTest, SizeScalesTheLongestSideAndYawTurnsAboutTheCentre) {
  MeshPlacement placement;
  placement.longest_side = 0.10;
  placement.position = Eigen::Vector3d(0.45, 0.05, 0.25);
  placement.yaw = M_PI / 2;
  const MeshScene made = scene_from_mesh(offset_box_mm(), path_, placement, 0.10);
  EXPECT_NEAR(made.scene.object.scale, 0.10 / 150, 1e-15);
  EXPECT_NEAR(made.extent.z(), 0.10, 1e-12);
  EXPECT_TRUE((world(made.scene, Eigen::Vector3d(125, 235, 375)) - placement.position).norm() < 1e-12);
  // The +x corner of the box's centre line now lies along +y.
  const Eigen::Vector3d offset = world(made.scene, Eigen::Vector3d(150, 235, 375)) - placement.position;
  EXPECT_NEAR(offset.y(), 25.0 / 150 * 0.10, 1e-12);
  EXPECT_NEAR(offset.x(), 0.0, 1e-12);
}

TEST_F(MeshSceneTest, CentroidDiffersFromTheBoxCentreForALopsidedMesh) {
  TriangleMesh mesh = offset_box_mm();
  // A thin sliver far out along +x: the bounding box grows to x = 400, the area hardly.
  const int a = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(150, 235, 375);
  mesh.vertices.emplace_back(400, 235, 375);
  mesh.vertices.emplace_back(150, 236, 375);
  mesh.triangles.push_back({a, a + 1, a + 2});
  MeshPlacement placement;
  placement.scale = 0.001;
  placement.centre = MeshCentre::centroid;
  const MeshScene by_centroid = scene_from_mesh(mesh, path_, placement, 0.10);
  placement.centre = MeshCentre::bounding_box;
  const MeshScene by_box = scene_from_mesh(mesh, path_, placement, 0.10);
  EXPECT_NEAR(world(by_box.scene, Eigen::Vector3d(250, 235, 375)).x(), 0.40, 1e-12);
  // The surface centroid stays within a millimetre of the box's own centre.
  EXPECT_NEAR(world(by_centroid.scene, Eigen::Vector3d(125, 235, 375)).x(), 0.40, 1e-3);
}

TEST_F(MeshSceneTest, WarnsWhenNoExtentFitsOrOutOfReach) {
  MeshPlacement placement;
  placement.scale = 0.003;  // 15 x 21 x 45 cm
  placement.position.z() = 0.30;  // clear of the ground
  MeshScene made = scene_from_mesh(offset_box_mm(), path_, placement, 0.10);
  ASSERT_EQ(made.warnings.size(), 1u);
  EXPECT_NE(made.warnings[0].find("no extent of the object (15.0 cm x 21.0 cm x 45.0 cm) fits the hand's span d_max 10.0 cm"),
            std::string::npos) << made.warnings[0];
  placement.scale = 0.001;
  placement.position = Eigen::Vector3d(0.0, 0.9, 0.2);
  made = scene_from_mesh(offset_box_mm(), path_, placement, 0.10);
  ASSERT_EQ(made.warnings.size(), 1u);
  EXPECT_NE(made.warnings[0].find("90.0 cm from the arm base, outside the reach for grasps from above"), std::string::npos);
  placement.position = Eigen::Vector3d(0.4, 0.0, 0.05);  // 15 cm tall, centred 5 cm above the ground
  made = scene_from_mesh(offset_box_mm(), path_, placement, 0.10);
  ASSERT_EQ(made.warnings.size(), 1u);
  EXPECT_NE(made.warnings[0].find("2.5 cm below the ground"), std::string::npos) << made.warnings[0];
}

TEST_F(MeshSceneTest, RefusesBadScales) {
  MeshPlacement placement;
  placement.scale = -1.0;
  EXPECT_THROW(scene_from_mesh(offset_box_mm(), path_, placement, 0.10), InputError);
  placement.scale = 1.0;
  placement.longest_side = std::nan("");
  EXPECT_THROW(scene_from_mesh(offset_box_mm(), path_, placement, 0.10), InputError);
}

}  // namespace
}  // namespace tg
