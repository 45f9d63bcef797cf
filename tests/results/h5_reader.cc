#include "tests/results/h5_reader.h"

#include <mutex>
#include <stdexcept>

#include "server/results/hdf5_lock.h"

namespace slopesph::testing {
namespace {

using results::hdf5_mutex;

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5 read: " + what);
  return id;
}

struct Closer {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Closer() { close(id); }
};

template <typename T>
std::vector<T> read_all(hid_t file, const std::string& path, hid_t memory_type) {
  Closer dataset{check(H5Dopen2(file, path.c_str(), H5P_DEFAULT), path), H5Dclose};
  Closer space{check(H5Dget_space(dataset.id), path), H5Sclose};
  std::vector<T> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id)));
  if (!values.empty()) {
    check(H5Dread(dataset.id, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), path);
  }
  return values;
}

herr_t collect_dataset(hid_t, const char* name, const H5O_info_t* info, void* paths) {
  if (info->type == H5O_TYPE_DATASET) {
    static_cast<std::vector<std::string>*>(paths)->push_back(std::string("/") + name);
  }
  return 0;
}

herr_t collect_attribute(hid_t, const char* name, const H5A_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}

}  // namespace

H5Reader::H5Reader(const std::filesystem::path& path) {
  std::lock_guard lock(hdf5_mutex());
  file_ = check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open " + path.string());
}

H5Reader::~H5Reader() {
  std::lock_guard lock(hdf5_mutex());
  H5Fclose(file_);
}

bool H5Reader::exists(const std::string& path) const {
  std::lock_guard lock(hdf5_mutex());
  // Check each link of the path: H5Lexists on "/a/b" fails when "/a" is missing.
  std::size_t position = 0;
  while ((position = path.find('/', position + 1)) != std::string::npos) {
    if (H5Lexists(file_, path.substr(0, position).c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::size_t> H5Reader::shape(const std::string& dataset_path) const {
  std::lock_guard lock(hdf5_mutex());
  Closer dataset{check(H5Dopen2(file_, dataset_path.c_str(), H5P_DEFAULT), dataset_path), H5Dclose};
  Closer space{check(H5Dget_space(dataset.id), dataset_path), H5Sclose};
  hsize_t dims[8];
  const int rank = H5Sget_simple_extent_dims(space.id, dims, nullptr);
  return {dims, dims + rank};
}

std::vector<double> H5Reader::doubles(const std::string& dataset) const {
  std::lock_guard lock(hdf5_mutex());
  return read_all<double>(file_, dataset, H5T_NATIVE_DOUBLE);
}

std::vector<std::uint8_t> H5Reader::bytes(const std::string& dataset) const {
  std::lock_guard lock(hdf5_mutex());
  return read_all<std::uint8_t>(file_, dataset, H5T_NATIVE_UINT8);
}

H5Reader::TextRecords H5Reader::text_records(const std::string& path) const {
  std::lock_guard lock(hdf5_mutex());
  Closer dataset{check(H5Dopen2(file_, path.c_str(), H5P_DEFAULT), path), H5Dclose};
  Closer file_type{check(H5Dget_type(dataset.id), path), H5Tclose};
  if (H5Tget_class(file_type.id) != H5T_COMPOUND) throw std::runtime_error(path + ": not records");
  TextRecords records;
  const int count = H5Tget_nmembers(file_type.id);
  Closer string_type{check(H5Tcopy(H5T_C_S1), "string type"), H5Tclose};
  check(H5Tset_size(string_type.id, H5T_VARIABLE), "string size");
  check(H5Tset_cset(string_type.id, H5T_CSET_UTF8), "string encoding");
  const std::size_t width = static_cast<std::size_t>(count) * sizeof(char*);
  Closer memory_type{check(H5Tcreate(H5T_COMPOUND, width), "record type"), H5Tclose};
  for (int m = 0; m < count; ++m) {
    char* name = H5Tget_member_name(file_type.id, static_cast<unsigned>(m));
    records.members.emplace_back(name);
    H5free_memory(name);
    check(H5Tinsert(memory_type.id, records.members.back().c_str(),
                    static_cast<std::size_t>(m) * sizeof(char*), string_type.id),
          "record member");
  }
  Closer space{check(H5Dget_space(dataset.id), path), H5Sclose};
  const auto rows = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id));
  std::vector<char*> cells(rows * static_cast<std::size_t>(count), nullptr);
  if (rows == 0) return records;
  check(H5Dread(dataset.id, memory_type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, cells.data()), path);
  for (std::size_t r = 0; r < rows; ++r) {
    auto& row = records.rows.emplace_back();
    for (int m = 0; m < count; ++m) {
      const char* cell = cells[r * static_cast<std::size_t>(count) + static_cast<std::size_t>(m)];
      row.emplace_back(cell != nullptr ? cell : "");
    }
  }
  H5Dvlen_reclaim(memory_type.id, space.id, H5P_DEFAULT, cells.data());
  return records;
}

bool H5Reader::has_attribute(const std::string& object, const std::string& name) const {
  std::lock_guard lock(hdf5_mutex());
  return H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::string H5Reader::string_attribute(const std::string& object, const std::string& name) const {
  std::lock_guard lock(hdf5_mutex());
  Closer attribute{
      check(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
            object + "@" + name),
      H5Aclose};
  Closer type{check(H5Aget_type(attribute.id), name), H5Tclose};
  if (H5Tget_class(type.id) != H5T_STRING || H5Tis_variable_str(type.id) <= 0) {
    throw std::runtime_error(object + "@" + name + " is not a variable-length string");
  }
  char* text = nullptr;
  check(H5Aread(attribute.id, type.id, &text), name);
  std::string value = text != nullptr ? text : "";
  H5free_memory(text);
  return value;
}

double H5Reader::double_attribute(const std::string& object, const std::string& name) const {
  std::lock_guard lock(hdf5_mutex());
  Closer attribute{
      check(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
            object + "@" + name),
      H5Aclose};
  double value = 0.0;
  check(H5Aread(attribute.id, H5T_NATIVE_DOUBLE, &value), name);
  return value;
}

std::int64_t H5Reader::integer_attribute(const std::string& object, const std::string& name) const {
  std::lock_guard lock(hdf5_mutex());
  Closer attribute{
      check(H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
            object + "@" + name),
      H5Aclose};
  std::int64_t value = 0;
  check(H5Aread(attribute.id, H5T_NATIVE_INT64, &value), name);
  return value;
}

std::vector<std::string> H5Reader::attribute_names(const std::string& object) const {
  std::lock_guard lock(hdf5_mutex());
  std::vector<std::string> names;
  check(H5Aiterate_by_name(file_, object.c_str(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
                           collect_attribute, &names, H5P_DEFAULT),
        "list attributes of " + object);
  return names;
}

std::vector<std::string> H5Reader::dataset_paths() const {
  std::lock_guard lock(hdf5_mutex());
  std::vector<std::string> paths;
  check(H5Ovisit(file_, H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &paths), "walk the file");
  return paths;
}

}  // namespace slopesph::testing
