#include "hand/hand_profile.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <string>

#include "core/error.h"
#include "core/json_io.h"
#include "support/data_path.h"
#include "support/temp_folder.h"

namespace tg {
namespace {

std::string bundled_profile() { return testing::data_path("hands/frh4.json"); }

class HandProfileTest : public ::testing::Test {
 protected:
  // The bundled profile with `edit` applied, written to the test folder.
  std::string write_edited(const std::function<void(Json&)>& edit) {
    Json json = JsonDocument::read(bundled_profile(), "hand-profile", 1).json();
    edit(json);
    const std::string path = (folder_ / "hand.json").string();
    std::ofstream(path) << json.dump(2);
    return path;
  }

  void expect_error(const std::function<void(Json&)>& edit, const std::string& pattern) {
    const std::string path = write_edited(edit);
    try {
      read_hand_profile(path);
      ADD_FAILURE() << "no error, expected " << pattern;
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("hand.json"), std::string::npos) << message;
      EXPECT_TRUE(std::regex_search(message, std::regex(pattern))) << message << " !~ " << pattern;
    }
  }

  const tg::testing::TempFolder temp_;
  const std::filesystem::path folder_{temp_.path()};
};

TEST_F(HandProfileTest, ReadsTheBundledProfile) {
  const HandProfile profile = read_hand_profile(bundled_profile());
  EXPECT_EQ(profile.name, "FRH-4");
  EXPECT_TRUE(std::filesystem::exists(profile.urdf)) << profile.urdf;
  EXPECT_EQ(std::filesystem::path(profile.urdf).filename(), "rm501_frh4.urdf");
  EXPECT_EQ(profile.tcp_link, "tcp");
  ASSERT_EQ(profile.sensors.size(), 6u);
  ASSERT_EQ(profile.control_points.size(), 6u);
  ASSERT_EQ(profile.fingers.size(), 5u);
  for (int s = 0; s < kSensorCount; ++s) {
    const SensorArea* area = profile.find_sensor(static_cast<Sensor>(s));
    ASSERT_NE(area, nullptr);
    EXPECT_NEAR(area->pad_normal.norm(), 1.0, 1e-12);
  }
  EXPECT_EQ(profile.find_sensor(Sensor::palm)->link, "palm");
  ASSERT_NE(profile.find_control_point("tcp"), nullptr);
  EXPECT_EQ(profile.find_control_point("tcp")->link, "tcp");
  EXPECT_EQ(profile.find_control_point("elbow"), nullptr);
  // 9 DoF in the hand: thumb 3, index 2, middle 2, ring 1, pinkie 1.
  std::size_t hand_joints = 0;
  for (const FingerJoints& finger : profile.fingers) hand_joints += finger.joints.size();
  EXPECT_EQ(hand_joints, 9u);
  EXPECT_EQ(profile.find_finger(Sensor::thumb)->joints.size(), 3u);
  EXPECT_EQ(profile.find_finger(Sensor::palm), nullptr);
  EXPECT_DOUBLE_EQ(profile.filters.d_max, 0.10);
  EXPECT_DOUBLE_EQ(profile.filters.phi_max, 0.35);
  EXPECT_DOUBLE_EQ(profile.geometry.finger_spacing, 0.022);
  EXPECT_EQ(profile.initial_configuration.size(), 15u);
}

TEST_F(HandProfileTest, FiltersAndGeometryDefaultWhenAbsent) {
  const HandProfile profile = read_hand_profile(write_edited([](Json& json) {
    json.erase("filters");
    json.erase("geometry");
    json.erase("palm_normal_in_tcp");
    json.erase("initial_configuration");
  }));
  const GraspFilterParameters defaults;
  EXPECT_EQ(profile.filters.a_min, defaults.a_min);
  EXPECT_EQ(profile.filters.d_max, defaults.d_max);
  EXPECT_EQ(profile.geometry.approach_distance, GraspGeometryParameters().approach_distance);
  EXPECT_EQ(profile.palm_normal_in_tcp, Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(profile.initial_configuration.empty());
}

TEST_F(HandProfileTest, ResolvesTheUrdfAgainstTheProfileFolder) {
  const HandProfile profile =
      read_hand_profile(write_edited([](Json& json) { json["urdf"] = "robots/x.urdf"; }));
  EXPECT_EQ(profile.urdf, (folder_ / "robots/x.urdf").string());
}

TEST_F(HandProfileTest, NormalisesNearlyUnitNormals) {
  const HandProfile profile = read_hand_profile(
      write_edited([](Json& json) { json["sensors"][5]["pad_normal"] = {0.0, 0.0, 1.0005}; }));
  EXPECT_NEAR(profile.find_sensor(Sensor::palm)->pad_normal.norm(), 1.0, 1e-12);
}

TEST_F(HandProfileTest, RefusesBadDocuments) {
  expect_error([](Json& json) { json["format"] = "scene"; }, "format");
  expect_error([](Json& json) { json["version"] = 2; }, "version");
  expect_error([](Json& json) { json["filtres"] = Json::object(); }, "unknown field \"filtres\"");
  expect_error([](Json& json) { json["filters"]["dmax"] = 0.1; }, "/filters.*unknown field \"dmax\"");
  expect_error([](Json& json) { json["sensors"].erase(json["sensors"].begin()); }, "/sensors.*six sensors");
  expect_error([](Json& json) { json["sensors"][1]["sensor"] = "thumb"; }, "/sensors/1/sensor.*twice");
  expect_error([](Json& json) { json["sensors"][1]["sensor"] = "elbow"; }, "unknown sensor \"elbow\"");
  expect_error([](Json& json) { json["sensors"][0]["pad_normal"] = {0.0, 0.0, 2.0}; },
               "/sensors/0/pad_normal.*unit vector");
  expect_error([](Json& json) { json["control_points"][5]["name"] = "palm"; }, "unknown control point");
  expect_error([](Json& json) { json["control_points"].erase(5); }, "six control points");
  expect_error([](Json& json) { json["fingers"][1]["open_angles"] = {0.1}; },
               "/fingers/1/open_angles.*one angle per joint");
  expect_error([](Json& json) { json["fingers"][2]["joints"][0] = "index_mcp"; }, "two fingers");
  expect_error([](Json& json) { json["fingers"][0]["finger"] = "palm"; }, "not a finger");
  expect_error([](Json& json) { json["filters"]["d_max"] = 0.005; }, "d_max .* must exceed d_min");
  expect_error([](Json& json) { json["filters"]["a_min"] = -1.0; }, "/filters/a_min.*> 0");
  expect_error([](Json& json) { json["filters"]["phi_max"] = 2.0; }, "/filters/phi_max.*pi/2");
  expect_error([](Json& json) { json["geometry"]["finger_spacing"] = 0.0; }, "/geometry/finger_spacing");
  expect_error([](Json& json) { json.erase("tcp_link"); }, "tcp_link");
  expect_error([](Json& json) { json["initial_configuration"]["waist"] = "zero"; }, "/initial_configuration/waist");
}

TEST_F(HandProfileTest, DefaultPathIsTheBundledProfile) {
  EXPECT_EQ(std::filesystem::path(default_hand_profile_path()).filename(), "frh4.json");
  EXPECT_TRUE(std::filesystem::exists(default_hand_profile_path()));
}

}  // namespace
}  // namespace tg
