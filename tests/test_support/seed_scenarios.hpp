// The built-in scenarios the 3-DOF core runs (a point-mass model on three winches): the seed's
// cases. The others (e.g. greenhouse) run the general robot (Scenario::robot).
#pragma once

#include <string>
#include <vector>

#include "cdpr/io/scenario.hpp"

namespace cdpr::test {

/// A fixed list, for the reason of point_mass_builtin_names() (builtin_models.hpp);
/// BuiltinLists.MatchTheData compares it with seed_scenario_names_loaded().
inline std::vector<std::string> seed_scenario_names() {
  return {"rscpr",      "rfcpr", "cpr-a", "cpr-b", "cpr-c", "cpr-d", "cpr-a-two-cylinder",
          "cpr-a-maxon"};
}

/// The same list found by loading every built-in scenario.
inline std::vector<std::string> seed_scenario_names_loaded() {
  std::vector<std::string> names;
  for (const std::string& name : io::builtin_scenario_names()) {
    // a tracking scenario (cdprsim track) makes its reference online: not a fixed-reference run
    const io::Scenario s = io::load_scenario(name);
    if (s.model && !s.tracking) names.push_back(name);
  }
  return names;
}

}  // namespace cdpr::test
