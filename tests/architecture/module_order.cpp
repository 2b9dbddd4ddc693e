#include "module_order.h"

#include <algorithm>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace tg::architecture {

namespace {

// The heavy libraries whose headers must stay in the modules that own them
// (and out of headers, so a change there does not rebuild half the tree):
// the name in the table's third-party column and the include folder.
const std::map<std::string, std::string> kHeavyIncludeFolders = {
    {"PCL", "pcl/"}, {"CGAL", "CGAL/"}, {"OMPL", "ompl/"}, {"ODE", "ode/"}};

std::vector<std::string> split_cells(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return cells;
}

// "lib/sim/simulation.cpp" -> {"lib", "sim"}; "" for a file outside lib/ and tools/.
std::pair<std::string, std::string> area_of(const std::string& file) {
  const std::size_t first = file.find('/');
  if (first == std::string::npos) return {"", ""};
  const std::string top = file.substr(0, first);
  if (top != "lib" && top != "tools") return {"", ""};
  const std::size_t second = file.find('/', first + 1);
  if (second == std::string::npos) return {top, ""};
  return {top, file.substr(first + 1, second - first - 1)};
}

bool is_header(const std::string& file) {
  return file.size() >= 2 && (file.compare(file.size() - 2, 2, ".h") == 0 ||
                              (file.size() >= 4 && file.compare(file.size() - 4, 4, ".hpp") == 0));
}

}  // namespace

std::vector<ModuleRow> parse_module_table(const std::string& markdown) {
  std::istringstream in(markdown);
  std::string line;
  bool in_section = false;
  std::vector<ModuleRow> rows;
  const std::regex module_cell(R"(^\s*`([a-z_]+)`\s*$)");
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      if (in_section) break;
      in_section = line == "## Modules and their one-way order";
      continue;
    }
    if (!in_section || line.empty() || line[0] != '|') continue;
    const std::vector<std::string> cells = split_cells(line);
    std::smatch match;
    if (cells.size() < 4 || !std::regex_match(cells[0], match, module_cell)) continue;
    ModuleRow row;
    row.name = match[1];
    const std::regex used_module("`([a-z_]+)`");
    for (std::sregex_iterator used(cells[2].begin(), cells[2].end(), used_module), end; used != end; ++used)
      row.uses.push_back((*used)[1]);
    for (const auto& [name, folder] : kHeavyIncludeFolders)
      if (std::regex_search(cells[3], std::regex("\\b" + name + "\\b"))) row.third_party.push_back(name);
    rows.push_back(std::move(row));
  }
  if (rows.empty())
    throw std::runtime_error(
        "no module table under \"## Modules and their one-way order\" (rows \"| `module` | what | uses | third-party |\")");
  return rows;
}

std::vector<Include> scan_includes(const std::string& file, const std::string& text) {
  std::vector<Include> includes;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  const std::regex include_line(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  while (std::getline(in, line)) {
    ++number;
    std::smatch match;
    if (std::regex_search(line, match, include_line)) includes.push_back({file, number, match[2], match[1] == "<"});
  }
  return includes;
}

std::vector<std::string> check_includes(const std::vector<ModuleRow>& order, const std::vector<Include>& includes) {
  std::map<std::string, std::size_t> rank;
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i].name] = i;
  std::vector<std::string> problems;
  std::map<std::string, std::vector<std::string>> included;  // module -> modules its files include
  const auto report = [&](const Include& include, const std::string& what) {
    problems.push_back(include.file + ":" + std::to_string(include.line) + ": " + (include.angled ? "<" : "\"") +
                       include.target + (include.angled ? ">" : "\"") + ": " + what);
  };
  for (const Include& include : includes) {
    const auto [area, owner] = area_of(include.file);
    if (area.empty() || owner.empty()) continue;
    const bool in_lib = area == "lib";
    if (in_lib && rank.count(owner) == 0) {
      report(include, "module " + owner + " is not in the module table of docs/architecture.md");
      continue;
    }
    if (include.angled) {
      for (const auto& [name, folder] : kHeavyIncludeFolders) {
        if (include.target.rfind(folder, 0) != 0) continue;
        if (!in_lib) {
          report(include, "a tool includes " + name + " (third-party code belongs in its library module)");
        } else if (is_header(include.file)) {
          report(include, name + " in a header (keep it in the .cpp that uses it)");
        } else {
          const auto& allowed = order[rank[owner]].third_party;
          if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
            report(include, "module " + owner + " uses " + name +
                                ", which its row of the module table (docs/architecture.md) does not name");
        }
      }
      continue;
    }
    if (include.target.find("..") != std::string::npos) {
      report(include, "reaches out of its folder with ..");
      continue;
    }
    const std::size_t slash = include.target.find('/');
    if (slash == std::string::npos) continue;  // a file of the same folder
    const std::string target = include.target.substr(0, slash);
    if (rank.count(target) == 0) {
      report(include, target + " is not a module of lib/ (modules are included as \"<module>/<header>.h\")");
    } else if (in_lib && target != owner) {
      included[owner].push_back(target);
      const auto& uses = order[rank[owner]].uses;
      if (rank[target] > rank[owner])
        report(include, "module " + owner + " includes " + target + ", which comes after it in the module order");
      else if (std::find(uses.begin(), uses.end(), target) == uses.end())
        report(include, "module " + owner + " includes " + target +
                            ", which its row of the module table (docs/architecture.md) does not list under uses");
    }
  }
  // The table's uses column says no more than the includes do.
  for (const ModuleRow& row : order)
    for (const std::string& used : row.uses) {
      const auto& actual = included[row.name];
      if (std::find(actual.begin(), actual.end(), used) == actual.end())
        problems.push_back("docs/architecture.md: module " + row.name + " lists " + used +
                           " under uses, but no file of lib/" + row.name + " includes it");
    }
  return problems;
}

}  // namespace tg::architecture
