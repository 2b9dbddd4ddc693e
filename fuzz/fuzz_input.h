#pragma once
// Shared by the libFuzzer targets: the reader under test may throw
// tg::InputError (that is the contract for bad input); anything else that
// escapes (another exception, a sanitizer report, an abort) is a bug the
// fuzzer reports as a crash.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "core/json_io.h"

namespace tg::fuzz {

// Readers that only take a path get the input through one temporary file per
// fuzzing process, rewritten for every input (mkstemp: parallel fuzzers never
// share it).
class ScratchFile {
 public:
  explicit ScratchFile(const char* suffix) {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr ? tmp : "/tmp") + "/tg-fuzz-XXXXXX" + suffix;
    const int fd = ::mkstemps(pattern.data(), static_cast<int>(std::string(suffix).size()));
    if (fd < 0) std::abort();
    ::close(fd);
    path_ = pattern;
  }
  ~ScratchFile() { std::remove(path_.c_str()); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::FILE* file = std::fopen(path_.c_str(), "wb");
    if (file == nullptr) std::abort();
    if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
    if (std::fclose(file) != 0) std::abort();
    return path_;
  }

 private:
  std::string path_;
};

inline std::string as_string(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// The input as a JSON document of `format` and `version`, parsed and checked
// as the document readers do (JsonDocument::parse).
inline JsonDocument as_document(const std::uint8_t* data, std::size_t size, const std::string& format, int version) {
  return JsonDocument::parse(as_string(data, size), "fuzz.json", format, version);
}

// Runs `read` (the reader under test) on one input, the body of every
// LLVMFuzzerTestOneInput: the InputError of bad input ends it quietly,
// anything else escapes to the fuzzer.
template <class Read>
int run_reader(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace tg::fuzz
