// Cubic-spline kernel (Monaghan & Lattanzio 1985; Liu & Liu 2003, eq. 3.6), 2D normalisation
// alpha_d = 10 / (7 pi h^2), support 2h. Seed eqs. 1-3 use it.
#pragma once

#include "solver/scenario.h"

namespace slopesph {

class CubicSplineKernel {
 public:
  explicit CubicSplineKernel(double smoothing_length);

  double h() const { return h_; }
  double support_radius() const { return 2.0 * h_; }

  double value(double r) const;       // W(r), 1/m^2
  double derivative(double r) const;  // dW/dr, 1/m^3
  // Gradient with respect to x_i of W(|x_i - x_j|): dW/dr (x_i - x_j) / r.
  Vec2 gradient(const Vec2& xij, double r) const;

 private:
  double h_;
  double inv_h_;
  double norm_;  // 10 / (7 pi h^2)
};

}  // namespace slopesph
