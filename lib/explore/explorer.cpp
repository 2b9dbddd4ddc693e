#include "explore/explorer.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/option_list.h"
#include "core/stopwatch.h"
#include "explore/sensor_normal.h"

namespace tg {

namespace {

Json per_origin(const std::array<std::size_t, kSourceOriginCount>& counts) {
  Json j = Json::object();
  for (int o = 0; o < kSourceOriginCount; ++o) j[source_origin_name(static_cast<SourceOrigin>(o))] = counts[o];
  return j;
}

Json per_sensor(const std::array<std::size_t, kSensorCount>& counts) {
  Json j = Json::object();
  for (int s = 0; s < kSensorCount; ++s) j[sensor_name(static_cast<Sensor>(s))] = counts[s];
  return j;
}

}  // namespace

std::array<std::optional<TactileContact>, kSensorCount> representative_contacts(
    const std::vector<TactileContact>& contacts) {
  std::array<long, kSensorCount> last_step{};
  last_step.fill(-1);
  for (const TactileContact& c : contacts) {
    long& step = last_step[static_cast<std::size_t>(c.sensor)];
    step = std::max(step, c.physics_step);
  }
  std::array<std::optional<TactileContact>, kSensorCount> chosen{};
  std::array<double, kSensorCount> best{};
  best.fill(std::numeric_limits<double>::infinity());
  for (const TactileContact& c : contacts) {
    const auto s = static_cast<std::size_t>(c.sensor);
    if (c.physics_step != last_step[s]) continue;
    double sum = 0.0;
    for (const TactileContact& other : contacts) {
      if (other.sensor == c.sensor && other.physics_step == c.physics_step) sum += (other.p_W - c.p_W).norm();
    }
    if (sum < best[s]) {
      best[s] = sum;
      chosen[s] = c;
    }
  }
  return chosen;
}

const char* normal_source_name(NormalSource source) {
  return source == NormalSource::surface ? "surface" : "pad";
}

std::optional<NormalSource> normal_source_from_name(const std::string& name) {
  if (name == "surface") return NormalSource::surface;
  if (name == "pad") return NormalSource::pad;
  return std::nullopt;
}

const char* exploration_status_name(ExplorationStatus status) {
  return status == ExplorationStatus::completed ? "completed" : "unreachable";
}

SimulationOptions ExplorerOptions::exploration_simulation_options() {
  SimulationOptions options;
  options.max_contacts_per_geom_pair = 8;
  return options;
}

void ExplorerOptions::check() const {
  check_declared(*this, "explorer options");
  require_input(max_steps == 0 || max_steps >= steps, "explorer options",
                "option --max-steps: must be 0 (no adaptive budget) or at least --steps (" + std::to_string(steps) +
                    "), is " + std::to_string(max_steps));
}

Json ExplorerOptions::to_json() const { return declared_to_json(*this); }

namespace {

// The explorer's state over one run.
class Explorer {
 public:
  Explorer(const Scene& scene, const RobotModel& robot, const TriangleMesh& object_mesh_M,
           const ObjectEstimate& estimate, const ExplorerOptions& options)
      : options_(options),
        estimate_(estimate),
        sim_(scene, robot, object_mesh_M, options.simulation),
        field_(options.field, options.placement, options.triangulation),
        recorder_(options.contacts),
        observer_(options.reconfiguration) {
    field_.seed_estimate(estimate);
  }

  ExplorationResult run(const ExplorationProgress& progress, const CloudTest& enough) {
    ExplorationResult result;
    result.estimate = estimate_;
    const Stopwatch clock;
    int steps_without_progress = 0;
    const bool adaptive = enough && options_.max_steps > options_.steps;
    const int limit = adaptive ? options_.max_steps : options_.steps;
    for (int step = 1; step <= limit; ++step) {
      const std::size_t deleted_before = deleted_attractive();
      control_step(static_cast<std::uint32_t>(step), result);
      result.steps_done = static_cast<std::uint32_t>(step);
      result.max_live_attractive =
          std::max(result.max_live_attractive, field_.field().live_count(SourceKind::attractive));
      result.max_live_repulsive = std::max(result.max_live_repulsive, field_.field().live_count(SourceKind::repulsive));

      const bool made_progress = recorder_.size() > 0 || deleted_attractive() > deleted_before;
      steps_without_progress = made_progress ? 0 : steps_without_progress + 1;
      const bool out_of_reach = recorder_.size() == 0 && steps_without_progress >= options_.unreachable_budget;
      if (adaptive && step == options_.steps) result.cloud_at_steps = recorder_.cloud();
      bool last = step == limit;
      if (adaptive && !last && !out_of_reach && step >= options_.steps &&
          (step - options_.steps) % options_.check_interval == 0) {
        const CloudVerdict verdict = enough(recorder_.cloud());
        result.budget_checks.push_back({static_cast<std::uint32_t>(step), verdict.count, verdict.enough});
        last = verdict.enough;
      }
      if (step % options_.log_interval == 0 || last || out_of_reach) result.intervals.push_back(counts(step));
      if (progress) progress(counts(step), sim_);
      if (out_of_reach) {
        result.status = ExplorationStatus::unreachable;
        result.message = "object out of reach: no contact and no attractive source reached for " +
                         std::to_string(options_.unreachable_budget) + " control steps (stopped at step " +
                         std::to_string(step) + " of " + std::to_string(limit) + ")";
        break;
      }
      if (last) break;
    }
    if (options_.steps == 0) result.intervals.push_back(counts(0));
    result.cloud = recorder_.cloud();
    // A run that did not go past `steps` (no adaptive budget, enough at the
    // first look, or out of reach before it) has one cloud.
    if (result.steps_done <= static_cast<std::uint32_t>(options_.steps)) result.cloud_at_steps = result.cloud;
    result.reconfigurations = observer_.events();
    result.simulated_time = sim_.time();
    result.physics_recoveries = sim_.recoveries();
    result.wall_time = clock.seconds();
    return result;
  }

 private:
  std::size_t deleted_attractive() const {
    const PotentialField& f = field_.field();
    return f.deleted_count(SourceOrigin::estimate) + f.deleted_count(SourceOrigin::gap) +
           f.deleted_count(SourceOrigin::isolated);
  }

  ExplorationCounts counts(int step) const {
    ExplorationCounts c;
    c.step = static_cast<std::uint32_t>(step);
    c.contacts = recorder_.size();
    c.sensed = recorder_.sensed_count();
    c.contacts_per_sensor = contacts_per_sensor_;
    const PotentialField& f = field_.field();
    for (int o = 0; o < kSourceOriginCount; ++o) {
      const auto origin = static_cast<SourceOrigin>(o);
      c.live[o] = f.live_count(origin);
      c.added[o] = f.added_count(origin);
      c.deleted[o] = f.deleted_count(origin);
    }
    c.small_reconfigurations = observer_.count(ReconfigurationKind::small);
    c.large_reconfigurations = observer_.count(ReconfigurationKind::large);
    return c;
  }

  void control_step(std::uint32_t step, ExplorationResult& result) {
    std::array<Eigen::Vector3d, kRcpCount> p_W;
    for (int r = 0; r < kRcpCount; ++r) p_W[static_cast<std::size_t>(r)] = sim_.rcp_position_W(static_cast<Rcp>(r));
    const PalmPose palm = sim_.palm_pose();
    const ControlMode mode = observe(step, p_W, palm);
    sim_.step_control(command_for(mode, p_W, palm));
    record_contacts(step);
    // Attractive sources reached without contact.
    for (int r = 0; r < kRcpCount; ++r) {
      const auto rcp = static_cast<Rcp>(r);
      field_.on_rcp(sim_.rcp_position_W(rcp), touched_[static_cast<std::size_t>(sensor_at(rcp))]);
    }
    // Gap sources.
    if (options_.placement.gap_sources && step % static_cast<std::uint32_t>(options_.placement.gap_interval) == 0) {
      result.gap_updates.push_back(field_.update_gaps(recorder_.cloud(), step));
    }
    // No goal left: a new round of them where the robot has not been.
    const int rounds_done = static_cast<int>(result.refills.size());
    const bool refill_exhausted = !result.refills.empty() && result.refills.back().sources_added == 0;
    if (options_.placement.refill_sources && !refill_exhausted && rounds_done < options_.placement.refill_rounds &&
        field_.live_attractive() == 0) {
      result.refills.push_back(field_.refill(estimate_, rounds_done + 1, step));
    }
  }

  // The observer on the speeds measured over the last speed_window control
  // steps (RCPs at p_W now): net displacement over that time, not the
  // instantaneous velocity, in which the light finger links chatter at many
  // times their commanded speed and a hand stuck in a structural minimum
  // jitters. A repeated stall is a trap: the goals nearest the stalled RCPs
  // hold it there and are out of reach from here, and are deleted.
  ControlMode observe(std::uint32_t step, const std::array<Eigen::Vector3d, kRcpCount>& p_W, const PalmPose& palm) {
    ControlMode mode = ControlMode::explore;
    const std::size_t window = static_cast<std::size_t>(options_.speed_window);
    if (history_.size() == window) {
      const double period = sim_.control_period() * options_.speed_window;
      const std::array<Eigen::Vector3d, kRcpCount>& before = history_.front();
      double mean_fingertip_speed = 0.0;
      for (int f = 0; f < kFingerCount; ++f) {
        const auto i = static_cast<std::size_t>(f);
        mean_fingertip_speed += (p_W[i] - before[i]).norm() / period;
      }
      mean_fingertip_speed /= kFingerCount;
      const auto tcp = static_cast<std::size_t>(Rcp::tcp);
      const double tcp_speed = (p_W[tcp] - before[tcp]).norm() / period;
      const std::size_t events_before = observer_.events().size();
      mode = observer_.update(step - 1, tcp_speed, mean_fingertip_speed, palm.p_W);
      if (observer_.events().size() > events_before && observer_.events().back().repeated) {
        std::size_t deleted = field_.remove_nearest_attractive(p_W[tcp], options_.trap_deletions_tcp);
        for (int f = 0; f < kFingerCount; ++f) {
          deleted += field_.remove_nearest_attractive(p_W[static_cast<std::size_t>(f)], options_.trap_deletions_fingertip);
        }
        observer_.last_event().sources_deleted = deleted;
      }
    }
    history_.push_back(p_W);
    if (history_.size() > window) history_.pop_front();
    return mode;
  }

  // The command of the control step in `mode`.
  ControlCommand command_for(ControlMode mode, const std::array<Eigen::Vector3d, kRcpCount>& p_W,
                             const PalmPose& palm) {
    ControlCommand command;
    if (mode == ControlMode::large_reconfiguration) {
      command.joint_targets = sim_.initial_configuration();
      return command;
    }
    const bool invert = mode == ControlMode::small_reconfiguration;
    for (int r = 0; r < kRcpCount; ++r) {
      const auto rcp = static_cast<Rcp>(r);
      command.rcp_velocity_W[static_cast<std::size_t>(r)] = rcp_velocity(rcp, p_W, invert);
    }
    // While a sensor touches, the palm is left to the contacts and the
    // RCP motors unless asked otherwise: held facing the centre, the hand
    // cannot roll over the object and stays on its first contact (held:
    // mean coverage of seeds 1-3 lower on sphere, receiver and bunny;
    // docs/exploration.md).
    const bool touching = std::find(touched_.begin(), touched_.end(), true) != touched_.end();
    if (options_.palm_faces_estimate && (options_.palm_faces_estimate_in_contact || !touching)) {
      const Eigen::Vector3d to_centre = estimate_.center_W - palm.p_W;
      if (to_centre.norm() > 1e-6) {
        const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(palm.normal_W, to_centre.normalized());
        command.palm_orientation_W = (turn * palm.orientation_W).normalized();
      }
    }
    return command;
  }

  // Contacts: one per sensor, from the last physics step of this control
  // step in which the sensor touched, to the recorder and the field.
  void record_contacts(std::uint32_t step) {
    const std::array<std::optional<TactileContact>, kSensorCount> last = representative_contacts(sim_.contacts());
    // The sensor reports the normal of its touched part (the taxel's). Ideal
    // sensing (the ablation) keeps the old orientation exactly: the shape's
    // normal at the exact contact with the links where the control step ended.
    const bool ideal_orientation = options_.normal_source == NormalSource::surface && sim_.scene().sensor_model.ideal;
    const std::vector<Eigen::Isometry3d> X_WL = ideal_orientation ? sim_.link_poses_W() : std::vector<Eigen::Isometry3d>{};
    for (int s = 0; s < kSensorCount; ++s) {
      touched_[static_cast<std::size_t>(s)] = last[static_cast<std::size_t>(s)].has_value();
      if (!last[static_cast<std::size_t>(s)]) continue;
      const TactileContact& c = *last[static_cast<std::size_t>(s)];
      Eigen::Vector3d orientation_W =
          options_.normal_source == NormalSource::surface ? c.surface_normal_W : c.pad_normal_W;
      if (ideal_orientation) {
        const std::optional<Eigen::Vector3d> n = sensor_surface_normal(sim_.robot(), X_WL, c.sensor, c.p_W);
        orientation_W = n ? *n : c.pad_normal_W;
      }
      contact_normal_W_[static_cast<std::size_t>(s)] = -orientation_W;
      SensedContact sensed;
      sensed.sensor = c.sensor;
      sensed.p_W = c.p_W;
      sensed.orientation_W = orientation_W;
      const int index = recorder_.record(sensed, step);
      if (index < 0) continue;
      ++contacts_per_sensor_[static_cast<std::size_t>(s)];
      field_.on_contact(c.p_W, recorder_.points_within(c.p_W, options_.placement.isolation_radius, index));
    }
  }

  FieldQuery query_for(Rcp rcp, bool invert) const {
    const bool tcp = rcp == Rcp::tcp;
    FieldQuery query;
    query.invert_attractive = invert;
    query.repulsive_gain = tcp ? options_.tcp_repulsive_gain : options_.fingertip_repulsive_gain;
    query.repulsive_range = tcp ? options_.tcp_repulsive_range : options_.fingertip_repulsive_range;
    return query;
  }

  Eigen::Vector3d rcp_velocity(Rcp rcp, const std::array<Eigen::Vector3d, kRcpCount>& p_W, bool invert) const {
    const bool tcp = rcp == Rcp::tcp;
    const PotentialField& field = field_.field();
    const FieldQuery query = query_for(rcp, invert);
    Eigen::Vector3d force = field.force(p_W[static_cast<std::size_t>(rcp)], query);
    if (tcp) {
      // F_tcp = w_a F_a(p_tcp) + F_r(p_tcp) + w_f mean_i F(p_i): the hand is
      // also pulled by the forces on its fingertips, which alone reach only
      // a few centimetres by flexing.
      if (options_.tcp_attractive_weight != 1.0) {
        FieldQuery attractive_only = query;
        attractive_only.repulsive_gain = 0.0;
        force += (options_.tcp_attractive_weight - 1.0) * field.force(p_W[static_cast<std::size_t>(rcp)], attractive_only);
      }
      if (options_.tcp_fingertip_weight > 0.0) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (int f = 0; f < kFingerCount; ++f) {
          mean += field.force(p_W[static_cast<std::size_t>(f)], query_for(static_cast<Rcp>(f), invert));
        }
        force += options_.tcp_fingertip_weight * mean / kFingerCount;
      }
    }
    const auto sensor = static_cast<std::size_t>(sensor_at(rcp));
    // The contact constraints: the component into the touched sensor's
    // surface is dropped, and the TCP's also into the surfaces its touching
    // fingertips feel (the hand carries the fingers: moving it into such a
    // surface would press that finger into the object).
    std::vector<Eigen::Vector3d> n_out;
    if (touched_[sensor]) n_out.push_back(contact_normal_W_[sensor]);
    if (tcp && options_.tcp_tangential_to_fingertips) {
      for (int f = 0; f < kFingerCount; ++f) {
        if (touched_[static_cast<std::size_t>(f)]) n_out.push_back(contact_normal_W_[static_cast<std::size_t>(f)]);
      }
    }
    // Sliding (the constraints on the force, then the bound): a held RCP
    // moves along the surface at full speed in the direction of the field's
    // tangential part. Bound first, it crept at v_max |F_t| / |F|, near zero
    // when the field pulls straight into the surface: the hand standing on
    // its thumb on the receiver's handle, pulled down by the sources below.
    Eigen::Vector3d v = constrained_velocity(force, n_out, tcp ? options_.tcp_max_speed : options_.fingertip_max_speed,
                                             options_.saturation_force,
                                             tcp ? options_.tcp_slides : options_.fingertips_slide);
    // A slight lift keeps a resting sensor from pressing (and sinking) into the surface.
    if (touched_[sensor] && !tcp) v += options_.contact_lift_speed * contact_normal_W_[sensor];
    return v;
  }

  const ExplorerOptions& options_;
  ObjectEstimate estimate_;
  Simulation sim_;
  ExplorationField field_;
  ContactRecorder recorder_;
  ReconfigurationObserver observer_;
  std::deque<std::array<Eigen::Vector3d, kRcpCount>> history_;  // RCP positions of the last speed_window steps
  std::array<bool, kSensorCount> touched_{};
  std::array<Eigen::Vector3d, kSensorCount> contact_normal_W_{};
  std::array<std::size_t, kSensorCount> contacts_per_sensor_{};
};

}  // namespace

ExplorationResult explore_object(const Scene& scene, const RobotModel& robot, const TriangleMesh& object_mesh_M,
                                 const ObjectEstimate& estimate, const ExplorerOptions& options,
                                 const ExplorationProgress& progress, const CloudTest& enough) {
  options.check();
  Explorer explorer(scene, robot, object_mesh_M, estimate, options);
  return explorer.run(progress, enough);
}

Json explore_log_to_json(const ExplorationResult& result, const ExplorerOptions& options,
                         const Json& resolved_options, const Json& scene_json) {
  Json log = make_document("explore-log", 1);
  log["status"] = exploration_status_name(result.status);
  log["message"] = result.message;
  log["options"] = resolved_options;
  log["explorer"] = options.to_json();
  log["scene"] = scene_json;
  log["estimate"] = to_json(result.estimate);

  Json intervals = Json::array();
  for (const ExplorationCounts& c : result.intervals) {
    intervals.push_back(Json{{"step", c.step},
                             {"contacts", c.contacts},
                             {"sensed", c.sensed},
                             {"contacts_per_sensor", per_sensor(c.contacts_per_sensor)},
                             {"live_sources", per_origin(c.live)},
                             {"added_sources", per_origin(c.added)},
                             {"deleted_sources", per_origin(c.deleted)},
                             {"small_reconfigurations", c.small_reconfigurations},
                             {"large_reconfigurations", c.large_reconfigurations}});
  }
  log["intervals"] = intervals;

  Json reconfigurations = Json::array();
  for (const ReconfigurationEvent& e : result.reconfigurations) {
    reconfigurations.push_back(Json{{"kind", reconfiguration_name(e.kind)},
                                    {"step", e.step},
                                    {"tcp_position", to_json(e.p_tcp_W)},
                                    {"tcp_speed", e.tcp_speed},
                                    {"mean_rcp_speed", e.mean_rcp_speed},
                                    {"repeated", e.repeated},
                                    {"sources_deleted", e.sources_deleted}});
  }
  log["reconfigurations"] = reconfigurations;

  Json gaps = Json::array();
  for (const GapUpdate& g : result.gap_updates) {
    gaps.push_back(Json{{"step", g.step},
                        {"contacts", g.contacts},
                        {"triangles", g.triangles},
                        {"method", g.method},
                        {"largest_area", g.largest_area},
                        {"sources_added", g.sources_added}});
  }
  log["gap_updates"] = gaps;

  std::array<std::size_t, kSensorCount> sensors{};
  for (const std::uint8_t s : result.cloud.sensors) {
    if (s < kSensorCount) ++sensors[s];
  }
  std::size_t small = 0;
  std::size_t large = 0;
  for (const ReconfigurationEvent& e : result.reconfigurations) (e.kind == ReconfigurationKind::small ? small : large)++;
  const ExplorationCounts* final_counts = result.intervals.empty() ? nullptr : &result.intervals.back();
  log["statistics"] = Json{{"control_steps", result.steps_done},
                           {"simulated_time", result.simulated_time},
                           {"contacts", result.cloud.size()},
                           {"sensed_contacts", final_counts ? final_counts->sensed : 0},
                           {"contacts_per_sensor", per_sensor(sensors)},
                           {"small_reconfigurations", small},
                           {"large_reconfigurations", large},
                           {"max_live_attractive_sources", result.max_live_attractive},
                           {"max_live_repulsive_sources", result.max_live_repulsive},
                           {"physics_recoveries", result.physics_recoveries}};
  if (!result.refills.empty()) {
    Json refills = Json::array();
    for (const RefillUpdate& r : result.refills) {
      refills.push_back(Json{{"step", r.step},
                             {"round", r.round},
                             {"grid", r.grid},
                             {"sources_added", r.sources_added},
                             {"places_left_out", r.places_left_out}});
    }
    log["refills"] = refills;
  }
  if (!result.budget_checks.empty()) {
    Json checks = Json::array();
    for (const BudgetCheck& c : result.budget_checks)
      checks.push_back(Json{{"step", c.step}, {"count", c.count}, {"enough", c.enough}});
    log["budget_checks"] = checks;
  }
  const double steps_per_second = result.wall_time > 0.0 ? result.steps_done / result.wall_time : 0.0;
  log["timing"] = Json{{"wall_time", result.wall_time},
                       {"steps_per_second", steps_per_second},
                       {"real_time_factor", result.wall_time > 0.0 ? result.simulated_time / result.wall_time : 0.0}};
  return log;
}

}  // namespace tg
