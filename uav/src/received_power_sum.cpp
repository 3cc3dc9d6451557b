// ReceivedPowerTable::sum_at, sum_at_each and box_bounds (radio.h), the interference sums' inner loops, in
// a file of their own, built for baseline x86-64, AVX2 and AVX-512 (cpu_dispatch.h: the same bits; the
// file is compiled with -ffp-contract=off, uav/CMakeLists.txt). No loop has a square root or a division:
// the table is indexed by the bits of d² (radio.h).

#include "received_power_kernels.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>

namespace uav {

double ReceivedPowerTable::sum_at(const double* xs, const double* ys, std::size_t count, double x, double y) const {
  return detail::ReceivedPowerKernels::sum_at(detail::best_isa(), *this, xs, ys, count, x, y);
}

void ReceivedPowerTable::sum_at_each(const double* xs, const double* ys, std::size_t count, const double* rx,
                                     const double* ry, std::size_t receivers, double* totals) const {
  detail::ReceivedPowerKernels::sum_at_each(detail::best_isa(), *this, xs, ys, count, rx, ry, receivers, totals);
}

void ReceivedPowerTable::box_bounds(const double* xs, const double* ys, std::size_t count, double x0, double x1,
                                    double y0, double y1, double* hi, double* lo) const {
  assert(has_bounds());
  detail::ReceivedPowerKernels::box_bounds(detail::best_isa(), *this, xs, ys, count, x0, x1, y0, y1, hi, lo);
}

namespace detail {

double ReceivedPowerKernels::sum_at(Isa isa, const ReceivedPowerTable& table, const double* xs, const double* ys,
                                    std::size_t count, double x, double y) {
  assert(isa_available(isa));
  switch (isa) {
    case Isa::avx512: return sum_at_avx512(table, xs, ys, count, x, y);
    case Isa::avx2: return sum_at_avx2(table, xs, ys, count, x, y);
    case Isa::baseline: break;
  }
  return sum_at_baseline(table, xs, ys, count, x, y);
}

void ReceivedPowerKernels::sum_at_each(Isa isa, const ReceivedPowerTable& table, const double* xs, const double* ys,
                                       std::size_t count, const double* rx, const double* ry, std::size_t receivers,
                                       double* totals) {
  assert(isa_available(isa));
  switch (isa) {
    case Isa::avx512: return sum_at_each_avx512(table, xs, ys, count, rx, ry, receivers, totals);
    case Isa::avx2: return sum_at_each_avx2(table, xs, ys, count, rx, ry, receivers, totals);
    case Isa::baseline: break;
  }
  sum_at_each_baseline(table, xs, ys, count, rx, ry, receivers, totals);
}

void ReceivedPowerKernels::box_bounds(Isa isa, const ReceivedPowerTable& table, const double* xs, const double* ys,
                                      std::size_t count, double x0, double x1, double y0, double y1, double* hi,
                                      double* lo) {
  assert(isa_available(isa));
  switch (isa) {
    case Isa::avx512: return box_bounds_avx512(table, xs, ys, count, x0, x1, y0, y1, hi, lo);
    case Isa::avx2: return box_bounds_avx2(table, xs, ys, count, x0, x1, y0, y1, hi, lo);
    case Isa::baseline: break;
  }
  box_bounds_baseline(table, xs, ys, count, x0, x1, y0, y1, hi, lo);
}

UAV_TARGET_AVX2 double ReceivedPowerKernels::sum_at_avx2(const ReceivedPowerTable& table, const double* xs,
                                                         const double* ys, std::size_t count, double x, double y) {
  return sum_at_body(table, xs, ys, count, x, y);
}

UAV_TARGET_AVX512 double ReceivedPowerKernels::sum_at_avx512(const ReceivedPowerTable& table, const double* xs,
                                                           const double* ys, std::size_t count, double x, double y) {
  return sum_at_body(table, xs, ys, count, x, y);
}

UAV_TARGET_BASELINE double ReceivedPowerKernels::sum_at_baseline(const ReceivedPowerTable& table, const double* xs,
                                                                 const double* ys, std::size_t count, double x,
                                                                 double y) {
  return sum_at_body(table, xs, ys, count, x, y);
}

UAV_TARGET_AVX2 void ReceivedPowerKernels::sum_at_each_avx2(const ReceivedPowerTable& table, const double* xs,
                                                            const double* ys, std::size_t count, const double* rx,
                                                            const double* ry, std::size_t receivers,
                                                            double* totals) {
  sum_at_each_body(table, xs, ys, count, rx, ry, receivers, totals);
}

UAV_TARGET_AVX512 void ReceivedPowerKernels::sum_at_each_avx512(const ReceivedPowerTable& table, const double* xs,
                                                              const double* ys, std::size_t count, const double* rx,
                                                              const double* ry, std::size_t receivers,
                                                              double* totals) {
  sum_at_each_body(table, xs, ys, count, rx, ry, receivers, totals);
}

UAV_TARGET_BASELINE void ReceivedPowerKernels::sum_at_each_baseline(const ReceivedPowerTable& table,
                                                                    const double* xs, const double* ys,
                                                                    std::size_t count, const double* rx,
                                                                    const double* ry, std::size_t receivers,
                                                                    double* totals) {
  sum_at_each_body(table, xs, ys, count, rx, ry, receivers, totals);
}

UAV_TARGET_AVX2 void ReceivedPowerKernels::box_bounds_avx2(const ReceivedPowerTable& table, const double* xs,
                                                           const double* ys, std::size_t count, double x0, double x1,
                                                           double y0, double y1, double* hi, double* lo) {
  box_bounds_body(table, xs, ys, count, x0, x1, y0, y1, hi, lo);
}

UAV_TARGET_AVX512 void ReceivedPowerKernels::box_bounds_avx512(const ReceivedPowerTable& table, const double* xs,
                                                             const double* ys, std::size_t count, double x0, double x1,
                                                             double y0, double y1, double* hi, double* lo) {
  box_bounds_body(table, xs, ys, count, x0, x1, y0, y1, hi, lo);
}

UAV_TARGET_BASELINE void ReceivedPowerKernels::box_bounds_baseline(const ReceivedPowerTable& table, const double* xs,
                                                                   const double* ys, std::size_t count, double x0,
                                                                   double x1, double y0, double y1, double* hi,
                                                                   double* lo) {
  box_bounds_body(table, xs, ys, count, x0, x1, y0, y1, hi, lo);
}

// The table's constants sum_at's loops read, as locals the loops keep in registers.
struct ReceivedPowerKernels::Lookup {
  double floor, cap, scale;
  std::uint64_t base, mask;
  int shift;
  const ReceivedPowerTable::Sample* samples;

  // Vectorised: each of the `len` transmitters' bin and place in it for the receiver at (x, y) (at_sq's
  // and lerp's expressions).
  void locate(const double* bx, const double* by, std::size_t len, double x, double y, std::uint64_t* bin,
              double* place) const {
    constexpr std::uint64_t one = ReceivedPowerTable::kOneBits;
    for (std::size_t j = 0; j < len; ++j) {
      const double dx = bx[j] - x;
      const double dy = by[j] - y;
      const double sq = ReceivedPowerTable::clamp_sq(dx * dx + dy * dy, floor, cap);
      const std::uint64_t offset = std::bit_cast<std::uint64_t>(sq) - base;
      bin[j] = offset >> shift;
      place[j] = (std::bit_cast<double>((offset & mask) | one) - 1.0) * scale;
    }
  }
  // One term of the sum: lerp at a located transmitter.
  [[nodiscard]] double term(std::uint64_t bin, double place) const {
    const ReceivedPowerTable::Sample& s = samples[bin];
    return s.value + place * s.step;
  }
};

ReceivedPowerKernels::Lookup ReceivedPowerKernels::lookup(const ReceivedPowerTable& table) {
  return Lookup{table.floor_sq_m2_, table.cap_sq_m2_, table.place_scale_, table.base_bits_,
                table.place_mask_,  table.shift_,     table.samples_.data()};
}

double ReceivedPowerKernels::sum_at_body(const ReceivedPowerTable& table, const double* xs, const double* ys,
                                         std::size_t count, double x, double y) {
  constexpr std::size_t block = 128;
  alignas(64) std::uint64_t bin[block];
  alignas(64) double place[block];
  const Lookup table_lookup = lookup(table);
  double total = 0.0;
  for (std::size_t first = 0; first < count; first += block) {
    const std::size_t len = std::min(block, count - first);
    table_lookup.locate(xs + first, ys + first, len, x, y, bin, place);
    // The lookups and the sum, in j order.
    for (std::size_t j = 0; j < len; ++j) total += table_lookup.term(bin[j], place[j]);
  }
  return total;
}

void ReceivedPowerKernels::sum_at_each_body(const ReceivedPowerTable& table, const double* xs, const double* ys,
                                            std::size_t count, const double* rx, const double* ry,
                                            std::size_t receivers, double* totals) {
  constexpr std::size_t block = 128;
  alignas(64) std::uint64_t bin[4][block];
  alignas(64) double place[4][block];
  const Lookup table_lookup = lookup(table);
  std::size_t r = 0;
  for (; r + 4 <= receivers; r += 4) {
    // Four receivers' sums, each in j order as sum_at's, side by side.
    double t0 = 0.0, t1 = 0.0, t2 = 0.0, t3 = 0.0;
    for (std::size_t first = 0; first < count; first += block) {
      const std::size_t len = std::min(block, count - first);
      for (std::size_t k = 0; k < 4; ++k)
        table_lookup.locate(xs + first, ys + first, len, rx[r + k], ry[r + k], bin[k], place[k]);
      for (std::size_t j = 0; j < len; ++j) {
        t0 += table_lookup.term(bin[0][j], place[0][j]);
        t1 += table_lookup.term(bin[1][j], place[1][j]);
        t2 += table_lookup.term(bin[2][j], place[2][j]);
        t3 += table_lookup.term(bin[3][j], place[3][j]);
      }
    }
    totals[r] = t0;
    totals[r + 1] = t1;
    totals[r + 2] = t2;
    totals[r + 3] = t3;
  }
  for (; r < receivers; ++r) totals[r] = sum_at_body(table, xs, ys, count, rx[r], ry[r]);
}

void ReceivedPowerKernels::box_bounds_body(const ReceivedPowerTable& table, const double* xs, const double* ys,
                                                  std::size_t count, double x0, double x1, double y0, double y1,
                                                  double* hi, double* lo) {
  constexpr std::size_t block = 128;
  alignas(64) std::uint64_t near_bin[block];
  alignas(64) std::uint64_t far_bin[block];
  const double h2 = table.altitude_sq_m2_, cap = table.envelope_cap_w_;
  const std::uint64_t base = table.envelope_base_bits_;
  constexpr int shift = 52 - ReceivedPowerTable::envelope_mantissa_bits;
  for (std::size_t first = 0; first < count; first += block) {
    const std::size_t len = std::min(block, count - first);
    const double* bx = xs + first;
    const double* by = ys + first;
    // Vectorised: w = H² + ρ² at the box's nearest and farthest points (the expression of at_sq's
    // argument, h2 + (dx² + dy²)), clamped to the last bin, and their bins.
    for (std::size_t j = 0; j < len; ++j) {
      const double near_x = std::max(std::max(x0 - bx[j], bx[j] - x1), 0.0);
      const double near_y = std::max(std::max(y0 - by[j], by[j] - y1), 0.0);
      const double far_x = std::max(bx[j] - x0, x1 - bx[j]);
      const double far_y = std::max(by[j] - y0, y1 - by[j]);
      const double near_w = std::min(h2 + (near_x * near_x + near_y * near_y), cap);
      const double far_w = std::min(h2 + (far_x * far_x + far_y * far_y), cap);
      near_bin[j] = (std::bit_cast<std::uint64_t>(near_w) - base) >> shift;
      far_bin[j] = (std::bit_cast<std::uint64_t>(far_w) - base) >> shift;
    }
    // P at the near bin's lower edge bounds the power from above, at the far bin's upper edge from below.
    for (std::size_t j = 0; j < len; ++j) {
      hi[first + j] = table.envelope_[near_bin[j]];
      lo[first + j] = table.envelope_[far_bin[j] + 1];
    }
  }
}

}  // namespace detail
}  // namespace uav
