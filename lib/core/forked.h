#pragma once
// Independent pieces of work run in child processes at the same time, for a
// library whose global state forbids threads (ODE here is built without
// thread-local collision data). Each child starts as a copy of the caller,
// so a piece of work sees exactly what it would have seen run in place, and
// its answer (a short text) comes back through a pipe.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tg {

// Runs work(i) for i = 0 .. count - 1, at most `at_once` at a time, each in a
// child process, and returns their answers in the order of i. An answer is
// missing where the child did not end normally (it threw, crashed or could
// not be started): the caller runs that piece in place, so that its error
// surfaces as it would have without children. at_once <= 1 starts no child
// and runs nothing: every answer is missing.
std::vector<std::optional<std::string>> run_forked(std::size_t count, std::size_t at_once,
                                                   const std::function<std::string(std::size_t)>& work);

}  // namespace tg
