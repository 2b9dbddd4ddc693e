#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <vector>

#include "core/parallel.h"

namespace tg {
namespace {

TEST(OnThreads, RunsEveryIndexOnce) {
  for (std::size_t count : {1u, 2u, 5u}) {
    std::vector<std::atomic<int>> runs(count);
    on_threads(count, [&](std::size_t t) { ++runs[t]; });
    for (std::size_t t = 0; t < count; ++t) EXPECT_EQ(runs[t].load(), 1) << count << " threads, index " << t;
  }
}

TEST(OnThreadsTakingItems, RunsEveryItemOnceWithAThreadIndexInRange) {
  for (std::size_t count : {1u, 2u, 5u}) {
    for (std::size_t items : {0u, 1u, 3u, 100u}) {
      std::vector<std::atomic<int>> runs(items);
      std::atomic<bool> index_in_range{true};
      on_threads_taking_items(count, items, [&](std::size_t t, std::size_t item) {
        if (t >= count) index_in_range = false;
        ++runs[item];
      });
      EXPECT_TRUE(index_in_range) << count << " threads";
      for (std::size_t i = 0; i < items; ++i) EXPECT_EQ(runs[i].load(), 1) << count << " threads, item " << i;
    }
  }
}

}  // namespace
}  // namespace tg
