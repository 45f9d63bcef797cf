#include "server/results/hdf5_lock.h"

namespace slopesph::results {

std::mutex& hdf5_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace slopesph::results
