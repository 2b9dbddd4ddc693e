// simplify-mesh MESH -o SIMPLE.ply [--target-triangles N] [--report DEVIATION.json]
// A lighter simulation copy of a large mesh (CGAL edge collapse), and how far
// it deviates from the original: the sampled symmetric Hausdorff distance and
// mean distances both ways, written to --report as a `mesh-deviation`
// document, or as one line on stderr without --report.

#include <cstdio>

#include "core/json_io.h"
#include "core/mesh_io.h"
#include "core/option_list.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "object_mesh/deviation.h"
#include "object_mesh/mesh_topology.h"
#include "object_mesh/simplify.h"

int main(int argc, char** argv) {
  tg::Tool tool("simplify-mesh",
                "Simplifies a closed triangle mesh by edge collapse (CGAL, Lindstrom-Turk) and measures the "
                "deviation of the result from the original.");
  std::string mesh_path, output_path, report_path;
  std::uint64_t seed = 1;
  bool ascii = false;
  tg::SimplifyOptions options;
  tg::DeviationOptions deviation_options;
  tool.add_input(mesh_path, "MESH", "triangle mesh (OFF, PLY, STL or OBJ)");
  tool.add_output(output_path, "simplified mesh (PLY; '-' for stdout)");
  tool.add_seed(seed);
  tool.add_options("simplification options", [&](tg::OptionList& list) {
    tg::declare_options(list, options);
    tg::declare_options(list.group("deviation"), deviation_options);
  });
  CLI::App& app = tool.app();
  app.add_option("--report", report_path, "write the deviation as a mesh-deviation JSON document");
  app.add_flag("--ascii", ascii, "write ascii PLY instead of binary_little_endian");

  return tool.run(argc, argv, [&] {
    deviation_options.seed = seed;
    const tg::TriangleMesh mesh = tg::read_mesh(mesh_path);
    const tg::TriangleMesh simplified = tg::simplify_mesh(mesh, options, mesh_path);
    const tg::MeshDeviation deviation = tg::measure_deviation(mesh, simplified, deviation_options);
    const tg::MeshTopology topology = tg::mesh_topology(simplified);

    tg::Json report = tg::make_document("mesh-deviation", 1);
    report["original"] = {{"path", mesh_path}, {"vertices", mesh.vertex_count()}, {"triangles", mesh.triangle_count()}};
    report["simplified"] = {{"vertices", simplified.vertex_count()},
                            {"triangles", simplified.triangle_count()},
                            {"closed", topology.closed()},
                            {"outward", topology.outward()}};
    report["deviation"] = tg::to_json(deviation);
    report["options"] = tool.resolved_options();

    // The mesh first, the report second: a report never describes a mesh that was not written.
    tg::write_mesh_ply(simplified, output_path, ascii ? tg::PlyEncoding::ascii : tg::PlyEncoding::binary_little_endian);
    if (!report_path.empty()) {
      tg::write_json(report_path, report);
    } else {
      std::fprintf(stderr,
                   "simplify-mesh: %zu -> %zu triangles; deviation: hausdorff %.6g m, mean %.6g m (original to "
                   "simplified), %.6g m (simplified to original)\n",
                   mesh.triangle_count(), simplified.triangle_count(), deviation.hausdorff(), deviation.a_to_b.mean,
                   deviation.b_to_a.mean);
    }
    return 0;
  });
}
