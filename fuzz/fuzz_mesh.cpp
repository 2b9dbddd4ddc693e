// libFuzzer target: tg::parse_mesh (OFF, PLY, ascii and binary STL, OBJ,
// chosen by content). The first byte picks the source name, so the extension fallback
// of the format detection is fuzzed too.
#include "core/mesh_io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const kNames[] = {"fuzz.off", "fuzz.ply", "fuzz.stl", "fuzz", "fuzz.obj"};
  if (size == 0) return 0;
  const char* name = kNames[data[0] % 5];
  return tg::fuzz::run_reader([&] {
    tg::parse_mesh(tg::fuzz::as_string(data + 1, size - 1), name);
  });
}
