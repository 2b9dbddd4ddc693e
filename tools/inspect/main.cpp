// inspect FILE [-o SUMMARY.json] [--kind auto|cloud|mesh|scene|hand-profile|json]
// Reads any touchgrasp file with the reader the tools use, validates it and
// prints an `inspect-summary` JSON document (counts, bounds, properties; for
// meshes whether they are closed, outward solids). A bad file: exit 2 with
// the reader's message, naming the file.

#include "core/json_io.h"
#include "core/tool.h"
#include "summary.h"

int main(int argc, char** argv) {
  tg::Tool tool("inspect",
                "Validates a touchgrasp file (cloud PLY, mesh OFF/PLY/STL/OBJ, scene, hand profile, any JSON document) "
                "and prints a JSON summary.");
  std::string path;
  std::string output = "-";
  std::string kind = "auto";
  tool.add_input(path, "FILE", "the file to inspect");
  CLI::App& app = tool.app();
  app.add_option("-o,--output", output, "summary document ('-' for stdout)")->capture_default_str();
  app.add_option("--kind", kind,
                 "how to read FILE: auto (from its content), cloud, mesh, scene, hand-profile, json")
      ->capture_default_str();

  return tool.run(argc, argv, [&] {
    const tg::Json summary = tg::inspect_file(path, tg::inspect_kind_from_name(kind));
    tg::write_json(output, summary);
    return 0;
  });
}
