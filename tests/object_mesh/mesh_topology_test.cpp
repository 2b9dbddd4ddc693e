#include "object_mesh/mesh_topology.h"

#include <gtest/gtest.h>

#include "support/test_meshes.h"

namespace tg {
namespace {

TEST(MeshTopology, BoxAndSphereAreClosedOutwardSolids) {
  const MeshTopology box = mesh_topology(testing::box_mesh(0.05, 0.07, 0.15));
  EXPECT_TRUE(box.closed());
  EXPECT_TRUE(box.outward());
  EXPECT_EQ(box.edges, 18u);
  EXPECT_NEAR(box.signed_volume, 0.05 * 0.07 * 0.15, 1e-15);
  const MeshTopology sphere = mesh_topology(testing::sphere_mesh(1.0, 3));
  EXPECT_TRUE(sphere.outward());
  EXPECT_EQ(sphere.unused_vertices, 0u);
}

TEST(MeshTopology, InwardMeshIsClosedButNotOutward) {
  TriangleMesh mesh = testing::box_mesh(1, 1, 1);
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  const MeshTopology topology = mesh_topology(mesh);
  EXPECT_TRUE(topology.closed());
  EXPECT_FALSE(topology.outward());
  EXPECT_LT(topology.signed_volume, 0.0);
}

TEST(MeshTopology, FlippedTriangleHoleAndNonManifoldEdgeAreFound) {
  TriangleMesh flipped = testing::box_mesh(1, 1, 1);
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  EXPECT_EQ(mesh_topology(flipped).inconsistent_edges, 3u);
  EXPECT_FALSE(mesh_topology(flipped).closed());

  TriangleMesh holed = testing::box_mesh(1, 1, 1);
  holed.triangles.pop_back();
  EXPECT_EQ(mesh_topology(holed).boundary_edges, 3u);
  EXPECT_FALSE(mesh_topology(holed).closed());

  TriangleMesh fin = testing::box_mesh(1, 1, 1);
  fin.vertices.push_back({0, 0, 5});
  fin.triangles.push_back({0, 1, 8});  // a third triangle on edge 0-1
  EXPECT_EQ(mesh_topology(fin).non_manifold_edges, 1u);
  EXPECT_FALSE(mesh_topology(fin).closed());
}

TEST(MeshTopology, DegenerateTrianglesAndUnusedVerticesAreCounted) {
  TriangleMesh mesh = testing::box_mesh(1, 1, 1);
  mesh.vertices.push_back({9, 9, 9});
  mesh.triangles.push_back({0, 0, 1});
  const MeshTopology topology = mesh_topology(mesh);
  EXPECT_EQ(topology.degenerate_triangles, 1u);
  EXPECT_EQ(topology.unused_vertices, 1u);
}

}  // namespace
}  // namespace tg
