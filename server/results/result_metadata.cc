#include "server/results/result_metadata.h"

#include <chrono>
#include <cstdint>
#include <ctime>

#include "server/results/h5_file.h"

#include "slopesph_version.h"  // SLOPESPH_GIT_COMMIT, generated at build time

namespace slopesph::results {
namespace {

std::string utc_now_rfc3339() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

void write_model_choices(hid_t group, const Scenario& scenario) {
  using h5::set_attribute;
  set_attribute(group, "kernel", "cubic spline (Monaghan & Lattanzio 1985), support 2h");
  set_attribute(group, "gradient", "CSPH corrected gradient (Chen et al. 1999)");
  set_attribute(group, "particle_spacing_m", scenario.discretization.particle_spacing);
  set_attribute(
      group, "smoothing_length_m",
      scenario.discretization.particle_spacing * scenario.discretization.smoothing_length_ratio);
  set_attribute(group, "rayleigh_damping", "mass and stiffness proportional (seed eqs. 8-11)");
  set_attribute(group, "rayleigh_alpha_1_s", scenario.damping.alpha);
  set_attribute(group, "rayleigh_beta_s", scenario.damping.beta);
  set_attribute(group, "artificial_viscosity", "Monaghan 1989 (seed eqs. 12-14)");
  set_attribute(group, "artificial_viscosity_alpha", scenario.artificial_viscosity.alpha);
  set_attribute(group, "artificial_viscosity_beta", scenario.artificial_viscosity.beta);
  set_attribute(group, "artificial_viscosity_eta", scenario.artificial_viscosity.eta);
  set_attribute(group, "artificial_stress",
                scenario.artificial_stress.enabled ? "Gray, Monaghan & Swift 2001" : "disabled");
  set_attribute(group, "artificial_stress_coefficient", scenario.artificial_stress.coefficient);
  set_attribute(group, "artificial_stress_exponent", scenario.artificial_stress.exponent);
  set_attribute(group, "material_model", "elastic + Mohr-Coulomb, peak to residual strength drop");
  set_attribute(group, "gravity_ramp", "quarter-sine");
  set_attribute(group, "gravity_duration_s", scenario.gravity_loading.duration);
  set_attribute(group, "gravity_damping_ratio", scenario.gravity_loading.damping_ratio);
  set_attribute(group, "gravity_m_s2", scenario.gravity_loading.gravity);
  set_attribute(group, "base_motion",
                scenario.base.type == BaseBoundary::Type::compliant
                    ? "body force -a_g(t) in a frame moving with the outcrop motion; a compliant "
                      "base, Lysmer-Kuhlemeyer dashpots on the relative velocity "
                      "(solver/compliant_base.h); accelerations recorded absolute"
                    : "body force -a_g(t) in the frame of the rigid base; accelerations recorded "
                      "absolute");
  set_attribute(group, "time_integration", "leapfrog");
  set_attribute(group, "cfl", scenario.time_integration.cfl);
}

}  // namespace

const char* code_version() { return SLOPESPH_GIT_COMMIT; }

void write_metadata(hid_t group, const Scenario& scenario, const std::string& scenario_json) {
  using h5::set_attribute;
  set_attribute(group, "format_version", kFormatVersion);
  set_attribute(group, "code_version", code_version());
  set_attribute(group, "created_utc", utc_now_rfc3339());
  set_attribute(group, "scenario_name", scenario.name);
  set_attribute(group, "scenario", scenario_json);
  set_attribute(group, "units", "SI; stress tension positive; plane strain");
  set_attribute(group, "frame_time_origin", "start of shaking (frame 0: end of gravity loading)");
  write_model_choices(group, scenario);
}

}  // namespace slopesph::results
