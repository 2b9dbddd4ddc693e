// The bundled object models (data/objects/README.md): each a closed, outward
// solid with its origin at its bounding-box centre and the documented size.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/mesh_io.h"
#include "object_mesh/mesh_topology.h"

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

// The procedural development and test shapes (docs/objects.md): closed,
// outward, modest, centred (float PLY: to a few nanometres), each with a
// scene of the same name.
TEST(ShapeSets, EveryShapeIsAClosedOutwardSolidWithAScene) {
  const std::filesystem::path data = std::filesystem::path(TOUCHGRASP_SOURCE_DIR) / "data";
  std::size_t dev = 0, test = 0;
  for (const char* set : {"dev", "test"}) {
    for (const auto& entry : std::filesystem::directory_iterator(data / "objects" / set)) {
      SCOPED_TRACE(entry.path().string());
      const TriangleMesh mesh = read_mesh(entry.path().string());
      const MeshTopology topology = mesh_topology(mesh);
      EXPECT_TRUE(topology.outward());
      EXPECT_EQ(topology.degenerate_triangles, 0u);
      EXPECT_LT(mesh.triangle_count(), 5000u);
      Eigen::Vector3d lo, hi;
      bounding_box(mesh, lo, hi);
      EXPECT_LT((0.5 * (lo + hi)).norm(), 1e-7);
      EXPECT_LE((hi - lo).minCoeff(), 0.10);  // hand-sized: some extent fits the span
      EXPECT_TRUE(std::filesystem::is_regular_file(data / "scenes" / set / (entry.path().stem().string() + ".json")));
      ++(std::string(set) == "dev" ? dev : test);
    }
  }
  EXPECT_GE(dev, 20u);
  EXPECT_GE(test, 5u);
}

// The YCB scans (data/objects/ycb/README.md): read from OBJ, closed, under
// 1.5 MB, with the documented extents (1 mm).
TEST(YcbObjects, ReadClosedSmallWithTheirExtents) {
  const std::filesystem::path folder = std::filesystem::path(TOUCHGRASP_SOURCE_DIR) / "data/objects/ycb";
  const std::pair<const char*, Eigen::Vector3d> objects[] = {
      {"tomato_soup_can.obj", {0.068, 0.068, 0.102}}, {"foam_brick.obj", {0.075, 0.090, 0.054}},
      {"mustard_bottle.obj", {0.096, 0.058, 0.192}},  {"banana.obj", {0.196, 0.079, 0.038}},
      {"cracker_box.obj", {0.072, 0.164, 0.213}}};
  for (const auto& [file, extent] : objects) {
    SCOPED_TRACE(file);
    EXPECT_LT(std::filesystem::file_size(folder / file), 1500000u);
    const TriangleMesh mesh = read_mesh((folder / file).string());
    EXPECT_EQ(mesh.triangle_count(), 15728u);
    EXPECT_TRUE(mesh_topology(mesh).outward());
    Eigen::Vector3d lo, hi;
    bounding_box(mesh, lo, hi);
    EXPECT_LT(((hi - lo) - extent).cwiseAbs().maxCoeff(), 1e-3);
  }
}

}  // namespace
}  // namespace tg
