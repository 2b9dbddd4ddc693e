#pragma once
// Work shared between threads whose result does not depend on how many
// there are: each thread writes only its own slots (filter-grasps' pairs,
// extract-faces' neighbour searches and normal fits).

#include <cstddef>
#include <thread>
#include <vector>

namespace tg {

// Runs work(t) for t = 0 .. count - 1, each on a thread of its own (the
// calling thread takes t = 0), and returns when all are done.
template <typename Work>
void on_threads(std::size_t count, const Work& work) {
  std::vector<std::thread> workers;
  for (std::size_t t = 1; t < count; ++t) workers.emplace_back([&work, t] { work(t); });
  work(std::size_t{0});
  for (std::thread& worker : workers) worker.join();
}

}  // namespace tg
