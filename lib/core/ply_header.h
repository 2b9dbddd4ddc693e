#pragma once
// The PLY header as the readers see it (internal to lib/core; the public
// reading and writing is core/ply_io.h): property types, elements, the
// header parser and its checks, with messages "<file>: header line N: ...".

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/ply_io.h"

namespace tg {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

// Bytes of one binary value of the type.
std::size_t ply_type_size(PlyType type);
bool ply_type_is_integer(PlyType type);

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

// The header of `bytes`, whose counts are checked against the bytes of data
// that follow it (check_counts_fit), so that a reader may reserve them.
PlyHeader parse_checked_ply_header(const std::string& bytes, const std::string& source);
// The header alone, counts unchecked (for describing a file).
PlyHeader parse_ply_header(const std::string& bytes, const std::string& source);

// The element of that name, nullptr when there is none; InputError when the
// header has two.
const PlyElement* find_element(const PlyHeader& header, const std::string& name, const std::string& source);

// InputError "<source>: header line N: property <name>: <what>".
[[noreturn]] void fail_property(const std::string& source, const PlyProperty& property, const std::string& what);
void require_float_scalar(const std::string& source, const PlyProperty& property);
void require_integer_scalar(const std::string& source, const PlyProperty& property);

}  // namespace tg
