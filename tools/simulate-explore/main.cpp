// simulate-explore SCENE.json -o CONTACTS.ply [--steps 2000] [--seed S] [--log LOG.json]
//                  [--no-gap-sources] [--no-isolated-charges] [--params FILE] [every option]
// Tactile exploration of the scene's object by the dynamic potential field
// (paper Sec. IV-A) in the ODE simulation; writes the oriented contact cloud
// (PLY with sensor and step per point) and, with --log, the explore-log.

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/json_io.h"
#include "core/mesh_io.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "explore/estimate.h"
#include "explore/explorer.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "sim/pose_recorder.h"

int main(int argc, char** argv) {
  tg::Tool tool("simulate-explore",
                "Tactile exploration of the scene's object by a dynamic potential field in the ODE simulation "
                "(Bierbaum et al. 2009, Sec. IV-A). Writes the oriented contact cloud (PLY with sensor and "
                "control step per point) and, with --log, the explore-log (JSON).");
  std::string scene_path;
  std::string output_path;
  std::string log_path;
  std::uint64_t seed = 1;
  bool ascii = false;
  bool no_gap_sources = false;
  bool no_isolated_charges = false;
  double estimate_position_error = -1.0;
  double estimate_size_error = -1.0;
  bool ideal_sensing = false;
  // The tactile sensor model's fields; negative: keep the scene's (its defaults: scene/scene.h).
  tg::TactileSensorModel sensor_override;
  sensor_override.position_noise = sensor_override.orientation_noise_deg = sensor_override.taxel_pitch =
      sensor_override.activation_force = sensor_override.dropout = -1.0;
  tg::ExplorerOptions o;
  std::string normal_source = "surface";
  tg::PoseRecordingOptions poses;

  tool.add_input(scene_path, "SCENE", "scene (JSON, format scene)");
  tool.add_output(output_path, "contact cloud (PLY; '-' for stdout)");
  CLI::App& app = tool.app();
  CLI::Option* seed_option = tool.add_seed(seed);
  seed_option->description(
      "seed of the rough estimate's error (overrides the scene's seed when given; default: the scene's seed)");
  app.add_option("--log", log_path, "write the explore-log (JSON) here")->type_name("LOG.json");
  tg::add_pose_recording_options(tool, poses);
  app.add_flag("--ascii", ascii, "write the cloud as ascii PLY (default binary_little_endian)");
  app.add_option("--steps", o.steps, "control steps (of steps_per_control_step physics steps each)");
  app.add_flag("--no-gap-sources", no_gap_sources,
               "switch off the attractive sources at the centres of the largest triangles (2009 improvement)");
  app.add_flag("--no-isolated-charges", no_isolated_charges,
               "switch off the eight charges around isolated contacts (2009 improvement)");
  app.add_option("--estimate-position-error", estimate_position_error,
                 "override the scene's estimate.position_error (m); negative: keep the scene's");
  app.add_option("--estimate-size-error", estimate_size_error,
                 "override the scene's estimate.size_error (relative); negative: keep the scene's");

  // Motion.
  app.add_flag("--ideal-sensing", ideal_sensing,
               "exact contacts (the nearest point of the touched object triangle, all sensed) instead of the "
               "tactile sensor model, for ablation");
  app.add_option("--position-noise", sensor_override.position_noise,
                 "sensor model: sd of the position noise per axis (m); negative: the scene's (default 0.0005)");
  app.add_option("--orientation-noise", sensor_override.orientation_noise_deg,
                 "sensor model: sd of the orientation noise per tangent axis (degrees); negative: the scene's "
                 "(default 2)");
  app.add_option("--taxel-pitch", sensor_override.taxel_pitch,
                 "sensor model: taxel pitch the position is quantised to (m, 0: none); negative: the scene's "
                 "(default 0.0034)");
  app.add_option("--activation-force", sensor_override.activation_force,
                 "sensor model: normal force below which a contact is not sensed (N); negative: the scene's "
                 "(default 0.05)");
  app.add_option("--dropout", sensor_override.dropout,
                 "sensor model: probability that a contact is not reported; negative: the scene's (default 0.01)");
  app.add_option("--fingertip-max-speed", o.fingertip_max_speed, "speed bound of a fingertip RCP (m/s)");
  app.add_option("--tcp-max-speed", o.tcp_max_speed, "speed bound of the TCP (m/s)");
  app.add_option("--saturation-force", o.saturation_force,
                 "field magnitude below which an RCP slows down linearly (attractive_gain / m^2)");
  app.add_option("--fingertip-repulsive-gain", o.fingertip_repulsive_gain, "eta of the repulsive sources felt by fingertips");
  app.add_option("--fingertip-repulsive-range", o.fingertip_repulsive_range,
                 "rho_0 of the repulsive sources felt by fingertips (m)");
  app.add_option("--tcp-repulsive-gain", o.tcp_repulsive_gain, "eta of the repulsive sources felt by the TCP");
  app.add_option("--tcp-repulsive-range", o.tcp_repulsive_range, "rho_0 of the repulsive sources felt by the TCP (m)");
  app.add_option("--tcp-attractive-weight", o.tcp_attractive_weight,
                 "scale of the attractive field felt by the TCP (0: the TCP only avoids contacts)");
  app.add_option("--tcp-fingertip-weight", o.tcp_fingertip_weight,
                 "the TCP is also pulled by the mean of the fingertips' field forces, scaled by this");
  app.add_option("--tcp-tangential-to-fingertips", o.tcp_tangential_to_fingertips,
                 "make the TCP's motion tangential to the surfaces the touching fingertips feel (true/false)");
  app.add_option("--tcp-slides", o.tcp_slides,
                 "apply the TCP's contact constraints to the field force before the speed bound, so a held "
                 "TCP slides along the surface at full speed (true/false)");
  app.add_option("--fingertips-slide", o.fingertips_slide,
                 "the same for touching fingertip RCPs (true/false)");
  app.add_option("--contact-lift-speed", o.contact_lift_speed,
                 "a touching fingertip also moves away from the surface at this speed (m/s)");
  app.add_option("--palm-faces-estimate", o.palm_faces_estimate,
                 "turn the palm towards the centre of the rough estimate (true/false)");
  app.add_option("--palm-faces-estimate-in-contact", o.palm_faces_estimate_in_contact,
                 "keep turning the palm towards the estimate's centre while a sensor touches (true/false; "
                 "false: only while none touches)");
  app.add_option("--normal-source", normal_source,
                 "sensor orientation averaged into contact normals: 'surface' (the touched part of the sensor "
                 "shape) or 'pad' (the profile's pad normal)");
  app.add_option("--speed-window", o.speed_window,
                 "the observer's speeds are net displacements over this many control steps");
  app.add_option("--log-interval", o.log_interval, "control steps between entries of the log's per-interval counts");
  app.add_option("--unreachable-budget", o.unreachable_budget,
                 "control steps without contact and without reaching an attractive source after which the "
                 "object is declared out of reach");
  app.add_option("--trap-deletions-tcp", o.trap_deletions_tcp,
                 "at a repeated stall (within --escape-distance of the previous one), delete this many live "
                 "attractive sources nearest to the TCP (unreachable from the trap); 0: none");
  app.add_option("--trap-deletions-fingertip", o.trap_deletions_fingertip,
                 "... and this many nearest to each fingertip RCP; 0: none");
  // Field.
  app.add_option("--attractive-gain", o.field.attractive_gain, "k_a of each attractive source");
  app.add_option("--attractive-softening", o.field.attractive_softening,
                 "eps of the attractive potential -k_a / sqrt(r^2 + eps^2) (m)");
  app.add_option("--repulsive-min-distance", o.field.repulsive_min_distance,
                 "distances to repulsive sources are clamped to at least this (m)");
  app.add_option("--repulsive-cell-size", o.field.repulsive_cell_size, "cell edge of the repulsive sources' index (m)");
  app.add_option("--attractive-cell-size", o.field.attractive_cell_size, "cell edge of the attractive sources' index (m)");
  // Source placement.
  app.add_option("--estimate-grid", o.placement.estimate_grid,
                 "attractive sources per axis of the grid over the rough bounding box (n^3 sources)");
  app.add_option("--estimate-grid-scale", o.placement.estimate_grid_scale,
                 "the grid spans this multiple of the estimate's edge");
  app.add_option("--reach-radius", o.placement.reach_radius,
                 "an RCP without contact this close to an attractive source deletes it (m)");
  app.add_option("--estimate-reach-fraction", o.placement.estimate_reach_fraction,
                 "the estimate grid's sources are reached within max(reach-radius, this fraction of the grid "
                 "spacing) (0: reach-radius)");
  app.add_option("--delete-on-contact", o.placement.delete_on_contact,
                 "a contact this close (reach-radius) to an attractive source deletes it too (true/false)");
  app.add_option("--isolation-radius", o.placement.isolation_radius,
                 "a contact with no other contact this close is isolated (m)");
  app.add_option("--isolated-charge-offset", o.placement.isolated_charge_offset,
                 "half-edge of the cube of eight charges around an isolated contact (m)");
  app.add_option("--isolated-charges-until-neighbour", o.placement.isolated_charges_until_neighbour,
                 "an isolated contact's charges go once another contact is recorded within isolation-radius "
                 "of it (true/false)");
  app.add_option("--gap-interval", o.placement.gap_interval, "K: control steps between triangulations for gap sources");
  app.add_option("--gap-count", o.placement.gap_count, "largest triangles that get a gap source");
  app.add_option("--gap-min-area", o.placement.gap_min_area, "smaller triangles get no gap source (m^2)");
  app.add_option("--gap-offset", o.placement.gap_offset,
                 "a gap source goes this far outside its triangle's centre, along the normal given by the "
                 "contacts (m)");
  app.add_option("--gap-replace", o.placement.gap_replace,
                 "each triangulation's gap sources replace the previous one's (true/false)");
  app.add_option("--gap-max-normal-angle", o.placement.gap_max_normal_angle,
                 "a triangle gets a gap source only if its normal is within this angle of each corner's "
                 "contact normal (rad; pi: no test)");
  app.add_option("--gap-min-contacts", o.placement.gap_min_contacts, "contacts needed before the first triangulation");
  // Contacts.
  app.add_option("--min-spacing", o.contacts.min_spacing,
                 "a contact closer than this to a contact of the cloud adds no point (m)");
  app.add_option("--normal-radius", o.contacts.normal_radius,
                 "radius of the neighbourhood whose pad orientations give a contact's normal (m)");
  app.add_option("--normal-outlier-angle", o.contacts.normal_outlier_angle,
                 "orientations farther than this from the neighbourhood's mean direction do not count for a "
                 "contact's normal (rad; pi: the plain mean)");
  // Reconfiguration observer.
  app.add_option("--tcp-speed-min", o.reconfiguration.tcp_speed_min, "TCP speed below which the robot may be stuck (m/s)");
  app.add_option("--rcp-speed-min", o.reconfiguration.rcp_speed_min,
                 "mean fingertip speed below which the robot may be stuck (m/s)");
  app.add_option("--stall-steps", o.reconfiguration.stall_steps, "slow control steps in a row that make a stall");
  app.add_option("--inversion-steps", o.reconfiguration.inversion_steps,
                 "control steps of a small reconfiguration (attractive sources inverted)");
  app.add_option("--escape-distance", o.reconfiguration.escape_distance,
                 "a stall this close (m) to the previous one makes the small reconfiguration in between ineffective");
  app.add_option("--small-before-large", o.reconfiguration.small_before_large,
                 "ineffective small reconfigurations in a row before a large one");
  app.add_option("--large-steps", o.reconfiguration.large_steps,
                 "control steps of a large reconfiguration (back to the initial configuration)");
  app.add_option("--settle-steps", o.reconfiguration.settle_steps,
                 "control steps after the start and each reconfiguration before the observer looks again");
  // Triangulation (the library's triangulate_cloud, as the triangulate tool).
  app.add_option("--radius-ratio-bound", o.triangulation.radius_ratio_bound, "triangulation: advancing-front radius ratio bound");
  app.add_option("--beta", o.triangulation.beta, "triangulation: advancing-front beta (rad)");
  app.add_option("--merge-distance", o.triangulation.merge_distance, "triangulation: points closer than this are merged (m)");
  app.add_option("--planar-tolerance", o.triangulation.planar_tolerance, "triangulation: coplanarity tolerance (m)");
  // Simulation.
  app.add_option("--fingertip-max-force", o.simulation.fingertip_max_force, "force bound of a fingertip's linear motor (N)");
  app.add_option("--tcp-max-force", o.simulation.tcp_max_force, "force bound of the TCP's linear motor (N)");
  app.add_option("--palm-max-torque", o.simulation.palm_max_torque, "torque bound of the palm's angular motor (Nm)");
  app.add_option("--solver-iterations", o.simulation.solver_iterations, "ODE quick-step iterations");
  app.add_option("--max-contacts-per-pair", o.simulation.max_contacts_per_geom_pair,
                 "contact points the simulation generates per touching geom pair");
  app.add_option("--max-object-triangles", o.simulation.max_object_triangles,
                 "collide objects with more triangles as a simplified copy (0: never)");

  return tool.run(argc, argv, [&] {
    const std::optional<tg::NormalSource> source = tg::normal_source_from_name(normal_source);
    if (!source) throw tg::InputError("option --normal-source: expected 'surface' or 'pad', got '" + normal_source + "'");
    o.normal_source = *source;
    o.placement.gap_sources = !no_gap_sources;
    o.placement.isolated_charges = !no_isolated_charges;
    o.check();
    poses.check();
    tg::Scene scene = tg::read_scene(scene_path);
    if (seed_option->count() > 0) scene.seed = seed;
    if (estimate_position_error >= 0.0) scene.estimate.position_error = estimate_position_error;
    if (estimate_size_error >= 0.0) {
      if (!(estimate_size_error < 1.0)) throw tg::InputError("option --estimate-size-error: must be in [0, 1)");
      scene.estimate.size_error = estimate_size_error;
    }
    if (ideal_sensing) scene.sensor_model.ideal = true;
    tg::TactileSensorModel& model = scene.sensor_model;
    for (auto [given, field] : {std::pair{sensor_override.position_noise, &model.position_noise},
                                std::pair{sensor_override.orientation_noise_deg, &model.orientation_noise_deg},
                                std::pair{sensor_override.taxel_pitch, &model.taxel_pitch},
                                std::pair{sensor_override.activation_force, &model.activation_force},
                                std::pair{sensor_override.dropout, &model.dropout}}) {
      if (given >= 0.0) *field = given;
    }
    model.check("options");
    const tg::RobotModel robot = tg::load_scene_robot(scene);
    const tg::TriangleMesh mesh_M = tg::read_mesh(scene.object.mesh);
    // The mesh's bounding box becomes the rough estimate; the controller never sees the mesh itself.
    const tg::ObjectEstimate estimate = tg::rough_estimate(scene, mesh_M, scene.seed);

    const bool show_progress = tg::stderr_is_terminal();
    auto last_print = std::chrono::steady_clock::now();
    const auto start = last_print;
    // The robot's joint angles after the last control step, for the log:
    // the picture of the run (render-scene --explore-log) shows it there.
    Eigen::VectorXd final_angles;
    tg::PoseRecorder pose_recorder(robot, "simulate-explore", poses.every);
    const tg::ExplorationProgress progress = [&](const tg::ExplorationCounts& c, const tg::Simulation& sim) {
      final_angles = sim.joint_angles();
      if (!poses.path.empty()) pose_recorder.observe(sim);
      if (!show_progress) return;
      const auto now = std::chrono::steady_clock::now();
      if (now - last_print < std::chrono::milliseconds(250) && c.step != static_cast<std::uint32_t>(o.steps)) return;
      last_print = now;
      const double seconds = std::chrono::duration<double>(now - start).count();
      std::fprintf(stderr, "\rsimulate-explore: step %u/%d  contacts %zu  %.0f steps/s   ", c.step, o.steps,
                   c.contacts, seconds > 0.0 ? c.step / seconds : 0.0);
      std::fflush(stderr);
    };
    const tg::ExplorationResult result = tg::explore_object(scene, robot, mesh_M, estimate, o, progress);
    if (show_progress) std::fprintf(stderr, "\n");
    if (result.status != tg::ExplorationStatus::completed) std::fprintf(stderr, "simulate-explore: warning: %s\n", result.message.c_str());
    if (result.physics_recoveries > 0) {
      std::fprintf(stderr,
                   "simulate-explore: warning: the physics watchdog caught %ld step(s); each was solved again from "
                   "rest (statistics/physics_recoveries in the log)\n",
                   result.physics_recoveries);
    }

    tg::write_cloud_ply(result.cloud, output_path,
                        ascii ? tg::PlyEncoding::ascii : tg::PlyEncoding::binary_little_endian);
    if (!poses.path.empty()) tg::write_poses(poses.path, pose_recorder.recording());
    if (!log_path.empty()) {
      tg::Json options = tool.resolved_options();
      options["seed"] = scene.seed;
      tg::Json log = tg::explore_log_to_json(result, o, options, tg::scene_to_json(scene));
      tg::Json joints = tg::Json::object();
      for (int dof = 0; dof < final_angles.size(); ++dof) joints[robot.dof_joint(dof).name] = final_angles[dof];
      log["final_joint_angles"] = joints;
      tg::write_json(log_path, log);
    }
    return 0;
  });
}
