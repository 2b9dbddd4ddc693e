#include "scene/scene_overrides.h"

#include <tuple>

#include "core/error.h"
#include "core/option_list.h"

namespace tg {

TactileSensorModel SceneOverrides::unchanged_sensor_model() {
  TactileSensorModel model;
  model.position_noise = model.orientation_noise_deg = model.taxel_pitch = model.activation_force = model.dropout =
      -1.0;
  return model;
}

void declare_seed_and_sensing(OptionList& list, SceneOverrides& o, const std::string& seed_use) {
  list.add("--seed", o.seed, seed_use + " (overrides the scene's seed when given; default: the scene's seed)");
  list.add("--ideal-sensing", o.ideal_sensing,
           "exact contacts (the nearest point of the touched object triangle, all sensed) instead of the scene's "
           "tactile sensor model (docs/robot.md), for ablation")
      .flag();
}

void declare_estimate_and_sensor(OptionList& list, SceneOverrides& o) {
  list.add("--estimate-position-error", o.estimate_position_error,
           "override the scene's estimate.position_error (m); negative: keep the scene's")
      .finite();
  list.add("--estimate-size-error", o.estimate_size_error,
           "override the scene's estimate.size_error (relative); negative: keep the scene's")
      .require([](double error) { return error < 1.0; }, "below 1 (negative: the scene's)");
  const TactileSensorModel defaults;
  const auto sensor = [&](const char* name, const char* key, double& field, const std::string& what,
                          double default_value) {
    list.add(name, key, field, "sensor model: " + what + "; negative: the scene's (default " +
                                  number_text(default_value) + ")");
  };
  sensor("--position-noise", "position_noise", o.sensor.position_noise, "sd of the position noise per axis (m)",
         defaults.position_noise);
  sensor("--orientation-noise", "orientation_noise_deg", o.sensor.orientation_noise_deg,
         "sd of the orientation noise per tangent axis (degrees)", defaults.orientation_noise_deg);
  sensor("--taxel-pitch", "taxel_pitch", o.sensor.taxel_pitch, "taxel pitch the position is quantised to (m, 0: none)",
         defaults.taxel_pitch);
  sensor("--activation-force", "activation_force", o.sensor.activation_force,
         "normal force below which a contact is not sensed (N)",
         defaults.activation_force);
  sensor("--dropout", "dropout", o.sensor.dropout, "probability that a contact is not reported", defaults.dropout);
}

void apply_overrides(const SceneOverrides& o, const OptionList& list, Scene& scene) {
  if (list.given("seed")) scene.seed = o.seed;
  if (o.ideal_sensing) scene.sensor_model.ideal = true;
  if (o.estimate_position_error >= 0.0) scene.estimate.position_error = o.estimate_position_error;
  if (o.estimate_size_error >= 0.0) scene.estimate.size_error = o.estimate_size_error;
  // Each override checked as it is set, so the message names its option.
  TactileSensorModel& model = scene.sensor_model;
  for (auto [value, field, option] : {std::tuple{o.sensor.position_noise, &model.position_noise, "--position-noise"},
                                      std::tuple{o.sensor.orientation_noise_deg, &model.orientation_noise_deg,
                                                 "--orientation-noise"},
                                      std::tuple{o.sensor.taxel_pitch, &model.taxel_pitch, "--taxel-pitch"},
                                      std::tuple{o.sensor.activation_force, &model.activation_force,
                                                 "--activation-force"},
                                      std::tuple{o.sensor.dropout, &model.dropout, "--dropout"}}) {
    if (value < 0.0) continue;
    *field = value;
    model.check(std::string("option ") + option);
  }
}

}  // namespace tg
