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
  // Empty, or one per bar each: an interval drawn as an error bar from low
  // to high (absolute values, e.g. a Wilson interval of a rate).
  std::vector<double> interval_low, interval_high;
  // Stacked bars instead of `values`/`colors` when not empty: each segment
  // one value per bar, stacked from the first upwards, coloured and named
  // in the legend (e.g. the outcomes of the benchmark).
  struct Segment {
    std::string label;
    Rgb color;
    std::vector<double> values;
  };
  std::vector<Segment> stack;
  std::vector<LegendEntry> legend;   // explains the colours (may be empty)
  std::string title, xlabel, ylabel;
  std::optional<double> ymax;        // top of the y range; automatic when absent
};

struct LineSeries {
  std::string label;
  std::vector<double> x, y;          // same length
  std::vector<double> errors;        // empty, or one per point: a symmetric error bar
  Rgb color;
};

// Colours of successive line series (coverage curves, affordances over steps).
const std::vector<Rgb>& line_palette();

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
