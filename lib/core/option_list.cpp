#include "core/option_list.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/error.h"
#include "core/tool.h"

namespace tg {

// What OptionList needs of one field, whatever its type.
struct OptionEntry::Field {
  // Adds the option to the app (name, description and form as declared).
  std::function<CLI::Option*(CLI::App&, const std::string&, const std::string&, Form)> add_to;
  std::function<Json()> to_json;
  // Sets the field from a JSON value; false when the value has the wrong type.
  std::function<bool(const Json&)> from_json;
  // The value as a number for the numeric checks (text fields: none).
  std::function<double()> number;
  // The value as messages print it.
  std::function<std::string()> text;
};

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// "--count" of "-n,--count".
std::string long_name(const std::string& cli_name) {
  const std::size_t comma = cli_name.rfind(',');
  return comma == std::string::npos ? cli_name : cli_name.substr(comma + 1);
}

template <class T>
std::shared_ptr<OptionEntry::Field> make_field(T& field) {
  auto made = std::make_shared<OptionEntry::Field>();
  made->to_json = [&field] { return Json(field); };
  if constexpr (std::is_same_v<T, bool>) {
    made->from_json = [&field](const Json& value) {
      if (!value.is_boolean()) return false;
      field = value.get<bool>();
      return true;
    };
    made->text = [&field] { return std::string(field ? "true" : "false"); };
  } else if constexpr (std::is_same_v<T, std::string>) {
    made->from_json = [&field](const Json& value) {
      if (!value.is_string()) return false;
      field = value.get<std::string>();
      return true;
    };
    made->text = [&field] { return field; };
  } else {
    made->from_json = [&field](const Json& value) {
      if (!value.is_number() || (std::is_integral_v<T> && !value.is_number_integer())) return false;
      field = value.get<T>();
      return true;
    };
    made->number = [&field] { return static_cast<double>(field); };
    if constexpr (std::is_integral_v<T>) {
      made->text = [&field] { return std::to_string(field); };
    } else {
      made->text = [&field] { return number_text(field); };
    }
  }
  made->add_to = [&field](CLI::App& app, const std::string& name, const std::string& description,
                          OptionEntry::Form form) -> CLI::Option* {
    if constexpr (std::is_same_v<T, bool>) {
      if (form == OptionEntry::Form::flag) {
        // A flag set in a --params file is turned off only as --NAME=false
        // (a separate "false" would be read as a positional argument).
        return app.add_flag(name, field, description + " (a flag; " + long_name(name) + "=false turns it off)");
      }
      if (form == OptionEntry::Form::negated_flag) {
        // Recorded like a plain flag (false unless given); sets the field to false.
        return app.add_flag_function(
            name, [&field](std::int64_t count) { if (count > 0) field = false; }, description);
      }
    }
    TG_DEMAND(form == OptionEntry::Form::value);
    return app.add_option(name, field, description);
  };
  return made;
}

// "option --steps" or "explorer options: steps".
std::string subject(const std::string& owner, const OptionEntry& entry) {
  if (!entry.cli_name().empty()) return "option " + long_name(entry.cli_name()) + ":";
  return owner + ": " + entry.key_path();
}

}  // namespace

std::string key_of_option(const std::string& cli_name) {
  std::string key = long_name(cli_name);
  TG_DEMAND(key.size() > 2 && key.compare(0, 2, "--") == 0);  // a long option names the key
  key.erase(0, 2);
  std::replace(key.begin(), key.end(), '-', '_');
  return key;
}

OptionEntry::OptionEntry(std::string cli_name, std::string key, std::string key_path, std::string description,
                         std::shared_ptr<Field> field)
    : cli_name_(std::move(cli_name)),
      key_(std::move(key)),
      key_path_(std::move(key_path)),
      description_(std::move(description)),
      field_(std::move(field)) {}

OptionEntry& OptionEntry::add_number_check(std::function<bool(double)> ok, std::string what) {
  TG_DEMAND(field_->number);  // a numeric check of a text or bool option
  checks_.push_back(Check{[ok = std::move(ok)](double value) { return std::isfinite(value) && ok(value); }, {},
                          std::move(what)});
  return *this;
}

OptionEntry& OptionEntry::positive() {
  return add_number_check([](double value) { return value > 0.0; }, "> 0");
}
OptionEntry& OptionEntry::non_negative() {
  return add_number_check([](double value) { return value >= 0.0; }, ">= 0");
}
OptionEntry& OptionEntry::finite() {
  return add_number_check([](double) { return true; }, "finite");
}
OptionEntry& OptionEntry::at_least(double low) {
  return add_number_check([low](double value) { return value >= low; }, ">= " + number_text(low));
}
OptionEntry& OptionEntry::greater_than(double low) {
  return add_number_check([low](double value) { return value > low; }, "> " + number_text(low));
}
OptionEntry& OptionEntry::range(double low, double high, bool low_open, bool high_open) {
  const std::string what = std::string("in ") + (low_open ? "(" : "[") + number_text(low) + ", " +
                           number_text(high) + (high_open ? ")" : "]");
  return add_number_check(
      [=](double value) {
        return (low_open ? value > low : value >= low) && (high_open ? value < high : value <= high);
      },
      what);
}
OptionEntry& OptionEntry::require(std::function<bool(double)> ok, std::string what) {
  return add_number_check(std::move(ok), std::move(what));
}

OptionEntry& OptionEntry::one_of(std::vector<std::string> names) {
  TG_DEMAND(!field_->number);  // a text option
  const std::string what = "one of " + joined(names);
  checks_.push_back(Check{{},
                          [names = std::move(names)](const std::string& text) {
                            return std::find(names.begin(), names.end(), text) != names.end();
                          },
                          what});
  return *this;
}

OptionEntry& OptionEntry::flag() {
  form_ = Form::flag;
  return *this;
}
OptionEntry& OptionEntry::negated_flag() {
  form_ = Form::negated_flag;
  return *this;
}
OptionEntry& OptionEntry::type_name(std::string name) {
  type_name_ = std::move(name);
  return *this;
}
OptionEntry& OptionEntry::not_serialised() {
  serialised_ = false;
  return *this;
}

OptionList::OptionList(std::string owner) : owner_(std::move(owner)) {}
OptionList::~OptionList() = default;

OptionEntry& OptionList::add_field(const std::string& cli_name, const std::string& key,
                                   std::shared_ptr<OptionEntry::Field> field, std::string description) {
  entries_.push_back(std::unique_ptr<OptionEntry>(
      new OptionEntry(cli_name, key, prefix_ + key, std::move(description), std::move(field))));
  return *entries_.back();
}

template <class T>
OptionEntry& OptionList::add(const std::string& cli_name, const std::string& key, T& field, std::string description) {
  return add_field(cli_name, key, make_field(field), std::move(description));
}
template OptionEntry& OptionList::add(const std::string&, const std::string&, double&, std::string);
template OptionEntry& OptionList::add(const std::string&, const std::string&, int&, std::string);
template OptionEntry& OptionList::add(const std::string&, const std::string&, long&, std::string);
template OptionEntry& OptionList::add(const std::string&, const std::string&, unsigned&, std::string);
template OptionEntry& OptionList::add(const std::string&, const std::string&, unsigned long&, std::string);
template OptionEntry& OptionList::add(const std::string&, const std::string&, bool&, std::string);
template OptionEntry& OptionList::add(const std::string&, const std::string&, std::string&, std::string);

OptionEntry& OptionList::add_named(const std::string& cli_name, const std::string& key,
                                   std::function<std::string()> get, std::function<bool(const std::string&)> set,
                                   std::vector<std::string> names, std::string description) {
  auto field = std::make_shared<OptionEntry::Field>();
  field->to_json = [get] { return Json(get()); };
  field->from_json = [set](const Json& value) { return value.is_string() && set(value.get<std::string>()); };
  field->text = get;
  const std::string expected = joined(names);
  field->add_to = [get, set, expected](CLI::App& app, const std::string& name, const std::string& description,
                                       OptionEntry::Form form) -> CLI::Option* {
    TG_DEMAND(form == OptionEntry::Form::value);
    const std::string shown = long_name(name);
    CLI::Option* option = app.add_option_function<std::string>(
        name,
        [set, shown, expected](const std::string& text) {
          if (!set(text)) throw InputError("option " + shown + ": must be one of " + expected + ", got " + text);
        },
        description);
    return option->default_str(get());
  };
  return add_field(cli_name, key, std::move(field), std::move(description));
}

OptionList& OptionList::group(const std::string& key) {
  auto list = std::make_unique<OptionList>(owner_);
  list->prefix_ = prefix_ + key + ".";
  groups_.emplace_back(key, std::move(list));
  return *groups_.back().second;
}

template <class Visit>
void OptionList::for_each(const Visit& visit) const {
  for (const auto& entry : entries_) visit(*entry);
  for (const auto& [key, list] : groups_) list->for_each(visit);
}

void OptionList::add_to(Tool& tool) {
  for (const auto& entry : entries_) {
    if (entry->cli_name_.empty()) continue;
    CLI::Option* option =
        entry->field_->add_to(tool.app(), entry->cli_name_, entry->description_, entry->form_);
    if (!entry->type_name_.empty()) option->type_name(entry->type_name_);
    entry->registered_ = option;
  }
  for (auto& [key, list] : groups_) list->add_to(tool);
}

void OptionList::check() const {
  for_each([this](const OptionEntry& entry) {
    for (const OptionEntry::Check& check : entry.checks_) {
      const bool ok = check.ok_number ? check.ok_number(entry.field_->number()) : check.ok_text(entry.field_->text());
      if (!ok) {
        throw InputError(subject(owner_, entry) + " must be " + check.what + ", got " + entry.field_->text());
      }
    }
  });
}

Json OptionList::to_json() const {
  Json json = Json::object();
  for (const auto& entry : entries_) {
    if (entry->serialised_) json[entry->key_] = entry->field_->to_json();
  }
  for (const auto& [key, list] : groups_) json[key] = list->to_json();
  return json;
}

const OptionEntry* OptionList::find(const std::string& key_path) const {
  const OptionEntry* found = nullptr;
  for_each([&](const OptionEntry& entry) {
    if (found == nullptr && entry.key_path_ == key_path) found = &entry;
  });
  return found;
}

bool OptionList::given(const std::string& key_path) const {
  const OptionEntry* entry = find(key_path);
  return entry != nullptr && entry->registered_ != nullptr && entry->registered_->count() > 0;
}

std::vector<std::string> OptionList::apply_preset(const Json& values,
                                                  const std::function<bool(const std::string&)>& given) {
  std::vector<std::string> set;
  for (const auto& [key_path, value] : values.items()) {
    const OptionEntry* entry = find(key_path);
    if (entry == nullptr) throw InputError(owner_ + ": preset: unknown option " + key_path);
    if (given ? given(key_path) : this->given(key_path)) continue;
    if (!entry->field_->from_json(value)) {
      throw InputError(owner_ + ": preset: " + key_path + ": unexpected value " + value.dump());
    }
    set.push_back(key_path);
  }
  return set;
}

void OptionList::record_values(Json& tool_options, const std::vector<std::string>& key_paths) const {
  for (const std::string& key_path : key_paths) {
    const OptionEntry* entry = find(key_path);
    if (entry == nullptr || entry->registered_ == nullptr) continue;
    tool_options[entry->registered_->get_lnames().front()] = entry->field_->to_json();
  }
}

OptionList& add_option_list(Tool& tool, const std::string& owner, const std::function<void(OptionList&)>& declare) {
  return tool.add_options(owner, declare);
}

}  // namespace tg
