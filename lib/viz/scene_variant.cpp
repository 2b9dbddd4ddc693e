#include "viz/scene_variant.h"

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "core/constants.h"
#include "core/error.h"

namespace tg {

namespace {

// Relative to `folder` when both lie in one tree (their first component
// below the root agrees, e.g. /work/...), so a run folder moves with its
// tree; absolute otherwise (a run in /tmp of data in /work).
std::string relative_path(const std::string& path, const std::string& folder) {
  const std::filesystem::path absolute = std::filesystem::absolute(path).lexically_normal();
  if (folder.empty()) return absolute.string();
  const std::filesystem::path base = std::filesystem::absolute(folder).lexically_normal();
  auto top = [](const std::filesystem::path& p) {
    auto it = p.begin();
    if (it != p.end()) ++it;  // the root "/"
    return it == p.end() ? std::string() : it->string();
  };
  if (top(absolute).empty() || top(absolute) != top(base)) return absolute.string();
  return absolute.lexically_relative(base).string();
}

}  // namespace

void SceneVariation::check() const {
  require_input(!position || position->allFinite(), "option --position", "must be three finite numbers");
  require_input(translation.allFinite(), "option --translate", "must be three finite numbers");
  require_input(std::isfinite(yaw_deg), "option --yaw-deg", "must be finite, got " + number_text(yaw_deg));
}

Scene vary_scene(const Scene& base, const SceneVariation& variation) {
  variation.check();
  Scene scene = base;
  const Eigen::Vector3d old_position = scene.object.position;
  if (variation.position) scene.object.position = *variation.position;
  scene.object.position += variation.translation;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(variation.yaw_deg * kPi / 180.0, Eigen::Vector3d::UnitZ()));
  scene.object.orientation = (turn * scene.object.orientation).normalized();
  if (scene.estimate.has_explicit_box) {
    scene.estimate.center = scene.object.position + turn * (scene.estimate.center - old_position);
  }
  if (variation.seed) scene.seed = *variation.seed;
  return scene;
}

Json scene_to_json_relative_to(const Scene& scene, const std::string& folder) {
  Json document = scene_to_json(scene);
  document["object"]["mesh"] = relative_path(scene.object.mesh, folder);
  document["robot"]["urdf"] = relative_path(scene.robot.urdf, folder);
  document["robot"]["hand_profile"] = relative_path(scene.robot.hand_profile, folder);
  return document;
}

}  // namespace tg
