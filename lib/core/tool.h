#pragma once
// What every touchgrasp executable shares (docs/conventions.md): CLI11
// parsing with --help, --version and --params FILE (a JSON object whose keys
// are long option names without the dashes, e.g. {"phi-max": 0.3}; flags on
// the command line override it), one error line on stderr, and the exit
// status of the design: 0 success, 1 the work failed, 2 bad usage or input.
//
//   int main(int argc, char** argv) {
//     tg::Tool tool("extract-faces", "Planar faces by region growing.");
//     std::string input, output;
//     tool.add_input(input, "CLOUD", "oriented cloud (PLY)");
//     tool.add_output(output);
//     tool.app().add_option("--radius", options.radius, "...")->capture_default_str();
//     return tool.run(argc, argv, [&] { ...; return 0; });
//   }

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>

#include "core/json_io.h"

namespace tg {

class Tool {
 public:
  Tool(std::string name, std::string description);

  CLI::App& app() { return app_; }
  const std::string& name() const { return name_; }

  // Positional input file; "-" means stdin.
  CLI::Option* add_input(std::string& path, const std::string& name, const std::string& help);
  // -o/--output, required; "-" means stdout.
  CLI::Option* add_output(std::string& path, const std::string& help = "output file ('-' for stdout)");
  // --seed (default 1).
  CLI::Option* add_seed(std::uint64_t& seed);

  // Parses argv, then calls work(). Maps ParseError/--help/--version, InputError,
  // WorkError and other exceptions onto exit status and one stderr line
  // "<tool>: error: <message>".
  int run(int argc, char** argv, const std::function<int()>& work);

  // Every option that has a long name and a value (given or default) as JSON
  // (numbers as numbers, flags as booleans), to record in outputs how a
  // result was made. Inputs, output and --params are left out.
  Json resolved_options() const;

 private:
  std::string name_;
  CLI::App app_;
};

// True when stderr is a terminal: long work shows progress only then.
bool stderr_is_terminal();

}  // namespace tg
