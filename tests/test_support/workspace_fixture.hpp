/// @file
/// Workspace tests' fixtures: a scenario with its model read as any robot (its drives for the
/// actuator criterion), and grids compared for determinism, bytewise (WrenchWorkspacePoint has
/// no padding), as the thread-count tests require.
#pragma once

#include <cstring>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/statics/wrench_workspace.hpp"

namespace cdpr::test {

/// A built-in scenario and its model as the workspace reads it.
struct ScenarioRig {
  io::Scenario scenario;
  io::AnyModel any;
};
inline ScenarioRig scenario_rig(const std::string& name) {
  io::Scenario scenario = io::load_scenario(name);
  io::AnyModel any = io::parse_any_model(scenario.model_text, name);
  return ScenarioRig{std::move(scenario), std::move(any)};
}

/// Success when both grids hold the same points bit for bit.
inline ::testing::AssertionResult same_points(const WrenchWorkspaceResult& a,
                                              const WrenchWorkspaceResult& b) {
  if (a.points.size() != b.points.size()) {
    return ::testing::AssertionFailure()
           << a.points.size() << " points against " << b.points.size();
  }
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    if (std::memcmp(&a.points[i], &b.points[i], sizeof(WrenchWorkspacePoint)) != 0) {
      return ::testing::AssertionFailure() << "point " << i << " differs";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace cdpr::test
