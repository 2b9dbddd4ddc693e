#include "core/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/error.h"

namespace tg {

namespace {

std::string errno_text(int error) { return std::strerror(error); }

// Reads fd to its end, refusing more than max_bytes. Returns errno or 0.
int read_all(int fd, std::size_t max_bytes, std::string& contents, bool& too_large) {
  char buffer[1 << 16];
  too_large = false;
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return 0;
    if (contents.size() + static_cast<std::size_t>(n) > max_bytes) {
      too_large = true;
      return 0;
    }
    contents.append(buffer, static_cast<std::size_t>(n));
  }
}

// Writes all of contents to fd. Returns errno or 0.
int write_all(int fd, const std::string& contents) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return 0;
}

[[noreturn]] void fail_write(const std::string& target, const std::string& what, int error) {
  throw WorkError(target + ": cannot write: " + what + (error != 0 ? ": " + errno_text(error) : std::string()));
}

// Devices, pipes and sockets cannot be replaced by a rename (and must not be:
// renaming over /dev/null would destroy it), so they are written in place.
void write_in_place(const std::string& path, const std::string& contents) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) fail_write(path, "cannot open", errno);
  int error = write_all(fd, contents);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) fail_write(path, "write failed", error);
}

std::string folder_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string base_name_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

std::string input_name(const std::string& path) { return path == "-" ? std::string("<stdin>") : path; }

std::string output_name(const std::string& path) { return path == "-" ? std::string("<stdout>") : path; }

std::string read_file(const std::string& path, std::size_t max_bytes) {
  const std::string name = input_name(path);
  int fd = STDIN_FILENO;
  if (path != "-") {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(name + ": cannot read: " + errno_text(errno));
  }
  std::string contents;
  struct stat status {};
  int error = 0;
  if (::fstat(fd, &status) != 0) {
    error = errno;
  } else if (S_ISDIR(status.st_mode)) {
    error = EISDIR;
  } else if (S_ISREG(status.st_mode) && static_cast<std::uint64_t>(status.st_size) > max_bytes) {
    if (fd != STDIN_FILENO) ::close(fd);
    throw InputError(name + ": file is larger than the limit of " + std::to_string(max_bytes) + " bytes");
  }
  bool too_large = false;
  if (error == 0) {
    // The size of a regular file is known: one allocation. Other files
    // (pipes, stdin) grow as they arrive, never beyond max_bytes.
    if (S_ISREG(status.st_mode)) contents.reserve(static_cast<std::size_t>(status.st_size));
    error = read_all(fd, max_bytes, contents, too_large);
  }
  if (fd != STDIN_FILENO) ::close(fd);
  if (error != 0) throw InputError(name + ": cannot read: " + errno_text(error));
  if (too_large) throw InputError(name + ": file is larger than the limit of " + std::to_string(max_bytes) + " bytes");
  return contents;
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  if (path.empty()) throw WorkError("cannot write: empty output file name");
  if (path == "-") {
    std::fflush(stdout);
    const int error = write_all(STDOUT_FILENO, contents);
    if (error != 0) fail_write("<stdout>", "write failed", error);
    return;
  }
  struct stat status {};
  if (::stat(path.c_str(), &status) == 0) {
    if (S_ISDIR(status.st_mode)) fail_write(path, "it is a folder", 0);
    if (!S_ISREG(status.st_mode)) {
      write_in_place(path, contents);
      return;
    }
  }

  // A unique temporary name in the target's folder (rename is atomic only
  // within one file system). The counter separates threads of one process.
  static std::atomic<std::uint64_t> counter{0};
  const std::string folder = folder_of(path);
  const std::string prefix = folder + "/." + base_name_of(path) + ".tmp." + std::to_string(::getpid()) + ".";
  std::string temp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp = prefix + std::to_string(counter.fetch_add(1));
    fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) fail_write(path, "cannot create a temporary file in " + folder, errno);
  }
  if (fd < 0) fail_write(path, "cannot create a temporary file in " + folder, EEXIST);

  int error = write_all(fd, contents);
  std::string step = "write failed";
  if (error == 0 && ::fsync(fd) != 0) {
    error = errno;
    step = "fsync failed";
  }
  if (::close(fd) != 0 && error == 0) {
    error = errno;
    step = "close failed";
  }
  if (error == 0 && ::rename(temp.c_str(), path.c_str()) != 0) {
    error = errno;
    step = "rename failed";
  }
  if (error != 0) {
    ::unlink(temp.c_str());
    fail_write(path, step, error);
  }
  // Make the rename itself durable; a folder that cannot be synced (some
  // file systems refuse) does not make the finished output wrong.
  const int folder_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder_fd >= 0) {
    ::fsync(folder_fd);
    ::close(folder_fd);
  }
}

std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot + 1);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

TemporaryFolder::TemporaryFolder(const std::string& prefix) {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/" + prefix + "-XXXXXX";
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (::mkdtemp(buffer.data()) == nullptr) {
    throw WorkError(pattern + ": cannot create a temporary folder: " + errno_text(errno));
  }
  path_ = buffer.data();
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ignored;
  std::filesystem::permissions(path_, std::filesystem::perms::owner_all, ignored);
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace tg
