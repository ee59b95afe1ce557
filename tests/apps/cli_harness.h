#pragma once
// Runs the CLI in-process with stdout and stderr captured, for the CLI tests.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "apps/cli.h"

namespace omniumi::app::testing {

struct CliResult {
  int code;
  std::string out, err;
};

// args without the program name.
inline CliResult RunCliCaptured(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"omniumi"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<const char*> argv;
  for (const auto& a : all) argv.push_back(a.c_str());
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int code = RunCli(static_cast<int>(argv.size()), argv.data());
  return {code, ::testing::internal::GetCapturedStdout(), ::testing::internal::GetCapturedStderr()};
}

// Exit code 2 and one line on stderr naming `needle`.
inline void ExpectOneLineUserError(const CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.code, 2) << r.err;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

}  // namespace omniumi::app::testing
