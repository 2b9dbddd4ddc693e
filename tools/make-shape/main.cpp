// make-shape KIND -o SHAPE.ply [--seed S]
// A procedural hand-sized object model of the development set
// (docs/objects.md): closed, manifold, outward-wound, centred on its bounding
// box, with its dimensions drawn from the kind's range by the seed.

#include <cstdio>

#include "core/error.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "object_mesh/mesh_topology.h"
#include "object_mesh/shapes.h"

int main(int argc, char** argv) {
  std::string kinds;
  for (const std::string& kind : tg::shape_kinds()) kinds += (kinds.empty() ? "" : ", ") + kind;
  tg::Tool tool("make-shape",
                "A procedural hand-sized object model (metres, centred on its bounding box): the KIND with its\n"
                "dimensions drawn by --seed. Kinds: " + kinds + ".");
  std::string kind, output_path;
  std::uint64_t seed = 1;
  bool ascii = false;
  CLI::App& app = tool.app();
  app.add_option("KIND", kind, "shape kind")->required();
  tool.add_output(output_path, "the mesh (PLY; '-' for stdout)");
  tool.add_seed(seed);
  app.add_flag("--ascii", ascii, "write ascii PLY instead of binary_little_endian");
  return tool.run(argc, argv, [&] {
    const tg::Shape shape = tg::make_shape(kind, seed);
    const tg::MeshTopology topology = tg::mesh_topology(shape.mesh);
    // Every kind is built closed and outward; a shape that is not is a bug here, not bad input.
    if (!topology.outward() || topology.degenerate_triangles > 0) {
      throw tg::WorkError("make-shape: " + kind + " seed " + std::to_string(seed) + " is not a closed outward mesh");
    }
    tg::write_mesh_ply(shape.mesh, output_path, ascii ? tg::PlyEncoding::ascii : tg::PlyEncoding::binary_little_endian);
    std::fprintf(stderr, "make-shape: %s: %s, %zu triangles\n", output_path.c_str(), shape.description.c_str(),
                 shape.mesh.triangle_count());
    return 0;
  });
}
