// Helpers shared by the unit tests: paths of fixtures and an assertion on an error's text.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

/// Expects `statement` to throw an exception derived from `type` whose what() matches `regex`.
#define EXPECT_THROW_MSG(statement, type, regex)                                          \
  do {                                                                                    \
    try {                                                                                 \
      statement;                                                                          \
      ADD_FAILURE() << "expected " #type " matching /" << (regex) << "/, nothing thrown"; \
    } catch (const type& e) {                                                             \
      EXPECT_THAT(std::string(e.what()), ::testing::ContainsRegex(regex));                \
    }                                                                                     \
  } while (0)

namespace pbs::test {
/// `name` prefixed with the running test's name: ctest runs tests in parallel processes, so files
/// of one test must not be another's.
inline std::string OwnName(const std::string& name) {
  return std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" + name;
}
/// A path of this test's own in TempDir()/`folder` (created), with nothing at it yet.
inline std::string FreshPath(const std::string& folder, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / folder;
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / OwnName(name);
  std::filesystem::remove(p);
  return p.string();
}
inline std::string DataPath(const std::string& rel) {
  return std::string(PBS_TEST_DATA_DIR) + "/" + rel;
}
inline std::string TestPluginDir(const std::string& rel) {
  return std::string(PBS_TEST_PLUGIN_DIR) + "/" + rel;
}
}  // namespace pbs::test
