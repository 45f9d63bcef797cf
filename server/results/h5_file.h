// A thin layer over the HDF5 C API: owned handles, typed datasets with a `units` attribute,
// scalar attributes. Callers hold hdf5_mutex() around every use (the library is serial).
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace slopesph::results::h5 {

// Owns one hid_t and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer);
  ~Handle();
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Closes now and reports failure (the destructor cannot). Throws std::runtime_error.
  void close();

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

Handle create_file(const std::filesystem::path& path);  // truncates
Handle create_group(hid_t parent, const std::string& name);

void set_attribute(hid_t object, const std::string& name, const std::string& value);  // UTF-8
void set_attribute(hid_t object, const std::string& name, const char* value);
void set_attribute(hid_t object, const std::string& name, double value);
void set_attribute(hid_t object, const std::string& name, std::int64_t value);
void set_attribute(hid_t object, const std::string& name, std::uint8_t value);

// Shape of a dataset: `rows` values, or rows x columns when columns > 0.
struct Shape {
  std::size_t rows = 0;
  std::size_t columns = 0;  // 0: one-dimensional
  std::size_t size() const { return rows * (columns > 0 ? columns : 1); }
};

// Chunked, shuffled and deflated dataset with a `units` attribute. `values` is row-major.
void write_dataset(hid_t parent, const std::string& name, const std::vector<double>& values,
                   Shape shape, const std::string& units);
void write_dataset(hid_t parent, const std::string& name, const std::vector<std::uint8_t>& values,
                   Shape shape, const std::string& units);
void write_dataset(hid_t parent, const std::string& name, const std::vector<std::int32_t>& values,
                   Shape shape, const std::string& units);

// The same from memory the caller owns, shape.size() values (a checkpoint's arrays, written
// without a copy).
void write_dataset(hid_t parent, const std::string& name, const double* values, Shape shape,
                   const std::string& units);
void write_dataset(hid_t parent, const std::string& name, const std::uint8_t* values, Shape shape,
                   const std::string& units);
void write_dataset(hid_t parent, const std::string& name, const std::uint16_t* values,
                   Shape shape, const std::string& units);
void write_dataset(hid_t parent, const std::string& name, const std::uint32_t* values,
                   Shape shape, const std::string& units);

// Text records: a one-dimensional dataset of compound records, one variable-length UTF-8 string
// member per entry of `members` (h5py reads it as a structured array). `rows[r][m]` is member m
// of record r. Chunked and deflated like every dataset, with its `units` attribute.
void write_text_records(hid_t parent, const std::string& name,
                        const std::vector<std::string>& members,
                        const std::vector<std::vector<std::string>>& rows,
                        const std::string& units);

}  // namespace slopesph::results::h5
