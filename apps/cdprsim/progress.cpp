// Progress on stderr, for terminals only.
#include "progress.hpp"

#include <cstdio>

#include <fmt/core.h>
#include <unistd.h>

namespace cdpr::cli {

Progress::Progress(int total) : total_(total), enabled_(isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() { clear(); }

void Progress::step(int index, std::string_view label) {
  if (!enabled_) return;
  const std::string line = fmt::format("[{}/{}] {} ...", index, total_, label);
  // pad with blanks over a longer previous line
  const std::size_t pad = shown_ > line.size() ? shown_ - line.size() : 0;
  fmt::print(stderr, "\r{}{}", line, std::string(pad, ' '));
  std::fflush(stderr);
  shown_ = line.size();
}

void Progress::clear() {
  if (!enabled_ || shown_ == 0) return;
  fmt::print(stderr, "\r{}\r", std::string(shown_, ' '));
  std::fflush(stderr);
  shown_ = 0;
}

}  // namespace cdpr::cli
