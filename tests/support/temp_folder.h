#pragma once
// A fresh temporary folder per test, removed with everything in it at the end.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/file_io.h"

namespace tg::testing {

class TempFolder : public TemporaryFolder {
 public:
  TempFolder() : TemporaryFolder("touchgrasp-test") {}

  // Names of everything in the folder, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path())) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
};

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out) throw std::runtime_error("cannot write test file " + path);
}

}  // namespace tg::testing
