// Plane-strain stress and strain-rate containers. Tension positive throughout the project.
#pragma once

#include <Eigen/Core>

namespace slopesph {

// sigma_zz is carried because plane strain keeps eps_zz = 0, not sigma_zz = 0.
struct Stress {
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0;  // Pa

  Eigen::Matrix2d in_plane() const {
    Eigen::Matrix2d m;
    m << xx, xy, xy, yy;
    return m;
  }
  double mean() const { return (xx + yy + zz) / 3.0; }
};

inline Stress operator+(const Stress& a, const Stress& b) {
  return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.xy + b.xy};
}
inline Stress operator*(double s, const Stress& a) {
  return {s * a.xx, s * a.yy, s * a.zz, s * a.xy};
}

}  // namespace slopesph
