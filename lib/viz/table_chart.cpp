#include "viz/table_chart.h"

#include <algorithm>
#include <array>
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

// The prefix of a stack entry "prefix*", or "" for a plain column name.
std::string stack_prefix(const std::string& name) {
  return !name.empty() && name.back() == '*' ? name.substr(0, name.size() - 1) : std::string();
}

// The stack's column names with every "prefix*" replaced by the columns of
// that prefix that are not named elsewhere in the list.
std::vector<std::string> expand_columns(const Table& table, const std::vector<std::string>& names,
                                        const std::string& source) {
  std::vector<std::string> named;
  for (const std::string& name : names) {
    if (stack_prefix(name).empty()) named.push_back(name);
  }
  std::vector<std::string> columns;
  for (const std::string& name : names) {
    const std::string prefix = stack_prefix(name);
    if (prefix.empty()) {
      columns.push_back(name);
      continue;
    }
    for (const std::string& column : table.columns) {
      if (column.compare(0, prefix.size(), prefix) == 0 &&
          std::find(named.begin(), named.end(), column) == named.end() &&
          std::find(columns.begin(), columns.end(), column) == columns.end()) {
        columns.push_back(column);
      }
    }
  }
  require_input(names.empty() || !columns.empty(), source, "no column matches the stacked columns");
  return columns;
}

// Whether `column` is a value of a category the list also takes by prefix
// ("best_reason_none" beside "best_reason_*"): summarise() writes only the
// values that occur, so such a column may be missing, with a count of zero.
bool is_value_of_listed_category(const std::string& column, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const std::string prefix = stack_prefix(name);
    if (prefix.empty()) continue;
    if (column.size() > prefix.size() && column.compare(0, prefix.size(), prefix) == 0) return true;
  }
  return false;
}

}  // namespace

LinePlot line_plot_from_table(const Table& table, const std::string& x_column, const std::string& y_column,
                              const std::string& error_column, const std::string& series_column,
                              const std::string& source) {
  require_input(!table.rows.empty(), source, "no rows to plot");
  const std::size_t x_index = table.column_index(x_column, source);
  const std::size_t y_index = table.column_index(y_column, source);
  const std::size_t series_index = table.column_index(series_column, source);
  const bool errors = !error_column.empty();
  const std::size_t error_index = errors ? table.column_index(error_column, source) : 0;
  // Points of each series as (x, y, error), in order of the series' first row.
  std::vector<std::string> names;
  std::vector<std::vector<std::array<double, 3>>> points;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const auto found = std::find(names.begin(), names.end(), row[series_index]);
    const std::size_t s = static_cast<std::size_t>(found - names.begin());
    if (found == names.end()) {
      names.push_back(row[series_index]);
      points.emplace_back();
    }
    // An empty y (no run measured) leaves the point out rather than drawing a zero.
    if (row[y_index].empty()) continue;
    points[s].push_back({cell_number(row[x_index], x_column, r, source), cell_number(row[y_index], y_column, r, source),
                         errors ? cell_number(row[error_index], error_column, r, source) : 0.0});
  }
  LinePlot plot;
  plot.xlabel = x_column;
  plot.ylabel = y_column;
  for (std::size_t s = 0; s < names.size(); ++s) {
    std::sort(points[s].begin(), points[s].end());
    LineSeries series;
    series.label = names[s];
    series.color = line_palette()[s % line_palette().size()];
    for (const auto& p : points[s]) {
      series.x.push_back(p[0]);
      series.y.push_back(p[1]);
      if (errors) series.errors.push_back(p[2]);
    }
    plot.series.push_back(std::move(series));
  }
  return plot;
}

Rgb success_color() { return {30, 80, 210}; }
Rgb failure_color() { return {215, 30, 30}; }

BarChart bar_chart_from_table(const Table& table, const TableChartOptions& options, const std::string& source) {
  require_input(!options.label_columns.empty(), source, "give the label column(s) of the bars (--x)");
  require_input(!table.rows.empty(), source, "no rows to plot");
  std::vector<std::size_t> label_index;
  for (const std::string& c : options.label_columns) label_index.push_back(table.column_index(c, source));
  const bool stacked = !options.stack_columns.empty();
  require_input(stacked || !options.value_column.empty(), source, "give the column of the bar heights (--y) or --stack");
  require_input(options.interval_low_column.empty() == options.interval_high_column.empty(), source,
                "an interval needs both its low and its high column");
  const std::size_t value_index = stacked ? 0 : table.column_index(options.value_column, source);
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
  // The segments' colours after the first (success): distinct, and none
  // of them the success blue.
  const Rgb palette[] = {{215, 30, 30}, {240, 150, 30}, {150, 150, 150}, {140, 60, 170}, {60, 170, 90},
                         {110, 70, 40}, {230, 120, 180}, {40, 40, 40}, {180, 200, 60}};
  const std::vector<std::string> stack_columns = expand_columns(table, options.stack_columns, source);
  for (std::size_t k = 0; k < stack_columns.size(); ++k) {
    const std::string& column = stack_columns[k];
    const bool present = std::find(table.columns.begin(), table.columns.end(), column) != table.columns.end();
    const std::size_t index =
        present || !is_value_of_listed_category(column, options.stack_columns) ? table.column_index(column, source) : kNone;
    // "reason_*" names its segments by what follows the prefix ("slipped").
    std::string label = column;
    for (const std::string& name : options.stack_columns) {
      const std::string prefix = stack_prefix(name);
      if (!prefix.empty() && column.size() > prefix.size() && column.compare(0, prefix.size(), prefix) == 0) {
        label = column.substr(prefix.size());
      }
    }
    BarChart::Segment segment{label, k == 0 ? success_color() : palette[(k - 1) % (sizeof palette / sizeof palette[0])], {}};
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      segment.values.push_back(index == kNone ? 0.0 : cell_number(table.rows[r][index], column, r, source));
    }
    chart.stack.push_back(segment);
  }
  if (options.normalise) {
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      double total = 0.0;
      for (const BarChart::Segment& segment : chart.stack) total += segment.values[r];
      for (BarChart::Segment& segment : chart.stack) segment.values[r] = total > 0.0 ? segment.values[r] / total : 0.0;
    }
  }
  if (!options.interval_low_column.empty()) {
    const std::size_t low = table.column_index(options.interval_low_column, source);
    const std::size_t high = table.column_index(options.interval_high_column, source);
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      chart.interval_low.push_back(cell_number(table.rows[r][low], options.interval_low_column, r, source));
      chart.interval_high.push_back(cell_number(table.rows[r][high], options.interval_high_column, r, source));
    }
  }
  bool any_unknown = false;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    std::string label;
    for (std::size_t i : label_index) label += (label.empty() ? "" : "/") + row[i];
    chart.labels.push_back(label);
    if (stacked) continue;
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
