#include "stability/spencer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "solver/scenario.h"
#include "stability/bishop.h"

namespace slopesph::stability {

namespace {

constexpr double kResidualTolerance = 1e-12;  // of the mass's weight: a few hundred round-offs
constexpr int kMaxIterations = 30;
constexpr int kMaxHalvings = 12;
constexpr double kMaxAngleStep = 0.2;  // rad per Newton step: theta's residuals are far from linear

// The two equilibrium residuals divided by the mass's weight: force (sum Q) and moment
// (sum S - sum W (a + kh d / R), the moment about the centre divided by R).
using Residuals = std::array<double, 2>;

double largest(const Residuals& r) { return std::max(std::abs(r[0]), std::abs(r[1])); }

// The residuals at (F, kh, theta) and their derivatives by each.
struct Evaluation {
  Residuals value, by_factor, by_seismic, by_angle;
};

class SpencerEquations {
 public:
  SpencerEquations(std::vector<SliceTerms> terms, double tan_phi)
      : terms_(std::move(terms)), tan_phi_(tan_phi) {
    for (const SliceTerms& t : terms_) weight_ += t.weight;
  }

  // nullopt outside the domain: F <= 0, |theta| beyond the limit, or a slice's m_alpha(alpha -
  // theta) rejected (spencer.h). The derivatives are the formulas of spencer.h differentiated.
  std::optional<Evaluation> operator()(double f, double kh, double theta) const {
    if (!(f > 0.0) || !(std::abs(theta) < kMaximumSideForceAngle)) return std::nullopt;
    const double cos_t = std::cos(theta), sin_t = std::sin(theta), tp = tan_phi_;
    Evaluation e{};
    for (const SliceTerms& t : terms_) {
      const double sin_at = t.sin_alpha * cos_t - t.cos_alpha * sin_t;  // sin(alpha - theta)
      const double cos_at = t.cos_alpha * cos_t + t.sin_alpha * sin_t;  // cos(alpha - theta)
      const double m = cos_at + sin_at * tp / f;
      if (!(m > 0.0) || (sin_at < 0.0 && m < kMinimumMAlpha)) return std::nullopt;
      const double cohesion = t.cohesive_force / t.cos_alpha;  // N/m, c l
      const double pore = t.pore_force / t.cos_alpha;          // N/m, u l
      const double w = t.weight;
      // F S without Q: c l + (N - u l) tan(phi) with N's part from the weight.
      const double held = cohesion + (w * (t.cos_alpha - kh * t.sin_alpha) - pore) * tp;
      const double numerator = w * (t.sin_alpha + kh * t.cos_alpha) - held / f;
      const double q = numerator / m;
      const double normal = w * (t.cos_alpha - kh * t.sin_alpha) + q * sin_at;
      // d/dF, d/dkh, d/dtheta of q, then of the normal force and the moment term.
      const double q_f = (held / (f * f) + q * sin_at * tp / (f * f)) / m;
      const double q_k = (w * t.cos_alpha + w * t.sin_alpha * tp / f) / m;
      const double q_t = -q * (sin_at - cos_at * tp / f) / m;
      const double n_f = q_f * sin_at, n_k = -w * t.sin_alpha + q_k * sin_at;
      const double n_t = q_t * sin_at - q * cos_at;
      e.value[0] += q;
      const double resisting = cohesion + (normal - pore) * tp;  // F S: effective normal N - u l
      e.value[1] += resisting / f - w * (t.weight_lever + kh * t.seismic_lever);
      e.by_factor[0] += q_f;
      e.by_factor[1] += -resisting / (f * f) + n_f * tp / f;
      e.by_seismic[0] += q_k;
      e.by_seismic[1] += n_k * tp / f - w * t.seismic_lever;
      e.by_angle[0] += q_t;
      e.by_angle[1] += n_t * tp / f;
    }
    for (Residuals* r : {&e.value, &e.by_factor, &e.by_seismic, &e.by_angle})
      for (double& x : *r) x /= weight_;
    return e;
  }

  // sum W (a + kh d / R): what drives the mass about the centre, divided by R.
  double driving(double kh) const {
    double sum = 0.0;
    for (const SliceTerms& t : terms_) sum += t.weight * (t.weight_lever + kh * t.seismic_lever);
    return sum;
  }
  double seismic_driving() const { return driving(1.0) - driving(0.0); }

 private:
  std::vector<SliceTerms> terms_;
  double tan_phi_;
  double weight_ = 0.0;
};

// The two residuals as functions of the unknowns (u, theta), u being F or kh, with the Jacobian.
struct Point {
  Residuals value, by_u, by_angle;
};
using Equations = std::function<std::optional<Point>(double u, double theta)>;

struct Root {
  bool converged = false;
  double u = 0.0, theta = 0.0;
  int iterations = 0;
  std::string failure;
};

std::string describe_point(const char* unknown, double u, double theta) {
  char text[96];
  std::snprintf(text, sizeof text, "%s = %.6g, theta = %.4g deg", unknown, u, theta * 180.0 / kPi);
  return text;
}

// Newton's method on r(u, theta) = 0, each step halved until the largest residual falls.
Root newton(const Equations& r, const char* unknown, double u, double theta) {
  Root root{false, u, theta, 0, ""};
  std::optional<Point> at = r(u, theta);
  if (!at) {
    root.failure =
        "a slice's m_alpha is below 0.2 at the start, " + describe_point(unknown, u, theta);
    return root;
  }
  for (; root.iterations <= kMaxIterations; ++root.iterations) {
    if (largest(at->value) <= kResidualTolerance) {
      root.converged = true;
      return root;
    }
    const double a = at->by_u[0], b = at->by_angle[0], c = at->by_u[1], d = at->by_angle[1];
    const double det = a * d - b * c;
    if (!std::isfinite(det) || det == 0.0) break;
    double step_u = -(d * at->value[0] - b * at->value[1]) / det;
    double step_theta = -(a * at->value[1] - c * at->value[0]) / det;
    const double limit = std::min(1.0, kMaxAngleStep / std::abs(step_theta));
    step_u *= limit;
    step_theta *= limit;
    bool accepted = false;
    for (int halving = 0; halving < kMaxHalvings && !accepted; ++halving) {
      const std::optional<Point> next = r(root.u + step_u, root.theta + step_theta);
      if (next && largest(next->value) < largest(at->value)) {
        root.u += step_u;
        root.theta += step_theta;
        at = next;
        accepted = true;
      }
      step_u *= 0.5;
      step_theta *= 0.5;
    }
    if (!accepted) break;
  }
  char residuals[96];
  std::snprintf(residuals, sizeof residuals, " (residuals %.2g, %.2g of the weight)", at->value[0],
                at->value[1]);
  root.failure =
      "Newton's iteration stalled at " + describe_point(unknown, root.u, root.theta) + residuals;
  return root;
}

// The u of moment equilibrium alone at this theta (Newton in u on the moment residual).
std::optional<double> moment_root(const Equations& r, double u, double theta) {
  for (int iteration = 0; iteration <= kMaxIterations; ++iteration) {
    const std::optional<Point> at = r(u, theta);
    if (!at) return std::nullopt;
    if (std::abs(at->value[1]) <= kResidualTolerance) return u;
    if (!(at->by_u[1] != 0.0)) return std::nullopt;
    u -= at->value[1] / at->by_u[1];
  }
  return std::nullopt;
}

// Where Newton from theta = 0 fails: the force residual at the moment-equilibrium u, g(theta),
// scanned over the admissible angles outwards from 0; the first sign change bisected, then
// Newton from there. No sign change: no theta balances both, and the message says how near.
Root scan_angles(const Equations& r, const char* unknown, double u_start) {
  constexpr double kStep = kPi / 90.0;  // 2 degrees
  constexpr int kSteps = 40;            // to +-80 degrees, the domain's limit
  auto g = [&](double theta, double& u) -> std::optional<double> {
    const std::optional<double> root = moment_root(r, u, theta);
    if (!root) return std::nullopt;
    u = *root;
    return r(u, theta)->value[0];
  };
  double least = std::numeric_limits<double>::infinity(), least_at = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    for (const double sign : {1.0, -1.0}) {
      double lo = sign * k * kStep, hi = sign * (k + 1) * kStep, u = u_start;
      const std::optional<double> g_lo = g(lo, u);
      double u_hi = u;
      const std::optional<double> g_hi = g(hi, u_hi);
      if (g_lo && std::abs(*g_lo) < least) least = std::abs(*g_lo), least_at = lo;
      if (!g_lo || !g_hi || (*g_lo > 0.0) == (*g_hi > 0.0)) continue;
      double value_lo = *g_lo;
      for (int bisection = 0; bisection < 50; ++bisection) {
        const double middle = 0.5 * (lo + hi);
        const std::optional<double> g_middle = g(middle, u);
        if (!g_middle) break;
        if ((*g_middle > 0.0) == (value_lo > 0.0)) {
          lo = middle;
          value_lo = *g_middle;
        } else {
          hi = middle;
        }
      }
      return newton(r, unknown, u, 0.5 * (lo + hi));
    }
  }
  char text[200];
  std::snprintf(text, sizeof text,
                "no interslice force angle within +-80 deg balances the forces "
                "at the moment-equilibrium %s (the force residual keeps its sign; least %.2g of "
                "the weight, at theta = %.0f deg)",
                unknown, least, least_at * 180.0 / kPi);
  return {false, u_start, 0.0, 0, text};
}

Root solve(const Equations& r, const char* unknown, double u_start, bool scan) {
  const Root root = newton(r, unknown, u_start, 0.0);
  if (root.converged || !scan) return root;
  Root scanned = scan_angles(r, unknown, u_start);
  if (!scanned.converged && scanned.failure.rfind("Newton", 0) == 0) scanned.failure = root.failure;
  return scanned;
}

SpencerSolution solution_of(const Root& root, double f, double kh) {
  return {root.converged, f, kh, root.theta, root.iterations, root.failure};
}

}  // namespace

SpencerSolution spencer_factor_of_safety(const SlipMass& mass, const SlipCircle& circle,
                                         const Strength& strength, double kh, bool scan) {
  const SpencerEquations equations(slice_terms(mass, circle, strength), strength.tan_phi);
  if (!(equations.driving(kh) > 0.0))
    return {false, 0.0, kh, 0.0, 0, "no moment drives this mass about the circle's centre"};
  const double bishop = bishop_factor_of_safety(mass, circle, strength, kh);
  const double start = std::isfinite(bishop) ? bishop : 1.0;
  const Equations at = [&](double f, double theta) -> std::optional<Point> {
    const std::optional<Evaluation> e = equations(f, kh, theta);
    if (!e) return std::nullopt;
    return Point{e->value, e->by_factor, e->by_angle};
  };
  const Root root = solve(at, "F", start, scan);
  return solution_of(root, root.u, kh);
}

SpencerSolution spencer_yield_coefficient(const SlipMass& mass, const SlipCircle& circle,
                                          const Strength& strength, bool scan) {
  const SpencerEquations equations(slice_terms(mass, circle, strength), strength.tan_phi);
  if (!(equations.driving(0.0) > 0.0) || !(equations.seismic_driving() > 0.0))
    return {false, 1.0, 0.0, 0.0, 0, "the horizontal force does not drive this mass"};
  const double bishop = bishop_yield_coefficient(mass, circle, strength);
  const double start = std::isfinite(bishop) ? bishop : 0.0;
  const Equations at = [&](double kh, double theta) -> std::optional<Point> {
    const std::optional<Evaluation> e = equations(1.0, kh, theta);
    if (!e) return std::nullopt;
    return Point{e->value, e->by_seismic, e->by_angle};
  };
  const Root root = solve(at, "kh", start, scan);
  return solution_of(root, 1.0, root.u);
}

}  // namespace slopesph::stability
