#include "server/results/h5_read.h"

#include <stdexcept>

namespace slopesph::results::h5 {
namespace {

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  return id;
}

void check_status(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}

Handle open_dataset(hid_t parent, const std::string& name) {
  return {check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose};
}

Handle open_attribute(hid_t object, const std::string& name) {
  return {check(H5Aopen(object, name.c_str(), H5P_DEFAULT), "open attribute " + name), H5Aclose};
}

}  // namespace

Handle open_file_read_only(const std::filesystem::path& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, as in h5_file.cc
  return {check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open " + path.string()),
          H5Fclose};
}

Handle open_group(hid_t parent, const std::string& name) {
  return {check(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), "open group " + name), H5Gclose};
}

std::vector<hsize_t> dataset_shape(hid_t parent, const std::string& name) {
  Handle dataset = open_dataset(parent, name);
  Handle space(check(H5Dget_space(dataset.id()), "read the shape of " + name), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 0) throw std::runtime_error("HDF5: cannot read the rank of " + name);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check_status(H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr),
               "read the shape of " + name);
  return dims;
}

void read_dataset(hid_t parent, const std::string& name, hid_t memory_type, void* values) {
  Handle dataset = open_dataset(parent, name);
  check_status(H5Dread(dataset.id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values),
               "read dataset " + name);
}

std::int64_t read_integer_attribute(hid_t object, const std::string& name) {
  Handle attribute = open_attribute(object, name);
  std::int64_t value = 0;
  check_status(H5Aread(attribute.id(), H5T_NATIVE_INT64, &value), "read attribute " + name);
  return value;
}

double read_double_attribute(hid_t object, const std::string& name) {
  Handle attribute = open_attribute(object, name);
  double value = 0.0;
  check_status(H5Aread(attribute.id(), H5T_NATIVE_DOUBLE, &value), "read attribute " + name);
  return value;
}

std::string read_string_attribute(hid_t object, const std::string& name) {
  Handle attribute = open_attribute(object, name);
  Handle type(check(H5Aget_type(attribute.id()), "read the type of " + name), H5Tclose);
  if (H5Tis_variable_str(type.id()) <= 0)
    throw std::runtime_error("HDF5: attribute " + name + " is not a variable-length string");
  char* text = nullptr;
  check_status(H5Aread(attribute.id(), type.id(), &text), "read attribute " + name);
  std::string value = text != nullptr ? text : "";
  H5free_memory(text);
  return value;
}

void copy_object(hid_t from, const std::string& name, hid_t to) {
  check_status(H5Ocopy(from, name.c_str(), to, name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
               "copy " + name);
}

}  // namespace slopesph::results::h5
