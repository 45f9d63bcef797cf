// Elastic-perfectly-plastic Mohr-Coulomb (seed eq. 17: tau_f = c + sigma tan phi) with the seed's
// strength drop: peak (c_p, phi_p) until a particle first reaches the failure line, residual
// (c_R, phi_R) from then on. Return mapping in principal stresses to the main plane, an edge or the
// apex (de Souza Neto, Peric & Owen 2008, ch. 8), non-associated flow with dilation angle psi.
// Principal stresses s1 >= s2 >= s3, tension positive:
//   f = (s1 - s3) + (s1 + s3) sin(phi) - 2 c cos(phi) <= 0,
// and, optionally, a tension cut-off (Rankine) s1 <= sigma_t with associated flow, returned to
// its plane, its edge or its apex in closed form after the shear return (energy-and-boundaries.md
// section 3); cutting tension lowers s1 more than the coupling lowers s3, so the result stays
// inside the shear surface. Optionally, instead of the seed's drop at first yield, a linear
// softening of c and phi from peak to residual over an accumulated plastic shear strain.
#pragma once

#include <cstdint>
#include <limits>

#include "solver/elasticity.h"
#include "solver/stress.h"

namespace slopesph {

struct Strength {
  double cohesion;  // Pa
  double friction;  // rad
};

// The constants of a Strength's yield surface, computed once instead of per particle and step.
struct YieldSurface {
  explicit YieldSurface(const Strength& strength);
  double cohesion;       // c, Pa
  double sin_phi;        // -
  double two_c_cos_phi;  // 2 c cos(phi), Pa
  double apex;           // c cot(phi), Pa (the hydrostatic tip; unused when phi = 0)
};

struct PlasticReturn {
  Stress stress;               // Pa, on or inside the active yield surface
  double plastic_shear = 0.0;  // increment of accumulated plastic shear strain (max - min), -
  double plastic_work = 0.0;   // sigma : d eps_p, J/m^3
  bool yielded = false;
};

// What a MohrCoulomb has besides its two strengths: no tension cut-off (the apex c cot(phi)) and
// the seed's drop at first yield unless set.
struct PlasticityOptions {
  double tensile_strength = std::numeric_limits<double>::infinity();  // sigma_t, Pa
  double softening_strain = 0.0;  // plastic shear strain from peak to residual; 0: sudden drop
};

class MohrCoulomb {
 public:
  MohrCoulomb(const ElasticConstants& elastic, const Strength& peak, const Strength& residual,
              double dilation, const PlasticityOptions& options = {});

  // Yield function f of `stress` for `strength` (Pa; > 0 outside the surface).
  static double yield_function(const Stress& stress, const Strength& strength);

  // Returns the admissible stress for the elastic trial stress. `failed` is the particle's
  // strength-drop flag: set when the trial first reaches the peak surface (with softening: when
  // the particle is fully softened). `accumulated` is its plastic shear strain since the start of
  // the run, which softening reads and this adds to.
  PlasticReturn return_map(const Stress& trial, std::uint8_t& failed, double& accumulated) const;
  // Without a softening state: the seed's drop (softening_strain must be 0).
  PlasticReturn return_map(const Stress& trial, std::uint8_t& failed) const;

  // The strength after `accumulated` plastic shear strain (peak to residual, linear in it).
  Strength softened(double accumulated) const;
  bool softens() const { return options_.softening_strain > 0.0; }
  double tensile_strength() const { return options_.tensile_strength; }

  const Strength& peak() const { return peak_; }
  const Strength& residual() const { return residual_; }
  const YieldSurface& peak_surface() const { return peak_surface_; }
  const YieldSurface& residual_surface() const { return residual_surface_; }

 private:
  PlasticReturn return_to(const Stress& trial, const YieldSurface& surface) const;
  // The trial after the shear return: back to the cut-off where s1 > sigma_t.
  PlasticReturn cut_tension(const PlasticReturn& sheared) const;

  ElasticConstants elastic_;
  PlasticityOptions options_;
  Strength peak_, residual_;
  YieldSurface peak_surface_, residual_surface_;
  double sin_psi_;
};

}  // namespace slopesph
