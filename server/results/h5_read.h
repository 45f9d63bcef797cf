// Reading back what h5_file.h writes (a checkpoint, the frame segments of a resumed run), through
// the HDF5 C API. Callers hold hdf5_mutex() around every use. Every function throws
// std::runtime_error naming what it could not read.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "server/results/h5_file.h"

namespace slopesph::results::h5 {

Handle open_file_read_only(const std::filesystem::path& path);
Handle open_group(hid_t parent, const std::string& name);

// Dimensions of dataset `name` in `parent` (one entry per rank).
std::vector<hsize_t> dataset_shape(hid_t parent, const std::string& name);
// Reads the whole dataset, converted to `memory_type`, into `values` (sized by the caller).
void read_dataset(hid_t parent, const std::string& name, hid_t memory_type, void* values);

std::int64_t read_integer_attribute(hid_t object, const std::string& name);
double read_double_attribute(hid_t object, const std::string& name);
std::string read_string_attribute(hid_t object, const std::string& name);  // variable length

// Copies object `name` (a group with everything under it) of `from` into `to` under the same
// name, chunks as they are.
void copy_object(hid_t from, const std::string& name, hid_t to);

}  // namespace slopesph::results::h5
