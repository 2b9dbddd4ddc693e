#include "viz/gnuplot.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/file_io.h"

extern char** environ;

namespace tg {

namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string first_error_line(const std::string& log) {
  std::istringstream lines(log);
  std::string line, first;
  while (std::getline(lines, line)) {
    if (line.find_first_not_of(" \t^") == std::string::npos) continue;
    if (first.empty()) first = line;
    // gnuplot echoes the offending line first; its message follows.
    if (line.find("error") != std::string::npos || line.find("rror:") != std::string::npos) return line;
  }
  return first.empty() ? "no message" : first;
}

}  // namespace

const std::string& gnuplot_output_placeholder() {
  static const std::string name = "picture.out";
  return name;
}

std::string terminal_for(const std::string& output_path, int width, int height) {
  const std::string size = " size " + std::to_string(width) + "," + std::to_string(height);
  if (output_path == "-" || ends_with(output_path, ".png")) {
    return "pngcairo" + size + " font 'DejaVu Sans,11' noenhanced";
  }
  if (ends_with(output_path, ".svg")) return "svg" + size + " font 'DejaVu Sans,11' noenhanced";
  throw InputError(output_path + ": unknown picture type; the name must end in .png or .svg");
}

void run_gnuplot(const std::string& script, const std::string& output_path, const std::string& gnuplot) {
  const TemporaryFolder folder("touchgrasp-gnuplot");
  const std::string script_path = folder.path() + "/picture.gp";
  const std::string log_path = folder.path() + "/gnuplot.log";
  {
    std::ofstream out(script_path, std::ios::binary);
    out << script;
    if (!out.flush()) throw WorkError(script_path + ": cannot write the gnuplot script");
  }

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // gnuplot resolves `set output` relative to its working folder.
  std::string folder_literal;
  for (char c : folder.path()) folder_literal += c == '\'' ? std::string("''") : std::string(1, c);
  std::vector<std::string> arguments = {gnuplot, "-e", "cd '" + folder_literal + "'", script_path};
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, gnuplot.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    throw WorkError("cannot run gnuplot '" + gnuplot + "': " + std::strerror(spawned) +
                    " (install gnuplot-nox, or give --gnuplot PATH)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw WorkError("gnuplot '" + gnuplot + "': waitpid failed: " + std::strerror(errno));
  }
  std::string log;
  {
    std::ifstream in(log_path, std::ios::binary);
    log.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string picture_path = folder.path() + "/" + gnuplot_output_placeholder();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw WorkError(output_path + ": gnuplot failed: " + first_error_line(log));
  }
  std::error_code error;
  if (!std::filesystem::exists(picture_path, error) || std::filesystem::file_size(picture_path, error) == 0) {
    throw WorkError(output_path + ": gnuplot wrote no picture: " + first_error_line(log));
  }
  write_file_atomically(output_path, read_file(picture_path));
}

}  // namespace tg
