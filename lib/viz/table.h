#pragma once
// Tables of experiment results: one row per run, written as CSV (RFC 4180
// quoting) and as a Markdown table, and read back for plotting; plus the
// per-group summary (mean, standard deviation, success rate) of the sweeps.

#include <string>
#include <vector>

#include "core/text.h"  // split_list: the table tools take column names as a list

namespace tg {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // each as long as columns

  // Index of `column`; InputError naming `source` when absent.
  std::size_t column_index(const std::string& column, const std::string& source) const;
};

std::string format_csv(const Table& table);
// Throws InputError naming `source` (and the line) for ragged rows or
// unterminated quotes.
Table parse_csv(const std::string& text, const std::string& source);
Table read_csv(const std::string& path);

// A Markdown table under a "## title" heading (no heading when empty).
std::string format_markdown(const Table& table, const std::string& title);

// The tab-separated run manifest of a sweep (pipelines/sweep.mk): a header
// "dir<TAB>column..." and one row per run. Throws InputError naming the file
// and line for a ragged row, an empty file or a first column not named dir.
Table read_manifest(const std::string& path);

// Per group of rows with equal values in `group_columns` (in order of first
// appearance): the group columns, "runs", then
//   for every column c in numeric_columns: c_mean, c_std (sample standard
//     deviation, 0 for one value) and c_n (the non-empty cells counted);
//   for every column c in rate_columns (cells "true"/"false", empty ones left
//     out): c_count (true cells), c_n, c_rate and the Wilson 95 % interval
//     c_ci_low, c_ci_high (viz/statistics.h);
//   for every column c in category_columns and every value v it takes in the
//     whole table (sorted; empty cells left out): c_v, the count of rows of
//     the group with that value (e.g. reason_slipped).
// Throws InputError naming `source` for a non-numeric cell.
Table summarise(const Table& table, const std::vector<std::string>& group_columns,
                const std::vector<std::string>& numeric_columns, const std::vector<std::string>& rate_columns,
                const std::vector<std::string>& category_columns, const std::string& source);

// The summary above for reading (Markdown): the group columns and runs, one
// cell "mean ± sd (n)" per numeric column, one "count/n = rate [low, high]"
// per rate column, and the category counts as they are.
Table readable_summary(const Table& summary, const std::vector<std::string>& group_columns,
                       const std::vector<std::string>& numeric_columns, const std::vector<std::string>& rate_columns);

}  // namespace tg
