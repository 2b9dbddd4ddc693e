#include "core/forked.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <iostream>

namespace tg {

namespace {

struct Child {
  pid_t pid = -1;
  int pipe_read = -1;
  std::size_t index = 0;
};

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// In the child: the answer, then _exit, so that nothing of the caller's
// (buffered output, destructors, atexit handlers) runs a second time.
[[noreturn]] void answer_and_exit(int fd, const std::function<std::string(std::size_t)>& work, std::size_t i) {
  int status = 1;
  try {
    status = write_all(fd, work(i)) ? 0 : 1;
  } catch (...) {
    status = 1;
  }
  ::close(fd);
  ::_exit(status);
}

Child start(const std::function<std::string(std::size_t)>& work, std::size_t i) {
  Child child;
  child.index = i;
  int fds[2];
  if (::pipe(fds) != 0) return child;
  // What the caller buffered would otherwise be written by the child too.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    answer_and_exit(fds[1], work, i);
  }
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    return child;
  }
  child.pid = pid;
  child.pipe_read = fds[0];
  return child;
}

// Reads the child's whole answer (until it closes the pipe), then reaps it.
std::optional<std::string> finish(const Child& child) {
  if (child.pid < 0) return std::nullopt;
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(child.pipe_read, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(child.pipe_read);
  int status = 0;
  while (::waitpid(child.pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return text;
}

}  // namespace

std::vector<std::optional<std::string>> run_forked(std::size_t count, std::size_t at_once,
                                                   const std::function<std::string(std::size_t)>& work) {
  std::vector<std::optional<std::string>> answers(count);
  if (at_once <= 1) return answers;
  // Batches of at_once: the pieces are short and alike, so the children of
  // a batch end at about the same time.
  for (std::size_t first = 0; first < count; first += at_once) {
    std::vector<Child> children;
    for (std::size_t i = first; i < count && i < first + at_once; ++i) children.push_back(start(work, i));
    for (const Child& child : children) answers[child.index] = finish(child);
  }
  return answers;
}

}  // namespace tg
