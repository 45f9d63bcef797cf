// Prints one verification figure (reference, ours, relative error, tolerance) so that the numbers
// quoted in docs/validation.md can be regenerated with `ctest -L verification -V`.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace slopesph::testing {

inline double relative_error(double measured, double reference) {
  return std::abs(measured / reference - 1.0);
}

// Two records of the same samples: max |a - b| over them, relative to max |b|.
inline double record_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double difference = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    difference = std::max(difference, std::abs(a[k] - b[k]));
    scale = std::max(scale, std::abs(b[k]));
  }
  return difference / scale;
}

// Expects |measured / reference - 1| <= tolerance and records the figure.
inline void expect_relative(const std::string& name, double measured, double reference,
                            double tolerance) {
  const double error = relative_error(measured, reference);
  std::printf("[validation] %s: reference %.6g, ours %.6g, error %.2f %%, tolerance %.2f %%\n",
              name.c_str(), reference, measured, 100.0 * error, 100.0 * tolerance);
  ::testing::Test::RecordProperty(name, std::to_string(measured));
  EXPECT_LE(error, tolerance) << name << ": ours " << measured << ", reference " << reference;
}

}  // namespace slopesph::testing
