#pragma once
// Work shared between threads whose result does not depend on how many
// there are: each thread writes only its own slots (filter-grasps' pairs,
// extract-faces' neighbour searches and normal fits).

#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace tg {

// Runs work(t) for t = 0 .. count - 1, each on a thread of its own (the
// calling thread takes t = 0), and returns when all are done. work must not
// throw: an exception on another thread ends the process (std::terminate),
// so inputs are checked before the work is shared.
template <typename Work>
void on_threads(std::size_t count, const Work& work) {
  std::vector<std::thread> workers;
  for (std::size_t t = 1; t < count; ++t) workers.emplace_back([&work, t] { work(t); });
  work(std::size_t{0});
  for (std::thread& worker : workers) worker.join();
}

// Runs work(t, item) for item = 0 .. item_count - 1 on `count` threads
// (t = the thread's index, for working space of its own). A thread that is
// done takes the next item not yet taken, so items of very different cost
// still keep every thread busy; the caller makes the result independent of
// which thread ran which item (each item writes only its own slots).
template <typename Work>
void on_threads_taking_items(std::size_t count, std::size_t item_count, const Work& work) {
  std::atomic<std::size_t> next_item{0};
  on_threads(count, [&](std::size_t t) {
    for (std::size_t item = next_item++; item < item_count; item = next_item++) work(t, item);
  });
}

}  // namespace tg
