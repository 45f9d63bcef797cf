// The typed, already-validated input of one simulation, in SI units.
// api/ builds it from JSON; the solver never sees JSON. Defaults are the seed paper's values
// (seed Table 1 for the soil, section 3 for the model set-up).
#pragma once

#include <cstdint>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace slopesph {

using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kStandardGravity = 9.80665;  // m/s^2
constexpr double kGal = 0.01;                 // m/s^2 per gal

inline double degrees_to_radians(double degrees) { return degrees * kPi / 180.0; }

// Parametric slope of seed Figure 2: base at y = 0, toe platform, face, crest platform.
struct SlopeGeometry {
  double height = 40.0;                    // m, crest above toe
  double face_angle = 45.0 * kPi / 180.0;  // rad
  double crest_width = 30.0;               // m
  double toe_width = 30.0;                 // m
  double foundation_depth = 10.0;          // m, toe platform above the rigid base
};

struct Geometry {
  enum class Type { slope, polygon };
  Type type = Type::slope;
  SlopeGeometry slope;
  std::vector<Vec2> vertices;  // m; for Type::polygon, counter-clockwise or not, simple
};

// Elastic + Mohr-Coulomb soil with a peak -> residual strength drop (seed eq. 17, Table 1).
struct Material {
  std::string name = "soil";                           // for zones and results
  double density = 1610.0;                             // kg/m^3 (above a water table: dry or moist)
  // kg/m^3 below the water table (Scenario::water_table); NaN: the same as `density`.
  double saturated_density = std::numeric_limits<double>::quiet_NaN();
  double youngs_modulus = 3.89e8;                      // Pa
  double poisson_ratio = 0.466;                        // -
  double cohesion_peak = 143300.0;                     // Pa
  double friction_angle_peak = 5.9 * kPi / 180.0;      // rad
  double cohesion_residual = 103100.0;                 // Pa
  double friction_angle_residual = 5.9 * kPi / 180.0;  // rad
  double dilation_angle = 0.0;                         // rad
  // Tension cut-off: the largest principal stress stays at or below it (Pa, tension positive);
  // infinity: none besides the Mohr-Coulomb apex c cot(phi) (1.39 MPa for the seed soil).
  double tensile_strength = std::numeric_limits<double>::infinity();
  // Plastic shear strain over which c and phi soften linearly from peak to residual; 0: the seed's
  // drop at first yield.
  double softening_plastic_strain = 0.0;
};

// The density of a material below the water table (kg/m^3).
inline double saturated_density(const Material& m) {
  return std::isnan(m.saturated_density) ? m.density : m.saturated_density;
}

// A water table (phreatic line) and the drained pore pressure below it, a given field
// (solver/pore_pressure.h): no generation under shaking. Empty `vertices`: dry ground.
struct WaterTable {
  // How the pressure head follows from the line: hydrostatic, u = rho_w g (y_line(x) - y)
  // (exact for a level line, no flow); or parallel_seepage, u = rho_w g (y_line(x) - y) cos^2 t
  // with t the inclination of the line's segment above the point (steady seepage parallel to a
  // straight line: the equipotentials are normal to it; Duncan & Wright 2014 sec. 6.11).
  enum class Head { hydrostatic, parallel_seepage };
  std::vector<Vec2> vertices;     // m, x strictly increasing; held level beyond either end
  double water_density = 1000.0;  // kg/m^3
  Head head = Head::hydrostatic;
};

// Index of a material in Scenario::materials.
using MaterialIndex = std::uint16_t;

// Where one of the scenario's materials lies (layered ground): a horizontal layer
// bottom <= y < top, or, when `vertices` is not empty, the region inside that polygon.
struct MaterialZone {
  MaterialIndex material = 0;
  double bottom = -std::numeric_limits<double>::infinity();  // m
  double top = std::numeric_limits<double>::infinity();      // m
  std::vector<Vec2> vertices;                                // m
};

// Side boundaries. roller (seed Figure 2): horizontal displacement fixed, walls mirror the soil.
// periodic: the model repeats sideways (a laterally infinite layer, for level-ground checks).
// free_field: rollers during gravity loading, then during shaking the ground beside the slope
// responds as a level site: a 1D free-field column at each side, coupled by dashpots and by
// ghosts that carry its motion and stress (solver/free_field.h).
enum class SideBoundary { roller, periodic, free_field };

// The base under the soil during shaking. Gravity loading always stands on the rigid base (static
// equilibrium on a fixed base); a compliant base then replaces it for the shaking stage with
// Lysmer & Kuhlemeyer (1969) dashpots of the elastic half-space below, which carry the static
// reactions and let the waves coming down leave the model (solver/compliant_base.h).
struct BaseBoundary {
  enum class Type { rigid, compliant };
  Type type = Type::rigid;
  // The half-space of a compliant base; NaN: the soil of the base particles of each column (the
  // soil above it).
  double density = std::numeric_limits<double>::quiet_NaN();         // kg/m^3
  double youngs_modulus = std::numeric_limits<double>::quiet_NaN();  // Pa
  double poisson_ratio = std::numeric_limits<double>::quiet_NaN();   // -
};

struct Discretization {
  double particle_spacing = 0.5;        // m
  double smoothing_length_ratio = 1.2;  // h / spacing
  int boundary_layers = 3;              // lines of fixed particles below the soil
  SideBoundary side_boundary = SideBoundary::roller;
};

// Seed eqs. 18-19: quarter-sine gravity ramp to g over `duration`, velocity damping (xi/dt) v.
struct GravityLoading {
  double duration = 5.0;              // s
  double damping_ratio = 0.005;       // xi, dimensionless
  double gravity = kStandardGravity;  // m/s^2
};

// Horizontal base acceleration.
struct GroundMotion {
  enum class Type { none, sine, record };
  Type type = Type::sine;
  // Where the motion was recorded (energy-and-boundaries.md section 4): at the surface of
  // outcropping rock (twice the upward incident wave, by free-surface doubling) or within the
  // ground at the base's depth (incident plus the waves coming down from the model). A rigid base
  // takes either as its own motion (exact for a within motion, the rigid-rock idealisation for an
  // outcrop one); a compliant base needs an outcrop motion (compliant_base.h).
  enum class RecordedAt { outcrop, within };
  RecordedAt motion_at = RecordedAt::outcrop;
  // sine
  double frequency = 1.2;  // Hz
  double amplitude = 6.0;  // m/s^2 (600 gal)
  double duration = 20.0;  // s of shaking
  double ramp = 2.0;       // s, linear ramp in and out
  // record
  double time_step = 0.02;           // s
  std::vector<double> acceleration;  // m/s^2, already scaled
};

// Rayleigh damping for SPH (seed eqs. 8-11), active during shaking only.
struct RayleighDamping {
  double alpha = 0.0;  // 1/s, mass-proportional
  double beta = 0.0;   // s, stiffness-proportional
};

// Monaghan (1989) artificial viscosity (seed eqs. 12-14): alpha linear, beta quadratic.
struct ArtificialViscosity {
  double alpha = 0.01;
  double beta = 0.001;
  double eta = 0.1;  // phi = eta h in eq. 13, keeps the denominator positive
};

// Monaghan (2000) / Gray, Monaghan & Swift (2001) artificial stress against tensile instability.
// Off by default: a pair force that no energy defines, it does work of its own, and on an undamped
// elastic slope it drove a growing mode (docs/validation.md); tension is bounded by the tension
// cut-off of Material instead.
struct ArtificialStress {
  bool enabled = false;
  double coefficient = 0.3;  // epsilon
  double exponent = 4.0;     // n in f_ij^n
};

struct TimeIntegration {
  double cfl = 0.2;  // dt = cfl h / (Vp + |v|max)
};

struct Monitor {
  std::string name;
  Vec2 position;  // m
};

struct Output {
  double frame_interval = 0.5;    // s between full particle frames
  double sample_interval = 0.01;  // s between monitor / energy / input-motion samples
  std::vector<Monitor> monitors;
  double displacement_threshold = 0.1;  // m, |u| above it counts as displaced
};

// What a run computes: the seed's gravity loading then shaking, or the factor of safety by strength
// reduction (solver/strength_reduction.h: gravity loading with c and tan(phi) divided by trial
// factors, no shaking).
enum class Analysis { dynamic, strength_reduction };

// The strength-reduction search (solver/strength_reduction.h). A trial of factor F is the gravity
// loading of the soil with reduced strength, then `hold` s more at full gravity; it fails when the
// crest moves more than `failure_displacement` during the hold (or the run diverges).
struct StrengthReduction {
  double lowest_factor = 0.5;         // F of the first trial, expected to stand
  double highest_factor = 3.0;        // F of the second trial, expected to fail
  double factor_tolerance = 0.02;     // bisection stops when failed - stable F is at most this
  double hold = 1.0;                   // s at full gravity after the ramp
  double failure_displacement = 0.01;  // m of crest displacement during the hold
};

struct Scenario {
  std::string name = "scenario";
  Analysis analysis = Analysis::dynamic;
  StrengthReduction strength_reduction;
  Geometry geometry;
  // The soils: materials[0] wherever no zone lies, and everywhere when there is one material
  // (the seed's uniform slope). A particle takes the material of the last zone that contains
  // the point it starts at (materials.h).
  std::vector<Material> materials = {Material{}};
  std::vector<MaterialZone> material_zones;
  WaterTable water_table;
  Discretization discretization;
  BaseBoundary base;
  GravityLoading gravity_loading;
  GroundMotion ground_motion;
  RayleighDamping damping;
  ArtificialViscosity artificial_viscosity;
  ArtificialStress artificial_stress;
  TimeIntegration time_integration;
  Output output;
};

}  // namespace slopesph
