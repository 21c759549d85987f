/// @file
/// The tracked object's path on the lowest plane of the workspace (issue 14): a time-sampled
/// track, linear between samples, read from a CSV file or made by a seeded built-in generator (a
/// player running with random direction changes, a vehicle on a closed path, a plant row being
/// inspected).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace cdpr {

using Vec2 = Eigen::Vector2d;

/// An object's ground position over time: straight legs between samples (x, y)(t_k). Before the
/// first sample it stands at the first, after the last at the last.
class ObjectTrack {
 public:
  ObjectTrack() = default;
  /// Throws InvalidArgument unless there are >= 2 samples, the times strictly increase and every
  /// value is finite.
  /// @param[in] times t_k [s]
  /// @param[in] points (x, y)_k [m], as many as times
  ObjectTrack(std::vector<double> times, std::vector<Vec2> points);

  /// Position at t [m]; allocation-free, O(log samples).
  [[nodiscard]] Vec2 position(double t) const noexcept;
  /// Velocity at t: the slope of the leg holding t (right-continuous), 0 outside [m/s].
  [[nodiscard]] Vec2 velocity(double t) const noexcept;
  [[nodiscard]] double start_time() const noexcept { return times_.front(); }  ///< [s]
  [[nodiscard]] double end_time() const noexcept { return times_.back(); }     ///< [s]
  [[nodiscard]] double max_speed() const noexcept { return max_speed_; }       ///< [m/s]
  [[nodiscard]] const std::vector<double>& times() const noexcept { return times_; }
  [[nodiscard]] const std::vector<Vec2>& points() const noexcept { return points_; }

 private:
  [[nodiscard]] std::size_t leg(double t) const noexcept;  ///< index k with t in [t_k, t_k+1)
  std::vector<double> times_{0.0, 1.0};
  std::vector<Vec2> points_{Vec2::Zero(), Vec2::Zero()};
  double max_speed_{0.0};
};

/// A rectangle on the floor [m].
struct FloorArea {
  Vec2 min{Vec2::Zero()};
  Vec2 max{Vec2::Zero()};
};

/// A player: runs straight at a random speed in a random direction, changes both after a random
/// time, and bounces off the area's edges (mirror reflection).
struct PlayerTrackSpec {
  FloorArea area;            ///< where the player runs [m]
  Vec2 start{Vec2::Zero()};  ///< [m], inside the area
  double speed_min{0.0};     ///< [m/s] >= 0
  double speed_max{0.0};     ///< [m/s] >= speed_min, > 0
  double turn_min{0.0};      ///< shortest time between direction changes [s] > 0
  double turn_max{0.0};      ///< longest [s] >= turn_min
  double duration{0.0};      ///< [s] > 0, <= 20000 (a track is held in memory)
  std::uint64_t seed{1};     ///< the same seed gives the same track on every platform
};
/// Sampled every kPlayerSampleStep; turns and bounces fall on samples. Throws InvalidArgument.
[[nodiscard]] ObjectTrack player_track(const PlayerTrackSpec& spec);
inline constexpr double kPlayerSampleStep = 0.01;  ///< [s]

/// A vehicle driving round a closed polygon at constant speed, from its first corner.
/// Throws InvalidArgument (fewer than 2 corners, a zero-length side, speed or duration <= 0).
[[nodiscard]] ObjectTrack vehicle_track(const std::vector<Vec2>& corners, double speed,
                                        double duration);

/// A plant row being inspected: `rows` parallel rows along x from x_start to x_end, `spacing`
/// apart in y from y_first, driven back and forth (boustrophedon) at `speed`, pausing `dwell` at
/// every row end. Throws InvalidArgument.
[[nodiscard]] ObjectTrack row_track(double x_start, double x_end, double y_first, double spacing,
                                    int rows, double speed, double dwell);

}  // namespace cdpr
