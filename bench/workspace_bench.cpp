// Google Benchmark of the workspace grid's static criterion (issue 12: >= 1e6 points/s on one
// core for a 3-winch model): one point classified (kinematic, closure, exact tension
// distribution) per iteration, items/s = points/s, on one thread; and whole grids on one thread.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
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

// One wrench-feasible point classified per iteration, all criteria (only those points reach the
// actuator criterion): items/s = points/s.
void classify_feasible_points(benchmark::State& state, const WrenchWorkspaceEvaluator& ev,
                              const Box& box) {
  std::vector<Vec3> points;
  for (const Vec3& p : box_points(box, 4096)) {
    if (ev.classify(p).wrench_feasible) points.push_back(p);
  }
  std::size_t k = 0;
  int feasible = 0;
  for (auto _ : state) {
    const WrenchWorkspacePoint p = ev.classify(points[k++ % points.size()]);
    feasible += p.actuator_feasible ? 1 : 0;
    benchmark::DoNotOptimize(feasible);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

// The actuator criterion at one point (cpr-a on the maxon RE 65 + GP 81 A drives of the
// cpr-a-maxon scenario): the plant's inverse dynamics at the hold and at 78 moving instants (26
// grid directions x start / accelerate / brake) under range(0) wrench-box vertices (1: gravity
// only, 2: the scenario's +-110 N along y), i.e. 79 or 158 instants per item; the static
// criterion first, as the grid evaluates it. Items/s = points/s.
void BM_WorkspaceActuatorPoint_cpr_a_maxon(benchmark::State& state) {
  const io::Scenario sc = io::load_scenario("cpr-a-maxon");
  const io::AnyModel any = io::parse_any_model(sc.model_text, "cpr-a");
  WrenchWorkspaceOptions o;
  if (state.range(0) == 2) o.wrench_half_widths(1) = 110.0;
  o.actuators = WrenchWorkspaceOptions::Actuators{&*sc.model, sc.drives, {}, {}};
  o.actuators->task.speed = 0.417;
  o.actuators->task.acceleration = 0.77;
  classify_feasible_points(state, WrenchWorkspaceEvaluator(any.robot, o), any.robot.box());
}
BENCHMARK(BM_WorkspaceActuatorPoint_cpr_a_maxon)->Arg(1)->Arg(2);

// The general plant's actuator criterion (any robot): IPAnema 1 on the drives of its scenario
// (maxon RE 65 + GP 81 A, 2:1 belt), the scenario's task (0.25 m/s, 0.5 m/s^2) and its gust
// (+-20 N along y, 2 vertices): 79 instants per vertex, each one plant_inverse_dynamics() with
// the exact tension distribution of the 8 cables.
WrenchWorkspaceOptions ipanema1_actuator_options(const io::Scenario& sc) {
  WrenchWorkspaceOptions o;
  o.wrench_half_widths(1) = 20.0;
  o.actuators = WrenchWorkspaceOptions::Actuators{};
  o.actuators->robot_drives = sc.robot_drives;
  o.actuators->task.speed = 0.25;
  o.actuators->task.acceleration = 0.5;
  return o;
}

// One wrench-feasible point per iteration.
void BM_WorkspaceActuatorPoint_ipanema1(benchmark::State& state) {
  const io::Scenario sc = io::load_scenario("ipanema1");
  const io::AnyModel any = io::parse_any_model(sc.model_text, "ipanema1");
  classify_feasible_points(
      state, WrenchWorkspaceEvaluator(any.robot, ipanema1_actuator_options(sc)), any.robot.box());
}
BENCHMARK(BM_WorkspaceActuatorPoint_ipanema1);

// A whole 21^3 grid of IPAnema 1 with the actuator criterion on one thread (every grid point,
// the 56 % that are wrench-feasible reaching the actuator check). Items/s = grid points/s.
void BM_WorkspaceActuatorGrid_ipanema1(benchmark::State& state) {
  const io::Scenario sc = io::load_scenario("ipanema1");
  const io::AnyModel any = io::parse_any_model(sc.model_text, "ipanema1");
  WrenchWorkspaceOptions o = ipanema1_actuator_options(sc);
  o.resolution = 21;
  o.threads = 1;
  for (auto _ : state) {
    const WrenchWorkspaceResult r = evaluate_wrench_workspace(any.robot, o);
    benchmark::DoNotOptimize(r.actuator.points);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 21 * 21 * 21);
}
BENCHMARK(BM_WorkspaceActuatorGrid_ipanema1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace cdpr
