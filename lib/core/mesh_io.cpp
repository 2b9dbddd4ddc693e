#include "core/mesh_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <filesystem>
#include <optional>
#include <variant>

#include <tiny_obj_loader.h>

#include "core/error.h"
#include "core/file_io.h"
#include "core/ply_io.h"

// Binary STL values are copied with memcpy: little-endian on a little-endian host.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the binary STL code assumes a little-endian host");

namespace tg {

namespace {

// ---------------------------------------------------------------- lines

// Walks a text file line by line, splitting each line into words; '#'
// starts a comment when `comments` is set. Lines count from 1.
class LineReader {
 public:
  LineReader(const std::string& text, bool comments) : text_(text), comments_(comments) {}

  // The next line with at least one word; false at the end of the text.
  bool next(std::vector<std::string_view>& words) {
    while (position_ < text_.size()) {
      std::size_t end = text_.find('\n', position_);
      if (end == std::string::npos) end = text_.size();
      std::string_view line(text_.data() + position_, end - position_);
      position_ = end + 1;
      ++line_;
      if (comments_) {
        const std::size_t hash = line.find('#');
        if (hash != std::string_view::npos) line = line.substr(0, hash);
      }
      split(line, words);
      if (!words.empty()) return true;
    }
    return false;
  }

  int line() const { return line_; }
  std::size_t remaining_bytes() const { return position_ < text_.size() ? text_.size() - position_ : 0; }

 private:
  static void split(std::string_view line, std::vector<std::string_view>& words) {
    words.clear();
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      const std::size_t start = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i > start) words.push_back(line.substr(start, i - start));
    }
  }

  const std::string& text_;
  bool comments_;
  std::size_t position_ = 0;
  int line_ = 0;
};

// The whole word as a number of type T (a leading '+' allowed), or nullopt.
template <typename T>
std::optional<T> parse_number(std::string_view word) {
  if (!word.empty() && word[0] == '+') word.remove_prefix(1);
  T value{};
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (error != std::errc() || end != word.data() + word.size()) return std::nullopt;
  return value;
}

std::optional<double> parse_double(std::string_view word) { return parse_number<double>(word); }
std::optional<long long> parse_integer(std::string_view word) { return parse_number<long long>(word); }

void require_triangles(const TriangleMesh& mesh, const std::string& source) {
  if (mesh.triangles.empty()) throw InputError(source + ": empty mesh (no faces)");
}

// ---------------------------------------------------------------- OFF

// "OFF", "COFF", "NOFF", "CNOFF", "STOFF", ...: the optional prefixes say
// that vertex lines carry extra values (colour, normal, texture), which are
// ignored. "4OFF" and "nOFF" (other dimensions) are not 3D meshes.
bool is_off_keyword(std::string_view word) {
  if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") return false;
  const std::string_view prefix = word.substr(0, word.size() - 3);
  return prefix.find_first_not_of("STCN") == std::string_view::npos;
}

// Reads an ascii OFF file line by line; every failure names the line.
class OffReader {
 public:
  OffReader(const std::string& text, const std::string& source) : lines_(text, true), source_(source) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_ + ": line " + std::to_string(lines_.line()) + ": " + what);
  }

  // The keyword and the counts, checked against what the rest of the file can hold.
  void read_counts() {
    if (!lines_.next(words_) || !is_off_keyword(words_[0])) {
      throw InputError(source_ + ": line " + std::to_string(std::max(lines_.line(), 1)) +
                       ": expected the keyword OFF (not an OFF file)");
    }
    // Counts on the keyword line ("OFF 8 6 0") or on the next line.
    std::vector<std::string_view> counts(words_.begin() + 1, words_.end());
    if (counts.size() == 1 && counts[0] == "BINARY") fail("binary OFF is not supported (expected ascii OFF)");
    if (counts.empty()) {
      if (!lines_.next(words_)) fail("unexpected end of file (expected the counts line \"vertices faces edges\")");
      counts = words_;
    }
    if (counts.size() < 2 || counts.size() > 3) fail("expected the counts \"vertices faces [edges]\"");
    const auto vertex_count = parse_integer(counts[0]);
    const auto face_count = parse_integer(counts[1]);
    if (!vertex_count || *vertex_count < 0 || !face_count || *face_count < 0 ||
        (counts.size() == 3 && (!parse_integer(counts[2]) || *parse_integer(counts[2]) < 0))) {
      fail("expected non-negative whole numbers \"vertices faces [edges]\"");
    }
    vertex_count_ = *vertex_count;
    face_count_ = *face_count;
    // Every vertex and face takes a line of at least two bytes: refuse counts
    // the rest of the file cannot hold.
    remaining_ = lines_.remaining_bytes() + 1;
    const auto vertices = static_cast<std::uint64_t>(vertex_count_);
    const auto faces = static_cast<std::uint64_t>(face_count_);
    if (vertices > remaining_ / 2 || faces > remaining_ / 2 || (vertices + faces) * 2 > remaining_) {
      fail("the counts " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
           " faces cannot fit in the remaining " + std::to_string(remaining_ - 1) +
           " bytes (truncated file or wrong counts)");
    }
    if (vertex_count_ > INT_MAX) fail("too many vertices");
  }

  long long vertex_count() const { return vertex_count_; }
  long long face_count() const { return face_count_; }
  // No more than the shortest valid vertex line ("0 0 0\n", 6 bytes) allows.
  std::size_t vertices_to_reserve() const {
    return static_cast<std::size_t>(std::min<std::uint64_t>(static_cast<std::uint64_t>(vertex_count_), remaining_ / 6));
  }

  Eigen::Vector3d read_vertex(long long i) {
    if (!lines_.next(words_)) {
      fail("unexpected end of file at vertex " + std::to_string(i) + " (the counts announce " +
           std::to_string(vertex_count_) + " vertices)");
    }
    if (words_.size() < 3) fail("vertex " + std::to_string(i) + ": expected x y z");
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      const auto value = parse_double(words_[k]);
      if (!value) fail("vertex " + std::to_string(i) + ": \"" + std::string(words_[k]) + "\" is not a number");
      v[k] = *value;
    }
    if (!v.allFinite()) fail("vertex " + std::to_string(i) + ": non-finite coordinate");
    return v;
  }

  // Face f's polygon, fanned into triangles of `mesh`.
  void read_face(long long f, TriangleMesh& mesh) {
    if (!lines_.next(words_)) {
      fail("unexpected end of file at face " + std::to_string(f) + " (the counts announce " +
           std::to_string(face_count_) + " faces)");
    }
    const auto corners = parse_integer(words_[0]);
    if (!corners || *corners < 3) {
      fail("face " + std::to_string(f) + ": expected a corner count of at least 3, found \"" +
           std::string(words_[0]) + "\"");
    }
    if (static_cast<long long>(words_.size()) - 1 < *corners) {
      fail("face " + std::to_string(f) + ": expected " + std::to_string(*corners) + " vertex indices, found " +
           std::to_string(words_.size() - 1));
    }
    // Values after the indices (a face colour) are ignored.
    std::vector<int> indices;
    for (long long k = 0; k < *corners; ++k) {
      const auto index = parse_integer(words_[1 + k]);
      if (!index) fail("face " + std::to_string(f) + ": \"" + std::string(words_[1 + k]) + "\" is not a vertex index");
      if (*index < 0 || *index >= vertex_count_) {
        fail("face " + std::to_string(f) + ": vertex index " + std::to_string(*index) + " out of range (the mesh has " +
             std::to_string(vertex_count_) + " vertices)");
      }
      indices.push_back(static_cast<int>(*index));
    }
    append_triangle_fan(mesh, indices);
  }

  void require_end() {
    if (lines_.next(words_)) {
      fail("content after the last face (the counts announce " + std::to_string(vertex_count_) + " vertices and " +
           std::to_string(face_count_) + " faces)");
    }
  }

 private:
  LineReader lines_;
  const std::string& source_;
  std::vector<std::string_view> words_;
  long long vertex_count_ = 0;
  long long face_count_ = 0;
  std::uint64_t remaining_ = 0;
};

TriangleMesh parse_off(const std::string& text, const std::string& source) {
  OffReader reader(text, source);
  reader.read_counts();
  TriangleMesh mesh;
  mesh.vertices.reserve(reader.vertices_to_reserve());
  for (long long i = 0; i < reader.vertex_count(); ++i) mesh.vertices.push_back(reader.read_vertex(i));
  for (long long f = 0; f < reader.face_count(); ++f) reader.read_face(f, mesh);
  reader.require_end();
  return mesh;
}

// ---------------------------------------------------------------- STL

// Merges vertices with exactly equal coordinates (STL stores every triangle
// corner separately); -0 and +0 are equal. Indices follow first appearance.
class VertexMerger {
 public:
  explicit VertexMerger(TriangleMesh& mesh) : mesh_(mesh) {}
  int index_of(const Eigen::Vector3d& v) {
    const std::array<double, 3> key{v.x() + 0.0, v.y() + 0.0, v.z() + 0.0};
    const auto [it, inserted] = indices_.emplace(key, static_cast<int>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back(v);
    return it->second;
  }

 private:
  TriangleMesh& mesh_;
  std::map<std::array<double, 3>, int> indices_;
};

constexpr std::size_t kStlHeaderBytes = 84;
constexpr std::size_t kStlTriangleBytes = 50;

std::uint32_t stl_triangle_count(const std::string& bytes) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  return count;
}

bool is_binary_stl_size(const std::string& bytes) {
  return bytes.size() >= kStlHeaderBytes &&
         bytes.size() == kStlHeaderBytes + kStlTriangleBytes * std::uint64_t(stl_triangle_count(bytes));
}

TriangleMesh parse_binary_stl(const std::string& bytes, const std::string& source) {
  if (bytes.size() < kStlHeaderBytes) {
    throw InputError(source + ": byte offset 0: " + std::to_string(bytes.size()) +
                     " bytes are too short for a binary STL (80-byte header and a triangle count)");
  }
  const std::uint32_t count = stl_triangle_count(bytes);
  const std::uint64_t expected = kStlHeaderBytes + kStlTriangleBytes * std::uint64_t(count);
  if (bytes.size() != expected) {
    throw InputError(source + ": byte offset 80: the header announces " + std::to_string(count) +
                     " triangles, which need " + std::to_string(expected) + " bytes, but the file has " +
                     std::to_string(bytes.size()) + " (truncated, or not a binary STL)");
  }
  TriangleMesh mesh;
  mesh.triangles.reserve(count);
  VertexMerger merger(mesh);
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::size_t record = kStlHeaderBytes + kStlTriangleBytes * std::size_t(t);
    float values[12];  // the facet normal (ignored: we use the winding), then three corners
    std::memcpy(values, bytes.data() + record, sizeof values);
    std::array<int, 3> triangle{};
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d corner(values[3 + 3 * c], values[4 + 3 * c], values[5 + 3 * c]);
      if (!corner.allFinite()) {
        throw InputError(source + ": triangle " + std::to_string(t) + " (byte offset " + std::to_string(record) +
                         "): non-finite coordinate");
      }
      triangle[c] = merger.index_of(corner);
    }
    mesh.triangles.push_back(triangle);
  }
  return mesh;
}

// A word equals a lower-case keyword, case-insensitively.
bool is_keyword(std::string_view word, const char* keyword) {
  const std::size_t n = std::strlen(keyword);
  if (word.size() != n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::tolower(static_cast<unsigned char>(word[i])) != keyword[i]) return false;
  }
  return true;
}

// solid <name> / facet normal nx ny nz / outer loop / vertex x y z (3 or
// more) / endloop / endfacet / ... / endsolid <name>; several solids in one
// file are merged. Keywords are case-insensitive.
class AsciiStlReader {
 public:
  AsciiStlReader(const std::string& text, const std::string& source, TriangleMesh& mesh)
      : lines_(text, false), source_(source), mesh_(mesh), merger_(mesh) {}

  void read() {
    bool any_solid = false;
    while (lines_.next(words_)) {
      if (!is_keyword(words_[0], "solid")) fail("expected \"solid\", found \"" + std::string(words_[0]) + "\"");
      any_solid = true;
      while (read_facet()) {
      }
    }
    if (!any_solid) throw InputError(source_ + ": line 1: expected \"solid\" (empty ascii STL)");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_ + ": line " + std::to_string(lines_.line()) + ": " + what);
  }

  void expect_line(const char* first, const char* second, const char* what) {
    if (!lines_.next(words_)) fail(std::string("unexpected end of file (expected \"") + what + "\")");
    if (!is_keyword(words_[0], first) || (second && (words_.size() < 2 || !is_keyword(words_[1], second)))) {
      fail(std::string("expected \"") + what + "\", found \"" + std::string(words_[0]) + "\"");
    }
  }

  // One facet into the mesh; false at "endsolid".
  bool read_facet() {
    if (!lines_.next(words_)) fail("unexpected end of file (expected \"facet normal\" or \"endsolid\")");
    if (is_keyword(words_[0], "endsolid")) return false;
    if (!is_keyword(words_[0], "facet") || words_.size() != 5 || !is_keyword(words_[1], "normal")) {
      fail("expected \"facet normal nx ny nz\" or \"endsolid\", found \"" + std::string(words_[0]) + "\"");
    }
    // The facet normal is not used (the winding defines the orientation),
    // but it must be numbers; exporters write nan for degenerate facets.
    for (int k = 2; k < 5; ++k) {
      if (!parse_double(words_[k])) fail("\"" + std::string(words_[k]) + "\" is not a number");
    }
    const int facet_line = lines_.line();
    expect_line("outer", "loop", "outer loop");
    corners_.clear();
    while (read_loop_vertex()) {
    }
    if (corners_.size() < 3) {
      throw InputError(source_ + ": line " + std::to_string(facet_line) + ": facet with " +
                       std::to_string(corners_.size()) + " vertices (at least 3 needed)");
    }
    expect_line("endfacet", nullptr, "endfacet");
    append_triangle_fan(mesh_, corners_);
    return true;
  }

  // One vertex of the facet's loop into corners_; false at "endloop".
  bool read_loop_vertex() {
    if (!lines_.next(words_)) fail("unexpected end of file (expected \"vertex x y z\" or \"endloop\")");
    if (is_keyword(words_[0], "endloop")) return false;
    if (!is_keyword(words_[0], "vertex") || words_.size() != 4) fail("expected \"vertex x y z\" or \"endloop\"");
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      const auto value = parse_double(words_[1 + k]);
      if (!value) fail("\"" + std::string(words_[1 + k]) + "\" is not a number");
      v[k] = *value;
    }
    if (!v.allFinite()) fail("non-finite coordinate");
    corners_.push_back(merger_.index_of(v));
    return true;
  }

  LineReader lines_;
  const std::string& source_;
  TriangleMesh& mesh_;
  VertexMerger merger_;
  std::vector<std::string_view> words_;
  std::vector<int> corners_;
};

TriangleMesh parse_ascii_stl(const std::string& text, const std::string& source) {
  TriangleMesh mesh;
  AsciiStlReader(text, source, mesh).read();
  return mesh;
}

// ---------------------------------------------------------------- OBJ

// A material library an OBJ file names ("mtllib FILE"), with its line.
struct MaterialLibrary {
  std::string name;
  int line = 0;
};

// One corner of an OBJ face, "v", "v/vt", "v//vn" or "v/vt/vn": a vertex
// index from 1, or negative counting back from the last vertex read so far.
// Returns the 0-based vertex index, or an error text.
std::variant<int, std::string> obj_corner(std::string_view corner, long long vertices, long long texcoords,
                                          long long normals) {
  std::array<std::string_view, 3> parts{};
  std::size_t count = 0;
  std::size_t start = 0;
  for (;;) {
    const std::size_t slash = corner.find('/', start);
    if (count == 3) return "\"" + std::string(corner) + "\" has more than three parts (expected v, v/vt, v//vn or v/vt/vn)";
    parts[count++] = corner.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  const long long counts[3] = {vertices, texcoords, normals};
  const char* const names[3] = {"vertex", "texture coordinate", "normal"};
  int vertex = -1;
  for (std::size_t k = 0; k < count; ++k) {
    if (k == 1 && count == 3 && parts[k].empty()) continue;  // "v//vn"
    const auto index = parse_integer(parts[k]);
    if (!index || *index == 0) {
      return "\"" + std::string(corner) + "\": \"" + std::string(parts[k]) + "\" is not a " + names[k] +
             " index (a whole number, from 1, or negative from the last)";
    }
    const long long resolved = *index > 0 ? *index - 1 : counts[k] + *index;
    if (resolved < 0 || resolved >= counts[k]) {
      return std::string(names[k]) + " index " + std::to_string(*index) + " out of range (" +
             std::to_string(counts[k]) + " read so far)";
    }
    if (k == 0) vertex = static_cast<int>(resolved);
  }
  return vertex;
}

// Checks every line tinyobjloader would read leniently (it reads a word or
// "nan" as 0 and only warns about an index out of range), naming the line:
// "v x y z [w | r g b]" with finite numbers, "f" with at least three
// corners, all in range. Positive indices refer to elements read before the
// face, as every exporter writes them. Nothing is allocated from a count in
// the file: OBJ has none, and each element is a line of the file.
// Returns the vertex and triangle count the triangulated mesh will have.
std::pair<std::size_t, std::size_t> check_obj(const std::string& text, const std::string& source,
                                              std::vector<MaterialLibrary>& libraries) {
  LineReader lines(text, true);
  std::vector<std::string_view> words;
  const auto fail = [&](const std::string& what) {
    throw InputError(source + ": line " + std::to_string(lines.line()) + ": " + what);
  };
  long long vertices = 0, texcoords = 0, normals = 0;
  std::size_t triangles = 0;
  while (lines.next(words)) {
    const std::string_view keyword = words[0];
    if (keyword == "v") {
      if (words.size() < 4 || words.size() > 8) fail("expected \"v x y z\" (optionally w, or r g b)");
      for (std::size_t k = 1; k < words.size(); ++k) {
        const auto value = parse_double(words[k]);
        if (!value) fail("vertex " + std::to_string(vertices + 1) + ": \"" + std::string(words[k]) + "\" is not a number");
        if (!std::isfinite(*value)) fail("vertex " + std::to_string(vertices + 1) + ": non-finite coordinate");
      }
      if (vertices == INT_MAX) fail("too many vertices");
      ++vertices;
    } else if (keyword == "vt" || keyword == "vn") {
      if (words.size() < 2) fail("expected numbers after \"" + std::string(keyword) + "\"");
      for (std::size_t k = 1; k < words.size(); ++k) {
        const auto value = parse_double(words[k]);
        if (!value || !std::isfinite(*value)) fail("\"" + std::string(words[k]) + "\" is not a finite number");
      }
      ++(keyword == "vt" ? texcoords : normals);
    } else if (keyword == "f") {
      if (words.size() < 4) fail("a face needs at least 3 corners, found " + std::to_string(words.size() - 1));
      for (std::size_t k = 1; k < words.size(); ++k) {
        const auto corner = obj_corner(words[k], vertices, texcoords, normals);
        if (const std::string* error = std::get_if<std::string>(&corner)) fail("face corner " + std::to_string(k) + ": " + *error);
      }
      triangles += words.size() - 3;
    } else if (keyword == "mtllib") {
      for (std::size_t k = 1; k < words.size(); ++k) libraries.push_back({std::string(words[k]), lines.line()});
    }
    // Groups (g, o), smoothing (s), materials (usemtl), lines (l), points (p),
    // free-form geometry: not part of the triangle surface, ignored.
  }
  return {static_cast<std::size_t>(vertices), triangles};
}

// Wavefront OBJ through tinyobjloader, which parses the corner forms and
// triangulates polygons (quads along their shorter diagonal, n-gons by ear
// clipping). Materials are not read: geometry only.
TriangleMesh parse_obj(const std::string& text, const std::string& source, std::vector<MaterialLibrary>& libraries) {
  const auto [expected_vertices, expected_triangles] = check_obj(text, source, libraries);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, std::string(), config)) {
    throw InputError(source + ": not a readable OBJ file: " + reader.Error());
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  // The check above and tinyobjloader must agree on what a vertex line is
  // (they split lines alike); if they do not, refuse rather than guess.
  if (attrib.vertices.size() != 3 * expected_vertices) {
    throw InputError(source + ": OBJ vertex lines that could not be read consistently (" +
                     std::to_string(attrib.vertices.size() / 3) + " read, " + std::to_string(expected_vertices) +
                     " expected)");
  }
  TriangleMesh mesh;
  mesh.vertices.reserve(expected_vertices);
  for (std::size_t i = 0; i < expected_vertices; ++i) {
    mesh.vertices.emplace_back(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
  }
  mesh.triangles.reserve(expected_triangles);
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const std::vector<tinyobj::index_t>& indices = shape.mesh.indices;
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
      std::array<int, 3> triangle{};
      for (int c = 0; c < 3; ++c) {
        const int index = indices[i + c].vertex_index;
        if (index < 0 || static_cast<std::size_t>(index) >= expected_vertices) {
          throw InputError(source + ": OBJ face index " + std::to_string(index) + " out of range after triangulation");
        }
        triangle[c] = index;
      }
      mesh.triangles.push_back(triangle);
    }
  }
  return mesh;
}

// ---------------------------------------------------------------- dispatch

enum class MeshFormat { ply, off, ascii_stl, binary_stl, obj, unknown };

MeshFormat detect_format(const std::string& bytes, const std::string& source) {
  if (has_ply_magic(bytes)) return MeshFormat::ply;
  // Binary STL headers may begin with "solid" too: the exact size decides.
  if (is_binary_stl_size(bytes)) return MeshFormat::binary_stl;
  std::size_t first = 0;
  for (;;) {
    while (first < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[first]))) ++first;
    if (first < bytes.size() && bytes[first] == '#') {
      first = bytes.find('\n', first);
      if (first == std::string::npos) first = bytes.size();
      continue;
    }
    break;
  }
  std::size_t end = first;
  while (end < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[end]))) ++end;
  const std::string_view word(bytes.data() + first, end - first);
  if (is_off_keyword(word)) return MeshFormat::off;
  if (word.size() == 5) {
    std::string lower(word);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == "solid") return MeshFormat::ascii_stl;
  }
  const std::string extension = lower_extension(source);
  if (extension == "ply") return MeshFormat::ply;
  if (extension == "off") return MeshFormat::off;
  if (extension == "stl") return MeshFormat::binary_stl;  // its parser explains the size mismatch
  // OBJ has no magic word: by its extension, or by a first keyword only OBJ uses.
  if (extension == "obj" || word == "v" || word == "mtllib" || word == "o" || word == "g") return MeshFormat::obj;
  return MeshFormat::unknown;
}

// Parses any supported format, a mesh without triangles included; the
// material libraries an OBJ file names are collected into `libraries`
// (other formats have none).
TriangleMesh parse_by_format(const std::string& bytes, const std::string& source,
                             std::vector<MaterialLibrary>& libraries) {
  switch (detect_format(bytes, source)) {
    case MeshFormat::ply: return parse_mesh_ply(bytes, source);
    case MeshFormat::off: return parse_off(bytes, source);
    case MeshFormat::ascii_stl: return parse_ascii_stl(bytes, source);
    case MeshFormat::binary_stl: return parse_binary_stl(bytes, source);
    case MeshFormat::obj: return parse_obj(bytes, source, libraries);
    case MeshFormat::unknown: break;
  }
  throw InputError(source + ": unknown mesh format (expected OFF, PLY, STL or OBJ, by content or extension)");
}

TriangleMesh parse_any_mesh(const std::string& bytes, const std::string& source, std::vector<MaterialLibrary>& libraries) {
  TriangleMesh mesh = parse_by_format(bytes, source, libraries);
  require_triangles(mesh, source);
  return mesh;
}

}  // namespace

TriangleMesh parse_mesh(const std::string& bytes, const std::string& source) {
  std::vector<MaterialLibrary> libraries;
  return parse_any_mesh(bytes, source, libraries);
}

TriangleMesh read_mesh(const std::string& path) {
  if (path == "-") return parse_mesh(read_file(path), input_name(path));
  std::vector<MaterialLibrary> libraries;
  TriangleMesh mesh = parse_any_mesh(read_file(path), path, libraries);
  // Downloaded OBJ files often name a material file they came without; the
  // geometry does not need it.
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (const MaterialLibrary& library : libraries) {
    std::error_code error;
    if (!std::filesystem::exists(folder / library.name, error)) {
      std::fprintf(stderr, "note: %s: line %d: material file \"%s\" not found; ignored (only the geometry is read)\n",
                   path.c_str(), library.line, library.name.c_str());
    }
  }
  return mesh;
}

}  // namespace tg
