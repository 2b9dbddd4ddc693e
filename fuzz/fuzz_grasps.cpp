// libFuzzer target: the grasps reader (lib/grasp): the JSON parse with the
// format/version check that read_grasps does, then grasps_from_json.
#include "fuzz_input.h"
#include "grasp/grasp.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tg::fuzz::run_reader([&] {
    // Version 1 is the grasps document version read_grasps accepts.
    tg::grasps_from_json(tg::fuzz::as_document(data, size, "grasps", 1));
  });
}
