#pragma once
// How pictures, plots and tables write a number: six significant digits
// (enough to read, and the same text on every run), and -0 as 0.

#include <cstdio>
#include <string>

namespace tg::viz {

inline std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value == 0.0 ? 0.0 : value);
  return buffer;
}

}  // namespace tg::viz
