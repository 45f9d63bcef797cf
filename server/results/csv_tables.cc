#include "server/results/csv_tables.h"

#include <array>
#include <cstdio>
#include <stdexcept>

#include "server/results/atomic_file.h"

namespace slopesph::results {

namespace {

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string number(double value) {
  std::array<char, 32> text{};
  std::snprintf(text.data(), text.size(), "%.17g", value);
  return text.data();
}

// One table: a header row, then one row per sample built by `row(i)`.
template <typename Row>
std::string table(const std::vector<std::string>& header, std::size_t rows, Row row) {
  std::string text;
  const auto add_line = [&text](const std::vector<std::string>& fields) {
    for (std::size_t k = 0; k < fields.size(); ++k) text += (k ? "," : "") + fields[k];
    text += '\n';
  };
  add_line(header);
  for (std::size_t i = 0; i < rows; ++i) add_line(row(i));
  return text;
}

// Per monitor, as /monitors/<name> holds them: displacement and velocity relative to the base,
// absolute acceleration, x then y.
constexpr std::array<const char*, 6> kMonitorColumns = {"ux_m",   "uy_m",    "vx_m_s",
                                                        "vy_m_s", "ax_m_s2", "ay_m_s2"};

std::string monitors_table(const RecordedSeries& series, const std::vector<std::string>& groups) {
  std::vector<std::string> header = {"time_s"};
  for (const std::string& group : groups) {
    for (const char* column : kMonitorColumns) header.push_back(csv_field(group + "_" + column));
  }
  return table(header, series.time.size(), [&](std::size_t i) {
    std::vector<std::string> fields = {number(series.time[i])};
    for (const RecordedSeries::MonitorSeries& monitor : series.monitors) {
      for (const std::vector<double>* xy :
           {&monitor.displacement, &monitor.velocity, &monitor.acceleration}) {
        fields.push_back(number((*xy)[2 * i]));
        fields.push_back(number((*xy)[2 * i + 1]));
      }
    }
    return fields;
  });
}

// The budget's terms in /energy's order (docs/results-format.md), J per metre out of plane.
std::string energy_table(const RecordedSeries& series) {
  const std::vector<std::string> header = {
      "time_s",          "kinetic_J_per_m",   "strain_J_per_m",
      "gravity_work_J_per_m", "base_work_J_per_m", "plastic_J_per_m",
      "rayleigh_J_per_m", "viscosity_J_per_m", "artificial_stress_work_J_per_m",
      "boundary_work_J_per_m", "pore_pressure_work_J_per_m", "side_dashpot_work_J_per_m",
      "side_stress_work_J_per_m", "base_dashpot_work_J_per_m", "damped_J_per_m"};
  return table(header, series.time.size(), [&](std::size_t i) {
    const Energies& e = series.energies[i];
    return std::vector<std::string>{
        number(series.time[i]), number(e.kinetic),     number(e.strain),
        number(e.gravity_work), number(e.base_work),   number(e.plastic),
        number(e.rayleigh),     number(e.viscosity),   number(e.artificial_stress_work),
        number(e.boundary_work), number(e.pore_pressure_work), number(e.side_dashpot_work),
        number(e.side_stress_work), number(e.base_dashpot_work), number(e.damped())};
  });
}

std::string input_motion_table(const RecordedSeries& series) {
  return table({"time_s", "acceleration_m_s2"}, series.time.size(), [&](std::size_t i) {
    return std::vector<std::string>{number(series.time[i]), number(series.input_acceleration[i])};
  });
}

}  // namespace

std::vector<std::filesystem::path> csv_table_paths(const std::filesystem::path& out_dir) {
  return {out_dir / "monitors.csv", out_dir / "energy.csv", out_dir / "input_motion.csv"};
}

void write_csv_tables(const std::filesystem::path& out_dir, const RecordedSeries& series,
                      const std::vector<std::string>& monitor_groups) {
  if (series.monitors.size() != monitor_groups.size() ||
      series.energies.size() != series.time.size() ||
      series.input_acceleration.size() != series.time.size()) {
    throw std::runtime_error("the recorded series differ in length: no CSV tables written");
  }
  const std::vector<std::filesystem::path> paths = csv_table_paths(out_dir);
  write_text_file_atomically(paths[0], monitors_table(series, monitor_groups));
  write_text_file_atomically(paths[1], energy_table(series));
  write_text_file_atomically(paths[2], input_motion_table(series));
}

}  // namespace slopesph::results
