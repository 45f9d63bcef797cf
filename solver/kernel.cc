#include "solver/kernel.h"

namespace slopesph {

CubicSplineKernel::CubicSplineKernel(double smoothing_length)
    : h_(smoothing_length),
      inv_h_(1.0 / smoothing_length),
      norm_(10.0 / (7.0 * kPi * smoothing_length * smoothing_length)) {}

double CubicSplineKernel::value(double r) const {
  const double q = r * inv_h_;
  if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  if (q < 2.0) {
    const double t = 2.0 - q;
    return norm_ * 0.25 * t * t * t;
  }
  return 0.0;
}

double CubicSplineKernel::derivative(double r) const {
  const double q = r * inv_h_;
  if (q < 1.0) return norm_ * inv_h_ * (-3.0 * q + 2.25 * q * q);
  if (q < 2.0) {
    const double t = 2.0 - q;
    return -norm_ * inv_h_ * 0.75 * t * t;
  }
  return 0.0;
}

Vec2 CubicSplineKernel::gradient(const Vec2& xij, double r) const {
  if (r <= 0.0) return Vec2::Zero();
  return (derivative(r) / r) * xij;
}

}  // namespace slopesph
