#include "core/ply_io.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "core/error.h"
#include "core/file_io.h"

#ifndef TOUCHGRASP_VERSION_STRING
#error "TOUCHGRASP_VERSION_STRING must be defined by the build (lib/core/CMakeLists.txt)"
#endif

// Binary PLY values are copied with memcpy, which is only little-endian on a
// little-endian machine (every machine we build for).
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the binary PLY code assumes a little-endian host");

namespace tg {

namespace {

// ---------------------------------------------------------------- header

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<PlyType> ply_type_from_name(const std::string& name) {
  if (name == "char" || name == "int8") return PlyType::int8;
  if (name == "uchar" || name == "uint8") return PlyType::uint8;
  if (name == "short" || name == "int16") return PlyType::int16;
  if (name == "ushort" || name == "uint16") return PlyType::uint16;
  if (name == "int" || name == "int32") return PlyType::int32;
  if (name == "uint" || name == "uint32") return PlyType::uint32;
  if (name == "float" || name == "float32") return PlyType::float32;
  if (name == "double" || name == "float64") return PlyType::float64;
  return std::nullopt;
}

std::size_t ply_type_size(PlyType type) {
  switch (type) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
      return 4;
    case PlyType::float64:
      return 8;
  }
  return 8;
}

bool ply_type_is_integer(PlyType type) { return type != PlyType::float32 && type != PlyType::float64; }

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;  // the item type of a list
  bool is_list = false;
  PlyType count_type = PlyType::uint8;
  int header_line = 0;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  int header_line = 0;
};

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::ascii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;  // first byte after "end_header\n"
  int data_line = 0;            // line number of that byte (for ascii messages)
};

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::optional<std::uint64_t> parse_count(const std::string& text) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

PlyHeader parse_ply_header(const std::string& bytes, const std::string& source) {
  if (!has_ply_magic(bytes)) {
    throw InputError(source + ": header line 1: expected the magic \"ply\" (not a PLY file)");
  }
  PlyHeader header;
  bool have_format = false;
  int line_number = 0;
  std::size_t position = 0;
  const auto fail = [&](const std::string& what) {
    throw InputError(source + ": header line " + std::to_string(line_number) + ": " + what);
  };
  for (;;) {
    const std::size_t newline = bytes.find('\n', position);
    if (newline == std::string::npos) {
      throw InputError(source + ": header: no end_header line (truncated file or not a PLY file)");
    }
    std::string line = bytes.substr(position, newline - position);
    position = newline + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_number == 1) continue;  // the magic, checked above
    const std::vector<std::string> words = split_words(line);
    if (words.empty()) continue;
    const std::string& keyword = words[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (have_format) fail("a second format line");
      if (words.size() != 3 || words[2] != "1.0") {
        fail("expected \"format ascii 1.0\" or \"format binary_little_endian 1.0\"");
      }
      if (words[1] == "ascii") {
        header.encoding = PlyEncoding::ascii;
      } else if (words[1] == "binary_little_endian") {
        header.encoding = PlyEncoding::binary_little_endian;
      } else if (words[1] == "binary_big_endian") {
        fail("binary_big_endian PLY is not supported (expected ascii or binary_little_endian)");
      } else {
        fail("unknown format \"" + words[1] + "\" (expected ascii or binary_little_endian)");
      }
      have_format = true;
    } else if (keyword == "element") {
      if (!have_format) fail("element before the format line");
      if (words.size() != 3) fail("expected \"element <name> <count>\"");
      const auto count = parse_count(words[2]);
      if (!count) fail("element count \"" + words[2] + "\" is not a non-negative whole number");
      PlyElement element;
      element.name = words[1];
      element.count = *count;
      element.header_line = line_number;
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("property before any element");
      PlyProperty property;
      property.header_line = line_number;
      if (words.size() >= 2 && words[1] == "list") {
        if (words.size() != 5) fail("expected \"property list <count type> <item type> <name>\"");
        const auto count_type = ply_type_from_name(words[2]);
        const auto item_type = ply_type_from_name(words[3]);
        if (!count_type) fail("unknown property type \"" + words[2] + "\"");
        if (!item_type) fail("unknown property type \"" + words[3] + "\"");
        if (!ply_type_is_integer(*count_type)) fail("list count type must be an integer type, found " + words[2]);
        property.is_list = true;
        property.count_type = *count_type;
        property.type = *item_type;
        property.name = words[4];
      } else {
        if (words.size() != 3) fail("expected \"property <type> <name>\"");
        const auto type = ply_type_from_name(words[1]);
        if (!type) fail("unknown property type \"" + words[1] + "\"");
        property.type = *type;
        property.name = words[2];
      }
      for (const PlyProperty& other : header.elements.back().properties) {
        if (other.name == property.name) fail("duplicate property \"" + property.name + "\"");
      }
      header.elements.back().properties.push_back(std::move(property));
    } else if (keyword == "end_header") {
      if (words.size() != 1) fail("expected \"end_header\" alone on its line");
      if (!have_format) fail("end_header without a format line");
      header.data_offset = position;
      header.data_line = line_number + 1;
      return header;
    } else {
      fail("unknown header keyword \"" + keyword + "\"");
    }
  }
}

// Refuses a header whose counts the data cannot possibly hold, before
// anything is allocated for them (a lying "element vertex 1000000000000").
// A binary record is at least as long as its scalars and list counts; an
// ascii record holds one or more characters and a separator per value.
void check_counts_fit(const PlyHeader& header, std::size_t data_bytes, const std::string& source) {
  // The last ascii record may end without its newline.
  std::uint64_t remaining = data_bytes + (header.encoding == PlyEncoding::ascii ? 1 : 0);
  for (const PlyElement& element : header.elements) {
    std::uint64_t minimal_record = 0;
    for (const PlyProperty& property : element.properties) {
      if (header.encoding == PlyEncoding::ascii) {
        minimal_record += 2;
      } else {
        minimal_record += ply_type_size(property.is_list ? property.count_type : property.type);
      }
    }
    if (minimal_record == 0 || element.count == 0) continue;
    if (element.count > remaining / minimal_record) {
      throw InputError(source + ": header line " + std::to_string(element.header_line) + ": element " +
                       element.name + " claims " + std::to_string(element.count) + " records of at least " +
                       std::to_string(minimal_record) + " bytes, but only " + std::to_string(data_bytes) +
                       " bytes of data follow the header (truncated file or wrong count)");
    }
    remaining -= element.count * minimal_record;
  }
}

// ---------------------------------------------------------------- data

// Reads the values of the records in the order the header declares them.
// Ascii: one record per line (blank lines are skipped), every value of a
// record on its line, nothing else on it. Binary: packed little-endian.
class PlyDataReader {
 public:
  PlyDataReader(const std::string& bytes, const PlyHeader& header, std::string source)
      : bytes_(bytes), encoding_(header.encoding), source_(std::move(source)), position_(header.data_offset),
        line_(header.data_line - 1) {}

  void begin_record(const PlyElement& element, std::uint64_t index) {
    element_ = &element;
    index_ = index;
    record_start_ = position_;
    if (encoding_ == PlyEncoding::binary_little_endian) return;
    for (;;) {
      if (position_ >= bytes_.size()) {
        ++line_;
        fail("unexpected end of data (the header announces " + std::to_string(element.count) + " " + element.name +
             " records)");
      }
      std::size_t end = bytes_.find('\n', position_);
      if (end == std::string::npos) end = bytes_.size();
      ++line_;
      token_ = position_;
      line_end_ = end;
      position_ = std::min(end + 1, bytes_.size());
      skip_blanks();
      if (token_ < line_end_) return;
    }
  }

  // One scalar of `type`, exactly converted to double (every PLY type fits).
  double scalar(PlyType type) {
    if (encoding_ == PlyEncoding::binary_little_endian) return binary_scalar(type);
    return ascii_scalar(type);
  }

  std::uint64_t list_count(PlyType type) {
    const double count = scalar(type);
    if (count < 0) fail("negative list length " + std::to_string(static_cast<long long>(count)));
    return static_cast<std::uint64_t>(count);
  }

  void end_record() {
    if (encoding_ == PlyEncoding::binary_little_endian) return;
    skip_blanks();
    if (token_ < line_end_) {
      fail("more values on the line than the header's " + std::to_string(element_->properties.size()) +
           " properties of " + element_->name + " (unexpected \"" + next_token() + "\")");
    }
  }

  // Everything after the last record is refused: the header's counts must
  // describe the whole data (trailing whitespace in ascii is fine).
  void finish() {
    if (encoding_ == PlyEncoding::binary_little_endian) {
      if (position_ != bytes_.size()) {
        throw InputError(source_ + ": byte offset " + std::to_string(position_) + ": " +
                         std::to_string(bytes_.size() - position_) +
                         " bytes after the last element (counts in the header smaller than the data)");
      }
      return;
    }
    int line = line_;
    for (std::size_t i = position_; i < bytes_.size(); ++i) {
      const char c = bytes_[i];
      if (c == '\n') {
        ++line;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        throw InputError(source_ + ": line " + std::to_string(line + 1) +
                         ": data after the last element (counts in the header smaller than the data)");
      }
    }
  }

  // "<file>: vertex 12 (line 20): what" or "... (byte offset 1234): what".
  [[noreturn]] void fail(const std::string& what) const {
    std::string where = element_ ? element_->name + " " + std::to_string(index_) + " " : std::string();
    if (encoding_ == PlyEncoding::ascii) {
      where += "(line " + std::to_string(line_) + ")";
    } else {
      where += "(byte offset " + std::to_string(record_start_) + ")";
    }
    throw InputError(source_ + ": " + where + ": " + what);
  }

 private:
  template <typename T>
  double read_binary() {
    T value;
    std::memcpy(&value, bytes_.data() + position_, sizeof value);
    position_ += sizeof value;
    return static_cast<double>(value);
  }

  double binary_scalar(PlyType type) {
    const std::size_t size = ply_type_size(type);
    if (bytes_.size() - position_ < size) {
      fail("truncated data: the file ends at byte " + std::to_string(bytes_.size()) + " inside this record");
    }
    switch (type) {
      case PlyType::int8:
        return read_binary<std::int8_t>();
      case PlyType::uint8:
        return read_binary<std::uint8_t>();
      case PlyType::int16:
        return read_binary<std::int16_t>();
      case PlyType::uint16:
        return read_binary<std::uint16_t>();
      case PlyType::int32:
        return read_binary<std::int32_t>();
      case PlyType::uint32:
        return read_binary<std::uint32_t>();
      case PlyType::float32:
        return read_binary<float>();
      case PlyType::float64:
        return read_binary<double>();
    }
    return 0.0;
  }

  void skip_blanks() {
    while (token_ < line_end_ && (bytes_[token_] == ' ' || bytes_[token_] == '\t' || bytes_[token_] == '\r')) {
      ++token_;
    }
  }

  std::string next_token() {
    skip_blanks();
    const std::size_t start = token_;
    while (token_ < line_end_ && bytes_[token_] != ' ' && bytes_[token_] != '\t' && bytes_[token_] != '\r') ++token_;
    return bytes_.substr(start, token_ - start);
  }

  double ascii_scalar(PlyType type) {
    const std::string token = next_token();
    if (token.empty()) {
      fail("too few values on the line for the header's properties of " + element_->name);
    }
    // from_chars does not take a leading '+', which some writers emit.
    const char* begin = token.data() + (token[0] == '+' ? 1 : 0);
    const char* end = token.data() + token.size();
    if (ply_type_is_integer(type)) {
      long long value = 0;
      const auto [stop, error] = std::from_chars(begin, end, value);
      long long low = 0, high = 0;
      switch (type) {
        case PlyType::int8: low = INT8_MIN, high = INT8_MAX; break;
        case PlyType::uint8: low = 0, high = UINT8_MAX; break;
        case PlyType::int16: low = INT16_MIN, high = INT16_MAX; break;
        case PlyType::uint16: low = 0, high = UINT16_MAX; break;
        case PlyType::int32: low = INT32_MIN, high = INT32_MAX; break;
        default: low = 0, high = UINT32_MAX; break;
      }
      if (error != std::errc() || stop != end || value < low || value > high) {
        fail("\"" + token + "\" is not a whole number in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
      }
      return static_cast<double>(value);
    }
    if (type == PlyType::float32) {
      float value = 0.0f;
      const auto [stop, error] = std::from_chars(begin, end, value);
      if (error != std::errc() || stop != end) fail("\"" + token + "\" is not a float");
      return value;
    }
    double value = 0.0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error != std::errc() || stop != end) fail("\"" + token + "\" is not a double");
    return value;
  }

  const std::string& bytes_;
  PlyEncoding encoding_;
  std::string source_;
  std::size_t position_;
  int line_;
  std::size_t token_ = 0;     // ascii: next character of the current line
  std::size_t line_end_ = 0;  // ascii: end of the current line
  const PlyElement* element_ = nullptr;
  std::uint64_t index_ = 0;
  std::size_t record_start_ = 0;
};

void skip_record_values(PlyDataReader& reader, const PlyElement& element) {
  for (const PlyProperty& property : element.properties) {
    if (property.is_list) {
      const std::uint64_t n = reader.list_count(property.count_type);
      for (std::uint64_t i = 0; i < n; ++i) reader.scalar(property.type);
    } else {
      reader.scalar(property.type);
    }
  }
}

void skip_element(PlyDataReader& reader, const PlyElement& element) {
  // Records without properties take no bytes (and no lines).
  if (element.properties.empty()) return;
  for (std::uint64_t i = 0; i < element.count; ++i) {
    reader.begin_record(element, i);
    skip_record_values(reader, element);
    reader.end_record();
  }
}

[[noreturn]] void fail_property(const std::string& source, const PlyProperty& property, const std::string& what) {
  throw InputError(source + ": header line " + std::to_string(property.header_line) + ": property " +
                   property.name + ": " + what);
}

void require_float_scalar(const std::string& source, const PlyProperty& property) {
  if (property.is_list || ply_type_is_integer(property.type)) {
    fail_property(source, property, "expected a float or double scalar");
  }
}

void require_integer_scalar(const std::string& source, const PlyProperty& property) {
  if (property.is_list || !ply_type_is_integer(property.type)) {
    fail_property(source, property, "expected an integer scalar (e.g. uchar or uint)");
  }
}

// What a vertex property of an oriented cloud means.
enum Role { kX, kY, kZ, kNx, kNy, kNz, kSensor, kStep, kRoleCount, kIgnored = kRoleCount };

int cloud_role(const std::string& name) {
  if (name == "x") return kX;
  if (name == "y") return kY;
  if (name == "z") return kZ;
  if (name == "nx" || name == "normal_x") return kNx;
  if (name == "ny" || name == "normal_y") return kNy;
  if (name == "nz" || name == "normal_z") return kNz;
  if (name == "sensor") return kSensor;
  if (name == "step") return kStep;
  return kIgnored;
}

const PlyElement* find_element(const PlyHeader& header, const std::string& name, const std::string& source) {
  const PlyElement* found = nullptr;
  for (const PlyElement& element : header.elements) {
    if (element.name != name) continue;
    if (found) {
      throw InputError(source + ": header line " + std::to_string(element.header_line) + ": a second " + name +
                       " element");
    }
    found = &element;
  }
  return found;
}

// ---------------------------------------------------------------- writing

void append_text(std::string& out, const std::string& text) { out += text; }

void append_float_ascii(std::string& out, float value) {
  // The shortest text that reads back as exactly this float.
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  TG_DEMAND(error == std::errc());
  out.append(buffer, end);
}

template <typename T>
void append_binary(std::string& out, T value) {
  char buffer[sizeof(T)];
  std::memcpy(buffer, &value, sizeof(T));
  out.append(buffer, sizeof(T));
}

// Positions and normals are written as float: refuse what float cannot hold.
float finite_float(double value, const char* what, std::size_t index) {
  const auto f = static_cast<float>(value);
  if (!std::isfinite(f)) {
    throw WorkError("cannot write " + std::string(what) + " " + std::to_string(index) +
                    ": non-finite or out-of-float-range value " + std::to_string(value));
  }
  return f;
}

std::string header_start(PlyEncoding encoding) {
  std::string header = "ply\n";
  header += encoding == PlyEncoding::ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n";
  header += "comment touchgrasp " TOUCHGRASP_VERSION_STRING "\n";
  return header;
}

}  // namespace

// ------------------------------------------------------------ cloud reading

OrientedCloud parse_cloud_ply(const std::string& bytes, const std::string& source) {
  const PlyHeader header = parse_ply_header(bytes, source);
  check_counts_fit(header, bytes.size() - header.data_offset, source);
  const PlyElement* vertex = find_element(header, "vertex", source);
  if (!vertex) throw InputError(source + ": header: no vertex element (an oriented cloud needs element vertex)");

  std::vector<int> roles;
  std::array<bool, kRoleCount> present{};
  for (const PlyProperty& property : vertex->properties) {
    const int role = cloud_role(property.name);
    if (role != kIgnored) {
      if (present[role]) fail_property(source, property, "given twice (nx and normal_x name the same value)");
      present[role] = true;
      if (role == kSensor || role == kStep) {
        require_integer_scalar(source, property);
      } else {
        require_float_scalar(source, property);
      }
    }
    roles.push_back(role);
  }
  const std::string vertex_line = "header line " + std::to_string(vertex->header_line);
  for (int axis = kX; axis <= kZ; ++axis) {
    if (!present[axis]) {
      throw InputError(source + ": " + vertex_line + ": element vertex has no property " + "xyz"[axis] +
                       " (x, y and z are required)");
    }
  }
  const int normal_count = int(present[kNx]) + int(present[kNy]) + int(present[kNz]);
  if (normal_count != 0 && normal_count != 3) {
    throw InputError(source + ": " + vertex_line + ": element vertex has " + std::to_string(normal_count) +
                     " of the 3 normal properties (nx ny nz or normal_x normal_y normal_z: all or none)");
  }

  OrientedCloud cloud;
  const std::size_t count = static_cast<std::size_t>(vertex->count);  // fits: checked against the file size
  cloud.positions.reserve(count);
  if (normal_count == 3) cloud.normals.reserve(count);
  if (present[kSensor]) cloud.sensors.reserve(count);
  if (present[kStep]) cloud.steps.reserve(count);

  PlyDataReader reader(bytes, header, source);
  for (const PlyElement& element : header.elements) {
    if (&element != vertex) {
      skip_element(reader, element);
      continue;
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      reader.begin_record(element, i);
      double values[kRoleCount] = {};
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.is_list) {
          const std::uint64_t n = reader.list_count(property.count_type);
          for (std::uint64_t k = 0; k < n; ++k) reader.scalar(property.type);
        } else {
          const double value = reader.scalar(property.type);
          if (roles[p] != kIgnored) values[roles[p]] = value;
        }
      }
      reader.end_record();
      const Eigen::Vector3d position(values[kX], values[kY], values[kZ]);
      if (!position.allFinite()) reader.fail("non-finite position (x, y and z must be finite)");
      cloud.positions.push_back(position);
      if (normal_count == 3) {
        const Eigen::Vector3d normal(values[kNx], values[kNy], values[kNz]);
        if (!normal.allFinite()) reader.fail("non-finite normal");
        cloud.normals.push_back(normal);
      }
      if (present[kSensor]) {
        const double sensor = values[kSensor];
        if (sensor < 0 || sensor >= kSensorCount) {
          reader.fail("sensor " + std::to_string(static_cast<long long>(sensor)) + " is not a sensor (expected 0..5: " +
                      "thumb index middle ring pinkie palm)");
        }
        cloud.sensors.push_back(static_cast<std::uint8_t>(sensor));
      }
      if (present[kStep]) {
        const double step = values[kStep];
        if (step < 0) reader.fail("negative step " + std::to_string(static_cast<long long>(step)));
        cloud.steps.push_back(static_cast<std::uint32_t>(step));
      }
    }
  }
  reader.finish();
  return cloud;
}

OrientedCloud read_cloud_ply(const std::string& path) {
  return parse_cloud_ply(read_file(path), path == "-" ? std::string("<stdin>") : path);
}

// ------------------------------------------------------------ cloud writing

std::string format_cloud_ply(const OrientedCloud& cloud, PlyEncoding encoding) {
  TG_DEMAND(cloud.consistent());
  const std::size_t n = cloud.size();
  std::string out = header_start(encoding);
  out += "element vertex " + std::to_string(n) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (cloud.has_normals()) out += "property float nx\nproperty float ny\nproperty float nz\n";
  if (cloud.has_sensors()) out += "property uchar sensor\n";
  if (cloud.has_steps()) out += "property uint step\n";
  out += "end_header\n";

  const std::size_t record_bytes = 12 + (cloud.has_normals() ? 12 : 0) + (cloud.has_sensors() ? 1 : 0) +
                                   (cloud.has_steps() ? 4 : 0);
  out.reserve(out.size() + n * (encoding == PlyEncoding::ascii ? 4 * record_bytes : record_bytes));
  for (std::size_t i = 0; i < n; ++i) {
    float values[6];
    for (int k = 0; k < 3; ++k) values[k] = finite_float(cloud.positions[i][k], "vertex", i);
    if (cloud.has_normals()) {
      for (int k = 0; k < 3; ++k) values[3 + k] = finite_float(cloud.normals[i][k], "normal of vertex", i);
    }
    if (cloud.has_sensors() && cloud.sensors[i] >= kSensorCount) {
      throw WorkError("cannot write vertex " + std::to_string(i) + ": sensor " + std::to_string(cloud.sensors[i]) +
                      " is not a sensor (0..5)");
    }
    const int float_count = cloud.has_normals() ? 6 : 3;
    if (encoding == PlyEncoding::ascii) {
      for (int k = 0; k < float_count; ++k) {
        if (k > 0) out += ' ';
        append_float_ascii(out, values[k]);
      }
      if (cloud.has_sensors()) append_text(out, " " + std::to_string(cloud.sensors[i]));
      if (cloud.has_steps()) append_text(out, " " + std::to_string(cloud.steps[i]));
      out += '\n';
    } else {
      for (int k = 0; k < float_count; ++k) append_binary(out, values[k]);
      if (cloud.has_sensors()) append_binary(out, cloud.sensors[i]);
      if (cloud.has_steps()) append_binary(out, cloud.steps[i]);
    }
  }
  return out;
}

void write_cloud_ply(const OrientedCloud& cloud, const std::string& path, PlyEncoding encoding) {
  std::string bytes;
  try {
    bytes = format_cloud_ply(cloud, encoding);
  } catch (const WorkError& e) {
    throw WorkError((path == "-" ? std::string("<stdout>") : path) + ": " + e.what());
  }
  write_file_atomically(path, bytes);
}

// ------------------------------------------------------------- mesh reading

TriangleMesh parse_mesh_ply(const std::string& bytes, const std::string& source) {
  const PlyHeader header = parse_ply_header(bytes, source);
  check_counts_fit(header, bytes.size() - header.data_offset, source);
  const PlyElement* vertex = find_element(header, "vertex", source);
  if (!vertex) throw InputError(source + ": header: no vertex element (a mesh needs element vertex)");
  if (vertex->count > static_cast<std::uint64_t>(INT_MAX)) {
    throw InputError(source + ": header line " + std::to_string(vertex->header_line) + ": too many vertices");
  }
  const PlyElement* face = find_element(header, "face", source);

  std::vector<int> axes;
  std::array<bool, 3> present{};
  for (const PlyProperty& property : vertex->properties) {
    const int role = cloud_role(property.name);
    const int axis = role <= kZ ? role : -1;
    if (axis >= 0) {
      require_float_scalar(source, property);
      present[axis] = true;
    }
    axes.push_back(axis);
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (!present[axis]) {
      throw InputError(source + ": header line " + std::to_string(vertex->header_line) +
                       ": element vertex has no property " + "xyz"[axis] + " (x, y and z are required)");
    }
  }
  int index_property = -1;
  if (face) {
    for (std::size_t p = 0; p < face->properties.size(); ++p) {
      const PlyProperty& property = face->properties[p];
      if (property.name != "vertex_indices" && property.name != "vertex_index") continue;
      if (!property.is_list || !ply_type_is_integer(property.type)) {
        fail_property(source, property, "expected a list of integer vertex indices");
      }
      if (index_property >= 0) fail_property(source, property, "a second vertex index list");
      index_property = static_cast<int>(p);
    }
    if (index_property < 0) {
      throw InputError(source + ": header line " + std::to_string(face->header_line) +
                       ": element face has no property vertex_indices");
    }
  }

  TriangleMesh mesh;
  const auto vertex_count = static_cast<long long>(vertex->count);
  mesh.vertices.reserve(static_cast<std::size_t>(vertex->count));
  PlyDataReader reader(bytes, header, source);
  std::vector<long long> corners;
  for (const PlyElement& element : header.elements) {
    if (&element == vertex) {
      for (std::uint64_t i = 0; i < element.count; ++i) {
        reader.begin_record(element, i);
        Eigen::Vector3d position = Eigen::Vector3d::Zero();
        for (std::size_t p = 0; p < element.properties.size(); ++p) {
          const PlyProperty& property = element.properties[p];
          if (property.is_list) {
            const std::uint64_t n = reader.list_count(property.count_type);
            for (std::uint64_t k = 0; k < n; ++k) reader.scalar(property.type);
          } else {
            const double value = reader.scalar(property.type);
            if (axes[p] >= 0) position[axes[p]] = value;
          }
        }
        reader.end_record();
        if (!position.allFinite()) reader.fail("non-finite position (x, y and z must be finite)");
        mesh.vertices.push_back(position);
      }
    } else if (&element == face) {
      for (std::uint64_t i = 0; i < element.count; ++i) {
        reader.begin_record(element, i);
        for (std::size_t p = 0; p < element.properties.size(); ++p) {
          const PlyProperty& property = element.properties[p];
          if (static_cast<int>(p) != index_property) {
            if (property.is_list) {
              const std::uint64_t n = reader.list_count(property.count_type);
              for (std::uint64_t k = 0; k < n; ++k) reader.scalar(property.type);
            } else {
              reader.scalar(property.type);
            }
            continue;
          }
          const std::uint64_t n = reader.list_count(property.count_type);
          corners.clear();
          for (std::uint64_t k = 0; k < n; ++k) {
            const auto index = static_cast<long long>(reader.scalar(property.type));
            if (index < 0 || index >= vertex_count) {
              reader.fail("vertex index " + std::to_string(index) + " out of range (the mesh has " +
                          std::to_string(vertex_count) + " vertices)");
            }
            corners.push_back(index);
          }
          if (corners.size() < 3) {
            reader.fail("a face with " + std::to_string(corners.size()) + " corners (at least 3 needed)");
          }
          // Fan: (c0, c1, c2), (c0, c2, c3), ... keeps the polygon's winding.
          for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
            mesh.triangles.push_back({static_cast<int>(corners[0]), static_cast<int>(corners[k]),
                                      static_cast<int>(corners[k + 1])});
          }
        }
        reader.end_record();
      }
    } else {
      skip_element(reader, element);
    }
  }
  reader.finish();
  return mesh;
}

TriangleMesh read_mesh_ply(const std::string& path) {
  return parse_mesh_ply(read_file(path), path == "-" ? std::string("<stdin>") : path);
}

// ------------------------------------------------------------- mesh writing

std::string format_mesh_ply(const TriangleMesh& mesh, PlyEncoding encoding,
                            const std::vector<FaceProperty>& face_properties, const VertexColors& colors) {
  const std::size_t vertex_count = mesh.vertices.size();
  const std::size_t triangle_count = mesh.triangles.size();
  TG_DEMAND(colors.rgb.empty() || colors.rgb.size() == vertex_count);
  for (const FaceProperty& property : face_properties) {
    TG_DEMAND(property.values.size() == triangle_count);
    TG_DEMAND(!property.name.empty() && property.name.find_first_of(" \t\n") == std::string::npos);
  }
  const bool has_colors = !colors.rgb.empty();
  std::string out = header_start(encoding);
  out += "element vertex " + std::to_string(vertex_count) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  if (has_colors) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(triangle_count) + "\n";
  out += "property list uchar int vertex_indices\n";
  for (const FaceProperty& property : face_properties) out += "property float " + property.name + "\n";
  out += "end_header\n";

  for (std::size_t i = 0; i < vertex_count; ++i) {
    float p[3];
    for (int k = 0; k < 3; ++k) p[k] = finite_float(mesh.vertices[i][k], "vertex", i);
    if (encoding == PlyEncoding::ascii) {
      for (int k = 0; k < 3; ++k) {
        if (k > 0) out += ' ';
        append_float_ascii(out, p[k]);
      }
      if (has_colors) {
        for (int k = 0; k < 3; ++k) out += " " + std::to_string(colors.rgb[i][k]);
      }
      out += '\n';
    } else {
      for (int k = 0; k < 3; ++k) append_binary(out, p[k]);
      if (has_colors) {
        for (int k = 0; k < 3; ++k) append_binary(out, colors.rgb[i][k]);
      }
    }
  }
  for (std::size_t t = 0; t < triangle_count; ++t) {
    const auto& triangle = mesh.triangles[t];
    for (const int index : triangle) {
      if (index < 0 || static_cast<std::size_t>(index) >= vertex_count) {
        throw WorkError("cannot write triangle " + std::to_string(t) + ": vertex index " + std::to_string(index) +
                        " out of range");
      }
    }
    if (encoding == PlyEncoding::ascii) {
      out += "3 " + std::to_string(triangle[0]) + " " + std::to_string(triangle[1]) + " " +
             std::to_string(triangle[2]);
      for (const FaceProperty& property : face_properties) {
        out += ' ';
        append_float_ascii(out, static_cast<float>(property.values[t]));
      }
      out += '\n';
    } else {
      append_binary(out, static_cast<std::uint8_t>(3));
      for (const int index : triangle) append_binary(out, static_cast<std::int32_t>(index));
      for (const FaceProperty& property : face_properties) {
        append_binary(out, static_cast<float>(property.values[t]));
      }
    }
  }
  return out;
}

void write_mesh_ply(const TriangleMesh& mesh, const std::string& path, PlyEncoding encoding,
                    const std::vector<FaceProperty>& face_properties, const VertexColors& colors) {
  std::string bytes;
  try {
    bytes = format_mesh_ply(mesh, encoding, face_properties, colors);
  } catch (const WorkError& e) {
    throw WorkError((path == "-" ? std::string("<stdout>") : path) + ": " + e.what());
  }
  write_file_atomically(path, bytes);
}

const char* ply_encoding_name(PlyEncoding encoding) {
  return encoding == PlyEncoding::ascii ? "ascii" : "binary_little_endian";
}

bool has_ply_magic(const std::string& bytes) {
  return bytes.compare(0, 4, "ply\n") == 0 || bytes.compare(0, 5, "ply\r\n") == 0;
}

std::uint64_t PlyLayout::count(const std::string& element) const {
  for (const PlyLayoutElement& declared : elements)
    if (declared.name == element) return declared.count;
  return 0;
}

PlyLayout parse_ply_layout(const std::string& bytes, const std::string& source) {
  const PlyHeader header = parse_ply_header(bytes, source);
  PlyLayout layout;
  layout.encoding = header.encoding;
  for (const PlyElement& element : header.elements) {
    PlyLayoutElement described{element.name, element.count, {}};
    for (const PlyProperty& property : element.properties) described.properties.push_back(property.name);
    layout.elements.push_back(std::move(described));
  }
  return layout;
}

}  // namespace tg
