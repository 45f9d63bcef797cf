// The base of the model during shaking (`base`) and what a ground motion is the motion of
// (`ground_motion.motion_at`): a rigid base (the seed's) or a compliant one, Lysmer & Kuhlemeyer
// (1969) dashpots on an elastic half-space with the motion entering as an upward incident wave
// (solver/compliant_base.h, energy-and-boundaries.md section 4).
#include "api/scenario_fields.h"

namespace slopesph::api {

using namespace spec;

// A variant on "type", so that the half-space keys belong to the compliant form only: under a
// rigid base the solver never reads them (compliant_base.cc), and a document that gives them with
// "rigid" most likely meant "compliant"; the walker refuses them there, naming the form they
// belong to (the same rule as any key of another form, e.g. amplitude_gal in a record).
const VariantSpec& base_spec() {
  static const VariantSpec spec{
      .discriminator = "type",
      .forms = {
          {.name = "rigid",
           .object = {.doc = "Seed Figure 2: the base moves with the ground motion and reflects "
                             "every wave (the default)."},
           .select = [](Scenario& s) { s.base.type = BaseBoundary::Type::rigid; }},
          {.name = "compliant",
           .object =
               {.doc = "An elastic half-space under the model: dashpots rho c_s and rho c_p absorb "
                       "the waves coming down, and the ground motion, an outcrop motion, enters "
                       "as the upward incident wave of half its amplitude. Gravity loading always "
                       "stands on the rigid base; a compliant base then carries its static "
                       "reactions on dashpots.",
                .fields =
                    {
                        number("density_kg_m3", "kg_m3", nullptr, open_closed(0, 1.0e5),
                               "Density of the half-space under a compliant base. Absent: the "
                               "soil's above each base column (its saturated density below a "
                               "water table).",
                               [](Scenario& s, double v) { s.base.density = v; }),
                        number("youngs_modulus_pa", "pa", nullptr, open_closed(0, 1.0e13),
                               "Young's modulus of the half-space. Absent: the soil's above each "
                               "base column.",
                               [](Scenario& s, double v) { s.base.youngs_modulus = v; }),
                        number("poisson_ratio", "", nullptr, open(0, 0.5),
                               "Poisson's ratio of the half-space. Absent: the soil's above each "
                               "base column.",
                               [](Scenario& s, double v) { s.base.poisson_ratio = v; }),
                    }},
           .select = [](Scenario& s) { s.base.type = BaseBoundary::Type::compliant; }},
      }};
  return spec;
}

Field motion_at_field() {
  return choice(
      "motion_at", "outcrop", {"outcrop", "within"},
      "Where the motion was recorded: \"outcrop\" (on outcropping rock: twice the upward incident "
      "wave) or \"within\" (in the ground at the base's depth: the incident wave plus the waves "
      "coming down). A rigid base takes either as its own motion (exact for a within motion; "
      "for an outcrop motion, the idealisation of rock much stiffer than the soil); a compliant "
      "base needs an outcrop motion (a within one would need deconvolution through the model).",
      [](Scenario& s, const std::string& v) {
        s.ground_motion.motion_at = v == "within" ? GroundMotion::RecordedAt::within
                                                  : GroundMotion::RecordedAt::outcrop;
      });
}

}  // namespace slopesph::api
