/// @file
/// The motor and gearbox catalogue: data/motors.yaml (SI, the paper's named drives and a few
/// more, some PLACEHOLDER) and data/actuator-catalogue.yaml (manufacturer figures in the
/// manufacturers' units, converted to SI once at load), both embedded in the binary.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "cdpr/model/robot_model.hpp"

namespace cdpr::io {

struct Catalogue {
  std::map<std::string, Motor> motors;
  std::map<std::string, Gearbox> gearboxes;
  /// id -> the ids of the other kind its entry lists as compatible (actuator-catalogue.yaml)
  std::map<std::string, std::vector<std::string>> compatible;
  /// id -> the file the entry was read from
  std::map<std::string, std::string> origin;
  /// id -> the unit price its entry gives (`price_EUR_1to4`: 1-4 pieces, excl. VAT) [EUR]; an id
  /// without one has no price in the catalogue
  std::map<std::string, double> price_eur;
  /// motor id -> the manufacturer's power class (`assigned_power_W`, "150 Watt") [W]
  std::map<std::string, double> assigned_power_w;
};

/// Parses catalogue text in the format of data/motors.yaml (strict, as model files). Throws
/// FileError.
[[nodiscard]] Catalogue parse_catalogue(std::string_view text, const std::string& file_name);

/// Parses catalogue text in the format of data/actuator-catalogue.yaml (docs/model-format.md
/// sec. 5.2): strict keys with the unit in every name, converted to SI here; the entry's
/// `checks` are recomputed and must agree. Throws FileError with file:line:col of every problem.
[[nodiscard]] Catalogue parse_actuator_catalogue(std::string_view text,
                                                 const std::string& file_name);

/// A catalogue file in either format (the actuator-catalogue format when its root has
/// `gearheads`). Throws FileError.
[[nodiscard]] Catalogue load_catalogue_file(const std::string& path);

/// Adds the entries of `more` to `into`. Throws FileError naming an id both hold.
void merge_catalogue(Catalogue& into, const Catalogue& more);

/// A motor or gearbox in the field names of model files (SI); absent ratings are left out.
[[nodiscard]] nlohmann::ordered_json motor_to_json(const Motor& motor);
[[nodiscard]] nlohmann::ordered_json gearbox_to_json(const Gearbox& gearbox);
/// {"motors": [{"id", "source", ..., "file", "compatible"}], "gearboxes": [...]}, by id.
[[nodiscard]] nlohmann::ordered_json catalogue_to_json(const Catalogue& catalogue);

/// The built-in catalogue (both files, merged), parsed once.
[[nodiscard]] const Catalogue& builtin_catalogue();

}  // namespace cdpr::io
