#include "server/results/h5_file.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace slopesph::results::h5 {
namespace {

constexpr unsigned kDeflateLevel = 4;                  // size/speed balance for float fields
constexpr std::size_t kTargetChunkBytes = 512 * 1024;  // below the reader's default 1 MiB cache

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  return id;
}

void check_status(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}

// Errors become exceptions here; HDF5's own stack dump on stderr would only confuse users.
void silence_hdf5_error_stack() {
  static const bool silenced = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

// Variable-length UTF-8: h5py reads it as str, and long texts (the scenario) live on the heap.
Handle utf8_string_type() {
  Handle type(check(H5Tcopy(H5T_C_S1), "copy the string type"), H5Tclose);
  check_status(H5Tset_size(type.id(), H5T_VARIABLE), "set the string size");
  check_status(H5Tset_cset(type.id(), H5T_CSET_UTF8), "set the string encoding");
  return type;
}

Handle scalar_space() { return {check(H5Screate(H5S_SCALAR), "create a dataspace"), H5Sclose}; }

void write_attribute(hid_t object, const std::string& name, hid_t file_type, hid_t memory_type,
                     const void* value) {
  Handle space = scalar_space();
  Handle attribute(
      check(H5Acreate2(object, name.c_str(), file_type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
            "create attribute " + name),
      H5Aclose);
  check_status(H5Awrite(attribute.id(), memory_type, value), "write attribute " + name);
}

Handle chunked_compressed_properties(const hsize_t* dims, int rank, std::size_t element_bytes) {
  Handle properties(check(H5Pcreate(H5P_DATASET_CREATE), "create dataset properties"), H5Pclose);
  const hsize_t columns = rank == 2 ? dims[1] : 1;
  const hsize_t rows_per_chunk =
      std::max<hsize_t>(1, kTargetChunkBytes / (element_bytes * std::max<hsize_t>(1, columns)));
  const hsize_t chunk[2] = {std::clamp<hsize_t>(dims[0], 1, rows_per_chunk),
                            std::max<hsize_t>(1, columns)};
  check_status(H5Pset_chunk(properties.id(), rank, chunk), "set chunking");
  // Shuffle groups the bytes of each value: floats then deflate far better.
  check_status(H5Pset_shuffle(properties.id()), "set the shuffle filter");
  check_status(H5Pset_deflate(properties.id(), kDeflateLevel), "set deflate");
  return properties;
}

void write_typed(hid_t parent, const std::string& name, const void* values, std::size_t count,
                 Shape shape, hid_t file_type, hid_t memory_type, std::size_t element_bytes,
                 const std::string& units) {
  if (count != shape.size()) {
    throw std::logic_error("dataset " + name + ": " + std::to_string(count) + " values for shape " +
                           std::to_string(shape.rows) + " x " + std::to_string(shape.columns));
  }
  const int rank = shape.columns > 0 ? 2 : 1;
  const hsize_t dims[2] = {shape.rows, shape.columns};
  // A chunk may not exceed a fixed dimension; an empty series (no samples) is made extendible.
  const hsize_t max_dims[2] = {shape.rows > 0 ? shape.rows : H5S_UNLIMITED, shape.columns};
  Handle space(check(H5Screate_simple(rank, dims, max_dims), "create a dataspace"), H5Sclose);
  Handle properties = chunked_compressed_properties(dims, rank, element_bytes);
  Handle dataset(check(H5Dcreate2(parent, name.c_str(), file_type, space.id(), H5P_DEFAULT,
                                  properties.id(), H5P_DEFAULT),
                       "create dataset " + name),
                 H5Dclose);
  if (count > 0) {
    check_status(H5Dwrite(dataset.id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values),
                 "write dataset " + name);
  }
  set_attribute(dataset.id(), "units", units);
}

}  // namespace

Handle::Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}

Handle::~Handle() {
  if (valid()) closer_(id_);
}

Handle::Handle(Handle&& other) noexcept
    : id_(std::exchange(other.id_, -1)), closer_(other.closer_) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    if (valid()) closer_(id_);
    id_ = std::exchange(other.id_, -1);
    closer_ = other.closer_;
  }
  return *this;
}

void Handle::close() {
  if (!valid()) return;
  const herr_t status = closer_(std::exchange(id_, -1));
  check_status(status, "close an object");
}

Handle create_file(const std::filesystem::path& path) {
  silence_hdf5_error_stack();
  return {check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                "create " + path.string()),
          H5Fclose};
}

Handle create_group(hid_t parent, const std::string& name) {
  return {check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                "create group " + name),
          H5Gclose};
}

void set_attribute(hid_t object, const std::string& name, const std::string& value) {
  set_attribute(object, name, value.c_str());
}

void set_attribute(hid_t object, const std::string& name, const char* value) {
  Handle type = utf8_string_type();
  write_attribute(object, name, type.id(), type.id(), &value);
}

void set_attribute(hid_t object, const std::string& name, double value) {
  write_attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void set_attribute(hid_t object, const std::string& name, std::int64_t value) {
  write_attribute(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void set_attribute(hid_t object, const std::string& name, std::uint8_t value) {
  write_attribute(object, name, H5T_STD_U8LE, H5T_NATIVE_UINT8, &value);
}

void write_dataset(hid_t parent, const std::string& name, const std::vector<double>& values,
                   Shape shape, const std::string& units) {
  write_typed(parent, name, values.data(), values.size(), shape, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
              sizeof(double), units);
}

void write_dataset(hid_t parent, const std::string& name, const std::vector<std::uint8_t>& values,
                   Shape shape, const std::string& units) {
  write_typed(parent, name, values.data(), values.size(), shape, H5T_STD_U8LE, H5T_NATIVE_UINT8,
              sizeof(std::uint8_t), units);
}

void write_dataset(hid_t parent, const std::string& name, const std::vector<std::int32_t>& values,
                   Shape shape, const std::string& units) {
  write_typed(parent, name, values.data(), values.size(), shape, H5T_STD_I32LE, H5T_NATIVE_INT32,
              sizeof(std::int32_t), units);
}

void write_dataset(hid_t parent, const std::string& name, const double* values, Shape shape,
                   const std::string& units) {
  write_typed(parent, name, values, shape.size(), shape, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
              sizeof(double), units);
}

void write_dataset(hid_t parent, const std::string& name, const std::uint8_t* values, Shape shape,
                   const std::string& units) {
  write_typed(parent, name, values, shape.size(), shape, H5T_STD_U8LE, H5T_NATIVE_UINT8,
              sizeof(std::uint8_t), units);
}

void write_dataset(hid_t parent, const std::string& name, const std::uint16_t* values,
                   Shape shape, const std::string& units) {
  write_typed(parent, name, values, shape.size(), shape, H5T_STD_U16LE, H5T_NATIVE_UINT16,
              sizeof(std::uint16_t), units);
}

void write_dataset(hid_t parent, const std::string& name, const std::uint32_t* values,
                   Shape shape, const std::string& units) {
  write_typed(parent, name, values, shape.size(), shape, H5T_STD_U32LE, H5T_NATIVE_UINT32,
              sizeof(std::uint32_t), units);
}

void write_text_records(hid_t parent, const std::string& name,
                        const std::vector<std::string>& members,
                        const std::vector<std::vector<std::string>>& rows,
                        const std::string& units) {
  // In memory a record is one `const char*` per member, which is what HDF5 converts a
  // variable-length string member from.
  const std::size_t record_bytes = members.size() * sizeof(const char*);
  Handle string_type = utf8_string_type();
  Handle record(check(H5Tcreate(H5T_COMPOUND, record_bytes), "create the record type"), H5Tclose);
  for (std::size_t m = 0; m < members.size(); ++m) {
    check_status(
        H5Tinsert(record.id(), members[m].c_str(), m * sizeof(const char*), string_type.id()),
        "add member " + members[m]);
  }
  std::vector<const char*> cells;
  cells.reserve(rows.size() * members.size());
  for (const std::vector<std::string>& row : rows) {
    if (row.size() != members.size()) {
      throw std::logic_error("dataset " + name + ": a record of " + std::to_string(row.size()) +
                             " strings for " + std::to_string(members.size()) + " members");
    }
    for (const std::string& cell : row) cells.push_back(cell.c_str());
  }
  write_typed(parent, name, cells.data(), rows.size(), Shape{rows.size(), 0}, record.id(),
              record.id(), record_bytes, units);
}

}  // namespace slopesph::results::h5
