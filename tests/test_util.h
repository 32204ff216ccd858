// Helpers shared by the unit tests: paths of fixtures and an assertion on an error's text.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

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
/// A fresh empty folder of this test's own under the test temp folder.
inline std::filesystem::path FreshDir(const std::string& folder, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / folder / OwnName(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes `text` to `path` as it is (replacing the file).
inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

/// Sets an environment variable (or unsets it, nullopt) for one test and puts it back after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value->c_str(), 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

inline std::string DataPath(const std::string& rel) {
  return std::string(PBS_TEST_DATA_DIR) + "/" + rel;
}
inline std::string TestPluginDir(const std::string& rel) {
  return std::string(PBS_TEST_PLUGIN_DIR) + "/" + rel;
}
#ifdef PBS_BUILD_BIN_DIR
/// What one run of the built `pbs` printed and returned.
struct CliRun {
  int status = -1;
  std::string out, err;
  std::vector<std::string> out_lines() const { return Lines(out); }
  std::vector<std::string> err_lines() const { return Lines(err); }
  static std::vector<std::string> Lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
  }
};

/// Runs `PROGRAM ARGS` (a binary of the build: "pbs", "pbs-gui") through the shell, standard
/// output and error apart.
inline CliRun RunBuilt(const std::string& program, const std::string& args) {
  const std::filesystem::path err =
      std::filesystem::path(::testing::TempDir()) / ("pbs_cli_" + OwnName("stderr.txt"));
  const std::string cmd =
      std::string(PBS_BUILD_BIN_DIR) + "/" + program + " " + args + " 2>" + err.string();
  CliRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) r.out.append(buf, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err);
  r.err.assign(std::istreambuf_iterator<char>(e), std::istreambuf_iterator<char>());
  return r;
}
/// Runs `pbs ARGS`.
inline CliRun RunPbs(const std::string& args) {
  return RunBuilt("pbs", args);
}
/// Runs `pbs ARGS`; returns its exit status, what it printed in `out` and `err` (either may be
/// null).
inline int RunPbs(const std::string& args, std::string* out, std::string* err) {
  CliRun r = RunBuilt("pbs", args);
  if (out) *out = std::move(r.out);
  if (err) *err = std::move(r.err);
  return r.status;
}
/// The whole content of a file ("" when it cannot be read).
inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
#endif
}  // namespace pbs::test
