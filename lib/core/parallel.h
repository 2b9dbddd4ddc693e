#pragma once
// Work shared between threads whose result does not depend on how many
// there are: each thread writes only its own slots (filter-grasps' pairs,
// extract-faces' neighbour searches and normal fits).

#include <algorithm>
#include <cstddef>
#include <iterator>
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

// Sorts `items` by `less` on `count` threads: each sorts a contiguous block,
// then the sorted blocks are merged pairwise. `less` must be a strict total
// order (no two items equivalent), so that the sorted sequence is unique:
// the same for every thread count and the same as std::sort's.
template <typename T, typename Less>
void sort_on_threads(std::vector<T>& items, const Less& less, std::size_t count) {
  const std::size_t n = items.size();
  count = std::max<std::size_t>(1, std::min(count, n / 2 + 1));
  std::vector<std::size_t> bounds(count + 1);
  for (std::size_t t = 0; t <= count; ++t) bounds[t] = t * n / count;
  on_threads(count, [&](std::size_t t) {
    std::sort(items.begin() + bounds[t], items.begin() + bounds[t + 1], less);
  });
  std::vector<T> merged;
  while (bounds.size() > 2) {
    merged.resize(n);
    std::vector<std::size_t> next{0};
    for (std::size_t b = 0; b + 1 < bounds.size(); b += 2) {
      const std::size_t first = bounds[b], middle = bounds[b + 1];
      const std::size_t last = b + 2 < bounds.size() ? bounds[b + 2] : middle;
      std::merge(std::make_move_iterator(items.begin() + first), std::make_move_iterator(items.begin() + middle),
                 std::make_move_iterator(items.begin() + middle), std::make_move_iterator(items.begin() + last),
                 merged.begin() + first, less);
      next.push_back(last);
    }
    items.swap(merged);
    bounds = std::move(next);
  }
}

}  // namespace tg
