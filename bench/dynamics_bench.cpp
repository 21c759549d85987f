// Benchmarks of the dynamics: one right-hand side, and the seed's whole comparison case.
#include <array>
#include <vector>

#include <benchmark/benchmark.h>

#include "cdpr/dynamics/cable_plant.hpp"
#include "cdpr/dynamics/dynamics.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/sim/robot_simulation.hpp"
#include "cdpr/sim/simulator.hpp"

namespace {

// One forward_dynamics() call: the integrator's right-hand side (target <= 200 ns).
void BM_ForwardDynamics(benchmark::State& state) {
  const cdpr::io::Scenario scenario = cdpr::io::load_scenario("cpr-a");
  const cdpr::RobotModel& model = *scenario.model;
  std::array<cdpr::DynamicsState, 64> states;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const cdpr::TrajectorySample s = scenario.trajectory.sample(0.04 * static_cast<double>(k));
    states[k] = {s.position, s.velocity, cdpr::Vec3::Zero()};
  }
  const cdpr::Vec3 u(3.0, -2.0, 8.0);
  cdpr::DynamicsOutput out;
  std::size_t k = 0;
  for (auto _ : state) {
    cdpr::forward_dynamics(model, scenario.drives, scenario.settings.mapping, states[k], u,
                           cdpr::Vec3(0.0, 50.0, 0.0), out);
    benchmark::DoNotOptimize(out.acceleration);
    k = (k + 1) % states.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardDynamics);

// The whole built-in paper case (scenario NAME, 3.5 s at 1 kHz control): wall time per run
// and the real-time factor (target >= 300x).
void BM_PaperCase(benchmark::State& state, const char* name) {
  const cdpr::io::Scenario scenario = cdpr::io::load_scenario(name);
  double simulated = 0.0;
  for (auto _ : state) {
    const cdpr::SimulationResult r =
        cdpr::simulate(*scenario.model, scenario.drives, scenario.trajectory, scenario.disturbance,
                       scenario.settings);
    simulated = r.samples.back().t - r.samples.front().t;
    benchmark::DoNotOptimize(r.samples.back().position);
  }
  state.counters["realtime_factor"] = benchmark::Counter(
      simulated * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_PaperCase, cpr_a, "cpr-a")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperCase, cpr_d, "cpr-d")->Unit(benchmark::kMillisecond);

// The same case on the general plant (simulate_robot on CableRobot, as any robot runs): what the
// 3-DOF point-mass core saves. Started at rest at the reference, as the general loop starts;
// samples discarded (the 3-DOF case above keeps them).
void BM_PaperCaseGeneralLoop(benchmark::State& state, const char* name) {
  const cdpr::io::Scenario sc = cdpr::io::load_scenario(name);
  const cdpr::CableRobot robot = cdpr::io::load_cable_robot(sc.model->name());
  const cdpr::CablePlant plant = cdpr::make_cable_plant(
      robot, std::vector<cdpr::DriveTrain>(sc.drives.begin(), sc.drives.end()));
  cdpr::RobotSimulationSettings s;
  s.controller.kp = sc.settings.controller.kp;
  s.controller.kv = sc.settings.controller.kv;
  s.controller.feedforward = sc.settings.controller.feedforward;
  s.controller.period = sc.settings.controller.period;
  s.integrator = sc.settings.integrator;
  s.duration = sc.settings.duration;
  s.output_period = sc.settings.output_period;
  struct Discard final : cdpr::RobotSampleSink {
    void write(const cdpr::RobotSample&) override {}
  } discard;
  for (auto _ : state) {
    const cdpr::RobotSimulationResult r =
        cdpr::simulate_robot(robot, plant, sc.trajectory, sc.disturbance, s, discard);
    benchmark::DoNotOptimize(r.position_error_max.value);
  }
  state.counters["realtime_factor"] = benchmark::Counter(
      s.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_PaperCaseGeneralLoop, cpr_a, "cpr-a")->Unit(benchmark::kMillisecond);

}  // namespace
