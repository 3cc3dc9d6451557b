// The squares the per-bin lists are built on (uav/src/bin_layout.h): few enough however spread the points
// are, and every point in a square that holds it.

#include "bin_layout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace uav {
namespace {

using detail::BinLayout;

TEST(BinLayout, KeepsTheAskedSideWhileTheSquaresAreFewAndDoublesItOtherwise) {
  const BinLayout few(0.0, 0.0, 100.0, 50.0, 100, 10.0);  // 11 × 6 = 66 ≤ 464
  EXPECT_EQ(few.side_m(), 10.0);
  EXPECT_EQ(few.nx(), 11);
  EXPECT_EQ(few.ny(), 6);
  EXPECT_EQ(few.bins(), 66u);
  // 10 points over 1 km × 1 km: at most 4·10 + 64 = 104 squares, so 10 m doubles to 160 m (7 × 7 = 49;
  // 80 m would give 13 × 13 = 169).
  const BinLayout spread(0.0, 0.0, 1000.0, 1000.0, 10, 10.0);
  EXPECT_EQ(spread.side_m(), 160.0);
  EXPECT_EQ(spread.nx(), 7);
  EXPECT_LE(spread.bins(), 104u);
}

TEST(BinLayout, PutsEveryPointOfTheBoxInTheSquareThatHoldsItClampingTheFarEdges) {
  const BinLayout layout(-5.0, 2.0, 95.0, 42.0, 1000, 10.0);
  EXPECT_EQ(layout.column(-5.0), 0);
  EXPECT_EQ(layout.column(4.999), 0);
  EXPECT_EQ(layout.column(5.0), 1);
  EXPECT_EQ(layout.column(95.0), layout.nx() - 1);  // the box's far edge
  EXPECT_EQ(layout.row(42.0), layout.ny() - 1);
  EXPECT_EQ(layout.column(-100.0), 0);               // outside: clamped
  EXPECT_EQ(layout.column(1e300), layout.nx() - 1);
  EXPECT_EQ(layout.lo_x_m(3), 25.0);
  EXPECT_EQ(layout.lo_y_m(2), 22.0);
  EXPECT_EQ(layout.bin(2, 3), 3u * static_cast<std::size_t>(layout.nx()) + 2u);
  for (double x = -5.0; x <= 95.0; x += 0.37) {
    const int c = layout.column(x);
    EXPECT_LE(layout.lo_x_m(c), x + 1e-12) << x;
    EXPECT_GE(layout.lo_x_m(c) + layout.side_m(), x - 1e-12) << x;
  }
}

TEST(BinLayout, ABoxSpreadToTheEdgeOfTheDoublesIsOneSquare) {
  const double big = std::numeric_limits<double>::max();
  const BinLayout layout(-big, 0.0, big, 1.0, 5, 1.0);
  EXPECT_EQ(layout.bins(), 1u);
  EXPECT_TRUE(std::isinf(layout.side_m()));
  EXPECT_EQ(layout.column(0.0), 0);
  EXPECT_EQ(layout.column(big), 0);
}

}  // namespace
}  // namespace uav
