#include "viz/render.h"

#include "viz/gnuplot.h"

namespace tg {

void render_picture(const Picture& picture, const ViewOptions& view, const std::string& output_path,
                    const std::string& gnuplot) {
  view.check();
  const std::string terminal = terminal_for(output_path, view.width, view.height);
  run_gnuplot(picture.gnuplot_script(view, terminal, gnuplot_output_placeholder()), output_path, gnuplot);
}

void render_bar_chart(const BarChart& chart, const ChartSize& size, const std::string& output_path,
                      const std::string& gnuplot) {
  const std::string terminal = terminal_for(output_path, size.width, size.height);
  run_gnuplot(bar_chart_script(chart, terminal, gnuplot_output_placeholder()), output_path, gnuplot);
}

void render_line_plot(const LinePlot& plot, const ChartSize& size, const std::string& output_path,
                      const std::string& gnuplot) {
  const std::string terminal = terminal_for(output_path, size.width, size.height);
  run_gnuplot(line_plot_script(plot, terminal, gnuplot_output_placeholder()), output_path, gnuplot);
}

void add_view_options(Tool& tool, ViewOptions& view) {
  CLI::App& app = tool.app();
  app.add_option("--width", view.width, "picture width (pixels)")->capture_default_str();
  app.add_option("--height", view.height, "picture height (pixels)")->capture_default_str();
  app.add_option("--elevation", view.elevation_deg,
                 "view elevation (deg, gnuplot 'set view'): 0 looks straight down, 90 horizontally")
      ->capture_default_str();
  app.add_option("--azimuth", view.azimuth_deg, "view azimuth about Z (deg, gnuplot 'set view')")->capture_default_str();
  app.add_option("--point-radius", view.point_radius, "radius of a drawn point (m); 0: 0.6% of the drawn extent")
      ->capture_default_str();
  app.add_option("--margin", view.margin, "margin around the drawn extent, as a share of it")->capture_default_str();
  app.add_flag("--axes,!--no-axes", view.axes, "draw axes with metre tics (--no-axes: none)")->capture_default_str();
  app.add_option("--title", view.title, "title above the picture")->capture_default_str();
}

void add_chart_options(Tool& tool, ChartSize& size) {
  CLI::App& app = tool.app();
  app.add_option("--width", size.width, "plot width (pixels)")->capture_default_str()->check(CLI::Range(100, 10000));
  app.add_option("--height", size.height, "plot height (pixels)")->capture_default_str()->check(CLI::Range(100, 10000));
}

void add_gnuplot_option(Tool& tool, std::string& gnuplot) {
  tool.app().add_option("--gnuplot", gnuplot, "gnuplot executable (name in PATH, or a path)")->capture_default_str();
}

}  // namespace tg
