/// @file
/// A one-line progress display on stderr, `\r[3/9] cpr-b (seed_adapted) ...`, shown only when
/// stderr is a terminal: piped or redirected output (logs, tests) never holds it.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

namespace cdpr::cli {

class Progress {
 public:
  /// total: number of steps (the `/9`); enabled only if stderr is a TTY.
  explicit Progress(int total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Shows step `index` (1-based) with a label.
  void step(int index, std::string_view label);
  /// Erases the line (also done by the destructor).
  void clear();
  [[nodiscard]] bool enabled() const noexcept { return enabled_; }

 private:
  int total_;
  bool enabled_;
  std::size_t shown_{0};  ///< length of the line on screen, 0 = nothing shown
};

/// `\r<label>: t = 12.3 of 300 s (4 %), ETA 25 s` on stderr, for one long run: shown only when
/// stderr is a terminal and the run has taken more than kDelay; driven by the samples' times.
class RunProgress {
 public:
  static constexpr std::chrono::milliseconds kDelay{1000};
  /// t0 and duration: the run's start and length [s].
  RunProgress(std::string label, double t0, double duration, bool enabled);
  RunProgress(std::string label, double t0, double duration);  ///< enabled if stderr is a TTY
  ~RunProgress();
  RunProgress(const RunProgress&) = delete;
  RunProgress& operator=(const RunProgress&) = delete;
  /// The run has reached t [s]; cheap enough to call for every sample.
  void update(double t);
  void clear();
  /// The line for t after `elapsed` seconds of wall time (for tests).
  [[nodiscard]] std::string line(double t, double elapsed) const;

 private:
  std::string label_;
  double t0_, duration_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, next_;
  long calls_{0};
  std::size_t shown_{0};
};

/// `\r<label>: 12 of 40 runs (30 %), ETA 25 s` on stderr for a batch of runs (a sweep): shown
/// only when stderr is a terminal, redrawn at most 5 times a second; thread-compatible (the
/// caller serialises update()).
class CountProgress {
 public:
  CountProgress(std::string label, bool enabled);
  explicit CountProgress(std::string label);  ///< enabled if stderr is a TTY
  ~CountProgress();
  CountProgress(const CountProgress&) = delete;
  CountProgress& operator=(const CountProgress&) = delete;
  /// `done` of `total` finished, `resumed` of them before this process started (not timed).
  void update(long done, long total, long resumed = 0);
  void clear();
  /// The line after `elapsed` seconds of wall time (for tests).
  [[nodiscard]] std::string line(long done, long total, long resumed, double elapsed) const;

 private:
  std::string label_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, next_;
  std::size_t shown_{0};
};

}  // namespace cdpr::cli
