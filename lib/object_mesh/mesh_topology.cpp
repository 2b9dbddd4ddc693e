#include "object_mesh/mesh_topology.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace tg {

double signed_volume(const TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (const auto& tri : mesh.triangles)
    six_volume += mesh.vertices[tri[0]].dot(mesh.vertices[tri[1]].cross(mesh.vertices[tri[2]]));
  return six_volume / 6.0;
}

MeshTopology mesh_topology(const TriangleMesh& mesh) {
  MeshTopology topology;
  // Each directed half-edge as (low, high, direction): sorting groups the
  // uses of one undirected edge together.
  struct HalfEdge {
    std::int64_t low;
    std::int64_t high;
    bool forward;  // low -> high
    bool operator<(const HalfEdge& other) const {
      if (low != other.low) return low < other.low;
      if (high != other.high) return high < other.high;
      return forward < other.forward;
    }
  };
  std::vector<HalfEdge> half_edges;
  half_edges.reserve(3 * mesh.triangle_count());
  std::vector<char> used(mesh.vertex_count(), 0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0] || !(triangle_area(mesh, t) > 0.0))
      ++topology.degenerate_triangles;
    for (int k = 0; k < 3; ++k) {
      const int from = tri[k];
      const int to = tri[(k + 1) % 3];
      used[from] = 1;
      half_edges.push_back({std::min(from, to), std::max(from, to), from < to});
    }
  }
  topology.unused_vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
  std::sort(half_edges.begin(), half_edges.end());
  for (std::size_t i = 0; i < half_edges.size();) {
    std::size_t j = i;
    std::size_t forward = 0;
    while (j < half_edges.size() && half_edges[j].low == half_edges[i].low && half_edges[j].high == half_edges[i].high) {
      forward += half_edges[j].forward ? 1 : 0;
      ++j;
    }
    const std::size_t uses = j - i;
    ++topology.edges;
    if (uses == 1) {
      ++topology.boundary_edges;
    } else if (uses > 2) {
      ++topology.non_manifold_edges;
    } else if (forward != 1) {
      ++topology.inconsistent_edges;
    }
    i = j;
  }
  topology.signed_volume = signed_volume(mesh);
  return topology;
}

std::string topology_problems(const MeshTopology& topology) {
  std::string text;
  const auto add = [&](const std::string& part) { text += (text.empty() ? "" : "; ") + part; };
  if (topology.edges == 0) return "no edges (an empty mesh)";
  if (topology.boundary_edges > 0) add("not closed: " + std::to_string(topology.boundary_edges) + " boundary edges (holes)");
  if (topology.non_manifold_edges > 0) {
    add("not manifold: " + std::to_string(topology.non_manifold_edges) + " edges shared by three or more triangles");
  }
  if (topology.inconsistent_edges > 0) {
    add("not consistently oriented: " + std::to_string(topology.inconsistent_edges) + " edges with a flipped neighbour");
  }
  if (topology.closed() && !topology.outward()) add("inside out (the normals point inward)");
  return text;
}

}  // namespace tg
