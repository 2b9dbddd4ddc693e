// Region growing of planar faces (faces/faces.h). PCL provides the kd-tree;
// the growing is ours because PCL's RegionGrowing compares a candidate only
// with its neighbour, which lets a region wrap around a cylinder.

// FLANN's templates instantiated here stay hidden: exported, they would
// replace the copies PCL's own libraries call (the dynamic linker lets an
// executable's symbols interpose a library's) and change PCL's behaviour.
// What FLANN includes besides itself comes first, with default visibility.
#include <boost/dynamic_bitset.hpp>
#include <lz4.h>
#include <lz4hc.h>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <typeinfo>
#include <unordered_map>
#include <vector>
#pragma GCC visibility push(hidden)
#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/result_set.h>
#pragma GCC visibility pop

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "core/error.h"
#include "core/option_list.h"
#include "core/parallel.h"
#include "faces/faces.h"
#include "faces/radius_search.h"
#include "cloud_geometry/pca.h"
#include "cloud_geometry/polygon.h"

namespace tg {
namespace {

// Neighbour lists of all points in one array (compressed rows).
struct Neighbourhoods {
  std::vector<std::size_t> begin;  // size n + 1
  std::vector<int> indices;
  std::size_t count(std::size_t i) const { return begin[i + 1] - begin[i]; }
  const int* of(std::size_t i) const { return indices.data() + begin[i]; }
};

// How many ranges over_ranges cuts n items into: `threads`, at most n, at least 1.
std::size_t range_count(std::size_t n, int threads) {
  return std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), n));
}

// Runs work(range, first, last) over [0, n) cut into range_count(n, threads)
// contiguous ranges, one thread each (the calling thread takes range 0).
// Each range writes only its own results, so the outcome does not depend on
// the thread count.
template <typename Work>
void over_ranges(std::size_t n, int threads, const Work& work) {
  const std::size_t count = range_count(n, threads);
  on_threads(count, [&](std::size_t t) { work(t, t * n / count, (t + 1) * n / count); });
}

// The neighbour searches of one point set, each point's independent of the
// others', so ranges of points are searched on `threads` threads and their
// lists joined in point order: the same lists for every thread count.
//
// The k nearest: FLANN's single kd-tree with 15 points a leaf over the
// points as floats, the very index pcl::KdTreeFLANN builds, queried
// through the same search (FLANN's findNeighbors into a KNNSimpleResultSet,
// unlimited checks, no approximation) but without KdTreeFLANN's per-query
// vectors and the OpenMP region FLANN opens for each one-query call (a
// sixth of a single-threaded run's time): the same neighbours in the same order, ties
// included (tests/faces: NearestListsAreKdTreeFlanns).
// Within a radius: pcl::KdTreeFLANN's radiusSearch (sorted by distance;
// faces/radius_search.h).
class NeighbourSearch {
 public:
  explicit NeighbourSearch(const std::vector<Eigen::Vector3d>& positions) : size_(positions.size()) {
    points_.reserve(3 * size_);
    for (const Eigen::Vector3d& p : positions) {
      points_.push_back(static_cast<float>(p.x()));
      points_.push_back(static_cast<float>(p.y()));
      points_.push_back(static_cast<float>(p.z()));
    }
  }

  // Every point's k nearest points, itself included, by increasing distance.
  Neighbourhoods nearest(int k, int threads) {
    if (!nearest_index_ && size_ > 0) {
      nearest_index_ = std::make_unique<NearestIndex>(flann::Matrix<float>(points_.data(), size_, 3),
                                                      flann::KDTreeSingleIndexParams(15));
      nearest_index_->buildIndex();
    }
    const std::size_t count = std::min<std::size_t>(static_cast<std::size_t>(k), size_);  // as KdTreeFLANN clamps
    return search(threads, count, [&](std::size_t first, std::size_t last, Neighbourhoods& part) {
      flann::KNNSimpleResultSet<float> result(count);
      const flann::SearchParams parameters(-1, 0.0f);  // KdTreeFLANN's: unlimited checks, exact, sorted
      std::vector<std::size_t> indices(count);
      std::vector<float> distances(count);
      for (std::size_t i = first; i < last; ++i) {
        result.clear();
        nearest_index_->findNeighbors(result, &points_[3 * i], parameters);
        const std::size_t found = std::min(result.size(), count);
        result.copy(indices.data(), distances.data(), found, parameters.sorted);
        for (std::size_t j = 0; j < found; ++j) part.indices.push_back(static_cast<int>(indices[j]));
        part.begin.push_back(part.indices.size());
      }
    });
  }

  // Every point's points within `radius` (itself included), by increasing distance.
  Neighbourhoods within(double radius, int threads) {
    if (!radius_search_) radius_search_ = std::make_unique<RadiusSearch>(points_);
    return search(threads, 0, [&](std::size_t first, std::size_t last, Neighbourhoods& part) {
      radius_search_->within(first, last, radius, part.begin, part.indices);
    });
  }

 private:
  using NearestIndex = flann::KDTreeSingleIndex<flann::L2_Simple<float>>;

  // search_range(first, last, part) appends the lists of points first..last-1
  // to part (begin relative to part); the parts joined in point order.
  template <typename SearchRange>
  Neighbourhoods search(int threads, std::size_t expected_per_point, const SearchRange& search_range) const {
    std::vector<Neighbourhoods> parts(range_count(size_, threads));
    over_ranges(size_, threads, [&](std::size_t range, std::size_t first, std::size_t last) {
      Neighbourhoods& part = parts[range];
      part.begin.reserve(last - first + 1);
      part.begin.push_back(0);
      part.indices.reserve((last - first) * expected_per_point);
      search_range(first, last, part);
    });
    if (parts.size() == 1) return std::move(parts.front());
    Neighbourhoods result;
    std::size_t total = 0;
    for (const Neighbourhoods& part : parts) total += part.indices.size();
    result.begin.reserve(size_ + 1);
    result.begin.push_back(0);
    result.indices.reserve(total);
    for (const Neighbourhoods& part : parts) {
      const std::size_t offset = result.indices.size();
      for (std::size_t i = 1; i < part.begin.size(); ++i) result.begin.push_back(offset + part.begin[i]);
      result.indices.insert(result.indices.end(), part.indices.begin(), part.indices.end());
    }
    TG_DEMAND(result.begin.size() == size_ + 1);
    return result;
  }

  std::size_t size_;
  std::vector<float> points_;  // x, y, z of every point, as the kd-trees hold them
  std::unique_ptr<NearestIndex> nearest_index_;
  std::unique_ptr<RadiusSearch> radius_search_;
};

// The k nearest lists (radius 0) or the lists within radius.
Neighbourhoods search_neighbours(NeighbourSearch& search, int k, double radius, int threads) {
  return radius > 0.0 ? search.within(radius, threads) : search.nearest(k, threads);
}

// The first `limit` entries of every list (all when limit is 0), without the
// point itself: the neighbours region growing looks at.
Neighbourhoods without_self(const Neighbourhoods& lists, std::size_t limit) {
  Neighbourhoods result;
  const std::size_t n = lists.begin.size() - 1;
  result.begin.reserve(n + 1);
  result.begin.push_back(0);
  result.indices.reserve(lists.indices.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t count = limit > 0 ? std::min(limit, lists.count(i)) : lists.count(i);
    const int* list = lists.of(i);
    for (std::size_t k = 0; k < count; ++k) {
      if (static_cast<std::size_t>(list[k]) != i) result.indices.push_back(list[k]);
    }
    result.begin.push_back(result.indices.size());
  }
  return result;
}

// The normals of points first..last-1 (normals_from_lists).
void fit_normals(const std::vector<Eigen::Vector3d>& positions, const Neighbourhoods& lists, std::size_t k,
                 const Eigen::Vector3d& centroid, std::size_t first, std::size_t last,
                 std::vector<Eigen::Vector3d>& normals) {
  for (std::size_t i = first; i < last; ++i) {
    Eigen::Vector3d outward = positions[i] - centroid;
    if (!(outward.norm() > 0.0)) outward = Eigen::Vector3d::UnitZ();
    const std::size_t count = std::min(k, lists.count(i));
    const int* list = lists.of(i);
    if (count < 3) {
      normals[i] = outward.normalized();
      continue;
    }
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < count; ++j) mean += positions[static_cast<std::size_t>(list[j])];
    mean /= static_cast<double>(count);
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (std::size_t j = 0; j < count; ++j) {
      const Eigen::Vector3d d = positions[static_cast<std::size_t>(list[j])] - mean;
      covariance.noalias() += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(covariance);
    Eigen::Vector3d n = solver.eigenvectors().col(0);
    if (!n.allFinite() || !(n.norm() > 0.0)) n = outward;
    n.normalize();
    if (n.dot(outward) < 0.0) n = -n;
    normals[i] = n;
  }
}

// Plane fit of the first k entries of each list (the point included),
// oriented away from the centroid of all points.
// Each point's fit is its own, so ranges of points are fitted on `threads`
// threads with the same result.
std::vector<Eigen::Vector3d> normals_from_lists(const std::vector<Eigen::Vector3d>& positions,
                                                const Neighbourhoods& lists, std::size_t k, int threads) {
  const PrincipalAxes axes = principal_axes(positions);
  std::vector<Eigen::Vector3d> normals(positions.size());
  over_ranges(positions.size(), threads, [&](std::size_t, std::size_t first, std::size_t last) {
    fit_normals(positions, lists, k, axes.centroid, first, last, normals);
  });
  return normals;
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

// The fitted normal of a member set (faces.h, "Per face").
struct FaceFit {
  Eigen::Vector3d centroid;
  Eigen::Vector3d normal;
  const char* method;
  double rms_residual;
};

FaceFit fit_face(const std::vector<Eigen::Vector3d>& positions, const std::vector<Eigen::Vector3d>& normals,
                 const std::vector<int>& members, const FaceExtractionOptions& options) {
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
  for (int m : members) normal_sum += normals[static_cast<std::size_t>(m)];
  const Eigen::Vector3d mean_normal = normal_sum.normalized();
  const PlaneFit plane = fit_plane(positions, members, mean_normal, options.max_plane_distance);
  FaceFit fit{plane.centroid, plane.normal, "plane_fit", 0.0};
  if (plane.degenerate || angle_between(plane.normal, mean_normal) > options.angle_threshold) {
    fit.normal = mean_normal;
    fit.method = "mean_normal";
  }
  double squared = 0.0;
  for (int m : members) {
    const double d = (positions[static_cast<std::size_t>(m)] - fit.centroid).dot(fit.normal);
    squared += d * d;
  }
  fit.rms_residual = std::sqrt(squared / static_cast<double>(members.size()));
  return fit;
}

// The points that take part: a finite position, and a usable normal when
// the cloud's are used; `original` maps back to the cloud's indices.
struct UsablePoints {
  std::vector<int> original;
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;  // unit; empty until estimated when estimate_normals
};

UsablePoints usable_points(const OrientedCloud& cloud, bool estimate_normals) {
  UsablePoints points;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.positions[i].allFinite()) continue;
    if (!estimate_normals) {
      const Eigen::Vector3d& n = cloud.normals[i];
      if (!n.allFinite() || !(n.norm() > 1e-12)) continue;
      points.normals.push_back(n.normalized());
    }
    points.original.push_back(static_cast<int>(i));
    points.positions.push_back(cloud.positions[i]);
  }
  return points;
}

// The neighbours each point's region grows into (without the point
// itself); estimates the points' normals first when the options ask for it.
Neighbourhoods growth_neighbourhoods(UsablePoints& points, const FaceExtractionOptions& options) {
  NeighbourSearch search(points.positions);
  // One k-nearest search serves both the normal estimation and the growing
  // (the shorter lists are prefixes of the longer).
  const bool shared_search = options.estimate_normals && options.radius == 0.0;
  const auto normal_k = static_cast<std::size_t>(options.normal_neighbours);
  const auto growth_k = static_cast<std::size_t>(options.neighbours);
  const Neighbourhoods found =
      search_neighbours(search, shared_search ? std::max(options.neighbours, options.normal_neighbours)
                                                        : options.neighbours,
                        options.radius, options.threads);
  if (options.estimate_normals) {
    points.normals =
        shared_search
            ? normals_from_lists(points.positions, found, normal_k, options.threads)
            : normals_from_lists(points.positions,
                                 search.nearest(options.normal_neighbours, options.threads),
                                 normal_k, options.threads);
  }
  return without_self(found, options.radius > 0.0 ? 0 : growth_k);
}

// The seeds in the order they are tried: increasing normal spread over the
// neighbourhood, ties by index.
std::vector<int> seeds_by_spread(const std::vector<Eigen::Vector3d>& normals, const Neighbourhoods& neighbourhoods) {
  const std::size_t n = normals.size();
  std::vector<double> spread(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t count = neighbourhoods.count(i);
    if (count == 0) continue;
    double sum = 0.0;
    const int* neighbours = neighbourhoods.of(i);
    for (std::size_t k = 0; k < count; ++k) sum += 1.0 - normals[i].dot(normals[static_cast<std::size_t>(neighbours[k])]);
    spread[i] = sum / static_cast<double>(count);
  }
  std::vector<int> seeds(n);
  std::iota(seeds.begin(), seeds.end(), 0);
  std::stable_sort(seeds.begin(), seeds.end(), [&](int a, int b) {
    return spread[static_cast<std::size_t>(a)] < spread[static_cast<std::size_t>(b)];
  });
  return seeds;
}

// Grows regions one seed at a time; a point belongs to at most one face.
class RegionGrower {
 public:
  RegionGrower(const UsablePoints& points, const Neighbourhoods& neighbourhoods, const FaceExtractionOptions& options)
      : positions_(points.positions),
        normals_(points.normals),
        neighbourhoods_(neighbourhoods),
        options_(options),
        cos_threshold_(std::cos(options.angle_threshold)),
        owner_(points.positions.size(), kUnassigned),
        tried_(points.positions.size(), 0) {}

  // The region of `seed` (untried and unowned), refined against its fitted
  // plane, in `members` with its fit; false when there is none or it has
  // fewer than min_points (its points are free again).
  bool grow(int seed, std::vector<int>& members, FaceFit& fit) {
    const auto s = static_cast<std::size_t>(seed);
    if (owner_[s] != kUnassigned || tried_[s]) return false;
    tried_[s] = 1;
    flood(seed, members);
    fit = refine(members);
    if (members.size() >= static_cast<std::size_t>(options_.min_points)) return true;
    for (int m : members) owner_[static_cast<std::size_t>(m)] = kUnassigned;
    return false;
  }

  // The grown members become face `id`'s.
  void claim(const std::vector<int>& members, int id) {
    for (int m : members) owner_[static_cast<std::size_t>(m)] = id;
  }

 private:
  static constexpr int kUnassigned = -1;
  static constexpr int kGrowing = -2;

  // Breadth first from the seed: a neighbour joins when its normal is within
  // the angle threshold of its neighbour's and of the region's mean normal,
  // and it lies within max_plane_distance of the region's plane so far.
  void flood(int seed, std::vector<int>& members) {
    const auto s = static_cast<std::size_t>(seed);
    members.assign(1, seed);
    owner_[s] = kGrowing;
    Eigen::Vector3d normal_sum = normals_[s];
    Eigen::Vector3d position_sum = positions_[s];
    queue_.assign(1, seed);
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const auto p = static_cast<std::size_t>(queue_[head]);
      const int* neighbours = neighbourhoods_.of(p);
      for (std::size_t k = 0, count = neighbourhoods_.count(p); k < count; ++k) {
        const auto q = static_cast<std::size_t>(neighbours[k]);
        if (owner_[q] != kUnassigned) continue;
        if (normals_[q].dot(normals_[p]) < cos_threshold_) continue;
        const Eigen::Vector3d region_normal = normal_sum.normalized();
        if (normals_[q].dot(region_normal) < cos_threshold_) continue;
        const Eigen::Vector3d centroid = position_sum / static_cast<double>(members.size());
        if (std::abs((positions_[q] - centroid).dot(region_normal)) > options_.max_plane_distance) continue;
        owner_[q] = kGrowing;
        members.push_back(static_cast<int>(q));
        normal_sum += normals_[q];
        position_sum += positions_[q];
        queue_.push_back(static_cast<int>(q));
      }
    }
  }

  // Refinement against the fitted plane, until no member is released.
  FaceFit refine(std::vector<int>& members) {
    FaceFit fit = fit_face(positions_, normals_, members, options_);
    for (;;) {
      const std::size_t before = members.size();
      members.erase(std::remove_if(members.begin(), members.end(),
                                   [&](int m) {
                                     const auto i = static_cast<std::size_t>(m);
                                     const bool keep = normals_[i].dot(fit.normal) >= cos_threshold_ &&
                                                       std::abs((positions_[i] - fit.centroid).dot(fit.normal)) <=
                                                           options_.max_plane_distance;
                                     if (!keep) owner_[i] = kUnassigned;
                                     return !keep;
                                   }),
                    members.end());
      if (members.size() == before || members.empty()) return fit;
      fit = fit_face(positions_, normals_, members, options_);
    }
  }

  const std::vector<Eigen::Vector3d>& positions_;
  const std::vector<Eigen::Vector3d>& normals_;
  const Neighbourhoods& neighbourhoods_;
  const FaceExtractionOptions& options_;
  const double cos_threshold_;
  std::vector<int> owner_;  // face id, or one of the two marks
  std::vector<char> tried_;
  std::vector<int> queue_;
};

// Face `id` of the members (sorted here) and their fit: its boundary, the
// convex hull of the members in the fitted plane, and its area.
Face make_face(int id, std::vector<int>& members, const FaceFit& fit, const UsablePoints& points) {
  Face face;
  face.id = id;
  face.centroid = fit.centroid;
  face.normal = fit.normal;
  face.normal_method = fit.method;
  face.rms_residual = fit.rms_residual;
  const PlaneFrame frame = make_plane_frame(fit.centroid, fit.normal);
  std::vector<Eigen::Vector2d> projected;
  projected.reserve(members.size());
  for (int m : members) {
    const auto i = static_cast<std::size_t>(m);
    projected.push_back(frame.to_plane(points.positions[i]));
    face.max_normal_deviation = std::max(face.max_normal_deviation, angle_between(points.normals[i], fit.normal));
  }
  const Polygon2 hull = convex_hull(std::move(projected));
  face.area = polygon_area(hull);
  for (const Eigen::Vector2d& q : hull) face.boundary.push_back(frame.to_world(q));
  std::sort(members.begin(), members.end());
  face.members.reserve(members.size());
  for (int m : members) face.members.push_back(points.original[static_cast<std::size_t>(m)]);
  return face;
}

}  // namespace

void declare_options(OptionList& list, FaceExtractionOptions& o) {
  list.add("--neighbours", o.neighbours,
           "k nearest neighbours per point, the point itself included (used when --radius is 0)")
      .require([](double k) { return k >= 2.0; }, ">= 2 (the point itself and one more)");
  list.add("--radius", o.radius, "when > 0: neighbours are all points within this distance (m)").non_negative();
  list.add("--angle-threshold", o.angle_threshold,
           "largest angle (rad) of a member's normal to its neighbour's and to the face normal")
      .range(0.0, 3.14159265358979, true, true);
  list.add("--min-points", o.min_points, "smallest number of points of a face").at_least(1);
  list.add("--max-plane-distance", o.max_plane_distance, "largest distance (m) of a member from the face plane")
      .positive();
  list.add("--estimate-normals", o.estimate_normals,
           "estimate normals from the geometry (plane fit of --normal-neighbours points, oriented away from the "
           "centroid), replacing any in the cloud")
      .flag();
  list.add("--normal-neighbours", o.normal_neighbours, "neighbours (the point included) of the normal estimation")
      .at_least(3);
  list.add("--threads", o.threads,
           "threads of the neighbour search and the normal estimation; the output is the same for every count")
      .at_least(1)
      .not_serialised();
}

void FaceExtractionOptions::check() const { check_declared(*this, "face extraction options"); }

Json FaceExtractionOptions::to_json() const { return declared_to_json(*this); }

std::vector<Eigen::Vector3d> estimate_normals(const std::vector<Eigen::Vector3d>& positions, int k) {
  if (positions.empty()) return {};
  NeighbourSearch search(positions);
  return normals_from_lists(positions, search.nearest(k, 1), static_cast<std::size_t>(k), 1);
}

std::vector<std::vector<int>> nearest_neighbours(const std::vector<Eigen::Vector3d>& positions, int k, int threads) {
  TG_DEMAND(k >= 1);
  NeighbourSearch search(positions);
  const Neighbourhoods found = search.nearest(k, threads);
  std::vector<std::vector<int>> lists(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) lists[i].assign(found.of(i), found.of(i) + found.count(i));
  return lists;
}

FaceSet extract_faces(const OrientedCloud& cloud, const FaceExtractionOptions& options) {
  options.check();
  if (!cloud.consistent()) throw InputError("the cloud's properties do not have one entry per point");
  if (!cloud.has_normals() && !options.estimate_normals && !cloud.empty()) {
    throw InputError("the cloud has no normals (use --estimate-normals to estimate them from the geometry)");
  }
  FaceSet result;
  result.point_count = cloud.size();
  result.normals = options.estimate_normals ? "estimated" : "given";
  result.options = options.to_json();
  UsablePoints points = usable_points(cloud, options.estimate_normals);
  const PrincipalAxes axes = principal_axes(points.positions);
  result.cloud_centroid = axes.centroid;
  result.principal_component = axes.first();
  result.principal_variances = axes.variances;
  result.unassigned_count = cloud.size();
  if (points.positions.empty()) return result;

  const Neighbourhoods neighbourhoods = growth_neighbourhoods(points, options);
  RegionGrower grower(points, neighbourhoods, options);
  std::vector<int> members;
  FaceFit fit;
  for (const int seed : seeds_by_spread(points.normals, neighbourhoods)) {
    if (!grower.grow(seed, members, fit)) continue;
    const int id = static_cast<int>(result.faces.size());
    grower.claim(members, id);
    result.unassigned_count -= members.size();
    result.faces.push_back(make_face(id, members, fit, points));
  }
  std::stable_sort(result.faces.begin(), result.faces.end(), [](const Face& a, const Face& b) {
    return a.area > b.area || (a.area == b.area && a.id < b.id);
  });
  return result;
}

}  // namespace tg
