#include "tests/results/synthetic_run.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace slopesph::testing {

Scenario synthetic_scenario() {
  Scenario scenario;
  scenario.name = "synthetic";
  scenario.output.monitors = {{"crest", Vec2(72.0, 50.0)}, {"toe", Vec2(30.0, 10.0)}};
  return scenario;
}

Summary synthetic_summary() {
  Summary summary;
  summary.crest_displacement_x = 1.25;
  summary.crest_displacement_y = -0.5;
  summary.crest_displacement = 1.3462912017836259;
  summary.max_displacement = 2.5;
  summary.displaced_area = 120.0;
  summary.displacement_threshold = 0.1;
  summary.runout_distance = 3.75;
  summary.slip_surface_formed = true;
  // m; the middle point has more than millimetre precision, which summary.json rounds away
  summary.slip_surface = {{30.5, 10.0}, {55.123456, 6.987654}, {87.25, 50.0}};
  summary.slip_surface_exits[0] = summary.slip_surface.front();
  summary.slip_surface_exits[1] = summary.slip_surface.back();
  summary.slip_surface_wall_clearance = 12.75;
  summary.max_plastic_strain = 0.42;
  summary.sheared_1pct = {.particles = 40, .area = 160.0};
  summary.sheared_10pct = {.particles = 9, .area = 36.0};
  summary.failed_particles = 17;
  summary.gravity.kinetic_energy_ratio = 1e-6;
  summary.gravity.max_velocity = 2e-4;
  summary.gravity.steps = 1234;
  summary.steps = 98765;
  summary.simulated_time = 0.2;
  summary.csph_fallbacks = 3;
  summary.highest_frequency = 2538.5;
  // |100 - (30 + 68)| / max(100, 30 + 68) = 0.02
  summary.energy = {.work_in = 100.0,
                    .stored = 30.0,
                    .dissipated = 68.0,
                    .balance_error = 0.02,
                    .loading_damping = 12.5};
  summary.warnings = {
      {"energy_balance", "the energy account closes to 2 % (work in 100 J/m, out 98 J/m)"},
      {"csph_fallbacks", "3 particle-steps fell back to the plain SPH gradient (det M \u2248 0)"},
  };
  return summary;
}

double synthetic_value(std::size_t frame, std::size_t particle, int component) {
  return 1000.0 * static_cast<double>(frame) + static_cast<double>(particle) + 0.125 * component;
}

double synthetic_frame_time(std::size_t frame) { return 0.5 * static_cast<double>(frame); }

double synthetic_sample_time(std::size_t sample) { return 0.01 * static_cast<double>(sample); }

Energies synthetic_energies(std::size_t sample) {
  const double t = synthetic_sample_time(sample);
  return {.kinetic = 1.0 + t,
          .strain = 2.0 + t,
          .gravity_work = 3.0 + t,
          .base_work = 4.0 + t,
          .plastic = 5.0 + t,
          .rayleigh = 6.0 + t,
          .viscosity = 7.0 + t,
          .artificial_stress_work = 8.0 + t,
          .boundary_work = 9.0 + t,
          .pore_pressure_work = 10.0 + t,
          .side_dashpot_work = 11.0 + t,
          .side_stress_work = 12.0 + t,
          .base_dashpot_work = 13.0 + t};
}

namespace {

struct FrameData {
  std::vector<Vec2> position, velocity, displacement;
  std::vector<Stress> stress;
  std::vector<double> plastic_strain, pore_pressure;
  std::vector<std::uint8_t> failed;
};

FrameData synthetic_frame(std::size_t frame, std::size_t particles) {
  FrameData data;
  for (std::size_t i = 0; i < particles; ++i) {
    auto v = [&](int component) { return synthetic_value(frame, i, component); };
    data.position.emplace_back(v(0), v(1));
    data.velocity.emplace_back(v(2), v(3));
    data.displacement.emplace_back(v(4), v(5));
    data.stress.push_back({v(6), v(7), v(8), v(9)});
    data.plastic_strain.push_back(v(10));
    data.pore_pressure.push_back(std::abs(v(11)));
    data.failed.push_back(static_cast<std::uint8_t>((frame + i) % 2));
  }
  return data;
}

Sample synthetic_sample(std::size_t index, std::size_t monitors) {
  const double t = synthetic_sample_time(index);
  Sample sample;
  sample.time = t;
  sample.input_acceleration = 6.0 * t;
  sample.energies = synthetic_energies(index);
  for (std::size_t m = 0; m < monitors; ++m) {
    const double k = static_cast<double>(m + 1);
    sample.monitors.push_back({Vec2(k * t, -k * t), Vec2(k, -k), Vec2(10 * k, -10 * k)});
  }
  return sample;
}

}  // namespace

void feed_synthetic_run(Observer& observer, const Scenario& scenario, SyntheticSize size) {
  ParticleTable table;
  for (std::size_t i = 0; i < size.particles; ++i) {
    table.initial_position.emplace_back(synthetic_value(0, i, 0), synthetic_value(0, i, 1));
    table.kind.push_back(i % 3 == 0 ? ParticleKind::boundary : ParticleKind::soil);
    table.material.push_back(0);
  }
  table.spacing = 0.5;
  table.smoothing_length = 0.6;
  observer.on_start(table);

  const std::size_t samples_per_frame = size.frames > 0 ? size.samples / size.frames + 1 : 0;
  std::size_t frame = 0;
  for (std::size_t s = 0; s < size.samples || frame < size.frames; ++s) {
    if (s < size.samples) observer.on_sample(synthetic_sample(s, scenario.output.monitors.size()));
    if (frame < size.frames && (s % samples_per_frame == 0 || s >= size.samples)) {
      const FrameData data = synthetic_frame(frame, size.particles);
      observer.on_frame({synthetic_frame_time(frame), &data.position, &data.velocity,
                         &data.displacement, &data.stress, &data.plastic_strain, &data.failed,
                         &data.pore_pressure});
      ++frame;
    }
  }
}

}  // namespace slopesph::testing
