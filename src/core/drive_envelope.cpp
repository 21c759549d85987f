#include "cdpr/dynamics/drive_envelope.hpp"

#include <cmath>
#include <string>

#include "cdpr/error.hpp"
#include "cdpr/kinematics/inverse_kinematics.hpp"
#include "cdpr/sim/simulator.hpp"
#include "limit_monitor.hpp"
#include "number_text.hpp"

namespace cdpr {

const char* to_string(ActuatorLimit limit) noexcept {
  switch (limit) {
    case ActuatorLimit::kNone:
      return "none";
    case ActuatorLimit::kSupplyVoltage:
      return "supply_voltage";
    case ActuatorLimit::kAmplifierCurrent:
      return "amplifier_current";
    case ActuatorLimit::kPeakCurrent:
      return "peak_current";
    case ActuatorLimit::kMotorSpeed:
      return "motor_speed";
    case ActuatorLimit::kGearInputSpeed:
      return "gear_input_speed";
    case ActuatorLimit::kGearTorque:
      return "gear_torque";
    case ActuatorLimit::kGearRatedTorque:
      return "gear_rated_torque";
    case ActuatorLimit::kContinuousCurrent:
      return "continuous_current";
  }
  return "unknown";
}

unsigned actuator_limit_event(ActuatorLimit limit) noexcept {
  switch (limit) {
    case ActuatorLimit::kSupplyVoltage:
      return static_cast<unsigned>(Event::kVoltageSaturation);
    case ActuatorLimit::kAmplifierCurrent:
      return static_cast<unsigned>(Event::kCurrentSaturation);
    case ActuatorLimit::kPeakCurrent:
      return static_cast<unsigned>(Event::kCurrentLimit);
    case ActuatorLimit::kMotorSpeed:
    case ActuatorLimit::kGearInputSpeed:
      return static_cast<unsigned>(Event::kSpeedLimit);
    case ActuatorLimit::kGearTorque:
      return static_cast<unsigned>(Event::kTorqueLimit);
    case ActuatorLimit::kNone:
    case ActuatorLimit::kGearRatedTorque:
    case ActuatorLimit::kContinuousCurrent:
      break;
  }
  return 0;
}

const char* to_string(ActuatorMode mode) noexcept {
  switch (mode) {
    case ActuatorMode::kHold:
      return "hold";
    case ActuatorMode::kStart:
      return "start";
    case ActuatorMode::kAccelerate:
      return "accelerate";
    case ActuatorMode::kBrake:
      return "brake";
  }
  return "unknown";
}

namespace {

// A ratio that agrees with the amplifier's verdict `over` where rounding at the edge differs.
double edge(double ratio, bool over) {
  if (over && !(ratio > 1.0)) return std::nextafter(1.0, 2.0);
  if (!over && ratio > 1.0) return 1.0;
  return ratio;
}

}  // namespace

DriveLoad drive_load(const DriveTrain& drive, const DriveDemand& d, bool holding) noexcept {
  using internal::limit_quantity;
  DriveLoad load;
  const auto consider = [&load](ActuatorLimit limit, double ratio) {
    if (ratio > load.ratio) load = {limit, ratio};
  };
  const DriveLimits& l = drive.limits;
  // the amplifier, as every loop applies it: the supply cut (the torque-speed line of the
  // motor at U_supply: k_t i = k_t (U - k_e q') / R), then the current band of an L = 0 drive;
  // at the edge of either, rounding of the ratio defers to the amplifier's own test
  bool saturated = false;
  (void)drive.supply_limited(d.voltage, &saturated);
  consider(ActuatorLimit::kSupplyVoltage, edge(std::abs(d.voltage) / drive.voltage_max, saturated));
  if (drive.current_max > 0.0) {
    const double emf = -drive.back_emf * d.winch_rate;  // k_e q', q' = -theta'
    const bool cut = drive.inductance == 0.0 ? drive.current_limited(d.voltage, emf) != d.voltage
                                             : std::abs(d.current) > drive.current_max;
    consider(ActuatorLimit::kAmplifierCurrent, edge(std::abs(d.current) / drive.current_max, cut));
  }
  // the ratings, with the quantities and thresholds of LimitMonitor (every step of simulate())
  const double current = limit_quantity(LimitKind::kMotorCurrent, drive, d.torque, d.winch_accel,
                                        d.current, d.winch_rate);
  const double speed = limit_quantity(LimitKind::kMotorSpeed, drive, d.torque, d.winch_accel,
                                      d.current, d.winch_rate);
  const double gear = limit_quantity(LimitKind::kGearTorque, drive, d.torque, d.winch_accel,
                                     d.current, d.winch_rate);
  // value > limit is LimitMonitor's test, value / limit > 1 the same for positive limits
  if (l.current_peak) consider(ActuatorLimit::kPeakCurrent, current / *l.current_peak);
  if (l.motor_speed_max) consider(ActuatorLimit::kMotorSpeed, speed / *l.motor_speed_max);
  if (l.gear_input_speed_max) {
    consider(ActuatorLimit::kGearInputSpeed, speed / *l.gear_input_speed_max);
  }
  if (const auto peak = l.gear_torque_peak ? l.gear_torque_peak : l.gear_torque_rated) {
    consider(ActuatorLimit::kGearTorque, gear / *peak);
  }
  if (holding) {
    if (l.gear_torque_rated) consider(ActuatorLimit::kGearRatedTorque, gear / *l.gear_torque_rated);
    if (l.current_nominal)
      consider(ActuatorLimit::kContinuousCurrent, current / *l.current_nominal);
  }
  return load;
}

std::vector<Vec3> grid_directions() {
  std::vector<Vec3> out;
  out.reserve(26);
  for (int k = -1; k <= 1; ++k) {
    for (int j = -1; j <= 1; ++j) {
      for (int i = -1; i <= 1; ++i) {
        if (i == 0 && j == 0 && k == 0) continue;
        out.push_back(Vec3(i, j, k).normalized());
      }
    }
  }
  return out;
}

ActuatorEvaluator::ActuatorEvaluator(const RobotModel& model, const DriveTrains& drives,
                                     const ActuatorTask& task)
    : model_(model), drives_(drives), task_(task) {
  using internal::number_text;
  if (!std::isfinite(task.speed) || task.speed < 0.0) {
    throw InvalidArgument("actuator criterion: the speed must be finite and >= 0, got " +
                          number_text(task.speed) + " m/s");
  }
  if (!std::isfinite(task.acceleration) || task.acceleration < 0.0) {
    throw InvalidArgument("actuator criterion: the acceleration must be finite and >= 0, got " +
                          number_text(task.acceleration) + " m/s^2");
  }
  if (task.directions.empty()) {
    directions_ = grid_directions();  // symmetric already
  } else {
    for (const Vec3& d : task.directions) {
      if (!d.allFinite() || !(d.norm() > 0.0)) {
        throw InvalidArgument("actuator criterion: a direction must be finite and non-zero");
      }
      directions_.push_back(d.normalized());
      directions_.push_back(-d.normalized());
    }
  }
}

std::array<DriveDemand, kNumWinches> ActuatorEvaluator::demand(const Vec3& position,
                                                               const Vec3& velocity,
                                                               const Vec3& acceleration,
                                                               const Vec3& force) const {
  const InverseDynamicsResult id =
      inverse_dynamics(model_, drives_, task_.mapping, position, velocity, acceleration, force);
  // theta' and theta'' of the same kinematics the plant uses (the gearbox torque M - I_d theta'')
  const InverseKinematicsWithRates ik = inverse_kinematics_with_rates(model_, position, velocity);
  const Vec3 rate = ik.jacobian * velocity;
  const Vec3 accel = ik.jacobian * acceleration + ik.jdot_v;
  std::array<DriveDemand, kNumWinches> out{};
  for (int i = 0; i < kNumWinches; ++i) {
    out[static_cast<std::size_t>(i)] = {id.torques(i), rate(i), accel(i), id.current(i),
                                        id.voltage(i)};
  }
  return out;
}

ActuatorCheck ActuatorEvaluator::check(const Vec3& position, std::span<const Vec3> forces) const {
  ActuatorCheck worst;
  const auto judge = [&](ActuatorMode mode, int direction, const Vec3& v, const Vec3& a) {
    for (std::size_t f = 0; f < forces.size(); ++f) {
      const auto demands = demand(position, v, a, forces[f]);
      for (int i = 0; i < kNumWinches; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        const DriveLoad load = drive_load(drives_[ui], demands[ui], mode == ActuatorMode::kHold);
        // NaN (a singular pose) counts as exceeded: no drive can deliver it
        const double ratio = std::isnan(load.ratio) ? HUGE_VAL : load.ratio;
        if (ratio > worst.ratio || worst.winch < 0) {
          worst.limit = load.limit;
          worst.ratio = ratio;
          worst.winch = i;
          worst.mode = mode;
          worst.direction = direction;
          worst.force = static_cast<int>(f);
        }
      }
    }
  };
  judge(ActuatorMode::kHold, -1, Vec3::Zero(), Vec3::Zero());
  const double v = task_.speed, a = task_.acceleration;
  for (std::size_t k = 0; k < directions_.size(); ++k) {
    const Vec3& d = directions_[k];
    const int dk = static_cast<int>(k);
    if (a > 0.0) judge(ActuatorMode::kStart, dk, Vec3::Zero(), a * d);
    if (v > 0.0) {
      judge(ActuatorMode::kAccelerate, dk, v * d, a * d);
      if (a > 0.0) judge(ActuatorMode::kBrake, dk, v * d, -a * d);
    }
  }
  worst.feasible = !(worst.ratio > 1.0);
  return worst;
}

}  // namespace cdpr
