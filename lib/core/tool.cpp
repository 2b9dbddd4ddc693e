#include "core/tool.h"

#include <unistd.h>

#include <csignal>
#include <cstring>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <iterator>
#include <memory>

#include "core/error.h"
#include "core/option_list.h"
#include "core/text.h"

#ifndef TOUCHGRASP_VERSION_STRING
#error "TOUCHGRASP_VERSION_STRING must be defined by the build (lib/core/CMakeLists.txt)"
#endif

namespace tg {

namespace {

bool contains(const std::vector<const CLI::Option*>& options, const CLI::Option* option) {
  return std::find(options.begin(), options.end(), option) != options.end();
}

// The text of one option value as the JSON value it stands for, by the
// option's CLI11 type name (FLOAT, INT, UINT, TEXT, BOOLEAN); for other type
// names (enums, custom ones) whole numbers, finite numbers and true/false
// are recognised and anything else stays a string.
Json value_to_json(const std::string& text, const std::string& type_name) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (type_name == "TEXT") return text;
  const bool any_type = type_name != "FLOAT" && type_name != "INT" && type_name != "UINT" && type_name != "BOOLEAN";
  if (type_name == "INT" || type_name == "UINT" || any_type) {
    long long integer = 0;
    auto [integer_end, integer_error] = std::from_chars(begin, end, integer);
    if (integer_error == std::errc() && integer_end == end) return integer;
    std::uint64_t unsigned_integer = 0;
    auto [unsigned_end, unsigned_error] = std::from_chars(begin, end, unsigned_integer);
    if (unsigned_error == std::errc() && unsigned_end == end) return unsigned_integer;
  }
  if (type_name == "FLOAT" || any_type) {
    double number = 0.0;
    auto [number_end, number_error] = std::from_chars(begin, end, number);
    if (number_error == std::errc() && number_end == end && std::isfinite(number)) return number;
  }
  if (type_name == "BOOLEAN" || any_type) {
    if (text == "true" || text == "1") return true;
    if (text == "false" || text == "0") return false;
  }
  return text;
}

// A flag's recorded text: "true"/"1" (or a count) when set.
bool flag_value(const std::string& text) {
  if (text == "true" || text == "on" || text == "yes") return true;
  long long count = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), count);
  return error == std::errc() && end == text.data() + text.size() && count > 0;
}

// CLI11 prints vector defaults as "[a,b,c]".
std::vector<std::string> split_default(const std::string& text) {
  if (text.size() < 2 || text.front() != '[' || text.back() != ']') return {text};
  return split_list(text.substr(1, text.size() - 2));
}

Json options_as_json(const CLI::App& app, const std::vector<const CLI::Option*>& excluded) {
  Json options = Json::object();
  for (const CLI::Option* option : app.get_options()) {
    if (contains(excluded, option) || option->get_lnames().empty()) continue;
    const std::string& name = option->get_lnames().front();
    const bool given = option->count() > 0;
    if (option->get_items_expected_max() == 0) {
      if (given) {
        bool value = false;
        const auto& results = option->results();
        value = !results.empty() && flag_value(results.back());
        options[name] = value;
      } else {
        options[name] = flag_value(option->get_default_str());
      }
      continue;
    }
    std::vector<std::string> values;
    if (given) {
      values = option->results();
    } else if (!option->get_default_str().empty()) {
      values = split_default(option->get_default_str());
    } else {
      continue;
    }
    const std::string type_name = option->get_type_name();
    if (values.size() == 1 && option->get_expected_max() <= 1) {
      options[name] = value_to_json(values.front(), type_name);
    } else {
      Json array = Json::array();
      for (const std::string& value : values) array.push_back(value_to_json(value, type_name));
      options[name] = array;
    }
  }
  return options;
}

// --params FILE: a JSON object {"long-option-name": value}. Values are strings,
// numbers, booleans or arrays of those (several values of one option).
// Unknown keys and non-parameter options (inputs, output) are errors naming
// the file and the key; the key itself cannot be checked by CLI11 alone
// because it does not know the file name here.
class JsonParamsConfig : public CLI::Config {
 public:
  JsonParamsConfig(const CLI::App& app, const std::vector<const CLI::Option*>& not_parameters)
      : app_(app), not_parameters_(not_parameters) {}

  std::string to_config(const CLI::App* app, bool, bool, std::string) const override {
    return format_json(options_as_json(*app, not_parameters_));
  }

  std::vector<CLI::ConfigItem> from_config(std::istream& input) const override {
    const std::string source = params_file_name();
    const std::string text((std::istreambuf_iterator<char>(input)), std::istreambuf_iterator<char>());
    const JsonDocument document = JsonDocument::parse_plain(text, source);
    const JsonView root = document.root();
    if (!root.json().is_object()) root.fail("expected a JSON object of parameter values");
    std::vector<CLI::ConfigItem> items;
    for (const auto& [key, value] : root.json().items()) {
      const CLI::Option* option = app_.get_option_no_throw("--" + key);
      if (option == nullptr || contains(not_parameters_, option)) {
        throw InputError(source + ": unknown parameter \"" + key + "\" (keys are long option names without dashes)");
      }
      const JsonView view = root.at(key);
      CLI::ConfigItem item;
      item.name = key;
      if (value.is_array()) {
        for (const JsonView& element : view.elements()) item.inputs.push_back(scalar_text(element));
      } else {
        item.inputs.push_back(scalar_text(view));
      }
      items.push_back(std::move(item));
    }
    return items;
  }

 private:
  std::string params_file_name() const {
    const CLI::Option* params = app_.get_config_ptr();
    if (params == nullptr || params->results().empty()) return "--params";
    if (params->results().size() > 1) throw InputError("--params: give one parameter file");
    return params->results().front();
  }

  static std::string scalar_text(const JsonView& value) {
    const Json& json = value.json();
    if (json.is_string()) return json.get<std::string>();
    if (json.is_boolean()) return json.get<bool>() ? "true" : "false";
    if (json.is_number()) return json.dump();
    value.fail("expected a string, number or boolean (or an array of them)");
  }

  const CLI::App& app_;
  const std::vector<const CLI::Option*>& not_parameters_;
};

// SIGINT / SIGTERM: one line on stderr, then exit 128 + signal. Outputs are
// written atomically (temp file + rename) and only at the end, so a run
// stopped early leaves the previous outputs untouched. The message lives in
// a fixed buffer because a signal handler may call only async-signal-safe
// functions; it is filled once, before the handlers are installed.
char interrupt_message[160];
std::size_t interrupt_message_length = 0;

extern "C" void on_interrupt(int signal_number) {
  const ssize_t written = ::write(STDERR_FILENO, interrupt_message, interrupt_message_length);
  static_cast<void>(written);
  ::_exit(128 + signal_number);
}

void install_interrupt_handlers(const std::string& tool_name) {
  const std::string message = tool_name + ": error: interrupted; outputs not yet complete are not written\n";
  interrupt_message_length = std::min(message.size(), sizeof(interrupt_message));
  std::memcpy(interrupt_message, message.data(), interrupt_message_length);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

std::string one_line(std::string message) {
  std::replace(message.begin(), message.end(), '\n', ' ');
  while (!message.empty() && message.back() == ' ') message.pop_back();
  return message;
}

}  // namespace

Tool::Tool(std::string name, std::string description)
    : name_(std::move(name)), app_(std::move(description), name_) {
  // Every option added later shows its default in --help and resolved_options().
  app_.option_defaults()->always_capture_default();
  const CLI::Option* version =
      app_.set_version_flag("--version", name_ + " touchgrasp " + std::string(TOUCHGRASP_VERSION_STRING));
  CLI::Option* params = app_.set_config(
      "--params", "", "JSON file of parameter values {\"option-name\": value}; options given on the command line override it");
  params->type_name("FILE");
  app_.config_formatter(std::make_shared<JsonParamsConfig>(app_, not_parameters_));
  app_.allow_config_extras(CLI::config_extras_mode::error);
  not_parameters_ = {app_.get_help_ptr(), version, params};
}

Tool::~Tool() = default;

OptionList& Tool::add_options(const std::string& owner, const std::function<void(OptionList&)>& declare) {
  option_lists_.push_back(std::make_unique<OptionList>(owner));
  OptionList& list = *option_lists_.back();
  declare(list);
  list.add_to(*this);
  return list;
}

CLI::Option* Tool::add_input(std::string& path, const std::string& name, const std::string& help) {
  CLI::Option* option = app_.add_option(name, path, help + " ('-' for stdin)")->required();
  not_parameters_.push_back(option);
  return option;
}

CLI::Option* Tool::add_output(std::string& path, const std::string& help) {
  CLI::Option* option = app_.add_option("-o,--output", path, help)->required()->type_name("FILE");
  not_parameters_.push_back(option);
  return option;
}

CLI::Option* Tool::add_seed(std::uint64_t& seed) {
  seed = 1;
  return app_.add_option("--seed", seed, "seed of the random engine (same inputs and seed, same output)");
}

int Tool::run(int argc, char** argv, const std::function<int()>& work) {
  const auto report = [this](const std::string& message) {
    std::fflush(stdout);
    std::fprintf(stderr, "%s: error: %s\n", name_.c_str(), one_line(message).c_str());
    std::fflush(stderr);
  };
  install_interrupt_handlers(name_);
  try {
    try {
      app_.parse(argc, argv);
    } catch (const CLI::Success& success) {
      // --help and --version: their text on stdout, exit 0.
      return app_.exit(success, std::cout, std::cerr);
    }
    for (const auto& list : option_lists_) list->check();
    return work();
  } catch (const CLI::ParseError& e) {
    // A bad value may have come from the parameter file: name it, so the
    // message points at the file to fix.
    const CLI::Option* params = app_.get_config_ptr();
    std::string origin;
    if (params != nullptr && params->count() == 1) {
      origin = " (values come from the command line and from --params " + params->results().front() + ")";
    }
    report(std::string(e.what()) + origin + " (see --help)");
    return 2;
  } catch (const InputError& e) {
    report(e.what());
    return 2;
  } catch (const WorkError& e) {
    report(e.what());
    return 1;
  } catch (const std::exception& e) {
    report(std::string("internal error: ") + e.what());
    return 1;
  } catch (...) {
    report("internal error: unknown exception");
    return 1;
  }
}

CLI::Option* Tool::not_a_parameter(CLI::Option* option) {
  not_parameters_.push_back(option);
  return option;
}

Json Tool::resolved_options() const { return options_as_json(app_, not_parameters_); }

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

}  // namespace tg
