#pragma once
// The rough initial estimate of the object (paper Sec. IV-A): a cubical
// bounding box from position and space-occupancy estimates, which a stereo
// camera would give on the real robot. In simulation it is the true
// bounding box of the posed object disturbed by the scene's seeded error
// (docs/formats/scene.md, "estimate"): the centre moved by position_error in
// a random direction, the edge (the largest extent of the true box) scaled
// by a random factor in [1 - size_error, 1 + size_error]. An explicit box in
// the scene is taken as it is. This box is all the explorer knows of the
// object; the true mesh only gives the simulation its collision shape.

#include <Eigen/Core>
#include <cstdint>

#include "core/json_io.h"
#include "core/mesh.h"
#include "scene/scene.h"

namespace tg {

// The cubical box of the rough estimate.
struct ObjectEstimate {
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();  // m
  double size = 0.0;                                    // edge (m)
};

// The true axis-aligned box of the object as the scene poses mesh_M (scale,
// then orientation and position): its centre and largest extent.
ObjectEstimate true_bounding_cube(const TriangleMesh& mesh_M, const SceneObject& object);

// The explorer's estimate for `scene` (mesh_M: the object's mesh in its own
// frame, used for nothing but its bounding box), disturbed with `seed`.
ObjectEstimate rough_estimate(const Scene& scene, const TriangleMesh& mesh_M, std::uint64_t seed);

Json to_json(const ObjectEstimate& estimate);

}  // namespace tg
