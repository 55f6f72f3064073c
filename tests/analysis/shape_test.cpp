// The seven shape labels on analytic outlines (signed distances with a tanh profile), moving
// along a known heading.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/moments.hpp"
#include "analysis/shape.hpp"
#include "analysis/synthetic_run.hpp"

namespace amoeba::analysis {
namespace {

using synthetic::Box;
using synthetic::kPi;

const Box kBox{40, 96};
constexpr double kEps = 1.5;
constexpr double kHeading = 0.7;  // direction of motion in the box

double capsule(const Vec2& p, double half_length, double r) {  // along x
  const double x = std::clamp(p.x(), -half_length, half_length);
  return (p - Vec2(x, 0)).norm() - r;
}

// Signed distances in the body frame: x along the motion, y across it.
double disc(const Vec2& p) {
  return p.norm() - 5;
}
double stadium(const Vec2& p) {
  return capsule(p, 6, 3);
}
double egg(const Vec2& p) {  // broad front circle (r 5) and narrow rear circle (r 3), 4 apart
  const double r1 = 5, r2 = 3, h = 4;
  const Vec2 q(std::abs(p.y()), -p.x());  // axis toward the rear
  const double b = (r1 - r2) / h, a = std::sqrt(1 - b * b);
  const double k = q.dot(Vec2(-b, a));
  if (k < 0) return q.norm() - r1;
  if (k > a * h) return (q - Vec2(0, h)).norm() - r2;
  return q.dot(Vec2(a, b)) - r1;
}
double fan(const Vec2& p) {  // a sector of radius 10 and half-angle 50 degrees, apex at the rear
  const Vec2 q = p + Vec2(6, 0);
  const double alpha = 50 * kPi / 180;
  const double wedge = std::max(q.y() * std::cos(alpha) - q.x() * std::sin(alpha),
                                -q.y() * std::cos(alpha) - q.x() * std::sin(alpha));
  return std::max(q.norm() - 10, wedge);
}
double dumbbell(const Vec2& p) {
  return std::min({(p - Vec2(5, 0)).norm() - 4, (p + Vec2(5, 0)).norm() - 4, capsule(p, 5, 1.5)});
}
double keratocyte(const Vec2& p) {
  return std::max(p.norm() - 8, -2 - p.x());
}  // flat rear

std::string label_of(const std::function<double(const Vec2&)>& sdf) {
  const Vec2 centre(21.3, 17.8);
  const double c = std::cos(kHeading), s = std::sin(kHeading);
  const auto phi = synthetic::field(kBox, centre, [&](const Vec2& d) {
    const Vec2 body(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    return 0.5 * (1 - std::tanh(sdf(body) / (kEps / 3)));
  });
  const FieldView view{phi, kBox.N, kBox.L};
  const Thresholds th;
  const ShapeDescriptors d = shape_descriptors(view, phi_moments(view), Vec2(c, s), th);
  return shape_label(d, th);
}

TEST(Shape, SevenAnalyticOutlines) {
  EXPECT_EQ(label_of(disc), "circular");
  EXPECT_EQ(label_of([](const Vec2& p) { return Vec2(p.x() / 2, p.y()).norm() * 2 - 7; }), "oval");
  EXPECT_EQ(label_of(stadium), "stadium");
  EXPECT_EQ(label_of(egg), "egg");
  EXPECT_EQ(label_of(fan), "fan");
  EXPECT_EQ(label_of(dumbbell), "dumbbell");
  EXPECT_EQ(label_of(keratocyte), "keratocyte");
}

TEST(Shape, DescriptorsOfADisc) {
  const Vec2 centre(20, 20);
  const auto phi = synthetic::field(
      kBox, centre, [](const Vec2& d) { return 0.5 * (1 - std::tanh(disc(d) / (kEps / 3))); });
  const FieldView view{phi, kBox.N, kBox.L};
  const Moments m = phi_moments(view);
  for (const Vec2& q : contour(view, m.centre, 64)) EXPECT_NEAR(q.norm(), 5, 0.02);
  const ShapeDescriptors d = shape_descriptors(view, m, Vec2(1, 0), Thresholds{});
  EXPECT_NEAR(d.solidity, 1, 0.01);
  EXPECT_NEAR(d.aspect, 1, 0.01);
  EXPECT_NEAR(d.taper, 1, 0.01);
  EXPECT_NEAR(d.rectangularity, kPi / 4, 0.01);
  EXPECT_NEAR(d.rear_fullness, 0.6, 0.02);
}

}  // namespace
}  // namespace amoeba::analysis
