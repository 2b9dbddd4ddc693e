#include "sim/pose_recorder.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"
#include "core/tool.h"
#include "sim/simulation.h"

namespace tg {

namespace {

constexpr const char* kFormat = "poses";
constexpr int kVersion = 1;

Json pose_json(const Eigen::Isometry3d& X) {
  Json pose = Json::array();
  append_display_pose(pose, X);
  return pose;
}

Eigen::Isometry3d pose_from(const JsonView& view) {
  const std::vector<double> v = view.numbers();
  if (v.size() != 7) view.fail("expected a pose [x, y, z, qx, qy, qz, qw]");
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (std::abs(q.norm() - 1.0) > 1e-4) view.fail("the quaternion is not of unit length");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X;
}

Json frame_json(const PoseFrame& frame) {
  Json links = Json::array();
  for (const Eigen::Isometry3d& X : frame.X_WL) links.push_back(pose_json(X));
  return Json{{"step", frame.step}, {"time", display_rounded(frame.time)}, {"object", pose_json(frame.X_WO)}, {"links", links}};
}

}  // namespace

// 1e-6 m is far below a pixel of any view, and keeps a 2000-step run's file
// small (a full double needs 17 digits); + 0.0 turns -0.0 into 0.
double display_rounded(double value) { return std::round(value * 1e6) / 1e6 + 0.0; }

void append_display_pose(Json& flat, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d p = X.translation();
  for (double c : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) flat.push_back(display_rounded(c));
}

void PoseRecordingOptions::check() const {
  require_input(every >= 1, "option --poses-every", "must be >= 1, got " + std::to_string(every));
}

void add_pose_recording_options(Tool& tool, PoseRecordingOptions& options) {
  // Not parameters: the recording changes none of the tool's outputs, so it
  // stays out of the options they record.
  tool.not_a_parameter(
      tool.app()
          .add_option("--poses", options.path,
                      "write the link and object poses over time here (JSON, docs/formats/poses.md; for view-run)")
          ->type_name("POSES.json"));
  tool.not_a_parameter(
      tool.app().add_option("--poses-every", options.every, "control steps between the frames of --poses"));
}

PoseRecorder::PoseRecorder(const RobotModel& robot, const std::string& tool, int every) {
  require_input(every >= 1, "pose recording", "every must be at least 1");
  recording_.tool = tool;
  recording_.every = every;
  for (const RobotLink& link : robot.links()) recording_.links.push_back(link.name);
}

void PoseRecorder::observe(const Simulation& simulation) {
  PoseFrame frame{simulation.control_step_index(), simulation.time(), simulation.object_pose_W(),
                  simulation.link_poses_W()};
  const bool new_segment = recording_.segments.empty() || frame.step <= previous_step_;
  if (new_segment) {
    if (last_unkept_) recording_.segments.back().frames.push_back(*last_unkept_);
    recording_.segments.emplace_back();
  }
  previous_step_ = frame.step;
  if (new_segment || frame.step % recording_.every == 0) {
    recording_.segments.back().frames.push_back(std::move(frame));
    last_unkept_.reset();
  } else {
    last_unkept_ = std::move(frame);
  }
}

PoseRecording PoseRecorder::recording() const {
  PoseRecording out = recording_;
  if (last_unkept_) out.segments.back().frames.push_back(*last_unkept_);
  return out;
}

Json poses_to_json(const PoseRecording& recording) {
  Json document = make_document(kFormat, kVersion);
  document["tool"] = recording.tool;
  document["every"] = recording.every;
  document["links"] = recording.links;
  Json segments = Json::array();
  for (const PoseSegment& segment : recording.segments) {
    Json frames = Json::array();
    for (const PoseFrame& frame : segment.frames) frames.push_back(frame_json(frame));
    segments.push_back(Json{{"frames", frames}});
  }
  document["segments"] = segments;
  return document;
}

void write_poses(const std::string& path, const PoseRecording& recording) {
  // Compact, one frame per line: pretty-printing would put every number on a
  // line of its own and triple the size.
  Json header = poses_to_json(recording);
  header.erase("segments");
  std::string text = header.dump();
  text.pop_back();  // the closing brace
  text += ",\"segments\":[";
  for (std::size_t s = 0; s < recording.segments.size(); ++s) {
    text += s == 0 ? "\n{\"frames\":[" : ",\n{\"frames\":[";
    const std::vector<PoseFrame>& frames = recording.segments[s].frames;
    for (std::size_t f = 0; f < frames.size(); ++f) text += (f == 0 ? "\n" : ",\n") + frame_json(frames[f]).dump();
    text += "\n]}";
  }
  text += "\n]}\n";
  write_file_atomically(path, text);
}

PoseRecording read_poses(const std::string& path) {
  const JsonDocument document = JsonDocument::read(path, kFormat, kVersion);
  const JsonView root = document.root();
  PoseRecording recording;
  recording.tool = root.at("tool").string();
  recording.every = static_cast<int>(root.at("every").integer());
  if (recording.every < 1) root.at("every").fail("must be at least 1");
  for (const JsonView& name : root.at("links").elements()) recording.links.push_back(name.string());
  for (const JsonView& segment_view : root.at("segments").elements()) {
    PoseSegment segment;
    for (const JsonView& frame_view : segment_view.at("frames").elements()) {
      PoseFrame frame;
      frame.step = static_cast<long>(frame_view.at("step").integer());
      frame.time = frame_view.at("time").number();
      if (!segment.frames.empty() && frame.step <= segment.frames.back().step)
        frame_view.at("step").fail("steps must increase within a segment");
      frame.X_WO = pose_from(frame_view.at("object"));
      const std::vector<JsonView> links = frame_view.at("links").elements();
      if (links.size() != recording.links.size())
        frame_view.at("links").fail("has " + std::to_string(links.size()) + " poses for " +
                                    std::to_string(recording.links.size()) + " links");
      for (const JsonView& link : links) frame.X_WL.push_back(pose_from(link));
      segment.frames.push_back(std::move(frame));
    }
    recording.segments.push_back(std::move(segment));
  }
  return recording;
}

}  // namespace tg
