#pragma once
// The dynamic potential field of the exploration (paper Sec. II and IV-A):
// attractive sources (goal regions) and repulsive sources (contacts), added
// and deleted while the robot explores. An RCP at x feels F = -grad Phi(x).
//
// Potential functions (docs/exploration.md explains the choice):
//   attractive, per source a:  Phi_a(x) = -k_a / sqrt(|x - a|^2 + eps^2)
//     A softened Coulomb (1/r) potential: harmonic away from the source, so a
//     superposition of attractive sources has no spurious minima for a point
//     RCP in free space (only saddles); nearer sources pull harder (1/r^2),
//     so an RCP heads for the sources next to it and reaches them one after
//     another instead of the median of all of them (where a sum of conic
//     wells would send it); the softening eps bounds the gradient at
//     2 k_a / (3 sqrt(3) eps^2). Infinite range: an RCP anywhere feels the
//     remaining goals.
//   repulsive, per source c (FIRAS, Khatib 1986):
//     Phi_r(x) = eta / 2 * (1/rho - 1/rho_0)^2  for rho = |x - c| < rho_0, else 0
//     rho clamped below at rho_min. Finite range rho_0: only the sources in
//     the neighbourhood matter, which the spatial index finds without
//     visiting the others; grows without bound towards a contact, so
//     explored surface pushes harder the closer it is.
// Speeds are bounded by bounded_velocity() (the field only gives the
// direction and, near equilibria, a smaller speed).
//
// Attractive sources are evaluated exactly over all live ones (they are
// deleted when reached, so a few hundred at most are alive: the explore-log
// records the counts); repulsive sources through a SpatialHashGrid with cell
// edge = the largest repulsive range, so a query visits 27 cells at most.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "explore/spatial_hash_grid.h"

namespace tg {

enum class SourceKind : std::uint8_t { attractive = 0, repulsive = 1 };

// Why a source was placed; the explore-log counts sources by origin.
enum class SourceOrigin : std::uint8_t {
  estimate = 0,   // attractive, over the rough bounding box (the initial field)
  gap = 1,        // attractive, at a centre of one of the largest triangles
  isolated = 2,   // attractive, one of the eight charges around an isolated contact
  contact = 3,    // repulsive, at a contact
};
constexpr int kSourceOriginCount = 4;
// "estimate", "gap", "isolated", "contact".
const char* source_origin_name(SourceOrigin origin);
SourceKind kind_of(SourceOrigin origin);

struct PotentialSource {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // world position (m)
  SourceOrigin origin = SourceOrigin::estimate;
  bool alive = false;
};

struct PotentialFieldOptions {
  // k_a: strength of each attractive source (field units * m).
  double attractive_gain = 1.0;
  // eps: softening length of the attractive potential (m); bounds its gradient.
  double attractive_softening = 0.01;
  // rho_min: distances to a repulsive source are clamped to at least this (m).
  double repulsive_min_distance = 0.002;
  // Edge of the repulsive index's cells (m); the largest repulsive range an
  // RCP uses is the natural choice (a query then visits at most 27 cells).
  double repulsive_cell_size = 0.02;
  // Edge of the attractive index's cells (m), for "sources near this point".
  double attractive_cell_size = 0.02;

  // Throws InputError naming the bad field.
  void check() const;
};

class OptionList;
// The one declaration of the options above (explorer_options.cpp).
void declare_options(OptionList& list, PotentialFieldOptions& options);

// How one RCP reads the field: the fingertips and the TCP share the sources
// but not the reach of the repulsive ones (the TCP keeps its distance).
struct FieldQuery {
  double repulsive_gain = 0.0;       // eta (field units * m^3)
  double repulsive_range = 0.0;      // rho_0 (m)
  bool invert_attractive = false;    // small reconfiguration: attractive sources repel
};

class PotentialField {
 public:
  explicit PotentialField(const PotentialFieldOptions& options);

  const PotentialFieldOptions& options() const { return options_; }

  // Adds a source; returns its id (ids are never reused).
  int add(SourceOrigin origin, const Eigen::Vector3d& p_W);
  // Deletes a live source; false when it is not alive.
  bool remove(int id);
  // Deletes every live attractive source.
  void remove_all_attractive();

  const PotentialSource& source(int id) const { return sources_.at(static_cast<std::size_t>(id)); }
  // Sources ever added (live or deleted); ids run from 0 to this - 1.
  std::size_t source_count_ever() const { return sources_.size(); }
  std::size_t live_count(SourceKind kind) const;
  std::size_t live_count(SourceOrigin origin) const { return live_by_origin_[static_cast<int>(origin)]; }
  std::size_t added_count(SourceOrigin origin) const { return added_by_origin_[static_cast<int>(origin)]; }
  std::size_t deleted_count(SourceOrigin origin) const { return deleted_by_origin_[static_cast<int>(origin)]; }
  // Ids of the live attractive sources, in the field's fixed order.
  const std::vector<int>& attractive_ids() const { return attractive_ids_; }
  // Ids of the live attractive sources within radius of p_W.
  std::vector<int> attractive_within(const Eigen::Vector3d& p_W, double radius) const;

  // F = -grad Phi at p_W: all attractive sources, and the repulsive ones
  // within query.repulsive_range found through the index.
  Eigen::Vector3d force(const Eigen::Vector3d& p_W, const FieldQuery& query) const;
  // The same by a loop over every source, for tests of the index.
  Eigen::Vector3d force_brute_force(const Eigen::Vector3d& p_W, const FieldQuery& query) const;
  // Phi at p_W (by a loop over every source; for tests and plots).
  double potential(const Eigen::Vector3d& p_W, const FieldQuery& query) const;

 private:
  Eigen::Vector3d attractive_force(const Eigen::Vector3d& p_W, bool invert) const;
  Eigen::Vector3d repulsive_force_of(const Eigen::Vector3d& p_W, const Eigen::Vector3d& c_W,
                                     const FieldQuery& query) const;

  PotentialFieldOptions options_;
  std::vector<PotentialSource> sources_;
  std::vector<int> attractive_ids_;          // live attractive ids (dense)
  std::vector<int> attractive_slot_;         // per id: index in attractive_ids_, or -1
  SpatialHashGrid attractive_index_;
  SpatialHashGrid repulsive_index_;
  std::size_t live_repulsive_ = 0;
  std::array<std::size_t, kSourceOriginCount> live_by_origin_{};
  std::array<std::size_t, kSourceOriginCount> added_by_origin_{};
  std::array<std::size_t, kSourceOriginCount> deleted_by_origin_{};
};

// The commanded velocity of an RCP from the field force: the direction of F
// at max_speed, slowed linearly once |F| < saturation_force (near an
// equilibrium), so |v| <= max_speed always and v is continuous in F.
Eigen::Vector3d bounded_velocity(const Eigen::Vector3d& force, double max_speed, double saturation_force);

// While a sensor is in contact: v without its component into the surface
// (n_out: outward surface normal, unit). Motion away from the surface and
// along it are kept.
Eigen::Vector3d tangential_velocity(const Eigen::Vector3d& v, const Eigen::Vector3d& n_out);

// The velocity of an RCP held by contacts (n_out: the outward normals of the
// surfaces it may not move into, each unit). slide: the constraints act on
// the force and the bound on what is left, so the RCP moves along the
// surfaces at max_speed whenever the field has a tangential part of at least
// saturation_force; otherwise the bound comes first and the constraints
// after, which leaves max_speed |F_t| / |F| (near zero when the field pulls
// almost straight into the surface).
Eigen::Vector3d constrained_velocity(const Eigen::Vector3d& force, const std::vector<Eigen::Vector3d>& n_out,
                                     double max_speed, double saturation_force, bool slide);

}  // namespace tg
