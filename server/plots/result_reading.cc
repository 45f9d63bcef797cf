#include "server/plots/result_reading.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include "server/results/h5_read.h"
#include "server/results/hdf5_lock.h"

namespace slopesph::plots {
namespace {

namespace h5 = results::h5;

// The budget's terms as docs/results-format.md lists them; `damped` (rayleigh + viscosity, kept
// for format 1.0's readers) would draw one term twice.
struct EnergyTerm {
  const char* dataset;
  const char* label;
  bool only_when_used = false;  // drawn only when not all zero (the free-field sides' terms)
};
constexpr EnergyTerm kEnergyTerms[] = {
    {"kinetic", "kinetic (stock)"},
    {"strain", "elastic strain (stock)"},
    {"gravity_work", "work of gravity"},
    {"base_work", "work of the base motion"},
    {"plastic", "plastic dissipation"},
    {"rayleigh", "Rayleigh damping"},
    {"viscosity", "artificial viscosity"},
    {"artificial_stress_work", "artificial stress work"},
    {"boundary_work", "base boundary work"},
    {"pore_pressure_work", "pore pressure work"},
    {"side_dashpot_work", "free-field dashpots", true},
    {"side_stress_work", "free-field stress work", true},
    {"base_dashpot_work", "base dashpot work"},
};

bool has_link(hid_t parent, const std::string& name) {
  return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0;
}

bool has_attribute(hid_t object, const std::string& name) {
  return H5Aexists(object, name.c_str()) > 0;
}

std::vector<double> read_doubles(hid_t parent, const std::string& name) {
  std::size_t size = 1;
  for (hsize_t dim : h5::dataset_shape(parent, name)) size *= dim;
  std::vector<double> values(size);
  if (size > 0) h5::read_dataset(parent, name, H5T_NATIVE_DOUBLE, values.data());
  return values;
}

// Column `column` of a rows x `columns` row-major array.
std::vector<double> column_of(const std::vector<double>& values, std::size_t columns,
                              std::size_t column) {
  std::vector<double> out;
  out.reserve(values.size() / columns);
  for (std::size_t i = column; i < values.size(); i += columns) out.push_back(values[i]);
  return out;
}

std::string frame_group_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frames/%06zu", index);
  return name;
}

// The children of `group`, in the order they were created when the file tracks it (the
// scenario's order for monitors), else by name.
std::vector<std::string> children_of(hid_t group) {
  H5G_info_t info{};
  if (H5Gget_info(group, &info) < 0) throw std::runtime_error("HDF5: cannot list a group");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    H5_index_t index = H5_INDEX_CRT_ORDER;
    ssize_t length = H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (length < 0) {
      index = H5_INDEX_NAME;
      length = H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    }
    if (length < 0) throw std::runtime_error("HDF5: cannot read a group member's name");
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    H5Lget_name_by_idx(group, ".", index, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(length));
    names.push_back(name);
  }
  return names;
}

MonitorSeries read_monitor(hid_t monitors, const std::string& group_name) {
  h5::Handle group = h5::open_group(monitors, group_name);
  MonitorSeries monitor;
  monitor.name = has_attribute(group.id(), "name")
                     ? h5::read_string_attribute(group.id(), "name") : group_name;
  monitor.time_s = read_doubles(group.id(), "time_s");
  const std::vector<double> u = read_doubles(group.id(), "displacement");
  const std::vector<double> a = read_doubles(group.id(), "acceleration");
  monitor.displacement_x_m = column_of(u, 2, 0);
  monitor.displacement_y_m = column_of(u, 2, 1);
  monitor.acceleration_x_m_s2 = column_of(a, 2, 0);
  monitor.acceleration_y_m_s2 = column_of(a, 2, 1);
  return monitor;
}

// The contract with the limit-equilibrium analysis (docs/results-format.md): three finite
// attributes of /summary, or none.
std::optional<Circle> circle_in(hid_t summary) {
  const char* names[] = {"critical_circle_centre_x_m", "critical_circle_centre_y_m",
                         "critical_circle_radius_m"};
  double values[3];
  for (int i = 0; i < 3; ++i) {
    if (!has_attribute(summary, names[i])) return std::nullopt;
    values[i] = h5::read_double_attribute(summary, names[i]);
    if (!std::isfinite(values[i])) return std::nullopt;
  }
  if (values[2] <= 0.0) return std::nullopt;
  return Circle{values[0], values[1], values[2]};
}

void read_summary(hid_t file, RunOverview& overview) {
  h5::Handle summary = h5::open_group(file, "summary");
  if (has_link(summary.id(), "slip_surface")) {
    const std::vector<double> points = read_doubles(summary.id(), "slip_surface");
    overview.slip_surface = {column_of(points, 2, 0), column_of(points, 2, 1)};
  }
  overview.critical_circle = circle_in(summary.id());
}

void read_series(hid_t file, RunOverview& overview) {
  h5::Handle monitors = h5::open_group(file, "monitors");
  for (const std::string& name : children_of(monitors.id()))
    overview.monitors.push_back(read_monitor(monitors.id(), name));
  h5::Handle motion = h5::open_group(file, "input_motion");
  overview.input_time_s = read_doubles(motion.id(), "time_s");
  overview.input_acceleration_m_s2 = read_doubles(motion.id(), "acceleration");
  h5::Handle energy = h5::open_group(file, "energy");
  overview.energy_time_s = read_doubles(energy.id(), "time_s");
  for (const EnergyTerm& term : kEnergyTerms) {
    if (!has_link(energy.id(), term.dataset)) continue;
    std::vector<double> values = read_doubles(energy.id(), term.dataset);
    const bool used = std::any_of(values.begin(), values.end(), [](double v) { return v != 0.0; });
    if (term.only_when_used && !used) continue;  // a roller or periodic run's picture as before
    overview.energy_terms_j_per_m.push_back({term.label, std::move(values)});
  }
}

}  // namespace

RunOverview read_overview(const std::filesystem::path& result_h5) {
  if (!std::filesystem::exists(result_h5))
    throw std::runtime_error(result_h5.string() + ": no such file");
  std::lock_guard lock(results::hdf5_mutex());
  h5::Handle file = h5::open_file_read_only(result_h5);
  RunOverview overview;
  h5::Handle metadata = h5::open_group(file.id(), "metadata");
  if (has_attribute(metadata.id(), "scenario_name"))
    overview.scenario_name = h5::read_string_attribute(metadata.id(), "scenario_name");
  if (has_attribute(metadata.id(), "scenario"))
    overview.scenario_json = h5::read_string_attribute(metadata.id(), "scenario");
  if (has_attribute(metadata.id(), "created_utc"))
    overview.created_utc = h5::read_string_attribute(metadata.id(), "created_utc");
  h5::Handle particles = h5::open_group(file.id(), "particles");
  overview.particle_spacing_m = h5::read_double_attribute(particles.id(), "spacing_m");
  h5::Handle frames = h5::open_group(file.id(), "frames");
  const std::int64_t count = h5::read_integer_attribute(frames.id(), "count");
  for (std::int64_t k = 0; k < count; ++k) {
    h5::Handle frame = h5::open_group(file.id(), frame_group_name(static_cast<std::size_t>(k)));
    overview.frame_times_s.push_back(h5::read_double_attribute(frame.id(), "time_s"));
  }
  read_summary(file.id(), overview);
  read_series(file.id(), overview);
  return overview;
}

ParticleFrame read_frame(const std::filesystem::path& result_h5, std::size_t index) {
  std::lock_guard lock(results::hdf5_mutex());
  h5::Handle file = h5::open_file_read_only(result_h5);
  h5::Handle frame = h5::open_group(file.id(), frame_group_name(index));
  h5::Handle particles = h5::open_group(file.id(), "particles");
  ParticleFrame out;
  out.index = index;
  out.time_s = h5::read_double_attribute(frame.id(), "time_s");
  const std::vector<double> position = read_doubles(frame.id(), "position");
  out.x_m = column_of(position, 2, 0);
  out.y_m = column_of(position, 2, 1);
  out.plastic_strain = read_doubles(frame.id(), "plastic_strain");
  const std::vector<double> u = read_doubles(frame.id(), "displacement");
  for (std::size_t i = 0; i + 1 < u.size(); i += 2) out.displacement_m.push_back(std::hypot(u[i], u[i + 1]));
  out.kind.resize(out.x_m.size());
  if (!out.kind.empty()) h5::read_dataset(particles.id(), "kind", H5T_NATIVE_UINT8, out.kind.data());
  return out;
}

std::size_t frame_nearest(const std::vector<double>& frame_times_s, double time_s) {
  if (frame_times_s.empty()) throw std::out_of_range("the result has no frames");
  const double first = frame_times_s.front();
  const double last = frame_times_s.back();
  const double half_interval =
      frame_times_s.size() > 1 ? 0.5 * (last - first) / double(frame_times_s.size() - 1) : 0.0;
  if (!(time_s >= first - half_interval && time_s <= last + half_interval)) {
    char message[160];
    std::snprintf(message, sizeof message, "time %g s is outside the run: its frames span %g to %g s",
                  time_s, first, last);
    throw std::out_of_range(message);
  }
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < frame_times_s.size(); ++k) {
    if (std::abs(frame_times_s[k] - time_s) < std::abs(frame_times_s[nearest] - time_s)) nearest = k;
  }
  return nearest;
}

}  // namespace slopesph::plots
