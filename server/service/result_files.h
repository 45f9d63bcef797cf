// The files a successful job publishes, the one list the download route, the process
// description and the OpenAPI document's check read (results/run_job.cc writes them).
#pragma once

#include <string>

namespace slopesph::service {

struct ResultFile {
  const char* name;
  const char* media_type;
  const char* title;
};

inline constexpr ResultFile kResultFiles[] = {
    {"result.h5", "application/x-hdf5", "particle frames, monitors, energies (HDF5)"},
    {"result.xdmf", "application/xml", "XDMF index of result.h5, opens in ParaView"},
    {"summary.json", "application/json", "engineering summary"},
    {"monitors.csv", "text/csv", "monitor displacement, velocity, acceleration per sample (CSV)"},
    {"energy.csv", "text/csv", "energy budget terms per sample (CSV)"},
    {"input_motion.csv", "text/csv", "base acceleration per sample (CSV)"},
};

inline const ResultFile* find_result_file(const std::string& name) {
  for (const ResultFile& file : kResultFiles) {
    if (name == file.name) return &file;
  }
  return nullptr;
}

}  // namespace slopesph::service
