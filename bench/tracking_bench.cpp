// The online generator's cost per control period (issue 14): one 3-axis update (three plans,
// each a bracketed root solve), and one whole Tracker tick (placement, generator, gimbal).
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "cdpr/tracking/online_trajectory.hpp"
#include "cdpr/tracking/tracker.hpp"

namespace {

using cdpr::Vec2;
using cdpr::Vec3;

// A player-like target: random velocity changes every ~0.5 s, some faster than v_max.
struct Targets {
  std::vector<Vec3> p, v;
  explicit Targets(int n) {
    std::mt19937_64 rng(3);
    const auto u = [&](double lo, double hi) {
      return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    };
    Vec3 pos(1.3, 1.0, -0.6), vel = Vec3::Zero();
    for (int k = 0; k < n; ++k) {
      if (k % 500 == 0) vel = Vec3(u(-0.7, 0.7), u(-0.7, 0.7), 0.0);
      pos += 1e-3 * vel;
      p.push_back(pos);
      v.push_back(vel);
    }
  }
};

void BM_TrackingGeneratorUpdate(benchmark::State& state) {
  const cdpr::MotionLimits limits{Vec3::Constant(0.5), Vec3::Constant(1.0), Vec3::Constant(5.0)};
  const Targets targets(20000);
  cdpr::OnlineTrajectory generator(limits, targets.p[0]);
  std::size_t k = 0;
  for (auto _ : state) {
    generator.update(targets.p[k], targets.v[k]);
    generator.advance(1e-3);
    benchmark::DoNotOptimize(generator.state());
    k = (k + 1) % targets.p.size();
  }
}
BENCHMARK(BM_TrackingGeneratorUpdate);

void BM_TrackingTrackerTick(benchmark::State& state) {
  cdpr::PlayerTrackSpec spec;
  spec.area = cdpr::FloorArea{Vec2(0.5, 0.85), Vec2(2.1, 1.85)};
  spec.start = Vec2(1.3, 1.3);
  spec.speed_min = 0.1;
  spec.speed_max = 0.6;
  spec.turn_min = 0.8;
  spec.turn_max = 2.5;
  spec.duration = 1e4;
  spec.seed = 7;
  const cdpr::ObjectTrack track = cdpr::player_track(spec);
  cdpr::TrackingSettings settings;
  settings.placement = {-0.6, Vec2(0.0, -0.35), Vec3(0.5, 0.5, -1.0), Vec3(2.1, 1.5, -0.5)};
  settings.limits = {Vec3::Constant(0.5), Vec3::Constant(1.0), Vec3::Constant(5.0)};
  settings.gimbal = {3.0, 20.0, 200.0};
  settings.floor_z = -1.5;
  settings.period = 1e-3;
  std::optional<cdpr::Tracker> tracker(std::in_place, track, settings);
  double t = 0.0;
  for (auto _ : state) {
    tracker->control_tick(t);
    benchmark::DoNotOptimize(tracker->sample(t));
    t += 1e-3;
    if (t > 9990.0) {  // the track's end: start again (untimed)
      state.PauseTiming();
      tracker.emplace(track, settings);
      t = 0.0;
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_TrackingTrackerTick);

}  // namespace
