#include "object_mesh/mesh_distance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <limits>

#include "core/error.h"
#include "core/random.h"
#include "support/test_meshes.h"

namespace tg {
namespace {

ClosestPoint brute_force(const TriangleMesh& mesh, const Eigen::Vector3d& q) {
  ClosestPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d p =
        closest_point_on_triangle(q, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
    const double d = (p - q).norm();
    if (d < best.distance) {
      best.distance = d;
      best.point = p;
      best.triangle = static_cast<int>(t);
    }
  }
  return best;
}

TEST(ClosestPointOnTriangle, EachVoronoiRegion) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_LT((closest_point_on_triangle({0.2, 0.3, 0.7}, a, b, c) - Eigen::Vector3d(0.2, 0.3, 0)).norm(), 1e-15);  // face
  EXPECT_EQ(closest_point_on_triangle({-1, -2, 0.5}, a, b, c), a);                              // vertex a
  EXPECT_EQ(closest_point_on_triangle({3, -0.5, 0}, a, b, c), b);                               // vertex b
  EXPECT_EQ(closest_point_on_triangle({-0.2, 4, 1}, a, b, c), c);                               // vertex c
  EXPECT_TRUE(closest_point_on_triangle({0.5, -1, 0}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0, 0)));  // edge ab
  EXPECT_TRUE(closest_point_on_triangle({-1, 0.25, 2}, a, b, c).isApprox(Eigen::Vector3d(0, 0.25, 0)));  // edge ca
  EXPECT_TRUE(closest_point_on_triangle({1, 1, 0}, a, b, c).isApprox(Eigen::Vector3d(0.5, 0.5, 0)));   // edge bc
}

TEST(ClosestPointOnTriangle, DegenerateTriangles) {
  // Collinear corners: the nearest point of the segment; a point triangle: that point.
  const Eigen::Vector3d p = closest_point_on_triangle({0.5, 1, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0});
  EXPECT_NEAR((p - Eigen::Vector3d(0.5, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(closest_point_on_triangle({3, 3, 3}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}), Eigen::Vector3d(1, 1, 1));
}

TEST(MeshDistance, BoxDistancesFacesEdgesCornersAndInside) {
  const TriangleMesh box = testing::box_mesh(0.05, 0.07, 0.15);
  const MeshDistance distance(box);
  // Above the +z face: straight down, normal +z.
  ClosestPoint c = distance.closest({0.01, -0.02, 0.075 + 0.03});
  EXPECT_NEAR(c.distance, 0.03, 1e-15);
  EXPECT_TRUE(c.point.isApprox(Eigen::Vector3d(0.01, -0.02, 0.075)));
  EXPECT_EQ(c.normal, Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(triangle_normal(box, c.triangle), c.normal);
  // Beyond a corner: the distance to the corner.
  const Eigen::Vector3d corner(0.025, 0.035, 0.075);
  const Eigen::Vector3d beyond = corner + Eigen::Vector3d(0.01, 0.02, 0.02);
  EXPECT_NEAR(distance.distance(beyond), 0.03, 1e-15);
  EXPECT_TRUE(distance.closest(beyond).point.isApprox(corner));
  // Beside an edge (x and y outside, z inside): the distance to the edge.
  EXPECT_NEAR(distance.distance({0.025 + 0.003, 0.035 + 0.004, 0.0}), 0.005, 1e-15);
  // Inside: the distance to the nearest face (unsigned), here the -x face.
  c = distance.closest({-0.02, 0.0, 0.0});
  EXPECT_NEAR(c.distance, 0.005, 1e-15);
  EXPECT_EQ(c.normal, Eigen::Vector3d(-1, 0, 0));
}

TEST(MeshDistance, SphereDistancesMatchTheRadius) {
  const double radius = 0.04;
  const TriangleMesh sphere = testing::sphere_mesh(radius, 5);  // 8192 triangles
  const MeshDistance distance(sphere);
  Random random(4);
  // The faceted sphere lies inside the true one by at most r (1 - cos(edge angle)) < 0.1 mm here.
  for (int i = 0; i < 500; ++i) {
    const double r = random.uniform(0.0, 0.1);
    const Eigen::Vector3d q = r * random.unit_vector();
    const ClosestPoint c = distance.closest(q);
    EXPECT_NEAR(c.distance, std::abs(r - radius), 1e-4) << "r = " << r;
    EXPECT_NEAR(c.point.norm(), radius, 1e-4);
    // The outward normal points away from the centre.
    EXPECT_GT(c.normal.dot(c.point), 0.0);
  }
}

TEST(MeshDistance, AgreesWithBruteForceOnRandomQueries) {
  // A triangle soup of varied size and overlap, and a closed sphere.
  Random random(17);
  TriangleMesh soup;
  for (int t = 0; t < 600; ++t) {
    const Eigen::Vector3d center(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
    const double size = random.uniform(0.01, 0.4);
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(center + size * random.unit_vector());
    soup.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  for (const TriangleMesh& mesh : {soup, testing::sphere_mesh(0.5, 4)}) {
    const MeshDistance distance(mesh);
    for (int i = 0; i < 3000; ++i) {
      const Eigen::Vector3d q(random.uniform(-2, 2), random.uniform(-2, 2), random.uniform(-2, 2));
      const ClosestPoint expected = brute_force(mesh, q);
      const ClosestPoint actual = distance.closest(q);
      // The same triangle routine on the same triangle: bit-identical distances.
      ASSERT_EQ(actual.distance, expected.distance) << "query " << i;
      EXPECT_NEAR((actual.point - q).norm(), actual.distance, 1e-15);
    }
  }
}

TEST(MeshDistance, RefusesAnEmptyMesh) { EXPECT_THROW(MeshDistance{TriangleMesh{}}, InputError); }

}  // namespace
}  // namespace tg
