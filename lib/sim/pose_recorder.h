#pragma once
// Link poses over time, for watching a run afterwards (view-run): every
// `every` control steps, the world pose of each robot link and of the object,
// with the step index and the simulated time. Written as the `poses` document
// (docs/formats/poses.md) by simulate-explore and execute-grasp (--poses).

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "robot/robot_model.h"

namespace tg {

class Simulation;
class Tool;

struct PoseRecordingOptions {
  std::string path;      // where to write the poses document; empty: no recording
  int every = 5;         // control steps between frames
  void check() const;    // InputError for every < 1
};

// --poses FILE and --poses-every N, the same on every tool that records
// (neither is a parameter: Tool::not_a_parameter).
void add_pose_recording_options(Tool& tool, PoseRecordingOptions& options);

struct PoseFrame {
  long step = 0;                           // control steps done
  double time = 0.0;                       // simulated s
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  // object mesh frame
  std::vector<Eigen::Isometry3d> X_WL;     // RobotModel::links() order
};

// One simulation's frames: the exploration, or one simulated execution attempt.
struct PoseSegment {
  std::vector<PoseFrame> frames;           // increasing step
};

struct PoseRecording {
  std::string tool;                        // which tool recorded it
  int every = 5;
  std::vector<std::string> links;          // link names, RobotModel::links() order
  std::vector<PoseSegment> segments;
};

class PoseRecorder {
 public:
  PoseRecorder(const RobotModel& robot, const std::string& tool, int every);
  // Call after every control step. A frame is kept at the first step of a
  // segment, at every multiple of `every`, and at the segment's last step. A
  // step index not above the previous one starts a new segment: a new
  // simulation, i.e. the next simulated execution attempt.
  void observe(const Simulation& simulation);
  // The frames so far, the last observed step included.
  PoseRecording recording() const;

 private:
  PoseRecording recording_;
  std::optional<PoseFrame> last_unkept_;   // the latest observed frame when it was not kept
  long previous_step_ = -1;
};

// A coordinate or quaternion component as the poses document and the viewer
// store it: rounded to 1e-6.
double display_rounded(double value);
// Appends [x, y, z, qx, qy, qz, qw] of X, display_rounded.
void append_display_pose(Json& flat, const Eigen::Isometry3d& X);

// Positions rounded to 1e-6 m and quaternion components to 1e-6 (a display
// format, not a state to resume from). Each pose is [x, y, z, qx, qy, qz, qw].
Json poses_to_json(const PoseRecording& recording);
// Compact JSON (one frame per line), written atomically.
void write_poses(const std::string& path, const PoseRecording& recording);
// InputError naming the file for a bad document (wrong format, a frame whose
// link count differs from `links`, a non-unit quaternion, decreasing steps).
PoseRecording read_poses(const std::string& path);

}  // namespace tg
