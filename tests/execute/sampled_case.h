#pragma once
// Shared by the tests of lib/execute: a bundled scene with its robot, and the
// affordances planned on a cloud sampled from its object.

#include <cstddef>
#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "core/cloud.h"
#include "core/mesh_io.h"
#include "faces/faces.h"
#include "grasp/grasp.h"
#include "hand/hand_profile.h"
#include "robot/robot_model.h"
#include "scene/scene.h"
#include "support/sampled_object.h"

namespace tg {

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
    cloud = testing::sample_cloud(read_mesh(scene.object.mesh), count, seed);
    const Eigen::Matrix3d R = scene.object.orientation.toRotationMatrix();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      cloud.positions[i] = R * (scene.object.scale * cloud.positions[i]) + scene.object.position;
      cloud.normals[i] = R * cloud.normals[i];
    }
    const HandProfile& hand = robot.hand();
    grasps = plan_grasps(extract_faces(cloud, FaceExtractionOptions{}), hand.filters, hand.geometry);
  }
};

}  // namespace tg
