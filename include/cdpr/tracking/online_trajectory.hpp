/// @file
/// Online jerk-limited trajectory generation (issue 14): per axis a third-order profile from the
/// current state (p, v, a) to a target that moves at constant velocity, replanned every control
/// period from the reference's own state, in the manner of Kröger's online trajectory generation
/// (T. Kröger, "On-Line Trajectory Generation in Robotic Systems", Springer STAR 58, 2010) and
/// Ruckig (L. Berscheid, T. Kröger, "Jerk-limited Real-time Trajectory Generation with Arbitrary
/// Target States", RSS 2021). docs/tracking.md gives the profile classes and what is optimal.
#pragma once

#include <array>

#include "cdpr/types.hpp"

namespace cdpr {

/// Kinematic limits of one axis; all three must be finite and > 0.
struct AxisLimits {
  double v_max{0.0};  ///< |velocity| bound [unit/s]
  double a_max{0.0};  ///< |acceleration| bound [unit/s^2]
  double j_max{0.0};  ///< |jerk| bound [unit/s^3]
};

/// Position, velocity and acceleration of one axis.
struct AxisState {
  double p{0.0};  ///< [unit]
  double v{0.0};  ///< [unit/s]
  double a{0.0};  ///< [unit/s^2]
};

/// The target speed is held below v_max by this factor, so that the reference can always close
/// in on the target (at a relative speed of at least (1 - ratio) v_max) [-].
inline constexpr double kMaxTargetSpeedRatio = 0.999;

/// One axis's plan: at most seven phases of constant jerk in the frame that moves with the
/// target, e = p - (p_target + v_target tau). After the last phase e = e' = e'' = 0 (to
/// rounding) and the axis moves with the target.
class AxisProfile {
 public:
  static constexpr int kMaxPhases = 7;

  /// The state tau seconds after the plan's start (before it, tau < 0: the first phase extended
  /// backwards; past the end it moves with the
  /// target at e' = e'' = 0). Allocation-free.
  [[nodiscard]] AxisState at(double tau) const noexcept;
  /// Time until the target is reached and matched [s].
  [[nodiscard]] double duration() const noexcept;
  /// The jerk of the phase holding tau [unit/s^3] (0 past the end).
  [[nodiscard]] double jerk_at(double tau) const noexcept;
  /// The target velocity the plan matches (v_target clamped to kMaxTargetSpeedRatio v_max).
  [[nodiscard]] double target_velocity() const noexcept { return target_v_; }
  /// The phases: how many, and each one's duration [s] and jerk [unit/s^3].
  [[nodiscard]] int num_phases() const noexcept { return phases_; }
  [[nodiscard]] double phase_duration(int k) const noexcept {
    return duration_[static_cast<std::size_t>(k)];
  }
  [[nodiscard]] double phase_jerk(int k) const noexcept {
    return jerk_[static_cast<std::size_t>(k)];
  }

 private:
  friend AxisProfile plan_axis(const AxisState&, double, double, const AxisLimits&) noexcept;
  AxisState start_{};   ///< e, e', e'' at tau = 0
  double target_p_{0};  ///< target position at tau = 0
  double target_v_{0};  ///< its (clamped) velocity
  int phases_{0};
  std::array<double, kMaxPhases> duration_{};  ///< [s]
  std::array<double, kMaxPhases> jerk_{};      ///< [unit/s^3]
};

/// The jerk-limited plan of one axis from `current` to the target at target_p moving at
/// target_v, under limits: |v| <= v_max, |a| <= a_max, |j| <= j_max at every instant. Time-optimal
/// among profiles that end matching a target of constant velocity (docs/tracking.md sec. 2).
/// `current` must satisfy the limits, including |v + a|a| / (2 j_max)| <= v_max (a state a
/// previous plan reached always does); small violations from rounding are absorbed.
/// Deterministic and allocation-free.
/// @param[in] current the reference's state now
/// @param[in] target_p target position now [unit]
/// @param[in] target_v target velocity [unit/s]; clamped to +-kMaxTargetSpeedRatio v_max
[[nodiscard]] AxisProfile plan_axis(const AxisState& current, double target_p, double target_v,
                                    const AxisLimits& limits) noexcept;

/// Per-axis limits of a 3-D reference [m/s, m/s^2, m/s^3].
struct MotionLimits {
  Vec3 v_max{Vec3::Zero()};
  Vec3 a_max{Vec3::Zero()};
  Vec3 j_max{Vec3::Zero()};
  [[nodiscard]] AxisLimits axis(int k) const noexcept { return {v_max(k), a_max(k), j_max(k)}; }
};

/// A 3-D online generator: three independent axes (not time-synchronised), replanned on
/// update() from the reference's own state at that instant. Usage per control tick t_k:
/// update(target_p, target_v) then sample(tau) for tau in [0, period]; advance(period) moves the
/// state to the end of the tick. Allocation-free.
class OnlineTrajectory {
 public:
  OnlineTrajectory() = default;
  /// Throws InvalidArgument when a limit is not finite and > 0 or `start` is not finite.
  OnlineTrajectory(const MotionLimits& limits, const Vec3& start);

  /// Replans every axis from the current state towards the target.
  void update(const Vec3& target_p, const Vec3& target_v) noexcept;
  /// The plan tau seconds after the last update (position, velocity, acceleration per axis).
  [[nodiscard]] std::array<AxisState, 3> sample(double tau) const noexcept;
  /// Makes the plan's state at tau the current state (the next update starts there).
  void advance(double tau) noexcept;
  [[nodiscard]] const std::array<AxisState, 3>& state() const noexcept { return state_; }
  [[nodiscard]] const AxisProfile& profile(int k) const noexcept {
    return profiles_[static_cast<std::size_t>(k)];
  }
  [[nodiscard]] const MotionLimits& limits() const noexcept { return limits_; }

 private:
  MotionLimits limits_;
  std::array<AxisState, 3> state_{};
  std::array<AxisProfile, 3> profiles_{};
};

}  // namespace cdpr
