// libFuzzer target: tg::read_hand_profile (only a path-based reader exists,
// so the input goes through a scratch file).
#include "fuzz_input.h"
#include "hand/hand_profile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static tg::fuzz::ScratchFile scratch(".json");
  return tg::fuzz::run_reader([&] {
    tg::read_hand_profile(scratch.write(data, size));
  });
}
