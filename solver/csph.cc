#include "solver/csph.h"

#include <cmath>

#include <Eigen/LU>

namespace slopesph {

CsphCorrection csph_correction(const Eigen::Matrix2d& moment) {
  const double det = moment.determinant();
  if (!std::isfinite(det) || std::abs(det) < kCsphMinDeterminant)
    return {Eigen::Matrix2d::Identity(), true};
  return {moment.inverse(), false};
}

}  // namespace slopesph
