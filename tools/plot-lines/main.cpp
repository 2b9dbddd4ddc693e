// plot-lines TABLE.csv -o PLOT.png --x COLUMN --y COLUMN --series COLUMN [--error COLUMN]
// A line per group of a results table (collect-results' summary): y against
// x, e.g. the valid affordances against the control steps of exploration,
// one line per object, with error bars.
#include "core/tool.h"
#include "viz/render.h"
#include "viz/table.h"
#include "viz/table_chart.h"

int main(int argc, char** argv) {
  tg::Tool tool("plot-lines",
                "Line plot of a results table (CSV from collect-results): one line per value of --series, --y\n"
                "against --x, with symmetric error bars from --error, as PNG (or SVG).");
  std::string input, output, gnuplot = "gnuplot", x_column, y_column, error_column, series_column, title, xlabel, ylabel;
  tg::ChartSize size;
  tool.add_input(input, "TABLE", "results table (CSV with a header line)");
  tool.add_output(output, "plot (.png or .svg; '-' for PNG on stdout)");
  CLI::App& app = tool.app();
  app.add_option("--x", x_column, "column of the x values (numbers)")->required();
  app.add_option("--y", y_column, "column of the y values (numbers; an empty cell leaves the point out)")->required();
  app.add_option("--series", series_column, "column whose values each make a line")->required();
  app.add_option("--error", error_column, "column of symmetric error bars")->capture_default_str();
  app.add_option("--title", title, "title above the plot")->capture_default_str();
  app.add_option("--xlabel", xlabel, "x axis label (default: the --x column)")->capture_default_str();
  app.add_option("--ylabel", ylabel, "y axis label (default: the --y column)")->capture_default_str();
  tg::add_chart_options(tool, size);
  tg::add_gnuplot_option(tool, gnuplot);
  return tool.run(argc, argv, [&] {
    const tg::Table table = tg::read_csv(input);
    tg::LinePlot plot = tg::line_plot_from_table(table, x_column, y_column, error_column, series_column, input);
    plot.title = title;
    if (!xlabel.empty()) plot.xlabel = xlabel;
    if (!ylabel.empty()) plot.ylabel = ylabel;
    plot.ymin = 0.0;
    tg::render_line_plot(plot, size, output, gnuplot);
    return 0;
  });
}
