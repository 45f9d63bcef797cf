#include "solver/domain_guard.h"

#include <algorithm>
#include <sstream>

#include "solver/simulation.h"

namespace slopesph {

ExitSide exit_side(const Vec2& x, const ModelDomain& domain) {
  const double margin = kDomainTolerance * domain.spacing;  // m
  if (x.y() < domain.base_top_y - margin) return ExitSide::below_base;
  if (domain.sides == SideBoundary::periodic) return ExitSide::inside;
  if (x.x() < domain.walls.left - margin) return ExitSide::left_wall;
  if (x.x() > domain.walls.right + margin) return ExitSide::right_wall;
  return ExitSide::inside;
}

DomainExit find_particle_outside(const Particles& p, const ModelDomain& domain, int threads) {
  const auto soil = static_cast<long>(p.soil);
  long first = soil;  // the minimum over indices is the same in any order: thread-independent
#pragma omp parallel for num_threads(threads) schedule(static) reduction(min : first)
  for (long i = 0; i < soil; ++i) {
    if (exit_side(p.position[static_cast<std::size_t>(i)], domain) != ExitSide::inside)
      first = std::min(first, i);
  }
  return exit_of(p, first, domain);
}

DomainExit exit_of(const Particles& p, long first, const ModelDomain& domain) {
  if (first >= static_cast<long>(p.soil)) return {};
  const Vec2& x = p.position[static_cast<std::size_t>(first)];
  return {first, x, exit_side(x, domain)};
}

namespace {

// The side's name in a message: the sides are walls unless they are free-field columns (a
// periodic model has none to leave by).
const char* side_name(const ModelDomain& domain) {
  return domain.sides == SideBoundary::free_field ? "free-field column" : "wall";
}

}  // namespace

std::string describe_exit(const DomainExit& exit, const ModelDomain& domain, double time) {
  if (exit.side == ExitSide::inside) return "every soil particle is inside the domain";
  std::ostringstream text;
  text << "particle " << exit.particle << " left the domain at (" << exit.position.x() << ", "
       << exit.position.y() << ") m at t = " << time << " s (";
  switch (exit.side) {
    case ExitSide::below_base:
      text << "below the rigid base at y = " << domain.base_top_y << " m)";
      break;
    case ExitSide::left_wall:
      text << "beyond the left " << side_name(domain) << " at x = " << domain.walls.left << " m)";
      break;
    case ExitSide::right_wall:
      text << "beyond the right " << side_name(domain) << " at x = " << domain.walls.right
           << " m)";
      break;
    case ExitSide::inside:
      break;
  }
  return text.str();
}

void throw_if_outside(const DomainExit& exit, const ModelDomain& domain, long step, double time) {
  if (exit.side == ExitSide::inside) return;
  throw ParticleLeftDomain(describe_exit(exit, domain, time), step, time, exit.particle);
}

void check_particles_inside(const Particles& p, const ModelDomain& domain, long step, double time,
                            int threads) {
  throw_if_outside(find_particle_outside(p, domain, threads), domain, step, time);
}

}  // namespace slopesph
