// sample-surface MESH -o CLOUD.ply -n N [--seed S] [--position-noise SIGMA] [--normal-noise DEG] [--scene SCENE] [--ascii]
// Area-weighted random points on a mesh with its true outward normals, as an
// oriented PLY cloud: a stand-in for an exploration's contacts with known
// ground truth (lib/object_mesh/sampling.h says exactly how noise is applied).
// With --scene the points are moved to the scene's object pose, the world
// frame of an exploration, so the planning and execution stages can take the
// cloud in place of explored contacts.

#include <optional>

#include "core/mesh_io.h"
#include "core/option_list.h"
#include "core/ply_io.h"
#include "core/random.h"
#include "core/tool.h"
#include "scene/scene.h"
#include "object_mesh/sampling.h"

int main(int argc, char** argv) {
  tg::Tool tool("sample-surface",
                "Area-weighted random points on a mesh (OFF/PLY/STL/OBJ) with the true outward face normals, "
                "written as an oriented PLY cloud.");
  std::string mesh_path, cloud_path, scene_path;
  std::uint64_t seed = 1;
  bool ascii = false;
  tg::SurfaceSamplingOptions options;
  tool.add_input(mesh_path, "MESH", "triangle mesh (OFF, PLY, STL or OBJ)");
  tool.add_output(cloud_path, "oriented cloud (PLY; '-' for stdout)");
  tool.add_seed(seed);
  tg::add_declared(tool, options, "surface sampling options");
  CLI::App& app = tool.app();
  app.add_option("--scene", scene_path,
                 "write the points in the world frame at this scene's object pose (scale, orientation, position) "
                 "instead of the mesh frame");
  app.add_flag("--ascii", ascii, "write ascii PLY instead of binary_little_endian");

  return tool.run(argc, argv, [&] {
    std::optional<tg::Scene> scene;
    if (!scene_path.empty()) scene = tg::read_scene(scene_path);
    const tg::TriangleMesh mesh = tg::read_mesh(mesh_path);
    tg::Random random(seed);
    const tg::SurfaceSamples samples = tg::sample_surface(mesh, options, random, mesh_path);
    const tg::OrientedCloud cloud = scene ? tg::posed_object_cloud(samples.cloud, scene->object) : samples.cloud;
    tg::write_cloud_ply(cloud, cloud_path,
                        ascii ? tg::PlyEncoding::ascii : tg::PlyEncoding::binary_little_endian);
    return 0;
  });
}
