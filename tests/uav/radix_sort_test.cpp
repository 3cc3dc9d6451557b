// The stable radix sort behind association's overflow order (uav/src/radix_sort.h): the order of a
// comparison sort on (key, input position), on keys built to exercise every pass and the skipped ones.

#include "radix_sort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace uav::detail {
namespace {

TEST(RadixSort, GivesTheOrderOfAStableComparisonSortOnKeysWithTiesInEveryByte) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    // Empty and tiny, around kRadixSortMinimum (below it: a comparison sort), and beyond.
    const std::size_t n = trial < 4 ? static_cast<std::size_t>(trial) : trial < 16 ? 1 + rng() % 1000 : 500 + rng() % 5000;
    // Keys that differ only in some bytes (the others constant: those passes are skipped), drawn from
    // few values (ties the sort must keep in input order), or anything.
    const std::uint64_t varying_bytes = rng();
    const std::uint64_t constant = rng();
    const std::uint64_t distinct = trial % 3 == 0 ? 7 : std::numeric_limits<std::uint64_t>::max();
    std::vector<std::uint64_t> keys(n);
    for (auto& key : keys) key = (constant & ~varying_bytes) | ((rng() % distinct * 0x9e3779b97f4a7c15ull) & varying_bytes);
    std::vector<int> values(n);
    std::iota(values.begin(), values.end(), 0);
    std::vector<int> want = values;
    std::stable_sort(want.begin(), want.end(), [&](int a, int b) { return keys[static_cast<std::size_t>(a)] < keys[static_cast<std::size_t>(b)]; });
    std::vector<std::uint64_t> want_keys(n);
    for (std::size_t a = 0; a < n; ++a) want_keys[a] = keys[static_cast<std::size_t>(want[a])];

    std::vector<std::uint64_t> key_scratch;
    std::vector<int> value_scratch;
    radix_sort_stable(keys, values, key_scratch, value_scratch);
    EXPECT_EQ(values, want);
    EXPECT_EQ(keys, want_keys);
  }
}

TEST(RadixSort, NonnegativeDoubleKeysOrderAsTheDoublesWithBothZerosEqualAndRoomForATopFlag) {
  const std::vector<double> increasing = {0.0,    std::numeric_limits<double>::denorm_min(), 1e-300, 0.5,
                                          1.0,    1.0 + std::numeric_limits<double>::epsilon(), 80000.0, 1e300,
                                          std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity()};
  for (std::size_t a = 0; a + 1 < increasing.size(); ++a) {
    EXPECT_LT(nonnegative_double_key(increasing[a]), nonnegative_double_key(increasing[a + 1])) << increasing[a];
    EXPECT_EQ(nonnegative_double_key(increasing[a + 1]) >> 63, 0u);
  }
  EXPECT_EQ(nonnegative_double_key(-0.0), nonnegative_double_key(0.0));
}

}  // namespace
}  // namespace uav::detail
