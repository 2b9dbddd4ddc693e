#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>

#include "core/error.h"
#include "core/file_io.h"
#include "support/expect_throw.h"
#include "support/temp_folder.h"

namespace tg {
namespace {

TEST(CoreFileIo, WritesAndReadsBackWithoutLeavingTemporaries) {
  testing::TempFolder folder;
  const std::string path = folder.file("out.bin");
  std::string contents("binary\0data\n", 12);
  write_file_atomically(path, contents);
  EXPECT_EQ(read_file(path), contents);
  // Overwriting replaces the whole file.
  write_file_atomically(path, "short");
  EXPECT_EQ(read_file(path), "short");
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"out.bin"});
}

TEST(CoreFileIo, RelativePathInTheCurrentFolder) {
  testing::TempFolder folder;
  char previous[4096];
  ASSERT_NE(::getcwd(previous, sizeof previous), nullptr);
  ASSERT_EQ(::chdir(folder.path().c_str()), 0);
  write_file_atomically("relative.txt", "x");
  const std::string read = read_file("relative.txt");
  ASSERT_EQ(::chdir(previous), 0);
  EXPECT_EQ(read, "x");
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"relative.txt"});
}

TEST(CoreFileIo, EmptyContentsGiveAnEmptyFile) {
  testing::TempFolder folder;
  write_file_atomically(folder.file("empty"), "");
  EXPECT_EQ(read_file(folder.file("empty")), "");
}

TEST(CoreFileIo, MissingFolderIsAWorkErrorNamingTheTarget) {
  testing::TempFolder folder;
  const std::string path = folder.file("no/such/folder/out.json");
  TG_EXPECT_THROW_WITH(write_file_atomically(path, "x"), WorkError, path + ": cannot write");
  EXPECT_TRUE(folder.entries().empty());
}

// Returns the exit status of `check` run in a child process; as root the
// child first becomes the unprivileged user 65534 so permissions apply.
int in_unprivileged_child(const std::function<bool()>& check) {
  const pid_t child = ::fork();
  if (child == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(3);
    bool ok = false;
    try {
      ok = check();
    } catch (...) {
      ok = false;
    }
    ::_exit(ok ? 0 : 1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 4;
}

TEST(CoreFileIo, UnwritableFolderLeavesNothing) {
  testing::TempFolder folder;
  ASSERT_EQ(::chmod(folder.path().c_str(), 0755), 0);
  const std::string locked = folder.file("locked");
  ASSERT_EQ(::mkdir(locked.c_str(), 0555), 0);
  const std::string target = locked + "/out.ply";
  const int status = in_unprivileged_child([&] {
    try {
      write_file_atomically(target, "x");
    } catch (const WorkError& e) {
      return std::string(e.what()).find(target + ": cannot write") != std::string::npos;
    }
    return false;
  });
  EXPECT_EQ(status, 0) << "3: could not drop privileges, 1: no WorkError naming the target";
  EXPECT_TRUE(std::filesystem::is_empty(locked));
}

TEST(CoreFileIo, ReadOnlyTargetInWritableFolderIsReplaced) {
  // Like mv: the folder's permission decides, not the old file's.
  testing::TempFolder folder;
  const std::string path = folder.file("old.json");
  write_file_atomically(path, "old");
  ASSERT_EQ(::chmod(path.c_str(), 0444), 0);
  write_file_atomically(path, "new");
  EXPECT_EQ(read_file(path), "new");
}

TEST(CoreFileIo, TargetThatIsAFolderIsRefused) {
  testing::TempFolder folder;
  TG_EXPECT_THROW_WITH(write_file_atomically(folder.path(), "x"), WorkError, folder.path() + ": cannot write");
  EXPECT_TRUE(folder.entries().empty());
}

TEST(CoreFileIo, FullDeviceIsAWorkErrorAndNoTemporaryInDev) {
  // /dev/full accepts open and fails every write with ENOSPC. A character
  // device is written in place (a rename over it would replace the device).
  struct stat status {};
  if (::stat("/dev/full", &status) != 0) GTEST_SKIP() << "no /dev/full";
  TG_EXPECT_THROW_WITH(write_file_atomically("/dev/full", "some bytes"), WorkError, "/dev/full: cannot write");
  ASSERT_EQ(::stat("/dev/full", &status), 0);
  EXPECT_TRUE(S_ISCHR(status.st_mode));
  for (const auto& entry : std::filesystem::directory_iterator("/dev")) {
    EXPECT_EQ(entry.path().filename().string().find(".full.tmp."), std::string::npos) << entry.path();
  }
}

TEST(CoreFileIo, DevNullStaysADevice) {
  write_file_atomically("/dev/null", "discarded");
  struct stat status {};
  ASSERT_EQ(::stat("/dev/null", &status), 0);
  EXPECT_TRUE(S_ISCHR(status.st_mode));
}

TEST(CoreFileIo, ReadErrorsAreInputErrorsNamingTheFile) {
  testing::TempFolder folder;
  TG_EXPECT_THROW_WITH(read_file(folder.file("missing.json")), InputError, folder.file("missing.json") + ": cannot read");
  TG_EXPECT_THROW_WITH(read_file(folder.path()), InputError, folder.path() + ": cannot read");
  write_file_atomically(folder.file("ten"), "0123456789");
  EXPECT_EQ(read_file(folder.file("ten"), 10), "0123456789");
  TG_EXPECT_THROW_WITH(read_file(folder.file("ten"), 9), InputError, folder.file("ten") + ": file is larger than");
}

}  // namespace
}  // namespace tg
