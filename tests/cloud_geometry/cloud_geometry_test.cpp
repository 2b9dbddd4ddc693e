// Polygons, PCA and the triangulation of contact clouds.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.h"
#include "core/random.h"
#include "cloud_geometry/pca.h"
#include "cloud_geometry/polygon.h"
#include "cloud_geometry/triangulation.h"
#include "support/check_refuses.h"

namespace tg {
namespace {

TEST(Polygon, ConvexHullOfASquareWithInnerPoints) {
  const Polygon2 hull = convex_hull({{0, 0}, {1, 0}, {0.5, 0.5}, {1, 1}, {0, 1}, {0.5, 0}, {0.2, 0.7}, {1, 1}});
  ASSERT_EQ(hull.size(), 4u);  // the collinear (0.5, 0) and the duplicate are left out
  EXPECT_DOUBLE_EQ(signed_area(hull), 1.0);  // counter-clockwise
}

TEST(Polygon, DegenerateHulls) {
  EXPECT_TRUE(convex_hull({}).empty());
  EXPECT_EQ(convex_hull({{1, 1}, {1, 1}}).size(), 1u);
  const Polygon2 line = convex_hull({{0, 0}, {1, 1}, {2, 2}, {3, 3}});
  EXPECT_EQ(polygon_area(line), 0.0);
}

TEST(Polygon, IntersectionOfConvexPolygons) {
  const Polygon2 a = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const Polygon2 b = {{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  EXPECT_NEAR(polygon_area(intersect_convex(a, b)), 1.0, 1e-12);
  const Polygon2 triangle = {{0, 0}, {2, 0}, {0, 2}};
  EXPECT_NEAR(polygon_area(intersect_convex(a, triangle)), 2.0, 1e-12);  // contained
  const Polygon2 far = {{5, 5}, {6, 5}, {6, 6}};
  EXPECT_TRUE(intersect_convex(a, far).empty());
  EXPECT_TRUE(intersect_convex(a, {{0, 0}, {1, 1}}).empty());
}

// Sutherland-Hodgman as written before the shortcuts: every vertex against
// every clip edge, a new polygon per edge. The reference of the test below.
Polygon2 clip_every_vertex(const Polygon2& subject, const Polygon2& clip) {
  Polygon2 output = subject;
  for (std::size_t i = 0; i < clip.size() && !output.empty(); ++i) {
    const Eigen::Vector2d& a = clip[i];
    const Eigen::Vector2d& b = clip[(i + 1) % clip.size()];
    const Polygon2 input = std::move(output);
    output.clear();
    for (std::size_t j = 0; j < input.size(); ++j) {
      const Eigen::Vector2d& p = input[j];
      const Eigen::Vector2d& q = input[(j + 1) % input.size()];
      const double side_p = (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
      const double side_q = (b.x() - a.x()) * (q.y() - a.y()) - (b.y() - a.y()) * (q.x() - a.x());
      if (side_p >= 0.0) output.push_back(p);
      if ((side_p >= 0.0) != (side_q >= 0.0)) output.push_back(p + side_p / (side_p - side_q) * (q - p));
    }
  }
  if (output.size() < 3) return {};
  return output;
}

// A counter-clockwise polygon on the ellipse of `bound` (its corners on the
// boundary of the bound: the tightest case for the shortcut).
Polygon2 polygon_on(const PolygonBound& bound, int corners, double phase) {
  const Eigen::Vector2d across(-bound.axis.y(), bound.axis.x());
  Polygon2 polygon;
  for (int k = 0; k < corners; ++k) {
    const double t = phase + 2.0 * 3.14159265358979 * k / corners;
    polygon.push_back(bound.centre + bound.major * std::cos(t) * bound.axis + bound.minor * std::sin(t) * across);
  }
  return polygon;
}

TEST(Polygon, IntersectionShortcutsGiveTheSameBitsAsClippingEveryVertex) {
  Random random(11);
  ClipBuffers buffers;
  Polygon2 output;
  int contained = 0, apart = 0, cut = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    PolygonBound bound;
    bound.centre = Eigen::Vector2d(random.uniform(-0.02, 0.02), random.uniform(-0.02, 0.02));
    const double angle = random.uniform(0.0, 6.3);
    bound.axis = Eigen::Vector2d(std::cos(angle), std::sin(angle));
    bound.major = random.uniform(0.002, 0.03);
    bound.minor = bound.major * random.uniform(0.0, 1.0);
    const Polygon2 subject = polygon_on(bound, 3 + trial % 14, random.uniform(0.0, 1.0));
    PolygonBound other = bound;
    other.centre = Eigen::Vector2d(random.uniform(-0.03, 0.03), random.uniform(-0.03, 0.03));
    other.major = random.uniform(0.002, 0.04);
    other.minor = other.major * random.uniform(0.05, 1.0);
    const Polygon2 clip = polygon_on(other, 3 + trial % 11, random.uniform(0.0, 1.0));
    const Polygon2 expected = clip_every_vertex(subject, clip);
    intersect_convex(subject, clip, output, buffers, &bound);
    ASSERT_EQ(output, expected) << "trial " << trial;
    ASSERT_EQ(intersect_convex(subject, clip), expected) << "trial " << trial;  // the disc of the subject
    const double area = polygon_area(expected);
    if (area == 0.0) ++apart;
    else if (area == polygon_area(subject)) ++contained;
    else ++cut;
  }
  // All three kinds occur often enough to be tested.
  EXPECT_GT(contained, 100);
  EXPECT_GT(apart, 100);
  EXPECT_GT(cut, 100);
}

TEST(Polygon, Containment) {
  const Polygon2 square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(convex_contains(square, {0.5, 0.5}));
  EXPECT_TRUE(convex_contains(square, {1.0, 0.5}));
  EXPECT_FALSE(convex_contains(square, {1.01, 0.5}));
  EXPECT_FALSE(convex_contains({{0, 0}, {1, 0}}, {0.5, 0}));
}

TEST(Polygon, PlaneFrameIsOrthonormalAndRoundTrips) {
  const PlaneFrame frame = make_plane_frame({1, 2, 3}, {0.3, -0.4, 2.0});
  EXPECT_NEAR(frame.u.dot(frame.v), 0.0, 1e-12);
  EXPECT_NEAR(frame.u.norm(), 1.0, 1e-12);
  EXPECT_NEAR((frame.u.cross(frame.v) - frame.normal).norm(), 0.0, 1e-12);
  const Eigen::Vector3d p = frame.to_world({0.25, -0.5});
  EXPECT_NEAR((frame.to_plane(p) - Eigen::Vector2d(0.25, -0.5)).norm(), 0.0, 1e-12);
}

TEST(Pca, FirstComponentAndPlaneFit) {
  std::vector<Eigen::Vector3d> points;
  const Eigen::Vector3d along = Eigen::Vector3d(1, 1, 0).normalized();
  for (int i = -10; i <= 10; ++i) {
    points.push_back(0.01 * i * along + Eigen::Vector3d(0, 0, (i % 2) * 0.001));
  }
  const PrincipalAxes axes = principal_axes(points);
  EXPECT_NEAR(std::abs(axes.first().dot(along)), 1.0, 1e-4);
  EXPECT_GT(axes.first().x(), 0.0);  // deterministic sign
  EXPECT_GE(axes.variances[0], axes.variances[1]);
  EXPECT_GE(axes.variances[1], axes.variances[2]);

  std::vector<int> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const PlaneFit line_fit = fit_plane(points, all, Eigen::Vector3d::UnitZ(), 0.002);
  EXPECT_TRUE(line_fit.degenerate);  // spread across the line 0.5 mm < 2 mm

  std::vector<Eigen::Vector3d> plane = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  const PlaneFit fit = fit_plane(plane, {0, 1, 2, 3}, -Eigen::Vector3d::UnitZ(), 1e-6);
  EXPECT_FALSE(fit.degenerate);
  EXPECT_NEAR((fit.normal + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);  // oriented like the reference
  EXPECT_NEAR(fit.rms_residual, 0.0, 1e-12);
}

OrientedCloud cloud_of(const std::vector<Eigen::Vector3d>& positions) {
  OrientedCloud cloud;
  cloud.positions = positions;
  return cloud;
}

TEST(Triangulation, DegenerateInputGivesAnEmptyMeshAndAReason) {
  const TriangulationOptions options;
  TriangulationInfo info;
  EXPECT_TRUE(triangulate_cloud(OrientedCloud{}, options, &info).empty());
  EXPECT_NE(info.reason.find("0 distinct"), std::string::npos);

  EXPECT_TRUE(triangulate_cloud(cloud_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), options, &info).empty());
  EXPECT_NE(info.reason.find("3 distinct"), std::string::npos);

  std::vector<Eigen::Vector3d> duplicates(50, Eigen::Vector3d(0.4, 0, 0.2));
  duplicates.emplace_back(0.5, 0, 0.2);
  EXPECT_TRUE(triangulate_cloud(cloud_of(duplicates), options, &info).empty());
  EXPECT_EQ(info.distinct_points, 2u);

  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 30; ++i) line.emplace_back(0.01 * i, 0.02 * i, 0.2);
  EXPECT_TRUE(triangulate_cloud(cloud_of(line), options, &info).empty());
  EXPECT_NE(info.reason.find("one line"), std::string::npos);
  EXPECT_EQ(info.method, "none");

  std::vector<Eigen::Vector3d> with_nan = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::nan("")}};
  EXPECT_TRUE(triangulate_cloud(cloud_of(with_nan), options, &info).empty());
}

TEST(Triangulation, CoplanarGridIsTriangulatedInItsPlane) {
  std::vector<Eigen::Vector3d> grid;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 4; ++j) grid.emplace_back(0.01 * i, 0.01 * j, 0.2);
  }
  OrientedCloud cloud = cloud_of(grid);
  cloud.normals.assign(grid.size(), -Eigen::Vector3d::UnitZ());
  TriangulationInfo info;
  const TriangleMesh mesh = triangulate_cloud(cloud, TriangulationOptions{}, &info);
  EXPECT_EQ(info.method, "delaunay_2d");
  EXPECT_EQ(mesh.triangle_count(), 2u * 4u * 3u);
  EXPECT_NEAR(surface_area(mesh), 0.04 * 0.03, 1e-12);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    EXPECT_LT(triangle_normal(mesh, t).z(), 0.0);  // oriented like the normals
  }
}

// Points on the surface of an axis-aligned box, normals outward.
OrientedCloud box_cloud(std::size_t count, std::uint64_t seed) {
  Random random(seed);
  const Eigen::Vector3d half(0.025, 0.035, 0.075);
  const Eigen::Vector3d centre(0.4, 0.0, 0.2);
  const double areas[3] = {4 * half.y() * half.z(), 4 * half.x() * half.z(), 4 * half.x() * half.y()};
  OrientedCloud cloud;
  for (std::size_t i = 0; i < count; ++i) {
    double pick = random.uniform(0.0, 2.0 * (areas[0] + areas[1] + areas[2]));
    int axis = 0;
    while (axis < 2 && pick >= 2.0 * areas[axis]) pick -= 2.0 * areas[axis++];
    const double sign = pick < areas[axis] ? 1.0 : -1.0;
    Eigen::Vector3d p(random.uniform(-1, 1) * half.x(), random.uniform(-1, 1) * half.y(),
                      random.uniform(-1, 1) * half.z());
    p[axis] = sign * half[axis];
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[axis] = sign;
    cloud.positions.push_back(centre + p);
    cloud.normals.push_back(n);
  }
  return cloud;
}

TEST(Triangulation, BoxCloudGivesAClosedOutwardSurface) {
  const OrientedCloud cloud = box_cloud(1500, 3);
  TriangulationInfo info;
  const TriangleMesh mesh = triangulate_cloud(cloud, TriangulationOptions{}, &info);
  EXPECT_EQ(info.method, "advancing_front");
  EXPECT_TRUE(info.reason.empty());
  const double true_area = 2 * (0.05 * 0.07 + 0.05 * 0.15 + 0.07 * 0.15);
  EXPECT_NEAR(surface_area(mesh), true_area, 0.05 * true_area);
  EXPECT_GT(mesh.triangle_count(), 2 * cloud.size() - 100);  // nearly closed: 2V - 4 triangles
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto& c = mesh.triangles[t];
    const Eigen::Vector3d mean_normal = cloud.normals[static_cast<std::size_t>(c[0])] +
                                        cloud.normals[static_cast<std::size_t>(c[1])] +
                                        cloud.normals[static_cast<std::size_t>(c[2])];
    EXPECT_GE(triangle_normal(mesh, t).dot(mean_normal), 0.0);
  }
}

TEST(Triangulation, GapsAreTheLargestTriangles) {
  // A dense box cloud with a hole in the +x face: the largest triangles lie there.
  OrientedCloud cloud = box_cloud(2000, 4);
  OrientedCloud holed;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d& p = cloud.positions[i];
    if (cloud.normals[i].x() > 0.5 && std::abs(p.y()) < 0.02 && std::abs(p.z() - 0.2) < 0.04) continue;
    holed.positions.push_back(p);
    holed.normals.push_back(cloud.normals[i]);
  }
  const TriangleMesh mesh = triangulate_cloud(holed, TriangulationOptions{});
  const std::vector<TriangleCentre> largest = largest_triangles(mesh, 10);
  ASSERT_EQ(largest.size(), 10u);
  for (std::size_t i = 1; i < largest.size(); ++i) EXPECT_GE(largest[i - 1].area, largest[i].area);
  const std::vector<double> areas = triangle_areas(mesh);
  EXPECT_DOUBLE_EQ(areas[largest[0].triangle], largest[0].area);
  int in_hole = 0;
  for (const TriangleCentre& c : largest) {
    if (std::abs(c.centre.y()) < 0.02 && std::abs(c.centre.z() - 0.2) < 0.04 && c.centre.x() > 0.41) ++in_hole;
  }
  EXPECT_GE(in_hole, 8);
  EXPECT_EQ(largest_triangles(mesh, 100000).size(), mesh.triangle_count());
  EXPECT_TRUE(largest_triangles(TriangleMesh{}, 10).empty());
}

TEST(Triangulation, DensePatchWithStraysAndDuplicates) {
  Random random(5);
  OrientedCloud cloud;
  for (int i = 0; i < 300; ++i) {
    cloud.positions.emplace_back(0.4 + random.uniform(0, 0.02), random.uniform(0, 0.02), 0.2);
    cloud.normals.emplace_back(0, 0, 1);
  }
  for (int i = 0; i < 6; ++i) {
    cloud.positions.emplace_back(random.uniform(0.3, 0.5), random.uniform(-0.1, 0.1), random.uniform(0.1, 0.3));
    cloud.normals.push_back(random.unit_vector());
  }
  for (int i = 0; i < 40; ++i) {
    cloud.positions.push_back(cloud.positions[static_cast<std::size_t>(i)]);
    cloud.normals.push_back(cloud.normals[static_cast<std::size_t>(i)]);
  }
  TriangulationInfo info;
  const TriangleMesh mesh = triangulate_cloud(cloud, TriangulationOptions{}, &info);
  EXPECT_EQ(info.distinct_points, 306u);
  EXPECT_FALSE(mesh.empty());
  for (const auto& t : mesh.triangles) {
    for (int c : t) EXPECT_LT(static_cast<std::size_t>(c), mesh.vertex_count());
  }
}

TEST(Triangulation, NearlyDegenerateCloudsDoNotBreakIt) {
  Random random(9);
  const TriangulationOptions options;
  // A plane with noise just above the planar tolerance: 3D, mostly slivers.
  OrientedCloud flat;
  for (int i = 0; i < 500; ++i) {
    flat.positions.emplace_back(random.uniform(0, 0.05), random.uniform(0, 0.05), 0.2 + 2e-5 * random.normal());
  }
  TriangulationInfo info;
  triangulate_cloud(flat, options, &info);
  EXPECT_EQ(info.method, "advancing_front");
  // A line of points and one point off it: coplanar, a fan of thin triangles.
  std::vector<Eigen::Vector3d> line_and_one;
  for (int i = 0; i < 40; ++i) line_and_one.emplace_back(0.001 * i, 0, 0.2);
  line_and_one.emplace_back(0.02, 0.01, 0.2);
  const TriangleMesh fan = triangulate_cloud(cloud_of(line_and_one), options, &info);
  EXPECT_EQ(info.method, "delaunay_2d");
  EXPECT_EQ(fan.triangle_count(), 39u);
  // Two crossing lines in space, and points on two parallel lines.
  std::vector<Eigen::Vector3d> crossing;
  for (int i = -20; i <= 20; ++i) {
    crossing.emplace_back(0.001 * i, 0, 0);
    crossing.emplace_back(0, 0.001 * i, 0.01);
  }
  triangulate_cloud(cloud_of(crossing), options, &info);
  std::vector<Eigen::Vector3d> parallel;
  for (int i = 0; i < 30; ++i) {
    parallel.emplace_back(0.001 * i, 0, 0);
    parallel.emplace_back(0.001 * i, 0.01, 0.003);
  }
  triangulate_cloud(cloud_of(parallel), options, &info);
  // A tiny cluster far away from a unit-sized one (scale differences).
  std::vector<Eigen::Vector3d> scales;
  for (int i = 0; i < 100; ++i) scales.push_back(random.unit_vector());
  for (int i = 0; i < 30; ++i) scales.push_back(Eigen::Vector3d(5, 5, 5) + 1e-5 * random.unit_vector());
  const TriangleMesh mixed = triangulate_cloud(cloud_of(scales), options, &info);
  for (const auto& t : mixed.triangles) {
    for (int c : t) EXPECT_LT(static_cast<std::size_t>(c), mixed.vertex_count());
  }
}

TEST(Triangulation, IsDeterministic) {
  const OrientedCloud cloud = box_cloud(800, 6);
  const TriangleMesh a = triangulate_cloud(cloud, TriangulationOptions{});
  // Other allocations in between move CGAL's cells to other addresses.
  std::vector<std::vector<double>> clutter;
  for (int i = 0; i < 1000; ++i) clutter.emplace_back(static_cast<std::size_t>(i % 17 + 1), 0.0);
  const TriangleMesh b = triangulate_cloud(cloud, TriangulationOptions{});
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(Triangulation, OptionsAreChecked) {
  EXPECT_TRUE(testing::check_refuses<TriangulationOptions>([](auto& o) { o.beta = 2.0; }));
  EXPECT_TRUE(testing::check_refuses<TriangulationOptions>([](auto& o) { o.merge_distance = -1.0; }));
}

}  // namespace
}  // namespace tg
