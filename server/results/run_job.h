// Runs one validated scenario to result files: DIR/result.h5, DIR/result.xdmf, DIR/summary.json.
// Shared by `slopesph run` and the service's workers. Files appear complete or not at all
// (written under temporary names, fsynced, renamed).
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "solver/observer.h"
#include "solver/scenario.h"
#include "solver/summary.h"

namespace slopesph::results {

struct JobFiles {
  std::filesystem::path hdf5;     // result.h5
  std::filesystem::path xdmf;     // result.xdmf
  std::filesystem::path summary;  // summary.json
};

// What a finished run leaves: its files, and the summary they carry (for callers that act on
// it, as on its warnings).
struct JobResult {
  JobFiles files;
  Summary summary;
};

struct JobOptions {
  int threads = 1;
  // Called from the solver thread at most every `progress_interval_s` of wall time, and at every
  // stage change. Must be cheap and must not throw.
  std::function<void(const Progress&)> on_progress;
  double progress_interval_s = 0.5;
};

// `scenario_json` is the normalized scenario document (api::ParsedScenario::normalized, dumped),
// stored verbatim in /metadata. Throws slopesph::NumericalInstability,
// slopesph::ParticleLeftDomain, slopesph::Cancelled, or std::runtime_error for I/O failures.
JobResult run_job(const Scenario& scenario, const std::string& scenario_json,
                  const std::filesystem::path& out_dir, const JobOptions& options,
                  const CancelToken& cancel);

// Summary as JSON text: its warnings first, then the same numbers as the /summary attributes in
// result.h5 (summary_fields.h).
std::string summary_to_json(const Summary& summary);

}  // namespace slopesph::results
