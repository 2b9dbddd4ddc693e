#include "object_mesh/shapes.h"

#include <gtest/gtest.h>


#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "support/test_meshes.h"
#include "object_mesh/mesh_topology.h"
#include "object_mesh/simplify.h"
#include "object_mesh/simulation_copy.h"

namespace tg {
namespace {

// Every kind, three seeds: a closed outward solid of modest size, centred
// on its bounding box, hand-sized (some extent fits the 10 cm span, none
// longer than 20 cm).
TEST(Shapes, EveryKindIsAClosedOutwardHandSizedSolid) {
  for (const std::string& kind : shape_kinds()) {
    for (std::uint64_t seed : {1u, 2u, 101u}) {
      SCOPED_TRACE(kind + " seed " + std::to_string(seed));
      const Shape shape = make_shape(kind, seed);
      const MeshTopology topology = mesh_topology(shape.mesh);
      EXPECT_TRUE(topology.outward()) << topology_problems(topology);
      EXPECT_EQ(topology.degenerate_triangles, 0u);
      EXPECT_EQ(topology.unused_vertices, 0u);
      EXPECT_LT(shape.mesh.triangle_count(), 5000u);
      Eigen::Vector3d low, high;
      bounding_box(shape.mesh, low, high);
      EXPECT_LT((low + high).norm(), 1e-12);
      EXPECT_LE((high - low).minCoeff(), 0.10);
      EXPECT_LE((high - low).maxCoeff(), 0.20);
      EXPECT_GE((high - low).minCoeff(), 0.015);
      EXPECT_FALSE(shape.description.empty());
    }
  }
}

TEST(Shapes, SameSeedSameMeshOtherSeedOtherMesh) {
  for (const std::string& kind : shape_kinds()) {
    const Shape a = make_shape(kind, 7), b = make_shape(kind, 7), c = make_shape(kind, 8);
    EXPECT_EQ(a.mesh.vertices, b.mesh.vertices) << kind;
    EXPECT_EQ(a.mesh.triangles, b.mesh.triangles) << kind;
    EXPECT_NE(a.description, c.description) << kind;
  }
}

TEST(Shapes, VolumesMatchTheirFormulas) {
  // A cylinder of 48 segments and a 1 cm voxel L-shape: volumes from their descriptions' dimensions.
  const Shape l_shape = make_shape("l-shape", 1);
  double length = 0, height = 0, depth = 0, width = 0;
  ASSERT_EQ(std::sscanf(l_shape.description.c_str(), "L-shape %lf x %lf x %lf m, arms %lf", &length, &height, &depth,
                        &width), 4);
  EXPECT_NEAR(signed_volume(l_shape.mesh), depth * (width * height + (length - width) * width), 1e-12);
  const Shape torus = make_shape("torus", 1);
  double major = 0, minor = 0;
  ASSERT_EQ(std::sscanf(torus.description.c_str(), "torus radius %lf m, tube radius %lf", &major, &minor), 2);
  EXPECT_NEAR(signed_volume(torus.mesh), 2 * M_PI * M_PI * major * minor * minor,
              0.05 * 2 * M_PI * M_PI * major * minor * minor);
}

TEST(Shapes, UnknownKindNamesTheKnownOnes) {
  try {
    make_shape("blob", 1);
    FAIL() << "no exception";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("unknown shape kind \"blob\" (known: superquadric"), std::string::npos);
  }
}

TEST(MeshTopology, ProblemsInWords) {
  TriangleMesh box = testing::box_mesh(0.1, 0.1, 0.1);
  EXPECT_EQ(topology_problems(mesh_topology(box)), "");
  box.triangles.pop_back();
  EXPECT_EQ(topology_problems(mesh_topology(box)), "not closed: 3 boundary edges (holes)");
  TriangleMesh fin = testing::box_mesh(0.1, 0.1, 0.1);
  fin.vertices.emplace_back(0.3, 0.0, 0.0);
  fin.triangles.push_back({0, 1, static_cast<int>(fin.vertices.size() - 1)});
  EXPECT_NE(topology_problems(mesh_topology(fin)).find("not manifold: 1 edges shared by three or more triangles"),
            std::string::npos);
}

TEST(ConvexHull, OfAnOpenBoxIsTheClosedBox) {
  TriangleMesh open_box = testing::box_mesh(0.1, 0.2, 0.3);
  open_box.triangles.resize(10);  // the +x face removed: a hole
  const TriangleMesh hull = convex_hull(open_box);
  EXPECT_TRUE(mesh_topology(hull).outward());
  EXPECT_NEAR(signed_volume(hull), 0.1 * 0.2 * 0.3, 1e-12);
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  flat.triangles = {{0, 1, 2}, {1, 3, 2}};
  EXPECT_TRUE(convex_hull(flat).empty());
}

// convex_hull_3 lists the same hull in another order from call to call (its
// order follows the memory it was given); summed in another order, the mass
// properties of the hull (an open mesh's, the executor's preview model's)
// differed in their last bits between runs. The hull must be the same, bit
// for bit, on every call.
TEST(ConvexHull, IsTheSameOnEveryCall) {
  // Points of a sphere of 4 cm rounded to a 2 mm grid, as a tactile sensor's
  // taxels quantise contacts: many coplanar facets, whose triangulation is
  // the hull's free choice.
  TriangleMesh grid;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < 600; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / 600;
    const double r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d p = 0.04 * Eigen::Vector3d(r * std::cos(golden * i), r * std::sin(golden * i), z);
    grid.vertices.push_back((p / 0.002).array().round().matrix() * 0.002);
  }
  const TriangleMesh first = convex_hull(grid);
  ASSERT_FALSE(first.empty());
  for (int call = 2; call <= 6; ++call) {
    const TriangleMesh hull = convex_hull(grid);
    EXPECT_EQ(hull.vertices, first.vertices) << "call " << call;
    EXPECT_EQ(hull.triangles, first.triangles) << "call " << call;
    EXPECT_EQ(signed_volume(hull), signed_volume(first)) << "call " << call;
  }
}

// A cache folder of its own for one test, emptied, and the cache turned on
// whatever the caller's environment says; removed again at the end.
class TestCacheFolder {
 public:
  explicit TestCacheFolder(const std::string& name) : path(std::filesystem::path(::testing::TempDir()) / name) {
    std::filesystem::remove_all(path);
    ::unsetenv("TOUCHGRASP_NO_CACHE");
    ::setenv("TOUCHGRASP_CACHE_DIR", path.c_str(), 1);
  }
  ~TestCacheFolder() {
    ::unsetenv("TOUCHGRASP_CACHE_DIR");
    std::filesystem::remove_all(path);
  }
  const std::filesystem::path path;
};

// The drawing tools' simplification is simplify_mesh's, bit for bit,
// whether made or read from the cache; a mesh below the target is kept.
TEST(SimulationCopy, CachedSimplificationIsSimplifyMeshExactly) {
  const TestCacheFolder cache("tg-cached-simplification");
  const TriangleMesh sphere = testing::sphere_mesh(0.04, 4);  // 2048 triangles
  SimplifyOptions options;
  options.target_triangles = 700;
  const TriangleMesh expected = simplify_mesh(sphere, options, "sphere");
  const TriangleMesh made = cached_simplification(sphere, 700, "sphere");
  ASSERT_TRUE(std::filesystem::exists(cache.path));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(cache.path), std::filesystem::directory_iterator()), 1);
  const TriangleMesh read = cached_simplification(sphere, 700, "sphere");
  EXPECT_LE(expected.triangle_count(), 700u);
  EXPECT_EQ(made.vertices, expected.vertices);
  EXPECT_EQ(made.triangles, expected.triangles);
  EXPECT_EQ(read.vertices, expected.vertices);
  EXPECT_EQ(read.triangles, expected.triangles);
  EXPECT_EQ(cached_simplification(sphere, 5000, "sphere").triangles, sphere.triangles);
}

// The cache gives back exactly the copy a fresh run makes, and is used.
TEST(SimulationCopy, CachedCopyIsTheFreshCopyExactly) {
  const TestCacheFolder cache("tg-simulation-copy-cache");
  const TriangleMesh sphere = testing::sphere_mesh(0.04, 4);  // 2048 triangles
  const SimulationCopy fresh = simulation_copy(sphere, 500, "sphere", 3);
  EXPECT_TRUE(fresh.simplified);
  EXPECT_FALSE(fresh.from_cache);
  EXPECT_LE(fresh.mesh.triangle_count(), 500u);
  EXPECT_GT(fresh.hausdorff, 0.0);
  EXPECT_LT(fresh.hausdorff, 0.004);
  EXPECT_NE(fresh.note.find("simulation copy 2048 ->"), std::string::npos) << fresh.note;
  const SimulationCopy cached = simulation_copy(sphere, 500, "sphere", 3);
  EXPECT_TRUE(cached.from_cache);
  EXPECT_EQ(cached.mesh.vertices, fresh.mesh.vertices);
  EXPECT_EQ(cached.mesh.triangles, fresh.mesh.triangles);
  EXPECT_EQ(cached.hausdorff, fresh.hausdorff);
  // Other parameters, another entry.
  EXPECT_FALSE(simulation_copy(sphere, 400, "sphere", 3).from_cache);
  // Another seed measures its own deviation, on the simplification of the first.
  const SimulationCopy other_seed = simulation_copy(sphere, 500, "sphere", 4);
  EXPECT_FALSE(other_seed.from_cache);
  EXPECT_TRUE(other_seed.mesh_from_cache);
  EXPECT_EQ(other_seed.mesh.vertices, fresh.mesh.vertices);
  EXPECT_EQ(other_seed.hausdorff, simulation_copy(sphere, 500, "sphere", 4).hausdorff);
  EXPECT_TRUE(simulation_copy(sphere, 500, "sphere", 4).from_cache);
  // TOUCHGRASP_NO_CACHE turns the cache off: the same copy, made afresh.
  ::setenv("TOUCHGRASP_NO_CACHE", "1", 1);
  const SimulationCopy uncached = simulation_copy(sphere, 500, "sphere", 3);
  ::unsetenv("TOUCHGRASP_NO_CACHE");
  EXPECT_FALSE(uncached.mesh_from_cache);
  EXPECT_EQ(uncached.mesh.vertices, fresh.mesh.vertices);
  EXPECT_EQ(uncached.hausdorff, fresh.hausdorff);
  // A damaged entry is made afresh, not an error.
  for (const auto& entry : std::filesystem::directory_iterator(cache.path)) {
    std::filesystem::resize_file(entry.path(), 20);
  }
  const SimulationCopy remade = simulation_copy(sphere, 500, "sphere", 3);
  EXPECT_FALSE(remade.from_cache);
  EXPECT_FALSE(remade.mesh_from_cache);
  EXPECT_EQ(remade.mesh.vertices, fresh.mesh.vertices);
  // Small meshes are not copied.
  EXPECT_FALSE(simulation_copy(sphere, 5000, "sphere", 3).simplified);
}

TEST(SimulationCopy, NonManifoldMeshIsKeptAndSaysWhy) {
  TriangleMesh fin = testing::sphere_mesh(0.04, 3);
  fin.vertices.emplace_back(0.3, 0.0, 0.0);
  fin.triangles.push_back({fin.triangles[0][0], fin.triangles[0][1], static_cast<int>(fin.vertices.size() - 1)});
  const SimulationCopy copy = simulation_copy(fin, 100, "fin.obj", 1);
  EXPECT_FALSE(copy.simplified);
  EXPECT_EQ(copy.mesh.triangle_count(), fin.triangle_count());
  EXPECT_NE(copy.note.find("not manifold: 1 edges shared by three or more triangles; cannot be simplified"), std::string::npos) << copy.note;
}

}  // namespace
}  // namespace tg
