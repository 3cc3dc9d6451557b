#pragma once
// ReceivedPowerTable::sum_at's and box_bounds' loops (radio.h) for a chosen instruction set: the table's
// members call them with best_isa(), tests/uav/cpu_dispatch_test.cpp with each (cpu_dispatch.h).

#include "uav/radio.h"

#include "cpu_dispatch.h"

#include <cstddef>

namespace uav::detail {

struct ReceivedPowerKernels {
  /// ReceivedPowerTable::sum_at built for `isa` (which must be isa_available()).
  static double sum_at(Isa isa, const ReceivedPowerTable& table, const double* xs, const double* ys,
                       std::size_t count, double x, double y);
  /// ReceivedPowerTable::sum_at_each built for `isa` (which must be isa_available()).
  static void sum_at_each(Isa isa, const ReceivedPowerTable& table, const double* xs, const double* ys,
                          std::size_t count, const double* rx, const double* ry, std::size_t receivers,
                          double* totals);
  /// ReceivedPowerTable::box_bounds built for `isa` (which must be isa_available()).
  static void box_bounds(Isa isa, const ReceivedPowerTable& table, const double* xs, const double* ys,
                         std::size_t count, double x0, double x1, double y0, double y1, double* hi, double* lo);

 private:
  struct Lookup;
  static Lookup lookup(const ReceivedPowerTable& table);
  static double sum_at_body(const ReceivedPowerTable& table, const double* xs, const double* ys, std::size_t count,
                            double x, double y);
  static double sum_at_baseline(const ReceivedPowerTable& table, const double* xs, const double* ys,
                                std::size_t count, double x, double y);
  static double sum_at_avx2(const ReceivedPowerTable& table, const double* xs, const double* ys, std::size_t count,
                            double x, double y);
  static double sum_at_avx512(const ReceivedPowerTable& table, const double* xs, const double* ys, std::size_t count,
                              double x, double y);
  static void sum_at_each_body(const ReceivedPowerTable& table, const double* xs, const double* ys,
                               std::size_t count, const double* rx, const double* ry, std::size_t receivers,
                               double* totals);
  static void sum_at_each_baseline(const ReceivedPowerTable& table, const double* xs, const double* ys,
                                   std::size_t count, const double* rx, const double* ry, std::size_t receivers,
                                   double* totals);
  static void sum_at_each_avx2(const ReceivedPowerTable& table, const double* xs, const double* ys,
                               std::size_t count, const double* rx, const double* ry, std::size_t receivers,
                               double* totals);
  static void sum_at_each_avx512(const ReceivedPowerTable& table, const double* xs, const double* ys,
                                 std::size_t count, const double* rx, const double* ry, std::size_t receivers,
                                 double* totals);
  static void box_bounds_body(const ReceivedPowerTable& table, const double* xs, const double* ys, std::size_t count,
                              double x0, double x1, double y0, double y1, double* hi, double* lo);
  static void box_bounds_baseline(const ReceivedPowerTable& table, const double* xs, const double* ys,
                                  std::size_t count, double x0, double x1, double y0, double y1, double* hi,
                                  double* lo);
  static void box_bounds_avx2(const ReceivedPowerTable& table, const double* xs, const double* ys, std::size_t count,
                              double x0, double x1, double y0, double y1, double* hi, double* lo);
  static void box_bounds_avx512(const ReceivedPowerTable& table, const double* xs, const double* ys, std::size_t count,
                                double x0, double x1, double y0, double y1, double* hi, double* lo);
};

}  // namespace uav::detail
