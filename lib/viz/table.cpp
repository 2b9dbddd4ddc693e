#include "viz/table.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include "core/error.h"
#include "core/file_io.h"
#include "viz/number_text.h"
#include "viz/statistics.h"

namespace tg {

namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string markdown_cell(const std::string& text) {
  std::string cell;
  for (char c : text) {
    if (c == '|') cell += "\\|";
    else if (c == '\n') cell += ' ';
    else cell += c;
  }
  return cell;
}

using viz::number;

bool parse_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

}  // namespace

std::size_t Table::column_index(const std::string& column, const std::string& source) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == column) return i;
  }
  throw InputError(source + ": no column \"" + column + "\" (columns: " + join(columns) + ")");
}

std::string format_csv(const Table& table) {
  std::string text;
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) text += (i ? "," : "") + csv_field(cells[i]);
    text += "\n";
  };
  line(table.columns);
  for (const auto& row : table.rows) line(row);
  return text;
}

Table parse_csv(const std::string& text, const std::string& source) {
  std::vector<std::vector<std::string>> lines;
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  bool row_has_content = false;
  std::size_t line_number = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line_number;
        cell += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      row_has_content = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
      row_has_content = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (row_has_content || !cell.empty()) {
        cells.push_back(cell);
        lines.push_back(cells);
      }
      cells.clear();
      cell.clear();
      row_has_content = false;
      ++line_number;
    } else {
      cell += c;
      row_has_content = true;
    }
  }
  require_input(!quoted, source, "line " + std::to_string(line_number) + ": unterminated quoted field");
  if (row_has_content || !cell.empty()) {
    cells.push_back(cell);
    lines.push_back(cells);
  }
  require_input(!lines.empty(), source, "empty CSV file (expected a header line)");
  Table table;
  table.columns = lines.front();
  for (std::size_t r = 1; r < lines.size(); ++r) {
    require_input(lines[r].size() == table.columns.size(), source,
                  "row " + std::to_string(r) + " has " + std::to_string(lines[r].size()) + " fields, the header " +
                      std::to_string(table.columns.size()));
    table.rows.push_back(lines[r]);
  }
  return table;
}

Table read_csv(const std::string& path) { return parse_csv(read_file(path, std::size_t(64) << 20), path); }

std::string format_markdown(const Table& table, const std::string& title) {
  std::string text;
  if (!title.empty()) text += "## " + title + "\n\n";
  auto line = [&](const std::vector<std::string>& cells) {
    text += "|";
    for (const std::string& c : cells) text += " " + markdown_cell(c) + " |";
    text += "\n";
  };
  line(table.columns);
  text += "|";
  for (std::size_t i = 0; i < table.columns.size(); ++i) text += " --- |";
  text += "\n";
  for (const auto& row : table.rows) line(row);
  return text;
}

Table read_manifest(const std::string& path) {
  const std::string text = read_file(path, std::size_t(16) << 20);
  Table table;
  std::size_t start = 0, line_number = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::size_t from = 0;
    while (true) {
      const std::size_t tab = line.find('\t', from);
      cells.push_back(line.substr(from, tab == std::string::npos ? std::string::npos : tab - from));
      if (tab == std::string::npos) break;
      from = tab + 1;
    }
    if (table.columns.empty()) {
      require_input(cells.front() == "dir", path, "line 1: the first column must be \"dir\"");
      table.columns = cells;
    } else {
      require_input(cells.size() == table.columns.size(), path,
                    "line " + std::to_string(line_number) + ": " + std::to_string(cells.size()) +
                        " fields, the header has " + std::to_string(table.columns.size()));
      table.rows.push_back(cells);
    }
  }
  require_input(!table.columns.empty(), path, "empty manifest (expected a header \"dir<TAB>...\")");
  return table;
}

Table summarise(const Table& table, const std::vector<std::string>& group_columns,
                const std::vector<std::string>& numeric_columns, const std::vector<std::string>& rate_columns,
                const std::vector<std::string>& category_columns, const std::string& source) {
  std::vector<std::size_t> group_index, numeric_index, rate_index, category_index;
  for (const auto& c : group_columns) group_index.push_back(table.column_index(c, source));
  for (const auto& c : numeric_columns) numeric_index.push_back(table.column_index(c, source));
  for (const auto& c : rate_columns) rate_index.push_back(table.column_index(c, source));
  for (const auto& c : category_columns) category_index.push_back(table.column_index(c, source));

  std::vector<std::vector<std::string>> keys;
  std::map<std::vector<std::string>, std::vector<std::size_t>> members;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    std::vector<std::string> key;
    for (std::size_t i : group_index) key.push_back(table.rows[r][i]);
    if (members.find(key) == members.end()) keys.push_back(key);
    members[key].push_back(r);
  }
  // Every value a category column takes anywhere, so all groups share the columns.
  std::vector<std::set<std::string>> category_values(category_index.size());
  for (std::size_t k = 0; k < category_index.size(); ++k) {
    for (const auto& row : table.rows) {
      if (!row[category_index[k]].empty()) category_values[k].insert(row[category_index[k]]);
    }
  }
  Table summary;
  summary.columns = group_columns;
  summary.columns.push_back("runs");
  for (const auto& c : numeric_columns) {
    for (const char* suffix : {"_mean", "_std", "_n"}) summary.columns.push_back(c + suffix);
  }
  for (const auto& c : rate_columns) {
    for (const char* suffix : {"_count", "_n", "_rate", "_ci_low", "_ci_high"}) summary.columns.push_back(c + suffix);
  }
  for (std::size_t k = 0; k < category_columns.size(); ++k) {
    for (const std::string& v : category_values[k]) summary.columns.push_back(category_columns[k] + "_" + v);
  }
  for (const auto& key : keys) {
    const std::vector<std::size_t>& rows = members[key];
    std::vector<std::string> out = key;
    out.push_back(std::to_string(rows.size()));
    for (std::size_t k = 0; k < numeric_index.size(); ++k) {
      std::vector<double> values;
      for (std::size_t r : rows) {
        const std::string& cell = table.rows[r][numeric_index[k]];
        if (cell.empty()) continue;
        double value = 0.0;
        require_input(parse_number(cell, value), source,
                      "row " + std::to_string(r + 1) + ", column " + numeric_columns[k] + ": not a number: \"" + cell + "\"");
        values.push_back(value);
      }
      const Summary s = summarise_values(values);
      out.push_back(values.empty() ? std::string() : number(s.mean));
      out.push_back(values.empty() ? std::string() : number(s.sd));
      out.push_back(std::to_string(s.n));
    }
    for (std::size_t k = 0; k < rate_index.size(); ++k) {
      std::size_t yes = 0, counted = 0;
      for (std::size_t r : rows) {
        const std::string& cell = table.rows[r][rate_index[k]];
        if (cell.empty()) continue;
        require_input(cell == "true" || cell == "false", source,
                      "row " + std::to_string(r + 1) + ", column " + rate_columns[k] + ": expected true or false, got \"" + cell + "\"");
        ++counted;
        if (cell == "true") ++yes;
      }
      const Proportion p = wilson_interval(yes, counted);
      out.push_back(std::to_string(yes));
      out.push_back(std::to_string(counted));
      if (counted == 0) {
        out.insert(out.end(), 3, "");
      } else {
        out.push_back(number(p.rate));
        out.push_back(number(p.low));
        out.push_back(number(p.high));
      }
    }
    for (std::size_t k = 0; k < category_index.size(); ++k) {
      for (const std::string& v : category_values[k]) {
        std::size_t count = 0;
        for (std::size_t r : rows) count += table.rows[r][category_index[k]] == v ? 1 : 0;
        out.push_back(std::to_string(count));
      }
    }
    summary.rows.push_back(out);
  }
  return summary;
}

Table readable_summary(const Table& summary, const std::vector<std::string>& group_columns,
                       const std::vector<std::string>& numeric_columns, const std::vector<std::string>& rate_columns) {
  const std::string source = "summary";
  auto cell = [&](const std::vector<std::string>& row, const std::string& column) -> const std::string& {
    return row[summary.column_index(column, source)];
  };
  auto fixed = [](const std::string& text, int digits) {
    double value = 0.0;
    if (!parse_number(text, value)) return text;
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
    return std::string(buffer);
  };
  // Columns already shown in a combined cell; the rest (category counts) follow as they are.
  std::set<std::string> combined(group_columns.begin(), group_columns.end());
  combined.insert("runs");
  Table readable;
  readable.columns = group_columns;
  readable.columns.push_back("runs");
  for (const auto& c : numeric_columns) {
    readable.columns.push_back(c + " (mean ± sd, n)");
    for (const char* suffix : {"_mean", "_std", "_n"}) combined.insert(c + suffix);
  }
  for (const auto& c : rate_columns) {
    readable.columns.push_back(c + " (k/n = rate [95 % Wilson])");
    for (const char* suffix : {"_count", "_n", "_rate", "_ci_low", "_ci_high"}) combined.insert(c + suffix);
  }
  std::vector<std::size_t> rest;
  for (std::size_t i = 0; i < summary.columns.size(); ++i) {
    if (combined.count(summary.columns[i]) == 0) {
      rest.push_back(i);
      readable.columns.push_back(summary.columns[i]);
    }
  }
  for (const auto& row : summary.rows) {
    std::vector<std::string> out;
    for (const auto& c : group_columns) out.push_back(cell(row, c));
    out.push_back(cell(row, "runs"));
    for (const auto& c : numeric_columns) {
      const std::string& n = cell(row, c + "_n");
      out.push_back(n == "0" ? "– (0)"
                             : fixed(cell(row, c + "_mean"), 3) + " ± " + fixed(cell(row, c + "_std"), 3) + " (" + n + ")");
    }
    for (const auto& c : rate_columns) {
      const std::string& n = cell(row, c + "_n");
      std::string text = cell(row, c + "_count") + "/" + n;
      if (n != "0") {
        text += " = " + fixed(cell(row, c + "_rate"), 2) + " [" + fixed(cell(row, c + "_ci_low"), 2) + ", " +
                fixed(cell(row, c + "_ci_high"), 2) + "]";
      }
      out.push_back(text);
    }
    for (std::size_t i : rest) out.push_back(row[i]);
    readable.rows.push_back(out);
  }
  return readable;
}

}  // namespace tg
