// The one declaration of the simulation's options (core/option_list.h):
// JSON key, checks and, for the few simulate-explore exposes, command-line
// name and description; check() and to_json() come from it.
#include "core/option_list.h"
#include "sim/simulation.h"

namespace tg {

void declare_options(OptionList& list, SimulationOptions& o) {
  list.add_choice("", "object_mode", o.object_mode, {{"fixed", ObjectMode::fixed}, {"fixture", ObjectMode::fixture}},
                  "a static object, or a dynamic one held by a fixture");
  list.add("--fingertip-max-force", o.fingertip_max_force, "force bound of a fingertip's linear motor (N)").positive();
  list.add("--tcp-max-force", o.tcp_max_force, "force bound of the TCP's linear motor (N)").positive();
  list.add("--palm-max-torque", o.palm_max_torque, "torque bound of the palm's angular motor (Nm)").positive();
  list.add("", "palm_orientation_gain", o.palm_orientation_gain, "1/s").positive();
  list.add("", "max_palm_angular_speed", o.max_palm_angular_speed, "rad/s").positive();
  list.add("", "joint_position_gain", o.joint_position_gain, "1/s").positive();
  list.add("", "robot_gravity_compensation", o.robot_gravity_compensation, "robot links exempt from gravity");
  list.add("", "joint_armature", o.joint_armature, "kg m^2").non_negative();
  list.add("", "finger_inertia", o.finger_inertia, "kg m^2").non_negative();
  list.add("", "arm_inertia", o.arm_inertia, "kg m^2").non_negative();
  list.add("", "joint_speed_limit_factor", o.joint_speed_limit_factor, "of the URDF's velocity limit").positive();
  list.add("", "joint_stop_erp", o.joint_stop_erp, "ERP of the hinge stops").range(0.0, 1.0, true);
  list.add("", "joint_stop_cfm", o.joint_stop_cfm, "CFM of the hinge stops").range(0.0, 1.0, false, true);
  list.add("--max-contacts-per-pair", "max_contacts_per_geom_pair", o.max_contacts_per_geom_pair,
           "contact points the simulation generates per touching geom pair")
      .range(1, 64);
  list.add("", "contact_erp", o.contact_erp, "ERP of contacts").range(0.0, 1.0, true);
  list.add("", "contact_cfm", o.contact_cfm, "CFM of contacts").range(0.0, 1.0, false, true);
  list.add("", "contact_surface_layer", o.contact_surface_layer, "m").non_negative();
  list.add("", "contact_max_correcting_speed", o.contact_max_correcting_speed, "m/s").positive();
  // Recorded by execution in its own options (ExecutionOptions::fingertip_stiffness).
  list.add("", "fingertip_contact_stiffness", o.fingertip_contact_stiffness, "N/m (0: off)")
      .non_negative()
      .not_serialised();
  list.add("", "fingertip_contact_damping", o.fingertip_contact_damping, "N s/m").non_negative().not_serialised();
  list.add("", "hand_self_collision", o.hand_self_collision, "hand links collide with each other");
  list.add("", "ground", o.ground, "a ground plane at z = 0");
  list.add("--solver-iterations", o.solver_iterations, "ODE quick-step iterations").range(1, 10000);
  list.add("", "solver_over_relaxation", o.solver_over_relaxation, "SOR factor").range(0.0, 2.0, true, true);
  list.add("", "hinge_warm_start", o.hinge_warm_start, "fraction of the last hinge forces").range(0.0, 1.0);
  list.add("", "stop_resolves", o.stop_resolves, "re-solves per step").range(0, 10);
  list.add("", "stop_resolve_threshold", o.stop_resolve_threshold, "rad").non_negative();
  list.add("", "stop_resolve_iterations", o.stop_resolve_iterations, "quick-step iterations of a re-solve")
      .range(1, 10000);
  list.add("", "stop_impact_max_torque", o.stop_impact_max_torque, "Nm").positive();
  list.add("", "max_linear_speed", o.max_linear_speed, "m/s: any body faster means the run diverged").positive();
  list.add("", "max_angular_speed", o.max_angular_speed, "rad/s").positive();
  list.add("--max-object-triangles", o.max_object_triangles,
           "collide objects with more triangles as a simplified copy (0: never)")
      .require([](double count) { return count == 0.0 || count >= 4.0; }, "0 (keep the original) or >= 4");
}

}  // namespace tg
