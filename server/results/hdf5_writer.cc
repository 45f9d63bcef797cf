#include "server/results/hdf5_writer.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <mutex>
#include <stdexcept>

#include "server/results/atomic_file.h"
#include "server/results/h5_file.h"
#include "server/results/h5_read.h"
#include "server/results/hdf5_lock.h"
#include "server/results/result_metadata.h"
#include "server/results/summary_fields.h"

namespace slopesph::results {

struct Hdf5ResultWriter::OpenFile {
  h5::Handle file;
  h5::Handle frames;
};

namespace {

using h5::Shape;

std::vector<double> flatten(const std::vector<Vec2>& points, int columns = 2) {
  std::vector<double> values;
  values.reserve(points.size() * static_cast<std::size_t>(columns));
  for (const Vec2& p : points) {
    values.push_back(p.x());
    values.push_back(p.y());
    if (columns == 3) values.push_back(0.0);  // z of the ParaView-ready copy
  }
  return values;
}

struct StressComponent {
  const char* name;
  double Stress::*member;
};
constexpr StressComponent kStressComponents[] = {
    {"xx", &Stress::xx}, {"yy", &Stress::yy}, {"zz", &Stress::zz}, {"xy", &Stress::xy}};

std::vector<double> flatten(const std::vector<Stress>& stresses) {
  std::vector<double> values;
  values.reserve(stresses.size() * 4);
  for (const Stress& s : stresses) values.insert(values.end(), {s.xx, s.yy, s.zz, s.xy});
  return values;
}

// The /energy datasets: every member of Energies (observer.h, which states their balance).
struct EnergyComponent {
  const char* name;
  double Energies::*member;
};
constexpr EnergyComponent kEnergyComponents[] = {
    {"kinetic", &Energies::kinetic},
    {"strain", &Energies::strain},
    {"gravity_work", &Energies::gravity_work},
    {"base_work", &Energies::base_work},
    {"plastic", &Energies::plastic},
    {"rayleigh", &Energies::rayleigh},
    {"viscosity", &Energies::viscosity},
    {"artificial_stress_work", &Energies::artificial_stress_work},
    {"boundary_work", &Energies::boundary_work},
    {"pore_pressure_work", &Energies::pore_pressure_work},
    {"side_dashpot_work", &Energies::side_dashpot_work},
    {"side_stress_work", &Energies::side_stress_work},
    {"base_dashpot_work", &Energies::base_dashpot_work},
};
// A member added to Energies must get its dataset (and its line in docs/results-format.md).
static_assert(sizeof(Energies) == std::size(kEnergyComponents) * sizeof(double),
              "every member of Energies needs an entry in kEnergyComponents");

template <typename Value>
std::vector<double> column(const std::vector<Energies>& energies, Value value) {
  std::vector<double> values;
  values.reserve(energies.size());
  for (const Energies& e : energies) values.push_back(value(e));
  return values;
}

void append(std::vector<double>& series, const Vec2& value) {
  series.push_back(value.x());
  series.push_back(value.y());
}

template <typename T>
const std::vector<T>& require(const std::vector<T>* field, std::size_t count, const char* name) {
  if (field == nullptr) throw std::logic_error(std::string("frame without ") + name);
  if (field->size() != count) {
    throw std::logic_error(std::string("frame field ") + name + " has " +
                           std::to_string(field->size()) + " values for " + std::to_string(count) +
                           " particles");
  }
  return *field;
}

// /summary/warnings, one record per warning, even when there is none: a reader need not ask
// whether it exists. Text has no dimension, hence units "1". Caller holds hdf5_mutex().
void write_warnings(hid_t summary_group, const std::vector<Warning>& warnings) {
  std::vector<std::string> members;
  for (const WarningMember& m : kWarningMembers) members.emplace_back(m.name);
  std::vector<std::vector<std::string>> rows;
  for (const Warning& warning : warnings) {
    std::vector<std::string>& row = rows.emplace_back();
    for (const WarningMember& m : kWarningMembers) row.push_back(warning.*m.member);
  }
  h5::write_text_records(summary_group, kWarningsName, members, rows, "1");
}

// /summary/strength_reduction_trials (summary_fields.h kStrengthTrialsName). Caller holds
// hdf5_mutex().
void write_strength_trials(hid_t summary_group, const std::vector<StrengthTrial>& trials) {
  h5::Handle group = h5::create_group(summary_group, kStrengthTrialsName);
  const Shape shape{trials.size(), 0};
  const auto column = [&](double StrengthTrial::*member) {
    std::vector<double> values;
    for (const StrengthTrial& t : trials) values.push_back(t.*member);
    return values;
  };
  std::vector<std::int32_t> steps;
  std::vector<std::vector<std::string>> outcomes;
  for (const StrengthTrial& t : trials) {
    steps.push_back(static_cast<std::int32_t>(t.steps));
    outcomes.push_back({outcome_name(t.outcome)});
  }
  h5::write_dataset(group.id(), "factor", column(&StrengthTrial::factor), shape, "1");
  h5::write_text_records(group.id(), "outcome", {"outcome"}, outcomes, "1");
  h5::write_dataset(group.id(), "hold_displacement", column(&StrengthTrial::hold_displacement),
                    shape, "m");
  h5::write_dataset(group.id(), "crest_displacement", column(&StrengthTrial::crest_displacement),
                    shape, "m");
  h5::write_dataset(group.id(), "max_plastic_strain", column(&StrengthTrial::max_plastic_strain),
                    shape, "1");
  h5::write_dataset(group.id(), "steps", steps, shape, "1");
}

std::string frame_group_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", index);
  return name;
}

}  // namespace

std::string monitor_group_name(const std::string& name, std::size_t index) {
  const bool usable = !name.empty() && name != "." && name.find('/') == std::string::npos;
  return usable ? name : "monitor_" + std::to_string(index);
}

std::filesystem::path segment_path(const std::filesystem::path& final_path, std::size_t k) {
  std::filesystem::path path = final_path;
  path += ".part" + std::to_string(k);
  return path;
}

Hdf5ResultWriter::Hdf5ResultWriter(std::filesystem::path final_path, const Scenario& scenario,
                                   const std::string& scenario_json)
    : final_path_(std::move(final_path)),
      temporary_path_(results::temporary_path(final_path_)),
      monitors_(scenario.output.monitors) {
  name_monitor_groups();
  series_.monitors.resize(monitors_.size());
  std::lock_guard lock(hdf5_mutex());
  file_ = std::make_unique<OpenFile>();
  file_->file = h5::create_file(temporary_path_);
  h5::Handle metadata = h5::create_group(file_->file.id(), "metadata");
  write_metadata(metadata.id(), scenario, scenario_json);
  file_->frames = h5::create_group(file_->file.id(), "frames");
}

Hdf5ResultWriter::Hdf5ResultWriter(std::filesystem::path final_path, const Scenario& scenario,
                                   const WriterState& state)
    : final_path_(std::move(final_path)),
      temporary_path_(results::temporary_path(final_path_)),
      monitors_(scenario.output.monitors),
      series_(state.series),
      frames_(state.frames),
      segment_frames_(state.segment_frames),
      particle_count_(state.particle_count),
      started_(true) {
  name_monitor_groups();
  if (segment_frames_.empty() || series_.monitors.size() != monitors_.size())
    throw std::runtime_error("the checkpoint's result writer state does not fit the scenario");
  for (std::size_t k = 0; k < segment_frames_.size(); ++k) {
    if (!std::filesystem::exists(segment_path(final_path_, k)))
      throw std::runtime_error("segment " + segment_path(final_path_, k).string() + " is missing");
  }
  remove_segments(final_path_, segment_frames_.size());
  std::lock_guard lock(hdf5_mutex());
  open_segment();
}

void Hdf5ResultWriter::name_monitor_groups() {
  for (std::size_t i = 0; i < monitors_.size(); ++i) {
    std::string group = monitor_group_name(monitors_[i].name, i);
    // Two monitors of one name would collide in /monitors; the second keeps its index instead.
    if (std::find(monitor_groups_.begin(), monitor_groups_.end(), group) != monitor_groups_.end()) {
      group = "monitor_" + std::to_string(i);
    }
    monitor_groups_.push_back(group);
  }
}

std::filesystem::path Hdf5ResultWriter::current_path() const {
  return segment_frames_.empty()
             ? temporary_path_
             : results::temporary_path(segment_path(final_path_, segment_frames_.size()));
}

void Hdf5ResultWriter::open_segment() {
  file_ = std::make_unique<OpenFile>();
  file_->file = h5::create_file(current_path());
  file_->frames = h5::create_group(file_->file.id(), "frames");
}

WriterState Hdf5ResultWriter::commit_segment() {
  if (!started_ || finished_) throw std::logic_error("commit_segment outside a run");
  std::lock_guard lock(hdf5_mutex());
  const std::filesystem::path written = current_path();
  file_->frames.close();
  file_->file.close();
  file_.reset();
  commit_file(written, segment_path(final_path_, segment_frames_.size()));
  segment_frames_.push_back(frames_.size());
  open_segment();
  return {particle_count_, frames_, series_, segment_frames_};
}

void Hdf5ResultWriter::remove_segments(const std::filesystem::path& final_path,
                                       std::size_t first) {
  const std::string prefix = final_path.filename().string() + ".part";
  std::error_code error;
  const std::filesystem::path folder =
      final_path.has_parent_path() ? final_path.parent_path() : std::filesystem::path(".");
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());  // "3" or "3.tmp"
    const std::size_t digits = rest.find_first_not_of("0123456789");
    if (digits == 0 || rest.empty()) continue;
    if (std::stoul(rest.substr(0, digits)) >= first) remove_quietly(entry.path());
  }
}

// Caller holds hdf5_mutex(). file_ is the closed last segment's successor: reopened here as
// result.h5.tmp with /metadata and /particles of segment 0 and every segment's frames.
void Hdf5ResultWriter::assemble_segments() {
  std::vector<std::filesystem::path> segments;
  for (std::size_t k = 0; k < segment_frames_.size(); ++k)
    segments.push_back(segment_path(final_path_, k));
  segments.push_back(current_path());
  file_->frames.close();
  file_->file.close();
  file_ = std::make_unique<OpenFile>();
  file_->file = h5::create_file(temporary_path_);
  {
    const h5::Handle first = h5::open_file_read_only(segments.front());
    h5::copy_object(first.id(), "metadata", file_->file.id());
    h5::copy_object(first.id(), "particles", file_->file.id());
  }
  file_->frames = h5::create_group(file_->file.id(), "frames");
  std::size_t frame = 0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const std::size_t end = k < segment_frames_.size() ? segment_frames_[k] : frames_.size();
    const h5::Handle segment = h5::open_file_read_only(segments[k]);
    const h5::Handle frames = h5::open_group(segment.id(), "frames");
    for (; frame < end; ++frame) h5::copy_object(frames.id(), frame_group_name(frame), file_->frames.id());
  }
  remove_quietly(segments.back());
}

Hdf5ResultWriter::~Hdf5ResultWriter() {
  if (finished_) return;
  {
    std::lock_guard lock(hdf5_mutex());
    file_.reset();
  }
  // The committed segments stay: a checkpoint may refer to them (run_job removes them).
  remove_quietly(current_path());
  remove_quietly(temporary_path_);
}

void Hdf5ResultWriter::on_start(const ParticleTable& particles) {
  if (started_) throw std::logic_error("on_start called twice");
  started_ = true;
  particle_count_ = particles.initial_position.size();
  const std::size_t n = particle_count_;
  std::vector<std::uint8_t> kind;
  for (ParticleKind k : particles.kind) kind.push_back(static_cast<std::uint8_t>(k));
  const std::vector<std::int32_t> material(particles.material.begin(), particles.material.end());
  if (kind.size() != n || material.size() != n) {
    throw std::logic_error("particle table: kind/material/position sizes differ");
  }
  std::lock_guard lock(hdf5_mutex());
  h5::Handle group = h5::create_group(file_->file.id(), "particles");
  h5::write_dataset(group.id(), "position", flatten(particles.initial_position), Shape{n, 2}, "m");
  h5::write_dataset(group.id(), "kind", kind, Shape{n, 0}, "1");
  h5::write_dataset(group.id(), "material", material, Shape{n, 0}, "1");
  // 0..N-1: the Polyvertex connectivity of result.xdmf (Xdmf3 readers make no cells without it).
  std::vector<std::int32_t> vertex_index(n);
  for (std::size_t i = 0; i < n; ++i) vertex_index[i] = static_cast<std::int32_t>(i);
  h5::write_dataset(group.id(), "vertex_index", vertex_index, Shape{n, 0}, "1");
  h5::set_attribute(group.id(), "count", static_cast<std::int64_t>(n));
  h5::set_attribute(group.id(), "kind_values", "0 soil, 1 boundary");
  std::string material_values;  // "0 stiff, 1 soft": the scenario's materials in order
  for (std::size_t k = 0; k < particles.material_names.size(); ++k)
    material_values += (k ? ", " : "") + std::to_string(k) + " " + particles.material_names[k];
  h5::set_attribute(group.id(), "material_values", material_values);
  h5::set_attribute(group.id(), "spacing_m", particles.spacing);
  h5::set_attribute(group.id(), "smoothing_length_m", particles.smoothing_length);
}

void Hdf5ResultWriter::on_frame(const FrameView& frame) {
  if (!started_) throw std::logic_error("on_frame before on_start");
  const std::size_t n = particle_count_;
  const auto& position = require(frame.position, n, "position");
  const auto& velocity = require(frame.velocity, n, "velocity");
  const auto& displacement = require(frame.displacement, n, "displacement");
  const auto& stress = require(frame.stress, n, "stress");
  const auto& plastic_strain = require(frame.plastic_strain, n, "plastic_strain");
  const auto& failed = require(frame.failed, n, "failed");

  const std::string name = frame_group_name(frames_.size());
  std::lock_guard lock(hdf5_mutex());
  h5::Handle group = h5::create_group(file_->frames.id(), name);
  h5::set_attribute(group.id(), "time_s", frame.time);
  const hid_t g = group.id();
  h5::write_dataset(g, "position", flatten(position), Shape{n, 2}, "m");
  h5::write_dataset(g, "velocity", flatten(velocity), Shape{n, 2}, "m/s");
  h5::write_dataset(g, "displacement", flatten(displacement), Shape{n, 2}, "m");
  // XDMF vectors are three-component; these copies (z = 0, nearly free once deflated) let
  // ParaView's Glyph and Warp By Vector use them without a Calculator.
  h5::write_dataset(g, "velocity_xyz", flatten(velocity, 3), Shape{n, 3}, "m/s");
  h5::write_dataset(g, "displacement_xyz", flatten(displacement, 3), Shape{n, 3}, "m");
  h5::write_dataset(g, "stress", flatten(stress), Shape{n, 4}, "Pa");
  // ParaView's Xdmf3 readers cannot select a column of `stress` (no HyperSlab support), so each
  // component is also its own dataset for the XDMF to name.
  for (const auto& [component, member] : kStressComponents) {
    std::vector<double> values;
    values.reserve(n);
    for (const Stress& s : stress) values.push_back(s.*member);
    h5::write_dataset(g, std::string("stress_") + component, values, Shape{n, 0}, "Pa");
  }
  h5::write_dataset(g, "plastic_strain", plastic_strain, Shape{n, 0}, "1");
  h5::write_dataset(g, "failed", failed, Shape{n, 0}, "1");
  // Written for every run, zero without a water table, so that a reader needs no case.
  const std::vector<double> dry(frame.pore_pressure ? 0 : n, 0.0);
  h5::write_dataset(g, "pore_pressure",
                    frame.pore_pressure ? require(frame.pore_pressure, n, "pore_pressure") : dry,
                    Shape{n, 0}, "Pa");
  frames_.push_back({"/frames/" + name, frame.time});
}

void Hdf5ResultWriter::on_sample(const Sample& sample) {
  if (sample.monitors.size() != monitors_.size()) {
    throw std::logic_error("sample has " + std::to_string(sample.monitors.size()) +
                           " monitors, the scenario " + std::to_string(monitors_.size()));
  }
  RecordedSeries& s = series_;
  s.time.push_back(sample.time);
  s.input_acceleration.push_back(sample.input_acceleration);
  s.energies.push_back(sample.energies);
  for (std::size_t i = 0; i < monitors_.size(); ++i) {
    append(s.monitors[i].displacement, sample.monitors[i].displacement);
    append(s.monitors[i].velocity, sample.monitors[i].velocity);
    append(s.monitors[i].acceleration, sample.monitors[i].acceleration);
  }
}

void Hdf5ResultWriter::finish(const Summary& summary) {
  if (finished_) throw std::logic_error("finish called twice");
  {
    std::lock_guard lock(hdf5_mutex());
    if (!segment_frames_.empty()) assemble_segments();
    h5::set_attribute(file_->frames.id(), "count", static_cast<std::int64_t>(frames_.size()));
    write_series();
    write_summary(summary);
    file_->frames.close();
    file_->file.close();
    file_.reset();
  }
  commit_file(temporary_path_, final_path_);
  finished_ = true;
}

// Caller holds hdf5_mutex().
void Hdf5ResultWriter::write_series() {
  const RecordedSeries& s = series_;
  const hid_t file = file_->file.id();
  const std::size_t t = s.time.size();
  {
    h5::Handle motion = h5::create_group(file, "input_motion");
    h5::write_dataset(motion.id(), "time_s", s.time, Shape{t, 0}, "s");
    h5::write_dataset(motion.id(), "acceleration", s.input_acceleration, Shape{t, 0}, "m/s^2");
    h5::set_attribute(motion.id(), "direction", "horizontal (x), absolute base acceleration");
  }
  {
    h5::Handle energy = h5::create_group(file, "energy");
    h5::write_dataset(energy.id(), "time_s", s.time, Shape{t, 0}, "s");
    for (const auto& [name, member] : kEnergyComponents) {
      const auto value = [member](const Energies& e) { return e.*member; };
      h5::write_dataset(energy.id(), name, column(s.energies, value), Shape{t, 0}, "J/m");
    }
    // Format 1.0's single damping series: readers written for it keep working.
    const auto damped = [](const Energies& e) { return e.damped(); };
    h5::write_dataset(energy.id(), "damped", column(s.energies, damped), Shape{t, 0}, "J/m");
  }
  h5::Handle monitors = h5::create_group(file, "monitors");
  for (std::size_t i = 0; i < monitors_.size(); ++i) {
    h5::Handle group = h5::create_group(monitors.id(), monitor_groups_[i]);
    const hid_t g = group.id();
    h5::set_attribute(g, "name", monitors_[i].name);
    h5::set_attribute(g, "x_m", monitors_[i].position.x());
    h5::set_attribute(g, "y_m", monitors_[i].position.y());
    h5::set_attribute(
        g, "reference",
        "displacement and velocity relative to the rigid base; acceleration absolute");
    h5::write_dataset(g, "time_s", s.time, Shape{t, 0}, "s");
    h5::write_dataset(g, "displacement", s.monitors[i].displacement, Shape{t, 2}, "m");
    h5::write_dataset(g, "velocity", s.monitors[i].velocity, Shape{t, 2}, "m/s");
    h5::write_dataset(g, "acceleration", s.monitors[i].acceleration, Shape{t, 2}, "m/s^2");
  }
}

// Caller holds hdf5_mutex().
void Hdf5ResultWriter::write_summary(const Summary& summary) {
  h5::Handle group = h5::create_group(file_->file.id(), "summary");
  for (const SummaryField& field : summary_fields(summary)) {
    std::visit(
        [&](const auto& value) {
          using T = std::decay_t<decltype(value)>;
          if constexpr (std::is_same_v<T, bool>) {
            h5::set_attribute(group.id(), field.name, static_cast<std::uint8_t>(value));
          } else {
            h5::set_attribute(group.id(), field.name, value);
          }
        },
        field.value);
  }
  write_warnings(group.id(), summary.warnings);
  if (summary.strength_reduction.present)
    write_strength_trials(group.id(), summary.strength_reduction.trials);
  for (const SummaryPolyline& polyline : kSummaryPolylines) {
    const std::vector<Vec2>& points = summary.*polyline.member;
    h5::write_dataset(group.id(), polyline.dataset_name, flatten(points), Shape{points.size(), 2},
                      "m");
  }
}

}  // namespace slopesph::results
