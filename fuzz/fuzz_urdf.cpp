// libFuzzer target: tg::RobotModel::load on a fuzzed URDF joined with the
// default hand profile (data/hands/frh4.json), through a scratch file.
#include "fuzz_input.h"
#include "hand/hand_profile.h"
#include "robot/robot_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const tg::HandProfile hand = tg::read_hand_profile(tg::default_hand_profile_path());
  static tg::fuzz::ScratchFile scratch(".urdf");
  return tg::fuzz::run_reader([&] {
    tg::RobotModel::load(scratch.write(data, size), hand);
  });
}
