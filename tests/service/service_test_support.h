// Helpers shared by the service tests: a scratch directory and waiting on a condition.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <unistd.h>

namespace slopesph::service::testing {

inline std::filesystem::path scratch_directory(const std::string& kind) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto directory = std::filesystem::temp_directory_path() /
                         ("slopesph-" + kind + "-" + std::to_string(::getpid()) + "-" +
                          test->test_suite_name() + "-" + test->name());
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  return directory;
}

// Polls until `condition` holds; false after `limit_s` (a hang guard, not a timing assertion).
inline bool eventually(const std::function<bool()>& condition, double limit_s = 30.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace slopesph::service::testing
