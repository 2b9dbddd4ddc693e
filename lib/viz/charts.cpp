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
  const std::size_t n = chart.values.size();
  require_input(n > 0, output_path, "a bar chart needs at least one bar");
  require_input(chart.labels.size() == n && chart.colors.size() == n, output_path,
                "a bar chart needs one label and one colour per bar");
  require_input(chart.errors.empty() || chart.errors.size() == n, output_path,
                "a bar chart needs no error bars or one per bar");
  for (std::size_t i = 0; i < n; ++i) {
    require_input(std::isfinite(chart.values[i]), output_path, "bar " + chart.labels[i] + " is not a finite number");
    require_input(chart.errors.empty() || std::isfinite(chart.errors[i]), output_path,
                  "the error of bar " + chart.labels[i] + " is not a finite number");
  }
  std::string script = common_header(terminal, output_path, chart.title, chart.xlabel, chart.ylabel);
  script += "$bars << EOD\n";
  for (std::size_t i = 0; i < n; ++i) {
    script += std::to_string(i) + " " + data_label(chart.labels[i]) + " " + number(chart.values[i]) + " " +
              number(chart.errors.empty() ? 0.0 : chart.errors[i]) + " " + std::to_string(rgb_integer(chart.colors[i])) +
              "\n";
  }
  script += "EOD\n";
  script += "set style fill solid 0.85 border rgb 'black'\nset boxwidth 0.7\n";
  script += "set xrange [-0.6:" + number(n - 0.4) + "]\n";
  script += "set yrange [0:" + (chart.ymax ? number(*chart.ymax * 1.05) : std::string("*")) + "]\n";
  // Long category names (the ablation's object/variant) turn to stay readable.
  bool long_labels = false;
  for (const std::string& label : chart.labels) long_labels = long_labels || label.size() > 6;
  script += long_labels ? "set xtics rotate by -35 left nomirror\n" : "set xtics nomirror\n";
  // A dot of the bar's colour on its top and the value above it: a bar of
  // height 0 (no affordance found) still shows its colour and its number.
  std::string plots = "$bars using 1:3:5:xtic(2) with boxes lc rgb variable notitle"
                      ", $bars using 1:3:5 with points pt 7 ps 1.3 lc rgb variable notitle"
                      ", $bars using 1:3:(sprintf('%.3g', $3)) with labels offset 0,1 notitle";
  if (!chart.errors.empty()) plots += ", $bars using 1:3:4 with yerrorbars lc rgb 'black' pt -1 notitle";
  for (const LegendEntry& entry : chart.legend) {
    plots += ", NaN with boxes lc rgb '" + entry.color.hex() + "' title " + gnuplot_quote(entry.label);
  }
  // No colours to explain: no (empty) legend box.
  if (chart.legend.empty()) script += "unset key\n";
  script += "plot " + plots + "\nunset output\n";
  return script;
}

std::string line_plot_script(const LinePlot& plot, const std::string& terminal, const std::string& output_path) {
  require_input(!plot.series.empty(), output_path, "a line plot needs at least one series");
  std::string script = common_header(terminal, output_path, plot.title, plot.xlabel, plot.ylabel);
  std::string plots;
  for (std::size_t s = 0; s < plot.series.size(); ++s) {
    const LineSeries& series = plot.series[s];
    require_input(series.x.size() == series.y.size(), output_path, "series " + series.label + ": x and y differ in length");
    const std::string block = "$series" + std::to_string(s);
    script += block + " << EOD\n";
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      require_input(std::isfinite(series.x[i]) && std::isfinite(series.y[i]), output_path,
                    "series " + series.label + ": a value is not a finite number");
      script += number(series.x[i]) + " " + number(series.y[i]) + "\n";
    }
    script += "EOD\n";
    if (!plots.empty()) plots += ", ";
    plots += block + " using 1:2 with linespoints lw 2 pt 7 ps 0.6 lc rgb '" + series.color.hex() + "' title " +
             gnuplot_quote(series.label);
  }
  if (plot.ymin || plot.ymax) {
    script += "set yrange [" + (plot.ymin ? number(*plot.ymin) : std::string("*")) + ":" +
              (plot.ymax ? number(*plot.ymax) : std::string("*")) + "]\n";
  }
  script += "set key bottom right opaque box\n";
  script += "plot " + plots + "\nunset output\n";
  return script;
}

}  // namespace tg
