#include "cdpr/dynamics/drive_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cdpr/error.hpp"
#include "cdpr/kinematics/inverse_kinematics.hpp"
#include "cdpr/sim/simulator.hpp"
#include "cdpr/statics/tension_distribution.hpp"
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
    case ActuatorLimit::kCableTension:
      return "cable_tension";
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
    case ActuatorLimit::kCableTension:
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

void ActuatorEvaluator::set_task(const ActuatorTask& task) {
  using internal::number_text;
  task_ = task;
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

ActuatorEvaluator::ActuatorEvaluator(const RobotModel& model, const DriveTrains& drives,
                                     const ActuatorTask& task)
    : model_(&model), drives_(drives) {
  set_task(task);
}

ActuatorEvaluator::ActuatorEvaluator(const CableRobot& robot, std::span<const DriveTrain> drives,
                                     const ActuatorTask& task, const Quat& orientation,
                                     double t_min, double t_max)
    : orientation_(orientation), t_min_(t_min), t_max_(t_max) {
  using internal::number_text;
  set_task(task);
  if (static_cast<int>(drives.size()) != robot.num_winches()) {
    throw InvalidArgument("actuator criterion: " + std::to_string(drives.size()) +
                          " drive trains for the " + std::to_string(robot.num_winches()) +
                          " winches of '" + robot.name() + "'");
  }
  if (!(t_min >= 0.0) || !(t_max >= t_min) || !std::isfinite(t_max)) {
    throw InvalidArgument(
        "actuator criterion: the tension distribution needs bounds 0 <= t_min <= t_max < inf, "
        "got [" +
        number_text(t_min) + ", " + number_text(t_max) + "] N");
  }
  plant_.emplace(make_cable_plant(robot, drives));
  // one cable per winch (where plant_inverse_dynamics() checks the bounds): cable j's winch
  cable_winch_.fill(0);
  for (int j = 0; j < plant_->angle_map.cols(); ++j) {
    for (int k = 0; k < plant_->angle_map.rows(); ++k) {
      if (plant_->angle_map(k, j) != 0.0) cable_winch_.at(static_cast<std::size_t>(j)) = k;
    }
  }
}

int ActuatorEvaluator::num_winches() const noexcept {
  return plant_ ? plant_->num_winches() : kNumWinches;
}

const DriveTrain& ActuatorEvaluator::drive(int i) const {
  const auto ui = static_cast<std::size_t>(i);
  return plant_ ? plant_->drives.at(ui) : drives_.at(ui);
}

void ActuatorEvaluator::demand(const Vec3& position, const Vec3& velocity, const Vec3& acceleration,
                               const Vec6& wrench, ActuatorDemand& out) const {
  out.tension = {};
  out.tension_winch = -1;
  if (model_ != nullptr) {
    const InverseDynamicsResult id = inverse_dynamics(*model_, drives_, task_.mapping, position,
                                                      velocity, acceleration, wrench.head<3>());
    // theta' and theta'' of the same kinematics the plant uses (the gearbox torque M - I_d
    // theta'')
    const InverseKinematicsWithRates ik =
        inverse_kinematics_with_rates(*model_, position, velocity);
    const Vec3 rate = ik.jacobian * velocity;
    const Vec3 accel = ik.jacobian * acceleration + ik.jdot_v;
    out.winches = kNumWinches;
    for (int i = 0; i < kNumWinches; ++i) {
      out.drives[static_cast<std::size_t>(i)] = {id.torques(i), rate(i), accel(i), id.current(i),
                                                 id.voltage(i)};
    }
    return;
  }
  // the general plant: a translation of A at the fixed orientation
  Vec6 twist = Vec6::Zero(), twist_rate = Vec6::Zero();
  twist.head<3>() = velocity;
  twist_rate.head<3>() = acceleration;
  const Pose pose{position, orientation_};
  const PlantInverse inv = plant_inverse_dynamics(*plant_, pose, twist, twist_rate, wrench, t_min_,
                                                  t_max_, TensionMethod::kExact);
  out.winches = plant_->num_winches();
  for (int i = 0; i < out.winches; ++i) {
    out.drives[static_cast<std::size_t>(i)] = {inv.torques(i), inv.winch_rates(i),
                                               inv.winch_accel(i), inv.current(i), inv.voltage(i)};
  }
  if (!inv.bounds_checked || inv.feasible) return;
  // The distribution is infeasible: no bounded tensions give this motion. How far outside the
  // bounds it asks is measured on the tensions nearest the middle of the bounds that hold the
  // wrench (the closed form of Pott, Bruckmann, Mikelsons 2009), not on the exact method's last
  // iterate, whose distance from the bounds depends on its path.
  out.tension = {ActuatorLimit::kCableTension, kUnboundedActuatorRatio};
  out.tension_winch = 0;
  if (!inv.required_wrench.allFinite()) return;
  const CableState cables = cable_state(plant_->cables, pose);
  const TensionDistribution nearest =
      distribute_tensions(cables.structure, -inv.required_wrench, t_min_, t_max_,
                          TensionMethod::kClosedForm, inv.controlled_rows);
  double worst = -std::numeric_limits<double>::infinity();
  int cable = 0;
  for (int j = 0; j < nearest.tensions.size(); ++j) {
    const double v = std::max(t_min_ - nearest.tensions(j), nearest.tensions(j) - t_max_);
    if (std::isnan(v)) return;
    if (v > worst) {
      worst = v;
      cable = j;
    }
  }
  // 1 + v / (t_max - t_min): t / t_max above a zero floor; > 1 also where a residual, not a
  // bound, failed (then the cable nearest its bound is named)
  const double range = t_max_ > t_min_ ? t_max_ - t_min_ : std::max(t_max_, 1.0);
  const double ratio = 1.0 + std::max(worst, 0.0) / range;
  out.tension.ratio = std::min(std::max(ratio, std::nextafter(1.0, 2.0)), kUnboundedActuatorRatio);
  out.tension_winch = cable_winch_.at(static_cast<std::size_t>(cable));
}

ActuatorCheck ActuatorEvaluator::check(const Vec3& position, std::span<const Vec6> wrenches) const {
  ActuatorCheck worst;
  ActuatorDemand d;
  const auto consider = [&](ActuatorMode mode, int direction, std::size_t f, int winch,
                            const DriveLoad& load) {
    // a non-finite demand (a singular pose) counts as exceeded: no drive can deliver it; the
    // reported ratio stays finite
    const double ratio =
        load.ratio <= kUnboundedActuatorRatio ? load.ratio : kUnboundedActuatorRatio;
    if (ratio > worst.ratio || worst.winch < 0) {
      worst.limit = load.limit;
      worst.ratio = ratio;
      worst.winch = winch;
      worst.mode = mode;
      worst.direction = direction;
      worst.force = static_cast<int>(f);
    }
  };
  const auto judge = [&](ActuatorMode mode, int direction, const Vec3& v, const Vec3& a) {
    for (std::size_t f = 0; f < wrenches.size(); ++f) {
      demand(position, v, a, wrenches[f], d);
      // tensions outside the bounds: the motion is impossible for the cables, and the drive
      // demands, which rest on those tensions, are not judged
      if (d.tension.limit != ActuatorLimit::kNone) {
        consider(mode, direction, f, d.tension_winch, d.tension);
        continue;
      }
      for (int i = 0; i < d.winches; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        consider(mode, direction, f, i,
                 drive_load(drive(i), d.drives[ui], mode == ActuatorMode::kHold));
      }
    }
  };
  judge(ActuatorMode::kHold, -1, Vec3::Zero(), Vec3::Zero());
  const double v = task_.speed, a = task_.acceleration;
  for (std::size_t k = 0; k < directions_.size(); ++k) {
    const Vec3& dk = directions_[k];
    const int ik = static_cast<int>(k);
    if (a > 0.0) judge(ActuatorMode::kStart, ik, Vec3::Zero(), a * dk);
    if (v > 0.0) {
      judge(ActuatorMode::kAccelerate, ik, v * dk, a * dk);
      if (a > 0.0) judge(ActuatorMode::kBrake, ik, v * dk, -a * dk);
    }
  }
  worst.feasible = !(worst.ratio > 1.0);
  return worst;
}

}  // namespace cdpr
