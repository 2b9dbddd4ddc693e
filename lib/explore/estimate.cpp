#include "explore/estimate.h"

#include <limits>

#include "core/random.h"

namespace tg {

ObjectEstimate true_bounding_cube(const TriangleMesh& mesh_M, const SceneObject& object) {
  const Eigen::Matrix3d R_WM = object.orientation.normalized().toRotationMatrix();
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d high = -low;
  for (const Eigen::Vector3d& v_M : mesh_M.vertices) {
    const Eigen::Vector3d v_W = R_WM * (object.scale * v_M) + object.position;
    low = low.cwiseMin(v_W);
    high = high.cwiseMax(v_W);
  }
  ObjectEstimate box;
  if (mesh_M.vertices.empty()) {
    box.center_W = object.position;
    return box;
  }
  box.center_W = 0.5 * (low + high);
  box.size = (high - low).maxCoeff();
  return box;
}

ObjectEstimate rough_estimate(const Scene& scene, const TriangleMesh& mesh_M, std::uint64_t seed) {
  if (scene.estimate.has_explicit_box) return ObjectEstimate{scene.estimate.center, scene.estimate.size};
  ObjectEstimate box = true_bounding_cube(mesh_M, scene.object);
  // A stream of its own, so the estimate does not change with how many
  // random numbers other stages draw from the same seed.
  Random random(seed ^ 0x65737469'6d617465ULL);  // "estimate"
  box.center_W += scene.estimate.position_error * random.unit_vector();
  box.size *= random.uniform(1.0 - scene.estimate.size_error, 1.0 + scene.estimate.size_error);
  return box;
}

Json to_json(const ObjectEstimate& estimate) {
  return Json{{"center", tg::to_json(estimate.center_W)}, {"size", estimate.size}};
}

}  // namespace tg
