#pragma once
// 2D plots drawn by gnuplot: bar charts (Fig. 5, the ablation, success rates)
// and line plots (coverage over control steps).

#include <optional>
#include <string>
#include <vector>

#include "viz/picture.h"

namespace tg {

struct LegendEntry {
  std::string label;
  Rgb color;
};

struct BarChart {
  std::vector<std::string> labels;   // one per bar, under the x axis
  std::vector<double> values;        // bar heights
  std::vector<double> errors;        // empty, or one per bar: a symmetric error bar
  std::vector<Rgb> colors;           // one per bar
  std::vector<LegendEntry> legend;   // explains the colours (may be empty)
  std::string title, xlabel, ylabel;
  std::optional<double> ymax;        // top of the y range; automatic when absent
};

struct LineSeries {
  std::string label;
  std::vector<double> x, y;          // same length
  Rgb color;
};

struct LinePlot {
  std::vector<LineSeries> series;
  std::string title, xlabel, ylabel;
  std::optional<double> ymin, ymax;
};

// Whole gnuplot scripts, `terminal` and output_path as for
// Picture::gnuplot_script. Throws InputError when the data are inconsistent
// (lengths differ, non-finite values, no bars).
std::string bar_chart_script(const BarChart& chart, const std::string& terminal, const std::string& output_path);
std::string line_plot_script(const LinePlot& plot, const std::string& terminal, const std::string& output_path);

}  // namespace tg
