#include "scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "core/error.h"
#include "support/temp_folder.h"

namespace tg {
namespace {

class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(folder_ / "objects");
    // The reader only checks that the mesh exists; its content is the mesh reader's business.
    std::ofstream(folder_ / "objects" / "thing.off") << "OFF\n0 0 0\n";
  }

  Scene parse(const std::string& text) { return parse_scene(text, "test.json", folder_.string()); }

  void expect_error(const std::string& text, const std::string& pattern) {
    try {
      parse(text);
      ADD_FAILURE() << "no error, expected " << pattern;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind("test.json", 0), 0u) << message;
      EXPECT_TRUE(std::regex_search(message, std::regex(pattern))) << message << " !~ " << pattern;
    }
  }

  const tg::testing::TempFolder temp_;
  const std::filesystem::path folder_{temp_.path()};
};

const char* kMinimal = R"({"format": "scene", "version": 1,
  "object": {"mesh": "objects/thing.off", "position": [0.4, 0, 0.2]}})";

TEST_F(SceneTest, MinimalSceneGetsEveryDefault) {
  const Scene scene = parse(kMinimal);
  EXPECT_EQ(scene.object.mesh, (folder_ / "objects/thing.off").string());
  EXPECT_EQ(scene.object.position, Eigen::Vector3d(0.4, 0, 0.2));
  EXPECT_TRUE(scene.object.orientation.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_EQ(scene.object.scale, 1.0);
  EXPECT_EQ(scene.object.density, 500.0);
  EXPECT_EQ(scene.estimate.position_error, 0.01);
  EXPECT_EQ(scene.estimate.size_error, 0.1);
  EXPECT_FALSE(scene.estimate.has_explicit_box);
  EXPECT_EQ(std::filesystem::path(scene.robot.urdf).filename(), "rm501_frh4.urdf");
  EXPECT_TRUE(std::filesystem::exists(scene.robot.urdf));
  EXPECT_EQ(std::filesystem::path(scene.robot.hand_profile).filename(), "frh4.json");
  EXPECT_EQ(scene.robot.base_position, Eigen::Vector3d::Zero());
  EXPECT_EQ(scene.physics.gravity, 9.81);
  EXPECT_EQ(scene.physics.friction, 0.5);
  EXPECT_EQ(scene.physics.time_step, 0.004);
  EXPECT_EQ(scene.physics.steps_per_control_step, 10);
  EXPECT_DOUBLE_EQ(scene.control_period(), 0.04);
  EXPECT_EQ(scene.seed, 1u);
  // The realistic tactile sensor model by default (docs/robot.md).
  EXPECT_FALSE(scene.sensor_model.ideal);
  EXPECT_EQ(scene.sensor_model.taxel_pitch, 0.0034);
  EXPECT_EQ(scene.sensor_model.position_noise, 0.0005);
  EXPECT_EQ(scene.sensor_model.orientation_noise_deg, 2.0);
  EXPECT_EQ(scene.sensor_model.activation_force, 0.05);
  EXPECT_EQ(scene.sensor_model.dropout, 0.01);
}

TEST_F(SceneTest, ReadsTheSensorModelAndKeepsItsOtherDefaults) {
  const Scene scene = parse(R"({"format": "scene", "version": 1,
    "object": {"mesh": "objects/thing.off", "position": [0.4, 0, 0.2]},
    "sensor_model": {"taxel_pitch": 0, "dropout": 0.2, "activation_force": 0.1}})");
  EXPECT_FALSE(scene.sensor_model.ideal);
  EXPECT_EQ(scene.sensor_model.taxel_pitch, 0.0);
  EXPECT_EQ(scene.sensor_model.dropout, 0.2);
  EXPECT_EQ(scene.sensor_model.activation_force, 0.1);
  EXPECT_EQ(scene.sensor_model.position_noise, 0.0005);
  const Scene ideal = parse(R"({"format": "scene", "version": 1,
    "object": {"mesh": "objects/thing.off", "position": [0.4, 0, 0.2]}, "sensor_model": {"ideal": true}})");
  EXPECT_TRUE(ideal.sensor_model.ideal);
  // Round trip.
  const Scene again = parse_scene(scene_to_json(scene).dump(), "again.json", "");
  EXPECT_EQ(again.sensor_model.dropout, 0.2);
  EXPECT_EQ(again.sensor_model.taxel_pitch, 0.0);
}

TEST_F(SceneTest, ReadsEveryField) {
  std::ofstream(folder_ / "robot.urdf") << "<robot/>";
  std::ofstream(folder_ / "hand.json") << "{}";
  const Scene scene = parse(R"({"format": "scene", "version": 1,
    "object": {"mesh": "objects/thing.off", "position": [0.3, 0.1, 0.25], "rpy": [0, 0, 1.5707963267948966],
               "scale": 2.0, "density": 800},
    "estimate": {"position_error": 0.02, "size_error": 0.2, "center": [0.3, 0.1, 0.2], "size": 0.15},
    "robot": {"urdf": "robot.urdf", "hand_profile": "hand.json", "base_position": [0.1, 0, 0], "base_yaw": 0.5},
    "physics": {"gravity": 0, "friction": 0.8, "time_step": 0.002, "steps_per_control_step": 20},
    "seed": 42})");
  const Eigen::Vector3d x_W = scene.object.orientation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((x_W - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_EQ(scene.object.scale, 2.0);
  EXPECT_EQ(scene.object.density, 800.0);
  EXPECT_TRUE(scene.estimate.has_explicit_box);
  EXPECT_EQ(scene.estimate.size, 0.15);
  EXPECT_EQ(scene.estimate.center, Eigen::Vector3d(0.3, 0.1, 0.2));
  EXPECT_EQ(scene.robot.urdf, (folder_ / "robot.urdf").string());
  EXPECT_EQ(scene.robot.base_yaw, 0.5);
  EXPECT_EQ(scene.physics.gravity, 0.0);
  EXPECT_EQ(scene.physics.steps_per_control_step, 20);
  EXPECT_DOUBLE_EQ(scene.control_period(), 0.04);
  EXPECT_EQ(scene.seed, 42u);
}

TEST_F(SceneTest, RpyFollowsTheUrdfConvention) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): roll first about fixed X.
  const Scene scene = parse(R"({"format": "scene", "version": 1,
    "object": {"mesh": "objects/thing.off", "position": [0, 0, 0], "rpy": [1.5707963267948966, 0, 1.5707963267948966]}})");
  // Rx(90) takes Y to Z, Rz(90) leaves Z; Rx takes Z to -Y, Rz(90) takes -Y to +X.
  EXPECT_NEAR((scene.object.orientation * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  EXPECT_NEAR((scene.object.orientation * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 0, 1e-12);
}

TEST_F(SceneTest, ReadsAQuaternion) {
  const Scene scene = parse(R"({"format": "scene", "version": 1,
    "object": {"mesh": "objects/thing.off", "position": [0, 0, 0], "quaternion": [0, 0, 0.7071068, 0.7071068]}})");
  EXPECT_NEAR((scene.object.orientation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-6);
  EXPECT_NEAR(scene.object.orientation.norm(), 1.0, 1e-15);
}

TEST_F(SceneTest, JsonRoundTripKeepsTheScene) {
  const Scene scene = parse(R"({"format": "scene", "version": 1,
    "object": {"mesh": "objects/thing.off", "position": [0.4, 0, 0.2], "rpy": [0.1, 0.2, 0.3], "scale": 1.5},
    "estimate": {"center": [0.4, 0, 0.2], "size": 0.1}, "seed": 7})");
  const Json json = scene_to_json(scene);
  EXPECT_EQ(json.at("format"), "scene");
  EXPECT_EQ(json.at("version"), 1);
  const Scene again = parse_scene(json.dump(), "again.json", "");
  EXPECT_EQ(again.object.mesh, scene.object.mesh);
  EXPECT_EQ(again.object.position, scene.object.position);
  EXPECT_TRUE(again.object.orientation.isApprox(scene.object.orientation, 1e-15));
  EXPECT_EQ(again.object.scale, 1.5);
  EXPECT_EQ(again.estimate.has_explicit_box, true);
  EXPECT_EQ(again.estimate.size, 0.1);
  EXPECT_EQ(again.robot.urdf, scene.robot.urdf);
  EXPECT_EQ(again.robot.hand_profile, scene.robot.hand_profile);
  EXPECT_EQ(again.physics.friction, scene.physics.friction);
  EXPECT_EQ(again.seed, 7u);
  EXPECT_EQ(format_json(scene_to_json(again)), format_json(json));
}

TEST_F(SceneTest, ReadsFromAFileRelativeToItsFolder) {
  const std::string path = (folder_ / "scene.json").string();
  std::ofstream(path) << kMinimal;
  const Scene scene = read_scene(path);
  EXPECT_EQ(scene.source, path);
  EXPECT_EQ(scene.object.mesh, (folder_ / "objects/thing.off").string());
}

TEST_F(SceneTest, RefusesBadScenes) {
  const std::string head = R"({"format": "scene", "version": 1, )";
  const std::string object = R"("object": {"mesh": "objects/thing.off", "position": [0.4, 0, 0.2]})";
  expect_error(R"({"format": "faces", "version": 1})", "format");
  expect_error(R"({"format": "scene", "version": 9, )" + object + "}", "version");
  expect_error(head + R"("object": {"position": [0, 0, 0]}})", "/object.*mesh");
  expect_error(head + R"("object": {"mesh": "objects/thing.off"}})", "/object.*position");
  expect_error(head + R"("object": {"mesh": "objects/none.off", "position": [0, 0, 0]}})",
               "/object/mesh.*file not found");
  expect_error(head + R"("object": {"mesh": "objects/thing.off", "positon": [0, 0, 0]}})",
               "unknown field \"positon\"");
  expect_error(head + object + R"(, "physiks": {}})", "unknown field \"physiks\"");
  expect_error(head + R"("object": {"mesh": "objects/thing.off", "position": [0, 0]}})", "/object/position");
  expect_error(head + R"("object": {"mesh": "objects/thing.off", "position": [0, 0, 0], "rpy": [0, 0, 0],
               "quaternion": [0, 0, 0, 1]}})", "not both");
  expect_error(head + R"("object": {"mesh": "objects/thing.off", "position": [0, 0, 0], "quaternion": [0, 0, 0, 2]}})",
               "/object/quaternion.*unit");
  expect_error(head + R"("object": {"mesh": "objects/thing.off", "position": [0, 0, 0], "scale": -1}})",
               "/object/scale.*got -1");
  expect_error(head + object + R"(, "estimate": {"size": 0.1}})", "/estimate.*together");
  expect_error(head + object + R"(, "estimate": {"size_error": 1.5}})", "/estimate/size_error");
  expect_error(head + object + R"(, "physics": {"friction": -0.5}})", "/physics/friction");
  expect_error(head + object + R"(, "physics": {"time_step": 0}})", "/physics/time_step");
  expect_error(head + object + R"(, "physics": {"steps_per_control_step": 0}})", "/physics/steps_per_control_step");
  expect_error(head + object + R"(, "physics": {"steps_per_control_step": 2.5}})", "/physics/steps_per_control_step");
  expect_error(head + object + R"(, "robot": {"urdf": "missing.urdf"}})", "/robot/urdf.*file not found");
  expect_error(head + object + R"(, "seed": -3})", "/seed");
  expect_error(head + object + R"(, "sensor_model": {"noise": 0.1}})", "unknown field \"noise\"");
  expect_error(head + object + R"(, "sensor_model": {"dropout": 1.5}})", "/sensor_model/dropout");
  expect_error(head + object + R"(, "sensor_model": {"position_noise": -0.001}})", "/sensor_model/position_noise");
  expect_error(head + object + R"(, "sensor_model": {"ideal": 1}})", "/sensor_model/ideal");
  expect_error(head + object + R"(, "seed": "one"})", "/seed");
}

TEST_F(SceneTest, DataDirectoryHoldsTheBundledRobot) {
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(data_directory()) / "robots" / "rm501_frh4.urdf"));
}

}  // namespace
}  // namespace tg

namespace tg {
namespace {

// The mesh-frame to world map p_W = R (s p_M) + t, the same for a mesh and a
// cloud: a cloud sampled on a mesh and posed lies on the posed mesh.
TEST(ObjectPose, CloudAndMeshArePosedAlike) {
  SceneObject object;
  object.position = Eigen::Vector3d(0.4, -0.1, 0.2);
  object.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()));
  object.scale = 2.0;
  TriangleMesh mesh_M;
  mesh_M.vertices = {{0.01, 0.0, 0.0}, {0.0, 0.02, 0.0}, {0.0, 0.0, 0.03}};
  mesh_M.triangles = {{0, 1, 2}};
  OrientedCloud cloud_M;
  cloud_M.positions = mesh_M.vertices;
  cloud_M.normals = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};

  const TriangleMesh mesh_W = posed_object_mesh(mesh_M, object);
  const OrientedCloud cloud_W = posed_object_cloud(cloud_M, object);
  ASSERT_EQ(cloud_W.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR((cloud_W.positions[i] - mesh_W.vertices[i]).norm(), 0.0, 1e-15);
  // Worked by hand: (0.01, 0, 0) scaled to (0.02, 0, 0), turned 90 deg about z
  // to (0, 0.02, 0), moved by t.
  EXPECT_NEAR((cloud_W.positions[0] - Eigen::Vector3d(0.4, -0.08, 0.2)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((cloud_W.normals[0] - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-15);  // rotated, not scaled
  EXPECT_NEAR((cloud_W.normals[1] + Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((cloud_W.normals[2] - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace tg
