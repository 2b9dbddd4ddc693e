#pragma once
// The three ways a touchgrasp run can end badly, one exception type each, so
// a tool maps them onto the exit status of the design (docs/conventions.md):
//   InputError  bad usage or an unreadable / invalid input file  -> exit 2
//   WorkError   the work itself failed (e.g. the simulation diverged) -> exit 1
// A broken assumption of the developer is not an exception: TG_DEMAND aborts.
// Every message names the file (and where possible the line or element) and
// says what was expected.

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace tg {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class WorkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws InputError("<source>: <what>") unless condition holds.
inline void require_input(bool condition, const std::string& source, const std::string& what) {
  if (!condition) throw InputError(source + ": " + what);
}

// A number as error messages print it (the stream's default: 6 significant digits).
std::string number_text(double value);

}  // namespace tg

#define TG_DEMAND(condition)                                                            \
  do {                                                                                  \
    if (!(condition)) {                                                                 \
      std::fprintf(stderr, "%s:%d: internal error: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                     \
    }                                                                                   \
  } while (false)
