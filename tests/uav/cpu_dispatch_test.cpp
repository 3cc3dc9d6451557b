// The hot kernels' builds (uav/src/cpu_dispatch.h: baseline x86-64, AVX2, AVX-512) give the same bits, so
// that a run's outputs do not depend on the CPU it ran on. The repulsion kernel's builds are checked in
// controllers/repulsion_candidates_test.cpp; the regression hashes (tests/regression) check whole runs.

#include "cpu_dispatch.h"
#include "received_power_kernels.h"

#include "uav/radio.h"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace uav {
namespace {

using detail::Isa;
using detail::ReceivedPowerKernels;

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

std::vector<Isa> builds_this_cpu_runs() { return detail::available_isas(); }

// Transmitters in a few shapes: random over 3 km, stacked on one spot, very far, at huge coordinates.
struct Transmitters {
  std::vector<double> xs, ys;
};

std::vector<Transmitters> transmitter_sets() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> near(-1500.0, 1500.0), far(1e5, 1e7);
  std::vector<Transmitters> sets;
  for (const std::size_t count : {0u, 1u, 3u, 4u, 5u, 127u, 128u, 129u, 300u, 1001u}) {
    Transmitters t;
    for (std::size_t j = 0; j < count; ++j) {
      t.xs.push_back(near(rng));
      t.ys.push_back(near(rng));
    }
    sets.push_back(t);
  }
  Transmitters stacked{std::vector<double>(9, 5.0), std::vector<double>(9, -5.0)};
  Transmitters distant;
  for (int j = 0; j < 70; ++j) {
    distant.xs.push_back(far(rng));
    distant.ys.push_back(j % 2 == 0 ? -far(rng) : far(rng));
  }
  sets.push_back(stacked);
  sets.push_back(distant);
  return sets;
}

TEST(CpuDispatch, TheBestBuildIsTheWidestTheCpuRuns) {
  EXPECT_TRUE(detail::isa_available(Isa::baseline));
  const Isa widest = detail::isa_available(Isa::avx512) ? Isa::avx512
                     : detail::isa_available(Isa::avx2)  ? Isa::avx2
                                                         : Isa::baseline;
  const std::vector<Isa> builds = builds_this_cpu_runs();
  // UAVCOSIM_ISA, which a user may have exported, caps it: then the widest build at or below the cap.
  const char* cap_text = std::getenv("UAVCOSIM_ISA");
  if (cap_text == nullptr || *cap_text == '\0') {
    EXPECT_EQ(detail::best_isa(), widest);
  } else {
    const Isa cap = detail::parse_isa_cap(cap_text);
    Isa capped = Isa::baseline;
    for (const Isa isa : builds)
      if (isa <= cap) capped = isa;
    EXPECT_EQ(detail::best_isa(), capped) << "UAVCOSIM_ISA=" << cap_text;
  }
  ASSERT_FALSE(builds.empty());
  EXPECT_EQ(builds.front(), Isa::baseline);
  EXPECT_EQ(builds.back(), widest);
#if UAV_AVX2_BUILD
  __builtin_cpu_init();
  EXPECT_EQ(detail::isa_available(Isa::avx2), __builtin_cpu_supports("avx2") != 0);
  EXPECT_EQ(detail::isa_available(Isa::avx512), __builtin_cpu_supports("avx512f") != 0 &&
                                                    __builtin_cpu_supports("avx512vl") != 0 &&
                                                    __builtin_cpu_supports("avx512dq") != 0);
#endif
  // CI's machine has AVX2: there the comparisons below run at least two builds, not only one. It has
  // AVX-512 too (2026-12-22), but that is not required: a CPU without it never runs that build.
  const char* require_all = std::getenv("UAVCOSIM_REQUIRE_ALL");
  if (require_all != nullptr && std::string(require_all) == "1") {
    EXPECT_TRUE(detail::isa_available(Isa::avx2)) << "UAVCOSIM_REQUIRE_ALL=1 and this CPU cannot run the AVX2 build";
  }
  if (!detail::isa_available(Isa::avx512))
    std::printf("note: this CPU cannot run the AVX-512 build; its comparisons are left out here\n");
}

TEST(ReceivedPowerKernels, SumAtOfEveryBuildIsTheInOrderSumOfAtSqBitForBit) {
  const ReceivedPowerTable power(RadioParams{}, 100.0);
  const std::vector<Transmitters> sets = transmitter_sets();
  const std::vector<Eigen::Vector2d> receivers{{0.0, 0.0}, {12.5, -40.25}, {5.0, -5.0}, {1400.0, 1490.0},
                                               {-3e6, 2e6}, {0.1, 1e-9}};
  for (const Isa isa : builds_this_cpu_runs()) {
    for (std::size_t s = 0; s < sets.size(); ++s) {
      const Transmitters& t = sets[s];
      for (const Eigen::Vector2d& r : receivers) {
        // The sum the docs define: at_sq of each transmitter in index order.
        double expected = 0.0;
        for (std::size_t j = 0; j < t.xs.size(); ++j) {
          const double dx = t.xs[j] - r.x(), dy = t.ys[j] - r.y();
          expected += power.at_sq(dx * dx + dy * dy);
        }
        const double got = ReceivedPowerKernels::sum_at(isa, power, t.xs.data(), t.ys.data(), t.xs.size(), r.x(), r.y());
        EXPECT_EQ(bits(got), bits(expected)) << "isa " << static_cast<int>(isa) << ", set " << s << " of "
                                             << t.xs.size() << ", receiver " << r.transpose();
        EXPECT_EQ(bits(power.sum_at(t.xs.data(), t.ys.data(), t.xs.size(), r.x(), r.y())), bits(expected));
      }
    }
  }
}

TEST(ReceivedPowerKernels, SumAtEachOfEveryBuildIsSumAtOfEachReceiverBitForBit) {
  // Every receiver count from 0 to 9 (none, fewer than one group of four, groups and a remainder), the
  // receivers scattered, stacked on one spot and far away, against every transmitter set.
  const ReceivedPowerTable power(RadioParams{}, 100.0);
  const std::vector<Transmitters> sets = transmitter_sets();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> near(-1500.0, 1500.0);
  std::vector<double> rx, ry;
  for (int r = 0; r < 9; ++r) {
    rx.push_back(r == 3 ? 4e6 : r == 6 || r == 7 ? 5.0 : near(rng));
    ry.push_back(r == 3 ? -4e6 : r == 6 || r == 7 ? -5.0 : near(rng));
  }
  for (const Isa isa : builds_this_cpu_runs()) {
    for (std::size_t s = 0; s < sets.size(); ++s) {
      const Transmitters& t = sets[s];
      for (std::size_t receivers = 0; receivers <= rx.size(); ++receivers) {
        std::vector<double> totals(receivers + 1, -1.0);  // one past the end: must stay untouched
        ReceivedPowerKernels::sum_at_each(isa, power, t.xs.data(), t.ys.data(), t.xs.size(), rx.data(), ry.data(),
                                          receivers, totals.data());
        for (std::size_t r = 0; r < receivers; ++r) {
          const double expected = power.sum_at(t.xs.data(), t.ys.data(), t.xs.size(), rx[r], ry[r]);
          EXPECT_EQ(bits(totals[r]), bits(expected)) << "isa " << static_cast<int>(isa) << ", set " << s << " of "
                                                     << t.xs.size() << ", receiver " << r << " of " << receivers;
        }
        EXPECT_EQ(totals[receivers], -1.0);
      }
    }
  }
}

TEST(ReceivedPowerKernels, ANonFiniteDistanceReadsInsideTheTableInEveryBuild) {
  // A NaN coordinate (API misuse) must not index outside the table: it reads the first sample, as at_sq
  // does; an infinite one reads the last. (Under AddressSanitizer an outside read would be reported.)
  const ReceivedPowerTable power(RadioParams{}, 100.0);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(bits(power.at_sq(nan)), bits(power.at_sq(0.0)));
  EXPECT_EQ(bits(power.at_sq(inf)), bits(power.at_sq(1e300)));
  const std::vector<double> xs{nan, 1.0, inf, 2.0, 3.0}, ys{0.0, nan, 0.0, 0.0, -inf};
  for (const Isa isa : builds_this_cpu_runs()) {
    const double got = ReceivedPowerKernels::sum_at(isa, power, xs.data(), ys.data(), xs.size(), 0.0, 0.0);
    const double expected = (((power.at_sq(0.0) + power.at_sq(0.0)) + power.at_sq(inf)) + power.at_sq(4.0)) + power.at_sq(inf);
    EXPECT_EQ(bits(got), bits(expected)) << "isa " << static_cast<int>(isa);
    // The same transmitters for four receivers at once, the first at the origin.
    const std::vector<double> rx{0.0, nan, 1.0, inf}, ry{0.0, 0.0, nan, 2.0};
    std::vector<double> totals(4);
    ReceivedPowerKernels::sum_at_each(isa, power, xs.data(), ys.data(), xs.size(), rx.data(), ry.data(), 4,
                                      totals.data());
    EXPECT_EQ(bits(totals[0]), bits(expected)) << "isa " << static_cast<int>(isa);
    for (std::size_t r = 1; r < 4; ++r)
      EXPECT_EQ(bits(totals[r]), bits(power.sum_at(xs.data(), ys.data(), xs.size(), rx[r], ry[r]))) << r;
  }
}

TEST(ReceivedPowerKernels, BoxBoundsOfEveryBuildAreTheBaselineBuildsBitForBit) {
  RadioParams radio;
  radio.interference_tolerance = 0.05;  // a table with the bounds' envelope
  const ReceivedPowerTable power(radio, 100.0);
  ASSERT_TRUE(power.has_bounds());
  const std::vector<Transmitters> sets = transmitter_sets();
  struct Box {
    double x0, x1, y0, y1;
  };
  const std::vector<Box> boxes{{0.0, 50.0, 0.0, 50.0}, {-1e3, 1e3, -20.0, 20.0}, {4.0, 6.0, -6.0, -4.0},
                               {2e6, 2.1e6, -1e6, -0.9e6}};
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const Transmitters& t = sets[s];
    for (const Box& b : boxes) {
      std::vector<double> hi_base(t.xs.size()), lo_base(t.xs.size());
      ReceivedPowerKernels::box_bounds(Isa::baseline, power, t.xs.data(), t.ys.data(), t.xs.size(), b.x0, b.x1, b.y0,
                                       b.y1, hi_base.data(), lo_base.data());
      for (std::size_t j = 0; j < t.xs.size(); ++j) ASSERT_GE(hi_base[j], lo_base[j]) << j;
      for (const Isa isa : builds_this_cpu_runs()) {
        std::vector<double> hi(t.xs.size()), lo(t.xs.size());
        ReceivedPowerKernels::box_bounds(isa, power, t.xs.data(), t.ys.data(), t.xs.size(), b.x0, b.x1, b.y0, b.y1,
                                         hi.data(), lo.data());
        for (std::size_t j = 0; j < t.xs.size(); ++j) {
          EXPECT_EQ(bits(hi[j]), bits(hi_base[j])) << "isa " << static_cast<int>(isa) << ", set " << s << ", " << j;
          EXPECT_EQ(bits(lo[j]), bits(lo_base[j])) << "isa " << static_cast<int>(isa) << ", set " << s << ", " << j;
        }
      }
    }
  }
}

// UAVCOSIM_ISA (cpu_dispatch.h): a cap on the build the kernels run, by the names --version prints.
TEST(IsaCap, TheThreeNamesAndNothingElseAreAcceptedAndAnUnsetOrEmptyValueCapsNothing) {
  EXPECT_EQ(detail::parse_isa_cap(nullptr), Isa::avx512);
  EXPECT_EQ(detail::parse_isa_cap(""), Isa::avx512);
  for (const Isa isa : {Isa::baseline, Isa::avx2, Isa::avx512})
    EXPECT_EQ(detail::parse_isa_cap(detail::isa_name(isa)), isa) << detail::isa_name(isa);
  for (const char* wrong : {"AVX2", "sse2", "avx", " avx2", "native"}) {
    try {
      (void)detail::parse_isa_cap(wrong);
      ADD_FAILURE() << wrong << " was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("UAVCOSIM_ISA = \"" + std::string(wrong) + "\""), std::string::npos) << message;
      EXPECT_NE(message.find("baseline, avx2 or avx512"), std::string::npos) << message;
    }
  }
}

TEST(IsaCap, TheBuildUnderACapIsTheFastestThisCpuRunsThatDoesNotExceedIt) {
  const std::vector<Isa> runs = builds_this_cpu_runs();
  for (const Isa cap : {Isa::baseline, Isa::avx2, Isa::avx512}) {
    const Isa chosen = detail::best_isa_under(cap);
    EXPECT_LE(chosen, cap) << detail::isa_name(cap);
    EXPECT_TRUE(detail::isa_available(chosen)) << detail::isa_name(cap);
    for (const Isa other : runs) {
      if (other <= cap) {
        EXPECT_LE(other, chosen) << detail::isa_name(cap) << " left out the faster " << detail::isa_name(other);
      }
    }
  }
  EXPECT_EQ(detail::best_isa_under(Isa::baseline), Isa::baseline);
  EXPECT_EQ(detail::best_isa_under(Isa::avx512), runs.back());
}

}  // namespace
}  // namespace uav
