#include "approach/point_index.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace tg {
namespace {

constexpr std::size_t kLeafSize = 8;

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
  // k_nearest(query, 1) without its allocations: the same visiting order and
  // the same (distance squared, index) ordering, so the same answer.
  if (root_ < 0) return false;
  Candidate best{std::numeric_limits<double>::infinity(), std::numeric_limits<std::size_t>::max()};
  bool found = false;
  int stack[kStackSize];
  int top = 0;
  stack[top++] = root_;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (box_distance_squared(query, node.box_min, node.box_max) > (found ? best.first : std::numeric_limits<double>::infinity())) continue;
    if (node.axis < 0) {
      for (std::size_t i = node.begin; i < node.end; ++i) {
        const Candidate c{(points_[order_[i]] - query).squaredNorm(), order_[i]};
        if (!found || c < best) {
          best = c;
          found = true;
        }
      }
      continue;
    }
    const bool query_left = query[node.axis] < node.split;
    stack[top++] = query_left ? node.right : node.left;
    stack[top++] = query_left ? node.left : node.right;
  }
  if (!found) return false;
  index = best.second;
  distance = (points_[index] - query).norm();
  return true;
}

std::vector<std::size_t> PointIndex::k_nearest(const Eigen::Vector3d& query, std::size_t k) const {
  std::vector<Candidate> best;  // sorted ascending, at most k
  if (root_ < 0 || k == 0) return {};
  const auto worst = [&]() {
    return best.size() < k ? std::numeric_limits<double>::infinity() : best.back().first;
  };
  best.reserve(k + 1);
  int stack[kStackSize];
  int top = 0;
  stack[top++] = root_;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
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
    stack[top++] = query_left ? node.right : node.left;
    stack[top++] = query_left ? node.left : node.right;
  }
  std::vector<std::size_t> indices;
  indices.reserve(best.size());
  for (const Candidate& c : best) indices.push_back(c.second);
  return indices;
}

std::vector<std::size_t> PointIndex::within(const Eigen::Vector3d& query, double radius) const {
  std::vector<std::size_t> found;
  visit_within(query, radius, [&found](std::size_t i) {
    found.push_back(i);
    return true;
  });
  std::sort(found.begin(), found.end());
  return found;
}

bool PointIndex::any_within(const Eigen::Vector3d& query, double radius) const {
  bool any = false;
  visit_within(query, radius, [&any](std::size_t) {
    any = true;
    return false;
  });
  return any;
}

}  // namespace tg
