// How many cores this process may use: its CPU affinity, which taskset, a container's cpuset or
// a batch scheduler set. std::thread::hardware_concurrency counts every online core instead, so
// `slopesph run` in a container limited to 2 of 64 cores would start 64 threads on 2.
#pragma once

#include <sched.h>

#include <algorithm>
#include <thread>

namespace slopesph::cli {

inline int usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int count = CPU_COUNT(&set);
    if (count > 0) return count;
  }
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace slopesph::cli
