/// @file
/// The actuator limits of n drive trains checked at every step point (one place for the 3-DOF
/// CPR loop and the general robot's loop): gearbox output torque, motor current and motor speed
/// against their ratings (DriveLimits), with peaks, time RMS, time over the limit and the stretches
/// over it, and the Event bits of the last check. Allocation-free.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

#include "cdpr/dynamics/drive_train.hpp"
#include "cdpr/sim/simulator.hpp"

namespace cdpr::internal {

/// |quantity| of a drive's limit from the plant's output at a step point: the gearbox output
/// torque M - I_d theta'' (divided down by a belt after the gearbox), the motor current, the motor
/// speed N theta'.
[[nodiscard]] inline double limit_quantity(LimitKind kind, const DriveTrain& drive, double torque,
                                           double winch_accel, double current,
                                           double winch_rate) noexcept {
  switch (kind) {
    case LimitKind::kGearTorque:
      return std::abs(torque - drive.drum_inertia * winch_accel) / drive.limits.belt_ratio;
    case LimitKind::kMotorCurrent:
      return std::abs(current);
    case LimitKind::kMotorSpeed:
      break;
  }
  return std::abs(winch_rate) * drive.limits.motor_ratio;
}

template <std::size_t N>
class LimitMonitor {
 public:
  using Traces = std::array<std::array<LimitTrace, N>, kNumLimitKinds>;

  /// The thresholds of the first n drives; stretches closer than `merge_gap` are one [s]; the
  /// windings start at `ambient` [degC].
  template <typename Drives>
  LimitMonitor(const Drives& drives, int n, double merge_gap, double ambient)
      : n_(n), merge_gap_(merge_gap), ambient_(ambient) {
    for (int i = 0; i < n_; ++i) {
      const DriveLimits& l = drives[static_cast<std::size_t>(i)].limits;
      if (l.has_thermal_network()) {
        Network& w = networks_[static_cast<std::size_t>(i)];
        w.r25 = drives[static_cast<std::size_t>(i)].resistance;
        w.r1 = *l.thermal_resistance_winding;
        w.r2 = *l.thermal_resistance_housing;
        w.cw = *l.thermal_time_constant_winding / w.r1;
        w.ch = *l.thermal_time_constant_motor / w.r2;
        w.t_max = l.winding_temperature_max;
        WindingTrace& tr = windings_[static_cast<std::size_t>(i)];
        tr.modelled = true;
        tr.temperature_max = tr.temperature_end = tr.housing_end = ambient;
      }
      const auto lower = [](std::optional<double> a, std::optional<double> b) {
        return a && b ? std::optional(std::min(*a, *b)) : (a ? a : b);
      };
      trace(LimitKind::kGearTorque, i).limit =
          l.gear_torque_peak ? l.gear_torque_peak : l.gear_torque_rated;
      trace(LimitKind::kMotorCurrent, i).limit = l.current_peak;
      trace(LimitKind::kMotorSpeed, i).limit = lower(l.motor_speed_max, l.gear_input_speed_max);
    }
  }

  void start(double t0) noexcept {
    time_ = t0;
    for (WindingTrace& w : windings_) w.t_max = t0;  // at ambient until it warms
  }

  /// The check at step point t; value(kind, winch) gives |quantity| there. RMS sums weigh each
  /// value by the time to the next check.
  template <typename Value>
  void check(double t, Value&& value) {
    if (t < time_) return;  // a blow-up record re-reads an earlier state
    const double dt = t - time_;
    time_ = t;
    bits_ = 0;
    margin_.fill(std::numeric_limits<double>::quiet_NaN());
    for (int i = 0; i < n_; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (windings_[ui].modelled) {
        heat(ui, last_[static_cast<std::size_t>(LimitKind::kMotorCurrent)][ui], dt, t);
      }
      for (int k = 0; k < kNumLimitKinds; ++k) {
        const auto uk = static_cast<std::size_t>(k);
        LimitTrace& tr = traces_[uk][ui];
        double& last = last_[uk][ui];
        sum_squares_[uk][ui] += last * last * dt;
        if (tr.limit && last > *tr.limit) tr.time_over += dt;
        const double v = value(static_cast<LimitKind>(k), i);
        last = v;
        if (v > tr.peak) {
          tr.peak = v;
          tr.t_peak = t;
        }
        if (!tr.limit) continue;
        double& margin = margin_[uk];
        const double relative = 1.0 - v / *tr.limit;  // < 0 over the limit
        margin = std::isnan(margin) ? relative : std::min(margin, relative);
        if (!(v > *tr.limit)) continue;
        bits_ |= kBits[uk];
        const double ratio = v / *tr.limit;
        double& last_over = last_over_[uk][ui];
        if (tr.intervals_total > 0 && t - last_over <= merge_gap_ * (1 + 1e-9)) {
          // the same stretch; extend it while it is one of the stored ones
          if (tr.num_intervals == tr.intervals_total) {
            LimitInterval& open = tr.intervals[static_cast<std::size_t>(tr.num_intervals - 1)];
            open.t_end = t;
            open.peak_ratio = std::max(open.peak_ratio, ratio);
          }
        } else {
          ++tr.intervals_total;
          if (tr.num_intervals < kMaxLimitIntervals) {
            tr.intervals[static_cast<std::size_t>(tr.num_intervals++)] = {t, t, ratio};
          }
        }
        last_over = t;
      }
    }
  }

  /// The winding temperatures up to the last check.
  [[nodiscard]] const std::array<WindingTrace, N>& windings() const noexcept { return windings_; }

  /// Event bits (kTorqueLimit, kCurrentLimit, kSpeedLimit) of the last check.
  [[nodiscard]] unsigned bits() const noexcept { return bits_; }
  /// min over the winches of 1 - value / limit at the last check, by kind; NaN: no limit.
  [[nodiscard]] double margin(int kind) const noexcept {
    return margin_[static_cast<std::size_t>(kind)];
  }
  /// The Event bit of a kind.
  [[nodiscard]] static unsigned event_bit(int kind) noexcept {
    return kBits[static_cast<std::size_t>(kind)];
  }

  /// The traces with their RMS over [t0, last check].
  [[nodiscard]] Traces finish(double t0) {
    const double span = time_ - t0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(kNumLimitKinds); ++k) {
      for (std::size_t i = 0; i < static_cast<std::size_t>(n_); ++i) {
        traces_[k][i].rms = span > 0.0 ? std::sqrt(sum_squares_[k][i] / span) : last_[k][i];
      }
    }
    return traces_;
  }

 private:
  // One winding's network, as temperature rises above ambient x = (dT_w, dT_h):
  //   C_w dT_w' = R_25 (1 + alpha (T_amb + dT_w - 25)) i^2 - (dT_w - dT_h) / R_th1
  //   C_h dT_h' = (dT_w - dT_h) / R_th1 - dT_h / R_th2,
  // linear with the current i held over the step: x' = A x + c, one trapezoidal step (A-stable,
  // second order; the time constants are seconds to minutes against steps of milliseconds).
  struct Network {
    double r25{0.0}, r1{0.0}, r2{0.0}, cw{0.0}, ch{0.0};
    std::optional<double> t_max;
    double dw{0.0}, dh{0.0};  ///< the rises above ambient [K]
  };
  void heat(std::size_t i, double current, double dt, double t) {
    Network& w = networks_[i];
    WindingTrace& tr = windings_[i];
    if (w.t_max && tr.temperature_end > *w.t_max) tr.time_over += dt;  // as held over the step
    const double loss = w.r25 * current * current;                     // at 25 degC [W]
    const double a11 = (kAlphaCopper * loss - 1.0 / w.r1) / w.cw, a12 = 1.0 / (w.r1 * w.cw);
    const double a21 = 1.0 / (w.r1 * w.ch), a22 = -(1.0 / w.r1 + 1.0 / w.r2) / w.ch;
    const double c1 =
        loss * (1.0 + kAlphaCopper * (ambient_ - kResistanceReferenceTemperature)) / w.cw;
    const double h = 0.5 * dt;
    // (I - h A) x1 = (I + h A) x0 + dt c
    const double b1 = w.dw + h * (a11 * w.dw + a12 * w.dh) + dt * c1;
    const double b2 = w.dh + h * (a21 * w.dw + a22 * w.dh);
    const double m11 = 1.0 - h * a11, m12 = -h * a12, m21 = -h * a21, m22 = 1.0 - h * a22;
    const double det = m11 * m22 - m12 * m21;
    w.dw = (b1 * m22 - m12 * b2) / det;
    w.dh = (m11 * b2 - m21 * b1) / det;
    tr.temperature_end = ambient_ + w.dw;
    tr.housing_end = ambient_ + w.dh;
    if (tr.temperature_end > tr.temperature_max) {
      tr.temperature_max = tr.temperature_end;
      tr.t_max = t;
    }
  }

  LimitTrace& trace(LimitKind kind, int winch) {
    return traces_[static_cast<std::size_t>(kind)][static_cast<std::size_t>(winch)];
  }

  static constexpr std::array<unsigned, kNumLimitKinds> kBits = {
      static_cast<unsigned>(Event::kTorqueLimit), static_cast<unsigned>(Event::kCurrentLimit),
      static_cast<unsigned>(Event::kSpeedLimit)};

  int n_;
  double merge_gap_;
  double ambient_;
  std::array<Network, N> networks_{};
  std::array<WindingTrace, N> windings_{};
  Traces traces_{};
  std::array<std::array<double, N>, kNumLimitKinds> last_{};
  std::array<std::array<double, N>, kNumLimitKinds> sum_squares_{};
  std::array<std::array<double, N>, kNumLimitKinds> last_over_{};  ///< last t over the limit
  double time_{0.0};                                               ///< of the last check
  unsigned bits_{0};
  std::array<double, kNumLimitKinds> margin_{};
};

}  // namespace cdpr::internal
