// The centre-of-mass estimate of a contact cloud (grasp/mass_centre.h) and
// the ranking by the lever arm of the weight (grasp/planner.h, rank_by
// "mass_centre").
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/constants.h"
#include "core/random.h"
#include "faces/faces.h"
#include "grasp/mass_centre.h"
#include "grasp/planner.h"

namespace tg {
namespace {

const Eigen::Vector3d kCentre(0.4, 0.0, 0.2);

// Points on the surface of the box of half extents h about kCentre with
// outward normals: `per_face` random points on each face, and `extra` more on
// the +x face (a face the sensors touched far more often than the others).
OrientedCloud box_surface(const Eigen::Vector3d& h, int per_face, int extra, std::uint64_t seed) {
  Random random(seed);
  OrientedCloud cloud;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {-1.0, 1.0}) {
      const int count = per_face + (axis == 0 && sign > 0 ? extra : 0);
      for (int i = 0; i < count; ++i) {
        Eigen::Vector3d p;
        for (int k = 0; k < 3; ++k) p(k) = h(k) * random.uniform(-1.0, 1.0);
        p(axis) = sign * h(axis);
        cloud.positions.push_back(kCentre + p);
        cloud.normals.push_back(sign * Eigen::Vector3d::Unit(axis));
      }
    }
  }
  return cloud;
}

TEST(MassCentre, TheHullCentroidOfATetrahedronIsTheMeanOfItsCorners) {
  const std::vector<Eigen::Vector3d> corners = {{0.0, 0.0, 0.0}, {0.09, 0.0, 0.0}, {0.0, 0.06, 0.0}, {0.0, 0.0, 0.03}};
  const std::optional<Eigen::Vector3d> centre = hull_centroid(corners);
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR((*centre - Eigen::Vector3d(0.0225, 0.015, 0.0075)).norm(), 0.0, 1e-12);
}

TEST(MassCentre, PointsInsideTheHullDoNotMoveIt) {
  std::vector<Eigen::Vector3d> points;
  for (int corner = 0; corner < 8; ++corner)
    points.push_back(kCentre + Eigen::Vector3d(corner & 1 ? 0.05 : -0.05, corner & 2 ? 0.02 : -0.02,
                                               corner & 4 ? 0.03 : -0.03));
  Random random(3);
  // Interior points crowded into one corner: the mean moves, the hull does not.
  for (int i = 0; i < 500; ++i)
    points.push_back(kCentre + Eigen::Vector3d(0.04, 0.01, 0.02) +
                     0.005 * Eigen::Vector3d(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)));
  const std::optional<Eigen::Vector3d> centre = hull_centroid(points);
  ASSERT_TRUE(centre.has_value());
  EXPECT_NEAR((*centre - kCentre).norm(), 0.0, 1e-12);
}

TEST(MassCentre, ADenselyTouchedFaceDoesNotPullTheEstimate) {
  // The mean of the points moves towards the face touched 20 times as
  // often; the hull's centroid stays within a millimetre of the box centre.
  const OrientedCloud cloud = box_surface(Eigen::Vector3d(0.05, 0.03, 0.04), 40, 800, 11);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : cloud.positions) mean += p;
  mean /= static_cast<double>(cloud.size());
  const std::optional<Eigen::Vector3d> centre = hull_centroid(cloud.positions);
  ASSERT_TRUE(centre.has_value());
  EXPECT_GT((mean - kCentre).x(), 0.02);
  EXPECT_LT((*centre - kCentre).norm(), 0.001);
}

TEST(MassCentre, NoVolumeGivesNoEstimate) {
  EXPECT_FALSE(hull_centroid({}).has_value());
  EXPECT_FALSE(hull_centroid({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).has_value());
  // Coplanar: one face touched.
  std::vector<Eigen::Vector3d> plane;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) plane.push_back(Eigen::Vector3d(0.01 * i, 0.01 * j, 0.2));
  EXPECT_FALSE(hull_centroid(plane).has_value());
}

TEST(MassCentre, OnlyTheOffsetAcrossThePinchAxisAndGravityIsALever) {
  const Eigen::Vector3d grasp(0.4, 0.0, 0.2);
  const Eigen::Vector3d pinch = Eigen::Vector3d::UnitY();  // horizontal, thumb to fingers along y
  // Along the pinch (between the fingers) and above or below: no moment about the axis.
  EXPECT_NEAR(pinch_axis_lever(grasp, pinch, grasp + Eigen::Vector3d(0.0, 0.03, -0.05)), 0.0, 1e-15);
  // Across it, horizontally: the whole offset; the sign does not matter.
  EXPECT_NEAR(pinch_axis_lever(grasp, pinch, grasp + Eigen::Vector3d(-0.02, 0.01, 0.04)), 0.02, 1e-15);
  // A pinch axis 60 degrees from the vertical: z x axis is still along -x.
  const Eigen::Vector3d tilted(0.0, std::sin(kPi / 3), std::cos(kPi / 3));
  EXPECT_NEAR(pinch_axis_lever(grasp, tilted, grasp + Eigen::Vector3d(0.015, 0.02, 0.0)), 0.015, 1e-15);
  // A vertical pinch: the weight is parallel to the axis.
  EXPECT_EQ(pinch_axis_lever(grasp, Eigen::Vector3d::UnitZ(), grasp + Eigen::Vector3d(0.05, 0.05, 0.0)), 0.0);
}

TEST(Planner, RankByMassCentrePutsTheGraspNearestTheCentreOfMassFirst) {
  // A long box (12 x 4 x 5 cm) held with its long side horizontal: antipodal
  // pairs across its 4 cm at many places along its length (their lever is
  // the distance from the middle along the length), pairs across its 5 cm
  // height (a vertical pinch: no lever); its 12 cm exceed the hand's 10 cm.
  const OrientedCloud cloud = box_surface(Eigen::Vector3d(0.06, 0.02, 0.025), 300, 0, 5);
  const FaceSet faces = extract_faces(cloud, FaceExtractionOptions{});
  GraspPlanningOptions by_score;
  const GraspSet scored =
      plan_grasps_on_cloud(faces, cloud, GraspFilterParameters{}, GraspGeometryParameters{}, by_score);
  double largest = 0.0;
  for (const Affordance& a : scored.affordances)
    if (a.mass_centre_offset) largest = std::max(largest, *a.mass_centre_offset);
  EXPECT_GT(largest, 0.02) << "the box offers grasps with a long lever too";

  GraspPlanningOptions options;
  options.rank_by = "mass_centre";
  const GraspSet set = plan_grasps_on_cloud(faces, cloud, GraspFilterParameters{}, GraspGeometryParameters{}, options);
  ASSERT_GE(set.valid_count(), 3u);
  ASSERT_TRUE(set.mass_centre_estimate.has_value());
  EXPECT_LT((*set.mass_centre_estimate - kCentre).norm(), 0.003);
  double previous = 0.0;
  for (std::size_t i = 0; i < set.valid_count(); ++i) {
    const Affordance& a = set.affordances[i];
    ASSERT_TRUE(a.filters.valid && a.grasp && a.mass_centre_offset);
    EXPECT_DOUBLE_EQ(*a.mass_centre_offset,
                     pinch_axis_lever(a.grasp->centre, a.grasp->plane_normal, *set.mass_centre_estimate));
    EXPECT_GE(*a.mass_centre_offset, previous) << "rank " << i;
    previous = *a.mass_centre_offset;
  }
  EXPECT_LT(*set.affordances[0].mass_centre_offset, 0.005);
  // The document keeps the estimate and the levers.
  const GraspSet back = grasps_from_json(JsonDocument::parse(format_json(grasps_to_json(set)), "test", "grasps", 1));
  ASSERT_TRUE(back.mass_centre_estimate.has_value());
  EXPECT_TRUE(back.mass_centre_estimate->isApprox(*set.mass_centre_estimate));
  EXPECT_EQ(back.affordances[0].mass_centre_offset, set.affordances[0].mass_centre_offset);
}

}  // namespace
}  // namespace tg
