#pragma once
// Scene variants for sweeps (make-scene): the object moved, turned about the
// vertical axis, or given another seed, read and written with lib/scene so
// there is one scene format. (Here rather than in lib/scene because only the
// sweeps of the pipelines need it.)

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace tg {

struct SceneVariation {
  // New object position (m, world), applied first.
  std::optional<Eigen::Vector3d> position;
  // Then added to the position (m, world): small pose perturbations.
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  // Then a turn of the object about the vertical axis through its position
  // (degrees, counter-clockwise seen from above), after its own orientation.
  double yaw_deg = 0.0;
  // New scene seed.
  std::optional<std::uint64_t> seed;

  // Throws InputError naming the option for non-finite values.
  void check() const;
};

// The varied scene. An explicit estimate box moves and turns with the object.
Scene vary_scene(const Scene& base, const SceneVariation& variation);

// scene_to_json with the file paths (object mesh, URDF, hand profile)
// relative to `folder` (the folder the document is written to) when both lie
// in one top-level tree, so a run folder moves with its tree; absolute when
// they do not or folder is empty.
Json scene_to_json_relative_to(const Scene& scene, const std::string& folder);

}  // namespace tg
