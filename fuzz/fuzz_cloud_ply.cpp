// libFuzzer target: tg::parse_cloud_ply (oriented cloud PLY, ascii and binary).
#include "core/ply_io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tg::fuzz::run_reader([&] {
    tg::parse_cloud_ply(tg::fuzz::as_string(data, size), "fuzz.ply");
  });
}
