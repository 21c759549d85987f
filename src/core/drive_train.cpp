#include "cdpr/dynamics/drive_train.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace cdpr {
namespace {

void require(bool ok, const std::string& what, double value) {
  if (!ok) throw InvalidArgument(what + " is invalid: " + std::to_string(value));
}

}  // namespace

const char* to_string(GearEfficiencyModel model) noexcept {
  switch (model) {
    case GearEfficiencyModel::kPassive:
      return "passive";
    case GearEfficiencyModel::kConstant:
      return "constant";
    case GearEfficiencyModel::kIdeal:
      return "ideal";
  }
  return "unknown";
}

std::optional<GearEfficiencyModel> gear_efficiency_model_from_string(
    std::string_view text) noexcept {
  for (auto m : {GearEfficiencyModel::kPassive, GearEfficiencyModel::kConstant,
                 GearEfficiencyModel::kIdeal}) {
    if (text == to_string(m)) return m;
  }
  return std::nullopt;
}

DriveLimits drive_limits(const Motor& motor, const Gearbox& gearbox) {
  DriveLimits limits;
  limits.motor_ratio = gearbox.ratio;
  limits.belt_ratio = gearbox.ratio / gearbox.stage_ratio.value_or(gearbox.ratio);
  const auto current = [&](std::optional<double> amps, std::optional<double> torque) {
    if (amps || !torque || !(motor.torque_constant > 0)) return amps;
    return std::optional(*torque / motor.torque_constant);
  };
  limits.current_nominal = current(motor.current_nominal, motor.torque_nominal);
  limits.current_peak = current(motor.current_peak, motor.torque_peak);
  limits.motor_speed_max = motor.speed_max;
  limits.gear_input_speed_max = gearbox.input_speed_max;
  limits.gear_torque_rated = gearbox.torque_rated;
  limits.gear_torque_peak = gearbox.torque_repeated_peak;
  limits.gear_torque_momentary = gearbox.torque_momentary;
  limits.thermal_resistance_winding = motor.thermal_resistance_winding;
  limits.thermal_resistance_housing = motor.thermal_resistance_housing;
  limits.thermal_time_constant_winding = motor.thermal_time_constant_winding;
  limits.thermal_time_constant_motor = motor.thermal_time_constant_motor;
  limits.winding_temperature_max = motor.winding_temperature_max;
  return limits;
}

DriveTrain make_drive_train(const Motor& motor, const Gearbox& gearbox, double drum_inertia,
                            const GearOptions& gear) {
  require(std::isfinite(motor.armature_resistance) && motor.armature_resistance > 0,
          "motor armature_resistance", motor.armature_resistance);
  require(std::isfinite(motor.torque_constant) && motor.torque_constant > 0,
          "motor torque_constant", motor.torque_constant);
  require(std::isfinite(gearbox.ratio) && gearbox.ratio > 0, "gearbox ratio", gearbox.ratio);
  require(gearbox.efficiency > 0 && gearbox.efficiency <= 1, "gearbox efficiency",
          gearbox.efficiency);
  require(std::isfinite(drum_inertia) && drum_inertia >= 0, "drum_inertia", drum_inertia);
  require(std::isfinite(gear.power_band) && gear.power_band > 0, "gear mesh power band",
          gear.power_band);
  const double n = gearbox.ratio;
  DriveTrain drive;
  drive.resistance = motor.armature_resistance;
  drive.inductance = motor.armature_inductance;
  drive.torque_constant = n * motor.torque_constant;
  drive.back_emf = n * motor.back_emf_constant;
  // rotor and gear input turn N times faster than the drum; the drum sits after the mesh
  drive.motor_inertia = n * n * (motor.rotor_inertia + gearbox.inertia);
  drive.drum_inertia = drum_inertia;
  drive.motor_damping = n * n * motor.viscous_friction;
  drive.voltage_max = motor.voltage_max;
  drive.current_max = motor.current_max;
  drive.efficiency = gearbox.efficiency;
  drive.gear_model = gear.model;
  drive.mesh_power_band = gear.power_band;
  drive.limits = drive_limits(motor, gearbox);
  return drive;
}

DriveTrain drive_train_from_coefficients(double gv, double lv, double sv, double voltage_max) {
  require(std::isfinite(gv) && gv > 0, "G_v", gv);
  require(std::isfinite(lv) && lv >= 0, "L_v", lv);
  require(std::isfinite(sv) && sv > 0, "S_v", sv);
  require(std::isfinite(voltage_max) && voltage_max > 0, "voltage_max", voltage_max);
  DriveTrain drive;
  drive.resistance = 1.0;
  drive.torque_constant = 1.0 / sv;
  drive.drum_inertia = gv / sv;
  drive.back_emf = lv;
  drive.voltage_max = voltage_max;
  drive.gear_model = GearEfficiencyModel::kIdeal;  // the coefficients already hold any loss
  return drive;
}

std::vector<DriveTrain> model_drive_trains(const ModelSpec& spec, const GearOptions& gear) {
  std::vector<DriveTrain> drives;
  for (std::size_t i = 0; i < spec.winches.size(); ++i) {
    const Winch& winch = spec.winches[i];
    if (!winch.motor) {
      throw InvalidArgument("winches[" + std::to_string(i) + "] (" + winch.name +
                            ") declares no motor: the dynamics need one per winch");
    }
    drives.push_back(make_drive_train(*winch.motor, winch.gearbox.value_or(Gearbox{}),
                                      winch.drum_inertia, gear));
  }
  return drives;
}

DriveTrains model_drive_trains(const RobotModel& model, const GearOptions& gear) {
  const std::vector<DriveTrain> all = model_drive_trains(model.spec(), gear);
  DriveTrains drives;
  std::copy_n(all.begin(), kNumWinches, drives.begin());
  return drives;
}

}  // namespace cdpr
