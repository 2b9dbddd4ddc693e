#include "core/ply_data_reader.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cstring>
#include <utility>

#include "core/error.h"

// Binary PLY values are copied with memcpy, which is only little-endian on a
// little-endian machine (every machine we build for).
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the binary PLY code assumes a little-endian host");

namespace tg {

PlyDataReader::PlyDataReader(const std::string& bytes, const PlyHeader& header, std::string source)
    : bytes_(bytes), encoding_(header.encoding), source_(std::move(source)), position_(header.data_offset),
      line_(header.data_line - 1) {}

void PlyDataReader::begin_record(const PlyElement& element, std::uint64_t index) {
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

double PlyDataReader::scalar(PlyType type) {
  if (encoding_ == PlyEncoding::binary_little_endian) return binary_scalar(type);
  return ascii_scalar(type);
}

std::uint64_t PlyDataReader::list_count(PlyType type) {
  const double count = scalar(type);
  if (count < 0) fail("negative list length " + std::to_string(static_cast<long long>(count)));
  return static_cast<std::uint64_t>(count);
}

void PlyDataReader::end_record() {
  if (encoding_ == PlyEncoding::binary_little_endian) return;
  skip_blanks();
  if (token_ < line_end_) {
    fail("more values on the line than the header's " + std::to_string(element_->properties.size()) +
         " properties of " + element_->name + " (unexpected \"" + next_token() + "\")");
  }
}

void PlyDataReader::finish() {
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

void PlyDataReader::fail(const std::string& what) const {
  std::string where = element_ ? element_->name + " " + std::to_string(index_) + " " : std::string();
  if (encoding_ == PlyEncoding::ascii) {
    where += "(line " + std::to_string(line_) + ")";
  } else {
    where += "(byte offset " + std::to_string(record_start_) + ")";
  }
  throw InputError(source_ + ": " + where + ": " + what);
}

template <typename T>
double PlyDataReader::read_binary() {
  T value;
  std::memcpy(&value, bytes_.data() + position_, sizeof value);
  position_ += sizeof value;
  return static_cast<double>(value);
}

double PlyDataReader::binary_scalar(PlyType type) {
  const std::size_t size = ply_type_size(type);
  if (bytes_.size() - position_ < size) {
    fail("truncated data: the file ends at byte " + std::to_string(bytes_.size()) + " inside this record");
  }
  switch (type) {
    case PlyType::int8: return read_binary<std::int8_t>();
    case PlyType::uint8: return read_binary<std::uint8_t>();
    case PlyType::int16: return read_binary<std::int16_t>();
    case PlyType::uint16: return read_binary<std::uint16_t>();
    case PlyType::int32: return read_binary<std::int32_t>();
    case PlyType::uint32: return read_binary<std::uint32_t>();
    case PlyType::float32: return read_binary<float>();
    case PlyType::float64: return read_binary<double>();
  }
  return 0.0;
}

void PlyDataReader::skip_blanks() {
  while (token_ < line_end_ && (bytes_[token_] == ' ' || bytes_[token_] == '\t' || bytes_[token_] == '\r')) {
    ++token_;
  }
}

std::string PlyDataReader::next_token() {
  skip_blanks();
  const std::size_t start = token_;
  while (token_ < line_end_ && bytes_[token_] != ' ' && bytes_[token_] != '\t' && bytes_[token_] != '\r') ++token_;
  return bytes_.substr(start, token_ - start);
}

double PlyDataReader::ascii_scalar(PlyType type) {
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

double read_or_skip(PlyDataReader& reader, const PlyProperty& property) {
  if (!property.is_list) return reader.scalar(property.type);
  const std::uint64_t n = reader.list_count(property.count_type);
  for (std::uint64_t i = 0; i < n; ++i) reader.scalar(property.type);
  return 0.0;
}

void skip_element(PlyDataReader& reader, const PlyElement& element) {
  // Records without properties take no bytes (and no lines).
  if (element.properties.empty()) return;
  for (std::uint64_t i = 0; i < element.count; ++i) {
    reader.begin_record(element, i);
    for (const PlyProperty& property : element.properties) read_or_skip(reader, property);
    reader.end_record();
  }
}

}  // namespace tg
