// evaluate-cloud CONTACTS.ply [MESH] -o REPORT.json [--radius R] [--scene SCENE.json]
// Scores a contact cloud against the true object mesh: coverage, accuracy,
// normal error and coverage against control step (docs/formats/cloud-report.md).

#include <optional>
#include <string>

#include "core/error.h"
#include "core/mesh_io.h"
#include "core/option_list.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "evaluate/cloud_evaluation.h"
#include "scene/scene.h"

int main(int argc, char** argv) {
  tg::Tool tool("evaluate-cloud",
                "Scores a contact cloud against the true object mesh: coverage, accuracy, normal error and "
                "coverage against control step (format cloud-report).");
  std::string cloud_path, mesh_path, output_path, scene_path;
  tg::CloudEvaluationOptions options;
  tool.add_input(cloud_path, "CONTACTS", "contact cloud (PLY, world frame)");
  tool.add_input(mesh_path, "MESH",
                 "true object mesh (OFF/PLY/STL/OBJ): in world coordinates, or in object coordinates with --scene; "
                 "optional with --scene (then the scene's own mesh)")
      ->required(false);
  tool.add_output(output_path, "report (JSON, format cloud-report; '-' for stdout)");
  CLI::App& app = tool.app();
  app.add_option("--scene", scene_path,
                 "scene whose object pose (position, orientation, scale) places MESH in the world; "
                 "without it MESH must already be in world coordinates")
      ->type_name("SCENE.json");
  tg::add_declared(tool, options, "cloud evaluation options");

  return tool.run(argc, argv, [&] {
    const tg::OrientedCloud cloud = tg::read_cloud_ply(cloud_path);
    if (mesh_path.empty() && scene_path.empty()) {
      throw tg::InputError("give the true mesh (MESH) or a scene (--scene) whose object is evaluated against");
    }
    std::optional<std::string> scene_source;
    tg::TriangleMesh mesh;
    if (!scene_path.empty()) {
      const tg::Scene scene = tg::read_scene(scene_path);
      if (mesh_path.empty()) mesh_path = scene.object.mesh;
      mesh = tg::posed_object_mesh(tg::read_mesh(mesh_path), scene.object);
      scene_source = scene_path;
    } else {
      mesh = tg::read_mesh(mesh_path);
    }
    const tg::CloudEvaluation evaluation = tg::evaluate_cloud(cloud, mesh, options);
    tg::write_json(output_path, tg::cloud_report_to_json(evaluation, options, cloud_path, mesh_path, scene_source));
    return 0;
  });
}
