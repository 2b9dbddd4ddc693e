#include "core/ply_header.h"

#include <charconv>
#include <optional>

#include "core/error.h"

namespace tg {

namespace {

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

// One line of the header, split into words, and its number from 1.
struct HeaderLine {
  std::vector<std::string> words;
  int number = 0;
  const std::string& source;
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source + ": header line " + std::to_string(number) + ": " + what);
  }
};

// "format ascii 1.0" or "format binary_little_endian 1.0".
PlyEncoding format_of(const HeaderLine& line) {
  const std::vector<std::string>& words = line.words;
  if (words.size() != 3 || words[2] != "1.0") {
    line.fail("expected \"format ascii 1.0\" or \"format binary_little_endian 1.0\"");
  }
  if (words[1] == "ascii") return PlyEncoding::ascii;
  if (words[1] == "binary_little_endian") return PlyEncoding::binary_little_endian;
  if (words[1] == "binary_big_endian") {
    line.fail("binary_big_endian PLY is not supported (expected ascii or binary_little_endian)");
  }
  line.fail("unknown format \"" + words[1] + "\" (expected ascii or binary_little_endian)");
}

// "element <name> <count>".
PlyElement element_of(const HeaderLine& line) {
  const std::vector<std::string>& words = line.words;
  if (words.size() != 3) line.fail("expected \"element <name> <count>\"");
  const auto count = parse_count(words[2]);
  if (!count) line.fail("element count \"" + words[2] + "\" is not a non-negative whole number");
  PlyElement element;
  element.name = words[1];
  element.count = *count;
  element.header_line = line.number;
  return element;
}

// "property <type> <name>" or "property list <count type> <item type> <name>".
PlyProperty property_of(const HeaderLine& line) {
  const std::vector<std::string>& words = line.words;
  PlyProperty property;
  property.header_line = line.number;
  if (words.size() >= 2 && words[1] == "list") {
    if (words.size() != 5) line.fail("expected \"property list <count type> <item type> <name>\"");
    const auto count_type = ply_type_from_name(words[2]);
    const auto item_type = ply_type_from_name(words[3]);
    if (!count_type) line.fail("unknown property type \"" + words[2] + "\"");
    if (!item_type) line.fail("unknown property type \"" + words[3] + "\"");
    if (!ply_type_is_integer(*count_type)) line.fail("list count type must be an integer type, found " + words[2]);
    property.is_list = true;
    property.count_type = *count_type;
    property.type = *item_type;
    property.name = words[4];
    return property;
  }
  if (words.size() != 3) line.fail("expected \"property <type> <name>\"");
  const auto type = ply_type_from_name(words[1]);
  if (!type) line.fail("unknown property type \"" + words[1] + "\"");
  property.type = *type;
  property.name = words[2];
  return property;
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

}  // namespace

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

PlyHeader parse_ply_header(const std::string& bytes, const std::string& source) {
  if (!has_ply_magic(bytes)) {
    throw InputError(source + ": header line 1: expected the magic \"ply\" (not a PLY file)");
  }
  PlyHeader header;
  bool have_format = false;
  HeaderLine line{{}, 0, source};
  std::size_t position = 0;
  for (;;) {
    const std::size_t newline = bytes.find('\n', position);
    if (newline == std::string::npos) {
      throw InputError(source + ": header: no end_header line (truncated file or not a PLY file)");
    }
    std::string text = bytes.substr(position, newline - position);
    position = newline + 1;
    ++line.number;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (line.number == 1) continue;  // the magic, checked above
    line.words = split_words(text);
    if (line.words.empty()) continue;
    const std::string& keyword = line.words[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (have_format) line.fail("a second format line");
      header.encoding = format_of(line);
      have_format = true;
    } else if (keyword == "element") {
      if (!have_format) line.fail("element before the format line");
      header.elements.push_back(element_of(line));
    } else if (keyword == "property") {
      if (header.elements.empty()) line.fail("property before any element");
      PlyProperty property = property_of(line);
      for (const PlyProperty& other : header.elements.back().properties) {
        if (other.name == property.name) line.fail("duplicate property \"" + property.name + "\"");
      }
      header.elements.back().properties.push_back(std::move(property));
    } else if (keyword == "end_header") {
      if (line.words.size() != 1) line.fail("expected \"end_header\" alone on its line");
      if (!have_format) line.fail("end_header without a format line");
      header.data_offset = position;
      header.data_line = line.number + 1;
      return header;
    } else {
      line.fail("unknown header keyword \"" + keyword + "\"");
    }
  }
}

PlyHeader parse_checked_ply_header(const std::string& bytes, const std::string& source) {
  PlyHeader header = parse_ply_header(bytes, source);
  check_counts_fit(header, bytes.size() - header.data_offset, source);
  return header;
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

void fail_property(const std::string& source, const PlyProperty& property, const std::string& what) {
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
