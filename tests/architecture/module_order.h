#pragma once
// The module order of docs/architecture.md, enforced (test
// architecture.module-order): a module of lib/ includes only modules above it
// in the order table and named in its "uses" column (and every module named
// there is included: the table stays true), heavy third-party headers (PCL,
// CGAL, OMPL, ODE) only where the table's third-party column names them and
// never from a header, and a tool includes library modules and its own files
// only.

#include <string>
#include <vector>

namespace tg::architecture {

struct ModuleRow {
  std::string name;                      // e.g. "sim"
  std::vector<std::string> uses;         // the modules it includes, e.g. {"core", "robot"}
  std::vector<std::string> third_party;  // the heavy libraries of its row, e.g. {"ODE"}
};

// The rows of the table under the heading "## Modules and their one-way
// order", top (lowest) first: "| `module` | what | `uses`, ... | third-party |". Throws std::runtime_error when there is no such
// table.
std::vector<ModuleRow> parse_module_table(const std::string& markdown);

struct Include {
  std::string file;    // relative to the repository, e.g. "lib/sim/simulation.cpp"
  int line = 0;
  std::string target;  // what is between the quotes or angle brackets
  bool angled = false;
};

// Every #include line of one file's text.
std::vector<Include> scan_includes(const std::string& file, const std::string& text);

// One message per include that breaks the rules, "file:line: what".
std::vector<std::string> check_includes(const std::vector<ModuleRow>& order, const std::vector<Include>& includes);

}  // namespace tg::architecture
