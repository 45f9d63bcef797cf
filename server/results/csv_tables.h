// monitors.csv, energy.csv and input_motion.csv: result.h5's sampled series (/monitors, /energy,
// /input_motion; docs/results-format.md) as plain tables for spreadsheets, one row per sample,
// the unit in every column's name. Numbers with 17 significant digits, so they read back as the
// HDF5 file's float64 bit for bit.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "server/results/hdf5_writer.h"

namespace slopesph::results {

// The tables beside result.h5 in `out_dir`, in the order they are written.
std::vector<std::filesystem::path> csv_table_paths(const std::filesystem::path& out_dir);

// Writes each table atomically (atomic_file.h). `monitor_groups`: each monitor's /monitors group
// name, the prefix of its columns. Throws std::runtime_error.
void write_csv_tables(const std::filesystem::path& out_dir, const RecordedSeries& series,
                      const std::vector<std::string>& monitor_groups);

}  // namespace slopesph::results
