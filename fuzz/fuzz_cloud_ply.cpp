// libFuzzer target: tg::parse_cloud_ply (oriented cloud PLY, ascii and binary).
#include "core/error.h"
#include "core/ply_io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tg::parse_cloud_ply(tg::fuzz::as_string(data, size), "fuzz.ply");
  } catch (const tg::InputError&) {
  }
  return 0;
}
