// Object tracks on the floor: sampled paths and the built-in generators (docs/tracking.md sec. 1).
#include "cdpr/tracking/object_track.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "cdpr/error.hpp"

namespace cdpr {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument(message);
}

// Uniform in [lo, hi) from the top 53 bits of mt19937_64, which the standard specifies exactly
// (std::uniform_real_distribution is not): the same track on every platform.
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace

ObjectTrack::ObjectTrack(std::vector<double> times, std::vector<Vec2> points)
    : times_(std::move(times)), points_(std::move(points)) {
  require(times_.size() >= 2 && times_.size() == points_.size(),
          "an object track needs at least 2 samples, as many times as points");
  for (std::size_t k = 0; k < times_.size(); ++k) {
    require(std::isfinite(times_[k]) && points_[k].allFinite(),
            "object track sample " + std::to_string(k) + " is not finite");
    if (k == 0) continue;
    require(times_[k] > times_[k - 1],
            "object track times must strictly increase (sample " + std::to_string(k) + ")");
    max_speed_ =
        std::max(max_speed_, (points_[k] - points_[k - 1]).norm() / (times_[k] - times_[k - 1]));
  }
}

std::size_t ObjectTrack::leg(double t) const noexcept {
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - times_.begin(), 1)) - 1;
  return std::min(k, times_.size() - 2);
}

Vec2 ObjectTrack::position(double t) const noexcept {
  if (!(t > times_.front())) return points_.front();
  if (t >= times_.back()) return points_.back();
  const std::size_t k = leg(t);
  const double s = (t - times_[k]) / (times_[k + 1] - times_[k]);
  return points_[k] + s * (points_[k + 1] - points_[k]);
}

Vec2 ObjectTrack::velocity(double t) const noexcept {
  if (t < times_.front() || t >= times_.back()) return Vec2::Zero();
  const std::size_t k = leg(t);
  return (points_[k + 1] - points_[k]) / (times_[k + 1] - times_[k]);
}

ObjectTrack player_track(const PlayerTrackSpec& s) {
  require((s.area.max.array() > s.area.min.array()).all(), "player area: max must exceed min");
  require((s.start.array() >= s.area.min.array()).all() &&
              (s.start.array() <= s.area.max.array()).all(),
          "player start must lie inside the area");
  require(s.speed_min >= 0 && s.speed_max >= s.speed_min && s.speed_max > 0,
          "player speeds: need 0 <= speed_min <= speed_max, speed_max > 0");
  require(s.turn_min > 0 && s.turn_max >= s.turn_min,
          "player turn times: need 0 < turn_min <= turn_max");
  // at most 2e6 samples (48 MB): a track is held in memory
  require(s.duration > 0 && s.duration <= 2e4, "player duration must be > 0 s and <= 20000 s");
  std::mt19937_64 rng(s.seed);
  const auto steps = static_cast<long>(std::ceil(s.duration / kPlayerSampleStep - 1e-9));
  std::vector<double> times{0.0};
  std::vector<Vec2> points{s.start};
  Vec2 p = s.start, v = Vec2::Zero();
  double next_turn = 0.0;
  for (long k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k - 1) * kPlayerSampleStep;
    if (t >= next_turn) {
      const double heading = uniform(rng, 0.0, 2.0 * std::numbers::pi);
      const double speed = uniform(rng, s.speed_min, s.speed_max);
      v = speed * Vec2(std::cos(heading), std::sin(heading));
      next_turn = t + uniform(rng, s.turn_min, s.turn_max);
    }
    p += v * kPlayerSampleStep;
    for (int i = 0; i < 2; ++i) {  // bounce off the edges
      if (p(i) < s.area.min(i)) {
        p(i) = std::min(2.0 * s.area.min(i) - p(i), s.area.max(i));
        v(i) = -v(i);
      } else if (p(i) > s.area.max(i)) {
        p(i) = std::max(2.0 * s.area.max(i) - p(i), s.area.min(i));
        v(i) = -v(i);
      }
    }
    times.push_back(static_cast<double>(k) * kPlayerSampleStep);
    points.push_back(p);
  }
  return ObjectTrack(std::move(times), std::move(points));
}

ObjectTrack vehicle_track(const std::vector<Vec2>& corners, double speed, double duration) {
  require(corners.size() >= 2, "a vehicle path needs at least 2 corners");
  require(speed > 0 && std::isfinite(speed), "vehicle speed must be > 0 m/s");
  require(duration > 0 && std::isfinite(duration), "vehicle duration must be > 0 s");
  double lap = 0.0;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const double side = (corners[(k + 1) % corners.size()] - corners[k]).norm();
    require(side > 0, "vehicle path: corners " + std::to_string(k) + " and " +
                          std::to_string((k + 1) % corners.size()) + " coincide");
    lap += side;
  }
  require(duration * speed / lap < 1e6, "vehicle path: more than 1e6 laps");
  std::vector<double> times{0.0};
  std::vector<Vec2> points{corners.front()};
  double t = 0.0;
  for (std::size_t k = 1; t < duration; ++k) {
    const Vec2 from = points.back();
    const Vec2& to = corners[k % corners.size()];
    const double leg = (to - from).norm() / speed;
    if (t + leg >= duration) {  // stop part-way along the last side
      points.push_back(from + (duration - t) / leg * (to - from));
      times.push_back(duration);
      break;
    }
    t += leg;
    times.push_back(t);
    points.push_back(to);
  }
  return ObjectTrack(std::move(times), std::move(points));
}

ObjectTrack row_track(double x_start, double x_end, double y_first, double spacing, int rows,
                      double speed, double dwell) {
  require(x_end != x_start, "plant rows: x_start and x_end must differ");
  require(rows >= 1 && rows <= 10000, "plant rows: need 1 to 10000 rows");
  require(rows == 1 || spacing != 0, "plant rows: spacing must not be 0");
  require(speed > 0 && std::isfinite(speed), "plant rows: speed must be > 0 m/s");
  require(dwell >= 0 && std::isfinite(dwell), "plant rows: dwell must be >= 0 s");
  std::vector<double> times{0.0};
  std::vector<Vec2> points{Vec2(x_start, y_first)};
  const auto go = [&](Vec2 to, double duration) {
    if (!(duration > 0)) return;
    times.push_back(times.back() + duration);
    points.push_back(to);
  };
  for (int r = 0; r < rows; ++r) {
    const double y = y_first + r * spacing;
    const double x_to = r % 2 == 0 ? x_end : x_start;
    if (r > 0) go(Vec2(points.back().x(), y), std::abs(spacing) / speed);  // to the next row
    go(Vec2(x_to, y), std::abs(x_end - x_start) / speed);                  // along the row
    go(points.back(), dwell);                                              // look at its end
  }
  return ObjectTrack(std::move(times), std::move(points));
}

}  // namespace cdpr
