#pragma once
// Pictures and plots to files (PNG, or SVG by the name), and the command-line
// options every picture tool shares.

#include <string>

#include "core/tool.h"
#include "viz/charts.h"
#include "viz/picture.h"

namespace tg {

void render_picture(const Picture& picture, const ViewOptions& view, const std::string& output_path,
                    const std::string& gnuplot);

struct ChartSize {
  int width = 900;   // pixels
  int height = 600;
};
void render_bar_chart(const BarChart& chart, const ChartSize& size, const std::string& output_path,
                      const std::string& gnuplot);
void render_line_plot(const LinePlot& plot, const ChartSize& size, const std::string& output_path,
                      const std::string& gnuplot);

// --width --height --elevation --azimuth --point-radius --margin --no-axes --title
void add_view_options(Tool& tool, ViewOptions& view);
// --width --height
void add_chart_options(Tool& tool, ChartSize& size);
// --gnuplot (default "gnuplot", looked up in PATH)
void add_gnuplot_option(Tool& tool, std::string& gnuplot);

}  // namespace tg
