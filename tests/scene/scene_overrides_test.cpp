#include "scene/scene_overrides.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/option_list.h"

namespace tg {
namespace {

TEST(SceneOverrides, NothingSetKeepsTheScene) {
  SceneOverrides overrides;
  OptionList list("scene overrides");
  declare_seed_and_sensing(list, overrides, "seed");
  declare_estimate_and_sensor(list, overrides);
  Scene scene;
  scene.seed = 7;
  const Scene before = scene;
  apply_overrides(overrides, list, scene);
  EXPECT_EQ(scene.seed, 7u);  // --seed not given: the scene's, though the option's default is 1
  EXPECT_FALSE(scene.sensor_model.ideal);
  EXPECT_EQ(scene.sensor_model.to_json(), before.sensor_model.to_json());
  EXPECT_DOUBLE_EQ(scene.estimate.position_error, before.estimate.position_error);
  EXPECT_DOUBLE_EQ(scene.estimate.size_error, before.estimate.size_error);
}

TEST(SceneOverrides, SetValuesReplaceTheScenesAndAreChecked) {
  SceneOverrides overrides;
  OptionList list("scene overrides");
  declare_estimate_and_sensor(list, overrides);
  overrides.ideal_sensing = true;
  overrides.estimate_size_error = 0.2;
  overrides.sensor.dropout = 0.3;
  Scene scene;
  apply_overrides(overrides, list, scene);
  EXPECT_TRUE(scene.sensor_model.ideal);
  EXPECT_DOUBLE_EQ(scene.estimate.size_error, 0.2);
  EXPECT_DOUBLE_EQ(scene.sensor_model.dropout, 0.3);
  EXPECT_DOUBLE_EQ(scene.sensor_model.taxel_pitch, TactileSensorModel{}.taxel_pitch);

  overrides.sensor.dropout = 2.0;
  try {
    apply_overrides(overrides, list, scene);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("option --dropout: ", 0), 0u) << e.what();
  }
  overrides.sensor.dropout = -1.0;
  overrides.estimate_size_error = 1.0;
  EXPECT_THROW(list.check(), InputError);  // the relative size error must stay below 1
}

}  // namespace
}  // namespace tg
