// The one check of a loader's diagnostics in the unit tests: strict input names file, line,
// column and key path (README, engineering standards).
#pragma once

#include <regex>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/io/model_io.hpp"

namespace cdpr::test {

/// Every diagnostic, one a line, for a failure message.
inline std::string all_of(const std::vector<io::Diagnostic>& errors) {
  std::string all;
  for (const auto& e : errors) all += e.str() + "\n";
  return all;
}

/// Expects a diagnostic of `file` at this exact key path and line whose message contains
/// `message`, printed as FILE:LINE:COL: key.path: message. Returns its message ("" if none).
inline std::string expect_diagnostic(const std::vector<io::Diagnostic>& errors,
                                     const std::string& file, const std::string& path, int line,
                                     const std::string& message) {
  const std::regex printed(
      std::regex_replace(file, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
      R"(:\d+:\d+: \S+: .+)");
  for (const auto& e : errors) {
    if (e.path != path) continue;
    EXPECT_EQ(e.file, file) << e.str();
    EXPECT_EQ(e.line, line) << e.str();
    EXPECT_GE(e.column, 1) << e.str();
    EXPECT_THAT(e.message, ::testing::HasSubstr(message)) << e.str();
    EXPECT_TRUE(std::regex_match(e.str(), printed)) << e.str();
    return e.message;
  }
  ADD_FAILURE() << "no error at path '" << path << "'; got:\n" << all_of(errors);
  return "";
}

}  // namespace cdpr::test
