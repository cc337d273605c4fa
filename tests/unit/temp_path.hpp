#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

// A scratch file path that belongs to the running test alone. ctest runs each discovered test as
// its own process, in parallel, so a fixed name under TempDir() is shared between tests that run
// at once (one test read another's half-written case file in CI).
inline std::string test_temp_path(const std::string& name) {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  std::string tag = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : tag)
    if (c == '/') c = '_';
  return testing::TempDir() + "/" + tag + "." + std::to_string(getpid()) + "." + name;
}
