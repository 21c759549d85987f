// Replays the inputs the fuzzers found (tests/fuzz/regressions/<loader>/*) through the normal
// build, and checks the loaders' size and nesting limits. The contract is the harnesses' one
// (tests/fuzz/fuzz_contract.hpp): each input is accepted or refused with FileError, ModelError or
// InvalidArgument; nothing else may escape.
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <typeinfo>

#include <gtest/gtest.h>

#include "cdpr/error.hpp"
#include "cdpr/io/actuator_choice.hpp"
#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/cwu_scenario.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
#include "fuzz/fuzz_contract.hpp"

namespace {

namespace fs = std::filesystem;
using Loader = std::function<void(std::string_view)>;

// One entry per harness, named as the folders under tests/fuzz/regressions/.
const std::map<std::string, Loader>& loaders() {
  static const std::map<std::string, Loader> table = {
      {"model", [](std::string_view t) { (void)cdpr::io::parse_model(t, "fuzz.yaml"); }},
      {"scenario",
       [](std::string_view t) { (void)cdpr::io::parse_scenario(t, "fuzz.yaml", CDPR_SOURCE_DIR); }},
      {"cwu", [](std::string_view t) { (void)cdpr::io::parse_cwu_scenario(t, "fuzz.yaml"); }},
      {"catalogue", [](std::string_view t) { (void)cdpr::io::parse_catalogue(t, "fuzz.yaml"); }},
      {"choose",
       [](std::string_view t) {
         (void)cdpr::io::parse_choose_task(t, "fuzz.yaml", CDPR_SOURCE_DIR,
                                           cdpr::io::builtin_catalogue());
       }},
  };
  return table;
}

// "" when the loader kept the contract, else what escaped.
std::string contract_violation(const Loader& load, std::string_view text) {
  try {
    load(text);
  } catch (const cdpr::io::FileError& e) {
    if (cdpr::fuzz::has_raw_control(e.what()))
      return "raw control bytes in: " + std::string(e.what());
  } catch (const cdpr::ModelError&) {
  } catch (const cdpr::InvalidArgument&) {
  } catch (const std::exception& e) {
    return std::string(typeid(e).name()) + ": " + e.what();
  } catch (...) {
    return "a non-std exception";
  }
  return "";
}

// The message of the FileError the loader throws, or "" when it throws none.
std::string file_error(const Loader& load, std::string_view text) {
  try {
    load(text);
  } catch (const cdpr::io::FileError& e) {
    return e.what();
  }
  return "";
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST(FuzzRegression, EveryRecordedInputKeepsTheContract) {
  const fs::path root = fs::path(CDPR_SOURCE_DIR) / "tests/fuzz/regressions";
  int replayed = 0;
  for (const auto& [name, load] : loaders()) {
    if (!fs::is_directory(root / name)) continue;
    for (const auto& entry : fs::directory_iterator(root / name)) {
      if (!entry.is_regular_file()) continue;
      ++replayed;
      EXPECT_EQ(contract_violation(load, read_all(entry.path())), "") << entry.path();
    }
  }
  EXPECT_GT(replayed, 0) << "no inputs under " << root;
}

TEST(FuzzRegression, EveryLoaderRefusesTextOverTheSizeCap) {
  // valid YAML (one comment line) so only the size can be the reason
  const std::string text = "#" + std::string(cdpr::io::kMaxFileSize, 'x');
  for (const auto& [name, load] : loaders()) {
    EXPECT_NE(file_error(load, text).find("too large"), std::string::npos) << name;
  }
}

TEST(FuzzRegression, DeeplyNestedYamlIsAFileError) {
  // yaml-cpp 0.7's depth guard refuses these; without it the parser's recursion overflows the stack
  const std::string flow(100000, '[');
  std::string block;
  for (int i = 0; i < 100000; ++i) block += "- ";
  std::string braces;
  for (int i = 0; i < 50000; ++i) braces += "{a: ";
  for (const auto& [name, load] : loaders()) {
    for (const std::string& text : {flow, block, braces}) {
      EXPECT_NE(file_error(load, text).find("malformed YAML"), std::string::npos)
          << name << ": " << text.substr(0, 8);
    }
  }
}

TEST(FuzzRegression, ReadingADeviceStopsAtTheSizeCap) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  try {
    (void)cdpr::io::read_text_file("/dev/zero");
    ADD_FAILURE() << "read /dev/zero without error";
  } catch (const cdpr::io::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("too large"), std::string::npos) << e.what();
  }
}

}  // namespace
