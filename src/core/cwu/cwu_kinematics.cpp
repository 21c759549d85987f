#include "cdpr/cwu/cwu_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include "../number_text.hpp"
#include "cdpr/error.hpp"

namespace cdpr {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Bisection of a boundary crossing in time stops below this [s].
constexpr double kTimeTol = 1e-10;

std::string num(double x) { return internal::number_text(x); }

[[noreturn]] void fail(const std::string& what) {
  throw InvalidArgument("cwu_kinematics: " + what);
}

}  // namespace

std::string to_string(CwuForm form) {
  switch (form) {
    case CwuForm::kExact:
      return "exact";
    case CwuForm::kPhysical:
      return "physical";
    case CwuForm::kSeedLiteral:
      return "seed_literal";
  }
  return "unknown";
}

std::optional<CwuForm> parse_cwu_form(std::string_view name) {
  if (name == "exact") return CwuForm::kExact;
  if (name == "physical") return CwuForm::kPhysical;
  if (name == "seed_literal") return CwuForm::kSeedLiteral;
  if (name == "moment_arm") return CwuForm::kExact;  // the exact form's former name
  return std::nullopt;
}

std::string to_string(CwuStatus status) {
  switch (status) {
    case CwuStatus::kCompleted:
      return "completed";
    case CwuStatus::kOutOfRange:
      return "out_of_range";
    case CwuStatus::kSingular:
      return "singular";
  }
  return "unknown";
}

std::string to_string(CwuEventKind kind) {
  switch (kind) {
    case CwuEventKind::kJump:
      return "jump";
    case CwuEventKind::kAxialReversal:
      return "axial_reversal";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------------------
// CwuKinematics

CwuKinematics::CwuKinematics(WinchGeometry geometry, CwuForm form)
    : geometry_(std::move(geometry)), form_(form) {
  l_w0_ = geometry_.evaluate(0.0).l_w;
  if (std::isfinite(geometry_.theta_min()) && std::isfinite(geometry_.theta_max())) {
    boundaries_ = geometry_.boundaries(geometry_.theta_min(), geometry_.theta_max());
  }
  prefix_theta_dr_.push_back(0.0);
  prefix_dl_w_.push_back(0.0);
  for (const WindingBoundary& b : boundaries_) {
    if (!b.jump()) continue;
    jump_theta_.push_back(b.theta);
    prefix_theta_dr_.push_back(prefix_theta_dr_.back() +
                               b.theta * (b.radius_after - b.radius_before));
    prefix_dl_w_.push_back(prefix_dl_w_.back() + (b.l_w_after - b.l_w_before));
  }
  jumps_below_zero_ = static_cast<int>(
      std::upper_bound(jump_theta_.begin(), jump_theta_.end(), 0.0) - jump_theta_.begin());
}

// Sum of the jumps passed on the way from 0 to theta, signed by the direction of travel: jumps
// with 0 < theta_j <= theta count +, jumps with theta < theta_j <= 0 count -. With prefix sums P
// this is P[i(theta)] - P[i(0)] either way (i = number of jumps at or below the argument).
double CwuKinematics::jump_sum(const std::vector<double>& prefix, double theta) const {
  if (jump_theta_.empty()) return 0.0;
  const auto i = static_cast<std::size_t>(
      std::upper_bound(jump_theta_.begin(), jump_theta_.end(), theta) - jump_theta_.begin());
  return prefix[i] - prefix[static_cast<std::size_t>(jumps_below_zero_)];
}

double CwuKinematics::load_rise(const WinchState& s) const {
  switch (form_) {
    case CwuForm::kExact:
      return s.wound_length;
    case CwuForm::kPhysical:
      return s.wound_length + (s.l_w - l_w0_ - jump_sum(prefix_dl_w_, s.theta));
    case CwuForm::kSeedLiteral:
      return s.theta * s.radius - jump_sum(prefix_theta_dr_, s.theta) +
             (s.l_w - l_w0_ - jump_sum(prefix_dl_w_, s.theta));
  }
  return kNaN;
}

double CwuKinematics::effective_radius(const WinchState& s) const {
  switch (form_) {
    case CwuForm::kExact:
      return s.radius;
    case CwuForm::kPhysical:
      return s.radius + s.dl_w_dtheta;
    case CwuForm::kSeedLiteral:
      return s.radius + s.theta * s.dradius_dtheta + s.dl_w_dtheta;
  }
  return kNaN;
}

CwuSolution CwuKinematics::theta_for_rise(double rise, double guess) const {
  WinchState state;
  return theta_for_rise(rise, guess, state);
}

CwuSolution CwuKinematics::theta_for_rise(double rise, double guess, WinchState& state) const {
  const double lo_end = geometry_.theta_min();
  const double hi_end = geometry_.theta_max();
  if (!std::isfinite(rise)) return {kNaN, CwuStatus::kOutOfRange};
  // Accept theta once the Newton correction there is below kStepTol |theta|: the error left is
  // that correction (about 1e-12 rad at most here), i.e. < 1e-13 m of rope.
  constexpr double kStepTol = 1e-13;
  double slope = 0.0;
  auto residual = [&](double x) {
    const WinchState near = state;  // the entry hint, then the previous iterate
    state = geometry_.evaluate(x, &near);
    slope = effective_radius(state);
    return load_rise(state) - rise;
  };
  auto done = [&](double x) {
    return CwuSolution{x, slope > 0.0 ? CwuStatus::kCompleted : CwuStatus::kSingular};
  };

  // 1. Newton from the guess (G is smooth and increasing in all the usual cases: 1-2 steps).
  double x = std::isfinite(guess) ? std::clamp(guess, lo_end, hi_end) : 0.0;
  double r = residual(x);
  for (int it = 0; it < 16; ++it) {
    if (r == 0.0) return done(x);
    if (!(slope > 0.0)) break;
    const double step = r / slope;
    if (std::abs(step) <= kStepTol * std::max(1.0, std::abs(x))) return done(x);
    const double next = x - step;
    if (!(next >= lo_end && next <= hi_end)) break;
    const double next_r = residual(next);
    if (!(std::abs(next_r) < std::abs(r)) && it > 0) break;
    x = next;
    r = next_r;
  }

  // 2. Bracket (expanding steps) and bisect, with Newton steps kept inside the bracket.
  double lo = x;
  double hi = x;
  double r_lo = r;
  double r_hi = r;
  double span = std::max(1e-3, std::abs(r) / std::max(geometry_.min_radius(), 1e-12));
  if (r < 0.0) {
    while (r_hi < 0.0) {
      lo = hi;
      r_lo = r_hi;
      if (hi >= hi_end) return {hi_end, CwuStatus::kOutOfRange};
      hi = std::min(hi + span, hi_end);
      r_hi = residual(hi);
      if (!(slope > 0.0)) return {hi, CwuStatus::kSingular};  // G turned back before the target
      span *= 2.0;
    }
  } else if (r > 0.0) {
    while (r_lo > 0.0) {
      hi = lo;
      r_hi = r_lo;
      if (lo <= lo_end) return {lo_end, CwuStatus::kOutOfRange};
      lo = std::max(lo - span, lo_end);
      r_lo = residual(lo);
      if (!(slope > 0.0)) return {lo, CwuStatus::kSingular};
      span *= 2.0;
    }
  }
  x = r_lo == 0.0 ? lo : (r_hi == 0.0 ? hi : 0.5 * (lo + hi));
  for (int it = 0; it < 300; ++it) {
    r = residual(x);
    if (r == 0.0) break;
    if (r < 0.0) {
      lo = x;
    } else {
      hi = x;
    }
    const double step = slope > 0.0 ? r / slope : kNaN;
    if (std::abs(step) <= kStepTol * std::max(1.0, std::abs(x)) ||
        hi - lo <= 4.0 * kEps * std::max(1.0, std::abs(x))) {
      break;
    }
    double next = x - step;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    x = next;
  }
  return done(x);
}

double hanging_load_force(double mass, double y_ddot, double gravity) {
  return mass * (gravity + y_ddot);
}

double load_torque_eq34(double force, double y_dot, double radius, double l_w_dot, double theta,
                        double radius_dot) {
  return force * y_dot / (-y_dot / radius + l_w_dot / radius + theta * radius_dot / radius);
}

// ---------------------------------------------------------------------------------------------
// The time series

namespace {

struct Run {
  const CwuKinematics& kin;
  const Trajectory& traj;
  const CwuSettings& settings;
  double y0{0.0};
  CwuResult result;

  // theta at an arbitrary time between samples k and k+1: exact inversion, or the cubic Hermite
  // interpolant of the RK4 samples.
  double theta_at(double t, std::size_t k) const {
    const CwuSample& a = result.samples[k];
    if (settings.integrator == CwuIntegrator::kExactInversion) {
      const double guess = a.theta + a.theta_dot * (t - a.t);
      return kin.theta_for_rise(traj.sample(t).position.y() - y0, guess).theta;
    }
    const CwuSample& b = result.samples[std::min(k + 1, result.samples.size() - 1)];
    const double h = b.t - a.t;
    if (!(h > 0.0)) return a.theta;
    const double u = (t - a.t) / h;
    const double h00 = (1.0 + 2.0 * u) * (1.0 - u) * (1.0 - u);
    const double h10 = u * (1.0 - u) * (1.0 - u);
    const double h01 = u * u * (3.0 - 2.0 * u);
    const double h11 = u * u * (u - 1.0);
    return h00 * a.theta + h10 * h * a.theta_dot + h01 * b.theta + h11 * h * b.theta_dot;
  }

  void fill(CwuSample& out, double t, const TrajectorySample& ts, const WinchState& s) const {
    out.t = t;
    out.y = ts.position.y();
    out.y_dot = ts.velocity.y();
    out.y_ddot = ts.acceleration.y();
    out.theta = s.theta;
    const double reff = kin.effective_radius(s);
    out.theta_dot = out.y_dot / reff;
    out.radius = s.radius;
    out.radius_dot = s.dradius_dtheta * out.theta_dot;
    out.l_w = s.l_w;
    out.l_w_dot = s.dl_w_dtheta * out.theta_dot;
    out.gamma = s.gamma;
    out.gamma_dot = s.dgamma_dtheta * out.theta_dot;
    out.c_theta = s.c_theta;
    out.c_theta_dot = s.dc_theta_dtheta * out.theta_dot;
    out.force = settings.load_mass > 0.0
                    ? hanging_load_force(settings.load_mass, out.y_ddot, settings.gravity)
                    : 0.0;
    out.torque = -out.force * reff;
    out.phase = s.phase;
  }

  void stop(CwuStatus status, double t, double theta) {
    result.status = status;
    result.message =
        (status == CwuStatus::kOutOfRange
             ? "the load's motion needs more rope than the winch can wind or unwind"
             : "R_eff <= 0: the " + to_string(kin.form()) + " form has no monotone solution") +
        " at t = " + num(t) + " s, theta = " + num(theta) + " rad (range [" +
        num(kin.geometry().theta_min()) + ", " + num(kin.geometry().theta_max()) + "] rad)";
  }

  std::vector<double> output_times() const {
    const double t0 = traj.start_time();
    const double t1 = traj.end_time();
    const double span = t1 - t0;
    const double dt = settings.output_period;
    const auto n = static_cast<long>(std::max(0.0, std::ceil(span / dt - 1e-9)));
    std::vector<double> times;
    times.reserve(static_cast<std::size_t>(n) + 1);
    for (long k = 0; k < n; ++k) times.push_back(t0 + static_cast<double>(k) * dt);
    times.push_back(t1);
    return times;
  }

  void run_inversion(const std::vector<double>& times) {
    double guess = 0.0;
    WinchState state;  // carried from sample to sample: the next solve starts from it
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double t = times[k];
      const TrajectorySample ts = traj.sample(t);
      if (k > 0) {
        // Second-order extrapolation (theta'' from the last two rates): the guess is then within
        // ~1e-9 rad away from kinks of y', so one Newton step and one check reach round-off.
        const CwuSample& prev = result.samples.back();
        const double dt = t - prev.t;
        double accel = 0.0;
        if (k > 1) {
          const CwuSample& prev2 = result.samples[result.samples.size() - 2];
          if (prev.t > prev2.t) accel = (prev.theta_dot - prev2.theta_dot) / (prev.t - prev2.t);
        }
        guess = prev.theta + prev.theta_dot * dt + 0.5 * accel * dt * dt;
      }
      const CwuSolution sol = kin.theta_for_rise(ts.position.y() - y0, guess, state);
      if (sol.status != CwuStatus::kCompleted) {
        stop(sol.status, t, sol.theta);
        return;
      }
      CwuSample out;
      fill(out, t, ts, state);
      result.samples.push_back(out);
    }
  }

  // theta' = y'(t) / R_eff(theta); false when theta leaves the range or R_eff <= 0.
  bool rate(double t, double theta, double& out, CwuStatus& why) const {
    if (!(theta >= kin.geometry().theta_min() && theta <= kin.geometry().theta_max())) {
      why = CwuStatus::kOutOfRange;
      return false;
    }
    const double reff = kin.effective_radius(kin.geometry().evaluate(theta));
    if (!(reff > 0.0)) {
      why = CwuStatus::kSingular;
      return false;
    }
    out = traj.sample(t).velocity.y() / reff;
    return true;
  }

  void run_rk4(const std::vector<double>& times) {
    double theta = 0.0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double t = times[k];
      if (k > 0) {
        const double t_prev = times[k - 1];
        const double span = t - t_prev;
        const auto n = static_cast<long>(std::max(1.0, std::ceil(span / settings.rk4_step - 1e-9)));
        const double h = span / static_cast<double>(n);
        CwuStatus why = CwuStatus::kCompleted;
        for (long i = 0; i < n; ++i) {
          const double ti = t_prev + static_cast<double>(i) * h;
          double k1 = 0.0, k2 = 0.0, k3 = 0.0, k4 = 0.0;
          if (!rate(ti, theta, k1, why) || !rate(ti + 0.5 * h, theta + 0.5 * h * k1, k2, why) ||
              !rate(ti + 0.5 * h, theta + 0.5 * h * k2, k3, why) ||
              !rate(ti + h, theta + h * k3, k4, why)) {
            stop(why, ti, theta);
            return;
          }
          theta += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
      }
      const WinchGeometry& g = kin.geometry();
      if (!(theta >= g.theta_min() - 1e-9 && theta <= g.theta_max() + 1e-9)) {
        stop(CwuStatus::kOutOfRange, t, theta);
        return;
      }
      CwuSample out;
      fill(out, t, traj.sample(t), g.evaluate(theta));
      if (!(kin.effective_radius(g.evaluate(theta)) > 0.0)) {
        stop(CwuStatus::kSingular, t, theta);
        return;
      }
      result.samples.push_back(out);
    }
  }

  // Time in [samples k, k+1] where theta crosses theta_b (known to lie between them).
  double crossing_time(std::size_t k, double theta_b) const {
    const CwuSample& a = result.samples[k];
    const CwuSample& b = result.samples[k + 1];
    double lo = a.t;
    double hi = b.t;
    const bool rising = b.theta > a.theta;
    if (settings.integrator == CwuIntegrator::kExactInversion) {
      // G(theta_b) is the load rise at the crossing: bisect the trajectory alone.
      const double rise_b = kin.load_rise(theta_b);
      const bool y_rising = b.y > a.y;
      while (hi - lo > kTimeTol) {
        const double mid = 0.5 * (lo + hi);
        const double rise = traj.sample(mid).position.y() - y0;
        if ((rise < rise_b) == y_rising) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      return 0.5 * (lo + hi);
    }
    while (hi - lo > kTimeTol) {
      const double mid = 0.5 * (lo + hi);
      if ((theta_at(mid, k) < theta_b) == rising) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return 0.5 * (lo + hi);
  }

  void summarise() {
    CwuSummary& sum = result.summary;
    const auto& samples = result.samples;
    if (samples.empty()) return;
    const CwuSample& first = samples.front();
    const CwuSample& last = samples.back();
    sum.theta_initial = first.theta;
    sum.theta_final = last.theta;
    sum.theta_total = last.theta - first.theta;
    sum.radius_initial = first.radius;
    sum.radius_final = last.radius;
    sum.l_w_initial = first.l_w;
    sum.l_w_final = last.l_w;

    std::size_t k_max = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      sum.torque_max = std::max(sum.torque_max, std::abs(samples[k].torque));
      if (std::abs(samples[k].theta_dot) > std::abs(samples[k_max].theta_dot)) k_max = k;
    }
    sum.theta_dot_max = std::abs(samples[k_max].theta_dot);
    sum.t_theta_dot_max = samples[k_max].t;
    refine_rate_max(k_max);

    // Phases and events from the boundary crossings between consecutive samples.
    const std::vector<WindingBoundary>& bounds = kin.boundaries();
    CwuPhase current{first.phase, first.t, first.t, first.theta, first.theta};
    for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
      const double ta = samples[k].theta;
      const double tb = samples[k + 1].theta;
      if (ta == tb || bounds.empty()) continue;
      const bool forward = tb > ta;
      // forward: ta < theta_b <= tb; backward: tb < theta_b <= ta
      const double lo = forward ? ta : tb;
      const double hi = forward ? tb : ta;
      auto first_b =
          std::upper_bound(bounds.begin(), bounds.end(), lo,
                           [](double v, const WindingBoundary& w) { return v < w.theta; });
      auto last_b =
          std::upper_bound(bounds.begin(), bounds.end(), hi,
                           [](double v, const WindingBoundary& w) { return v < w.theta; });
      std::vector<const WindingBoundary*> crossed;
      for (auto it = first_b; it != last_b; ++it) crossed.push_back(&*it);
      if (!forward) std::reverse(crossed.begin(), crossed.end());
      for (const WindingBoundary* w : crossed) {
        const double t_b = crossing_time(k, w->theta);
        current.t_end = t_b;
        current.theta_end = w->theta;
        sum.phases.push_back(current);
        current = CwuPhase{forward ? w->after : w->before, t_b, t_b, w->theta, w->theta};
        if (w->jump()) {
          sum.events.push_back({CwuEventKind::kJump, t_b, w->theta,
                                forward ? w->radius_before : w->radius_after,
                                forward ? w->radius_after : w->radius_before});
        }
        if (w->axial_reversal) {
          sum.events.push_back(
              {CwuEventKind::kAxialReversal, t_b, w->theta, w->radius_before, w->radius_after});
        }
      }
    }
    current.t_end = last.t;
    current.theta_end = last.theta;
    sum.phases.push_back(current);
  }

  // Golden-section search of |theta'| around sample k (the maximum often sits at a kink of y',
  // e.g. the end of a trapezoid's acceleration, between two samples).
  void refine_rate_max(std::size_t k) {
    const auto& samples = result.samples;
    if (samples.size() < 2) return;
    const std::size_t ka = k > 0 ? k - 1 : 0;
    const std::size_t kb = std::min(k + 1, samples.size() - 1);
    auto rate_at = [&](double t) {
      std::size_t i = ka;
      while (i + 1 < kb && samples[i + 1].t <= t) ++i;
      const double theta = theta_at(t, i);
      const WinchState s = kin.geometry().evaluate(
          std::clamp(theta, kin.geometry().theta_min(), kin.geometry().theta_max()));
      return std::abs(traj.sample(t).velocity.y() / kin.effective_radius(s));
    };
    double a = samples[ka].t;
    double b = samples[kb].t;
    const double invphi = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - invphi * (b - a);
    double d = a + invphi * (b - a);
    double fc = rate_at(c);
    double fd = rate_at(d);
    for (int it = 0; it < 80 && b - a > 1e-10; ++it) {
      if (fc > fd) {
        b = d;
        d = c;
        fd = fc;
        c = b - invphi * (b - a);
        fc = rate_at(c);
      } else {
        a = c;
        c = d;
        fc = fd;
        d = a + invphi * (b - a);
        fd = rate_at(d);
      }
    }
    const double t_best = 0.5 * (a + b);
    const double best = rate_at(t_best);
    if (best > result.summary.theta_dot_max) {
      result.summary.theta_dot_max = best;
      result.summary.t_theta_dot_max = t_best;
    }
  }
};

}  // namespace

CwuResult cwu_kinematics(const WinchGeometry& geometry, const Trajectory& trajectory,
                         const CwuSettings& settings) {
  if (!std::isfinite(settings.output_period) || !(settings.output_period > 0.0)) {
    fail("output_period must be a finite number > 0 [s], got " + num(settings.output_period));
  }
  if (!std::isfinite(settings.rk4_step) || !(settings.rk4_step > 0.0)) {
    fail("rk4_step must be a finite number > 0 [s], got " + num(settings.rk4_step));
  }
  if (!std::isfinite(settings.load_mass) || settings.load_mass < 0.0) {
    fail("load_mass must be a finite number >= 0 [kg], got " + num(settings.load_mass));
  }
  if (!std::isfinite(settings.gravity)) {
    fail("gravity must be finite [m/s^2], got " + num(settings.gravity));
  }
  const CwuKinematics kin(geometry, settings.form);
  Run run{kin, trajectory, settings, trajectory.sample(trajectory.start_time()).position.y(), {}};
  run.result.form = settings.form;
  const std::vector<double> times = run.output_times();
  run.result.samples.reserve(times.size());
  if (settings.integrator == CwuIntegrator::kExactInversion) {
    run.run_inversion(times);
  } else {
    run.run_rk4(times);
  }
  run.summarise();
  return std::move(run.result);
}

CwuCase cwusoft_seed_case() {
  constexpr double kSmallRadius = 0.0136;  // R_i0 [m] [S]
  constexpr double kLargeRadius = 0.014;   // R~_i0 [m] [S]
  constexpr double kRope = 0.0008;         // d = 2 eps [m] [I]
  constexpr double kA = 0.147;             // [m] [S]
  constexpr double kB = 0.045;             // [m] [S]
  constexpr double kMass = 0.064;          // [kg] [S]
  constexpr double kDuration = 8.2;        // [s] [S]
  constexpr double kVmax = 0.063;          // [m/s] [S]
  constexpr double kConEnd = 0.48;         // end of the first con phase [s] [S]
  constexpr int kStartLayer = 1;           // R = r1 + d/2 + d = 0.0148 m [S, I]
  constexpr int kLayers = 8;               // [A]: room to 20.4 mm
  Trajectory trajectory = Trajectory::trapezoid_line(Vec3(0.0, -0.815, 0.0), Vec3(0.0, -0.335, 0.0),
                                                     kVmax, TrapezoidTiming{0.0, kDuration});
  // In a con sector R, l_w and gamma are constant, so every form has theta = rise / R there: the
  // con sector ends (psi = pi) at t = 0.48 s when it starts at psi = pi - rise(0.48) / R.
  const double rise = trajectory.sample(kConEnd).position.y() -
                      trajectory.sample(trajectory.start_time()).position.y();
  const double r_con = kSmallRadius + 0.5 * kRope + kStartLayer * kRope;
  TwoCylinderWinch winch;
  winch.small_radius = kSmallRadius;
  winch.large_radius = kLargeRadius;
  winch.rope_diameter = kRope;
  winch.layers = kLayers;
  winch.initial_layer = kStartLayer;
  winch.initial_phase = std::numbers::pi - rise / r_con;
  PulleyPosition pulley;
  pulley.a = kA;
  pulley.b = kB;
  return CwuCase{WinchGeometry(winch, pulley), std::move(trajectory), kMass, 9.81};
}

}  // namespace cdpr
