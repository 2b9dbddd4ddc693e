#pragma once
// Paths of the bundled data (data/ of the source tree), as tests name them.

#include <string>

namespace tg::testing {

// "hands/frh4.json" -> SOURCE/data/hands/frh4.json.
inline std::string data_path(const std::string& relative) {
  return std::string(TOUCHGRASP_SOURCE_DIR) + "/data/" + relative;
}

}  // namespace tg::testing
