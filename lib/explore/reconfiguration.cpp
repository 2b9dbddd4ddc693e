#include "explore/reconfiguration.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/option_list.h"

namespace tg {

const char* reconfiguration_name(ReconfigurationKind kind) {
  return kind == ReconfigurationKind::small ? "small" : "large";
}

void ReconfigurationOptions::check() const { check_declared(*this, "reconfiguration options"); }

ReconfigurationObserver::ReconfigurationObserver(const ReconfigurationOptions& options)
    : options_(options), settle_(options.settle_steps) {
  options_.check();
}

std::size_t ReconfigurationObserver::count(ReconfigurationKind kind) const {
  std::size_t n = 0;
  for (const ReconfigurationEvent& e : events_) n += e.kind == kind ? 1 : 0;
  return n;
}

ControlMode ReconfigurationObserver::update(std::uint32_t step, double tcp_speed, double mean_rcp_speed,
                                            const Eigen::Vector3d& p_tcp_W) {
  if (mode_ != ControlMode::explore) {
    if (--remaining_ > 0) return mode_;
    mode_ = ControlMode::explore;
    settle_ = options_.settle_steps;
    slow_steps_ = 0;
    return mode_;
  }
  if (settle_ > 0) {
    --settle_;
    return mode_;
  }
  const bool slow = tcp_speed < options_.tcp_speed_min && mean_rcp_speed < options_.rcp_speed_min;
  slow_steps_ = slow ? slow_steps_ + 1 : 0;
  if (slow_steps_ < options_.stall_steps) return mode_;

  // A stall. Did the small reconfiguration before it free the robot?
  const bool same_place = has_last_stall_ && (p_tcp_W - last_stall_W_).norm() < options_.escape_distance;
  ineffective_smalls_ = same_place ? ineffective_smalls_ + 1 : 0;
  has_last_stall_ = true;
  last_stall_W_ = p_tcp_W;
  slow_steps_ = 0;

  ReconfigurationEvent event;
  event.step = step;
  event.p_tcp_W = p_tcp_W;
  event.tcp_speed = tcp_speed;
  event.mean_rcp_speed = mean_rcp_speed;
  event.repeated = same_place;
  if (ineffective_smalls_ >= options_.small_before_large) {
    event.kind = ReconfigurationKind::large;
    mode_ = ControlMode::large_reconfiguration;
    remaining_ = options_.large_steps;
    ineffective_smalls_ = 0;
    // The initial configuration is a fresh start: its first stall compares with nothing.
    has_last_stall_ = false;
  } else {
    event.kind = ReconfigurationKind::small;
    mode_ = ControlMode::small_reconfiguration;
    remaining_ = options_.inversion_steps;
  }
  events_.push_back(event);
  return mode_;
}

}  // namespace tg
