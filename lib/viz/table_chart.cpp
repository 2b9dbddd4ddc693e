#include "viz/table_chart.h"

#include <cmath>
#include <cstdlib>

#include "core/error.h"

namespace tg {

namespace {

double cell_number(const std::string& cell, const std::string& column, std::size_t row, const std::string& source) {
  if (cell.empty()) return 0.0;
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  require_input(end == cell.c_str() + cell.size() && std::isfinite(value), source,
                "row " + std::to_string(row + 1) + ", column " + column + ": not a number: \"" + cell + "\"");
  return value;
}

}  // namespace

Rgb success_color() { return {30, 80, 210}; }
Rgb failure_color() { return {215, 30, 30}; }

BarChart bar_chart_from_table(const Table& table, const TableChartOptions& options, const std::string& source) {
  require_input(!options.label_columns.empty(), source, "give the label column(s) of the bars (--x)");
  require_input(!table.rows.empty(), source, "no rows to plot");
  std::vector<std::size_t> label_index;
  for (const std::string& c : options.label_columns) label_index.push_back(table.column_index(c, source));
  const std::size_t value_index = table.column_index(options.value_column, source);
  // kNone: the column was not asked for.
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const std::size_t error_index = options.error_column.empty() ? kNone : table.column_index(options.error_column, source);
  const std::size_t success_index =
      options.success_column.empty() ? kNone : table.column_index(options.success_column, source);
  BarChart chart;
  chart.title = options.title;
  chart.xlabel = options.xlabel;
  chart.ylabel = options.ylabel;
  chart.ymax = options.ymax;
  bool any_unknown = false;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    std::string label;
    for (std::size_t i : label_index) label += (label.empty() ? "" : "/") + row[i];
    chart.labels.push_back(label);
    chart.values.push_back(cell_number(row[value_index], options.value_column, r, source));
    if (error_index != kNone) chart.errors.push_back(cell_number(row[error_index], options.error_column, r, source));
    if (success_index != kNone) {
      const std::string& cell = row[success_index];
      require_input(cell == "true" || cell == "false" || cell.empty(), source,
                    "row " + std::to_string(r + 1) + ", column " + options.success_column +
                        ": expected true, false or nothing, got \"" + cell + "\"");
      if (cell.empty()) any_unknown = true;
      chart.colors.push_back(cell == "true" ? success_color() : cell == "false" ? failure_color() : Rgb{160, 160, 160});
    } else {
      chart.colors.push_back(Rgb{70, 120, 180});
    }
  }
  if (success_index != kNone) {
    chart.legend.push_back({"best affordance executed: success", success_color()});
    chart.legend.push_back({"best affordance executed: failure", failure_color()});
    if (any_unknown) chart.legend.push_back({"not executed", Rgb{160, 160, 160}});
  }
  return chart;
}

}  // namespace tg
