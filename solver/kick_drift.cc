#include "solver/kick_drift.h"

#include <algorithm>
#include <cmath>

namespace slopesph {

KickDriftChunk kick_and_drift_run(const KickDriftArrays& a, std::size_t first, std::size_t end,
                                  double dt, const Vec2& body, const ModelDomain& domain) {
  const bool periodic = domain.sides == SideBoundary::periodic;
  double stress = 0.0, artificial = 0.0, viscous = 0.0, damping = 0.0, gravity = 0.0, base = 0.0;
  double fastest2 = 0.0, moved2 = 0.0;
  bool nan = false;
  long outside = -1;
  for (std::size_t i = first; i < end; ++i) {
    const Vec2 before = a.velocity[i];
    Vec2 v = before + a.acceleration[i] * dt;
    if (a.side_fixed[i]) {  // boundaries.h: hold_on_side_wall
      v.x() = 0.0;
      a.acceleration[i].x() = 0.0;
    }
    a.velocity[i] = v;
    const Vec2 mean = 0.5 * (before + v) * (a.mass[i] * dt);  // m v dt
    stress += mean.dot(a.internal[i]);
    artificial += mean.dot(a.artificial[i]);
    viscous += mean.dot(a.viscous[i]);
    damping += mean.dot(a.damping[i]);
    if (a.stiffness_power) {
      const double damping_work = -a.stiffness_power[i] * dt;  // J/m
      stress -= damping_work;
      damping += damping_work;
    }
    gravity += mean.y() * body.y();
    base += mean.x() * body.x();
    const double speed2 = v.squaredNorm();
    nan |= std::isnan(speed2);
    fastest2 = std::max(fastest2, speed2);
    Vec2 x = a.position[i] + v * dt;
    a.displacement[i] += v * dt;
    // A wrapped particle has moved by a period against its listed position: the list is rebuilt.
    if (periodic) wrap_into_period(x, domain.walls);
    a.position[i] = x;
    if (a.listed) moved2 = std::max(moved2, (x - a.listed[i]).squaredNorm());
    if (outside < 0 && exit_side(x, domain) != ExitSide::inside) outside = static_cast<long>(i);
  }
  KickDriftChunk c;
  c.works[kStressWork] = stress;
  c.works[kArtificialWork] = artificial;
  c.works[kViscousWork] = viscous;
  c.works[kDampingWork] = damping;
  c.works[kGravityWork] = gravity;
  c.works[kBaseWork] = base;
  c.fastest2 = fastest2;
  c.moved2 = moved2;
  c.nan = nan;
  c.outside = outside;
  return c;
}

}  // namespace slopesph
