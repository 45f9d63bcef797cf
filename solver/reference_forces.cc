#include "solver/reference_forces.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <Eigen/LU>

#include "solver/csph.h"

namespace slopesph {

namespace {

// All particles binned in square cells of the kernel support: a plain hash of cell -> members.
class Bins {
 public:
  Bins(const std::vector<Vec2>& points, double cell) : points_(points), cell_(cell) {
    for (std::size_t j = 0; j < points.size(); ++j) bins_[key(cell_of(points[j]))].push_back(j);
  }
  template <typename Visit>
  void around(const Vec2& x, Visit&& visit) const {
    const Eigen::Vector2i c = cell_of(x);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const auto it = bins_.find(key({c.x() + dx, c.y() + dy}));
        if (it == bins_.end()) continue;
        for (std::size_t j : it->second) visit(j);
      }
  }

 private:
  Eigen::Vector2i cell_of(const Vec2& x) const {
    return {static_cast<int>(std::floor(x.x() / cell_)),
            static_cast<int>(std::floor(x.y() / cell_))};
  }
  static long long key(const Eigen::Vector2i& c) {
    return (static_cast<long long>(c.y()) << 32) ^ static_cast<unsigned>(c.x());
  }
  const std::vector<Vec2>& points_;
  double cell_;
  std::unordered_map<long long, std::vector<std::size_t>> bins_;
};

Eigen::Matrix2d in_plane(const Stress& s) {
  Eigen::Matrix2d m;
  m << s.xx, s.xy, s.xy, s.yy;
  return m;
}

Eigen::Matrix2d matrix(const GradientCorrection& c) {
  Eigen::Matrix2d m;
  m << c.xx, c.xy, c.xy, c.yy;
  return m;
}

// Calls visit(j, x_ij, r, g_ij) for every particle j within the support of x_i.
template <typename Visit>
void for_each_neighbour(const Particles& p, const Bins& bins, const CubicSplineKernel& kernel,
                        std::size_t i, Visit&& visit) {
  bins.around(p.position[i], [&](std::size_t j) {
    const Vec2 xij = p.position[i] - p.position[j];
    const double r = xij.norm();
    if (j == i || r >= kernel.support_radius()) return;
    visit(j, xij, r, Vec2(kernel.derivative(r) / r * xij));
  });
}

// Pass 1: C_i and L_i of the soil; the base's and ghosts' C.
void corrections_and_gradients(const Particles& p, const Bins& bins,
                               const CubicSplineKernel& kernel, ReferenceForces& out) {
  out.correction.resize(p.size());
  out.velocity_gradient.resize(p.soil);
  for (std::size_t i = 0; i < p.soil; ++i) {
    Eigen::Matrix2d moment = Eigen::Matrix2d::Zero(), raw = Eigen::Matrix2d::Zero();
    for_each_neighbour(p, bins, kernel, i, [&](std::size_t j, const Vec2&, double, const Vec2& g) {
      const double volume = p.mass[j] / p.density[j];
      moment += volume * (p.position[j] - p.position[i]) * g.transpose();
      raw += volume * (p.velocity[j] - p.velocity[i]) * g.transpose();
    });
    const double det = moment.determinant();
    const bool fallback = !std::isfinite(det) || std::abs(det) < kCsphMinDeterminant;
    const Eigen::Matrix2d inverse =
        fallback ? Eigen::Matrix2d(Eigen::Matrix2d::Identity()) : Eigen::Matrix2d(moment.inverse());
    out.velocity_gradient[i] = raw * inverse;
    out.correction[i] = {inverse(0, 0), inverse(0, 1), inverse(1, 1)};
  }
  for (std::size_t b = p.soil; b < p.real; ++b) out.correction[b] = uncorrected();
  for (std::size_t g = 0; g < p.ghost_source.size(); ++g) {
    GradientCorrection c = out.correction[p.ghost_source[g]];
    if (p.mirror_ghosts) c.xy = -c.xy;  // Q C Q, Q = diag(-1, 1)
    out.correction[p.real + g] = c;
  }
}

}  // namespace

ReferenceForces reference_forces(const Particles& p, const CubicSplineKernel& kernel,
                                 const MomentumParameters& m, ReferenceCorrections corrections) {
  const Bins bins(p.position, kernel.support_radius());
  ReferenceForces out;
  corrections_and_gradients(p, bins, kernel, out);
  if (corrections == ReferenceCorrections::carried) out.correction = p.correction;
  out.internal.resize(p.soil);
  out.viscous.resize(p.soil);
  for (std::size_t i = 0; i < p.soil; ++i) {
    Vec2 internal = Vec2::Zero(), viscous = Vec2::Zero();
    // a_i = (1 / rho_i) sum_j V_j (T_i + T_j) g_ij, T = sigma C with the total stress
    // sigma = sigma' - u I (pore_pressure.h); the artificial stress and the viscosity as
    // m_j (R_i + R_j) and m_j Pi_ij (forces.h).
    // A Matrix2d, not an Eigen expression: that would refer to the temporaries of the lambda.
    auto total = [&p](std::size_t k) -> Eigen::Matrix2d {
      return in_plane(p.stress[k]) - p.pore_pressure[k] * Eigen::Matrix2d::Identity();
    };
    const Eigen::Matrix2d t_i = total(i) * matrix(out.correction[i]);
    for_each_neighbour(p, bins, kernel, i, [&](std::size_t j, const Vec2& xij, double r, const Vec2& g) {
      const Eigen::Matrix2d t_j = total(j) * matrix(out.correction[j]);
      internal += p.mass[j] / p.density[j] / p.density[i] * (t_i + t_j) * g;
      if (m.artificial_stress)
        internal += p.mass[j] * std::pow(kernel.value(r) / m.kernel_at_spacing, m.artificial_exponent) *
                    (in_plane(p.artificial_stress[i]) + in_plane(p.artificial_stress[j])) * g;

      const Vec2 vij = p.velocity[i] - p.velocity[j];
      if (vij.dot(xij) < 0.0) {
        const double h = m.smoothing_length;
        const double phi = m.viscosity_eta * h;
        const double mu = h * vij.dot(xij) / (xij.squaredNorm() + phi * phi);
        const double rho = 0.5 * (p.density[i] + p.density[j]);
        const double pi_ij =
            (-m.viscosity_alpha * m.sound_speed * mu + m.viscosity_beta * mu * mu) / rho;
        viscous -= p.mass[j] * pi_ij * g;
      }
    });
    out.internal[i] = internal;
    out.viscous[i] = viscous;
  }
  return out;
}

double max_relative_difference(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double difference = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    difference = std::max(difference, (a[i] - b[i]).norm());
    scale = std::max(scale, b[i].norm());
  }
  return scale > 0.0 ? difference / scale : difference;
}

double max_relative_difference(const std::vector<Eigen::Matrix2d>& a,
                               const std::vector<Eigen::Matrix2d>& b) {
  double difference = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    difference = std::max(difference, (a[i] - b[i]).norm());
    scale = std::max(scale, b[i].norm());
  }
  return scale > 0.0 ? difference / scale : difference;
}

}  // namespace slopesph
