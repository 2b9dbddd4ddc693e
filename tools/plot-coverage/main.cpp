// plot-coverage REPORT.json... -o PLOT.png [--label NAME]...
// Surface coverage over control steps, one line per cloud-report
// (evaluate-cloud), drawn by gnuplot.
#include "core/error.h"
#include "core/tool.h"
#include "viz/figures.h"
#include "viz/render.h"

int main(int argc, char** argv) {
  tg::Tool tool("plot-coverage",
                "Surface coverage over control steps from cloud-report documents (evaluate-cloud), one line "
                "per report, as PNG (or SVG).");
  std::vector<std::string> inputs, labels;
  std::string output, gnuplot = "gnuplot", title;
  tg::ChartSize size;
  tool.app().add_option("REPORT", inputs, "cloud-report documents")->required();
  tool.add_output(output, "plot (.png or .svg; '-' for PNG on stdout)");
  tool.app().add_option("--label", labels, "legend label of each report, in order (default: the file names)");
  tool.app().add_option("--title", title, "title above the plot")->capture_default_str();
  tg::add_chart_options(tool, size);
  tg::add_gnuplot_option(tool, gnuplot);
  return tool.run(argc, argv, [&] {
    if (!labels.empty() && labels.size() != inputs.size()) {
      throw tg::InputError("option --label: give one label per report (" + std::to_string(inputs.size()) + "), got " +
                           std::to_string(labels.size()));
    }
    if (labels.empty()) labels = inputs;
    std::vector<tg::JsonDocument> reports;
    for (const std::string& input : inputs) reports.push_back(tg::read_cloud_report(input));
    tg::LinePlot plot = tg::coverage_plot(reports, labels);
    plot.title = title.empty() ? "Surface coverage during exploration" : title;
    tg::render_line_plot(plot, size, output, gnuplot);
    return 0;
  });
}
