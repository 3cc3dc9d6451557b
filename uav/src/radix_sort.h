#pragma once
// A stable least-significant-digit radix sort of (64-bit key, value) pairs, for the orders the swarm's
// stages sort tens of thousands of users into every step (association's overflow). Why not std::sort:
// at 17,000 users a step its comparisons cost 1.3 ms of a 10 ms step; eight byte-wide counting passes
// (those whose byte is the same for every key skipped) cost a tenth of that. Stability is what makes it
// exact: pairs of equal keys keep their input order, so an input in increasing value order comes out
// sorted by (key, value), the order a comparison sort on that pair gives.

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace uav::detail {

/// The key of a non-negative double (±0, a positive finite value or +inf; not NaN) whose unsigned order
/// is the double's order, with room for a flag in the top bit (the sign bit, 0 for these): −0.0 and
/// +0.0, which compare equal, get the same key.
[[nodiscard]] inline std::uint64_t nonnegative_double_key(double value) {
  return value == 0.0 ? 0u : std::bit_cast<std::uint64_t>(value);
}

/// Below this many pairs radix_sort_stable sorts by comparisons (the same order).
inline constexpr std::size_t kRadixSortMinimum = 512;

/// Sorts `keys` increasing and permutes `values` alike, stably; `key_scratch` and `value_scratch` are
/// buffers it may resize (a caller that keeps them across calls reuses their storage), and on return
/// may hold the inputs' old storage.
template <typename Value>
void radix_sort_stable(std::vector<std::uint64_t>& keys, std::vector<Value>& values,
                       std::vector<std::uint64_t>& key_scratch, std::vector<Value>& value_scratch) {
  const std::size_t n = keys.size();
  if (n < 2) return;
  if (n < kRadixSortMinimum) {
    // Few pairs: the eight histograms would cost more than a comparison sort of (key, input position).
    std::vector<std::pair<std::uint64_t, std::size_t>> order(n);
    for (std::size_t a = 0; a < n; ++a) order[a] = {keys[a], a};
    std::sort(order.begin(), order.end());
    key_scratch.resize(n);
    value_scratch.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
      key_scratch[a] = order[a].first;
      value_scratch[a] = values[order[a].second];
    }
    keys.swap(key_scratch);
    values.swap(value_scratch);
    return;
  }
  std::array<std::array<std::size_t, 256>, 8> counts{};
  for (const std::uint64_t key : keys)
    for (int digit = 0; digit < 8; ++digit) ++counts[static_cast<std::size_t>(digit)][(key >> (8 * digit)) & 0xffu];
  key_scratch.resize(n);
  value_scratch.resize(n);
  for (int digit = 0; digit < 8; ++digit) {
    auto& count = counts[static_cast<std::size_t>(digit)];
    // Every key has the same byte here: this pass would move nothing.
    if (count[(keys[0] >> (8 * digit)) & 0xffu] == n) continue;
    std::size_t offset = 0;
    for (std::size_t& c : count) offset += std::exchange(c, offset);
    for (std::size_t a = 0; a < n; ++a) {
      const std::size_t to = count[(keys[a] >> (8 * digit)) & 0xffu]++;
      key_scratch[to] = keys[a];
      value_scratch[to] = values[a];
    }
    keys.swap(key_scratch);
    values.swap(value_scratch);
  }
}

}  // namespace uav::detail
