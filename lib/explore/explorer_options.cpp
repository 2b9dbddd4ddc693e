// The one declaration of the exploration's options (core/option_list.h):
// command-line name, JSON key, description and checks of each field of
// ExplorerOptions and of the options it holds. simulate-explore registers
// them from it; check() and to_json() of each struct come from it.
#include <cmath>

#include "core/constants.h"
#include "core/option_list.h"
#include "explore/contact_recorder.h"
#include "explore/exploration_field.h"
#include "explore/explorer.h"
#include "explore/potential_field.h"
#include "explore/reconfiguration.h"

namespace tg {

void declare_options(OptionList& list, PotentialFieldOptions& o) {
  list.add("--attractive-gain", o.attractive_gain, "k_a of each attractive source").positive();
  list.add("--attractive-softening", o.attractive_softening,
           "eps of the attractive potential -k_a / sqrt(r^2 + eps^2) (m)")
      .positive();
  list.add("--repulsive-min-distance", o.repulsive_min_distance,
           "distances to repulsive sources are clamped to at least this (m)")
      .positive();
  list.add("--repulsive-cell-size", o.repulsive_cell_size, "cell edge of the repulsive sources' index (m)").positive();
  list.add("--attractive-cell-size", o.attractive_cell_size, "cell edge of the attractive sources' index (m)")
      .positive();
}

void declare_options(OptionList& list, SourcePlacementOptions& o) {
  list.add("--estimate-grid", o.estimate_grid,
           "attractive sources per axis of the grid over the rough bounding box (n^3 sources)")
      .range(2, 20);
  list.add("--estimate-grid-scale", o.estimate_grid_scale, "the grid spans this multiple of the estimate's edge")
      .positive();
  list.add("--reach-radius", o.reach_radius, "an RCP without contact this close to an attractive source deletes it (m)")
      .positive();
  list.add("--estimate-reach-fraction", o.estimate_reach_fraction,
           "the estimate grid's sources are reached within max(reach-radius, this fraction of the grid spacing) "
           "(0: reach-radius)")
      .range(0.0, 1.0);
  list.add("--delete-on-contact", o.delete_on_contact,
           "a contact this close (reach-radius) to an attractive source deletes it too (true/false)");
  list.add("--no-isolated-charges", "isolated_charges", o.isolated_charges,
           "switch off the eight charges around isolated contacts (2009 improvement)")
      .negated_flag();
  list.add("--isolation-radius", o.isolation_radius, "a contact with no other contact this close is isolated (m)")
      .positive();
  list.add("--isolated-charge-offset", o.isolated_charge_offset,
           "half-edge of the cube of eight charges around an isolated contact (m)")
      .positive();
  list.add("--isolated-charges-until-neighbour", o.isolated_charges_until_neighbour,
           "an isolated contact's charges go once another contact is recorded within isolation-radius of it "
           "(true/false)");
  list.add("--no-gap-sources", "gap_sources", o.gap_sources,
           "switch off the attractive sources at the centres of the largest triangles (2009 improvement)")
      .negated_flag();
  list.add("--gap-interval", o.gap_interval, "K: control steps between triangulations for gap sources").at_least(1);
  list.add("--gap-count", o.gap_count, "largest triangles that get a gap source").non_negative();
  list.add("--gap-min-area", o.gap_min_area, "smaller triangles get no gap source (m^2)").non_negative();
  list.add("--gap-offset", o.gap_offset,
           "a gap source goes this far outside its triangle's centre, along the normal given by the contacts (m)")
      .non_negative();
  list.add("--gap-replace", o.gap_replace, "each triangulation's gap sources replace the previous one's (true/false)");
  list.add("--gap-max-normal-angle", o.gap_max_normal_angle,
           "a triangle gets a gap source only if its normal is within this angle of each corner's contact normal "
           "(rad; pi: no test)")
      .range(0.0, kPi, true);
  list.add("--gap-min-contacts", o.gap_min_contacts, "contacts needed before the first triangulation")
      .require([](double count) { return count >= 4.0; }, ">= 4 (a triangulation needs 4 points)");
  list.add("--refill-sources", o.refill_sources,
           "when no attractive source is left, place a new round of goals on the estimate's grid away from "
           "contacts and from free space passed (true/false)");
  list.add("--refill-rounds", o.refill_rounds, "at most this many refills per run").non_negative();
}

void declare_options(OptionList& list, ContactRecorderOptions& o) {
  list.add("--min-spacing", o.min_spacing, "a contact closer than this to a contact of the cloud adds no point (m)")
      .non_negative();
  list.add("--normal-radius", o.normal_radius,
           "radius of the neighbourhood whose pad orientations give a contact's normal (m)")
      .positive();
  list.add("--normal-outlier-angle", o.normal_outlier_angle,
           "orientations farther than this from the neighbourhood's mean direction do not count for a contact's "
           "normal (rad; pi: the plain mean)")
      .range(0.0, kPi, true);
}

void declare_options(OptionList& list, ReconfigurationOptions& o) {
  list.add("--tcp-speed-min", o.tcp_speed_min, "TCP speed below which the robot may be stuck (m/s)").non_negative();
  list.add("--rcp-speed-min", o.rcp_speed_min, "mean fingertip speed below which the robot may be stuck (m/s)")
      .non_negative();
  list.add("--stall-steps", o.stall_steps, "slow control steps in a row that make a stall").at_least(1);
  list.add("--inversion-steps", o.inversion_steps,
           "control steps of a small reconfiguration (attractive sources inverted)")
      .at_least(1);
  list.add("--escape-distance", o.escape_distance,
           "a stall this close (m) to the previous one makes the small reconfiguration in between ineffective")
      .non_negative();
  list.add("--small-before-large", o.small_before_large,
           "ineffective small reconfigurations in a row before a large one")
      .at_least(1);
  list.add("--large-steps", o.large_steps,
           "control steps of a large reconfiguration (back to the initial configuration)")
      .at_least(1);
  list.add("--settle-steps", o.settle_steps,
           "control steps after the start and each reconfiguration before the observer looks again")
      .non_negative();
}

void declare_options(OptionList& list, ExplorerOptions& o) {
  list.add("--steps", o.steps, "control steps (of steps_per_control_step physics steps each)").range(0, 10000000);
  list.add("--max-steps", o.max_steps,
           "adaptive budget: after --steps, go on until the cloud has --until-affordances valid grasp affordances "
           "(the default planner's), looking every --check-interval steps, to at most this many steps; "
           "0: exactly --steps")
      .range(0, 10000000);
  list.add("--check-interval", o.check_interval, "adaptive budget: control steps between two looks at the cloud")
      .at_least(1);
  list.add("--fingertip-max-speed", o.fingertip_max_speed, "speed bound of a fingertip RCP (m/s)").positive();
  list.add("--tcp-max-speed", o.tcp_max_speed, "speed bound of the TCP (m/s)").positive();
  list.add("--saturation-force", o.saturation_force,
           "field magnitude below which an RCP slows down linearly (attractive_gain / m^2)")
      .positive();
  list.add("--fingertip-repulsive-gain", o.fingertip_repulsive_gain, "eta of the repulsive sources felt by fingertips")
      .non_negative();
  list.add("--fingertip-repulsive-range", o.fingertip_repulsive_range,
           "rho_0 of the repulsive sources felt by fingertips (m)")
      .positive();
  list.add("--tcp-repulsive-gain", o.tcp_repulsive_gain, "eta of the repulsive sources felt by the TCP").non_negative();
  list.add("--tcp-repulsive-range", o.tcp_repulsive_range, "rho_0 of the repulsive sources felt by the TCP (m)")
      .positive();
  list.add("--tcp-attractive-weight", o.tcp_attractive_weight,
           "scale of the attractive field felt by the TCP (0: the TCP only avoids contacts)")
      .non_negative();
  list.add("--tcp-fingertip-weight", o.tcp_fingertip_weight,
           "the TCP is also pulled by the mean of the fingertips' field forces, scaled by this")
      .non_negative();
  list.add("--tcp-tangential-to-fingertips", o.tcp_tangential_to_fingertips,
           "make the TCP's motion tangential to the surfaces the touching fingertips feel (true/false)");
  list.add("--tcp-slides", o.tcp_slides,
           "apply the TCP's contact constraints to the field force before the speed bound, so a held TCP slides "
           "along the surface at full speed (true/false)");
  list.add("--fingertips-slide", o.fingertips_slide, "the same for touching fingertip RCPs (true/false)");
  list.add("--contact-lift-speed", o.contact_lift_speed,
           "a touching fingertip also moves away from the surface at this speed (m/s)")
      .non_negative();
  list.add("--palm-faces-estimate", o.palm_faces_estimate,
           "turn the palm towards the centre of the rough estimate (true/false)");
  list.add("--palm-faces-estimate-in-contact", o.palm_faces_estimate_in_contact,
           "keep turning the palm towards the estimate's centre while a sensor touches (true/false; false: only "
           "while none touches)");
  list.add_choice("--normal-source", "normal_source", o.normal_source,
                  {{"surface", NormalSource::surface}, {"pad", NormalSource::pad}},
                  "sensor orientation averaged into contact normals: 'surface' (the touched part of the sensor shape) "
                  "or 'pad' (the profile's pad normal)");
  list.add("--speed-window", o.speed_window, "the observer's speeds are net displacements over this many control steps")
      .range(1, 10000);
  list.add("--log-interval", o.log_interval, "control steps between entries of the log's per-interval counts")
      .at_least(1);
  list.add("--unreachable-budget", o.unreachable_budget,
           "control steps without contact and without reaching an attractive source after which the object is "
           "declared out of reach")
      .at_least(1);
  list.add("--trap-deletions-tcp", o.trap_deletions_tcp,
           "at a repeated stall (within --escape-distance of the previous one), delete this many live attractive "
           "sources nearest to the TCP (unreachable from the trap); 0: none")
      .range(0, 1000);
  list.add("--trap-deletions-fingertip", o.trap_deletions_fingertip,
           "... and this many nearest to each fingertip RCP; 0: none")
      .range(0, 1000);
  declare_options(list.group("field"), o.field);
  declare_options(list.group("placement"), o.placement);
  declare_options(list.group("contacts"), o.contacts);
  declare_options(list.group("reconfiguration"), o.reconfiguration);
  declare_options(list.group("triangulation"), o.triangulation);
  declare_options(list.group("simulation"), o.simulation);
}

}  // namespace tg
