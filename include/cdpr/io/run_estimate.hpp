/// @file
/// What a run will cost before it starts (docs/scenario-format.md sec. 7.5): every command that
/// runs a simulation (simulate, track, cwu) prints this estimate and asks for --yes above the
/// thresholds.
#pragma once

#include <string>

namespace cdpr::io {

struct RunEstimate {
  double steps{0.0};  ///< integrator steps: RK4 duration/step; dopri5 at least one per tick
  double rows{0.0};   ///< recorded samples: duration/output period + 1
  double bytes{0.0};  ///< timeseries.csv size [bytes]
  /// Whether it exceeds kMaxStepsUnconfirmed or kMaxBytesUnconfirmed.
  [[nodiscard]] bool needs_confirmation() const noexcept;
  /// "about 2e+12 integrator steps, 1e+12 rows, 1.02e+06 GB of timeseries.csv"
  [[nodiscard]] std::string text() const;
};
/// Above these a run needs `--yes` (or a "y" on a terminal).
inline constexpr double kMaxStepsUnconfirmed = 5e7;
inline constexpr double kMaxBytesUnconfirmed = 1e9;
/// Average bytes of one number cell (shortest round-trip digits and its comma), measured on the
/// built-in scenarios (18.6 to 19.6); used for the size estimate.
inline constexpr double kEstimatedCellBytes = 20.0;

}  // namespace cdpr::io
