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

  /// The thresholds of the first n drives; stretches closer than `merge_gap` are one [s].
  template <typename Drives>
  LimitMonitor(const Drives& drives, int n, double merge_gap) : n_(n), merge_gap_(merge_gap) {
    for (int i = 0; i < n_; ++i) {
      const DriveLimits& l = drives[static_cast<std::size_t>(i)].limits;
      const auto lower = [](std::optional<double> a, std::optional<double> b) {
        return a && b ? std::optional(std::min(*a, *b)) : (a ? a : b);
      };
      trace(LimitKind::kGearTorque, i).limit =
          l.gear_torque_peak ? l.gear_torque_peak : l.gear_torque_rated;
      trace(LimitKind::kMotorCurrent, i).limit = l.current_peak;
      trace(LimitKind::kMotorSpeed, i).limit = lower(l.motor_speed_max, l.gear_input_speed_max);
    }
  }

  void start(double t0) noexcept { time_ = t0; }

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
  LimitTrace& trace(LimitKind kind, int winch) {
    return traces_[static_cast<std::size_t>(kind)][static_cast<std::size_t>(winch)];
  }

  static constexpr std::array<unsigned, kNumLimitKinds> kBits = {
      static_cast<unsigned>(Event::kTorqueLimit), static_cast<unsigned>(Event::kCurrentLimit),
      static_cast<unsigned>(Event::kSpeedLimit)};

  int n_;
  double merge_gap_;
  Traces traces_{};
  std::array<std::array<double, N>, kNumLimitKinds> last_{};
  std::array<std::array<double, N>, kNumLimitKinds> sum_squares_{};
  std::array<std::array<double, N>, kNumLimitKinds> last_over_{};  ///< last t over the limit
  double time_{0.0};                                               ///< of the last check
  unsigned bits_{0};
  std::array<double, kNumLimitKinds> margin_{};
};

}  // namespace cdpr::internal
