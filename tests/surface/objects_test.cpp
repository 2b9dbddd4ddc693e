// The bundled object models (data/objects/README.md): each a closed, outward
// solid with its origin at its bounding-box centre and the documented size.
#include <gtest/gtest.h>

#include <string>

#include "core/mesh_io.h"
#include "surface/mesh_topology.h"

namespace tg {
namespace {

struct ObjectFacts {
  const char* file;
  std::size_t triangles_min;
  std::size_t triangles_max;
  Eigen::Vector3d size;    // bounding box (m); negative = unchecked
  double size_tolerance;   // m
  double centre_tolerance; // m: |bounding-box centre|
};

// gtest prints the parameter in test names and failures: the file says it all.
void PrintTo(const ObjectFacts& facts, std::ostream* out) { *out << facts.file; }

class BundledObject : public ::testing::TestWithParam<ObjectFacts> {};

TEST_P(BundledObject, IsAClosedOutwardSolidCentredWithItsSize) {
  const ObjectFacts& facts = GetParam();
  const TriangleMesh mesh = read_mesh(std::string(TOUCHGRASP_SOURCE_DIR) + "/data/objects/" + facts.file);
  EXPECT_GE(mesh.triangle_count(), facts.triangles_min);
  EXPECT_LE(mesh.triangle_count(), facts.triangles_max);
  const MeshTopology topology = mesh_topology(mesh);
  EXPECT_EQ(topology.boundary_edges, 0u);
  EXPECT_EQ(topology.non_manifold_edges, 0u);
  EXPECT_EQ(topology.inconsistent_edges, 0u);
  EXPECT_EQ(topology.degenerate_triangles, 0u);
  EXPECT_EQ(topology.unused_vertices, 0u);
  EXPECT_TRUE(topology.closed());
  EXPECT_GT(topology.signed_volume, 0.0);
  Eigen::Vector3d lo, hi;
  bounding_box(mesh, lo, hi);
  EXPECT_LT((0.5 * (lo + hi)).norm(), facts.centre_tolerance) << "bounding-box centre " << (0.5 * (lo + hi)).transpose();
  const Eigen::Vector3d size = hi - lo;
  for (int k = 0; k < 3; ++k) {
    if (facts.size[k] >= 0) {
      EXPECT_NEAR(size[k], facts.size[k], facts.size_tolerance) << "axis " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Objects, BundledObject,
    // Float storage (bunny.ply) rounds the centre by nanometres; the simulation
    // copy keeps the original's frame (it must coincide with it), so its own
    // box centre is off by up to its deviation.
    ::testing::Values(ObjectFacts{"sphere.off", 5120, 5120, {0.08, 0.08, 0.08}, 1e-4, 1e-12},
                      ObjectFacts{"box.off", 12, 12, {0.05, 0.07, 0.15}, 1e-12, 1e-12},
                      ObjectFacts{"cylinder.off", 256, 256, {0.06, 0.06, 0.12}, 1e-12, 1e-12},
                      ObjectFacts{"receiver.off", 20, 2000, {0.20, 0.05, -1}, 1e-12, 1e-12},
                      ObjectFacts{"bunny.ply", 75408, 75408, {0.12, -1, -1}, 1e-6, 1e-8},
                      ObjectFacts{"bunny_sim.ply", 5000, 8000, {0.12, -1, -1}, 1e-3, 1e-3}),
    [](const ::testing::TestParamInfo<ObjectFacts>& info) {
      std::string name = info.param.file;
      for (char& c : name)
        if (c == '.') c = '_';
      return name;
    });

}  // namespace
}  // namespace tg
