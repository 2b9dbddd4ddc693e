#pragma once
// The reconfiguration observer (paper Sec. IV-A): potential-field motion of
// a hand on an arm runs into structural minima, where the field still pulls
// but the robot no longer moves. The observer watches the measured TCP speed
// and the mean speed of the fingertip RCPs once per control step:
//   - both below their thresholds for stall_steps control steps in a row is
//     a stall, answered by a small reconfiguration: for inversion_steps
//     control steps the attractive sources repel;
//   - a stall within escape_distance of the previous stall's TCP position
//     means the small reconfiguration before it did not free the robot;
//     after small_before_large such ineffective ones in a row the answer is a
//     large reconfiguration: large_steps control steps driving the robot
//     back to its initial configuration.
// After every reconfiguration the observer waits settle_steps before it
// looks again, so the robot can pick up speed.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace tg {

struct ReconfigurationOptions {
  // TCP speed below which the robot may be stuck (m/s).
  double tcp_speed_min = 0.005;
  // Mean fingertip RCP speed below which the robot may be stuck (m/s).
  double rcp_speed_min = 0.005;
  // Control steps in a row below both thresholds that make a stall.
  int stall_steps = 5;
  // Control steps of a small reconfiguration (attractive sources inverted).
  int inversion_steps = 15;
  // A stall this close to the previous one's TCP position (m) counts the
  // small reconfiguration in between as ineffective.
  double escape_distance = 0.03;
  // Ineffective small reconfigurations in a row before a large one.
  int small_before_large = 3;
  // Control steps of a large reconfiguration (back to the initial configuration).
  int large_steps = 60;
  // Control steps after the start and after each reconfiguration before the
  // observer looks for a stall again.
  int settle_steps = 10;

  // Throws InputError naming the bad field.
  void check() const;
};

class OptionList;
// The one declaration of the options above (explorer_options.cpp).
void declare_options(OptionList& list, ReconfigurationOptions& options);

enum class ReconfigurationKind : std::uint8_t { small = 0, large = 1 };
// "small", "large".
const char* reconfiguration_name(ReconfigurationKind kind);

// What the controller does in a control step.
enum class ControlMode : std::uint8_t { explore, small_reconfiguration, large_reconfiguration };

struct ReconfigurationEvent {
  ReconfigurationKind kind = ReconfigurationKind::small;
  std::uint32_t step = 0;                  // control step at which it started
  Eigen::Vector3d p_tcp_W = Eigen::Vector3d::Zero();  // TCP position at the stall
  double tcp_speed = 0.0;                  // measured speeds at the stall (m/s)
  double mean_rcp_speed = 0.0;
  // The stall lies within escape_distance of the previous one: the small
  // reconfiguration in between did not free the robot.
  bool repeated = false;
  // Attractive sources the explorer deleted at this stall as unreachable
  // from the trap (ExplorerOptions::trap_deletions_*).
  std::size_t sources_deleted = 0;
};

class ReconfigurationObserver {
 public:
  explicit ReconfigurationObserver(const ReconfigurationOptions& options);

  // Takes the speeds measured over control step `step` (steps in increasing
  // order) and returns the mode of the next control step.
  ControlMode update(std::uint32_t step, double tcp_speed, double mean_rcp_speed, const Eigen::Vector3d& p_tcp_W);

  ControlMode mode() const { return mode_; }
  const std::vector<ReconfigurationEvent>& events() const { return events_; }
  // The latest event, for the caller to note what it did about it.
  ReconfigurationEvent& last_event() { return events_.back(); }
  std::size_t count(ReconfigurationKind kind) const;

 private:
  ReconfigurationOptions options_;
  ControlMode mode_ = ControlMode::explore;
  int remaining_ = 0;          // steps left in the current reconfiguration
  int settle_ = 0;             // steps left before watching again
  int slow_steps_ = 0;         // consecutive slow control steps
  int ineffective_smalls_ = 0;
  bool has_last_stall_ = false;
  Eigen::Vector3d last_stall_W_ = Eigen::Vector3d::Zero();
  std::vector<ReconfigurationEvent> events_;
};

}  // namespace tg
