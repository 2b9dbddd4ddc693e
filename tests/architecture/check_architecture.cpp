// check_architecture SOURCE_DIR: the test architecture.module-order. Reads
// the module table of SOURCE_DIR/docs/architecture.md and every include of
// lib/ and tools/, prints each include that breaks the order, exits 1 when
// there is one (module_order.h has the rules), 2 when it cannot read the tree.

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "module_order.h"

namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: check_architecture SOURCE_DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  using namespace tg::architecture;
  try {
    const fs::path root = argv[1];
    const fs::path doc = root / "docs" / "architecture.md";
    std::vector<ModuleRow> order;
    try {
      order = parse_module_table(read_text(doc));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(doc.string() + ": " + e.what());
    }
    std::vector<fs::path> files;
    for (const char* area : {"lib", "tools"})
      for (const auto& entry : fs::recursive_directory_iterator(root / area)) {
        const std::string extension = entry.path().extension().string();
        if (entry.is_regular_file() && (extension == ".h" || extension == ".cpp" || extension == ".hpp"))
          files.push_back(entry.path());
      }
    std::sort(files.begin(), files.end());
    std::vector<Include> includes;
    for (const fs::path& file : files) {
      const std::vector<Include> found = scan_includes(fs::relative(file, root).generic_string(), read_text(file));
      includes.insert(includes.end(), found.begin(), found.end());
    }
    const std::vector<std::string> problems = check_includes(order, includes);
    for (const std::string& problem : problems) std::fprintf(stderr, "%s\n", problem.c_str());
    std::printf("%zu modules in order, %zu files, %zu includes, %zu against the architecture\n", order.size(),
                files.size(), includes.size(), problems.size());
    return problems.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check_architecture: %s\n", e.what());
    return 2;
  }
}
