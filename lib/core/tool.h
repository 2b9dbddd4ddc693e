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
//     tool.app().add_option("--radius", options.radius, "...");
//     return tool.run(argc, argv, [&] { ...; return 0; });
//   }
//
// Every option's default is captured when it is added (the variable's value
// at that moment), shown by --help and recorded by resolved_options(), so set
// the options struct to its defaults before adding options. A --params key
// is applied like the command-line option of that name (validators included)
// unless the option was given on the command line. A Tool is neither copied
// nor moved (its CLI11 configuration refers to it).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/json_io.h"

namespace tg {

class OptionList;

class Tool {
 public:
  Tool(std::string name, std::string description);
  Tool(const Tool&) = delete;
  Tool& operator=(const Tool&) = delete;
  ~Tool();

  CLI::App& app() { return app_; }
  const std::string& name() const { return name_; }

  // Positional input file; "-" means stdin.
  CLI::Option* add_input(std::string& path, const std::string& name, const std::string& help);
  // -o/--output, required; "-" means stdout.
  CLI::Option* add_output(std::string& path, const std::string& help = "output file ('-' for stdout)");
  // --seed (default 1).
  CLI::Option* add_seed(std::uint64_t& seed);
  // Marks an option that only adds a side output without changing the run's
  // outputs (e.g. the poses for view-run): like the output, it is left out of
  // resolved_options() and is no key of a --params file.
  CLI::Option* not_a_parameter(CLI::Option* option);

  // Declared options (core/option_list.h): `declare` fills a list named
  // `owner`, whose options are registered here; run() checks the list after
  // parsing, before work(). The list lives as long as the tool (given()).
  // With a `declare_options(OptionList&, Options&)` beside the struct:
  //   tool.add_options("execution options", [&](tg::OptionList& l) { tg::declare_options(l, options); });
  // or tg::add_declared(tool, options, "execution options") (option_list.h).
  OptionList& add_options(const std::string& owner, const std::function<void(OptionList&)>& declare);

  // Parses argv, then calls work() and returns its result. --help and
  // --version print to stdout and return 0. Failures print one stderr line
  // "<tool>: error: <message>" and return 2 (CLI11 parse errors, InputError),
  // 1 (WorkError) or 1 with "internal error: ..." (any other std::exception).
  int run(int argc, char** argv, const std::function<int()>& work);

  // Every option that has a long name and a value (given or default) as JSON
  // (numbers as numbers, flags as booleans, options with several values as
  // arrays), keyed by the long name without dashes, to record in outputs how
  // a result was made. Inputs, output, --params, --help and --version are
  // left out. Call it inside work(), after parsing.
  Json resolved_options() const;

 private:
  std::string name_;
  CLI::App app_;
  // Options that are not parameters of the work: left out of
  // resolved_options() and refused as keys of a --params file.
  std::vector<const CLI::Option*> not_parameters_;
  std::vector<std::unique_ptr<OptionList>> option_lists_;
};

// True when stderr is a terminal: long work shows progress only then.
bool stderr_is_terminal();

}  // namespace tg
