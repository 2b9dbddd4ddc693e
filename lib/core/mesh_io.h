#pragma once
// Triangle meshes in: OFF, PLY, STL (ascii and binary), Wavefront OBJ
// (through tinyobjloader); chosen by content (magic) first and file extension
// second. Polygons with more than three corners are fanned into triangles
// (OBJ's by tinyobjloader: quads along the shorter diagonal, n-gons by ear
// clipping). Out: PLY (core/ply_io.h).

#include <string>

#include "core/mesh.h"

namespace tg {

// Throws InputError naming the file and the line/element for anything
// malformed: bad counts, indices out of range, non-finite coordinates,
// truncated data, an empty mesh. read_mesh prints a note on stderr for a
// material file an OBJ names but that is missing (materials are not read).
TriangleMesh read_mesh(const std::string& path);
TriangleMesh parse_mesh(const std::string& bytes, const std::string& source);

}  // namespace tg
