// Prints one verification figure (reference, ours, relative error, tolerance) so that the numbers
// quoted in docs/validation.md can be regenerated with `ctest -L verification -V`.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

namespace slopesph::testing {

inline double relative_error(double measured, double reference) {
  return std::abs(measured / reference - 1.0);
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
