#include "server/results/checkpoint.h"

#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <type_traits>

#include "server/results/atomic_file.h"
#include "server/results/h5_read.h"
#include "server/results/hdf5_lock.h"
#include "server/results/result_metadata.h"

namespace slopesph::results {
namespace {

template <typename T>
struct is_vector : std::false_type {};
template <typename T>
struct is_vector<std::vector<T>> : std::true_type {};

// The integer types a snapshot's integer arrays hold, as HDF5 memory types.
template <typename T>
hid_t integer_memory_type() {
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  if constexpr (std::is_same_v<T, std::uint16_t>) return H5T_NATIVE_UINT16;
  if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_NATIVE_UINT32;
  static_assert(std::is_same_v<T, std::uint8_t> || std::is_same_v<T, std::uint16_t> ||
                    std::is_same_v<T, std::uint32_t>,
                "a snapshot's integer arrays are unsigned 8, 16 or 32 bit");
  return -1;
}

// Shape of n records of T: n values, or n x doubles_in<T>() for a record of several.
template <typename T>
h5::Shape record_shape(std::size_t n) {
  constexpr std::size_t columns = doubles_in<T>();
  return {n, columns > 1 ? columns : 0};
}

// Doubles and records of doubles become float64 datasets (exact), arrays of integers integer
// datasets, and every other field (counts, flags, the stage) an int64 attribute.
struct SnapshotWriter {
  hid_t group;
  template <typename T>
  void operator()(const char* name, const T& field) const {
    if constexpr (is_vector<T>::value) {
      using E = typename T::value_type;
      if constexpr (doubles_in<E>() > 0) {
        h5::write_dataset(group, name, reinterpret_cast<const double*>(field.data()),
                          record_shape<E>(field.size()), "SI");
      } else {
        h5::write_dataset(group, name, field.data(), h5::Shape{field.size(), 0}, "1");
      }
    } else if constexpr (doubles_in<T>() > 0) {
      h5::write_dataset(group, name, reinterpret_cast<const double*>(&field),
                        h5::Shape{doubles_in<T>(), 0}, "SI");
    } else {
      h5::set_attribute(group, name, static_cast<std::int64_t>(field));
    }
  }
};

template <typename E>
void read_array(hid_t group, const char* name, std::vector<E>& field) {
  const std::vector<hsize_t> shape = h5::dataset_shape(group, name);
  constexpr std::size_t columns = doubles_in<E>();
  const bool fits = !shape.empty() && (columns > 1 ? shape.size() == 2 && shape[1] == columns
                                                   : shape.size() == 1);
  if (!fits) throw std::runtime_error(std::string("checkpoint: ") + name + " has the wrong shape");
  field.resize(shape[0]);
  if (field.empty()) return;
  if constexpr (columns > 0) {
    h5::read_dataset(group, name, H5T_NATIVE_DOUBLE, static_cast<void*>(field.data()));
  } else {
    h5::read_dataset(group, name, integer_memory_type<E>(), field.data());
  }
}

struct SnapshotReader {
  hid_t group;
  template <typename T>
  void operator()(const char* name, T& field) const {
    if constexpr (is_vector<T>::value) {
      read_array(group, name, field);
    } else if constexpr (doubles_in<T>() > 0) {
      if (h5::dataset_shape(group, name) != std::vector<hsize_t>{doubles_in<T>()})
        throw std::runtime_error(std::string("checkpoint: ") + name + " has the wrong shape");
      h5::read_dataset(group, name, H5T_NATIVE_DOUBLE, static_cast<void*>(&field));
    } else if constexpr (std::is_same_v<T, bool>) {
      field = h5::read_integer_attribute(group, name) != 0;
    } else {
      field = static_cast<T>(h5::read_integer_attribute(group, name));
    }
  }
};

std::string monitor_name(std::size_t i, const char* quantity) {
  return "monitor_" + std::to_string(i) + "_" + quantity;
}

// Visits the writer's state as visit_snapshot visits the solver's (the same two visitors).
template <typename State, typename Visit>
void visit_writer(State& w, Visit&& visit) {
  visit("frame_time", w.frame_times);
  visit("segment_frames", w.segment_frames);
  visit("sample_time", w.series.time);
  visit("input_acceleration", w.series.input_acceleration);
  visit("energies", w.series.energies);
  visit("particle_count", w.particle_count);
  visit("monitors", w.monitors);
  for (std::size_t i = 0; i < w.series.monitors.size(); ++i) {
    auto& m = w.series.monitors[i];
    // Names built here live for the call only: the visitors copy what they need.
    visit(monitor_name(i, "displacement").c_str(), m.displacement);
    visit(monitor_name(i, "velocity").c_str(), m.velocity);
    visit(monitor_name(i, "acceleration").c_str(), m.acceleration);
  }
}

// The writer's state in the shapes the visitors take (frame names follow from their index).
struct FlatWriterState {
  std::vector<double> frame_times;
  std::vector<std::uint32_t> segment_frames;
  RecordedSeries series;
  std::size_t particle_count = 0;
  std::size_t monitors = 0;
};

FlatWriterState flatten(const WriterState& w) {
  FlatWriterState f;
  for (const FrameRecord& frame : w.frames) f.frame_times.push_back(frame.time);
  for (std::size_t n : w.segment_frames) f.segment_frames.push_back(static_cast<std::uint32_t>(n));
  f.series = w.series;
  f.particle_count = w.particle_count;
  f.monitors = w.series.monitors.size();
  return f;
}

WriterState unflatten(const FlatWriterState& f) {
  WriterState w;
  for (std::size_t i = 0; i < f.frame_times.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frames/%06zu", i);
    w.frames.push_back({name, f.frame_times[i]});
  }
  w.segment_frames.assign(f.segment_frames.begin(), f.segment_frames.end());
  w.series = f.series;
  w.particle_count = f.particle_count;
  return w;
}

void write_header(hid_t file, const RunSnapshot& snapshot, const std::string& scenario_json) {
  h5::set_attribute(file, "checkpoint_format", kCheckpointFormat);
  h5::set_attribute(file, "code_version", code_version());
  h5::set_attribute(file, "result_format_version", kFormatVersion);
  h5::set_attribute(file, "scenario", scenario_json);
  h5::set_attribute(file, "scenario_hash", scenario_hash(scenario_json));
  h5::set_attribute(file, "stage", stage_name(snapshot.run.stage));
  h5::set_attribute(file, "step", static_cast<std::int64_t>(snapshot.solver.steps));
  h5::set_attribute(file, "time_s", snapshot.solver.time);
}

}  // namespace

std::string scenario_hash(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ULL;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

void write_checkpoint(const std::filesystem::path& path, const RunSnapshot& snapshot,
                      const WriterState& writer_state, const std::string& scenario_json) {
  const std::filesystem::path temporary = temporary_path(path);
  try {
    std::lock_guard lock(hdf5_mutex());
    h5::Handle file = h5::create_file(temporary);
    write_header(file.id(), snapshot, scenario_json);
    h5::Handle solver = h5::create_group(file.id(), "solver");
    visit_snapshot(snapshot, SnapshotWriter{solver.id()});
    solver.close();
    h5::Handle writer = h5::create_group(file.id(), "writer");
    const FlatWriterState flat = flatten(writer_state);
    visit_writer(flat, SnapshotWriter{writer.id()});
    writer.close();
    file.close();
  } catch (...) {
    remove_quietly(temporary);
    throw;
  }
  commit_file(temporary, path);
}

CheckpointHeader read_checkpoint_header(const std::filesystem::path& path) {
  std::lock_guard lock(hdf5_mutex());
  const h5::Handle file = h5::open_file_read_only(path);
  const hid_t f = file.id();
  CheckpointHeader header;
  header.checkpoint_format = h5::read_integer_attribute(f, "checkpoint_format");
  header.code_version = h5::read_string_attribute(f, "code_version");
  header.result_format = h5::read_string_attribute(f, "result_format_version");
  header.scenario_json = h5::read_string_attribute(f, "scenario");
  header.scenario_hash = h5::read_string_attribute(f, "scenario_hash");
  const std::string stage = h5::read_string_attribute(f, "stage");
  header.stage = stage == stage_name(Stage::shaking) ? Stage::shaking : Stage::gravity;
  header.step = static_cast<long>(h5::read_integer_attribute(f, "step"));
  header.time = h5::read_double_attribute(f, "time_s");
  return header;
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  std::lock_guard lock(hdf5_mutex());
  const h5::Handle file = h5::open_file_read_only(path);
  Checkpoint checkpoint;
  {
    const h5::Handle solver = h5::open_group(file.id(), "solver");
    visit_snapshot(checkpoint.snapshot, SnapshotReader{solver.id()});
  }
  const h5::Handle writer = h5::open_group(file.id(), "writer");
  FlatWriterState flat;
  flat.monitors = static_cast<std::size_t>(h5::read_integer_attribute(writer.id(), "monitors"));
  flat.series.monitors.resize(flat.monitors);
  visit_writer(flat, SnapshotReader{writer.id()});
  checkpoint.writer = unflatten(flat);
  return checkpoint;
}

std::string checkpoint_mismatch(const CheckpointHeader& header, const std::string& scenario_json) {
  if (header.checkpoint_format != kCheckpointFormat)
    return "it has checkpoint format " + std::to_string(header.checkpoint_format) +
           ", this code reads " + std::to_string(kCheckpointFormat);
  if (header.code_version != code_version())
    return "it was written by code " + header.code_version + ", this is " + code_version();
  if (header.result_format != kFormatVersion)
    return "it was written for result format " + header.result_format + ", this is " +
           kFormatVersion;
  if (header.scenario_json != scenario_json)
    return "it is of another scenario (hash " + header.scenario_hash + ", this one " +
           scenario_hash(scenario_json) + ")";
  return "";
}

}  // namespace slopesph::results
