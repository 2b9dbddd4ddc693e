// triangulate CLOUD.ply -o SURFACE.ply [--largest K --centres CENTRES.json]
#include <cstdio>

#include "core/option_list.h"
#include "core/ply_io.h"
#include "core/tool.h"
#include "cloud_geometry/triangulation.h"

int main(int argc, char** argv) {
  tg::Tool tool("triangulate",
                R"(A triangle surface over a sparse, irregular contact cloud, with an `area` property per face.
Algorithm: CGAL Advancing Front Surface Reconstruction on the 3D Delaunay triangulation
of the contacts. It interpolates the contacts (every corner is a contact), needs no
normals, works on a few dozen points and keeps a gap between explored patches as a few
large triangles (which exploration targets, Sec. IV-A) instead of smoothing it away.
A coplanar cloud gets a 2D Delaunay triangulation in its plane. Fewer than 4 distinct
points, or points on one line, give an empty mesh and a note on stderr (exit 0).)");
  std::string input, output, centres_path;
  std::size_t largest = 10;
  bool ascii = false;
  tg::TriangulationOptions options;
  tool.add_input(input, "CLOUD", "contact cloud (PLY)");
  tool.add_output(output, "triangulated surface (PLY, face property `area` in m^2; '-' for stdout)");
  CLI::App& app = tool.app();
  app.add_option("--largest", largest, "number of largest triangles written to --centres")->capture_default_str();
  app.add_option("--centres", centres_path,
                 "also write the centres and areas of the --largest triangles (JSON, format \"triangle-centres\")");
  app.add_flag("--ascii", ascii, "write ascii PLY instead of binary");
  tg::add_declared(tool, options, "triangulation options");
  return tool.run(argc, argv, [&] {
    const tg::OrientedCloud cloud = tg::read_cloud_ply(input);
    tg::TriangulationInfo info;
    const tg::TriangleMesh mesh = tg::triangulate_cloud(cloud, options, &info);
    if (mesh.empty()) std::fprintf(stderr, "triangulate: note: %s: empty mesh: %s\n", input.c_str(), info.reason.c_str());
    if (!centres_path.empty()) {
      tg::Json recorded = options.to_json();  // exact values (CLI11 prints 6 digits)
      recorded["largest"] = largest;
      tg::write_json(centres_path, tg::triangle_centres_to_json(tg::largest_triangles(mesh, largest), mesh, info,
                                                                input, recorded));
    }
    tg::write_mesh_ply(mesh, output, ascii ? tg::PlyEncoding::ascii : tg::PlyEncoding::binary_little_endian,
                       {tg::FaceProperty{"area", tg::triangle_areas(mesh)}});
    return 0;
  });
}
