#include "module_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tg::architecture {
namespace {

const char* kTable = R"(# Architecture

## Modules and their one-way order

| module | what it holds | uses | third-party |
|---|---|---|---|
| `core` | types | | Eigen |
| `geometry` | triangulation | `core` | CGAL (one TU) |
| `faces` | region growing | `core`, `geometry` | PCL |
| `plan` | approach planning | `core`, `geometry` | OMPL |

## Next section

| `viz` | not part of the order | `plan` | |
)";

// The includes every module needs for the uses column of kTable to be true.
const char* kUsedByEveryModule =
    "#include \"core/error.h\"\n#include \"geometry/pca.h\"\n";

// The problems of one file's includes, on top of files that make kTable's uses true.
std::vector<std::string> check(const std::string& file, const std::string& text) {
  std::vector<Include> includes = scan_includes(file, text);
  for (const char* module : {"geometry", "faces", "plan"}) {
    const std::string used = std::string("lib/") + module + "/used.cpp";
    for (Include include : scan_includes(used, kUsedByEveryModule))
      if (include.target.rfind(std::string(module) + "/", 0) != 0) includes.push_back(include);
  }
  return check_includes(parse_module_table(kTable), includes);
}

TEST(ModuleOrder, ReadsTheTableInOrderWithItsHeavyLibraries) {
  const std::vector<ModuleRow> rows = parse_module_table(kTable);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].name, "core");
  EXPECT_EQ(rows[3].name, "plan");
  EXPECT_TRUE(rows[0].third_party.empty());  // Eigen is not a heavy library
  EXPECT_TRUE(rows[0].uses.empty());
  EXPECT_EQ(rows[2].uses, (std::vector<std::string>{"core", "geometry"}));
  EXPECT_EQ(rows[1].third_party, std::vector<std::string>{"CGAL"});
  EXPECT_EQ(rows[3].third_party, std::vector<std::string>{"OMPL"});
}

TEST(ModuleOrder, NoTableIsAnError) {
  EXPECT_THROW(parse_module_table("# Architecture\n\nno table\n"), std::runtime_error);
}

TEST(ModuleOrder, IncludesDownTheOrderPass) {
  EXPECT_TRUE(check("lib/plan/planner.cpp",
                    "#include \"plan/planner.h\"\n#include \"geometry/pca.h\"\n#include \"core/error.h\"\n"
                    "#include <ompl/base/State.h>\n#include <vector>\n#include \"local.h\"\n")
                  .empty());
  EXPECT_TRUE(check("tools/plan-it/main.cpp", "#include \"plan/planner.h\"\n#include \"options.h\"\n").empty());
}

TEST(ModuleOrder, AnIncludeUpTheOrderFails) {
  const std::vector<std::string> problems = check("lib/geometry/pca.cpp", "#include <cmath>\n\n#include \"faces/faces.h\"\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "lib/geometry/pca.cpp:3: \"faces/faces.h\": module geometry includes faces, which comes after it in the module order");
}

TEST(ModuleOrder, AnIncludeDownTheOrderButNotInUsesFails) {
  // geometry lists only core.
  const std::vector<std::string> problems = check("lib/faces/faces.cpp", "#include \"core/error.h\"\n");
  EXPECT_TRUE(problems.empty());
  const std::vector<std::string> plan_problems = check("lib/plan/planner.cpp", "#include \"faces/faces.h\"\n");
  ASSERT_EQ(plan_problems.size(), 1u);
  EXPECT_NE(plan_problems[0].find("module plan includes faces, which its row of the module table"), std::string::npos);
}

TEST(ModuleOrder, AUsesEntryWithoutAnIncludeFails) {
  // Only faces' and plan's files include anything: geometry's core is missing.
  const std::vector<std::string> problems = check_includes(
      parse_module_table(kTable),
      scan_includes("lib/faces/f.cpp", "#include \"core/a.h\"\n#include \"geometry/b.h\"\n#include \"plan/x.h\"\n"));
  ASSERT_GE(problems.size(), 2u);
  EXPECT_NE(std::find(problems.begin(), problems.end(),
                      "docs/architecture.md: module geometry lists core under uses, but no file of lib/geometry includes it"),
            problems.end());
}

TEST(ModuleOrder, AModuleMissingFromTheTableFails) {
  const std::vector<std::string> problems = check("lib/robot/model.cpp", "#include \"core/error.h\"\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("module robot is not in the module table"), std::string::npos);
}

TEST(ModuleOrder, AHeavyLibraryOutsideItsRowFails) {
  // plan's row names OMPL only: PCL there is against the table.
  const std::vector<std::string> problems = check("lib/plan/planner.cpp", "#include <pcl/point_types.h>\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("module plan uses PCL"), std::string::npos);
}

TEST(ModuleOrder, AHeavyLibraryInAHeaderFails) {
  const std::vector<std::string> problems = check("lib/faces/faces.h", "#include <pcl/point_types.h>\n");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("PCL in a header"), std::string::npos);
}

TEST(ModuleOrder, ToolsIncludeModulesOnly) {
  const std::vector<std::string> problems =
      check("tools/plan-it/main.cpp",
            "#include \"tools/other/helper.h\"\n#include \"../other/helper.h\"\n#include <CGAL/Point_3.h>\n");
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("tools is not a module of lib/"), std::string::npos);
  EXPECT_NE(problems[1].find("reaches out of its folder"), std::string::npos);
  EXPECT_NE(problems[2].find("a tool includes CGAL"), std::string::npos);
}

TEST(ModuleOrder, TheRepositoryTableReads) {
  std::ifstream in(std::string(TOUCHGRASP_SOURCE_DIR) + "/docs/architecture.md");
  std::ostringstream text;
  text << in.rdbuf();
  const std::vector<ModuleRow> rows = parse_module_table(text.str());
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front().name, "core");
}

}  // namespace
}  // namespace tg::architecture
