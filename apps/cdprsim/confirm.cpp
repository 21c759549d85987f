#include "confirm.hpp"

#include <cstdio>
#include <iostream>
#include <string>

#include <fmt/core.h>
#include <unistd.h>

#include "cdpr/io/safe_text.hpp"

namespace cdpr::cli {

bool confirm_large_run(std::string_view file, const io::RunEstimate& e, bool yes) {
  if (!e.needs_confirmation()) return true;
  fmt::print(stderr,
             "cdprsim: {}: a large run: {} (runs above {:.0e} steps or {:.0f} GB need "
             "confirmation)\n",
             io::escape_text(file), e.text(), io::kMaxStepsUnconfirmed,
             io::kMaxBytesUnconfirmed / 1e9);
  if (yes) return true;
  if (isatty(STDIN_FILENO) != 1) {
    fmt::print(stderr, "cdprsim: refusing without --yes (stdin is not a terminal)\n");
    return false;
  }
  fmt::print(stderr, "Run it? [y/N] ");
  std::fflush(stderr);
  std::string answer;
  std::getline(std::cin, answer);
  return answer == "y" || answer == "Y" || answer == "yes";
}

}  // namespace cdpr::cli
