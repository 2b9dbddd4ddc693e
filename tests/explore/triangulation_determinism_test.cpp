// The explorer's gap sources come from tg::triangulate_cloud, so the
// triangulation must depend on its input only, not on where the heap puts
// CGAL's objects (issue 5: box and cylinder runs differed with the length of
// the output file name). Contacts on the flat faces of a box are the
// degenerate input (coplanar subsets) on which CGAL's advancing front used to
// break ties by memory address (see cloud_geometry/triangulation_cgal.cpp).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/ply_io.h"
#include "core/random.h"
#include "cloud_geometry/triangulation.h"

namespace tg {
namespace {

// The contacts of `simulate-explore data/scenes/box.json --seed 1` (2000
// control steps, before the fix) recorded before control step `before`: the
// clouds the explorer triangulated for its gap sources.
OrientedCloud recorded_box_contacts(std::uint32_t before) {
  const OrientedCloud all =
      read_cloud_ply(std::string(TOUCHGRASP_SOURCE_DIR) + "/tests/explore/data/box-seed1-contacts.ply");
  OrientedCloud cloud;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all.steps[i] >= before) continue;
    cloud.positions.push_back(all.positions[i]);
    cloud.normals.push_back(all.normals[i]);
  }
  return cloud;
}

// Triangulates the cloud `runs` times, changing the heap's layout between
// runs (blocks of many sizes allocated, some freed), and returns how many
// different triangle lists came out.
std::size_t distinct_results_over_heap_layouts(const OrientedCloud& cloud, int runs) {
  std::vector<std::vector<std::array<int, 3>>> results;
  std::vector<std::unique_ptr<char[]>> junk;
  Random random(99);
  for (int run = 0; run < runs; ++run) {
    TriangulationInfo info;
    const TriangleMesh mesh = triangulate_cloud(cloud, TriangulationOptions{}, &info);
    EXPECT_EQ(info.method, "advancing_front");
    EXPECT_FALSE(mesh.triangles.empty());
    bool seen = false;
    for (const auto& r : results) seen = seen || r == mesh.triangles;
    if (!seen) results.push_back(mesh.triangles);
    for (int k = 0; k < 200; ++k) junk.emplace_back(new char[8 + random.index(300)]);
    for (int k = 0; k < 100; ++k) junk.erase(junk.begin() + static_cast<std::ptrdiff_t>(random.index(junk.size())));
  }
  return results.size();
}

// Before the fix this failed: 2 different surfaces at step 400 and 3 at step
// 2000 over these 40 layouts (in other layouts also at step 600: 166 or 168
// triangles).
TEST(TriangulationDeterminism, BoxContactsGiveOneSurfaceWhateverTheHeapLayout) {
  for (const std::uint32_t before : {200u, 400u, 600u, 800u, 2001u}) {
    const OrientedCloud cloud = recorded_box_contacts(before);
    ASSERT_GE(cloud.size(), 50u);
    EXPECT_EQ(distinct_results_over_heap_layouts(cloud, 40), 1u) << "contacts before step " << before;
  }
}

}  // namespace
}  // namespace tg
