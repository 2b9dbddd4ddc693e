#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <utility>
#include <vector>

#include "core/parallel.h"
#include "core/random.h"

namespace tg {
namespace {

TEST(OnThreads, RunsEveryIndexOnce) {
  for (std::size_t count : {1u, 2u, 5u}) {
    std::vector<std::atomic<int>> runs(count);
    on_threads(count, [&](std::size_t t) { ++runs[t]; });
    for (std::size_t t = 0; t < count; ++t) EXPECT_EQ(runs[t].load(), 1) << count << " threads, index " << t;
  }
}

// Keys with many repeated first members, told apart by the second: a
// strict total order whose sorted sequence is unique.
std::vector<std::pair<int, int>> shuffled_keys(std::size_t size) {
  Random random(11);
  std::vector<std::pair<int, int>> keys;
  for (std::size_t i = 0; i < size; ++i) keys.emplace_back(static_cast<int>(random.index(7)), static_cast<int>(i));
  for (std::size_t i = size; i > 1; --i) std::swap(keys[i - 1], keys[random.index(i)]);
  return keys;
}

TEST(SortOnThreads, GivesStdSortsOrderOnEveryThreadCount) {
  const auto less = [](const std::pair<int, int>& x, const std::pair<int, int>& y) { return x < y; };
  for (std::size_t size : {0u, 1u, 2u, 3u, 17u, 1000u}) {
    std::vector<std::pair<int, int>> expected = shuffled_keys(size);
    std::sort(expected.begin(), expected.end(), less);
    for (std::size_t threads : {1u, 2u, 3u, 4u, 7u}) {
      std::vector<std::pair<int, int>> keys = shuffled_keys(size);
      sort_on_threads(keys, less, threads);
      EXPECT_EQ(keys, expected) << size << " items on " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace tg
