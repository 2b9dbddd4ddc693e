// libFuzzer target: the Wavefront OBJ reader alone (tg::parse_mesh of a .obj:
// the strict line check, then tinyobjloader's parse and triangulation).
#include "core/mesh_io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tg::fuzz::run_reader([&] {
    tg::parse_mesh(tg::fuzz::as_string(data, size), "fuzz.obj");
  });
}
