#pragma once
// Whole-file reads and atomic writes. An output appears whole or not at all:
// it is written to a temporary file in the target folder and renamed over the
// target only once complete. "-" means stdin / stdout.

#include <string>

namespace tg {

// Reads a whole file (or stdin for "-"). Refuses files larger than
// max_bytes. Throws InputError naming the file.
std::string read_file(const std::string& path, std::size_t max_bytes = std::size_t(1) << 32);

// Writes `contents` to `path` atomically (temp file + fsync + rename). Throws
// WorkError naming the file when the folder is not writable or the disk full;
// nothing is left behind on failure.
void write_file_atomically(const std::string& path, const std::string& contents);

// A path as messages name it: "<stdin>" (input_name) or "<stdout>"
// (output_name) for "-", else the path itself.
std::string input_name(const std::string& path);
std::string output_name(const std::string& path);

// The extension of a path's file name, lower-case and without the dot, ""
// when it has none: "data/Bunny.PLY" -> "ply".
std::string lower_extension(const std::string& path);

// A fresh private folder under TMPDIR (or /tmp), named `prefix`-XXXXXX and
// removed with everything in it on destruction (its permissions restored
// first, so that a folder made read-only, as tests do, still goes). Throws
// WorkError when it cannot be created.
class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::string& prefix);
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::string& path() const { return path_; }
  // `name` inside the folder.
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace tg
