#include "plan/point_index.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace tg {
namespace {

constexpr std::size_t kLeafSize = 8;

// Squared distance from q to the axis-aligned box [lo, hi].
double box_distance_squared(const Eigen::Vector3d& q, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d below = (lo - q).cwiseMax(0.0);
  const Eigen::Vector3d above = (q - hi).cwiseMax(0.0);
  return (below + above).squaredNorm();
}

// (distance squared, index) ordered lexicographically: deterministic ties.
using Candidate = std::pair<double, std::size_t>;

}  // namespace

PointIndex::PointIndex(std::vector<Eigen::Vector3d> points) : points_(std::move(points)) {
  order_.resize(points_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
  if (!points_.empty()) {
    nodes_.reserve(2 * points_.size() / kLeafSize + 2);
    root_ = build(0, points_.size());
  }
}

int PointIndex::build(std::size_t begin, std::size_t end) {
  Node node;
  node.box_min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  node.box_max = -node.box_min;
  for (std::size_t i = begin; i < end; ++i) {
    node.box_min = node.box_min.cwiseMin(points_[order_[i]]);
    node.box_max = node.box_max.cwiseMax(points_[order_[i]]);
  }
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (end - begin <= kLeafSize) {
    nodes_[id].begin = begin;
    nodes_[id].end = end;
    return id;
  }
  int axis = 0;
  (node.box_max - node.box_min).maxCoeff(&axis);
  const std::size_t middle = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                   [&](std::size_t a, std::size_t b) {
                     const double pa = points_[a][axis], pb = points_[b][axis];
                     return pa < pb || (pa == pb && a < b);
                   });
  const int left = build(begin, middle);
  const int right = build(middle, end);
  nodes_[id].axis = axis;
  nodes_[id].split = points_[order_[middle]][axis];
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

bool PointIndex::nearest(const Eigen::Vector3d& query, std::size_t& index, double& distance) const {
  const std::vector<std::size_t> found = k_nearest(query, 1);
  if (found.empty()) return false;
  index = found.front();
  distance = (points_[index] - query).norm();
  return true;
}

std::vector<std::size_t> PointIndex::k_nearest(const Eigen::Vector3d& query, std::size_t k) const {
  std::vector<Candidate> best;  // sorted ascending, at most k
  if (root_ < 0 || k == 0) return {};
  const auto worst = [&]() {
    return best.size() < k ? std::numeric_limits<double>::infinity() : best.back().first;
  };
  std::vector<int> stack{root_};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (box_distance_squared(query, node.box_min, node.box_max) > worst()) continue;
    if (node.axis < 0) {
      for (std::size_t i = node.begin; i < node.end; ++i) {
        const Candidate c{(points_[order_[i]] - query).squaredNorm(), order_[i]};
        if (best.size() == k && !(c < best.back())) continue;
        best.insert(std::upper_bound(best.begin(), best.end(), c), c);
        if (best.size() > k) best.pop_back();
      }
      continue;
    }
    // Visit the near side first (pushed last).
    const bool query_left = query[node.axis] < node.split;
    stack.push_back(query_left ? node.right : node.left);
    stack.push_back(query_left ? node.left : node.right);
  }
  std::vector<std::size_t> indices;
  indices.reserve(best.size());
  for (const Candidate& c : best) indices.push_back(c.second);
  return indices;
}

std::vector<std::size_t> PointIndex::within(const Eigen::Vector3d& query, double radius) const {
  std::vector<std::size_t> found;
  if (root_ < 0 || radius < 0.0) return found;
  const double r2 = radius * radius;
  std::vector<int> stack{root_};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (box_distance_squared(query, node.box_min, node.box_max) > r2) continue;
    if (node.axis < 0) {
      for (std::size_t i = node.begin; i < node.end; ++i)
        if ((points_[order_[i]] - query).squaredNorm() <= r2) found.push_back(order_[i]);
      continue;
    }
    stack.push_back(node.left);
    stack.push_back(node.right);
  }
  std::sort(found.begin(), found.end());
  return found;
}

bool PointIndex::any_within(const Eigen::Vector3d& query, double radius) const {
  if (root_ < 0 || radius < 0.0) return false;
  const double r2 = radius * radius;
  std::vector<int> stack{root_};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (box_distance_squared(query, node.box_min, node.box_max) > r2) continue;
    if (node.axis < 0) {
      for (std::size_t i = node.begin; i < node.end; ++i)
        if ((points_[order_[i]] - query).squaredNorm() <= r2) return true;
      continue;
    }
    const bool query_left = query[node.axis] < node.split;
    stack.push_back(query_left ? node.right : node.left);
    stack.push_back(query_left ? node.left : node.right);
  }
  return false;
}

}  // namespace tg
