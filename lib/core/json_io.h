#pragma once
// Versioned JSON documents (`"format"`, `"version"`) with typed access whose
// errors name the file and the JSON pointer of the missing or mistyped field.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tg {

using Json = nlohmann::json;

// A read-only view of one JSON value inside a document, carrying where it
// came from ("scene.json") and its pointer ("/object/position") for messages.
class JsonView {
 public:
  JsonView(const Json& value, std::string source, std::string pointer);

  const Json& json() const { return *value_; }
  const std::string& source() const { return source_; }
  const std::string& pointer() const { return pointer_; }

  bool has(const std::string& key) const;
  // Member `key` of an object; InputError "file: missing field /a/key".
  JsonView at(const std::string& key) const;
  std::optional<JsonView> find(const std::string& key) const;
  // Elements of an array; InputError when this is not an array.
  std::vector<JsonView> elements() const;

  double number() const;             // finite number
  long long integer() const;         // whole number
  bool boolean() const;
  std::string string() const;
  Eigen::Vector3d vector3() const;   // [x, y, z]
  std::vector<double> numbers() const;
  bool is_null() const { return value_->is_null(); }

  // Member `key` converted, or `fallback` when the key is absent.
  double number_or(const std::string& key, double fallback) const;
  long long integer_or(const std::string& key, long long fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  Eigen::Vector3d vector3_or(const std::string& key, const Eigen::Vector3d& fallback) const;

  // InputError "file: /pointer: what".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  const Json* value_;
  std::string source_;
  std::string pointer_;
};

// A parsed document that owns its JSON.
class JsonDocument {
 public:
  // Parses `path` ("-" = stdin); InputError "<file>: line L column C: ..." on
  // syntax errors, on nesting deeper than 256 levels, on a `format` other than
  // expected_format, or on a `version` that is not a whole number in
  // 1..max_version. The document's root must be an object.
  static JsonDocument read(const std::string& path, const std::string& expected_format, int max_version);
  static JsonDocument parse(const std::string& text, const std::string& source,
                            const std::string& expected_format, int max_version);
  // Plain JSON without the format/version check (e.g. --params files).
  static JsonDocument parse_plain(const std::string& text, const std::string& source);

  JsonView root() const { return JsonView(json_, source_, ""); }
  int version() const { return version_; }
  const Json& json() const { return json_; }

 private:
  Json json_;
  std::string source_;
  int version_ = 0;
};

// Starts a document {"format": ..., "version": ...}.
Json make_document(const std::string& format, int version);
// Pretty-printed with two-space indent and a final newline. nlohmann::json
// keeps object keys sorted (not in insertion order), and numbers are printed
// in the shortest form that reads back exactly, so the same document always
// gives the same bytes. Non-finite numbers become null; invalid UTF-8 in
// strings is replaced by U+FFFD.
std::string format_json(const Json& document);
// format_json + write_file_atomically.
void write_json(const std::string& path, const Json& document);

Json to_json(const Eigen::Vector3d& v);

}  // namespace tg
