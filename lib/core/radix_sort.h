#pragma once
// A stable sort by an unsigned 64-bit key, in time linear in the number of
// items: filter-grasps ranks every face pair (20k pairs for 200 faces), and
// a comparison sort spends most of its time on mispredicted branches there.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace tg {

// Sorts `items` by key(item) ascending; items of equal key keep their order.
// A least-significant-digit radix sort on the key's 8 bytes: every byte is
// counted in one pass, and a byte that all keys share costs nothing more.
template <typename T, typename Key>
void stable_sort_by_key(std::vector<T>& items, const Key& key) {
  constexpr int kBytes = 8;
  std::array<std::array<std::size_t, 256>, kBytes> counts{};
  for (const T& item : items) {
    const std::uint64_t k = key(item);
    for (int b = 0; b < kBytes; ++b) ++counts[b][(k >> (8 * b)) & 0xff];
  }
  std::vector<T> scratch(items.size());
  for (int b = 0; b < kBytes; ++b) {
    std::array<std::size_t, 256>& count = counts[b];
    bool shared = false;
    for (std::size_t c : count) shared = shared || c == items.size();
    if (shared) continue;  // every key has this byte: the order stays as it is
    std::size_t start = 0;
    for (std::size_t& c : count) {
      const std::size_t size = c;
      c = start;
      start += size;
    }
    for (const T& item : items) scratch[count[(key(item) >> (8 * b)) & 0xff]++] = item;
    items.swap(scratch);
  }
}

// A key whose ascending order is the descending order of `value`, for
// values that are not NaN and not below zero (-0 and +0 give the same key):
// the bits of a non-negative double grow with it.
inline std::uint64_t descending_key_of_non_negative(double value) {
  const double positive_zero_for_both = value + 0.0;
  std::uint64_t bits;
  std::memcpy(&bits, &positive_zero_for_both, sizeof bits);
  return ~bits;
}

}  // namespace tg
