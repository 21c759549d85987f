// The optional rating and limit fields of motor and gearbox blocks, as one table per struct, so
// the YAML reader, the JSON writer and the catalogue agree on names and units. Internal to
// cdpr::io.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "cdpr/model/robot_model.hpp"

namespace cdpr::io::internal {

enum class Bound { kPositive, kNonNegative, kFraction, kFinite };

template <typename Struct>
struct OptionalField {
  std::string_view key;
  std::optional<double> Struct::*member;
  Bound bound;
  const char* unit;  ///< SI unit, for messages and docs
};

inline constexpr std::array<OptionalField<Motor>, 15> kMotorOptionalFields{{
    {"current_nominal", &Motor::current_nominal, Bound::kPositive, "A"},
    {"torque_nominal", &Motor::torque_nominal, Bound::kPositive, "N m"},
    {"current_peak", &Motor::current_peak, Bound::kPositive, "A"},
    {"torque_peak", &Motor::torque_peak, Bound::kPositive, "N m"},
    {"speed_max", &Motor::speed_max, Bound::kPositive, "rad/s"},
    {"no_load_speed", &Motor::no_load_speed, Bound::kPositive, "rad/s"},
    {"no_load_current", &Motor::no_load_current, Bound::kNonNegative, "A"},
    {"nominal_speed", &Motor::nominal_speed, Bound::kNonNegative, "rad/s"},
    {"friction_torque", &Motor::friction_torque, Bound::kNonNegative, "N m"},
    {"thermal_resistance_winding", &Motor::thermal_resistance_winding, Bound::kPositive, "K/W"},
    {"thermal_resistance_housing", &Motor::thermal_resistance_housing, Bound::kPositive, "K/W"},
    {"thermal_time_constant_winding", &Motor::thermal_time_constant_winding, Bound::kPositive, "s"},
    {"thermal_time_constant_motor", &Motor::thermal_time_constant_motor, Bound::kPositive, "s"},
    {"winding_temperature_max", &Motor::winding_temperature_max, Bound::kFinite, "degC"},
    {"mass", &Motor::mass, Bound::kPositive, "kg"},
}};

inline constexpr std::array<OptionalField<Gearbox>, 7> kGearboxOptionalFields{{
    {"stage_ratio", &Gearbox::stage_ratio, Bound::kPositive, ""},
    {"torque_rated", &Gearbox::torque_rated, Bound::kPositive, "N m"},
    {"torque_repeated_peak", &Gearbox::torque_repeated_peak, Bound::kPositive, "N m"},
    {"torque_momentary", &Gearbox::torque_momentary, Bound::kPositive, "N m"},
    {"input_speed_max", &Gearbox::input_speed_max, Bound::kPositive, "rad/s"},
    {"input_speed_rated", &Gearbox::input_speed_rated, Bound::kPositive, "rad/s"},
    {"mass", &Gearbox::mass, Bound::kPositive, "kg"},
}};

}  // namespace cdpr::io::internal
