// The four filters against values worked out by hand, and the grasp geometry.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/random.h"
#include "cloud_geometry/polygon.h"
#include "grasp/grasp.h"

namespace tg {
namespace {

// A rectangular face: centre c, outward normal n, half extents a along e1
// and b along e2 (e1, e2 perpendicular to n), counter-clockwise about n.
Face rectangle(int id, const Eigen::Vector3d& c, const Eigen::Vector3d& n, const Eigen::Vector3d& e1, double a,
               const Eigen::Vector3d& e2, double b) {
  Face face;
  face.id = id;
  face.centroid = c;
  face.normal = n.normalized();
  face.area = 4.0 * a * b;
  Eigen::Vector3d u = e1.normalized() * a;
  Eigen::Vector3d v = e2.normalized() * b;
  if (u.cross(v).dot(n) < 0.0) std::swap(u, v);
  face.boundary = {c - u - v, c + u - v, c + u + v, c - u + v};
  return face;
}

const Eigen::Vector3d X = Eigen::Vector3d::UnitX();
const Eigen::Vector3d Y = Eigen::Vector3d::UnitY();
const Eigen::Vector3d Z = Eigen::Vector3d::UnitZ();

GraspFilterParameters frh4() { return GraspFilterParameters{}; }  // phi_max 0.35, a_min 1e-4, k 0.02, d 0.01..0.10

TEST(Filters, Parallelism) {
  const GraspFilterParameters p = frh4();
  EXPECT_DOUBLE_EQ(parallelism_filter(p.phi_max / 2.0, p), 1.05);
  EXPECT_DOUBLE_EQ(parallelism_filter(0.0, p), 1.1);
  EXPECT_DOUBLE_EQ(parallelism_filter(p.phi_max, p), 1.0);
  EXPECT_EQ(parallelism_filter(p.phi_max + 1e-9, p), 0.0);
  EXPECT_EQ(parallelism_filter(3.0, p), 0.0);
}

TEST(Filters, FaceSize) {
  const GraspFilterParameters p = frh4();
  EXPECT_DOUBLE_EQ(face_size_filter(0.001, 0.0015, p), 1.05);  // min(0.05, 0.075)
  EXPECT_DOUBLE_EQ(face_size_filter(0.01, 0.01, p), 1.1);      // capped at 0.1
  EXPECT_EQ(face_size_filter(0.99e-4, 0.01, p), 0.0);          // one face below a_min
  EXPECT_EQ(face_size_filter(0.01, 0.99e-4, p), 0.0);
  EXPECT_DOUBLE_EQ(face_size_filter(1e-4, 1e-4, p), 1.005);     // a_min itself is accepted
}

TEST(Filters, MutualVisibility) {
  const GraspFilterParameters p = frh4();
  EXPECT_DOUBLE_EQ(mutual_visibility_filter(0.001, p), 1.05);
  EXPECT_DOUBLE_EQ(mutual_visibility_filter(0.5, p), 1.1);
  EXPECT_EQ(mutual_visibility_filter(0.99e-4, p), 0.0);
  EXPECT_DOUBLE_EQ(mutual_visibility_filter(1e-4, p), 1.005);
}

TEST(Filters, FaceDistance) {
  const GraspFilterParameters p = frh4();
  EXPECT_EQ(face_distance_filter(0.05, p), 1.0);
  EXPECT_EQ(face_distance_filter(0.01, p), 1.0);
  EXPECT_EQ(face_distance_filter(0.10, p), 1.0);
  EXPECT_EQ(face_distance_filter(0.0099, p), 0.0);
  EXPECT_EQ(face_distance_filter(0.1001, p), 0.0);
}

TEST(Filters, OppositionAngleComparesN1WithMinusN2) {
  EXPECT_NEAR(opposition_angle(X, -X), 0.0, 1e-12);        // opposing faces are "parallel"
  EXPECT_NEAR(opposition_angle(X, X), M_PI, 1e-12);        // faces looking the same way are not
  EXPECT_NEAR(opposition_angle(X, Y), M_PI / 2.0, 1e-12);
  EXPECT_NEAR((grasping_plane_normal(X, -X) - X).norm(), 0.0, 1e-12);
}

TEST(Filters, MutualVisibilityAreaOfShiftedSquares) {
  // 4 x 4 cm squares facing each other across x, the second shifted 2 cm in y:
  // they overlap in a 2 x 4 cm rectangle.
  const Face a = rectangle(0, {0.02, 0, 0}, X, Y, 0.02, Z, 0.02);
  const Face b = rectangle(1, {-0.02, 0.02, 0}, -X, Y, 0.02, Z, 0.02);
  EXPECT_NEAR(mutual_visibility_area(a, b), 0.02 * 0.04, 1e-12);
  const Face far = rectangle(2, {-0.02, 0.05, 0}, -X, Y, 0.02, Z, 0.02);
  EXPECT_EQ(mutual_visibility_area(a, far), 0.0);
}

TEST(Filters, EvaluatePairByHand) {
  const GraspFilterParameters p = frh4();
  const Face a = rectangle(0, {0.02, 0, 0}, X, Y, 0.02, Z, 0.02);
  const Face b = rectangle(1, {-0.02, 0.02, 0}, -X, Y, 0.02, Z, 0.02);
  const FilterOutputs o = evaluate_pair(a, b, p);
  EXPECT_NEAR(o.phi, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(o.parallelism, 1.1);
  EXPECT_DOUBLE_EQ(o.face_size, 1.08);                 // 0.0016 / 0.02
  EXPECT_NEAR(o.intersection_area, 8e-4, 1e-12);
  EXPECT_NEAR(o.mutual_visibility, 1.04, 1e-9);        // 0.0008 / 0.02
  EXPECT_NEAR(o.distance, std::sqrt(0.04 * 0.04 + 0.02 * 0.02), 1e-12);
  EXPECT_EQ(o.face_distance, 1.0);
  EXPECT_NEAR(o.score, 4.22, 1e-9);
  EXPECT_TRUE(o.valid);

  // Tilting the second normal by phi_max / 2 halves the parallelism bonus.
  Face tilted = b;
  tilted.normal = Eigen::AngleAxisd(p.phi_max / 2.0, Z) * (-X);
  EXPECT_NEAR(evaluate_pair(a, tilted, p).parallelism, 1.05, 1e-12);

  // One failing filter makes the pair invalid although the others pass.
  const Face small = rectangle(3, {-0.02, 0, 0}, -X, Y, 0.002, Z, 0.01);  // 0.8 cm^2 < a_min
  const FilterOutputs rejected = evaluate_pair(a, small, p);
  EXPECT_EQ(rejected.face_size, 0.0);
  EXPECT_LT(rejected.score, 4.0);
  EXPECT_FALSE(rejected.valid);
}

TEST(GraspGeometry, CentreApproachAndThumbOnTheSmallerFace) {
  const Face large = rectangle(0, {0.02, 0, 0.2}, X, Y, 0.06, Z, 0.03);
  const Face small = rectangle(1, {-0.02, 0, 0.2}, -X, Y, 0.02, Z, 0.02);
  const GraspGeometryParameters geometry;  // d 0.09, spacing 0.022
  const Grasp g = grasp_for_pair(large, small, Z, geometry);
  EXPECT_NEAR((g.centre - Eigen::Vector3d(0, 0, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((g.plane_normal - X).norm(), 0.0, 1e-12);
  EXPECT_NEAR((g.approach - (-Y)).norm(), 0.0, 1e-12);  // X x Z = -Y, level: not mirrored
  EXPECT_FALSE(g.mirrored);
  EXPECT_FALSE(g.approach_fallback);
  EXPECT_NEAR((g.tcp_target - Eigen::Vector3d(0, -0.09, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_EQ(g.thumb_face, 1);
  EXPECT_EQ(g.finger_face, 0);
  EXPECT_NEAR((g.thumb - small.centroid).norm(), 0.0, 1e-12);
}

TEST(GraspGeometry, MirroredToTheTopWhenTheTargetIsBelow) {
  const Face a = rectangle(0, {0.02, 0, 0.2}, X, Y, 0.03, Z, 0.03);
  const Face b = rectangle(1, {-0.02, 0, 0.2}, -X, Y, 0.02, Z, 0.02);
  const GraspGeometryParameters geometry;
  const Grasp above = grasp_for_pair(a, b, Y, geometry);  // X x Y = +Z
  EXPECT_FALSE(above.mirrored);
  EXPECT_NEAR((above.tcp_target - Eigen::Vector3d(0, 0, 0.29)).norm(), 0.0, 1e-12);
  const Grasp below = grasp_for_pair(a, b, -Y, geometry);  // X x -Y = -Z: below, mirrored
  EXPECT_TRUE(below.mirrored);
  EXPECT_NEAR((below.approach - Z).norm(), 0.0, 1e-12);
  EXPECT_NEAR((below.tcp_target - Eigen::Vector3d(0, 0, 0.29)).norm(), 0.0, 1e-12);
}

TEST(GraspGeometry, FallbackWhenPlaneNormalIsAlongThePrincipalComponent) {
  const Face a = rectangle(0, {0.02, 0, 0.2}, X, Y, 0.03, Z, 0.03);
  const Face b = rectangle(1, {-0.02, 0, 0.2}, -X, Y, 0.02, Z, 0.02);
  const Grasp g = grasp_for_pair(a, b, X, GraspGeometryParameters{});
  EXPECT_TRUE(g.approach_fallback);
  EXPECT_NEAR((g.approach - Z).norm(), 0.0, 1e-12);
}

TEST(GraspGeometry, FingerLineAndDroppedFingers) {
  // Approach +Z (pc = Y); the finger face has normal +X, so the finger line
  // is u = X x Z = -Y: index at +1.1 cm, middle at -1.1 cm, ring at -3.3 cm,
  // pinkie at -5.5 cm in y from the finger face's centre.
  const Face thumb_side = rectangle(1, {-0.02, 0, 0.2}, -X, Y, 0.01, Z, 0.01);
  const GraspGeometryParameters geometry;
  const Face wide = rectangle(0, {0.02, 0, 0.2}, X, Y, 0.06, Z, 0.02);     // |y| <= 6 cm
  const Grasp all = grasp_for_pair(wide, thumb_side, Y, geometry);
  EXPECT_NEAR((all.finger_line - (-Y)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((all.index - Eigen::Vector3d(0.02, 0.011, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((all.middle - Eigen::Vector3d(0.02, -0.011, 0.2)).norm(), 0.0, 1e-12);
  ASSERT_TRUE(all.ring.has_value());
  ASSERT_TRUE(all.pinkie.has_value());
  EXPECT_NEAR((*all.ring - Eigen::Vector3d(0.02, -0.033, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((*all.pinkie - Eigen::Vector3d(0.02, -0.055, 0.2)).norm(), 0.0, 1e-12);

  const Face medium = rectangle(0, {0.02, 0, 0.2}, X, Y, 0.04, Z, 0.02);   // pinkie (5.5 cm) outside
  const Grasp three = grasp_for_pair(medium, thumb_side, Y, geometry);
  EXPECT_TRUE(three.ring.has_value());
  EXPECT_FALSE(three.pinkie.has_value());

  const Face narrow = rectangle(0, {0.02, 0, 0.2}, X, Y, 0.02, Z, 0.02);   // ring (3.3 cm) outside too
  const Grasp two = grasp_for_pair(narrow, thumb_side, Y, geometry);
  EXPECT_FALSE(two.ring.has_value());
  EXPECT_FALSE(two.pinkie.has_value());
}

// The faces of a 5 x 7 x 15 cm box centred at the origin.
FaceSet box_faces() {
  FaceSet set;
  set.principal_component = Z;
  const double hx = 0.025, hy = 0.035, hz = 0.075;
  set.faces = {rectangle(0, {hx, 0, 0}, X, Y, hy, Z, hz),   rectangle(1, {-hx, 0, 0}, -X, Y, hy, Z, hz),
               rectangle(2, {0, hy, 0}, Y, X, hx, Z, hz),   rectangle(3, {0, -hy, 0}, -Y, X, hx, Z, hz),
               rectangle(4, {0, 0, hz}, Z, X, hx, Y, hy),   rectangle(5, {0, 0, -hz}, -Z, X, hx, Y, hy)};
  return set;
}

TEST(PlanGrasps, BoxHasTwoValidPairsOfThree) {
  const GraspSet grasps = plan_grasps(box_faces(), frh4(), GraspGeometryParameters{});
  ASSERT_EQ(grasps.affordances.size(), 15u);
  EXPECT_EQ(grasps.valid_count(), 2u);
  for (std::size_t i = 1; i < grasps.affordances.size(); ++i) {
    EXPECT_GE(grasps.affordances[i - 1].filters.score, grasps.affordances[i].filters.score);
  }
  // Equal scores keep face-id order: the 5 cm pair (0, 1) before the 7 cm pair (2, 3).
  EXPECT_EQ(grasps.affordances[0].face_1, 0);
  EXPECT_EQ(grasps.affordances[0].face_2, 1);
  EXPECT_EQ(grasps.affordances[1].face_1, 2);
  EXPECT_EQ(grasps.affordances[1].face_2, 3);
  for (const Affordance& a : grasps.affordances) {
    EXPECT_EQ(a.grasp.has_value(), a.filters.valid);
    if (a.face_1 == 4 && a.face_2 == 5) {  // 15 cm apart: beyond the hand's 10 cm span
      EXPECT_EQ(a.filters.face_distance, 0.0);
      EXPECT_EQ(a.filters.parallelism, 1.1);
      EXPECT_FALSE(a.filters.valid);
    }
  }
}

TEST(PlanGrasps, NoFacesOrOneFaceGiveAnEmptyResult) {
  FaceSet set = box_faces();
  set.faces.resize(1);
  EXPECT_TRUE(plan_grasps(set, frh4(), GraspGeometryParameters{}).affordances.empty());
  set.faces.clear();
  EXPECT_TRUE(plan_grasps(set, frh4(), GraspGeometryParameters{}).affordances.empty());
}

// `count` faces tangent to a 5 cm sphere, each a 12-gon of radius 0.5 to
// 2.5 cm (as in benchmarks/planning/bench_grasps.cpp): many opposing and
// overlapping pairs.
FaceSet sphere_faces(int count, std::uint64_t seed) {
  Random random(seed);
  FaceSet set;
  set.principal_component = Z;
  for (int i = 0; i < count; ++i) {
    Face face;
    face.id = i;
    face.normal = random.unit_vector();
    face.centroid = Eigen::Vector3d(0.4, 0.0, 0.2) + 0.05 * face.normal;
    const PlaneFrame frame = make_plane_frame(face.centroid, face.normal);
    const double radius = random.uniform(0.005, 0.025);
    for (int k = 0; k < 12; ++k) {
      const double a = 2.0 * 3.14159265358979 * k / 12.0;
      face.boundary.push_back(frame.to_world(Eigen::Vector2d(radius * std::cos(a), radius * std::sin(a))));
    }
    face.area = 3.0 * radius * radius;  // the 12-gon's area
    set.faces.push_back(std::move(face));
  }
  return set;
}

TEST(PlanGrasps, TheThreadCountDoesNotChangeTheResult) {
  const FaceSet faces = sphere_faces(60, 3);
  const GraspSet one = plan_grasps(faces, frh4(), GraspGeometryParameters{}, 1);
  ASSERT_EQ(one.affordances.size(), 60u * 59u / 2u);
  ASSERT_GT(one.valid_count(), 10u);
  const std::string expected = format_json(grasps_to_json(one));
  for (int threads : {2, 3, 8}) {
    EXPECT_EQ(format_json(grasps_to_json(plan_grasps(faces, frh4(), GraspGeometryParameters{}, threads))), expected)
        << threads << " threads";
  }
}

// Face ids out of the faces' order (extract-faces orders faces by area), and
// copies of faces under other ids, so that many pairs have equal scores:
// the ranking is by decreasing score, equal scores by (face_1, face_2) ids.
TEST(PlanGrasps, RanksByScoreThenByFaceIds) {
  FaceSet faces = sphere_faces(30, 6);
  for (int k = 0; k < 10; ++k) faces.faces.push_back(faces.faces[3 * k]);
  for (std::size_t i = 0; i < faces.faces.size(); ++i) faces.faces[i].id = static_cast<int>((i * 17) % 41) + 5;
  const GraspSet grasps = plan_grasps(faces, frh4(), GraspGeometryParameters{}, 2);
  ASSERT_EQ(grasps.affordances.size(), 40u * 39u / 2u);
  std::size_t equal_scores = 0;
  for (std::size_t k = 0; k + 1 < grasps.affordances.size(); ++k) {
    const Affordance& a = grasps.affordances[k];
    const Affordance& b = grasps.affordances[k + 1];
    ASSERT_GE(a.filters.score, b.filters.score) << "rank " << k;
    if (a.filters.score != b.filters.score) continue;
    ++equal_scores;
    EXPECT_LT(std::make_pair(a.face_1, a.face_2), std::make_pair(b.face_1, b.face_2)) << "rank " << k;
  }
  EXPECT_GT(equal_scores, 20u);
}

TEST(PlanGrasps, EveryPairHasTheFiltersOfEvaluatePairBitForBit) {
  const FaceSet faces = sphere_faces(40, 4);
  const GraspSet grasps = plan_grasps(faces, frh4(), GraspGeometryParameters{}, 2);
  std::size_t overlapping = 0;
  for (const Affordance& a : grasps.affordances) {
    const FilterOutputs expected = evaluate_pair(faces.faces[a.face_1], faces.faces[a.face_2], frh4());
    EXPECT_EQ(a.filters.phi, expected.phi);
    EXPECT_EQ(a.filters.intersection_area, expected.intersection_area);
    EXPECT_EQ(a.filters.intersection_area, mutual_visibility_area(faces.faces[a.face_1], faces.faces[a.face_2]));
    EXPECT_EQ(a.filters.distance, expected.distance);
    EXPECT_EQ(a.filters.score, expected.score);
    EXPECT_EQ(a.filters.valid, expected.valid);
    overlapping += a.filters.intersection_area > 0.0 ? 1 : 0;
  }
  EXPECT_GT(overlapping, 100u);
}

// The visibility of IV-B.2 as written out from the public geometry: both
// boundaries projected into the grasping plane at the centroids' midpoint,
// each turned counter-clockwise by the sign of its summed area, clipped.
double visibility_from_the_definition(const Face& face_1, const Face& face_2, bool& edge_on) {
  const PlaneFrame frame =
      make_plane_frame(0.5 * (face_1.centroid + face_2.centroid), grasping_plane_normal(face_1.normal, face_2.normal));
  const auto project = [&](const Face& face) {
    Polygon2 polygon;
    for (const Eigen::Vector3d& p : face.boundary) polygon.push_back(frame.to_plane(p));
    edge_on = edge_on || std::abs(signed_area(polygon)) < 1e-6 * face.area;
    if (signed_area(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
    return polygon;
  };
  return polygon_area(intersect_convex(project(face_1), project(face_2)));
}

// Faces of either orientation of their boundary, some bumpy, in pairs
// whose normals are random, opposed or nearly the same (then the grasping
// plane sees the faces almost edge-on and the orientation is decided by
// the sum, not the face's vector area).
TEST(Filters, MutualVisibilityIsTheDefinitionBitForBitAlsoEdgeOn) {
  Random random(29);
  const auto random_face = [&](const Eigen::Vector3d& centroid, const Eigen::Vector3d& normal, int id) {
    Face face;
    face.id = id;
    face.normal = normal;
    face.centroid = centroid;
    const PlaneFrame frame = make_plane_frame(face.centroid, normal);
    const int corners = 3 + static_cast<int>(random.index(10));
    const double radius = random.uniform(0.003, 0.03), turn = random.uniform(0.0, 6.28), bump = random.index(2) * 1e-4;
    for (int k = 0; k < corners; ++k) {
      const double a = turn + 2.0 * 3.14159265358979 * k / corners;
      face.boundary.push_back(frame.to_world(Eigen::Vector2d(radius * std::cos(a), radius * std::sin(a))) +
                              random.uniform(-bump, bump) * normal);
    }
    if (random.index(2) == 1) std::reverse(face.boundary.begin(), face.boundary.end());
    face.area = 0.5 * corners * radius * radius * std::sin(2.0 * 3.14159265358979 / corners);
    return face;
  };
  int edge_on_pairs = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector3d n1 = random.unit_vector();
    Eigen::Vector3d n2 = random.unit_vector();
    const std::uint64_t kind = random.index(3);
    if (kind > 0) {
      const Eigen::Vector3d axis = n1.cross(random.unit_vector()).normalized();
      const double angle = std::pow(10.0, random.uniform(-9.0, -1.0));
      n2 = Eigen::AngleAxisd(angle, axis) * (kind == 1 ? n1 : Eigen::Vector3d(-n1));
    }
    const Eigen::Vector3d c1(random.uniform(-0.05, 0.05), random.uniform(-0.05, 0.05), random.uniform(0.0, 0.1));
    const Face face_1 = random_face(c1, n1, 0);
    const Face face_2 = random_face(c1 + random.uniform(0.0, 0.04) * random.unit_vector(), n2, 1);
    bool edge_on = false;
    const double expected = visibility_from_the_definition(face_1, face_2, edge_on);
    edge_on_pairs += edge_on ? 1 : 0;
    ASSERT_EQ(mutual_visibility_area(face_1, face_2), expected) << "trial " << trial;
    ASSERT_EQ(evaluate_pair(face_1, face_2, frh4()).intersection_area, expected) << "trial " << trial;
  }
  EXPECT_GT(edge_on_pairs, 100);  // the fallback of the orientation shortcut is exercised
}

TEST(PlanGrasps, ParametersAreChecked) {
  GraspFilterParameters p = frh4();
  p.d_max = 0.005;
  EXPECT_THROW(check_filter_parameters(p, "hand.json"), InputError);
  p = frh4();
  p.k_a = 0.0;
  try {
    check_filter_parameters(p, "hand.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hand.json: parameter k_a"), std::string::npos);
  }
  GraspGeometryParameters g;
  g.finger_spacing = -0.01;
  EXPECT_THROW(check_geometry_parameters(g, "hand.json"), InputError);
}

TEST(GraspsDocument, RoundTrip) {
  GraspSet grasps = plan_grasps(box_faces(), frh4(), GraspGeometryParameters{});
  grasps.source_faces = "faces.json";
  grasps.hand = "FRH-4";
  const Json json = grasps_to_json(grasps);
  EXPECT_EQ(json.at("format"), "grasps");
  EXPECT_EQ(json.at("valid_count"), 2);
  const GraspSet back = grasps_from_json(JsonDocument::parse(format_json(json), "grasps.json", "grasps", 1));
  EXPECT_EQ(format_json(grasps_to_json(back)), format_json(json));
}

}  // namespace
}  // namespace tg
