// libFuzzer target: the grasps reader (lib/grasp): the JSON parse with the
// format/version check that read_grasps does, then grasps_from_json.
#include "core/error.h"
#include "core/json_io.h"
#include "fuzz_input.h"
#include "grasp/grasp.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    // Version 1 is the grasps document version read_grasps accepts.
    const tg::JsonDocument document = tg::JsonDocument::parse(tg::fuzz::as_string(data, size), "fuzz.json", "grasps", 1);
    tg::grasps_from_json(document);
  } catch (const tg::InputError&) {
  }
  return 0;
}
