// collect-results RUNS.tsv -o TABLE.csv [--markdown TABLE.md] [--group-by C,C --summary SUMMARY.csv]
// One row per run folder of a sweep: the manifest's columns and what the
// run's faces, grasps, report and result files say (docs/pipelines.md).
#include "core/error.h"
#include "core/file_io.h"
#include "core/tool.h"
#include "viz/collect.h"
#include "viz/table.h"

int main(int argc, char** argv) {
  tg::Tool tool("collect-results",
                R"(Table of a sweep: one row per run folder of the manifest (tab-separated, header 'dir ...'),
with contacts, faces, pairs, affordances (valid), best_score from faces.json and grasps.json,
coverage, distance_mean_mm, normal_error_mean_deg from report.json; success, reason, best_success,
best_reason (the first attempt), attempts, sensed_success, sensed_reason, sensed_disagrees from
result.json. Writes CSV, optionally Markdown and a per-group summary: mean, s.d. and n of each
measure, count, n, rate and Wilson 95 % interval of each success, counts of each reason
(docs/evaluation.md).)");
  std::string input, output, markdown, summary, group_by, title;
  tg::CollectOptions options;
  tool.add_input(input, "RUNS", "run manifest (tab-separated; first column dir)");
  tool.add_output(output, "table (CSV; '-' for stdout)");
  CLI::App& app = tool.app();
  app.add_flag("--report,!--no-report", options.with_report, "read <run>/report.json (evaluate-cloud)")
      ->capture_default_str();
  app.add_flag("--result,!--no-result", options.with_result, "read <run>/result.json (execute-grasp)")
      ->capture_default_str();
  app.add_option("--markdown", markdown, "also write the table (or, with --group-by, the summary) as Markdown");
  app.add_option("--group-by", group_by, "comma-separated manifest columns whose equal values form a group");
  app.add_option("--summary", summary, "write the per-group summary as CSV (needs --group-by)");
  app.add_option("--title", title, "heading of the Markdown table")->capture_default_str();
  return tool.run(argc, argv, [&] {
    if (!summary.empty() && group_by.empty()) throw tg::InputError("option --summary: needs --group-by");
    const tg::Table manifest = tg::read_manifest(input);
    const tg::Table table = tg::collect_results(manifest, options);
    const std::vector<std::string> groups = tg::split_list(group_by);
    tg::Table grouped;
    if (!groups.empty()) {
      grouped = tg::summarise(table, groups, tg::collected_numeric_columns(options),
                              tg::collected_rate_columns(options), tg::collected_category_columns(options), input);
    }
    // Every output is complete before any is written, so a failure leaves none.
    tg::write_file_atomically(output, tg::format_csv(table));
    if (!summary.empty()) tg::write_file_atomically(summary, tg::format_csv(grouped));
    if (!markdown.empty()) {
      std::string text = groups.empty() ? tg::format_markdown(table, title)
                                        : tg::format_markdown(tg::readable_summary(grouped, groups,
                                                                                    tg::collected_numeric_columns(options),
                                                                                    tg::collected_rate_columns(options)),
                                                              title);
      if (!groups.empty()) text += "\n" + tg::format_markdown(table, "Runs");
      tg::write_file_atomically(markdown, text);
    }
    return 0;
  });
}
