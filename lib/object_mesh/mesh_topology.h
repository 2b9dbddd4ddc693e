#pragma once
// Is a mesh a closed, consistently oriented, outward-facing solid? The checks
// every bundled object model passes (tests/object_mesh/objects_test.cpp) and that
// `inspect` reports for any mesh.

#include <cstddef>
#include <string>

#include "core/mesh.h"

namespace tg {

struct MeshTopology {
  std::size_t edges = 0;                  // undirected edges
  std::size_t boundary_edges = 0;         // used by one triangle only (a hole)
  std::size_t non_manifold_edges = 0;     // used by three or more triangles
  std::size_t inconsistent_edges = 0;     // two triangles traverse it in the same direction (a flipped neighbour)
  std::size_t degenerate_triangles = 0;   // zero area or a repeated corner
  std::size_t unused_vertices = 0;        // referenced by no triangle
  double signed_volume = 0.0;             // m^3, divergence theorem; > 0 for an outward closed mesh

  // Every edge shared by exactly two triangles traversing it in opposite
  // directions (watertight and consistently oriented).
  bool closed() const {
    return edges > 0 && boundary_edges == 0 && non_manifold_edges == 0 && inconsistent_edges == 0;
  }
  // Closed and oriented with the normals pointing out of the enclosed volume.
  bool outward() const { return closed() && signed_volume > 0.0; }
};

MeshTopology mesh_topology(const TriangleMesh& mesh);

// What keeps a mesh from being a closed outward solid, in words ("not
// closed: 42 boundary edges (holes); not manifold: 3 edges of three or more
// triangles"); empty when it is one.
std::string topology_problems(const MeshTopology& topology);

// Signed volume enclosed by the triangles (sum of tetrahedra with the origin).
double signed_volume(const TriangleMesh& mesh);

}  // namespace tg
