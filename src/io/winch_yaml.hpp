/// @file
/// The winch-geometry block (type constant | standard | two_cylinder | spiral | multi_row, its
/// parameters and the pulley a, b), shared by the CWU scenario's `winch:` and the model file's
/// `winches[i].drum:` (docs/model-format.md, docs/scenario-format.md). Internal to cdpr::io.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "cdpr/cwu/winch_geometry.hpp"
#include "strict_yaml.hpp"

namespace cdpr::io::internal {

/// Reads and validates one winch-geometry block at key path `path`. Unknown types, unknown or
/// missing keys and parameters WinchGeometry refuses (a pulley inside the winding, d != 2 eps, ...)
/// are recorded at their keys; nullopt then.
[[nodiscard]] std::optional<WinchGeometry> read_winch_geometry(ReadContext& context,
                                                               const YAML::Node& node,
                                                               const std::string& path);

/// The block's type name for a geometry ("constant", "standard", "two_cylinder", ...).
[[nodiscard]] const char* winch_block_type(WinchType type) noexcept;

/// The block for a geometry, every field explicit (read back by read_winch_geometry).
[[nodiscard]] nlohmann::ordered_json winch_geometry_json(const WinchGeometry& geometry);

}  // namespace cdpr::io::internal
