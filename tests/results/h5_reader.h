// Reading result.h5 back in tests, through the HDF5 C API (every call under hdf5_mutex()).
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace slopesph::testing {

class H5Reader {
 public:
  explicit H5Reader(const std::filesystem::path& path);  // throws std::runtime_error
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  bool exists(const std::string& path) const;  // "/frames/000000/stress"
  std::vector<std::size_t> shape(const std::string& dataset) const;
  std::vector<double> doubles(const std::string& dataset) const;
  std::vector<std::uint8_t> bytes(const std::string& dataset) const;
  // A dataset of compound records whose members are all variable-length strings.
  struct TextRecords {
    std::vector<std::string> members;            // in the file's order
    std::vector<std::vector<std::string>> rows;  // rows[r][m]
  };
  TextRecords text_records(const std::string& dataset) const;

  bool has_attribute(const std::string& object, const std::string& name) const;
  std::string string_attribute(const std::string& object, const std::string& name) const;
  double double_attribute(const std::string& object, const std::string& name) const;
  std::int64_t integer_attribute(const std::string& object, const std::string& name) const;
  std::vector<std::string> attribute_names(const std::string& object) const;

  std::vector<std::string> dataset_paths() const;  // every dataset, walking the whole file

 private:
  hid_t file_ = -1;
};

}  // namespace slopesph::testing
