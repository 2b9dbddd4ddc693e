#pragma once
// The values of a PLY file's records, in the order its header declares them
// (internal to lib/core, for the readers of core/ply_io.h). Ascii: one record
// per line (blank lines are skipped), every value of a record on its line,
// nothing else on it. Binary: packed little-endian. Every failure is an
// InputError "<file>: vertex 12 (line 20): ..." or "... (byte offset 96): ...".

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/ply_header.h"

namespace tg {

class PlyDataReader {
 public:
  PlyDataReader(const std::string& bytes, const PlyHeader& header, std::string source);

  void begin_record(const PlyElement& element, std::uint64_t index);
  // One scalar of `type`, exactly converted to double (every PLY type fits).
  double scalar(PlyType type);
  std::uint64_t list_count(PlyType type);
  void end_record();
  // Everything after the last record is refused: the header's counts must
  // describe the whole data (trailing whitespace in ascii is fine).
  void finish();
  // "<file>: vertex 12 (line 20): what" or "... (byte offset 1234): what".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  template <typename T>
  double read_binary();
  double binary_scalar(PlyType type);
  void skip_blanks();
  std::string next_token();
  double ascii_scalar(PlyType type);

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

// Reads past one value of `property`: a scalar, or a list with its items.
// Returns the scalar (0 for a list).
double read_or_skip(PlyDataReader& reader, const PlyProperty& property);

// Reads past every record of `element`.
void skip_element(PlyDataReader& reader, const PlyElement& element);

}  // namespace tg
