// Debian's HDF5 is the serial build: not thread-safe. Every HDF5 call of the process goes through
// this one mutex, so several service workers can write results at once.
#pragma once

#include <mutex>

namespace slopesph::results {

std::mutex& hdf5_mutex();

}  // namespace slopesph::results
