// libFuzzer target: the faces reader (lib/faces): the JSON parse with the
// format/version check that read_faces does, then faces_from_json.
#include "core/error.h"
#include "core/json_io.h"
#include "faces/faces.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    // Version 1 is the faces document version read_faces accepts.
    const tg::JsonDocument document = tg::JsonDocument::parse(tg::fuzz::as_string(data, size), "fuzz.json", "faces", 1);
    tg::faces_from_json(document);
  } catch (const tg::InputError&) {
  }
  return 0;
}
