#pragma once
// Runs a Tool as its main() would, on arguments given as strings, with its
// stdout and stderr captured.

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/tool.h"

namespace tg::testing {

struct ToolRun {
  int status = -1;
  std::string out, err;
};

// `arguments` without the program name (the tool's name stands in for it).
inline ToolRun run_tool(Tool& tool, std::vector<std::string> arguments, const std::function<int()>& work) {
  arguments.insert(arguments.begin(), tool.name());
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  ToolRun run;
  run.status = tool.run(static_cast<int>(argv.size()), argv.data(), work);
  run.out = ::testing::internal::GetCapturedStdout();
  run.err = ::testing::internal::GetCapturedStderr();
  return run;
}

}  // namespace tg::testing
