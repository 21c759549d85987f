// Progress on stderr, for terminals only.
#include "progress.hpp"

#include <algorithm>
#include <cstdio>

#include <fmt/core.h>
#include <unistd.h>

namespace cdpr::cli {
namespace {

// Overwrites the status line with `text`, blanking what is left of a longer previous one.
void redraw(const std::string& text, std::size_t& shown) {
  const std::size_t pad = shown > text.size() ? shown - text.size() : 0;
  fmt::print(stderr, "\r{}{}", text, std::string(pad, ' '));
  std::fflush(stderr);
  shown = text.size();
}

// Blanks the status line, leaving the cursor at its start.
void erase(std::size_t& shown) {
  if (shown == 0) return;
  fmt::print(stderr, "\r{}\r", std::string(shown, ' '));
  std::fflush(stderr);
  shown = 0;
}

}  // namespace

Progress::Progress(int total) : total_(total), enabled_(isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() { clear(); }

void Progress::step(int index, std::string_view label) {
  if (!enabled_) return;
  redraw(fmt::format("[{}/{}] {} ...", index, total_, label), shown_);
}

void Progress::clear() {
  if (enabled_) erase(shown_);
}

RunProgress::RunProgress(std::string label, double t0, double duration, bool enabled)
    : label_(std::move(label)),
      t0_(t0),
      duration_(duration),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      next_(start_ + kDelay) {}

RunProgress::RunProgress(std::string label, double t0, double duration)
    : RunProgress(std::move(label), t0, duration, isatty(STDERR_FILENO) == 1) {}

RunProgress::~RunProgress() { clear(); }

std::string RunProgress::line(double t, double elapsed) const {
  const double done = duration_ > 0 ? std::clamp((t - t0_) / duration_, 0.0, 1.0) : 1.0;
  std::string eta = "?";
  if (done > 0) eta = fmt::format("{:.0f} s", elapsed * (1.0 - done) / done);
  return fmt::format("{}: t = {:.1f} of {:.1f} s ({:.0f} %), ETA {}", label_, t - t0_, duration_,
                     100.0 * done, eta);
}

void RunProgress::update(double t) {
  // the clock is read every 64th sample only, and the line redrawn at most 5 times a second
  if (!enabled_ || (++calls_ & 63) != 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return;
  next_ = now + std::chrono::milliseconds(200);
  redraw(line(t, std::chrono::duration<double>(now - start_).count()), shown_);
}

void RunProgress::clear() {
  if (enabled_) erase(shown_);
}

CountProgress::CountProgress(std::string label, bool enabled)
    : label_(std::move(label)),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      next_(start_) {}

CountProgress::CountProgress(std::string label)
    : CountProgress(std::move(label), isatty(STDERR_FILENO) == 1) {}

CountProgress::~CountProgress() { clear(); }

std::string CountProgress::line(long done, long total, long resumed, double elapsed) const {
  // the rate of this process's runs only: resumed ones took no time here
  const long mine = done - resumed;
  std::string eta = "?";
  if (mine > 0) {
    eta = fmt::format("{:.0f} s",
                      elapsed * static_cast<double>(total - done) / static_cast<double>(mine));
  }
  const double percent =
      total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0;
  return fmt::format("{}: {} of {} runs ({:.0f} %), ETA {}", label_, done, total, percent, eta);
}

void CountProgress::update(long done, long total, long resumed) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_ && done < total) return;
  next_ = now + std::chrono::milliseconds(200);
  redraw(line(done, total, resumed, std::chrono::duration<double>(now - start_).count()), shown_);
}

void CountProgress::clear() {
  if (enabled_) erase(shown_);
}

}  // namespace cdpr::cli
