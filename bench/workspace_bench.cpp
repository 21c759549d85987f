// Google Benchmark of the workspace grid's static criterion (issue 12: >= 1e6 points/s on one
// core for a 3-winch model): one point classified (kinematic, closure, exact tension
// distribution) per iteration, items/s = points/s, on one thread; and whole grids on one thread.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "cdpr/io/model_io.hpp"
#include "cdpr/statics/wrench_workspace.hpp"

namespace cdpr {
namespace {

// Points spread over the frame box (a fixed pseudo-random walk, the same every run).
std::vector<Vec3> box_points(const Box& b, int n) {
  std::vector<Vec3> points;
  for (int k = 0; k < n; ++k) {
    const double t = 0.37 * k;
    points.emplace_back(b.d * (0.5 + 0.49 * std::sin(t)), b.s * (0.5 + 0.49 * std::cos(1.3 * t)),
                        -b.v * (0.5 + 0.49 * std::sin(0.7 * t)));
  }
  return points;
}

// range(0): 0 gravity only, 1 a wrench box (64 vertices for a rigid body, 8 for a point mass)
void classify_points(benchmark::State& state, const std::string& model) {
  const CableRobot robot = io::load_cable_robot(model);
  WrenchWorkspaceOptions o;
  if (state.range(0) == 1) {
    o.wrench_half_widths << 10.0, 10.0, 10.0, 0.0, 0.0, 0.0;
    if (robot.is_rigid_body()) o.wrench_half_widths.tail<3>().setConstant(1.0);
  }
  const WrenchWorkspaceEvaluator ev(robot, o);
  const std::vector<Vec3> points = box_points(robot.box(), 1024);
  std::size_t k = 0;
  int feasible = 0;
  for (auto _ : state) {
    const WrenchWorkspacePoint p = ev.classify(points[k++ & 1023]);
    feasible += p.wrench_feasible ? 1 : 0;
    benchmark::DoNotOptimize(feasible);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_WorkspacePoint_rscpr(benchmark::State& state) { classify_points(state, "rscpr"); }
void BM_WorkspacePoint_cpr_a(benchmark::State& state) { classify_points(state, "cpr-a"); }
void BM_WorkspacePoint_ipanema1(benchmark::State& state) { classify_points(state, "ipanema1"); }
BENCHMARK(BM_WorkspacePoint_rscpr)->Arg(0)->Arg(1);
BENCHMARK(BM_WorkspacePoint_cpr_a)->Arg(0)->Arg(1);
BENCHMARK(BM_WorkspacePoint_ipanema1)->Arg(0)->Arg(1);

// A whole 31^3 grid on one thread: the classification plus the summary and the inscribed box.
void grid(benchmark::State& state, const std::string& model) {
  const CableRobot robot = io::load_cable_robot(model);
  WrenchWorkspaceOptions o;
  o.resolution = 31;
  o.threads = 1;
  for (auto _ : state) {
    const WrenchWorkspaceResult r = evaluate_wrench_workspace(robot, o);
    benchmark::DoNotOptimize(r.wrench_feasible.points);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 31 * 31 * 31);
}
void BM_WorkspaceGrid_rscpr(benchmark::State& state) { grid(state, "rscpr"); }
void BM_WorkspaceGrid_ipanema1(benchmark::State& state) { grid(state, "ipanema1"); }
BENCHMARK(BM_WorkspaceGrid_rscpr)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WorkspaceGrid_ipanema1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cdpr
