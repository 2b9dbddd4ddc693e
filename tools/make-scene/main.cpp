// make-scene --base SCENE.json -o SCENE.json [--position X Y Z] [--translate DX DY DZ] [--yaw-deg A] [--seed S]
// A scene variant for sweeps (docs/pipelines.md), read and written with lib/scene.
#include <filesystem>

#include "core/json_io.h"
#include "core/tool.h"
#include "scene/scene.h"
#include "viz/scene_variant.h"

int main(int argc, char** argv) {
  tg::Tool tool("make-scene",
                "A variant of a scene for sweeps: the object placed at --position, moved by --translate, turned\n"
                "by --yaw-deg about the vertical axis through it, and/or given another --seed. Every default is\n"
                "written out and the file paths are made relative to the output's folder.");
  std::string base, output;
  std::vector<double> position, translation;
  std::uint64_t seed = 0;
  tg::SceneVariation variation;
  CLI::App& app = tool.app();
  app.add_option("--base", base, "the scene to vary")->required();
  tool.add_output(output, "the varied scene (JSON; '-' for stdout)");
  app.add_option("--position", position, "object position X Y Z (m, world)")->expected(3);
  app.add_option("--translate", translation, "then move the object by DX DY DZ (m, world)")->expected(3);
  app.add_option("--yaw-deg", variation.yaw_deg, "then turn the object about the vertical axis (degrees)")
      ->capture_default_str();
  CLI::Option* seed_option = app.add_option("--seed", seed, "scene seed (default: the base scene's)");
  return tool.run(argc, argv, [&] {
    if (!position.empty()) variation.position = Eigen::Vector3d(position[0], position[1], position[2]);
    if (!translation.empty()) variation.translation = Eigen::Vector3d(translation[0], translation[1], translation[2]);
    if (seed_option->count() > 0) variation.seed = seed;
    const tg::Scene scene = tg::vary_scene(tg::read_scene(base), variation);
    const std::string folder = output == "-" ? std::string() : std::filesystem::path(output).parent_path().string();
    tg::write_json(output, tg::scene_to_json_relative_to(scene, folder.empty() && output != "-" ? "." : folder));
    return 0;
  });
}
