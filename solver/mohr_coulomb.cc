#include "solver/mohr_coulomb.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "solver/internal/stress_terms.h"

namespace slopesph {

namespace {

using Principal = Eigen::Vector3d;  // s1 >= s2 >= s3

// In-plane principal decomposition plus sigma_zz, sorted, remembering where each value came from.
struct Decomposition {
  Principal values;
  std::array<int, 3> source;  // 0: in-plane major, 1: in-plane minor, 2: zz
  double cos2, sin2;          // of twice the angle of the in-plane major direction
};

Decomposition decompose(const Stress& s) {
  const double centre = 0.5 * (s.xx + s.yy);
  const double half_diff = 0.5 * (s.xx - s.yy);
  const double radius = std::sqrt(half_diff * half_diff + s.xy * s.xy);  // no overflow in Pa
  Decomposition d;
  d.cos2 = radius > 0.0 ? half_diff / radius : 1.0;
  d.sin2 = radius > 0.0 ? s.xy / radius : 0.0;
  const std::array<double, 3> raw = {centre + radius, centre - radius, s.zz};
  std::array<int, 3> order = {0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return raw[a] > raw[b]; });
  for (int k = 0; k < 3; ++k) d.values[k] = raw[order[k]];
  d.source = order;
  return d;
}

Stress recompose(const Decomposition& d, const Principal& values) {
  std::array<double, 3> raw{};
  for (int k = 0; k < 3; ++k) raw[d.source[k]] = values[k];
  const double centre = 0.5 * (raw[0] + raw[1]);
  const double radius = 0.5 * (raw[0] - raw[1]);
  return {centre + radius * d.cos2, centre - radius * d.cos2, raw[2], radius * d.sin2};
}

double yield_principal(const Principal& s, const YieldSurface& f) {
  return (s[0] - s[2]) + (s[0] + s[2]) * f.sin_phi - f.two_c_cos_phi;
}

// The elastic check every particle makes every step.
double yield_value(const Stress& s, const YieldSurface& f) {
  return yield_value_of(mohr_circle<double>(s), s.zz, f);
}

// Gradient of the plane (a, b) yield function f = s_a - s_b + (s_a + s_b) sin(angle).
Principal plane_normal(int a, int b, double sin_angle) {
  Principal n = Principal::Zero();
  n[a] = 1.0 + sin_angle;
  n[b] = -(1.0 - sin_angle);
  return n;
}

Principal elastic_image(const ElasticConstants& e, const Principal& n) {
  return Principal::Constant(e.lambda * n.sum()) + 2.0 * e.shear * n;
}

Principal elastic_compliance(const ElasticConstants& e, const Principal& ds) {
  return (ds - Principal::Constant(e.lambda / (3.0 * e.lambda + 2.0 * e.shear) * ds.sum())) /
         (2.0 * e.shear);
}

bool ordered(const Principal& s, double tolerance) {
  return s[0] >= s[1] - tolerance && s[1] >= s[2] - tolerance;
}

}  // namespace

YieldSurface::YieldSurface(const Strength& s)
    : cohesion(s.cohesion),
      sin_phi(std::sin(s.friction)),
      two_c_cos_phi(2.0 * s.cohesion * std::cos(s.friction)),
      apex(s.cohesion / std::tan(s.friction)) {}

MohrCoulomb::MohrCoulomb(const ElasticConstants& elastic, const Strength& peak,
                         const Strength& residual, double dilation,
                         const PlasticityOptions& options)
    : elastic_(elastic),
      options_(options),
      peak_(peak),
      residual_(residual),
      peak_surface_(peak),
      residual_surface_(residual),
      sin_psi_(std::sin(dilation)) {}

double MohrCoulomb::yield_function(const Stress& stress, const Strength& strength) {
  return yield_value(stress, YieldSurface(strength));
}

PlasticReturn MohrCoulomb::return_map(const Stress& trial, std::uint8_t& failed) const {
  double accumulated = 0.0;  // unread without softening
  return return_map(trial, failed, accumulated);
}

Strength MohrCoulomb::softened(double accumulated) const {
  const double share = softens() ? std::min(1.0, accumulated / options_.softening_strain) : 1.0;
  return {peak_.cohesion + share * (residual_.cohesion - peak_.cohesion),
          peak_.friction + share * (residual_.friction - peak_.friction)};
}

PlasticReturn MohrCoulomb::return_map(const Stress& trial, std::uint8_t& failed,
                                      double& accumulated) const {
  // A non-finite trial passes through untouched so that the stability guard sees it.
  if (!std::isfinite(trial.xx + trial.yy + trial.zz + trial.xy)) return {trial, 0.0, 0.0, false};
  PlasticReturn sheared;
  if (softens()) {
    // The strength of the accumulated strain at the step's start (explicit in the softening).
    const YieldSurface surface(failed ? residual_ : softened(accumulated));
    sheared = return_to(trial, surface);
  } else {
    if (!failed && yield_value(trial, peak_surface_) <= 0.0) {
      sheared = {trial, 0.0, 0.0, false};
    } else {
      failed = 1;  // on the peak failure line once: the strength drops for good
      sheared = return_to(trial, residual_surface_);
    }
  }
  const PlasticReturn out = cut_tension(sheared);
  accumulated += out.plastic_shear;
  if (softens() && accumulated >= options_.softening_strain) failed = 1;
  return out;
}

namespace {

// Principal stresses above sigma_t returned to it with associated flow (n = the unit vector of
// each active principal direction): for the active set A, s_k - sum_{j in A} D_kj gamma_j = t,
// D = lambda 1 1^T + 2 G I; A grows from {1} to {1, 2} (edge) to all three (apex) until the
// others are below t. Returns the plastic strain increments.
Principal tension_return(Principal& s, double t, const ElasticConstants& e) {
  const double a = e.lambda + 2.0 * e.shear, b = e.lambda;
  Principal gamma = Principal::Zero();
  if (s[0] <= t) return gamma;
  gamma[0] = (s[0] - t) / a;
  if (s[1] - b * gamma[0] > t) {
    // Edge: gamma_1 and gamma_2 from [[a, b], [b, a]] gamma = (s1 - t, s2 - t).
    const double d1 = s[0] - t, d2 = s[1] - t, det = a * a - b * b;
    gamma[0] = (a * d1 - b * d2) / det;
    gamma[1] = (a * d2 - b * d1) / det;
    if (s[2] - b * (gamma[0] + gamma[1]) > t) {
      gamma = elastic_compliance(e, s - Principal::Constant(t));  // apex: all three at t
      s = Principal::Constant(t);
      return gamma;
    }
  }
  s -= elastic_image(e, gamma);
  return gamma;
}

}  // namespace

PlasticReturn MohrCoulomb::cut_tension(const PlasticReturn& sheared) const {
  const double t = options_.tensile_strength;
  const Decomposition d = decompose(sheared.stress);
  if (!(d.values[0] > t)) return sheared;
  Principal s = d.values;
  const Principal plastic = tension_return(s, t, elastic_);
  PlasticReturn out = sheared;
  out.stress = recompose(d, s);
  // The tension increment is coaxial with the shear one (the same principal frame): its plastic
  // shear strain, max - min, adds to the accumulated measure.
  out.plastic_shear += plastic.maxCoeff() - plastic.minCoeff();
  out.plastic_work += s.dot(plastic);
  out.yielded = true;
  return out;
}

PlasticReturn MohrCoulomb::return_to(const Stress& trial, const YieldSurface& m) const {
  const Decomposition d = decompose(trial);
  const Principal& s = d.values;
  const double f = yield_principal(s, m);
  if (f <= 0.0) return {trial, 0.0, 0.0, false};

  const double sin_phi = m.sin_phi;
  const double tolerance = 1e-9 * (std::abs(s[0]) + std::abs(s[2]) + m.cohesion + 1.0);
  const Principal n13 = plane_normal(0, 2, sin_psi_), m13 = plane_normal(0, 2, sin_phi);
  Principal result;
  Principal plastic_strain;

  // Main plane: one multiplier.
  const double dgamma = f / m13.dot(elastic_image(elastic_, n13));
  result = s - dgamma * elastic_image(elastic_, n13);
  plastic_strain = dgamma * n13;

  if (!ordered(result, tolerance)) {
    // Edge: s1 = s2 (second plane 2-3) or s2 = s3 (second plane 1-2), two multipliers.
    const bool right_edge = result[1] > result[0];
    const Principal n2 = right_edge ? plane_normal(1, 2, sin_psi_) : plane_normal(0, 1, sin_psi_);
    const Principal m2 = right_edge ? plane_normal(1, 2, sin_phi) : plane_normal(0, 1, sin_phi);
    const double f2 = m2.dot(s) - m.two_c_cos_phi;
    Eigen::Matrix2d a;
    const Principal dn1 = elastic_image(elastic_, n13), dn2 = elastic_image(elastic_, n2);
    a << m13.dot(dn1), m13.dot(dn2), m2.dot(dn1), m2.dot(dn2);
    const Eigen::Vector2d gammas = a.inverse() * Eigen::Vector2d(f, f2);
    result = s - gammas[0] * dn1 - gammas[1] * dn2;
    plastic_strain = gammas[0] * n13 + gammas[1] * n2;
    const bool edge_ok = gammas.minCoeff() >= 0.0 && ordered(result, tolerance);
    if (!edge_ok && sin_phi > 0.0) {
      // Apex: the hydrostatic tip of the cone, s = c cot(phi) in all directions.
      result = Principal::Constant(m.apex);
      plastic_strain = elastic_compliance(elastic_, s - result);
    }
  }

  PlasticReturn out;
  out.stress = recompose(d, result);
  out.plastic_shear = plastic_strain.maxCoeff() - plastic_strain.minCoeff();
  out.plastic_work = result.dot(plastic_strain);
  out.yielded = true;
  return out;
}

}  // namespace slopesph
