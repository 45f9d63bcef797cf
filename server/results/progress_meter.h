// Rates and time-to-go of a running job, from its Progress reports and the wall clock, and their
// text: a bar for a terminal, a plain line for logs. Shared by `slopesph run` and the service.
#pragma once

#include <string>

#include "solver/observer.h"

namespace slopesph::results {

struct ProgressReading {
  Stage stage = Stage::gravity;
  double fraction = 0.0;    // of the simulated time, 0..1
  double time = 0.0;        // s simulated, gravity loading included
  double total_time = 0.0;  // s to simulate
  long step = 0;
  double steps_per_second = 0.0;  // wall-clock rate since the first report; 0 while unknown
  double eta = -1.0;              // s of wall time to go; < 0 while unknown
};

class ProgressMeter {
 public:
  // `wall_time` is seconds on any steady clock; readings use differences only.
  ProgressReading update(const Progress& progress, double wall_time);

 private:
  bool started_ = false;
  double start_wall_ = 0.0;
  double start_time_ = 0.0;  // s simulated at the first report
  long start_step_ = 0;
};

// "45s", "3m05s", "2h07m"; "--" for a negative (unknown) duration.
std::string format_duration(double seconds);

// "shaking [#######-------]  42%  t 10.50/25.00 s  2400 steps/s  ETA 1m05s", `width` characters
// wide: the bar takes what the numbers leave (never fewer than 10 characters).
std::string format_progress_bar(const ProgressReading& reading, int width);

// "shaking  42%  t 10.50/25.00 s  step 1200  2400 steps/s  ETA 1m05s": one log line.
std::string format_progress_line(const ProgressReading& reading);

}  // namespace slopesph::results
