// plot-bars TABLE.csv -o PLOT.png --x COLUMN[,COLUMN] --y COLUMN [--error COLUMN] [--success COLUMN]
// A bar per row of a results table (collect-results), coloured as in the
// paper's Fig. 5: blue when the best affordance was executed successfully,
// red when it failed.
#include "core/tool.h"
#include "viz/render.h"
#include "viz/table.h"
#include "viz/table_chart.h"

int main(int argc, char** argv) {
  tg::Tool tool("plot-bars",
                "Bar chart of a results table (CSV from collect-results): one bar per row, labelled by --x, of\n"
                "height --y, coloured by --success as in Fig. 5 (blue: success, red: failure), as PNG (or SVG).");
  std::string input, output, gnuplot = "gnuplot", x_columns;
  tg::TableChartOptions options;
  double ymax = 0.0;
  tg::ChartSize size;
  tool.add_input(input, "TABLE", "results table (CSV with a header line)");
  tool.add_output(output, "plot (.png or .svg; '-' for PNG on stdout)");
  CLI::App& app = tool.app();
  app.add_option("--x", x_columns, "column(s) labelling the bars, comma-separated (joined by /)")->required();
  app.add_option("--y", options.value_column, "column of the bar heights")->required();
  app.add_option("--error", options.error_column, "column of symmetric error bars")->capture_default_str();
  app.add_option("--success", options.success_column, "true/false column colouring the bars blue/red")
      ->capture_default_str();
  app.add_option("--title", options.title, "title above the plot")->capture_default_str();
  app.add_option("--xlabel", options.xlabel, "x axis label (default: the --x columns)")->capture_default_str();
  app.add_option("--ylabel", options.ylabel, "y axis label (default: the --y column)")->capture_default_str();
  app.add_option("--ymax", ymax, "top of the y axis; 0: automatic")->capture_default_str()->check(CLI::NonNegativeNumber);
  tg::add_chart_options(tool, size);
  tg::add_gnuplot_option(tool, gnuplot);
  return tool.run(argc, argv, [&] {
    std::size_t start = 0;
    while (start <= x_columns.size()) {
      const std::size_t comma = x_columns.find(',', start);
      const std::size_t stop = comma == std::string::npos ? x_columns.size() : comma;
      if (stop > start) options.label_columns.push_back(x_columns.substr(start, stop - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (options.xlabel.empty()) options.xlabel = x_columns;
    if (options.ylabel.empty()) options.ylabel = options.value_column;
    if (ymax > 0.0) options.ymax = ymax;
    const tg::Table table = tg::read_csv(input);
    tg::render_bar_chart(tg::bar_chart_from_table(table, options, input), size, output, gnuplot);
    return 0;
  });
}
