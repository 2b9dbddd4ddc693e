#pragma once
// One declaration per option (after COLMAP's OptionManager): an OptionList
// holds, for each field of an options struct, its command-line name, its
// JSON key, its description and its checks, and from that one list
//   - registers the options with a tool (add_to: CLI11, --help, --params),
//   - checks them (check: InputError "option --max-attempts: must be >= 1, got 0"),
//   - serialises them (to_json: the key/value blocks recorded in outputs),
//   - tells which were given on the command line or in --params (given),
//   - and applies a preset to the options that were not (apply_preset).
//
// A list refers to the fields of one live options object (it holds their
// addresses), so it must not outlive that object. A module declares the
// list of its options struct once, beside the struct:
//
//   void declare_options(OptionList& list, PlannerOptions& o) {
//     list.add("--planner", o.planner, "OMPL planner").one_of(planner_names());  // key "planner"
//     list.add("--plan-time", "time_limit", o.time_limit, "planning time bound (s)").range(0.0, 3600.0, true);
//     list.add("", "range", o.range, "extension length").non_negative();   // not on the command line
//   }
//   void PlannerOptions::check() const { check_declared(*this, "planner options"); }
//   Json PlannerOptions::to_json() const { return declared_to_json(*this); }
//
// and nests the lists of its members under their JSON key (group). A tool
// registers a struct's options with add_declared(tool, options, owner)
// (Tool::add_options), and Tool::run checks them before the work. An empty
// command-line name keeps a field off the command line (it is still checked
// and serialised); not_serialised() keeps it out of to_json. CLI11 stays in
// option_list.cpp: this header is included by the library's options headers.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/json_io.h"

namespace CLI {
class Option;
}

namespace tg {

class Tool;

// "--max-attempts" (or "-m,--max-attempts"): "max_attempts".
std::string key_of_option(const std::string& cli_name);

// One declared option. The check methods add a check (all of them run in
// OptionList::check, in declaration order); the others say how it is put on
// the command line.
class OptionEntry {
 public:
  // Numeric checks; every one of them also requires a finite value.
  OptionEntry& positive();                          // > 0
  OptionEntry& non_negative();                      // >= 0
  OptionEntry& finite();
  OptionEntry& at_least(double low);                // >= low
  OptionEntry& greater_than(double low);            // > low
  // In [low, high]; an open end excludes it: (low, high], [low, high), (low, high).
  OptionEntry& range(double low, double high, bool low_open = false, bool high_open = false);
  // Any other rule: ok(value) must hold, else "must be <what>".
  OptionEntry& require(std::function<bool(double)> ok, std::string what);
  // A text option: one of these names.
  OptionEntry& one_of(std::vector<std::string> names);

  // A bool option given without a value (--fallback) instead of
  // --plan-approach true/false.
  OptionEntry& flag();
  // A bool option given as a flag that sets the field to false
  // (--no-gap-sources for gap_sources); recorded by the tool as the flag.
  OptionEntry& negated_flag();
  // The value's name in --help (e.g. "FILE").
  OptionEntry& type_name(std::string name);
  // Left out of to_json (still checked, and on the command line if named).
  OptionEntry& not_serialised();

  const std::string& cli_name() const { return cli_name_; }
  // The key path from the root list, e.g. "planner.time_limit".
  const std::string& key_path() const { return key_path_; }

  // The type-erased field and the option's form (option_list.cpp).
  struct Field;
  enum class Form { value, flag, negated_flag };

 private:
  friend class OptionList;
  struct Check {
    std::function<bool(double)> ok_number;
    std::function<bool(const std::string&)> ok_text;
    std::string what;
  };

  OptionEntry(std::string cli_name, std::string key, std::string key_path, std::string description,
              std::shared_ptr<Field> field);
  OptionEntry& add_number_check(std::function<bool(double)> ok, std::string what);

  std::string cli_name_;     // "--max-attempts"; empty: not on the command line
  std::string key_;          // JSON key in its list
  bool serialised_ = true;
  std::string key_path_;
  std::string description_;
  std::string type_name_;
  Form form_ = Form::value;
  std::shared_ptr<Field> field_;
  std::vector<Check> checks_;
  const CLI::Option* registered_ = nullptr;  // set by OptionList::add_to
};

class OptionList {
 public:
  // `owner` names the options in messages about fields without a
  // command-line name ("ik options: restarts must be >= 0, got -1").
  explicit OptionList(std::string owner);
  OptionList(const OptionList&) = delete;
  OptionList& operator=(const OptionList&) = delete;
  OptionList(OptionList&&) = default;
  OptionList& operator=(OptionList&&) = default;
  ~OptionList();

  // Declares one field. `cli_name` is the long option ("--plan-time", or
  // "-n,--count"); empty keeps it off the command line. The field is a
  // double, int, long, unsigned, unsigned long, bool or std::string (the
  // types option_list.cpp instantiates this for).
  template <class T>
  OptionEntry& add(const std::string& cli_name, const std::string& key, T& field, std::string description);
  // The same with the JSON key spelled as the long option without its
  // dashes, '-' as '_' ("--max-attempts": "max_attempts").
  template <class T>
  OptionEntry& add(const std::string& cli_name, T& field, std::string description) {
    return add(cli_name, key_of_option(cli_name), field, std::move(description));
  }
  // An enum field, given and recorded by its name.
  template <class Enum>
  OptionEntry& add_choice(const std::string& cli_name, const std::string& key, Enum& field,
                          const std::vector<std::pair<std::string, Enum>>& names, std::string description) {
    std::vector<std::string> texts;
    for (const auto& entry : names) texts.push_back(entry.first);
    return add_named(
        cli_name, key,
        [&field, names] {
          for (const auto& [name, value] : names) {
            if (value == field) return name;
          }
          return std::string();
        },
        [&field, names](const std::string& text) {
          for (const auto& [name, value] : names) {
            if (name == text) {
              field = value;
              return true;
            }
          }
          return false;
        },
        std::move(texts), std::move(description));
  }

  // The list of a nested options struct, serialised under `key` (which also
  // prefixes its key paths). Declare its fields into the returned list.
  OptionList& group(const std::string& key);

  // Registers every option with a command-line name with the tool, in
  // declaration order; its current value is the default --help shows.
  void add_to(Tool& tool);
  // Throws InputError for the first failing check (in declaration order).
  void check() const;
  // Every field with a key (nested groups as objects).
  Json to_json() const;

  // True when the option of this key path was given on the command line or
  // in --params (after parsing; false before add_to or for a field off the
  // command line).
  bool given(const std::string& key_path) const;
  // The entry of a key path (nullptr when none).
  const OptionEntry* find(const std::string& key_path) const;

  // Sets each field of `values` ({"key path": value}) that was not given
  // (given(key) false; `given` overrides that test when set) and returns
  // the key paths set. InputError for an unknown key or a mistyped value.
  std::vector<std::string> apply_preset(const Json& values,
                                        const std::function<bool(const std::string&)>& given = {});
  // The recorded tool options (Tool::resolved_options()) show the defaults
  // at registration: overwrite those of `key_paths` with the fields' values.
  void record_values(Json& tool_options, const std::vector<std::string>& key_paths) const;

 private:
  OptionEntry& add_named(const std::string& cli_name, const std::string& key, std::function<std::string()> get,
                         std::function<bool(const std::string&)> set, std::vector<std::string> names,
                         std::string description);
  OptionEntry& add_field(const std::string& cli_name, const std::string& key, std::shared_ptr<OptionEntry::Field> field,
                         std::string description);
  template <class Visit>
  void for_each(const Visit& visit) const;

  std::string owner_;
  std::string prefix_;  // key path of this list, with a trailing '.' ("" at the root)
  // Entries and groups in declaration order (a group's place is where its
  // entries go on the command line).
  std::vector<std::unique_ptr<OptionEntry>> entries_;
  std::vector<std::pair<std::string, std::unique_ptr<OptionList>>> groups_;
};

// check() and to_json() of an options struct from its one declaration,
// `void declare_options(OptionList&, Options&)` beside the struct (found by
// argument-dependent lookup). The list is made over a copy, since a list
// needs fields it may write.
template <class Options>
void check_declared(const Options& options, const std::string& owner) {
  Options copy = options;
  OptionList list(owner);
  declare_options(list, copy);
  list.check();
}

// Tool::add_options (this header does not need tool.h).
OptionList& add_option_list(Tool& tool, const std::string& owner, const std::function<void(OptionList&)>& declare);

// Declares `options` on the tool (Tool::add_options), which checks them after
// parsing; returns the list (for given()).
template <class Options>
OptionList& add_declared(Tool& tool, Options& options, const std::string& owner) {
  return add_option_list(tool, owner, [&options](OptionList& list) { declare_options(list, options); });
}

template <class Options>
Json declared_to_json(const Options& options) {
  Options copy = options;
  OptionList list("");
  declare_options(list, copy);
  return list.to_json();
}

}  // namespace tg
