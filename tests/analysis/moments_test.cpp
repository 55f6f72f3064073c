// Elongation and centre of analytic ellipses, and the polarity of an analytic patch.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/moments.hpp"
#include "analysis/polarity.hpp"
#include "analysis/synthetic_run.hpp"

namespace amoeba::analysis {
namespace {

using synthetic::Box;
using synthetic::Cell;
using synthetic::kPi;

TEST(Moments, ElongationOfAnalyticEllipsesWithin1e3) {
  const Box box{40, 128};
  for (double aspect : {1.0, 1.5, 2.0, 3.0, 4.0}) {
    const Cell cell{6, aspect, 1.5};
    const double body = 0.4;
    const Vec2 centre(13.3, 21.7);
    const auto phi = synthetic::field(
        box, centre, [&](const Vec2& d) { return synthetic::ellipse_phi(d, cell, body); });
    const Moments m = phi_moments({phi, box.N, box.L});
    EXPECT_NEAR(m.elongation, std::log2(aspect), 1e-3) << "a/b = " << aspect;
    EXPECT_NEAR(m.centre.x(), centre.x(), 1e-6);
    EXPECT_NEAR(m.centre.y(), centre.y(), 1e-6);
    EXPECT_NEAR(m.area, kPi * 36, 0.02 * kPi * 36);
    if (aspect > 1) {
      EXPECT_NEAR(std::abs(m.major_axis.dot(Vec2(std::cos(body), std::sin(body)))), 1, 1e-6);
    }
  }
}

TEST(Moments, CellStraddlingTheBoxCornerIsOnePiece) {
  const Box box{40, 128};
  const Cell cell{6, 2.5, 1.5};
  const Vec2 centre(0.7, 39.1);  // the cell is cut in four by the periodic edges
  const auto phi = synthetic::field(
      box, centre, [&](const Vec2& d) { return synthetic::ellipse_phi(d, cell, 2.0); });
  const Moments m = phi_moments({phi, box.N, box.L});
  EXPECT_NEAR(m.elongation, std::log2(2.5), 1e-3);
  EXPECT_NEAR(min_image(m.centre - centre, box.L).norm(), 0, 1e-6);
}

TEST(Polarity, AnalyticPatchAtKnownAngleWithinOneDegree) {
  const Box box{30, 64};
  const Cell cell{5, 1, 1.5};
  const Vec2 centre(29.0, 3.0);  // across the corner too
  for (double angle : {-2.5, -0.7, 0.0, 1.1, 2.9}) {
    const auto phi = synthetic::field(
        box, centre, [&](const Vec2& d) { return synthetic::ellipse_phi(d, cell, 0); });
    const auto a = synthetic::field(box, centre, [&](const Vec2& d) {
      return synthetic::patch_activator(d, synthetic::ellipse_phi(d, cell, 0), angle, 1);
    });
    const Moments m = phi_moments({phi, box.N, box.L});
    const Vec2 p = polarity({a, box.N, box.L}, m.centre);
    const double error = std::remainder(std::atan2(p.y(), p.x()) - angle, 2 * kPi);
    EXPECT_LT(std::abs(error), kPi / 180) << "angle " << angle;
    EXPECT_GT(p.norm(), 0.5);
    EXPECT_LE(p.norm(), 1.0);
    const Vec2 mode =
        first_angular_mode(cortex_profile({phi, box.N, box.L}, {a, box.N, box.L}, m.centre, 64));
    EXPECT_LT(std::abs(std::remainder(std::atan2(mode.y(), mode.x()) - angle, 2 * kPi)), kPi / 180);
  }
}

TEST(Polarity, UniformCortexHasNoPolarity) {
  const Box box{30, 64};
  const Cell cell{5, 1, 1.5};
  const Vec2 centre(15.2, 14.9);
  const auto phi = synthetic::field(
      box, centre, [&](const Vec2& d) { return synthetic::ellipse_phi(d, cell, 0); });
  const auto a = synthetic::field(box, centre, [&](const Vec2& d) {
    return synthetic::patch_activator(d, synthetic::ellipse_phi(d, cell, 0), 0, 0);
  });
  EXPECT_LT(polarity({a, box.N, box.L}, phi_moments({phi, box.N, box.L}).centre).norm(), 0.01);
}

}  // namespace
}  // namespace amoeba::analysis
