// How a loop's work is split between the threads of a parallel region: each thread one contiguous
// part, sized by its share, and the shares adapted before every call from the threads' measured
// times in the previous one (the cores of a shared machine do not run equally fast, and the cost
// per particle differs across a slope). Only for loops whose results do not depend on which thread
// does which part: the split, never a result, depends on the timing.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include <omp.h>

namespace slopesph {

struct LoadBalance {
  std::vector<double> share;    // per thread, sums to 1
  std::vector<double> seconds;  // per thread, of the last call

  // Call outside the parallel region, before the loop.
  void adapt(int threads) {
    const auto n = static_cast<std::size_t>(threads);
    if (share.size() != n) {
      share.assign(n, 1.0 / static_cast<double>(n));
      seconds.assign(n, 0.0);
      return;
    }
    double sum = 0.0;
    std::vector<double> rate(n);
    for (std::size_t t = 0; t < n; ++t) {
      if (!(seconds[t] > 0.0)) return;  // not measured yet
      rate[t] = share[t] / seconds[t];
      sum += rate[t];
    }
    // Half-way to the split that would have balanced the last call: robust to one noisy call.
    // A floor keeps every thread measurable, so that one descheduled call cannot starve it.
    const double floor = 0.1 / static_cast<double>(n);
    double total = 0.0;
    for (std::size_t t = 0; t < n; ++t) {
      share[t] = std::max(floor, 0.5 * share[t] + 0.5 * rate[t] / sum);
      total += share[t];
    }
    for (double& s : share) s /= total;
  }

  // Whether the shares are those of the calling team (inside the region).
  bool adapted_to_team() const {
    return share.size() == static_cast<std::size_t>(omp_get_num_threads());
  }

  // Sum of the shares of the threads before `thread`.
  double share_before(std::size_t thread) const {
    double before = 0.0;
    for (std::size_t t = 0; t < thread; ++t) before += share[t];
    return before;
  }

  // The calling thread's part [begin, end) of [0, count): contiguous, in thread order, covering
  // [0, count) once over the team (equal parts when not adapted to this team).
  std::pair<std::size_t, std::size_t> my_range(std::size_t count) const {
    const auto threads = static_cast<std::size_t>(omp_get_num_threads());
    const auto me = static_cast<std::size_t>(omp_get_thread_num());
    auto start = [&](std::size_t t) -> std::size_t {
      if (t == 0) return 0;
      if (t == threads) return count;
      if (!adapted_to_team()) return count * t / threads;
      const auto at = static_cast<std::size_t>(share_before(t) * static_cast<double>(count));
      return at < count ? at : count;
    };
    return {start(me), start(me + 1)};
  }

  // Records the calling thread's time for the next adapt().
  void record(double elapsed) {
    const auto me = static_cast<std::size_t>(omp_get_thread_num());
    if (adapted_to_team()) seconds[me] = elapsed;
  }
};

}  // namespace slopesph
