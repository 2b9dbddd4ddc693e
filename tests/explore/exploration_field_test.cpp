#include "explore/exploration_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/random.h"
#include "explore/estimate.h"
#include "support/check_refuses.h"

namespace tg {
namespace {

ExplorationField make_field(const SourcePlacementOptions& placement) {
  return ExplorationField(PotentialFieldOptions{}, placement, TriangulationOptions{});
}

TEST(ExplorationField, InitialFieldIsAnAttractiveGridOverTheEstimateOnly) {
  SourcePlacementOptions placement;
  placement.estimate_grid = 4;
  ExplorationField field = make_field(placement);
  const ObjectEstimate estimate{Eigen::Vector3d(0.4, 0.0, 0.2), 0.09};
  field.seed_estimate(estimate);
  const PotentialField& f = field.field();
  EXPECT_EQ(f.live_count(SourceKind::attractive), 64u);
  EXPECT_EQ(f.live_count(SourceKind::repulsive), 0u);
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d high = -low;
  for (const int id : f.attractive_ids()) {
    low = low.cwiseMin(f.source(id).p_W);
    high = high.cwiseMax(f.source(id).p_W);
  }
  EXPECT_TRUE(low.isApprox(estimate.center_W - Eigen::Vector3d::Constant(0.045)));
  EXPECT_TRUE(high.isApprox(estimate.center_W + Eigen::Vector3d::Constant(0.045)));
}

TEST(ExplorationField, ReachedWithoutContactDeletesWithContactDoesNot) {
  SourcePlacementOptions placement;
  placement.reach_radius = 0.01;
  ExplorationField field = make_field(placement);
  ObjectEstimate estimate{Eigen::Vector3d::Zero(), 0.1};
  field.seed_estimate(estimate);
  const std::size_t before = field.field().live_count(SourceKind::attractive);
  const Eigen::Vector3d corner(-0.05, -0.05, -0.05);
  EXPECT_EQ(field.on_rcp(corner + Eigen::Vector3d(0.005, 0, 0), true), 0u);
  EXPECT_EQ(field.field().live_count(SourceKind::attractive), before);
  EXPECT_EQ(field.on_rcp(corner + Eigen::Vector3d(0.005, 0, 0), false), 1u);
  EXPECT_EQ(field.field().live_count(SourceKind::attractive), before - 1);
  EXPECT_EQ(field.field().deleted_count(SourceOrigin::estimate), 1u);
}

TEST(ExplorationField, GridSourcesAreReachedWithinAFractionOfTheirSpacing) {
  SourcePlacementOptions placement;
  placement.reach_radius = 0.01;
  placement.estimate_reach_fraction = 0.5;
  placement.isolated_charges = false;
  ExplorationField field = make_field(placement);
  // 5 x 5 x 5 over a 20 cm box: 5 cm spacing, so grid sources are reached within 2.5 cm.
  field.seed_estimate(ObjectEstimate{Eigen::Vector3d::Zero(), 0.2});
  EXPECT_NEAR(field.estimate_reach(), 0.025, 1e-12);
  const Eigen::Vector3d corner(-0.1, -0.1, -0.1);
  EXPECT_EQ(field.on_rcp(corner + Eigen::Vector3d(0.02, 0.02, 0), false), 0u);  // 2.8 cm from the nearest
  EXPECT_EQ(field.on_rcp(corner + Eigen::Vector3d(0.02, 0, 0), false), 1u);
  // Sources of other origins keep reach_radius.
  placement.isolated_charges = true;
  placement.isolated_charge_offset = 0.01;
  ExplorationField charges = make_field(placement);
  charges.seed_estimate(ObjectEstimate{Eigen::Vector3d::Zero(), 0.2});
  charges.on_contact(Eigen::Vector3d(0.5, 0.5, 0.5), 0);
  ASSERT_EQ(charges.field().live_count(SourceOrigin::isolated), 8u);
  // 1.5 cm from the nearest charge: beyond reach_radius, within the grid's reach.
  EXPECT_EQ(charges.on_rcp(Eigen::Vector3d(0.51, 0.51, 0.525), false), 0u);
  EXPECT_EQ(charges.on_rcp(Eigen::Vector3d(0.51, 0.51, 0.515), false), 1u);

  // Fraction 0: the grid too keeps reach_radius.
  placement.estimate_reach_fraction = 0.0;
  ExplorationField fixed = make_field(placement);
  fixed.seed_estimate(ObjectEstimate{Eigen::Vector3d::Zero(), 0.2});
  EXPECT_NEAR(fixed.estimate_reach(), 0.01, 1e-12);
  EXPECT_EQ(fixed.on_rcp(corner + Eigen::Vector3d(0.02, 0, 0), false), 0u);
}

TEST(ExplorationField, TrapDeletesTheNearestAttractiveSourcesOnly) {
  SourcePlacementOptions placement;
  placement.estimate_grid = 3;
  ExplorationField field = make_field(placement);
  const ObjectEstimate estimate{Eigen::Vector3d(0.4, 0.0, 0.2), 0.2};  // grid spacing 0.1
  field.seed_estimate(estimate);
  // A repulsive source (at a cell centre, out of the grid sources' reach): never deleted by a trap.
  field.on_contact(Eigen::Vector3d(0.35, 0.05, 0.15), 1);
  const PotentialField& f = field.field();
  // Above the top face's centre: its source (3 cm) is nearest, then the four
  // edge midpoints of the top face (about 10.4 cm).
  const Eigen::Vector3d p_W(0.4, 0.0, 0.33);
  EXPECT_EQ(field.remove_nearest_attractive(p_W, 0), 0u);
  EXPECT_EQ(field.remove_nearest_attractive(p_W, 1), 1u);
  EXPECT_EQ(f.live_count(SourceKind::attractive), 26u);
  for (const int id : f.attractive_ids()) EXPECT_GT((f.source(id).p_W - p_W).norm(), 0.1);
  EXPECT_EQ(field.remove_nearest_attractive(p_W, 4), 4u);
  for (const int id : f.attractive_ids()) EXPECT_GT((f.source(id).p_W - p_W).norm(), 0.11);
  EXPECT_EQ(f.deleted_count(SourceOrigin::estimate), 5u);
  EXPECT_EQ(field.remove_nearest_attractive(p_W, 100), 22u);
  EXPECT_EQ(f.live_count(SourceKind::attractive), 0u);
  EXPECT_EQ(f.live_count(SourceKind::repulsive), 1u);
  EXPECT_EQ(field.remove_nearest_attractive(p_W, 1), 0u);
}

TEST(ExplorationField, ContactAddsRepulsiveSourceAndIsolatedChargesAroundIt) {
  SourcePlacementOptions placement;
  placement.isolated_charge_offset = 0.01;
  ExplorationField field = make_field(placement);
  const Eigen::Vector3d c(0.4, 0.0, 0.25);
  field.on_contact(c, 0);
  const PotentialField& f = field.field();
  EXPECT_EQ(f.live_count(SourceKind::repulsive), 1u);
  ASSERT_EQ(f.live_count(SourceOrigin::isolated), 8u);
  // The eight corners of a cube of half-edge 1 cm around the contact.
  for (const int id : f.attractive_ids()) {
    const Eigen::Vector3d d = f.source(id).p_W - c;
    for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(std::abs(d[axis]), 0.01, 1e-12);
  }
  // A contact with a neighbour is not isolated and gets no charges; the
  // isolated contact it neighbours is no longer isolated: its charges go.
  field.on_contact(c + Eigen::Vector3d(0.003, 0, 0), 1);
  EXPECT_EQ(f.live_count(SourceOrigin::isolated), 0u);
  EXPECT_EQ(f.deleted_count(SourceOrigin::isolated), 8u);
  EXPECT_EQ(f.live_count(SourceKind::repulsive), 2u);

  // Without isolated_charges_until_neighbour they stay (the neighbour is
  // beyond reach_radius of every charge: 1.5 cm and more).
  placement.isolated_charges_until_neighbour = false;
  ExplorationField kept = make_field(placement);
  kept.on_contact(c, 0);
  kept.on_contact(c + Eigen::Vector3d(0.003, 0, 0), 1);
  EXPECT_EQ(kept.field().live_count(SourceOrigin::isolated), 8u);
}

TEST(ExplorationField, OnlyTheNeighbouredContactsChargesGo) {
  SourcePlacementOptions placement;
  ExplorationField field = make_field(placement);
  const Eigen::Vector3d a(0.4, 0.0, 0.25);
  const Eigen::Vector3d b(0.4, 0.05, 0.25);
  field.on_contact(a, 0);
  field.on_contact(b, 0);
  ASSERT_EQ(field.field().live_count(SourceOrigin::isolated), 16u);
  field.on_contact(b + Eigen::Vector3d(0, 0, 0.004), 1);
  const PotentialField& f = field.field();
  ASSERT_EQ(f.live_count(SourceOrigin::isolated), 8u);
  for (const int id : f.attractive_ids()) EXPECT_LT((f.source(id).p_W - a).norm(), 0.02);
}

TEST(ExplorationField, IsolatedChargesCanBeSwitchedOff) {
  SourcePlacementOptions placement;
  placement.isolated_charges = false;
  ExplorationField field = make_field(placement);
  field.on_contact(Eigen::Vector3d::Zero(), 0);
  EXPECT_EQ(field.field().live_count(SourceKind::attractive), 0u);
}

TEST(ExplorationField, ContactDeletesTheAttractiveSourcesItExplored) {
  SourcePlacementOptions placement;
  placement.isolated_charges = false;
  placement.reach_radius = 0.01;
  ExplorationField field = make_field(placement);
  field.seed_estimate(ObjectEstimate{Eigen::Vector3d::Zero(), 0.1});
  const std::size_t before = field.field().live_count(SourceKind::attractive);
  field.on_contact(Eigen::Vector3d(0.05, 0.05, 0.045), 0);
  EXPECT_EQ(field.field().live_count(SourceKind::attractive), before - 1);

  placement.delete_on_contact = false;
  ExplorationField kept = make_field(placement);
  kept.seed_estimate(ObjectEstimate{Eigen::Vector3d::Zero(), 0.1});
  kept.on_contact(Eigen::Vector3d(0.05, 0.05, 0.045), 0);
  EXPECT_EQ(kept.field().live_count(SourceKind::attractive), before);
}

// Points on a sphere of radius r with a cap z > 0.6 r left unexplored but
// for its pole: the triangulation bridges the cap with large triangles.
OrientedCloud sphere_with_sparse_cap(double r) {
  OrientedCloud cloud;
  const int n = 600;
  const double golden = 3.14159265358979 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double radius = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d p(radius * std::cos(golden * i), radius * std::sin(golden * i), z);
    if (p.z() > 0.6) continue;
    cloud.positions.push_back(r * p);
    cloud.normals.push_back(p);
  }
  cloud.positions.push_back(Eigen::Vector3d(0, 0, r));
  cloud.normals.push_back(Eigen::Vector3d(0, 0, 1));
  return cloud;
}

TEST(ExplorationField, GapSourcesGoToTheCentresOfTheLargestTriangles) {
  SourcePlacementOptions placement;
  placement.gap_count = 10;
  placement.gap_min_area = 0.0;
  ExplorationField field = make_field(placement);
  const double r = 0.04;
  const OrientedCloud cloud = sphere_with_sparse_cap(r);
  const GapUpdate update = field.update_gaps(cloud, 100);
  EXPECT_EQ(update.step, 100u);
  EXPECT_EQ(update.contacts, cloud.size());
  EXPECT_GT(update.triangles, 0u);
  ASSERT_EQ(update.sources_added, 10u);
  const PotentialField& f = field.field();
  ASSERT_EQ(f.live_count(SourceOrigin::gap), 10u);
  // The largest triangles bridge the sparse cap: their centres lie above it.
  for (const int id : f.attractive_ids()) EXPECT_GT(f.source(id).p_W.z(), 0.5 * r);
  EXPECT_GT(update.largest_area, 1e-4);

  // Each lies gap_offset outside its triangle (its normal agrees with the
  // contacts' normals): farther from the sphere's centre than the chord.
  for (const int id : f.attractive_ids()) EXPECT_GT(f.source(id).p_W.norm(), r + 0.5 * placement.gap_offset);

  // Switched off: nothing.
  placement.gap_sources = false;
  ExplorationField off = make_field(placement);
  EXPECT_EQ(off.update_gaps(cloud, 100).sources_added, 0u);
  EXPECT_EQ(off.field().live_count(SourceKind::attractive), 0u);
}

TEST(ExplorationField, EachTriangulationReplacesThePreviousGapSources) {
  SourcePlacementOptions placement;
  placement.gap_min_area = 0.0;
  const OrientedCloud cloud = sphere_with_sparse_cap(0.04);
  ExplorationField field = make_field(placement);
  field.update_gaps(cloud, 100);
  field.update_gaps(cloud, 200);
  EXPECT_EQ(field.field().live_count(SourceOrigin::gap), 10u);
  EXPECT_EQ(field.field().deleted_count(SourceOrigin::gap), 10u);

  // Accumulating instead: the same ten triangles get a second source each.
  placement.gap_replace = false;
  ExplorationField piling = make_field(placement);
  piling.update_gaps(cloud, 100);
  piling.update_gaps(cloud, 200);
  EXPECT_EQ(piling.field().live_count(SourceOrigin::gap), 20u);
}

// Contacts on the top and bottom faces of a thin slab (z = +-h, normals
// +-z), sparse: the triangulation also bridges the slab.
OrientedCloud slab_faces(double h) {
  OrientedCloud cloud;
  Random random(5);
  for (int i = 0; i < 60; ++i) {
    const double side = (i % 2 == 0) ? 1.0 : -1.0;
    cloud.positions.push_back(Eigen::Vector3d(random.uniform(-0.05, 0.05), random.uniform(-0.05, 0.05), side * h));
    cloud.normals.push_back(Eigen::Vector3d(0, 0, side));
  }
  return cloud;
}

TEST(ExplorationField, TrianglesBridgingTheObjectGetNoGapSource) {
  const double h = 0.01;
  const OrientedCloud cloud = slab_faces(h);
  SourcePlacementOptions placement;
  placement.gap_min_area = 0.0;
  placement.gap_offset = 0.0;
  // Without the normal test some of the largest triangles bridge the slab:
  // their centres lie inside it.
  placement.gap_max_normal_angle = 3.141592653589793;
  ExplorationField any = make_field(placement);
  ASSERT_EQ(any.update_gaps(cloud, 100).sources_added, 10u);
  int inside = 0;
  for (const int id : any.field().attractive_ids()) inside += std::abs(any.field().source(id).p_W.z()) < 0.9 * h;
  ASSERT_GT(inside, 0);
  // With it, every gap source lies on a face, in a gap between its contacts.
  placement.gap_max_normal_angle = 1.0;
  ExplorationField faces = make_field(placement);
  EXPECT_EQ(faces.update_gaps(cloud, 100).sources_added, 10u);
  for (const int id : faces.field().attractive_ids()) {
    EXPECT_NEAR(std::abs(faces.field().source(id).p_W.z()), h, 1e-9);
  }
}

// A field over `estimate` whose grid goals are all gone, as when the robot
// has reached, explored or given up on every one: what refill starts from.
ExplorationField emptied_field(int estimate_grid, const ObjectEstimate& estimate, bool refill_sources = true) {
  SourcePlacementOptions placement;
  placement.estimate_grid = estimate_grid;
  placement.isolated_charges = false;
  placement.refill_sources = refill_sources;
  ExplorationField field = make_field(placement);
  field.seed_estimate(estimate);
  field.remove_nearest_attractive(estimate.center_W, estimate_grid * estimate_grid * estimate_grid);
  return field;
}

TEST(ExplorationField, RefillPutsGoalsAtTheCellCentresThenAtTheNodes) {
  const ObjectEstimate estimate{Eigen::Vector3d(0.4, 0.0, 0.2), 0.2};  // spacing 0.1, reach 0.05
  ExplorationField field = emptied_field(3, estimate);
  const PotentialField& f = field.field();
  ASSERT_EQ(field.live_attractive(), 0u);

  // Round 1: the 2 x 2 x 2 cell centres, 5 cm from the box's centre along each axis.
  const RefillUpdate first = field.refill(estimate, 1, 700);
  EXPECT_EQ(first.step, 700u);
  EXPECT_EQ(first.round, 1);
  EXPECT_EQ(first.grid, "centres");
  EXPECT_EQ(first.sources_added, 8u);
  EXPECT_EQ(first.places_left_out, 0u);
  ASSERT_EQ(f.live_count(SourceOrigin::estimate), 8u);
  for (const int id : f.attractive_ids()) {
    const Eigen::Vector3d d = f.source(id).p_W - estimate.center_W;
    EXPECT_NEAR(d.cwiseAbs().minCoeff(), 0.05, 1e-12);
    EXPECT_NEAR(d.cwiseAbs().maxCoeff(), 0.05, 1e-12);
  }
  // The refilled goals are the estimate's: reached within the grid's reach.
  EXPECT_EQ(field.on_rcp(estimate.center_W + Eigen::Vector3d(0.05, 0.05, 0.05 + 0.049), false), 1u);

  // Round 2: the 27 nodes again.
  field.remove_nearest_attractive(estimate.center_W, 100);
  const RefillUpdate second = field.refill(estimate, 2, 900);
  EXPECT_EQ(second.grid, "nodes");
  EXPECT_EQ(second.sources_added, 27u);
  EXPECT_EQ(f.added_count(SourceOrigin::estimate), 27u + 8u + 27u);
}

TEST(ExplorationField, RefillTakesTheOtherKindWhenOneHasNoPlaceLeft) {
  const ObjectEstimate estimate{Eigen::Vector3d(0.4, 0.0, 0.2), 0.1};  // spacing 0.1, reach 0.05
  ExplorationField field = emptied_field(2, estimate);
  // A contact at the one cell centre, the box's centre: round 1 puts its goals at the 8 nodes.
  field.on_contact(estimate.center_W, 0);
  const RefillUpdate first = field.refill(estimate, 1, 100);
  EXPECT_EQ(first.grid, "nodes");
  EXPECT_EQ(first.sources_added, 8u);
  EXPECT_EQ(first.places_left_out, 1u);
  // Every node passed without contact: no place of either kind is left.
  for (const int id : std::vector<int>(field.field().attractive_ids())) {
    field.on_rcp(field.field().source(id).p_W, false);
  }
  ASSERT_EQ(field.live_attractive(), 0u);
  const RefillUpdate second = field.refill(estimate, 2, 200);
  EXPECT_EQ(second.grid, "none");
  EXPECT_EQ(second.sources_added, 0u);
  EXPECT_EQ(second.places_left_out, 9u);
}

TEST(ExplorationField, RefillLeavesOutPlacesTouchedOrPassedThrough) {
  const ObjectEstimate estimate{Eigen::Vector3d(0.4, 0.0, 0.2), 0.2};  // reach 0.05
  ExplorationField field = emptied_field(3, estimate);
  const Eigen::Vector3d centre_high = estimate.center_W + Eigen::Vector3d(0.05, 0.05, 0.05);
  const Eigen::Vector3d centre_low = estimate.center_W - Eigen::Vector3d(0.05, 0.05, 0.05);
  // A contact 4 cm from one cell centre, and an RCP passing 4.5 cm from another without contact.
  field.on_contact(centre_high + Eigen::Vector3d(0.0, 0.0, 0.04), 0);
  field.on_rcp(centre_low - Eigen::Vector3d(0.045, 0.0, 0.0), false);
  // An RCP in contact passes nothing: its place is not free space.
  field.on_rcp(estimate.center_W + Eigen::Vector3d(-0.05, 0.05, 0.05), true);
  const RefillUpdate update = field.refill(estimate, 1, 100);
  EXPECT_EQ(update.sources_added, 6u);
  EXPECT_EQ(update.places_left_out, 2u);
  const PotentialField& f = field.field();
  for (const int id : f.attractive_ids()) {
    EXPECT_GT((f.source(id).p_W - centre_high).norm(), 0.01);
    EXPECT_GT((f.source(id).p_W - centre_low).norm(), 0.01);
  }
}

TEST(ExplorationField, RefillSwitchedOffRemembersNothing) {
  const ObjectEstimate estimate{Eigen::Vector3d(0.4, 0.0, 0.2), 0.2};
  ExplorationField field = emptied_field(3, estimate, false);
  field.on_contact(estimate.center_W + Eigen::Vector3d(0.05, 0.05, 0.09), 0);
  // Called anyway, it leaves nothing out: the field kept no contacts and no free space.
  EXPECT_EQ(field.refill(estimate, 1, 100).places_left_out, 0u);
}

TEST(ExplorationField, TooFewContactsAreNotTriangulated) {
  ExplorationField field = make_field(SourcePlacementOptions{});
  OrientedCloud cloud;
  for (int i = 0; i < 5; ++i) cloud.positions.push_back(Eigen::Vector3d(i * 0.01, (i % 2) * 0.01, (i % 3) * 0.01));
  EXPECT_EQ(field.update_gaps(cloud, 100).sources_added, 0u);
}

TEST(ExplorationField, OptionsAreChecked) {
  using testing::check_refuses;
  EXPECT_TRUE(check_refuses<SourcePlacementOptions>([](auto& o) { o.gap_interval = 0; }, "gap-interval"));
  EXPECT_TRUE(check_refuses<SourcePlacementOptions>([](auto& o) { o.estimate_reach_fraction = 1.5; },
                                                    "estimate-reach-fraction"));
  EXPECT_TRUE(check_refuses<SourcePlacementOptions>([](auto& o) { o.refill_rounds = -1; }, "refill-rounds"));
}

TEST(RoughEstimate, IsTheTrueBoxDisturbedByTheSeededError) {
  TriangleMesh mesh;
  mesh.vertices = {{-0.02, -0.03, -0.05}, {0.02, 0.03, 0.05}, {0.02, -0.03, 0.05}};
  mesh.triangles = {{0, 1, 2}};
  Scene scene;
  scene.object.position = Eigen::Vector3d(0.4, 0.0, 0.2);
  scene.estimate.position_error = 0.02;
  scene.estimate.size_error = 0.2;
  const ObjectEstimate truth = true_bounding_cube(mesh, scene.object);
  EXPECT_TRUE(truth.center_W.isApprox(Eigen::Vector3d(0.4, 0.0, 0.2)));
  EXPECT_NEAR(truth.size, 0.10, 1e-12);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ObjectEstimate e = rough_estimate(scene, mesh, seed);
    EXPECT_NEAR((e.center_W - truth.center_W).norm(), 0.02, 1e-12);
    EXPECT_GE(e.size, 0.08 - 1e-12);
    EXPECT_LE(e.size, 0.12 + 1e-12);
    const ObjectEstimate again = rough_estimate(scene, mesh, seed);
    EXPECT_EQ(e.center_W, again.center_W);
    EXPECT_EQ(e.size, again.size);
  }
  EXPECT_NE(rough_estimate(scene, mesh, 1).center_W, rough_estimate(scene, mesh, 2).center_W);
  // Scale and orientation apply before the box is taken.
  scene.object.scale = 2.0;
  scene.object.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(3.14159265358979 / 2, Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(true_bounding_cube(mesh, scene.object).size, 0.20, 1e-12);
  // An explicit box is taken as it is.
  scene.estimate.has_explicit_box = true;
  scene.estimate.center = Eigen::Vector3d(1, 2, 3);
  scene.estimate.size = 0.5;
  EXPECT_EQ(rough_estimate(scene, mesh, 1).center_W, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(rough_estimate(scene, mesh, 1).size, 0.5);
}

}  // namespace
}  // namespace tg
