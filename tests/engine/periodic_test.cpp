// The one minimum-image convention of the box, [-L/2, L/2), and the periodic sampler.
#include <gtest/gtest.h>

#include <vector>

#include "core/periodic.hpp"

namespace amoeba {
namespace {

TEST(Periodic, HalfABoxMapsToMinusHalfFromEitherSide) {
  const double L = 16.0;
  EXPECT_EQ(min_image(0.5 * L, L), -0.5 * L);
  EXPECT_EQ(min_image(-0.5 * L, L), -0.5 * L);
  EXPECT_EQ(min_image(1.5 * L, L), -0.5 * L);
  EXPECT_EQ(min_image(-1.5 * L, L), -0.5 * L);
}

TEST(Periodic, MinimumImageIsTheNearestImage) {
  const double L = 10.0;
  EXPECT_DOUBLE_EQ(min_image(3.0, L), 3.0);
  EXPECT_DOUBLE_EQ(min_image(7.0, L), -3.0);
  EXPECT_DOUBLE_EQ(min_image(-7.0, L), 3.0);
  EXPECT_DOUBLE_EQ(min_image(23.0, L), 3.0);
  EXPECT_EQ(wrap(L, L), 0.0);
  EXPECT_DOUBLE_EQ(wrap(-1.0, L), 9.0);
}

TEST(Periodic, SamplerInterpolatesBetweenCentresAndWraps) {
  // f = ix + 10 iy on a 4 x 4 box of side 4: cell centres at 0.5, 1.5, ...
  const int N = 4;
  const double L = 4.0;
  std::vector<double> f(N * N);
  for (int iy = 0; iy < N; ++iy)
    for (int ix = 0; ix < N; ++ix) f[ix + N * iy] = ix + 10 * iy;
  EXPECT_DOUBLE_EQ(sample_periodic(f, N, L, 1.5, 2.5), 1 + 20);  // a cell centre
  EXPECT_DOUBLE_EQ(sample_periodic(f, N, L, 2.0, 2.5), 1.5 + 20);
  // Between the last and the first column: half of each, from either image of the point.
  EXPECT_DOUBLE_EQ(sample_periodic(f, N, L, 0.0, 0.5), 1.5);
  EXPECT_DOUBLE_EQ(sample_periodic(f, N, L, 4.0, 0.5), 1.5);
  EXPECT_DOUBLE_EQ(sample_periodic(f, N, L, -4.0, 0.5), 1.5);
}

}  // namespace
}  // namespace amoeba
