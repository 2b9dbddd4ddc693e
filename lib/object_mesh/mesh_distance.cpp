#include "object_mesh/mesh_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace tg {

namespace {
// Leaves hold at most this many triangles: small enough that the box test
// prunes well, large enough that the tree stays shallow.
constexpr std::int32_t kLeafSize = 4;

double box_squared_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.squaredNorm();
}
}  // namespace

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;

  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double denominator = d1 - d3;
    return denominator > 0.0 ? Eigen::Vector3d(a + (d1 / denominator) * ab) : a;
  }

  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double denominator = d2 - d6;
    return denominator > 0.0 ? Eigen::Vector3d(a + (d2 / denominator) * ac) : a;
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double denominator = (d4 - d3) + (d5 - d6);
    return denominator > 0.0 ? Eigen::Vector3d(b + ((d4 - d3) / denominator) * (c - b)) : b;
  }

  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {
    // Degenerate (collinear) triangle that fell through: the nearest of its edges.
    const Eigen::Vector3d candidates[3] = {closest_point_on_triangle(p, a, b, b), closest_point_on_triangle(p, b, c, c),
                                           closest_point_on_triangle(p, c, a, a)};
    return *std::min_element(std::begin(candidates), std::end(candidates),
                             [&](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
                               return (x - p).squaredNorm() < (y - p).squaredNorm();
                             });
  }
  const double v = vb / sum;
  const double w = vc / sum;
  return a + ab * v + ac * w;
}

MeshDistance::MeshDistance(const TriangleMesh& mesh) : mesh_(mesh) {
  if (mesh_.triangles.empty()) throw InputError("mesh distance: the mesh has no triangles");
  const auto count = static_cast<std::int32_t>(mesh_.triangle_count());
  normals_.resize(count);
  order_.resize(count);
  std::vector<Eigen::Vector3d> centroids(count);
  for (std::int32_t t = 0; t < count; ++t) {
    const auto& tri = mesh_.triangles[t];
    for (int corner : tri) TG_DEMAND(corner >= 0 && static_cast<std::size_t>(corner) < mesh_.vertex_count());
    centroids[t] = (mesh_.vertices[tri[0]] + mesh_.vertices[tri[1]] + mesh_.vertices[tri[2]]) / 3.0;
    normals_[t] = triangle_normal(mesh_, t);
    order_[t] = t;
  }
  nodes_.reserve(2 * (count / kLeafSize + 1));
  build(0, count, centroids);
}

std::int32_t MeshDistance::build(std::int32_t first, std::int32_t count, std::vector<Eigen::Vector3d>& centroids) {
  const auto index = static_cast<std::int32_t>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  Eigen::Vector3d centroid_lo = lo;
  Eigen::Vector3d centroid_hi = hi;
  for (std::int32_t i = first; i < first + count; ++i) {
    const auto& tri = mesh_.triangles[order_[i]];
    for (int corner : tri) {
      lo = lo.cwiseMin(mesh_.vertices[corner]);
      hi = hi.cwiseMax(mesh_.vertices[corner]);
    }
    centroid_lo = centroid_lo.cwiseMin(centroids[order_[i]]);
    centroid_hi = centroid_hi.cwiseMax(centroids[order_[i]]);
  }
  nodes_[index].min_corner = lo;
  nodes_[index].max_corner = hi;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  // Median split along the longest extent of the centroids: balanced depth
  // whatever the triangle distribution.
  int axis = 0;
  (centroid_hi - centroid_lo).maxCoeff(&axis);
  const std::int32_t half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](std::int32_t x, std::int32_t y) {
                     if (centroids[x][axis] != centroids[y][axis]) return centroids[x][axis] < centroids[y][axis];
                     return x < y;
                   });
  const std::int32_t left = build(first, half, centroids);
  const std::int32_t right = build(first + half, count - half, centroids);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

ClosestPoint MeshDistance::closest(const Eigen::Vector3d& query) const {
  ClosestPoint best;
  double best_squared = std::numeric_limits<double>::infinity();
  // Depth is about log2(n / kLeafSize) + 1; 64 entries cover any mesh that fits in memory.
  std::int32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    // Strictly farther only: a box at exactly the best distance may hold a tie of lower index.
    if (box_squared_distance(query, node.min_corner, node.max_corner) > best_squared) continue;
    if (node.left < 0) {
      for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
        const std::int32_t t = order_[i];
        const auto& tri = mesh_.triangles[t];
        const Eigen::Vector3d p =
            closest_point_on_triangle(query, mesh_.vertices[tri[0]], mesh_.vertices[tri[1]], mesh_.vertices[tri[2]]);
        const double squared = (p - query).squaredNorm();
        // Ties go to the lower triangle index, so results do not depend on the tree.
        if (squared < best_squared || (squared == best_squared && t < best.triangle)) {
          best_squared = squared;
          best.point = p;
          best.triangle = t;
        }
      }
      continue;
    }
    // Visit the nearer child first (pushed last) so the bound tightens early.
    const Node& l = nodes_[node.left];
    const Node& r = nodes_[node.right];
    const double dl = box_squared_distance(query, l.min_corner, l.max_corner);
    const double dr = box_squared_distance(query, r.min_corner, r.max_corner);
    TG_DEMAND(top + 2 <= 64);
    if (dl < dr) {
      stack[top++] = node.right;
      stack[top++] = node.left;
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  best.distance = std::sqrt(best_squared);
  best.normal = normals_[best.triangle];
  return best;
}

}  // namespace tg
