// Empirical fits of Newmark displacement to the critical acceleration ratio a_c / a_max, used in
// hazard screening (validation.md section 5): a plausibility band for a computed displacement,
// not a check of the integration.
#pragma once

#include <cmath>

namespace slopesph::newmark {

// Jibson (2007), "Regression models for estimating coseismic landslide displacement", Engineering
// Geology 91, 209-218, eq. 6: log10 D_n = 0.215 + log10[(1 - r)^2.341 r^-1.438], D_n in cm,
// r = a_c / a_max in (0, 1); its standard deviation in log10 D_n is 0.510.
constexpr double kJibson2007Sigma = 0.510;
inline double jibson_2007_displacement_m(double critical_ratio) {
  const double r = critical_ratio;
  const double log10_cm = 0.215 + std::log10(std::pow(1.0 - r, 2.341) * std::pow(r, -1.438));
  return 0.01 * std::pow(10.0, log10_cm);
}

// Ambraseys & Menu (1988), "Earthquake-induced ground displacements", Earthquake Engineering and
// Structural Dynamics 16, 985-1006: log10 u = 0.90 + log10[(1 - r)^2.53 r^-1.09], u in cm.
inline double ambraseys_menu_1988_displacement_m(double critical_ratio) {
  const double r = critical_ratio;
  const double log10_cm = 0.90 + std::log10(std::pow(1.0 - r, 2.53) * std::pow(r, -1.09));
  return 0.01 * std::pow(10.0, log10_cm);
}

}  // namespace slopesph::newmark
