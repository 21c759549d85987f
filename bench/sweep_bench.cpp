// Sweep throughput on the paper case (cpr-a, 3.5 s at 0.5 ms RK4): runs per second of a whole
// `cdprsim sweep` (variants, loaders, runs, journal, table, index) on 1 and 2 threads, the run
// alone, and the per-run overhead of the sweep (make the variant's texts and load them).
// BM_SweepBase: runs per second of a sweep on each of the other bases (CWU scenario, choose
// task, workspace grid) on 1 thread. docs/validation.md sec. 15 quotes the figures.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "cdpr/io/actuator_choice.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/io/scenario_run.hpp"
#include "cdpr/io/sweep.hpp"

namespace {

namespace fs = std::filesystem;

// carrier mass x kp: 4 x 8 = 32 runs of the paper case; with 8 runs the last run's imbalance
// between two threads (up to half a run of 35 ms) and the study's fixed costs held the ratio
// of 1 to 2 threads at 1.6x, with 32 it shows how the runs themselves scale
constexpr const char* kStudy =
    "schema_version: 1\n"
    "name: bench-mass-kp\n"
    "base: cpr-a\n"
    "parameters:\n"
    "  model.carrier.mass: [18.0, 19.0, 21.0, 22.0]\n"
    "  controller.kp: {range: [300, 500], count: 8}\n"
    "metrics: [carrier_error_max, tension_min, voltage_max]\n";

void BM_SweepPaperCase(benchmark::State& state) {
  const cdpr::io::Study study = cdpr::io::parse_study(kStudy, "bench-study.yaml", "");
  const fs::path dir =
      fs::temp_directory_path() / ("cdpr-bench-sweep-" + std::to_string(::getpid()));
  cdpr::io::SweepOptions options;
  options.out_dir = dir.string();
  options.jobs = static_cast<int>(state.range(0));
  for (auto _ : state) {
    fs::remove_all(dir);
    benchmark::DoNotOptimize(cdpr::io::run_sweep(study, options));
  }
  fs::remove_all(dir);
  const auto runs = static_cast<double>(state.iterations() * study.runs());
  state.counters["runs_per_s"] = benchmark::Counter(runs, benchmark::Counter::kIsRate);
}
// process CPU time (all threads): with other jobs on the cores the wall-clock ratio alone does
// not show whether the runs scale; the CPU a run costs on 1 and 2 threads does
BENCHMARK(BM_SweepPaperCase)
    ->Arg(1)
    ->Arg(2)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// One paper-case run as a sweep makes it, without the sweep around it.
void BM_PaperCaseRun(benchmark::State& state) {
  const cdpr::io::Scenario scenario = cdpr::io::load_scenario("cpr-a");
  for (auto _ : state) {
    benchmark::DoNotOptimize(cdpr::io::run_scenario(scenario, {}));
  }
}
BENCHMARK(BM_PaperCaseRun)->UseRealTime()->Unit(benchmark::kMillisecond);

// The sweep's own work a run: the variant's scenario and model texts and their strict load
// (the loader's pretension choice and settings checks included).
void BM_SweepVariantLoad(benchmark::State& state) {
  const cdpr::io::Study study = cdpr::io::parse_study(kStudy, "bench-study.yaml", "");
  long run = 0;
  for (auto _ : state) {
    const cdpr::io::Variant v = cdpr::io::make_variant(study, run);
    benchmark::DoNotOptimize(cdpr::io::parse_scenario(
        v.scenario_text, "variant", "", cdpr::io::ModelText{v.model_text, "variant model"}));
    run = (run + 1) % study.runs();
  }
}
BENCHMARK(BM_SweepVariantLoad)->Unit(benchmark::kMicrosecond);

// The variant's texts alone: the base's YAML trees with the run's values, emitted.
void BM_SweepVariantTexts(benchmark::State& state) {
  const cdpr::io::Study study = cdpr::io::parse_study(kStudy, "bench-study.yaml", "");
  long run = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cdpr::io::make_variant(study, run));
    run = (run + 1) % study.runs();
  }
}
BENCHMARK(BM_SweepVariantTexts)->Unit(benchmark::kMicrosecond);

// The other bases, 4 runs each on 1 thread: the seed's CWU case (8.5 s at 0.1 ms) x load mass
// and kp; the nominal-power task cut to one motor (6 candidates), one drum and a 3^3 grid x
// payload and speed; CPR-A's actuator workspace on cpr-a-maxon's drives, 11^3 points, x carrier
// mass and speed.
void BM_SweepBase(benchmark::State& state) {
  const fs::path dir =
      fs::temp_directory_path() / ("cdpr-bench-sweep-base-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string task(cdpr::io::builtin_choose_task_text("nominal-power-study"));
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"  - {radius: 0.05, inertia: 1.0e-3}\n", ""},
        {"  - {radius: 0.1, inertia: 2.0e-3}\n", ""},
        {"motors: [maxon-RE40-150W-48V-148877, maxon-EC90flat-400W-30V-607930]",
         "motors: [maxon-RE40-150W-48V-148877]"},
        {"resolution: 9", "resolution: 3"}}) {
    task.replace(task.find(from), from.size(), to);
  }
  std::ofstream(dir / "task.yaml") << task;
  const char* bases[] = {
      "base: seed-two-cylinder\nparameters:\n  load.mass: [0.064, 0.2]\n  controller.kp: [50, "
      "100]\nmetrics: [theta_total, load_error_max]\n",
      "base: task.yaml\nparameters:\n  payload_mass[1]: [15, 40]\n  v_max: [0.2, 0.417]\n"
      "metrics: [chosen, feasible]\n",
      "base: {workspace: cpr-a, scenario: cpr-a-maxon, resolution: 11, v_max: 0.2}\n"
      "parameters:\n  model.carrier.mass: [10, 40]\n  v_max: [0.1, 0.5]\n"
      "metrics: [fraction.actuator, fraction.static]\n"};
  const cdpr::io::Study study = cdpr::io::parse_study(
      std::string("schema_version: 1\n") + bases[state.range(0)], "bench-study.yaml", dir.string());
  cdpr::io::SweepOptions options;
  options.out_dir = (dir / "out").string();
  options.jobs = 1;
  for (auto _ : state) {
    fs::remove_all(options.out_dir);
    benchmark::DoNotOptimize(cdpr::io::run_sweep(study, options));
  }
  fs::remove_all(dir);
  state.SetLabel(to_string(study.kind));
  const auto runs = static_cast<double>(state.iterations() * study.runs());
  state.counters["runs_per_s"] = benchmark::Counter(runs, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SweepBase)
    ->DenseRange(0, 2)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
