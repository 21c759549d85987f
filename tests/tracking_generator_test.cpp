// The online generator (include/cdpr/tracking/online_trajectory.hpp): limits on seeded random
// object tracks, continuity across replans, rest-to-rest optimality, reach-and-hold, lag.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "cdpr/error.hpp"
#include "cdpr/tracking/online_trajectory.hpp"
#include "cdpr/trajectory/trajectory.hpp"

namespace cdpr {
namespace {

// Uniform in [lo, hi) from the bits of mt19937_64 (fully specified by the standard, unlike
// std::uniform_real_distribution): the same cases on every platform.
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// The largest |v|, |a|, |jerk| of a plan over [0, T], exact: per phase its ends and, for v, the
// interior extremum where a = 0.
struct Peaks {
  double v{0.0}, a{0.0}, j{0.0};
};
Peaks peaks_over(const AxisProfile& profile, double T) {
  Peaks out;
  double t = 0.0;
  const auto note = [&](double tau) {
    const AxisState s = profile.at(tau);
    out.v = std::max(out.v, std::abs(s.v));
    out.a = std::max(out.a, std::abs(s.a));
  };
  note(0.0);
  for (int k = 0; k < profile.num_phases() && t < T; ++k) {
    const double end = std::min(T, t + profile.phase_duration(k));
    const double j = profile.phase_jerk(k);
    out.j = std::max(out.j, std::abs(j));
    const AxisState s = profile.at(t);
    if (j != 0.0) {
      const double t_star = t - s.a / j;  // a(t*) = 0: the velocity's extremum
      if (t_star > t && t_star < end) note(t_star);
    }
    note(end);
    t = end;
  }
  note(T);
  return out;
}

// A random object track per axis: constant-velocity legs of random length, speeds up to 1.6
// v_max (so some legs outrun the carrier), position jumps at some leg changes (a target that is
// re-chosen, e.g. clipped at the workspace edge).
struct RandomTarget {
  double p{0.0}, v{0.0}, t_next{0.0};
  void step(std::mt19937_64& rng, double t, double dt, double v_max) {
    if (t >= t_next) {
      v = uniform(rng, -1.6, 1.6) * v_max;
      if (uniform(rng, 0.0, 1.0) < 0.15) p += uniform(rng, -2.0, 2.0);
      t_next = t + uniform(rng, 0.05, 1.0);
    }
    p += v * dt;
  }
};

TEST(OnlineTrajectory, NeverExceedsItsLimitsOnRandomTracks) {
  constexpr int kTracks = 3000;
  constexpr double kRel = 1e-9;
  long plans = 0;
  double worst_jump = 0.0, worst_miss = 0.0;
  for (int c = 0; c < kTracks; ++c) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(c) + 1);
    const AxisLimits limits{uniform(rng, 0.05, 3.0), uniform(rng, 0.1, 10.0),
                            uniform(rng, 0.5, 200.0)};
    const double period = uniform(rng, 2e-4, 5e-3);
    const int ticks = static_cast<int>(1.5 / period);
    AxisState state{uniform(rng, -1.0, 1.0), 0.0, 0.0};
    RandomTarget target;
    target.p = uniform(rng, -2.0, 2.0);
    for (int k = 0; k < ticks; ++k) {
      target.step(rng, k * period, period, limits.v_max);
      const AxisProfile profile = plan_axis(state, target.p, target.v, limits);
      ++plans;
      // continuity: the new plan starts where the reference is
      const AxisState s0 = profile.at(0.0);
      worst_jump = std::max({worst_jump, std::abs(s0.p - state.p), std::abs(s0.v - state.v),
                             std::abs(s0.a - state.a)});
      // every plan ends on the (clamped) target's constant-velocity path, at rest relative to it
      const double T = profile.duration();
      const AxisState end = profile.at(T);
      const double vt = profile.target_velocity();
      worst_miss = std::max({worst_miss, std::abs(end.p - (target.p + vt * T)) / (1.0 + T),
                             std::abs(end.v - vt), std::abs(end.a)});
      const Peaks pk = peaks_over(profile, period);
      ASSERT_LE(pk.v, limits.v_max * (1 + kRel)) << "track " << c << " tick " << k;
      ASSERT_LE(pk.a, limits.a_max * (1 + kRel)) << "track " << c << " tick " << k;
      ASSERT_LE(pk.j, limits.j_max * (1 + kRel)) << "track " << c << " tick " << k;
      state = profile.at(period);
      ASSERT_TRUE(std::isfinite(state.p) && std::isfinite(state.v) && std::isfinite(state.a));
    }
  }
  EXPECT_GT(plans, 1'000'000);
  EXPECT_LT(worst_jump, 1e-12);  // p, v, a continuous across every replan (to rounding)
  EXPECT_LT(worst_miss, 1e-9);   // and each plan reaches its target
}

// Rest to rest over a long line the plan is the 7-phase S-curve of the offline generator, whose
// duration is L / v + v / a + a / j (Trajectory::scurve_line): the time-optimal profile.
TEST(OnlineTrajectory, RestToRestIsTheTimeOptimalSCurve) {
  const AxisLimits limits{0.5, 1.2, 6.0};
  for (const double L : {3.0, -2.0, 0.05, 0.3}) {
    const AxisProfile profile = plan_axis(AxisState{1.0, 0.0, 0.0}, 1.0 + L, 0.0, limits);
    const Trajectory offline = Trajectory::scurve_line(Vec3(1.0, 0, 0), Vec3(1.0 + L, 0, 0),
                                                       limits.v_max, limits.a_max, limits.j_max);
    EXPECT_NEAR(profile.duration(), offline.duration(), 1e-9) << "L = " << L;
    const AxisState end = profile.at(profile.duration());
    EXPECT_NEAR(end.p, 1.0 + L, 1e-12);
    EXPECT_NEAR(end.v, 0.0, 1e-12);
    EXPECT_NEAR(end.a, 0.0, 1e-12);
    for (const double f : {0.1, 0.37, 0.5, 0.81}) {
      const double t = f * profile.duration();
      EXPECT_NEAR(profile.at(t).p, offline.sample(t).position.x(), 1e-9) << "L = " << L;
    }
  }
  EXPECT_NEAR(plan_axis({}, 3.0, 0.0, limits).duration(), 3.0 / 0.5 + 0.5 / 1.2 + 1.2 / 6.0, 1e-9);
}

// Replanning every tick must not change a plan that is being followed (Bellman's principle):
// the online reference towards a fixed target equals the single plan made at the start.
TEST(OnlineTrajectory, ReplanningFollowsTheFirstPlan) {
  const AxisLimits limits{0.8, 2.0, 15.0};
  const AxisState start{0.2, -0.3, 0.9};
  const AxisProfile first = plan_axis(start, 1.7, 0.25, limits);
  AxisState state = start;
  const double period = 1e-3;
  double worst = 0.0;
  for (int k = 1; k <= 5000; ++k) {
    const double target = 1.7 + 0.25 * (k - 1) * period;
    state = plan_axis(state, target, 0.25, limits).at(period);
    worst = std::max(worst, std::abs(state.p - first.at(k * period).p));
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(OnlineTrajectory, ReachesAndHoldsAStationaryTarget) {
  const MotionLimits limits{Vec3(0.5, 0.4, 0.3), Vec3(1.0, 1.0, 0.8), Vec3(5.0, 5.0, 4.0)};
  OnlineTrajectory generator(limits, Vec3(0.3, 0.4, -0.5));
  const Vec3 target(1.9, 1.2, -0.9);
  const double period = 1e-3;
  double reached = -1.0;
  for (int k = 0; k < 10000; ++k) {
    generator.update(target, Vec3::Zero());
    generator.advance(period);
    const auto& s = generator.state();
    const Vec3 p(s[0].p, s[1].p, s[2].p);
    const Vec3 v(s[0].v, s[1].v, s[2].v), a(s[0].a, s[1].a, s[2].a);
    const bool there = (p - target).norm() < 1e-9 && v.norm() < 1e-9 && a.norm() < 1e-9;
    if (reached < 0 && there) reached = (k + 1) * period;
    if (reached >= 0) ASSERT_TRUE(there) << "left the target at t = " << (k + 1) * period;
  }
  // the slowest axis (x: 1.6 m) decides: L / v + v / a + a / j
  EXPECT_GT(reached, 0.0);
  EXPECT_LT(reached, 1.6 / 0.5 + 0.5 / 1.0 + 1.0 / 5.0 + 2 * period);
}

// A target faster than v_max: the reference runs at v_max, the lag grows by the speed
// difference while the target outruns it, and shrinks to zero once the target stops.
TEST(OnlineTrajectory, AFasterTargetGivesABoundedLag) {
  const AxisLimits limits{0.5, 1.0, 5.0};
  const double period = 1e-3, v_target = 0.8, burst = 2.0;
  AxisState state{};
  double target = 0.0, lag_max = 0.0, v_peak = 0.0;
  for (int k = 0; k < 8000; ++k) {
    const double t = k * period;
    const double v = t < burst ? v_target : 0.0;
    state = plan_axis(state, target, v, limits).at(period);
    target += v * period;
    lag_max = std::max(lag_max, std::abs(target - state.p));
    v_peak = std::max(v_peak, std::abs(state.v));
  }
  EXPECT_LE(v_peak, limits.v_max * (1 + 1e-9));
  // bound: the speed deficit over the burst plus the start-up from rest
  // (v / a + a / j of the acceleration phase at most, travelled at v_target)
  const double bound = (v_target - limits.v_max) * burst + v_target * (0.5 / 1.0 + 1.0 / 5.0);
  EXPECT_GT(lag_max, (v_target - limits.v_max) * burst);
  EXPECT_LT(lag_max, bound);
  EXPECT_LT(std::abs(target - state.p), 1e-9);  // caught up and holding
}

TEST(OnlineTrajectory, RefusesBadLimits) {
  const MotionLimits good{Vec3::Constant(1.0), Vec3::Constant(1.0), Vec3::Constant(1.0)};
  MotionLimits bad = good;
  bad.j_max.y() = 0.0;
  EXPECT_THROW(OnlineTrajectory(bad, Vec3::Zero()), InvalidArgument);
  bad = good;
  bad.v_max.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(OnlineTrajectory(bad, Vec3::Zero()), InvalidArgument);
  EXPECT_THROW(OnlineTrajectory(good, Vec3(std::nan(""), 0, 0)), InvalidArgument);
}

}  // namespace
}  // namespace cdpr
