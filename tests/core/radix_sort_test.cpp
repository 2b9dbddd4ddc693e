#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "core/radix_sort.h"
#include "core/random.h"

namespace tg {
namespace {

using Item = std::pair<std::uint64_t, std::size_t>;  // key, position before the sort

// Keys drawn by `draw`, each item remembering where it stood.
template <typename Draw>
std::vector<Item> items_with_keys(std::size_t size, const Draw& draw) {
  std::vector<Item> items;
  for (std::size_t i = 0; i < size; ++i) items.emplace_back(draw(), i);
  return items;
}

void expect_stable_sort_order(std::vector<Item> items, const char* what) {
  std::vector<Item> expected = items;
  std::stable_sort(expected.begin(), expected.end(), [](const Item& x, const Item& y) { return x.first < y.first; });
  stable_sort_by_key(items, [](const Item& item) { return item.first; });
  EXPECT_EQ(items, expected) << what;
}

TEST(StableSortByKey, GivesStdStableSortsOrder) {
  Random random(5);
  const auto full = [&] { return (random.index(1u << 31) << 33) ^ (random.index(1u << 31) << 2) ^ random.index(4); };
  for (std::size_t size : {0u, 1u, 2u, 3u, 1000u}) {
    expect_stable_sort_order(items_with_keys(size, full), "keys over all 8 bytes");
    // Many equal keys: their order before the sort must be kept.
    expect_stable_sort_order(items_with_keys(size, [&] { return std::uint64_t{random.index(5)}; }), "repeated keys");
    // Keys apart in their top byte only, and in one middle byte only: the
    // bytes all keys share are skipped, the others still sorted.
    expect_stable_sort_order(items_with_keys(size, [&] { return std::uint64_t{random.index(256)} << 56; }), "top byte");
    expect_stable_sort_order(items_with_keys(size, [&] { return (std::uint64_t{random.index(3)} << 24) | 0x5a; }),
                             "one middle byte");
  }
}

TEST(StableSortByKey, AllKeysEqualKeepTheOrder) {
  std::vector<Item> items = items_with_keys(50, [] { return std::uint64_t{0x0123456789abcdef}; });
  const std::vector<Item> before = items;
  stable_sort_by_key(items, [](const Item& item) { return item.first; });
  EXPECT_EQ(items, before);
}

TEST(DescendingKeyOfNonNegative, OrdersValuesFromLargestToSmallest) {
  const double inf = std::numeric_limits<double>::infinity();
  const double tiny = std::numeric_limits<double>::denorm_min();
  const std::vector<double> decreasing = {inf, 1e300, 4.1, 4.0, std::nextafter(4.0, 0.0), 1.0, 0.5, 1e-300, tiny, 0.0};
  for (std::size_t k = 0; k + 1 < decreasing.size(); ++k) {
    EXPECT_LT(descending_key_of_non_negative(decreasing[k]), descending_key_of_non_negative(decreasing[k + 1]))
        << decreasing[k] << " before " << decreasing[k + 1];
  }
  EXPECT_EQ(descending_key_of_non_negative(-0.0), descending_key_of_non_negative(0.0));
}

}  // namespace
}  // namespace tg
