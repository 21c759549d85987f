/// @file
/// The one gate before a very large run (issue 10, class 2), for every command that runs a
/// simulation: the estimate on stderr, then --yes, a "y" typed on a terminal, or a refusal.
#pragma once

#include <string_view>

#include "cdpr/io/run_estimate.hpp"

namespace cdpr::cli {

/// True if the run may start: below the thresholds (io::RunEstimate::needs_confirmation()),
/// with `yes`, or confirmed on a terminal. Otherwise prints why and returns false (the caller
/// exits kExitConfirm, writing nothing). `file`: the scenario as given, for the message.
[[nodiscard]] bool confirm_large_run(std::string_view file, const io::RunEstimate& estimate,
                                     bool yes);

}  // namespace cdpr::cli
