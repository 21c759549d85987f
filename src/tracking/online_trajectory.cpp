// Online jerk-limited profiles (docs/tracking.md sec. 2).
//
// Each axis is planned in the frame that moves with the target at its constant velocity v_t,
// e = p - (p_t + v_t tau), so the task is "reach e = e' = e'' = 0", a triple integrator steered to
// rest. The limits become |e' + v_t| <= v_max, |e''| <= a_max, |e'''| <= j_max. The time-optimal
// controls of this problem are bang-bang in jerk with arcs on the acceleration and velocity
// limits (Pontryagin; the profile classes of Kröger 2010, ch. 4, and of Berscheid & Kröger 2021,
// sec. III for a target with zero acceleration). Two families cover them:
//
//   A: change the velocity to a peak vp at zero acceleration, cruise at vp, change it to 0:
//      (+j, [+a_max], -j), [cruise], (-j, [-a_max], +j): the classic 7-phase S-curve, one free
//      parameter vp (or the cruise time once vp reaches the velocity limit);
//   B: a decelerating axis that would stop short: +j for t1 (the deceleration eases, staying
//      negative), then the fastest stop: (+j), (-j, [-a_max], +j), one free parameter t1.
//
// The direction is set by where the fastest stop (the "brake") ends. The free parameter solves
// "end at e = 0", a scalar equation continuous in it, by Alefeld-Potra-Shi's TOMS 748 bracketing
// method (Boost.Math).
#include "cdpr/tracking/online_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <boost/math/tools/toms748_solve.hpp>

#include "cdpr/error.hpp"

namespace cdpr {
namespace {

// One phase of constant jerk j for t seconds (exact for a cubic).
inline void integrate(AxisState& s, double j, double t) noexcept {
  s.p += t * (s.v + t * (0.5 * s.a + t * j / 6.0));
  s.v += t * (s.a + 0.5 * t * j);
  s.a += j * t;
}

// A run of at most kMaxPhases phases under construction.
struct Phases {
  std::array<double, AxisProfile::kMaxPhases> t{};
  std::array<double, AxisProfile::kMaxPhases> j{};
  int n{0};
  void add(double jerk, double duration) noexcept {
    if (!(duration > 0.0)) return;
    t[static_cast<std::size_t>(n)] = duration;
    j[static_cast<std::size_t>(n)] = jerk;
    ++n;
  }
  [[nodiscard]] AxisState run(AxisState s) const noexcept {
    for (int k = 0; k < n; ++k) {
      integrate(s, j[static_cast<std::size_t>(k)], t[static_cast<std::size_t>(k)]);
    }
    return s;
  }
};

// The time-optimal change from (v0, a0) to (vt, 0) under |a| <= A, |j| <= J: jerk s J until the
// acceleration peaks at s ap, a hold at s A if ap reaches A, jerk -s J back to zero. s is +1 when
// vt lies above v0 + a0 |a0| / (2 J), the velocity where a0 alone, brought to zero at once,
// would end; the peak follows from dv = (2 ap^2 - a0^2) / (2 J) (Kröger 2010, sec. 4.3).
void velocity_change(double v0, double a0, double vt, double A, double J, Phases& out) noexcept {
  const double natural = v0 + a0 * std::abs(a0) / (2.0 * J);
  const double s = vt >= natural ? 1.0 : -1.0;
  const double a = s * a0;
  const double dv = s * (vt - v0);
  const double peak_sq = J * dv + 0.5 * a * a;
  double peak = 0.0;
  double hold = 0.0;
  if (peak_sq > A * A) {
    peak = A;
    hold = std::max(0.0, (dv - (2.0 * A * A - a * a) / (2.0 * J)) / A);
  } else {
    peak = std::sqrt(std::max(0.0, peak_sq));
  }
  out.add(s * J, std::max(0.0, (peak - a) / J));
  out.add(0.0, hold);
  out.add(-s * J, peak / J);
}

// Family A from the normalised state s0 (moving towards +e): the end position for peak vp
// with cruise time tc, and the phases.
Phases family_a(const AxisState& s0, double vp, double cruise, double A, double J) noexcept {
  Phases ph;
  velocity_change(s0.v, s0.a, vp, A, J, ph);
  ph.add(0.0, cruise);
  velocity_change(vp, 0.0, 0.0, A, J, ph);
  return ph;
}

// Family B: +J for t1 (a0 < 0 rises towards 0), then the fastest stop.
Phases family_b(const AxisState& s0, double t1, double A, double J) noexcept {
  Phases ph;
  ph.add(J, t1);
  AxisState s1 = s0;
  integrate(s1, J, t1);
  velocity_change(s1.v, s1.a, 0.0, A, J, ph);
  return ph;
}

// Boost.Math reports a bad bracket by its policy: never throw here (the bracket is checked).
using kNoThrow = boost::math::policies::policy<
    boost::math::policies::domain_error<boost::math::policies::ignore_error>,
    boost::math::policies::evaluation_error<boost::math::policies::ignore_error>>;

// The root of f on [lo, hi] with f(lo) <= 0 <= f(hi) (f continuous): TOMS 748 to near full
// precision. Where rounding leaves the bracket without a sign change, the nearer end.
template <typename F>
double solve(F&& f, double lo, double hi) noexcept {
  if (!(lo < hi)) return lo;
  const double flo = f(lo), fhi = f(hi);
  if (flo >= 0.0) return lo;
  if (fhi <= 0.0) return hi;
  std::uintmax_t iterations = 64;
  const auto bracket = boost::math::tools::toms748_solve(
      f, lo, hi, flo, fhi,
      boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 2),
      iterations, kNoThrow{});
  return 0.5 * (bracket.first + bracket.second);
}

}  // namespace

AxisState AxisProfile::at(double tau) const noexcept {
  AxisState e = start_;
  // before the start (a central difference at a tick): the first phase's polynomial backwards
  if (tau < 0.0) integrate(e, phases_ > 0 ? jerk_[0] : 0.0, tau);
  double left = std::max(0.0, tau);
  for (int k = 0; k < phases_ && left > 0.0; ++k) {
    const double dt = std::min(left, duration_[static_cast<std::size_t>(k)]);
    integrate(e, jerk_[static_cast<std::size_t>(k)], dt);
    left -= dt;
  }
  if (left > 0.0) integrate(e, 0.0, left);
  return AxisState{target_p_ + target_v_ * tau + e.p, target_v_ + e.v, e.a};
}

double AxisProfile::duration() const noexcept {
  double total = 0.0;
  for (int k = 0; k < phases_; ++k) total += duration_[static_cast<std::size_t>(k)];
  return total;
}

double AxisProfile::jerk_at(double tau) const noexcept {
  double end = 0.0;
  for (int k = 0; k < phases_; ++k) {
    end += duration_[static_cast<std::size_t>(k)];
    if (tau < end) return jerk_[static_cast<std::size_t>(k)];
  }
  return 0.0;
}

AxisProfile plan_axis(const AxisState& current, double target_p, double target_v,
                      const AxisLimits& limits) noexcept {
  const double V = limits.v_max, A = limits.a_max, J = limits.j_max;
  AxisProfile profile;
  const double vt = std::clamp(target_v, -kMaxTargetSpeedRatio * V, kMaxTargetSpeedRatio * V);
  profile.target_p_ = target_p;
  profile.target_v_ = vt;
  // e, e', e''; an acceleration past the limit by rounding is taken at the limit
  AxisState e{current.p - target_p, current.v - vt, std::clamp(current.a, -A, A)};
  profile.start_ = e;

  Phases brake;
  velocity_change(e.v, e.a, 0.0, A, J, brake);
  const double stop = brake.run(e).p;
  Phases plan = brake;
  if (stop != 0.0) {
    // normalise so that the brake stops short of the target on the negative side: move towards +e
    const double sign = stop < 0.0 ? 1.0 : -1.0;
    const AxisState s0{sign * e.p, sign * e.v, sign * e.a};
    // the highest cruise speed in e: v_max - v_t (normalised)
    const double top = V - sign * vt;
    const double natural = s0.v + s0.a * std::abs(s0.a) / (2.0 * J);
    const double low = std::max(natural, 0.0);
    const auto end_a = [&](double vp) { return family_a(s0, vp, 0.0, A, J).run(s0).p; };
    if (end_a(low) > 0.0) {
      // the axis decelerates and would stop short, yet passing through a = 0 goes too far:
      // ease the deceleration first (family B; s0.a < 0 here)
      const double t_end = -s0.a / J;
      const double t1 =
          solve([&](double t) { return family_b(s0, t, A, J).run(s0).p; }, 0.0, t_end);
      plan = family_b(s0, t1, A, J);
    } else if (const double reach = end_a(top); reach <= 0.0) {
      plan = family_a(s0, top, -reach / top, A, J);  // cruise at the velocity limit
    } else {
      plan = family_a(s0, solve(end_a, low, top), 0.0, A, J);
    }
    for (int k = 0; k < plan.n; ++k) plan.j[static_cast<std::size_t>(k)] *= sign;
  }
  profile.phases_ = plan.n;
  profile.duration_ = plan.t;
  profile.jerk_ = plan.j;
  return profile;
}

OnlineTrajectory::OnlineTrajectory(const MotionLimits& limits, const Vec3& start)
    : limits_(limits) {
  for (int k = 0; k < 3; ++k) {
    const AxisLimits l = limits.axis(k);
    for (const double x : {l.v_max, l.a_max, l.j_max}) {
      if (!(std::isfinite(x) && x > 0.0)) {
        throw InvalidArgument("motion limits of axis " + std::string(1, "xyz"[k]) +
                              " must be finite and > 0 (v_max, a_max, j_max), got " +
                              std::to_string(x));
      }
    }
  }
  if (!start.allFinite()) throw InvalidArgument("online trajectory start must be finite");
  for (int k = 0; k < 3; ++k) {
    state_[static_cast<std::size_t>(k)] = AxisState{start(k), 0.0, 0.0};
    profiles_[static_cast<std::size_t>(k)] =
        plan_axis(state_[static_cast<std::size_t>(k)], start(k), 0.0, limits.axis(k));
  }
}

void OnlineTrajectory::update(const Vec3& target_p, const Vec3& target_v) noexcept {
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    profiles_[i] = plan_axis(state_[i], target_p(k), target_v(k), limits_.axis(k));
  }
}

std::array<AxisState, 3> OnlineTrajectory::sample(double tau) const noexcept {
  return {profiles_[0].at(tau), profiles_[1].at(tau), profiles_[2].at(tau)};
}

void OnlineTrajectory::advance(double tau) noexcept { state_ = sample(tau); }

}  // namespace cdpr
