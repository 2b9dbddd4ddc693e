#include "explore/potential_field.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/option_list.h"

namespace tg {

const char* source_origin_name(SourceOrigin origin) {
  switch (origin) {
    case SourceOrigin::estimate: return "estimate";
    case SourceOrigin::gap: return "gap";
    case SourceOrigin::isolated: return "isolated";
    case SourceOrigin::contact: return "contact";
  }
  return "unknown";
}

SourceKind kind_of(SourceOrigin origin) {
  return origin == SourceOrigin::contact ? SourceKind::repulsive : SourceKind::attractive;
}

void PotentialFieldOptions::check() const { check_declared(*this, "potential field options"); }

PotentialField::PotentialField(const PotentialFieldOptions& options)
    : options_(options),
      attractive_index_(options.attractive_cell_size),
      repulsive_index_(options.repulsive_cell_size) {
  options_.check();
}

int PotentialField::add(SourceOrigin origin, const Eigen::Vector3d& p_W) {
  TG_DEMAND(p_W.allFinite());
  const int id = static_cast<int>(sources_.size());
  sources_.push_back(PotentialSource{p_W, origin, true});
  const int o = static_cast<int>(origin);
  ++live_by_origin_[o];
  ++added_by_origin_[o];
  if (kind_of(origin) == SourceKind::repulsive) {
    repulsive_index_.insert(id, p_W);
    ++live_repulsive_;
    attractive_slot_.push_back(-1);
  } else {
    attractive_index_.insert(id, p_W);
    attractive_slot_.push_back(static_cast<int>(attractive_ids_.size()));
    attractive_ids_.push_back(id);
  }
  return id;
}

bool PotentialField::remove(int id) {
  if (id < 0 || static_cast<std::size_t>(id) >= sources_.size()) return false;
  PotentialSource& s = sources_[static_cast<std::size_t>(id)];
  if (!s.alive) return false;
  s.alive = false;
  const int o = static_cast<int>(s.origin);
  --live_by_origin_[o];
  ++deleted_by_origin_[o];
  if (kind_of(s.origin) == SourceKind::repulsive) {
    TG_DEMAND(repulsive_index_.remove(id, s.p_W));
    --live_repulsive_;
  } else {
    TG_DEMAND(attractive_index_.remove(id, s.p_W));
    // Swap the last live attractive id into the freed slot.
    const int slot = attractive_slot_[static_cast<std::size_t>(id)];
    const int last = attractive_ids_.back();
    attractive_ids_[static_cast<std::size_t>(slot)] = last;
    attractive_slot_[static_cast<std::size_t>(last)] = slot;
    attractive_ids_.pop_back();
    attractive_slot_[static_cast<std::size_t>(id)] = -1;
  }
  return true;
}

void PotentialField::remove_all_attractive() {
  while (!attractive_ids_.empty()) remove(attractive_ids_.back());
}

std::size_t PotentialField::live_count(SourceKind kind) const {
  return kind == SourceKind::repulsive ? live_repulsive_ : attractive_ids_.size();
}

std::vector<int> PotentialField::attractive_within(const Eigen::Vector3d& p_W, double radius) const {
  return attractive_index_.within(p_W, radius);
}

Eigen::Vector3d PotentialField::attractive_force(const Eigen::Vector3d& p_W, bool invert) const {
  // F = -grad(-k / sqrt(r^2 + eps^2)) = -k (x - a) / (r^2 + eps^2)^(3/2)
  const double eps_squared = options_.attractive_softening * options_.attractive_softening;
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const int id : attractive_ids_) {
    const Eigen::Vector3d d = p_W - sources_[static_cast<std::size_t>(id)].p_W;
    const double s = d.squaredNorm() + eps_squared;
    f -= d / (s * std::sqrt(s));
  }
  f *= options_.attractive_gain;
  return invert ? Eigen::Vector3d(-f) : f;
}

Eigen::Vector3d PotentialField::repulsive_force_of(const Eigen::Vector3d& p_W, const Eigen::Vector3d& c_W,
                                                   const FieldQuery& query) const {
  // F = -grad(eta/2 (1/rho - 1/rho0)^2) = eta (1/rho - 1/rho0) / rho^2 * (x - c) / rho
  const Eigen::Vector3d d = p_W - c_W;
  const double distance = d.norm();
  if (distance >= query.repulsive_range) return Eigen::Vector3d::Zero();
  const double rho = std::max(distance, options_.repulsive_min_distance);
  if (rho >= query.repulsive_range) return Eigen::Vector3d::Zero();
  // At the source itself there is no direction; the neighbours decide.
  if (distance == 0.0) return Eigen::Vector3d::Zero();
  const double magnitude = query.repulsive_gain * (1.0 / rho - 1.0 / query.repulsive_range) / (rho * rho);
  return d * (magnitude / distance);
}

Eigen::Vector3d PotentialField::force(const Eigen::Vector3d& p_W, const FieldQuery& query) const {
  Eigen::Vector3d f = attractive_force(p_W, query.invert_attractive);
  if (query.repulsive_range > 0.0 && query.repulsive_gain > 0.0) {
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    repulsive_index_.for_each_within(p_W, query.repulsive_range, [&](int, const Eigen::Vector3d& c_W) {
      r += repulsive_force_of(p_W, c_W, query);
    });
    f += r;
  }
  return f;
}

Eigen::Vector3d PotentialField::force_brute_force(const Eigen::Vector3d& p_W, const FieldQuery& query) const {
  Eigen::Vector3d f = attractive_force(p_W, query.invert_attractive);
  if (query.repulsive_range > 0.0 && query.repulsive_gain > 0.0) {
    for (const PotentialSource& s : sources_) {
      if (s.alive && kind_of(s.origin) == SourceKind::repulsive) f += repulsive_force_of(p_W, s.p_W, query);
    }
  }
  return f;
}

double PotentialField::potential(const Eigen::Vector3d& p_W, const FieldQuery& query) const {
  const double eps_squared = options_.attractive_softening * options_.attractive_softening;
  double attractive = 0.0;
  double repulsive = 0.0;
  for (const PotentialSource& s : sources_) {
    if (!s.alive) continue;
    const double distance = (p_W - s.p_W).norm();
    if (kind_of(s.origin) == SourceKind::attractive) {
      attractive -= options_.attractive_gain / std::sqrt(distance * distance + eps_squared);
    } else if (distance < query.repulsive_range) {
      const double rho = std::max(distance, options_.repulsive_min_distance);
      if (rho < query.repulsive_range) {
        const double t = 1.0 / rho - 1.0 / query.repulsive_range;
        repulsive += 0.5 * query.repulsive_gain * t * t;
      }
    }
  }
  return (query.invert_attractive ? -attractive : attractive) + repulsive;
}

Eigen::Vector3d bounded_velocity(const Eigen::Vector3d& force, double max_speed, double saturation_force) {
  const double magnitude = force.norm();
  if (!(magnitude > 0.0) || !std::isfinite(magnitude)) return Eigen::Vector3d::Zero();
  const double speed = max_speed * std::min(1.0, magnitude / saturation_force);
  return force * (speed / magnitude);
}

Eigen::Vector3d tangential_velocity(const Eigen::Vector3d& v, const Eigen::Vector3d& n_out) {
  const double into = v.dot(n_out);
  return into < 0.0 ? Eigen::Vector3d(v - into * n_out) : v;
}

Eigen::Vector3d constrained_velocity(const Eigen::Vector3d& force, const std::vector<Eigen::Vector3d>& n_out,
                                     double max_speed, double saturation_force, bool slide) {
  auto constrain = [&](Eigen::Vector3d u) {
    for (const Eigen::Vector3d& n : n_out) u = tangential_velocity(u, n);
    return u;
  };
  return slide ? bounded_velocity(constrain(force), max_speed, saturation_force)
               : constrain(bounded_velocity(force, max_speed, saturation_force));
}

}  // namespace tg
