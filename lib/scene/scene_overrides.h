#pragma once
// Tool options that replace values of the scene file for one run
// (simulate-explore, execute-grasp): the seed, ideal sensing, the rough
// estimate's errors and the tactile sensor model's fields.

#include <cstdint>
#include <string>

#include "scene/scene.h"

namespace tg {

class OptionList;

struct SceneOverrides {
  std::uint64_t seed = 1;                 // replaces the scene's seed when given
  bool ideal_sensing = false;             // exact contacts instead of the sensor model
  // Negative: keep the scene's value.
  double estimate_position_error = -1.0;  // m
  double estimate_size_error = -1.0;      // relative, below 1
  TactileSensorModel sensor = unchanged_sensor_model();

  // Every field of the sensor model negative: the scene's.
  static TactileSensorModel unchanged_sensor_model();
};

// --seed (`seed_use` says what it seeds) and --ideal-sensing.
void declare_seed_and_sensing(OptionList& list, SceneOverrides& overrides, const std::string& seed_use);
// --estimate-position-error, --estimate-size-error and the sensor model's
// fields (--position-noise, --orientation-noise, --taxel-pitch,
// --activation-force, --dropout).
void declare_estimate_and_sensor(OptionList& list, SceneOverrides& overrides);

// Applies the overrides to `scene`: the seed when `list` says it was given,
// the others when set; InputError for a sensor model out of range.
void apply_overrides(const SceneOverrides& overrides, const OptionList& list, Scene& scene);

}  // namespace tg
