// Force closure and the Ferrari-Canny L1 epsilon (grasp/quality.h) against
// values worked out by hand.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "core/error.h"
#include "grasp/quality.h"

namespace tg {
namespace {

const Eigen::Vector3d X = Eigen::Vector3d::UnitX();
const Eigen::Vector3d Y = Eigen::Vector3d::UnitY();
const Eigen::Vector3d Z = Eigen::Vector3d::UnitZ();

// A box of half-width a along x, squeezed across x at the centres of its
// two x faces: thumb at (+a, 0, 0) (outward normal +x), finger at (-a, 0, 0).
constexpr double kHalfWidth = 0.03;
std::vector<GraspContact> opposed_pair() { return {{kHalfWidth * X, X}, {-kHalfWidth * X, -X}}; }

GraspQualityOptions options_with(double friction, int edges, double torsion) {
  GraspQualityOptions options;
  options.friction = friction;
  options.cone_edges = edges;
  options.torsional_friction = torsion;
  return options;
}

TEST(Quality, TangentFrameIsRightHandedAndAxisAligned) {
  Eigen::Vector3d t1, t2;
  tangent_frame(-X, t1, t2);
  EXPECT_TRUE(t1.isApprox(-Z));
  EXPECT_TRUE(t2.isApprox(-Y));
  tangent_frame(X, t1, t2);
  EXPECT_TRUE(t1.isApprox(Z));
  EXPECT_TRUE(t2.isApprox(-Y));
  const Eigen::Vector3d d = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  tangent_frame(d, t1, t2);
  EXPECT_NEAR(t1.dot(d), 0.0, 1e-12);
  EXPECT_NEAR(t2.dot(d), 0.0, 1e-12);
  EXPECT_NEAR(t1.cross(t2).dot(d), 1.0, 1e-12);
}

TEST(Quality, TwoOpposedFrictionlessContactsAreNotForceClosure) {
  // Both wrenches are (+-1, 0, 0; 0, 0, 0): they span one dimension.
  const GraspQuality q = grasp_quality(opposed_pair(), Eigen::Vector3d::Zero(), kHalfWidth, options_with(0.0, 8, 0.0));
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.wrench_rank, 1);
  EXPECT_EQ(q.epsilon, 0.0);
  EXPECT_EQ(q.contact_count, 2);
}

TEST(Quality, TwoOpposedHardContactsWithFrictionAreNotForceClosure) {
  // Friction adds the tangential forces and the torques about y and z, but
  // no point contact on the x axis resists a torque about x: rank 5.
  const GraspQuality q = grasp_quality(opposed_pair(), Eigen::Vector3d::Zero(), kHalfWidth, options_with(0.5, 8, 0.0));
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.wrench_rank, 5);
  EXPECT_EQ(q.epsilon, 0.0);
}

// Two soft fingers on the box, mu = 0.5, m = 4, torque length r = a,
// torsion tau (m) so that gamma = tau / r. By hand:
// With m = 4 the cone edges of the thumb (d = -x, t1 = -z, t2 = -y) are
// (-1, +-mu, 0) and (-1, 0, +-mu), their torques (p x f) / r = (0, 0, +-mu)
// and (0, -+mu, 0); the finger's (d = +x) are (1, +-mu, 0), (1, 0, +-mu) with
// torques (0, 0, -+mu), (0, +-mu, 0); torsion adds (-+1, 0, 0; +-gamma, 0, 0).
// In the orthonormal coordinates x = f_x, a = (f_y + t_z)/sqrt2,
// b = (f_y - t_z)/sqrt2, c = (f_z + t_y)/sqrt2, d = (f_z - t_y)/sqrt2, t = t_x,
// with k = sqrt2 mu, the thumb's wrenches are -e_x +- k e_a, -e_x +- k e_d,
// -e_x +- gamma e_t and the finger's +e_x +- k e_b, +e_x +- k e_c,
// +e_x +- gamma e_t. epsilon = min over unit u of the support function
//   h(u) = max(-u_x + max(k|u_a|, k|u_d|, gamma|u_t|), u_x + max(k|u_b|, k|u_c|, gamma|u_t|)).
// h is homogeneous: epsilon = 1 / sqrt(N), N the largest |u|^2 with h(u) <= 1.
// For a given u_x = x in [-1, 1] the largest components are |u_a| = |u_d| =
// (1 + x) / k, |u_b| = |u_c| = (1 - x) / k, |u_t| = (1 - |x|) / gamma, so
//   N(x) = x^2 + (4 + 4 x^2) / k^2 + (1 - |x|)^2 / gamma^2,
// convex on [0, 1] and even: its maximum is at x = 0 or |x| = 1:
//   N = max(4 / k^2 + 1 / gamma^2, 1 + 8 / k^2),  k^2 = 2 mu^2 = 0.5.
TEST(Quality, EpsilonOfTwoSoftFingersOnABoxMatchesTheHandComputation) {
  // gamma = 0.1: N = max(8 + 100, 17) = 108, epsilon = 1 / sqrt(108) = 0.0962250...
  const GraspQuality weak =
      grasp_quality(opposed_pair(), Eigen::Vector3d::Zero(), kHalfWidth, options_with(0.5, 4, 0.1 * kHalfWidth));
  EXPECT_TRUE(weak.force_closure);
  EXPECT_EQ(weak.wrench_rank, 6);
  EXPECT_NEAR(weak.epsilon, 1.0 / std::sqrt(108.0), 1e-9);
  // gamma = 0.5: N = max(8 + 4, 17) = 17 (the pure force along x is the
  // weakest direction), epsilon = 1 / sqrt(17) = 0.2425356...
  const GraspQuality strong =
      grasp_quality(opposed_pair(), Eigen::Vector3d::Zero(), kHalfWidth, options_with(0.5, 4, 0.5 * kHalfWidth));
  EXPECT_TRUE(strong.force_closure);
  EXPECT_NEAR(strong.epsilon, 1.0 / std::sqrt(17.0), 1e-9);
}

TEST(Quality, CrossPolytopeEpsilon) {
  // The 12 wrenches +-e_i: the hull is the cross-polytope whose facets are
  // s . w = 1 for the 64 sign vectors s: distance 1 / |s| = 1 / sqrt(6).
  std::vector<Wrench> wrenches;
  for (int i = 0; i < 6; ++i) {
    wrenches.push_back(Wrench::Unit(i));
    wrenches.push_back(-Wrench::Unit(i));
  }
  const GraspQuality q = wrench_space_quality(wrenches);
  EXPECT_TRUE(q.force_closure);
  EXPECT_NEAR(q.epsilon, 1.0 / std::sqrt(6.0), 1e-12);
  // Without -e_0 the origin lies on the hull's boundary: no force closure.
  wrenches.erase(wrenches.begin() + 1);
  EXPECT_FALSE(wrench_space_quality(wrenches).force_closure);
}

TEST(Quality, ThumbAgainstTwoFingersWithFrictionIsForceClosure) {
  // A third contact off the line through the other two resists the torque
  // about that line: thumb at (+a, 0, 0), index and middle at (-a, +-s, 0).
  const double s = 0.011;
  const std::vector<GraspContact> contacts = {
      {kHalfWidth * X, X}, {-kHalfWidth * X + s * Y, -X}, {-kHalfWidth * X - s * Y, -X}};
  const GraspQuality with_friction =
      grasp_quality(contacts, Eigen::Vector3d::Zero(), kHalfWidth, options_with(0.5, 8, 0.0));
  EXPECT_TRUE(with_friction.force_closure);
  EXPECT_GT(with_friction.epsilon, 0.0);
  // Without friction the forces are all along x; the fingers' torques
  // (-a, +-s, 0) x (1, 0, 0) = (0, 0, -+s) add t_z only: rank 2.
  const GraspQuality frictionless =
      grasp_quality(contacts, Eigen::Vector3d::Zero(), kHalfWidth, options_with(0.0, 8, 0.0));
  EXPECT_FALSE(frictionless.force_closure);
  EXPECT_EQ(frictionless.wrench_rank, 2);
  // More friction, a larger wrench space: epsilon grows.
  const GraspQuality more = grasp_quality(contacts, Eigen::Vector3d::Zero(), kHalfWidth, options_with(0.8, 8, 0.0));
  EXPECT_GT(more.epsilon, with_friction.epsilon);
}

TEST(Quality, ContactsOnOneSideAreNotForceClosure) {
  // Three fingers pushing on the same face cannot pull back: the forces all
  // have f_x = -1: the wrenches span 6D linearly, but their hull is flat
  // (in the hyperplane f_x = -1) and misses the origin.
  const std::vector<GraspContact> contacts = {
      {kHalfWidth * X + 0.01 * Y, X}, {kHalfWidth * X - 0.01 * Y, X}, {kHalfWidth * X + 0.01 * Z, X}};
  const GraspQuality q = grasp_quality(contacts, Eigen::Vector3d::Zero(), kHalfWidth, options_with(0.5, 8, 0.0));
  EXPECT_EQ(q.wrench_rank, 6);
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.epsilon, 0.0);
}

TEST(Quality, NoContactsAreNotForceClosure) {
  const GraspQuality q = grasp_quality({}, Eigen::Vector3d::Zero(), kHalfWidth, GraspQualityOptions{});
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.wrench_rank, 0);
}

TEST(Quality, OptionsAreChecked) {
  GraspQualityOptions options;
  EXPECT_NO_THROW(options.check("test"));
  options.cone_edges = 2;
  EXPECT_THROW(
      {
        try {
          options.check("test");
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("cone-edges"), std::string::npos);
          throw;
        }
      },
      InputError);
  options = GraspQualityOptions{};
  options.friction = -0.1;
  EXPECT_THROW(options.check("test"), InputError);
  options = GraspQualityOptions{};
  options.contact_radius = 0.0;
  EXPECT_THROW(options.check("test"), InputError);
}

}  // namespace
}  // namespace tg
