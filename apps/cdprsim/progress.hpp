/// @file
/// A one-line progress display on stderr, `\r[3/9] cpr-b (seed_adapted) ...`, shown only when
/// stderr is a terminal: piped or redirected output (logs, tests) never holds it.
#pragma once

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

}  // namespace cdpr::cli
