#pragma once
// A bar chart from a results table (plot-bars): one bar per row, labelled
// by one or more columns, coloured by a true/false column the way Fig. 5
// colours its bars (blue: the best affordance was executed successfully,
// red: it failed).

#include <optional>
#include <string>
#include <vector>

#include "viz/charts.h"
#include "viz/table.h"

namespace tg {

struct TableChartOptions {
  // Columns whose values, joined by "/", label a bar.
  std::vector<std::string> label_columns;
  // Column of the bar heights (numbers; an empty cell draws a zero bar).
  std::string value_column;
  // Column of symmetric error bars (empty: none).
  std::string error_column;
  // Column of true/false colouring the bars blue/red (empty: one colour).
  std::string success_column;
  // Columns of the low and high end of an interval per bar (both or neither).
  std::string interval_low_column, interval_high_column;
  // Stacked bars (value_column unused): one segment per column, the first
  // in the success colour, the others in a fixed palette, named in the legend.
  // An entry ending in '*' stands for every column with that prefix not
  // named otherwise, in table order ("reason_none,reason_*").
  std::vector<std::string> stack_columns;
  // Stacked: each bar's segments divided by their sum (fractions of the bar).
  bool normalise = false;
  std::string title, xlabel, ylabel;
  std::optional<double> ymax;
};

// Throws InputError naming `source` for unknown columns, non-numeric values,
// or a success cell other than true, false or empty.
BarChart bar_chart_from_table(const Table& table, const TableChartOptions& options, const std::string& source);

// A line per value of `series_column` (in order of first appearance): y
// against x over the rows of that value, sorted by x, with symmetric error
// bars from `error_column` (empty: none). Throws InputError naming `source`
// for unknown columns or non-numeric cells.
LinePlot line_plot_from_table(const Table& table, const std::string& x_column, const std::string& y_column,
                              const std::string& error_column, const std::string& series_column,
                              const std::string& source);

// The colours of Fig. 5.
Rgb success_color();
Rgb failure_color();

}  // namespace tg
