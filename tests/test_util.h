// Helpers shared by the unit tests: paths of fixtures and an assertion on an error's text.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
inline std::string DataPath(const std::string& rel) {
  return std::string(PBS_TEST_DATA_DIR) + "/" + rel;
}
inline std::string TestPluginDir(const std::string& rel) {
  return std::string(PBS_TEST_PLUGIN_DIR) + "/" + rel;
}
}  // namespace pbs::test
