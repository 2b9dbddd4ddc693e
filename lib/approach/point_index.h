#pragma once
// A static kd-tree over 3D points for the collision checker: nearest
// neighbour, k nearest and radius queries. Built once, then only read, so a
// const index can be queried from several threads at once (OMPL may check
// states in parallel). Ties between equally distant points are broken by the
// lower point index, which keeps every query deterministic.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace tg {

class PointIndex {
 public:
  // Inputs:
  //   points  #P positions (metres); copied
  explicit PointIndex(std::vector<Eigen::Vector3d> points);

  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  const Eigen::Vector3d& point(std::size_t i) const { return points_[i]; }

  // Index of the point nearest to `query`, and its distance; false when empty.
  bool nearest(const Eigen::Vector3d& query, std::size_t& index, double& distance) const;
  // Up to k nearest point indices, nearest first.
  std::vector<std::size_t> k_nearest(const Eigen::Vector3d& query, std::size_t k) const;
  // Indices of every point within `radius` of `query` (inclusive), in index order.
  std::vector<std::size_t> within(const Eigen::Vector3d& query, double radius) const;
  // True when some point lies within `radius` of `query` (stops at the first).
  bool any_within(const Eigen::Vector3d& query, double radius) const;
  // Calls visit(i) for every point i within `radius` of `query` (inclusive),
  // in no particular order, without allocating; stops as soon as visit
  // returns false. For callers that need neither the list nor its order
  // (a minimum, an "is there one").
  template <class Visit>
  void visit_within(const Eigen::Vector3d& query, double radius, Visit&& visit) const;

 private:
  struct Node {
    int axis = -1;          // split axis, -1 for a leaf
    double split = 0.0;     // split coordinate
    int left = -1, right = -1;
    std::size_t begin = 0, end = 0;  // range in order_ for a leaf
    Eigen::Vector3d box_min, box_max;  // bounds of the points below this node
  };
  int build(std::size_t begin, std::size_t end);
  static double box_distance_squared(const Eigen::Vector3d& q, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    return ((lo - q).cwiseMax(0.0) + (q - hi).cwiseMax(0.0)).squaredNorm();
  }
  // Depth-first traversals keep at most one pending node per level plus
  // one: a fixed stack covers any tree of up to 2^100 leaves.
  static constexpr int kStackSize = 128;

  std::vector<Eigen::Vector3d> points_;
  std::vector<std::size_t> order_;  // point indices, leaves own contiguous ranges
  std::vector<Node> nodes_;
  int root_ = -1;
};

template <class Visit>
void PointIndex::visit_within(const Eigen::Vector3d& query, double radius, Visit&& visit) const {
  if (root_ < 0 || radius < 0.0) return;
  const double r2 = radius * radius;
  int stack[kStackSize];
  int top = 0;
  stack[top++] = root_;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (box_distance_squared(query, node.box_min, node.box_max) > r2) continue;
    if (node.axis < 0) {
      for (std::size_t i = node.begin; i < node.end; ++i)
        if ((points_[order_[i]] - query).squaredNorm() <= r2 && !visit(order_[i])) return;
      continue;
    }
    const bool query_left = query[node.axis] < node.split;
    stack[top++] = query_left ? node.right : node.left;
    stack[top++] = query_left ? node.left : node.right;
  }
}

}  // namespace tg
