// Guard against soil that leaves the model (domain.h): a particle below the top of the rigid base
// or beyond a side wall is no longer held by any boundary and falls or flies on unchecked, and the
// summary would report its travel as a displacement of the slope. Checked at every step, in the
// drift's own pass over the soil (simulation_step.cc), right after each particle moves.
//
// Tolerance: 0.5 dp past the base's top or a wall. A soil centre starts dp/2 inside (domain.h);
// one that has passed the boundary line by another dp/2 is level with the base's top row, or with
// the first mirror images beyond a wall: it has gone through the boundary's own particles, which
// no boundary force lets a held particle do. Anything less is soil resting on a boundary, settled
// or squeezed against it (under gravity the seed's soil strains by about 0.2 % at the base).
#pragma once

#include <string>

#include "solver/domain.h"
#include "solver/particles.h"

namespace slopesph {

enum class ExitSide { inside, below_base, left_wall, right_wall };

struct DomainExit {
  long particle = -1;            // lowest index of a soil particle outside, -1 when all are inside
  Vec2 position = Vec2::Zero();  // m
  ExitSide side = ExitSide::inside;
};

constexpr double kDomainTolerance = 0.5;  // in dp, see above

// Which boundary `x` has crossed by more than the tolerance (below the base first, then the
// sides, which a periodic model does not have: wrap_into_period, domain.h); inside for a NaN
// position, which the stability guard reports.
ExitSide exit_side(const Vec2& x, const ModelDomain& domain);

// The exit of soil particle `first` (where it is and which boundary it crossed), or no exit when
// `first` is p.soil, the "none found" of a search for the lowest index outside.
DomainExit exit_of(const Particles& p, long first, const ModelDomain& domain);

// The lowest-numbered soil particle outside the domain. The result does not depend on `threads`.
DomainExit find_particle_outside(const Particles& p, const ModelDomain& domain, int threads);

// "particle 51 left the domain at (106.8, -1.4) m at t = 3.2 s (below the rigid base at y = 0 m)",
// "... (beyond the right wall at x = 106 m)" or, with free-field sides, "... (beyond the right
// free-field column at x = 106 m)".
std::string describe_exit(const DomainExit& exit, const ModelDomain& domain, double time);

// Throws ParticleLeftDomain (solver/simulation.h) naming `step` and `time` for an exit that is
// not `inside`. The solver's step finds the exit in its drift pass (simulation_step.cc).
void throw_if_outside(const DomainExit& exit, const ModelDomain& domain, long step, double time);

// The same from a pass of its own over the soil: throws when a soil particle is outside.
void check_particles_inside(const Particles& p, const ModelDomain& domain, long step, double time,
                            int threads);

}  // namespace slopesph
