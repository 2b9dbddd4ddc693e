// libFuzzer target: the faces reader (lib/faces): the JSON parse with the
// format/version check that read_faces does, then faces_from_json.
#include "faces/faces.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tg::fuzz::run_reader([&] {
    // Version 1 is the faces document version read_faces accepts.
    tg::faces_from_json(tg::fuzz::as_document(data, size, "faces", 1));
  });
}
