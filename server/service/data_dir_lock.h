// One service per data folder: `slopesph serve` holds an exclusive lock on DATA/serve.lock for
// as long as it runs. A second service on the same folder would recover the first one's running
// jobs as interrupted and run them again beside it, writing the same result files.
#pragma once

#include <filesystem>

namespace slopesph::service {

class DataDirLock {
 public:
  // Takes the lock (flock, not waiting) and writes this process's id into the file; throws
  // std::runtime_error naming the holder's id when another process holds it. The kernel drops
  // the lock when the process ends, however it ends (kill -9 included).
  explicit DataDirLock(const std::filesystem::path& data_dir);
  ~DataDirLock();
  DataDirLock(const DataDirLock&) = delete;
  DataDirLock& operator=(const DataDirLock&) = delete;

 private:
  int descriptor_ = -1;
};

}  // namespace slopesph::service
