// Isotropic linear elasticity in plane strain; wave speeds (validation.md section 2).
#pragma once

#include <cmath>

#include "solver/scenario.h"

namespace slopesph {

struct ElasticConstants {
  double shear;   // G, Pa
  double lambda;  // Lame's first parameter, Pa
  double bulk;    // K, Pa
  double p_wave;  // M = lambda + 2G, Pa (confined modulus)
};

inline ElasticConstants elastic_constants(const Material& m) {
  const double E = m.youngs_modulus, nu = m.poisson_ratio;
  const double shear = E / (2.0 * (1.0 + nu));
  const double lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  return {shear, lambda, lambda + 2.0 * shear / 3.0, lambda + 2.0 * shear};
}

// K0 = nu / (1 - nu): sigma_xx / sigma_yy of a laterally confined elastic column
// (validation.md section 1).
inline double lateral_stress_ratio(const Material& m) {
  return m.poisson_ratio / (1.0 - m.poisson_ratio);
}

inline double p_wave_speed(const Material& m) {
  return std::sqrt(elastic_constants(m).p_wave / m.density);  // m/s
}
inline double shear_wave_speed(const Material& m) {
  return std::sqrt(elastic_constants(m).shear / m.density);  // m/s
}

}  // namespace slopesph
