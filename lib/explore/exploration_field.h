#pragma once
// The source bookkeeping of the exploration (paper Sec. IV-A): which sources
// the field holds and when they come and go. Independent of the simulation,
// so every rule is tested on its own; the explorer calls it once per control
// step.
//   - The initial field: attractive sources on a regular grid over the rough
//     bounding box (the only thing known of the object).
//   - A repulsive source at each contact added to the cloud.
//   - An attractive source is deleted when an RCP whose sensor is not in
//     contact comes within reach_radius of it (its surroundings were reached
//     and hold no object), and, with delete_on_contact, when a contact is
//     recorded within reach_radius of it (its surroundings are explored).
//   - Isolated contacts (no other contact within isolation_radius) are
//     surrounded by eight attractive charges at the corners of a cube of
//     half-edge isolated_charge_offset (2009 improvement, switchable).
//   - Every gap_interval control steps the cloud is triangulated with the
//     library's triangulate_cloud (the same as the `triangulate` tool) and
//     an attractive source goes to the centre of each of the gap_count
//     largest triangles of at least gap_min_area (2009 improvement,
//     switchable).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/json_io.h"
#include "explore/estimate.h"
#include "explore/potential_field.h"
#include "explore/spatial_hash_grid.h"
#include "cloud_geometry/triangulation.h"

namespace tg {

struct SourcePlacementOptions {
  // Attractive sources per axis of the regular grid over the estimate's box
  // (the grid includes the box's faces; n^3 sources).
  int estimate_grid = 5;
  // The grid spans this multiple of the estimate's edge (1 = the box itself).
  double estimate_grid_scale = 1.0;
  // An RCP (not in contact) this close to an attractive source deletes it (m).
  double reach_radius = 0.01;
  // The estimate grid's sources are reached within the larger of
  // reach_radius and this fraction of the grid's spacing: a grid source
  // stands for its cell, and with a fixed 1 cm on a coarse grid (a 20 cm box:
  // 5 cm spacing) almost no path of an RCP comes close enough to delete one,
  // so the initial field never changes (measured on the receiver). 0: always
  // reach_radius.
  double estimate_reach_fraction = 0.5;
  // A contact recorded this close to an attractive source deletes it (the
  // estimate's sources: within their reach as above).
  bool delete_on_contact = true;
  // Eight cubically arranged charges around each isolated contact.
  bool isolated_charges = true;
  // A contact with no other contact within this distance is isolated (m).
  double isolation_radius = 0.01;
  // Half-edge of the cube whose corners get the eight charges (m).
  double isolated_charge_offset = 0.01;
  // An isolated contact's remaining charges are removed once another contact
  // is recorded within isolation_radius of it: it is no longer isolated,
  // its neighbourhood is being explored. false: they stay until reached.
  bool isolated_charges_until_neighbour = true;
  // Attractive sources at the centres of the largest triangles, every gap_interval steps.
  bool gap_sources = true;
  // K: control steps between triangulations.
  int gap_interval = 100;
  // How many of the largest triangles get a source (the paper's ten).
  int gap_count = 10;
  // Triangles smaller than this get none: the cloud is dense there (m^2).
  double gap_min_area = 1e-4;
  // A gap source goes this far outside its triangle's centre, along the
  // triangle's normal (oriented by its corners' contact normals) (m). The
  // centre lies on a chord between contacts, i.e. inside a convex object,
  // where an RCP without contact never comes within reach_radius of it.
  double gap_offset = 0.01;
  // Each triangulation's gap sources replace the previous one's still live
  // gap sources: the latest triangulation says where the gaps are. false:
  // they accumulate, and a large triangle that stays among the largest gets
  // a new source at the same place every gap_interval steps.
  bool gap_replace = true;
  // A triangle gets a gap source only if its normal is within this angle
  // (rad) of every corner's contact normal. A triangle of a sparse cloud
  // may bridge the object (corners on opposite sides, normals opposed):
  // its centre lies centimetres deep inside, where no RCP ever reaches it,
  // and it marks no gap in the surface. pi: no such test.
  double gap_max_normal_angle = 1.0;
  // Fewer contacts than this are not triangulated yet.
  int gap_min_contacts = 10;
  // When the field holds no attractive source any more (every goal reached,
  // explored or deleted as a trap) the robot has nothing to go to and stands
  // still for the rest of its budget. refill_sources: a new round of goals
  // is then placed on the estimate's box, on the grid's cell centres and its
  // nodes in turn, leaving out every place within the grid sources' reach of
  // a contact (explored) or of a point an RCP passed without contact (free).
  // Refilling ends after a round that found no place left.
  bool refill_sources = true;
  // At most this many rounds per run.
  int refill_rounds = 8;

  // Throws InputError naming the bad field.
  void check() const;
  Json to_json() const;
};

class OptionList;
// The one declaration of the options above (explorer_options.cpp).
void declare_options(OptionList& list, SourcePlacementOptions& options);

// What one refill of the field did (for the log).
struct RefillUpdate {
  std::uint32_t step = 0;
  int round = 0;                      // 1, 2, ...
  std::string grid;                   // where the goals went: "centres", "nodes", or "none" (no place left)
  std::size_t sources_added = 0;
  std::size_t places_left_out = 0;    // grid places within reach of a contact or of free space passed
};

// What one gap update did (for the log).
struct GapUpdate {
  std::uint32_t step = 0;
  std::size_t contacts = 0;           // points triangulated
  std::size_t triangles = 0;          // of the triangulation
  std::size_t sources_added = 0;
  double largest_area = 0.0;          // m^2, 0 without triangles
  std::string method;                 // TriangulationInfo::method
};

class ExplorationField {
 public:
  ExplorationField(const PotentialFieldOptions& field_options, const SourcePlacementOptions& placement,
                   const TriangulationOptions& triangulation);

  const PotentialField& field() const { return field_; }
  const SourcePlacementOptions& placement() const { return placement_; }
  // Distance within which the estimate grid's sources are reached (m).
  double estimate_reach() const { return estimate_reach_; }

  // Fills the initial field: the estimate grid's attractive sources. Removes
  // any attractive sources there were; repulsive ones stay. Sets the grid
  // sources' reach (estimate_reach_fraction).
  void seed_estimate(const ObjectEstimate& estimate);
  // A new contact at p_W was added to the cloud; `others_nearby` is the
  // number of other cloud contacts within isolation_radius of it. Adds its
  // repulsive source, deletes attractive sources it explored, surrounds it
  // with charges when isolated, and (isolated_charges_until_neighbour)
  // removes the charges of the isolated contacts it is a neighbour of.
  void on_contact(const Eigen::Vector3d& p_W, std::size_t others_nearby);
  // An RCP at p_W; in_contact: its sensor touches. Deletes the attractive
  // sources it reached without contact and remembers the place as free
  // space (for refill); returns how many it deleted.
  std::size_t on_rcp(const Eigen::Vector3d& p_W, bool in_contact);
  // The live attractive sources of every origin.
  std::size_t live_attractive() const { return field_.live_count(SourceKind::attractive); }
  // Round `round` (1, 2, ...) of goals on the estimate's grid (see
  // refill_sources): odd rounds at the cell centres, even rounds at the
  // nodes, the other kind when that one has no place left; a place is left
  // out when a contact or a free RCP position lies within the grid sources'
  // reach of it. Sources of origin estimate. Adds none when neither kind has
  // a place left; since contacts and free space only grow, none ever will.
  RefillUpdate refill(const ObjectEstimate& estimate, int round, std::uint32_t step);
  // Every gap_interval steps (the caller checks the step): triangulates the
  // cloud and places the gap sources.
  GapUpdate update_gaps(const OrientedCloud& cloud, std::uint32_t step);
  // Deletes the `count` live attractive sources nearest to p_W (ties by
  // id); returns how many it deleted.
  std::size_t remove_nearest_attractive(const Eigen::Vector3d& p_W, int count);

 private:
  // Deletes the attractive sources within their reach of p_W; returns how many.
  std::size_t remove_reached(const Eigen::Vector3d& p_W);
  // The estimate grid over the box: its lowest node, spacing and nodes per axis.
  struct Grid {
    Eigen::Vector3d low;
    double spacing;
    int nodes_per_axis;
    // The n^3 nodes, or the (n-1)^3 cell centres half a spacing from them,
    // in x-y-z loop order (the order of the sources' ids).
    std::vector<Eigen::Vector3d> places(bool centres) const;
  };
  Grid grid_over(const ObjectEstimate& estimate) const;

  SourcePlacementOptions placement_;
  TriangulationOptions triangulation_;
  PotentialField field_;
  double estimate_reach_ = 0.0;  // reach of the estimate grid's sources (m)
  std::vector<int> gap_ids_;     // the last gap update's sources (gap_replace)
  // What the refill leaves out: the contacts, and free RCP positions kept at
  // least half a reach_radius apart.
  SpatialHashGrid contacts_;
  SpatialHashGrid free_passed_;
  struct ChargedContact {
    Eigen::Vector3d p_W;
    std::array<int, 8> charge_ids;
  };
  std::vector<ChargedContact> charged_;  // isolated contacts whose charges may be live
};

}  // namespace tg
