#include "core/json_io.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/file_io.h"

namespace tg {

namespace {

constexpr int kMaxJsonDepth = 256;

// "line L column C" of the byte at 0-based offset `offset` (columns count bytes, from 1).
std::string line_column(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return "line " + std::to_string(line) + " column " + std::to_string(offset - line_start + 1);
}

// Refuses nesting deeper than kMaxJsonDepth before nlohmann builds anything,
// naming where the limit was crossed. Brackets inside strings do not count.
void check_depth(const std::string& text, const std::string& source) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        throw InputError(source + ": " + line_column(text, i) + ": JSON nested deeper than " +
                         std::to_string(kMaxJsonDepth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

Json parse_json_text(const std::string& text, const std::string& source) {
  check_depth(text, source);
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // nlohmann's text is "[json.exception.parse_error.101] parse error at
    // line 1, column 5: <what>"; keep <what>, put our position in front.
    std::string what = e.what();
    const std::size_t colon = what.find(": ", what.find("parse error"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    // e.byte is the 1-based position of the last byte read.
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    throw InputError(source + ": " + line_column(text, offset) + ": invalid JSON: " + what);
  } catch (const Json::exception& e) {
    // Everything else nlohmann throws while parsing is still bad input, e.g.
    // out_of_range.406 for a number beyond a double ("1e999").
    std::string what = e.what();
    const std::size_t bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    throw InputError(source + ": invalid JSON: " + what);
  }
}

// JSON pointer escaping (RFC 6901) of one reference token.
std::string escape_pointer_token(const std::string& key) {
  std::string escaped;
  for (const char c : key) {
    if (c == '~') {
      escaped += "~0";
    } else if (c == '/') {
      escaped += "~1";
    } else {
      escaped += c;
    }
  }
  return escaped;
}

std::string type_name(const Json& value) { return value.type_name(); }

}  // namespace

JsonView::JsonView(const Json& value, std::string source, std::string pointer)
    : value_(&value), source_(std::move(source)), pointer_(std::move(pointer)) {}

void JsonView::fail(const std::string& what) const {
  throw InputError(source_ + ": " + (pointer_.empty() ? std::string("/") : pointer_) + ": " + what);
}

bool JsonView::has(const std::string& key) const { return value_->is_object() && value_->contains(key); }

JsonView JsonView::at(const std::string& key) const {
  if (!value_->is_object()) fail("expected an object, found " + type_name(*value_));
  const auto it = value_->find(key);
  const std::string pointer = pointer_ + "/" + escape_pointer_token(key);
  if (it == value_->end()) throw InputError(source_ + ": missing field " + pointer);
  return JsonView(*it, source_, pointer);
}

std::optional<JsonView> JsonView::find(const std::string& key) const {
  if (!value_->is_object()) fail("expected an object, found " + type_name(*value_));
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonView(*it, source_, pointer_ + "/" + escape_pointer_token(key));
}

std::vector<JsonView> JsonView::elements() const {
  if (!value_->is_array()) fail("expected an array, found " + type_name(*value_));
  std::vector<JsonView> views;
  views.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i) {
    views.emplace_back((*value_)[i], source_, pointer_ + "/" + std::to_string(i));
  }
  return views;
}

double JsonView::number() const {
  if (!value_->is_number()) fail("expected a number, found " + type_name(*value_));
  const double x = value_->get<double>();
  if (!std::isfinite(x)) fail("expected a finite number");
  return x;
}

long long JsonView::integer() const {
  if (value_->is_number_unsigned()) {
    const auto u = value_->get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<long long>::max())) fail("integer out of range");
    return static_cast<long long>(u);
  }
  if (value_->is_number_integer()) return value_->get<long long>();
  if (value_->is_number_float()) {
    // 3.0 is a whole number too (some writers print every number as a float).
    const double x = value_->get<double>();
    if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 9.0e15) return static_cast<long long>(x);
    fail("expected a whole number, found " + value_->dump());
  }
  fail("expected a whole number, found " + type_name(*value_));
}

bool JsonView::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, found " + type_name(*value_));
  return value_->get<bool>();
}

std::string JsonView::string() const {
  if (!value_->is_string()) fail("expected a string, found " + type_name(*value_));
  return value_->get<std::string>();
}

Eigen::Vector3d JsonView::vector3() const {
  if (!value_->is_array() || value_->size() != 3) fail("expected [x, y, z]");
  Eigen::Vector3d v;
  const auto items = elements();
  for (int i = 0; i < 3; ++i) v[i] = items[i].number();
  return v;
}

std::vector<double> JsonView::numbers() const {
  std::vector<double> values;
  for (const JsonView& item : elements()) values.push_back(item.number());
  return values;
}

double JsonView::number_or(const std::string& key, double fallback) const {
  const auto member = find(key);
  return member ? member->number() : fallback;
}

long long JsonView::integer_or(const std::string& key, long long fallback) const {
  const auto member = find(key);
  return member ? member->integer() : fallback;
}

bool JsonView::boolean_or(const std::string& key, bool fallback) const {
  const auto member = find(key);
  return member ? member->boolean() : fallback;
}

std::string JsonView::string_or(const std::string& key, const std::string& fallback) const {
  const auto member = find(key);
  return member ? member->string() : fallback;
}

Eigen::Vector3d JsonView::vector3_or(const std::string& key, const Eigen::Vector3d& fallback) const {
  const auto member = find(key);
  return member ? member->vector3() : fallback;
}

JsonDocument JsonDocument::read(const std::string& path, const std::string& expected_format, int max_version) {
  return parse(read_file(path), input_name(path), expected_format, max_version);
}

JsonDocument JsonDocument::parse(const std::string& text, const std::string& source,
                                 const std::string& expected_format, int max_version) {
  JsonDocument document = parse_plain(text, source);
  const JsonView root = document.root();
  if (!root.json().is_object()) root.fail("expected a JSON object (a \"" + expected_format + "\" document)");
  if (!root.has("format")) {
    throw InputError(source + ": missing field /format (expected a \"" + expected_format + "\" document)");
  }
  const std::string format = root.at("format").string();
  if (format != expected_format) {
    root.at("format").fail("expected format \"" + expected_format + "\", found \"" + format + "\"");
  }
  const JsonView version = root.at("version");
  const long long v = version.integer();
  if (v < 1) version.fail("expected a version >= 1, found " + std::to_string(v));
  if (v > max_version) {
    version.fail("\"" + format + "\" version " + std::to_string(v) + " is newer than this build reads (up to " +
                 std::to_string(max_version) + ")");
  }
  document.version_ = static_cast<int>(v);
  return document;
}

JsonDocument JsonDocument::parse_plain(const std::string& text, const std::string& source) {
  JsonDocument document;
  document.json_ = parse_json_text(text, source);
  document.source_ = source;
  return document;
}

Json make_document(const std::string& format, int version) {
  Json document = Json::object();
  document["format"] = format;
  document["version"] = version;
  return document;
}

std::string format_json(const Json& document) {
  // Invalid UTF-8 (e.g. from a file name) is replaced rather than aborting a finished run.
  return document.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

void write_json(const std::string& path, const Json& document) { write_file_atomically(path, format_json(document)); }

Json to_json(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

}  // namespace tg
