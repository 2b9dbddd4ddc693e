#include <gtest/gtest.h>

#include <unistd.h>

#include "core/error.h"
#include "core/file_io.h"
#include "core/tool.h"
#include "support/run_tool.h"
#include "support/temp_folder.h"

namespace tg {
namespace {

using testing::ToolRun;

struct Options {
  double radius = 0.01;
  int iterations = 10;
  bool ascii = false;
  std::string mode = "fast";
  std::vector<double> weights{1.0, 2.0};
};

class CoreToolTest : public ::testing::Test {
 protected:
  ToolRun run(std::vector<std::string> arguments, const std::function<int()>& work = [] { return 0; }) {
    return testing::run_tool(tool, std::move(arguments), work);
  }

  void SetUp() override {
    tool.add_input(input, "CLOUD", "input cloud");
    tool.add_output(output);
    tool.add_seed(seed);
    tool.app().add_option("--radius", options.radius, "search radius [m]");
    tool.app().add_option("--iterations", options.iterations, "iterations");
    tool.app().add_flag("--ascii", options.ascii, "write ascii");
    tool.app().add_option("--mode", options.mode, "mode");
    tool.app().add_option("--weights", options.weights, "weights");
  }

  Tool tool{"test-tool", "A tool for tests."};
  std::string input, output;
  std::uint64_t seed = 0;
  Options options;
};

TEST_F(CoreToolTest, HelpListsOptionsWithDefaultsAndExitsZero) {
  const ToolRun r = run({"--help"});
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--radius"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.01"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--params"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(CoreToolTest, VersionNamesToolAndToolkit) {
  const ToolRun r = run({"--version"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("test-tool touchgrasp ", 0), 0u) << r.out;
}

TEST_F(CoreToolTest, WorkRunsWithParsedValues) {
  bool ran = false;
  const ToolRun r = run({"in.ply", "-o", "-", "--radius", "0.5", "--ascii"}, [&] {
    ran = true;
    return 0;
  });
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(ran);
  EXPECT_EQ(input, "in.ply");
  EXPECT_EQ(output, "-");
  EXPECT_EQ(options.radius, 0.5);
  EXPECT_TRUE(options.ascii);
  EXPECT_EQ(seed, 1u);
}

TEST_F(CoreToolTest, DashIsAnInput) {
  const ToolRun r = run({"-", "-o", "out.ply"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(input, "-");
}

TEST_F(CoreToolTest, UsageErrorsExitTwoWithOneLine) {
  for (const std::vector<std::string>& arguments :
       {std::vector<std::string>{"in.ply", "-o", "x", "--bogus"}, std::vector<std::string>{"in.ply"},
        std::vector<std::string>{"in.ply", "-o", "x", "--radius", "wide"}, std::vector<std::string>{}}) {
    const ToolRun r = run(arguments);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("test-tool: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST_F(CoreToolTest, ExceptionsInWorkMapOntoExitStatus) {
  ToolRun r = run({"in.ply", "-o", "x"}, []() -> int { throw InputError("in.ply: vertex 3: bad"); });
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "test-tool: error: in.ply: vertex 3: bad\n");
  r = run({"in.ply", "-o", "x"}, []() -> int { throw WorkError("simulation diverged"); });
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "test-tool: error: simulation diverged\n");
  r = run({"in.ply", "-o", "x"}, []() -> int { throw std::logic_error("oops"); });
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "test-tool: error: internal error: oops\n");
  r = run({"in.ply", "-o", "x"}, [] { return 1; });
  EXPECT_EQ(r.status, 1);
}

TEST_F(CoreToolTest, ParamsFileAppliesValuesAndFlagsOverrideIt) {
  testing::TempFolder folder;
  const std::string params = folder.file("params.json");
  write_file_atomically(params, R"({"radius": 0.25, "iterations": 7, "ascii": true, "mode": "slow",
                                    "weights": [3, 4.5, 6], "seed": 99})");
  const ToolRun r = run({"in.ply", "-o", "x", "--params", params, "--iterations", "3"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(options.radius, 0.25);
  EXPECT_EQ(options.iterations, 3);
  EXPECT_TRUE(options.ascii);
  EXPECT_EQ(options.mode, "slow");
  EXPECT_EQ(options.weights, (std::vector<double>{3, 4.5, 6}));
  EXPECT_EQ(seed, 99u);
}

TEST_F(CoreToolTest, ParamsFileErrorsNameFileAndKey) {
  testing::TempFolder folder;
  // A params file `name` holding `json` is refused (status 2) with `message`.
  const auto expect_refused = [&](const std::string& name, const std::string& json, const std::string& message) {
    SCOPED_TRACE(name);
    write_file_atomically(folder.file(name), json);
    const ToolRun r = run({"in.ply", "-o", "x", "--params", folder.file(name)});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  };
  expect_refused("unknown.json", R"({"radius": 0.25, "raduis": 1})",
                 folder.file("unknown.json") + ": unknown parameter \"raduis\"");
  expect_refused("output.json", R"({"output": "elsewhere"})", "unknown parameter \"output\"");
  expect_refused("malformed.json", "{\"radius\": }", folder.file("malformed.json") + ": line 1 column 12: invalid JSON");
  expect_refused("nested.json", R"({"radius": {"value": 1}})",
                 folder.file("nested.json") + ": /radius: expected a string, number or boolean");
  expect_refused("bad_value.json", R"({"iterations": "many"})", "iterations");

  const ToolRun r = run({"in.ply", "-o", "x", "--params", folder.file("missing.json")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
}

TEST_F(CoreToolTest, ResolvedOptionsRecordsEveryParameter) {
  Json resolved;
  const ToolRun r = run({"in.ply", "-o", "out.json", "--radius", "2", "--weights", "1", "--weights", "2.5", "--mode", "1"}, [&] {
    resolved = tool.resolved_options();
    return 0;
  });
  EXPECT_EQ(r.status, 0) << r.err;
  // Typed by the option: a double given as "2" is 2.0, a string "1" stays a string.
  EXPECT_EQ(resolved.dump(),
            R"({"ascii":false,"iterations":10,"mode":"1","radius":2.0,"seed":1,"weights":[1.0,2.5]})");
}

TEST(CoreStderrIsTerminal, AnswersWithoutThrowing) {
  // Under ctest stderr is a pipe or a file.
  EXPECT_EQ(stderr_is_terminal(), ::isatty(2) == 1);
}

}  // namespace
}  // namespace tg
