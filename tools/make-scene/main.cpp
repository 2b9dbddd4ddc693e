// make-scene --base SCENE.json -o SCENE.json [--position X Y Z] [--translate DX DY DZ] [--yaw-deg A] [--seed S]
// make-scene --mesh MESH -o SCENE.json [--centre bbox|centroid] [--scale S | --size L] [--position X Y Z] [--yaw-deg A]
// A scene variant for sweeps (docs/pipelines.md), or a new scene around any
// mesh file (docs/objects.md), read and written with lib/scene.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "core/json_io.h"
#include "core/mesh_io.h"
#include "core/tool.h"
#include "explore/estimate.h"
#include "hand/hand_profile.h"
#include "scene/mesh_scene.h"
#include "scene/scene.h"
#include "viz/scene_variant.h"

int main(int argc, char** argv) {
  tg::Tool tool("make-scene",
                R"(A variant of a scene for sweeps (--base): the object placed at --position, moved by --translate,
turned by --yaw-deg about the vertical axis through it, and/or given another --seed.
Or a new scene around any mesh file (--mesh, OFF/PLY/STL/OBJ): the mesh centred (--centre) at
--position (default 0.40 0 0.20, where the paper's objects are), scaled (--scale, or --size for the
longest side), turned by --yaw-deg; it prints the extent and the rough estimate box and warns when
no extent fits the hand's span or the arm cannot reach the object. Every default is written out
and the file paths are made relative to the output's folder.)");
  std::string base, mesh_path, output, centre = "bbox";
  std::vector<double> position, translation;
  std::uint64_t seed = 0;
  double scale = 1.0, longest_side = 0.0, mass = 0.0, density = 0.0;
  tg::SceneVariation variation;
  CLI::App& app = tool.app();
  CLI::Option* base_option = app.add_option("--base", base, "the scene to vary");
  CLI::Option* mesh_option = app.add_option("--mesh", mesh_path, "build a scene around this mesh file instead");
  base_option->excludes(mesh_option);
  tool.add_output(output, "the varied scene (JSON; '-' for stdout)");
  app.add_option("--position", position, "object position X Y Z (m, world; with --mesh: of the centre)")->expected(3);
  app.add_option("--translate", translation, "then move the object by DX DY DZ (m, world)")->expected(3);
  app.add_option("--yaw-deg", variation.yaw_deg, "then turn the object about the vertical axis (degrees)")
      ->capture_default_str();
  CLI::Option* seed_option = app.add_option("--seed", seed, "scene seed (default: the base scene's, or 1)");
  app.add_option("--centre", centre, "with --mesh: the mesh point put at --position, 'bbox' (bounding-box centre) or "
                                     "'centroid' (surface centroid)")
      ->capture_default_str();
  CLI::Option* scale_option = app.add_option("--scale", scale, "with --mesh: scale of the mesh (0.001 for millimetres)");
  CLI::Option* size_option =
      app.add_option("--size", longest_side, "with --mesh: scale the bounding box's longest side to this (m)");
  scale_option->excludes(size_option);
  CLI::Option* mass_option = app.add_option("--mass", mass, "with --mesh: the object's mass (kg), for a mesh that is not closed");
  CLI::Option* density_option = app.add_option("--density", density, "with --mesh: the object's density (kg/m^3)");
  std::string hand_path = tg::data_directory() + "/hands/frh4.json";
  app.add_option("--hand", hand_path, "with --mesh: the hand profile whose span d_max the warnings use")
      ->capture_default_str();

  return tool.run(argc, argv, [&] {
    if (base_option->count() == 0 && mesh_option->count() == 0) throw tg::InputError("give --base SCENE or --mesh MESH");
    const std::string folder = output == "-" ? std::string() : std::filesystem::path(output).parent_path().string();
    const std::string relative_to = folder.empty() && output != "-" ? "." : folder;
    if (!position.empty()) variation.position = Eigen::Vector3d(position[0], position[1], position[2]);
    if (!translation.empty()) variation.translation = Eigen::Vector3d(translation[0], translation[1], translation[2]);
    if (seed_option->count() > 0) variation.seed = seed;
    if (base_option->count() > 0) {
      const tg::Scene scene = tg::vary_scene(tg::read_scene(base), variation);
      tg::write_json(output, tg::scene_to_json_relative_to(scene, relative_to));
      return 0;
    }

    tg::MeshPlacement placement;
    if (centre == "bbox") {
      placement.centre = tg::MeshCentre::bounding_box;
    } else if (centre == "centroid") {
      placement.centre = tg::MeshCentre::centroid;
    } else {
      throw tg::InputError("option --centre: must be one of bbox, centroid, got " + centre);
    }
    placement.scale = scale;
    if (size_option->count() > 0) {
      tg::require_input(longest_side > 0.0, "option --size", "must be > 0 (m), got " + tg::number_text(longest_side));
      placement.longest_side = longest_side;
    }
    if (variation.position) placement.position = *variation.position;
    placement.position += variation.translation;
    placement.yaw = variation.yaw_deg * M_PI / 180.0;
    const tg::HandProfile hand = tg::read_hand_profile(hand_path);
    const std::string absolute_mesh = std::filesystem::absolute(mesh_path).lexically_normal().string();
    const tg::TriangleMesh mesh = tg::read_mesh(mesh_path);
    tg::MeshScene made = tg::scene_from_mesh(mesh, absolute_mesh, placement, hand.filters.d_max);
    if (variation.seed) made.scene.seed = *variation.seed;
    if (mass_option->count() > 0) {
      tg::require_input(mass > 0.0, "option --mass", "must be > 0 (kg), got " + tg::number_text(mass));
      made.scene.object.mass = mass;
    }
    if (density_option->count() > 0) {
      tg::require_input(density > 0.0, "option --density", "must be > 0 (kg/m^3), got " + tg::number_text(density));
      made.scene.object.density = density;
    }
    const tg::ObjectEstimate estimate = tg::rough_estimate(made.scene, mesh, made.scene.seed);
    tg::write_json(output, tg::scene_to_json_relative_to(made.scene, relative_to));
    const Eigen::Vector3d& e = made.extent;
    std::fprintf(stderr,
                 "make-scene: %s: extent %.3f x %.3f x %.3f m (scale %.6g); rough estimate box (seed %llu): centre "
                 "(%.3f, %.3f, %.3f), edge %.3f m\n",
                 mesh_path.c_str(), e.x(), e.y(), e.z(), made.scene.object.scale,
                 static_cast<unsigned long long>(made.scene.seed), estimate.center_W.x(), estimate.center_W.y(),
                 estimate.center_W.z(), estimate.size);
    for (const std::string& warning : made.warnings) {
      std::fprintf(stderr, "make-scene: warning: %s: %s\n", mesh_path.c_str(), warning.c_str());
    }
    return 0;
  });
}
