/// @file
/// The CPR Trajectory Solver (seed sec. 1, ref. 15; issue 14): the carrier's reference for a
/// camera that follows an object on the floor. Every control period it places the carrier by a
/// rule (above the object at a height, or offset to view it at an angle), clipped to the
/// feasible box, replans the jerk-limited reference towards that target (OnlineTrajectory), and
/// aims a pan/tilt gimbal at the object with its own rate, acceleration and jerk limits. As a
/// ReferenceSource it runs inside simulate()'s closed loop (docs/tracking.md).
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "cdpr/sim/simulator.hpp"
#include "cdpr/tracking/object_track.hpp"
#include "cdpr/tracking/online_trajectory.hpp"
#include "cdpr/trajectory/trajectory.hpp"

namespace cdpr {

/// Where the carrier should be for a given object position.
struct PlacementRule {
  double height{0.0};          ///< carrier z [m]
  Vec2 offset{Vec2::Zero()};   ///< carrier minus object, horizontal [m]; (0, 0): straight above
  Vec3 box_min{Vec3::Zero()};  ///< the feasible box the target is clipped to [m]
  Vec3 box_max{Vec3::Zero()};  ///< [m]
};

/// The placement target for an object at `object` moving at `velocity` [m, m/s]: object +
/// offset at the rule's height, clipped to the box; its velocity is the object's on every axis
/// that is not clipped, 0 on the others.
struct PlacementTarget {
  Vec3 position{Vec3::Zero()};  ///< [m]
  Vec3 velocity{Vec3::Zero()};  ///< [m/s]
  bool clipped{false};          ///< some axis was held at the box
};
[[nodiscard]] PlacementTarget place(const PlacementRule& rule, const Vec2& object,
                                    const Vec2& velocity) noexcept;

/// Gimbal angles: pan about the world z axis from +x, tilt from straight down (nadir) towards
/// the pan direction [rad]; a negative tilt looks the other way (the gimbal tilts through
/// nadir). The optical axis is (sin tilt cos pan, sin tilt sin pan, -cos tilt).
[[nodiscard]] Vec3 optical_axis(double pan, double tilt) noexcept;
/// The angle between the optical axis and the line from `camera` to `point` [rad], in [0, pi].
[[nodiscard]] double view_error(const Vec3& camera, double pan, double tilt,
                                const Vec3& point) noexcept;

struct TrackingSettings {
  PlacementRule placement;
  MotionLimits limits;  ///< carrier reference, per axis [m/s, m/s^2, m/s^3]
  AxisLimits gimbal;    ///< pan and tilt: [rad/s, rad/s^2, rad/s^3]
  double floor_z{0.0};  ///< height of the plane the object moves on [m]
  double period{1e-3};  ///< control period: one replan per period [s]
};

/// A run's tracking figures over every step point of the closed loop (and every control tick).
struct TrackingStatistics {
  long step_points{0};
  double view_error_max{0.0};    ///< [rad] actual carrier, gimbal angles, object
  double t_view_error_max{0.0};  ///< [s]
  double view_error_rms{0.0};    ///< time RMS [rad]
  double lag_max{0.0};           ///< max |placement target - reference| [m]
  double t_lag_max{0.0};         ///< [s]
  double lag_final{0.0};         ///< at the last step point [m]
  /// Time during which the placement target moved faster than v_max on some axis [s].
  double time_target_faster{0.0};
  double target_speed_max{0.0};  ///< max |placement target velocity| [m/s]
  /// The reference's largest |v|, |a|, |jerk| per axis over every step point and tick.
  Vec3 v_peak{Vec3::Zero()}, a_peak{Vec3::Zero()}, j_peak{Vec3::Zero()};
  double pan_rate_peak{0.0};   ///< [rad/s]
  double tilt_rate_peak{0.0};  ///< [rad/s]
};

/// The generator as a ReferenceSource. It starts at rest at the placement target of the object's
/// first position, at the track's start time.
class Tracker final : public ReferenceSource {
 public:
  /// Throws InvalidArgument for limits that are not finite and > 0, a period <= 0 or a box with
  /// max < min. Keeps a reference to `track`.
  Tracker(const ObjectTrack& track, const TrackingSettings& settings);

  void control_tick(double t) override;
  [[nodiscard]] TrajectorySample sample(double t) const override;
  void observe(double t, const Vec3& position, const Vec3& velocity) override;
  int columns(double t, const Vec3& position, std::span<double> out) const override;

  /// Names (with units) of the columns() values, in order.
  [[nodiscard]] static std::vector<std::string> column_names();
  [[nodiscard]] double start_time() const noexcept { return track_.start_time(); }
  [[nodiscard]] Vec3 start_position() const noexcept { return start_; }
  /// The placement target at t.
  [[nodiscard]] PlacementTarget target(double t) const noexcept;
  /// The object on the floor at t [m].
  [[nodiscard]] Vec3 object(double t) const noexcept;
  /// Pan and tilt at t within the current tick [rad].
  [[nodiscard]] std::array<double, 2> gimbal(double t) const noexcept;
  /// Statistics so far; view_error_rms is final after finish().
  [[nodiscard]] const TrackingStatistics& statistics() const noexcept { return stats_; }
  void finish() noexcept;

 private:
  const ObjectTrack& track_;
  TrackingSettings settings_;
  Vec3 start_{Vec3::Zero()};
  OnlineTrajectory generator_;
  AxisProfile pan_, tilt_;
  AxisState pan_state_{}, tilt_state_{};
  double pan_aim_prev_{0.0}, tilt_aim_prev_{0.0};
  double t_tick_{0.0};
  bool started_{false};
  // observe() bookkeeping
  TrackingStatistics stats_;
  double t_first_{0.0}, t_last_{0.0}, last_error_{0.0}, error_sq_time_{0.0};
  bool observed_any_{false};
  bool last_faster_{false};
};

/// The reference the tracker makes over [start, start + duration], without the plant (it does
/// not depend on the carrier's state): a C2 spline through its positions at every control tick
/// (Trajectory::sampled, natural ends). For the checks before a run (check_trajectory(): box,
/// slack, rated load) and the scenario's pretension choice.
[[nodiscard]] Trajectory tracking_reference(const ObjectTrack& track,
                                            const TrackingSettings& settings, double duration);

}  // namespace cdpr
