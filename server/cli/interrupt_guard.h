// Ctrl-C and SIGTERM cancel a command-line run cooperatively (its CancelToken), so that the run
// can leave a checkpoint or remove its partial files instead of dying mid-write. Shared by
// `slopesph run` and `slopesph sweep`.
#pragma once

#include <csignal>

#include "solver/observer.h"

namespace slopesph::cli {

// While it lives, SIGINT and SIGTERM cancel `token`; the previous handlers come back after.
class InterruptGuard {
 public:
  explicit InterruptGuard(CancelToken& token);
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace slopesph::cli
