/// @file
/// The `tracking` block of a scenario (docs/tracking.md sec. 5). Internal to cdpr::io: the
/// scenario reader calls these two in turn.
#pragma once

#include <string>

#include "cdpr/io/scenario.hpp"
#include "strict_yaml.hpp"

namespace cdpr::io::internal {

/// Reads root.tracking into scenario.tracking (after the model; instead of a trajectory).
void read_tracking(ReadContext& context, const MapReader& root, const std::string& base_dir,
                   Scenario& scenario);

/// After the settings: the tracker's period (the controller's, > 0) and the precomputed
/// reference in scenario.trajectory (tracking_reference()), for the checks before a run.
void finish_tracking(ReadContext& context, Scenario& scenario);

}  // namespace cdpr::io::internal
