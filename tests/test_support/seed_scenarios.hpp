// The built-in scenarios the 3-DOF core runs (a point-mass model on three winches): the seed's
// cases. The others (e.g. greenhouse) run the general robot (Scenario::robot).
#pragma once

#include <string>
#include <vector>

#include "cdpr/io/scenario.hpp"

namespace cdpr::test {

inline std::vector<std::string> seed_scenario_names() {
  std::vector<std::string> names;
  for (const std::string& name : io::builtin_scenario_names()) {
    // a tracking scenario (cdprsim track) makes its reference online: not a fixed-reference run
    const io::Scenario s = io::load_scenario(name);
    if (s.model && !s.tracking) names.push_back(name);
  }
  return names;
}

}  // namespace cdpr::test
