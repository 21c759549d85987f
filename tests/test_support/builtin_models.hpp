// The built-in models the 3-DOF point-mass core takes (the seed's; not the 6-DOF rigid bodies).
#pragma once

#include <string>
#include <vector>

#include "cdpr/io/model_io.hpp"

namespace cdpr::test {

/// Built-in model names whose model RobotModel accepts (a point mass with 3 winches), in the
/// order of io::builtin_model_names(). A fixed list: gtest evaluates parameter lists in every
/// test process, and loading every model there cost each of them most of its run time (7 s
/// under the sanitizers). BuiltinLists.MatchTheData compares it with
/// point_mass_builtin_names_loaded().
inline std::vector<std::string> point_mass_builtin_names() {
  return {"rscpr", "rfcpr", "cpr-a", "cpr-b", "cpr-c", "cpr-d", "cpr-a-two-cylinder"};
}

/// The same list found by loading every built-in model.
inline std::vector<std::string> point_mass_builtin_names_loaded() {
  std::vector<std::string> names;
  for (const auto& name : io::builtin_model_names()) {
    if (!RobotModel::unsupported_reason(io::load_cable_robot(name).spec())) names.push_back(name);
  }
  return names;
}

}  // namespace cdpr::test
