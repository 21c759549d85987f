// The tracking reference source: placement, online generator, gimbal, view error
// (docs/tracking.md sec. 3-4).
#include "cdpr/tracking/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "cdpr/error.hpp"

namespace cdpr {
namespace {

// Pan and tilt that aim from camera at point, continuous in time. Of the two equivalent aims
// (pan, tilt) and (pan + pi, -tilt), each unwrapped to within pi of the previous aim's pan, the
// one nearer the previous aim in joint space (|d pan| + |d tilt|): when the object passes
// beneath the camera the gimbal tilts through nadir instead of swinging its pan round by pi.
// Straight below, the pan is kept.
std::array<double, 2> aim(const Vec3& camera, const Vec3& point, double pan_before,
                          double tilt_before) noexcept {
  constexpr double kPi = std::numbers::pi;
  const Vec3 d = point - camera;
  const double horizontal = std::hypot(d.x(), d.y());
  const double tilt = std::atan2(horizontal, -d.z());
  if (!(horizontal > 1e-9 * std::max(1.0, d.norm()))) {
    return {pan_before, tilt_before < 0.0 ? -tilt : tilt};
  }
  const double raw = std::atan2(d.y(), d.x());
  const double pan_a = pan_before + std::remainder(raw - pan_before, 2.0 * kPi);
  const double pan_b = pan_before + std::remainder(raw + kPi - pan_before, 2.0 * kPi);
  const double cost_a = std::abs(pan_a - pan_before) + std::abs(tilt - tilt_before);
  const double cost_b = std::abs(pan_b - pan_before) + std::abs(-tilt - tilt_before);
  return cost_a <= cost_b ? std::array<double, 2>{pan_a, tilt}
                          : std::array<double, 2>{pan_b, -tilt};
}

}  // namespace

PlacementTarget place(const PlacementRule& rule, const Vec2& object,
                      const Vec2& velocity) noexcept {
  PlacementTarget target;
  const Vec3 wanted(object.x() + rule.offset.x(), object.y() + rule.offset.y(), rule.height);
  const Vec3 v(velocity.x(), velocity.y(), 0.0);
  for (int k = 0; k < 3; ++k) {
    const double p = std::clamp(wanted(k), rule.box_min(k), rule.box_max(k));
    const bool held = p != wanted(k);
    target.position(k) = p;
    target.velocity(k) = held ? 0.0 : v(k);
    target.clipped = target.clipped || held;
  }
  return target;
}

Vec3 optical_axis(double pan, double tilt) noexcept {
  return {std::sin(tilt) * std::cos(pan), std::sin(tilt) * std::sin(pan), -std::cos(tilt)};
}

double view_error(const Vec3& camera, double pan, double tilt, const Vec3& point) noexcept {
  const Vec3 line = point - camera;
  const Vec3 axis = optical_axis(pan, tilt);
  // atan2 of |cross| and dot: accurate for small and large angles alike
  return std::atan2(line.cross(axis).norm(), line.dot(axis));
}

Tracker::Tracker(const ObjectTrack& track, const TrackingSettings& settings)
    : track_(track), settings_(settings) {
  if (!(std::isfinite(settings.period) && settings.period > 0)) {
    throw InvalidArgument("tracking: the control period must be > 0 s");
  }
  for (const double x : {settings.gimbal.v_max, settings.gimbal.a_max, settings.gimbal.j_max}) {
    if (!(std::isfinite(x) && x > 0)) {
      throw InvalidArgument("tracking: gimbal limits must be finite and > 0, got " +
                            std::to_string(x));
    }
  }
  const PlacementRule& r = settings.placement;
  if (!(r.box_min.array() <= r.box_max.array()).all() || !r.box_min.allFinite() ||
      !r.box_max.allFinite()) {
    throw InvalidArgument("tracking: the placement box needs finite min <= max on every axis");
  }
  const double t0 = track.start_time();
  start_ = place(r, track.position(t0), Vec2::Zero()).position;
  generator_ = OnlineTrajectory(settings.limits, start_);  // validates the limits
  const auto angles = aim(start_, object(t0), 0.0, 0.0);
  pan_state_ = {angles[0], 0.0, 0.0};
  tilt_state_ = {angles[1], 0.0, 0.0};
  pan_aim_prev_ = angles[0];
  tilt_aim_prev_ = angles[1];
  pan_ = plan_axis(pan_state_, angles[0], 0.0, settings.gimbal);
  tilt_ = plan_axis(tilt_state_, angles[1], 0.0, settings.gimbal);
  t_tick_ = t0;
}

PlacementTarget Tracker::target(double t) const noexcept {
  return place(settings_.placement, track_.position(t), track_.velocity(t));
}

Vec3 Tracker::object(double t) const noexcept {
  const Vec2 p = track_.position(t);
  return {p.x(), p.y(), settings_.floor_z};
}

void Tracker::control_tick(double t) {
  if (started_) {
    const double tau = t - t_tick_;
    generator_.advance(tau);
    pan_state_ = pan_.at(tau);
    tilt_state_ = tilt_.at(tau);
  }
  started_ = true;
  t_tick_ = t;
  const PlacementTarget goal = target(t);
  generator_.update(goal.position, goal.velocity);
  // the gimbal aims from where the reference is: what the controller knows of the carrier
  const auto& s = generator_.state();
  const auto angles = aim(Vec3(s[0].p, s[1].p, s[2].p), object(t), pan_aim_prev_, tilt_aim_prev_);
  // the aim's rate from the last tick: the target velocity of the gimbal's plan
  const double period = settings_.period;
  const double pan_rate = (angles[0] - pan_aim_prev_) / period;
  const double tilt_rate = (angles[1] - tilt_aim_prev_) / period;
  pan_aim_prev_ = angles[0];
  tilt_aim_prev_ = angles[1];
  pan_ = plan_axis(pan_state_, angles[0], pan_rate, settings_.gimbal);
  tilt_ = plan_axis(tilt_state_, angles[1], tilt_rate, settings_.gimbal);
}

TrajectorySample Tracker::sample(double t) const {
  const auto s = generator_.sample(t - t_tick_);
  TrajectorySample out;
  for (int k = 0; k < 3; ++k) {
    const AxisState& a = s[static_cast<std::size_t>(k)];
    out.position(k) = a.p;
    out.velocity(k) = a.v;
    out.acceleration(k) = a.a;
  }
  return out;
}

std::array<double, 2> Tracker::gimbal(double t) const noexcept {
  const double tau = t - t_tick_;
  return {pan_.at(tau).p, tilt_.at(tau).p};
}

void Tracker::observe(double t, const Vec3& position, const Vec3& /*velocity*/) {
  const double dt = observed_any_ ? t - t_last_ : 0.0;
  if (observed_any_ && !(dt > 0)) return;  // the same instant again
  TrackingStatistics& st = stats_;
  ++st.step_points;
  error_sq_time_ += last_error_ * last_error_ * dt;
  if (last_faster_) st.time_target_faster += dt;
  if (!observed_any_) t_first_ = t;
  observed_any_ = true;
  t_last_ = t;

  const double tau = t - t_tick_;
  const auto angles = gimbal(t);
  const double error = view_error(position, angles[0], angles[1], object(t));
  if (error > st.view_error_max) {
    st.view_error_max = error;
    st.t_view_error_max = t;
  }
  last_error_ = error;
  const PlacementTarget goal = target(t);
  const TrajectorySample ref = sample(t);
  const double lag = (goal.position - ref.position).norm();
  if (lag > st.lag_max) {
    st.lag_max = lag;
    st.t_lag_max = t;
  }
  st.lag_final = lag;
  st.target_speed_max = std::max(st.target_speed_max, goal.velocity.norm());
  last_faster_ = (goal.velocity.cwiseAbs().array() > settings_.limits.v_max.array()).any();
  for (int k = 0; k < 3; ++k) {
    st.v_peak(k) = std::max(st.v_peak(k), std::abs(ref.velocity(k)));
    st.a_peak(k) = std::max(st.a_peak(k), std::abs(ref.acceleration(k)));
    st.j_peak(k) = std::max(st.j_peak(k), std::abs(generator_.profile(k).jerk_at(tau)));
  }
  st.pan_rate_peak = std::max(st.pan_rate_peak, std::abs(pan_.at(tau).v));
  st.tilt_rate_peak = std::max(st.tilt_rate_peak, std::abs(tilt_.at(tau).v));
}

void Tracker::finish() noexcept {
  const double span = t_last_ - t_first_;
  stats_.view_error_rms = span > 0 ? std::sqrt(error_sq_time_ / span) : last_error_;
}

std::vector<std::string> Tracker::column_names() {
  return {"obj_x[m]", "obj_y[m]",  "target_x[m]",     "target_y[m]", "target_z[m]",
          "pan[rad]", "tilt[rad]", "view_error[rad]", "lag[m]"};
}

int Tracker::columns(double t, const Vec3& position, std::span<double> out) const {
  const Vec3 obj = object(t);
  const PlacementTarget goal = target(t);
  const auto angles = gimbal(t);
  const TrajectorySample ref = sample(t);
  const double values[] = {obj.x(),
                           obj.y(),
                           goal.position.x(),
                           goal.position.y(),
                           goal.position.z(),
                           angles[0],
                           angles[1],
                           view_error(position, angles[0], angles[1], obj),
                           (goal.position - ref.position).norm()};
  const auto n = std::min(out.size(), std::size(values));
  std::copy_n(values, n, out.begin());
  return static_cast<int>(n);
}

Trajectory tracking_reference(const ObjectTrack& track, const TrackingSettings& settings,
                              double duration) {
  if (!(duration > 0 && std::isfinite(duration))) {
    throw InvalidArgument("tracking: the duration must be > 0 s");
  }
  Tracker tracker(track, settings);
  const double t0 = track.start_time();
  const auto ticks = static_cast<long>(std::ceil(duration / settings.period - 1e-9));
  std::vector<double> times;
  std::vector<Vec3> positions;
  times.reserve(static_cast<std::size_t>(ticks) + 1);
  positions.reserve(static_cast<std::size_t>(ticks) + 1);
  for (long k = 0; k <= ticks; ++k) {
    const double t = t0 + std::min(static_cast<double>(k) * settings.period, duration);
    if (!times.empty() && t <= times.back()) break;
    tracker.control_tick(t);
    times.push_back(t);
    positions.push_back(tracker.sample(t).position);
  }
  if (times.size() < 2) {
    times.push_back(t0 + duration);
    positions.push_back(positions.back());
  }
  return Trajectory::sampled(std::move(times), std::move(positions), SplineEnd::kNatural);
}

}  // namespace cdpr
