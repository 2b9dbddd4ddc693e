#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/random.h"
#include "execute/grasp_execution.h"
#include "execute/hand_model.h"
#include "faces/faces.h"
#include "grasp/grasp.h"
#include "surface/sampling.h"

namespace tg {
namespace {

// A scene and a cloud sampled from its object's surface (as `sample-surface
// MESH -n COUNT --seed SEED --scene SCENE` makes it), turned into faces and
// affordances by the planning stages: a scripted grasp that needs no
// exploration.
struct SampledCase {
  Scene scene;
  RobotModel robot;
  OrientedCloud cloud;
  GraspSet grasps;

  SampledCase(const std::string& scene_name, std::size_t count, std::uint64_t seed)
      : scene(read_scene(data_directory() + "/scenes/" + scene_name + ".json")),
        robot(RobotModel::load(scene.robot.urdf, read_hand_profile(scene.robot.hand_profile))) {
    const TriangleMesh mesh = read_mesh(scene.object.mesh);
    Random random(seed);
    SurfaceSamplingOptions sampling;
    sampling.count = count;
    cloud = sample_surface(mesh, sampling, random).cloud;
    const Eigen::Matrix3d R = scene.object.orientation.toRotationMatrix();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      cloud.positions[i] = R * (scene.object.scale * cloud.positions[i]) + scene.object.position;
      cloud.normals[i] = R * cloud.normals[i];
    }
    const HandProfile& hand = robot.hand();
    grasps = plan_grasps(extract_faces(cloud, FaceExtractionOptions{}), hand.filters, hand.geometry);
  }
};

// The box scene (5 x 7 x 15 cm, standing at (0.4, 0, 0.2)).
struct BoxCase : SampledCase {
  BoxCase() : SampledCase("box", 1500, 17) {}
};

TEST(ExecuteGrasp, ScriptedGraspOnABoxLiftsIt) {
  seed_planner(1);
  const BoxCase box;
  ASSERT_GT(box.grasps.valid_count(), 0u);
  ExecutionOptions options;
  const ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, box.grasps, options);
  ASSERT_EQ(result.attempts.size(), 1u);
  const Attempt& a = result.attempts.front();
  EXPECT_TRUE(result.success) << result.reason << ": " << result.detail;
  EXPECT_EQ(result.reason, "none");
  EXPECT_GE(a.object_rise, 0.8 * options.lift_height);
  EXPECT_NEAR(a.hold_time, options.hold_time, 0.05);
  EXPECT_NE(std::find(a.fingers_in_contact.begin(), a.fingers_in_contact.end(), Sensor::thumb),
            a.fingers_in_contact.end());
  // The verdict can be checked from the recorded trajectory alone: the object
  // rests until the fixture goes, then rises with the TCP.
  ASSERT_FALSE(a.trajectory.empty());
  EXPECT_EQ(a.trajectory.size(), static_cast<std::size_t>(a.control_steps));
  const double rise = a.trajectory.back().object_p_W.z() - a.trajectory.front().object_p_W.z();
  EXPECT_GE(rise, 0.8 * options.lift_height);
  EXPECT_EQ(a.plan.status, PlanStatus::solved);
  EXPECT_GE(a.plan.path.size(), 2u);
}

// The sphere (r 4 cm) held by a three-finger pinch: it needs the hand's own
// pinch direction on the grasp and the balanced squeeze (docs/execution.md
// §6). Of 8 sampled clouds (seeds 1-8, 3000 points) 5 lift with --fallback;
// this is seed 4, whose best-ranked affordance the arm cannot reach.
TEST(ExecuteGrasp, ScriptedGraspOnTheSphereLiftsIt) {
  seed_planner(1);
  const SampledCase sphere("sphere", 3000, 4);
  ASSERT_GT(sphere.grasps.valid_count(), 1u);
  ExecutionOptions options;
  options.fallback = true;
  const ExecutionResult result = execute_grasp(sphere.scene, sphere.robot, sphere.cloud, sphere.grasps, options);
  EXPECT_TRUE(result.success) << result.reason << ": " << result.detail;
  const Attempt& a = result.attempts[result.chosen];
  EXPECT_GE(a.object_rise, 0.8 * options.lift_height);
  EXPECT_NE(std::find(a.fingers_in_contact.begin(), a.fingers_in_contact.end(), Sensor::thumb),
            a.fingers_in_contact.end());
  EXPECT_TRUE(a.pinch_direction_H.isApprox(hand_pinch(sphere.robot, sphere.robot.initial_configuration(), a.pinch_closure).direction_H) ||
              a.pinch_direction_H.isApprox(Eigen::Vector3d::UnitX()));
}

TEST(ExecuteGrasp, TheSameGraspWithoutFrictionSlips) {
  seed_planner(1);
  BoxCase box;
  box.scene.physics.friction = 0.0;
  const ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, box.grasps, ExecutionOptions{});
  ASSERT_EQ(result.attempts.size(), 1u);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.reason, "slipped") << result.detail;
  EXPECT_LT(result.attempts.front().object_rise, 0.8 * 0.10);
}

TEST(ExecuteGrasp, NoValidAffordanceIsAValidResult) {
  const BoxCase box;
  GraspSet none = box.grasps;
  for (Affordance& a : none.affordances) a.grasp.reset();
  const ExecutionResult result = execute_grasp(box.scene, box.robot, box.cloud, none, ExecutionOptions{});
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.reason, "no_valid_grasp");
  EXPECT_TRUE(result.attempts.empty());
  const Json json = result_to_json(result, ExecutionOptions{}, Json::object(), Json::object(), false);
  EXPECT_EQ(json["format"], "result");
  EXPECT_EQ(json["reason"], "no_valid_grasp");
  EXPECT_TRUE(json["affordance"].is_null());
}

TEST(ExecuteGrasp, ANamedInvalidAffordanceIsRefused) {
  const BoxCase box;
  auto invalid = std::find_if(box.grasps.affordances.begin(), box.grasps.affordances.end(),
                              [](const Affordance& a) { return !a.grasp; });
  ASSERT_NE(invalid, box.grasps.affordances.end());
  ExecutionOptions options;
  options.affordance = static_cast<int>(invalid - box.grasps.affordances.begin());
  EXPECT_THROW(execute_grasp(box.scene, box.robot, box.cloud, box.grasps, options), InputError);
}

TEST(ExecuteGrasp, AGoalOutOfTheArmsReachIsUnreachable) {
  const BoxCase box;
  Grasp grasp = *box.grasps.affordances.front().grasp;
  for (Eigen::Vector3d* p : {&grasp.centre, &grasp.tcp_target, &grasp.thumb, &grasp.index, &grasp.middle})
    *p += Eigen::Vector3d(2.0, 0.0, 0.0);
  grasp.ring.reset();
  grasp.pinkie.reset();
  const Attempt a = execute_affordance(box.scene, box.robot, box.cloud, grasp, ExecutionOptions{});
  EXPECT_EQ(a.reason, "unreachable");
  EXPECT_FALSE(a.planned);
}

TEST(ExecutionOptions, CheckNamesTheOption) {
  ExecutionOptions options;
  options.lift_ratio = 1.5;
  try {
    options.check();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lift_ratio"), std::string::npos);
  }
}

}  // namespace
}  // namespace tg
