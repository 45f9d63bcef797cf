// DIR/checkpoint.h5: a running job's state, from which a restarted job or `slopesph run --resume`
// continues bit for bit (the solver's snapshot, solver/snapshot.h, and what the result writer has
// recorded, hdf5_writer.h), with the scenario and the code that made it. Written under a
// temporary name, fsynced and renamed, so a process killed while writing leaves the previous
// checkpoint whole. Layout: docs/results-format.md, "Checkpoints". Every HDF5 call holds
// hdf5_mutex().
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "server/results/hdf5_writer.h"
#include "solver/snapshot.h"

namespace slopesph::results {

inline constexpr const char* kCheckpointName = "checkpoint.h5";
// Version of the checkpoint's own layout; a checkpoint of another version is not read.
inline constexpr std::int64_t kCheckpointFormat = 1;

struct Checkpoint {
  RunSnapshot snapshot;
  WriterState writer;
};

// What a checkpoint says about itself, read without its arrays.
struct CheckpointHeader {
  std::int64_t checkpoint_format = 0;
  std::string code_version;     // the git commit of the code that wrote it
  std::string result_format;    // kFormatVersion of that code
  std::string scenario_json;    // the normalized scenario document, verbatim
  std::string scenario_hash;    // FNV-1a of scenario_json, hexadecimal (for people and logs)
  Stage stage = Stage::gravity;
  long step = 0;       // steps done
  double time = 0.0;   // s simulated, gravity loading included
};

// FNV-1a 64 of `text`, 16 hexadecimal digits: a short name for a scenario in messages.
std::string scenario_hash(const std::string& text);

void write_checkpoint(const std::filesystem::path& path, const RunSnapshot& snapshot,
                      const WriterState& writer, const std::string& scenario_json);
// Both throw std::runtime_error when the file cannot be read as a checkpoint.
CheckpointHeader read_checkpoint_header(const std::filesystem::path& path);
Checkpoint read_checkpoint(const std::filesystem::path& path);

// Why a checkpoint cannot continue a run of `scenario_json` with this code, as a sentence, or ""
// when it can.
std::string checkpoint_mismatch(const CheckpointHeader& header, const std::string& scenario_json);

}  // namespace slopesph::results
