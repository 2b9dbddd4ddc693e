#include "viz/charts.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "viz/number_text.h"

namespace tg {

namespace {

using viz::number;

// A gnuplot double-quoted data field (labels may hold spaces).
std::string data_label(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) quoted += (c == '"' || c == '\n') ? '\'' : c;
  return quoted + "\"";
}

std::string common_header(const std::string& terminal, const std::string& output_path, const std::string& title,
                          const std::string& xlabel, const std::string& ylabel) {
  std::string script = "set terminal " + terminal + "\nset output " + gnuplot_quote(output_path) + "\n";
  script += "set encoding utf8\n";
  if (!title.empty()) script += "set title " + gnuplot_quote(title) + "\n";
  if (!xlabel.empty()) script += "set xlabel " + gnuplot_quote(xlabel) + "\n";
  if (!ylabel.empty()) script += "set ylabel " + gnuplot_quote(ylabel) + "\n";
  script += "set grid ytics\nset key top right opaque box\n";
  return script;
}

int rgb_integer(Rgb c) { return (c.r << 16) | (c.g << 8) | c.b; }

}  // namespace

std::string bar_chart_script(const BarChart& chart, const std::string& terminal, const std::string& output_path) {
  const bool stacked = !chart.stack.empty();
  const std::size_t n = chart.labels.size();
  require_input(n > 0, output_path, "a bar chart needs at least one bar");
  // The height of each bar and, stacked, the top of each segment.
  std::vector<std::vector<double>> tops(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!stacked) continue;
    double top = 0.0;
    for (const BarChart::Segment& segment : chart.stack) {
      require_input(segment.values.size() == n, output_path, "segment " + segment.label + " needs one value per bar");
      require_input(std::isfinite(segment.values[i]) && segment.values[i] >= 0.0, output_path,
                    "segment " + segment.label + " of bar " + chart.labels[i] + " is not a finite number >= 0");
      top += segment.values[i];
      tops[i].push_back(top);
    }
  }
  if (!stacked) {
    require_input(chart.values.size() == n && chart.colors.size() == n, output_path,
                  "a bar chart needs one value, one label and one colour per bar");
  }
  require_input(chart.errors.empty() || chart.errors.size() == n, output_path,
                "a bar chart needs no error bars or one per bar");
  require_input(chart.interval_low.size() == chart.interval_high.size() &&
                    (chart.interval_low.empty() || chart.interval_low.size() == n),
                output_path, "a bar chart needs no intervals or one low and one high per bar");
  for (std::size_t i = 0; i < n; ++i) {
    require_input(stacked || std::isfinite(chart.values[i]), output_path,
                  "bar " + chart.labels[i] + " is not a finite number");
    require_input(chart.errors.empty() || std::isfinite(chart.errors[i]), output_path,
                  "the error of bar " + chart.labels[i] + " is not a finite number");
    require_input(chart.interval_low.empty() || (std::isfinite(chart.interval_low[i]) && std::isfinite(chart.interval_high[i])),
                  output_path, "the interval of bar " + chart.labels[i] + " is not finite");
  }
  const bool intervals = !chart.interval_low.empty();
  std::string script = common_header(terminal, output_path, chart.title, chart.xlabel, chart.ylabel);
  // Columns: 1 index, 2 label, 3 height, 4 error, 5 colour, 6 low, 7 high,
  // then (stacked) the top of every segment.
  script += "$bars << EOD\n";
  for (std::size_t i = 0; i < n; ++i) {
    const double height = stacked ? tops[i].back() : chart.values[i];
    script += std::to_string(i) + " " + data_label(chart.labels[i]) + " " + number(height) + " " +
              number(chart.errors.empty() ? 0.0 : chart.errors[i]) + " " +
              std::to_string(stacked ? 0 : rgb_integer(chart.colors[i])) + " " +
              number(intervals ? chart.interval_low[i] : 0.0) + " " + number(intervals ? chart.interval_high[i] : 0.0);
    for (double top : tops[i]) script += " " + number(top);
    script += "\n";
  }
  script += "EOD\n";
  script += "set style fill solid 0.85 border rgb 'black'\nset boxwidth 0.7\n";
  script += "set xrange [-0.6:" + number(n - 0.4) + "]\n";
  script += "set yrange [0:" + (chart.ymax ? number(*chart.ymax * 1.05) : std::string("*")) + "]\n";
  // Long category names (the ablation's object/variant) turn to stay readable.
  bool long_labels = false;
  for (const std::string& label : chart.labels) long_labels = long_labels || label.size() > 6;
  script += long_labels ? "set xtics rotate by -35 left nomirror\n" : "set xtics nomirror\n";
  std::string plots;
  if (stacked) {
    // The segments from the top down, each a box up to its top: every box
    // hides the part of the one before that lies below its own top.
    for (std::size_t k = chart.stack.size(); k-- > 0;) {
      if (!plots.empty()) plots += ", ";
      plots += "$bars using 1:" + std::to_string(8 + k) + (k + 1 == chart.stack.size() ? ":xtic(2)" : "") +
               " with boxes lc rgb '" + chart.stack[k].color.hex() + "' title " + gnuplot_quote(chart.stack[k].label);
    }
  } else {
    // A dot of the bar's colour on its top and the value above it: a bar of
    // height 0 (no affordance found) still shows its colour and its number.
    plots = "$bars using 1:3:5:xtic(2) with boxes lc rgb variable notitle"
            ", $bars using 1:3:5 with points pt 7 ps 1.3 lc rgb variable notitle"
            ", $bars using 1:3:(sprintf('%.3g', $3)) with labels offset 0,1 notitle";
  }
  if (!chart.errors.empty()) plots += ", $bars using 1:3:4 with yerrorbars lc rgb 'black' pt -1 notitle";
  if (intervals) {
    const std::string y = stacked ? "8" : "3";
    plots += ", $bars using 1:" + y + ":6:7 with yerrorbars lc rgb 'black' lw 1.5 pt -1 title '95 % interval'";
  }
  for (const LegendEntry& entry : chart.legend) {
    plots += ", NaN with boxes lc rgb '" + entry.color.hex() + "' title " + gnuplot_quote(entry.label);
  }
  // No colours to explain: no (empty) legend box. A stacked chart's bars
  // reach the top (shares of 1), so its legend goes beside them.
  if (chart.legend.empty() && !stacked && !intervals) script += "unset key\n";
  if (stacked) script += "set key outside right top opaque box\n";
  script += "plot " + plots + "\nunset output\n";
  return script;
}

const std::vector<Rgb>& line_palette() {
  static const std::vector<Rgb> palette = {{0, 90, 200}, {220, 60, 30}, {0, 150, 60}, {150, 0, 180},
                                           {200, 140, 0}, {0, 160, 170}, {90, 90, 90}, {230, 0, 120}};
  return palette;
}

std::string line_plot_script(const LinePlot& plot, const std::string& terminal, const std::string& output_path) {
  require_input(!plot.series.empty(), output_path, "a line plot needs at least one series");
  std::string script = common_header(terminal, output_path, plot.title, plot.xlabel, plot.ylabel);
  std::string plots;
  for (std::size_t s = 0; s < plot.series.size(); ++s) {
    const LineSeries& series = plot.series[s];
    require_input(series.x.size() == series.y.size(), output_path, "series " + series.label + ": x and y differ in length");
    require_input(series.errors.empty() || series.errors.size() == series.x.size(), output_path,
                  "series " + series.label + ": needs no error bars or one per point");
    const std::string block = "$series" + std::to_string(s);
    script += block + " << EOD\n";
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      require_input(std::isfinite(series.x[i]) && std::isfinite(series.y[i]), output_path,
                    "series " + series.label + ": a value is not a finite number");
      require_input(series.errors.empty() || std::isfinite(series.errors[i]), output_path,
                    "series " + series.label + ": an error is not a finite number");
      script += number(series.x[i]) + " " + number(series.y[i]) + " " +
                number(series.errors.empty() ? 0.0 : series.errors[i]) + "\n";
    }
    script += "EOD\n";
    if (!plots.empty()) plots += ", ";
    plots += block + " using 1:2 with linespoints lw 2 pt 7 ps 0.6 lc rgb '" + series.color.hex() + "' title " +
             gnuplot_quote(series.label);
    if (!series.errors.empty()) {
      plots += ", " + block + " using 1:2:3 with yerrorbars lc rgb '" + series.color.hex() + "' pt 7 ps 0.8 notitle";
    }
  }
  if (plot.ymin || plot.ymax) {
    script += "set yrange [" + (plot.ymin ? number(*plot.ymin) : std::string("*")) + ":" +
              (plot.ymax ? number(*plot.ymax) : std::string("*")) + "]\n";
  }
  // Error bars at the first and last x would be cut by the border.
  bool any_errors = false;
  for (const LineSeries& series : plot.series) any_errors = any_errors || !series.errors.empty();
  if (any_errors) script += "set offsets graph 0.04, graph 0.04, 0, 0\n";
  script += "set key bottom right opaque box\n";
  script += "plot " + plots + "\nunset output\n";
  return script;
}

}  // namespace tg
