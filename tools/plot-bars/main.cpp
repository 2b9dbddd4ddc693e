// plot-bars TABLE.csv -o PLOT.png --x COLUMN[,COLUMN] (--y COLUMN | --stack COLUMN,...) [--error COLUMN]
//           [--interval LOW,HIGH] [--success COLUMN]
// A bar per row of a results table (collect-results), coloured as in the
// paper's Fig. 5: blue when the best affordance was executed successfully,
// red when it failed.
#include "core/error.h"
#include "core/tool.h"
#include "viz/render.h"
#include "viz/table.h"
#include "viz/table_chart.h"

int main(int argc, char** argv) {
  tg::Tool tool("plot-bars",
                "Bar chart of a results table (CSV from collect-results): one bar per row, labelled by --x, of\n"
                "height --y, coloured by --success as in Fig. 5 (blue: success, red: failure), as PNG (or SVG).");
  std::string input, output, gnuplot = "gnuplot", x_columns, interval_columns, stack_columns;
  tg::TableChartOptions options;
  double ymax = 0.0;
  tg::ChartSize size;
  tool.add_input(input, "TABLE", "results table (CSV with a header line)");
  tool.add_output(output, "plot (.png or .svg; '-' for PNG on stdout)");
  CLI::App& app = tool.app();
  app.add_option("--x", x_columns, "column(s) labelling the bars, comma-separated (joined by /)")->required();
  app.add_option("--y", options.value_column, "column of the bar heights (not with --stack)");
  app.add_option("--stack", stack_columns,
                 "comma-separated columns stacked in each bar (e.g. outcome counts), the first in the success colour; "
                 "PREFIX* stands for every other column starting with PREFIX");
  app.add_flag("--normalise", options.normalise, "with --stack: each bar's segments as fractions of the bar");
  app.add_option("--interval", interval_columns,
                 "LOW,HIGH: columns of an interval drawn as an error bar on each bar (on the first segment's top when "
                 "stacked), e.g. a Wilson interval");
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
    options.label_columns = tg::split_list(x_columns);
    options.stack_columns = tg::split_list(stack_columns);
    const std::vector<std::string> interval = tg::split_list(interval_columns);
    if (!interval.empty()) {
      if (interval.size() != 2) throw tg::InputError("option --interval: must be LOW,HIGH, got " + interval_columns);
      options.interval_low_column = interval[0];
      options.interval_high_column = interval[1];
    }
    if (!options.stack_columns.empty() && !options.value_column.empty()) {
      throw tg::InputError("options --y and --stack: give one of them");
    }
    if (options.xlabel.empty()) options.xlabel = x_columns;
    if (options.ylabel.empty()) options.ylabel = options.stack_columns.empty() ? options.value_column : "runs";
    if (ymax > 0.0) options.ymax = ymax;
    const tg::Table table = tg::read_csv(input);
    tg::render_bar_chart(tg::bar_chart_from_table(table, options, input), size, output, gnuplot);
    return 0;
  });
}
