// Cubic-spline kernel properties (Monaghan & Lattanzio 1985; Liu & Liu 2003, eq. 3.6):
// unit integral in 2D, compact support 2h, smoothness at the knots, antisymmetric gradient that
// matches the derivative of W.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "solver/kernel.h"

namespace slopesph {
namespace {

constexpr double kH = 0.6;  // m: 1.2 x a 0.5 m spacing, the default model

// Integral of W over the plane, 2 pi int_0^2h r W(r) dr, by 3-point Gauss-Legendre on [0, h] and
// [h, 2h]: r W(r) is a polynomial of degree 4 on each piece and the rule is exact to degree 5.
double radial_integral(const CubicSplineKernel& w) {
  const double nodes[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double sum = 0.0;
  for (double a : {0.0, w.h()}) {
    const double half = 0.5 * w.h(), mid = a + half;
    for (int k = 0; k < 3; ++k) {
      const double r = mid + half * nodes[k];
      sum += half * weights[k] * 2.0 * kPi * r * w.value(r);
    }
  }
  return sum;
}

TEST(Kernel, RadialIntegralIsOne) {
  // Tolerance 1e-14: the quadrature is exact, only round-off of ~10 terms remains.
  EXPECT_NEAR(radial_integral(CubicSplineKernel(kH)), 1.0, 1e-14);
  EXPECT_NEAR(radial_integral(CubicSplineKernel(3.7)), 1.0, 1e-14);
}

TEST(Kernel, LatticeSumIsOne) {
  // Sum of W dx^2 over a fine square lattice centred on the particle, dx = h / 40.
  const CubicSplineKernel w(kH);
  const double dx = kH / 40.0;
  const int n = 80;  // lattice nodes per side of the origin: covers the 2h support
  double sum = 0.0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) sum += w.value(std::hypot(i * dx, j * dx)) * dx * dx;
  // Tolerance 1e-6: the lattice sum of a C2 function with compact support converges as dx^4
  // or faster; (1/40)^4 = 4e-7.
  EXPECT_NEAR(sum, 1.0, 1e-6);
}

TEST(Kernel, CompactSupportOfTwoH) {
  const CubicSplineKernel w(kH);
  EXPECT_DOUBLE_EQ(w.support_radius(), 2.0 * kH);
  // Exactly zero at and beyond 2h (no tolerance: the formula has a branch there).
  for (double q : {2.0, 2.0 + 1e-12, 2.5, 10.0}) {
    EXPECT_EQ(w.value(q * kH), 0.0) << "q = " << q;
    EXPECT_EQ(w.derivative(q * kH), 0.0) << "q = " << q;
  }
  // Strictly positive inside, and decreasing.
  double previous = INFINITY;
  for (int k = 0; k < 200; ++k) {
    const double r = k * 2.0 * kH / 200.0;
    EXPECT_GT(w.value(r), 0.0);
    EXPECT_LT(w.value(r), previous);
    EXPECT_LE(w.derivative(r), 0.0);
    previous = w.value(r);
  }
  // Central value 10 / (7 pi h^2); tolerance: round-off of one product.
  EXPECT_NEAR(w.value(0.0), 10.0 / (7.0 * kPi * kH * kH), 1e-15 * w.value(0.0));
}

TEST(Kernel, ValueAndSlopeContinuousAtTheKnots) {
  const CubicSplineKernel w(kH);
  const double eps = 1e-9 * kH;
  for (double q : {1.0, 2.0}) {
    const double r = q * kH;
    // Tolerance 1e-7 of W(0) (resp. its slope scale W(0)/h): W and dW/dr are continuous, so
    // across 2 eps the jump is at most eps times the next derivative.
    EXPECT_NEAR(w.value(r - eps), w.value(r + eps), 1e-7 * w.value(0.0)) << "q = " << q;
    EXPECT_NEAR(w.derivative(r - eps), w.derivative(r + eps), 1e-7 * w.value(0.0) / kH)
        << "q = " << q;
  }
}

TEST(Kernel, DerivativeMatchesFiniteDifferenceOfValue) {
  const CubicSplineKernel w(kH);
  const double e = 1e-6 * kH;
  const double scale = w.value(0.0) / kH;  // size of dW/dr, 1/m^3
  for (int k = 1; k < 400; ++k) {
    const double r = k * 2.0 * kH / 400.0;
    const double fd = (w.value(r + e) - w.value(r - e)) / (2.0 * e);
    // Tolerance 1e-8 of the slope scale: central-difference error e^2 W''' / 6 ~ 1e-12 plus
    // round-off eps_mach W / e ~ 2e-10; the knots' jump in W'' adds at most e W''' there.
    EXPECT_NEAR(w.derivative(r), fd, 1e-8 * scale) << "r = " << r;
  }
}

TEST(Kernel, GradientIsAntisymmetricAndMatchesFiniteDifferences) {
  const CubicSplineKernel w(kH);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-2.1 * kH, 2.1 * kH);
  const double e = 1e-6 * kH;
  const double scale = w.value(0.0) / kH;
  for (int k = 0; k < 500; ++k) {
    const Vec2 xij(coordinate(random), coordinate(random));
    const double r = xij.norm();
    if (r < 1e-3 * kH) continue;  // the gradient is defined as zero at r = 0
    const Vec2 g = w.gradient(xij, r);
    // grad_i W(x_i - x_j) = -grad_j W: the same expression with x_ji = -x_ij. Exact: the
    // implementation multiplies the same scalar by -x_ij.
    EXPECT_EQ(w.gradient(-xij, r), -g);
    const Vec2 ex(e, 0.0), ey(0.0, e);
    const Vec2 fd((w.value((xij + ex).norm()) - w.value((xij - ex).norm())) / (2.0 * e),
                  (w.value((xij + ey).norm()) - w.value((xij - ey).norm())) / (2.0 * e));
    // Tolerance as in DerivativeMatchesFiniteDifferenceOfValue.
    EXPECT_NEAR(g.x(), fd.x(), 1e-8 * scale) << xij.transpose();
    EXPECT_NEAR(g.y(), fd.y(), 1e-8 * scale) << xij.transpose();
  }
  EXPECT_EQ(w.gradient(Vec2::Zero(), 0.0), Vec2::Zero());
}

}  // namespace
}  // namespace slopesph
