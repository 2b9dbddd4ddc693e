#pragma once
// What `inspect` says about a touchgrasp file: it reads the file with the
// reader every tool uses (so a file inspect accepts, the tools accept, and an
// error names the file exactly as a tool would) and summarises it as an
// `inspect-summary` JSON document: counts, bounds, properties, and for
// meshes whether they are closed solids.

#include <string>

#include "core/cloud.h"
#include "core/json_io.h"
#include "core/mesh.h"

namespace tg {

enum class InspectKind { automatic, cloud, mesh, scene, hand_profile, json };

// "auto", "cloud", "mesh", "scene", "hand-profile", "json"; InputError otherwise.
InspectKind inspect_kind_from_name(const std::string& name);

// Reads `path` as `kind` (automatic: PLY with faces or OFF/STL = mesh, other
// PLY = cloud, JSON by its "format" field) and returns the summary document.
// Throws InputError with the reader's message for a bad file.
Json inspect_file(const std::string& path, InspectKind kind);

Json summarize_cloud(const OrientedCloud& cloud);
Json summarize_mesh(const TriangleMesh& mesh);

}  // namespace tg
