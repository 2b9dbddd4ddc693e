// compare-outputs GOLDEN ACTUAL [--tolerance-position M] [--ordered] [--ignore /pointer]...
// The golden-file comparator of the test harness (tests/README.md). Exit 0
// when the files are the same within the tolerances, 1 when they differ (the
// first differences on stderr, each with its JSON pointer or point index), 2
// when either file cannot be read or parsed.

#include <cstdio>

#include "compare/compare.h"
#include "core/option_list.h"
#include "core/tool.h"

int main(int argc, char** argv) {
  tg::Tool tool("compare-outputs",
                "Compares a tool's output with its golden file: PLY clouds as point sets, meshes vertex by vertex, "
                "JSON field by field, other files byte for byte.");
  std::string golden_path, actual_path;
  tg::CompareOptions options;
  tool.add_input(golden_path, "GOLDEN", "the golden file (its content decides the format)");
  tool.add_input(actual_path, "ACTUAL", "the file to check");
  tg::add_declared(tool, options, "compare options");
  tool.app().add_option("--ignore", options.ignore,
                        "JSON pointer of a field not compared (repeatable; '*' matches any key or index), e.g. /timings");

  return tool.run(argc, argv, [&] {
    const tg::Comparison comparison = tg::compare_files(golden_path, actual_path, options);
    if (comparison.same()) return 0;
    std::fprintf(stderr, "compare-outputs: %s %s and %s differ: %zu difference%s%s\n",
                 tg::compare_kind_name(comparison.kind), golden_path.c_str(), actual_path.c_str(),
                 comparison.difference_count, comparison.difference_count == 1 ? "" : "s",
                 comparison.differences.size() < comparison.difference_count ? " (first ones listed)" : "");
    for (const std::string& difference : comparison.differences) std::fprintf(stderr, "  %s\n", difference.c_str());
    return 1;
  });
}
