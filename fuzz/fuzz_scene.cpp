// libFuzzer target: tg::parse_scene. Relative paths resolve against the
// bundled data folder, so seeds that name data/objects/... reach the checks
// behind the path resolution.
#include "fuzz_input.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string base_folder = tg::data_directory() + "/scenes";
  return tg::fuzz::run_reader([&] {
    const tg::Scene scene = tg::parse_scene(tg::fuzz::as_string(data, size), "fuzz.json", base_folder);
    tg::scene_to_json(scene);
  });
}
