#pragma once
// Lists in text: the comma-separated lists that options take, and the lists
// that messages print.

#include <cstddef>
#include <string>
#include <vector>

namespace tg {

// The non-empty items of a comma-separated list: "object,,variant" ->
// {"object", "variant"}.
inline std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::size_t stop = comma == std::string::npos ? text.size() : comma;
    if (stop > start) items.push_back(text.substr(start, stop - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

// The items with `separator` between them: {"a", "b"} -> "a, b".
inline std::string join(const std::vector<std::string>& items, const std::string& separator = ", ") {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

}  // namespace tg
