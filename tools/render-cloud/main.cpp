// render-cloud CLOUD.ply -o PICTURE.png
// The final contact cloud (Fig. 4 (b)), shaded by its normals, drawn headless
// by gnuplot (docs/pictures.md).
#include "core/ply_io.h"
#include "core/tool.h"
#include "viz/figures.h"
#include "viz/render.h"

int main(int argc, char** argv) {
  tg::Tool tool("render-cloud", "Picture of an oriented point cloud (Fig. 4 (b)), shaded by its normals, as PNG "
                                "(or SVG for a name ending in .svg), drawn by gnuplot.");
  std::string input, output, gnuplot = "gnuplot";
  tg::ViewOptions view;
  tool.add_input(input, "CLOUD", "oriented cloud (PLY)");
  tool.add_output(output, "picture (.png or .svg; '-' for PNG on stdout)");
  tg::add_view_options(tool, view);
  tg::add_gnuplot_option(tool, gnuplot);
  return tool.run(argc, argv, [&] {
    view.check();
    const tg::OrientedCloud cloud = tg::read_cloud_ply(input);
    tg::render_picture(tg::cloud_picture(cloud), view, output, gnuplot);
    return 0;
  });
}
