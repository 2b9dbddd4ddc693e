#pragma once
// Tables of experiment results: one row per run, written as CSV (RFC 4180
// quoting) and as a Markdown table, and read back for plotting; plus the
// per-group summary (mean, standard deviation, success rate) of the sweeps.

#include <string>
#include <vector>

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
// appearance): the group columns, "runs", then for every column in
// numeric_columns "<c>_mean" and "<c>_std" (sample standard deviation, 0 for
// one run; cells that are empty are left out), and for every column in
// rate_columns (cells "true"/"false") "<c>_rate". Throws InputError naming
// `source` for a non-numeric cell.
Table summarise(const Table& table, const std::vector<std::string>& group_columns,
                const std::vector<std::string>& numeric_columns, const std::vector<std::string>& rate_columns,
                const std::string& source);

}  // namespace tg
