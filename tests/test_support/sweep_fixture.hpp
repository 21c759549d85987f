/// @file
/// A fixture for sweep tests: a temporary folder, a sweep of a study into a folder of it, and
/// its results.csv read back.
#pragma once

#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <utility>

#include "cdpr/io/sweep.hpp"
#include "test_support/temp_dir.hpp"

namespace cdpr::test {

/// A file's bytes.
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return std::move(s).str();
}

class SweepTest : public TempDirTest {
 protected:
  using TempDirTest::TempDirTest;
  /// Runs study s into dir_/out.
  io::SweepOutcome run(const io::Study& s, const std::string& out, int jobs = 1,
                       io::Shard shard = {}, bool resume = false,
                       const std::atomic<bool>* stop = nullptr,
                       std::function<void(long, long)> on_run = {}) const {
    io::SweepOptions options;
    options.out_dir = (dir_ / out).string();
    options.jobs = jobs;
    options.shard = shard;
    options.resume = resume;
    options.stop = stop;
    options.on_run = std::move(on_run);
    return io::run_sweep(s, options);
  }
  /// dir_/out/results.csv.
  std::string table(const std::string& out) const { return slurp(dir_ / out / "results.csv"); }
};

}  // namespace cdpr::test
