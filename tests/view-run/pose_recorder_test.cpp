// The pose recorder (lib/sim/pose_recorder.h): which frames it keeps, its
// segments, and the poses document's round trip and refusals.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/file_io.h"
#include "scene/scene.h"
#include "sim/pose_recorder.h"
#include "sim/simulation.h"
#include "support/bundled_robot.h"

namespace tg {
namespace {

using testing::bundled_robot;
using testing::data_path;

std::string temp_path(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(TOUCHGRASP_BINARY_DIR) / "tests" / "pose_recorder_test.work";
  std::filesystem::create_directories(folder);
  return (folder / name).string();
}

// Steps a fresh simulation of the sphere scene `steps` control steps with the
// TCP moving, observing each step.
void record(PoseRecorder& recorder, int steps) {
  Simulation sim(read_scene(data_path("scenes/sphere.json")), bundled_robot(), SimulationOptions{});
  ControlCommand command;
  command.rcp_velocity_W[static_cast<int>(Rcp::tcp)] = Eigen::Vector3d(0.0, 0.0, 0.05);
  for (int s = 0; s < steps; ++s) {
    sim.step_control(command);
    recorder.observe(sim);
  }
}

TEST(PoseRecorder, KeepsTheFirstStepEveryMultipleAndTheLast) {
  PoseRecorder recorder(bundled_robot(), "test", 5);
  record(recorder, 12);
  const PoseRecording recording = recorder.recording();
  ASSERT_EQ(recording.segments.size(), 1u);
  std::vector<long> steps;
  for (const PoseFrame& frame : recording.segments[0].frames) steps.push_back(frame.step);
  EXPECT_EQ(steps, (std::vector<long>{1, 5, 10, 12}));
  EXPECT_EQ(recording.links.size(), bundled_robot().links().size());
  for (const PoseFrame& frame : recording.segments[0].frames) EXPECT_EQ(frame.X_WL.size(), bundled_robot().links().size());
  // The TCP moved up: the last frame's palm is higher than the first's.
  const int palm = bundled_robot().palm_link();
  EXPECT_GT(recording.segments[0].frames.back().X_WL[palm].translation().z(),
            recording.segments[0].frames.front().X_WL[palm].translation().z() + 1e-3);
}

TEST(PoseRecorder, ANewSimulationStartsANewSegment) {
  PoseRecorder recorder(bundled_robot(), "execute-grasp", 4);
  record(recorder, 6);
  record(recorder, 3);
  const PoseRecording recording = recorder.recording();
  ASSERT_EQ(recording.segments.size(), 2u);
  EXPECT_EQ(recording.segments[0].frames.back().step, 6);   // the first segment's last step was kept
  EXPECT_EQ(recording.segments[1].frames.front().step, 1);
  EXPECT_EQ(recording.segments[1].frames.back().step, 3);
}

TEST(PoseRecorder, WritesAndReadsBackWithinTheRounding) {
  PoseRecorder recorder(bundled_robot(), "simulate-explore", 3);
  record(recorder, 7);
  const PoseRecording written = recorder.recording();
  const std::string path = temp_path("round-trip.poses.json");
  write_poses(path, written);
  const PoseRecording read = read_poses(path);
  EXPECT_EQ(read.tool, "simulate-explore");
  EXPECT_EQ(read.every, 3);
  EXPECT_EQ(read.links, written.links);
  ASSERT_EQ(read.segments.size(), 1u);
  ASSERT_EQ(read.segments[0].frames.size(), written.segments[0].frames.size());
  for (std::size_t f = 0; f < read.segments[0].frames.size(); ++f) {
    const PoseFrame &a = written.segments[0].frames[f], &b = read.segments[0].frames[f];
    EXPECT_EQ(a.step, b.step);
    for (std::size_t l = 0; l < a.X_WL.size(); ++l) {
      EXPECT_LT((a.X_WL[l].translation() - b.X_WL[l].translation()).norm(), 2e-6);
      EXPECT_LT((a.X_WL[l].linear() - b.X_WL[l].linear()).norm(), 1e-5);
    }
  }
}

TEST(PoseRecorder, ReaderRefusesAFrameWithTheWrongLinkCount) {
  const std::string path = temp_path("short-frame.poses.json");
  write_file_atomically(path,
                        "{\"format\":\"poses\",\"version\":1,\"tool\":\"t\",\"every\":1,\"links\":[\"a\",\"b\"],"
                        "\"segments\":[{\"frames\":[{\"step\":1,\"time\":0.04,\"object\":[0,0,0,0,0,0,1],"
                        "\"links\":[[0,0,0,0,0,0,1]]}]}]}\n");
  try {
    read_poses(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("short-frame.poses.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1 poses for 2 links"), std::string::npos) << e.what();
  }
}

TEST(PoseRecorder, RefusesEveryBelowOne) {
  EXPECT_THROW(PoseRecorder(bundled_robot(), "t", 0), InputError);
  PoseRecordingOptions options;
  options.every = 0;
  EXPECT_THROW(options.check(), InputError);
}

}  // namespace
}  // namespace tg
