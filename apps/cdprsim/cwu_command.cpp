// The `cwu` subcommand: one winding/unwinding winch with a hanging load.
#include "cwu_command.hpp"

#include <memory>
#include <optional>
#include <string>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cdpr/io/cwu_scenario.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/safe_text.hpp"
#include "confirm.hpp"
#include "exit_codes.hpp"
#include "interrupt.hpp"
#include "progress.hpp"

namespace cdpr::cli {
namespace {

// The folder's rows, and the progress line driven by their times.
class ProgressSink final : public CwuSampleSink {
 public:
  ProgressSink(CwuSampleSink& rows, RunProgress& progress) : rows_(rows), progress_(progress) {}
  void write(const CwuDynamicsSample& sample) override {
    rows_.write(sample);
    progress_.update(sample.t);
  }

 private:
  CwuSampleSink& rows_;
  RunProgress& progress_;
};

}  // namespace

int run_cwu(const CwuOptions& options) {
  const io::CwuScenario scenario = io::load_cwu_scenario(options.scenario);
  std::optional<CwuForm> form;
  if (!options.form.empty()) form = parse_cwu_form(options.form);
  if (!confirm_large_run(scenario.file, io::estimate_cwu_run(scenario), options.yes)) {
    return kExitConfirm;
  }
  const std::string out = options.out.empty()
                              ? "cdprsim-out/" + io::safe_path_component("cwu-" + scenario.name)
                              : options.out;
  const InterruptGuard interrupt;
  // the rows go to disk as the run produces them: memory does not grow with the duration
  io::CwuRunFolder folder(out, scenario, options.force);
  CwuDynamicsResult result;
  {
    const double duration = scenario.settings.run_duration(scenario.trajectory);
    RunProgress progress("cwu " + scenario.name, scenario.trajectory.start_time(), duration);
    ProgressSink sink(folder.sink(), progress);
    result = io::run_cwu_scenario(scenario, form, CwuRunHooks{&sink, &InterruptGuard::flag()});
  }
  const nlohmann::ordered_json summary = folder.finish(result);
  if (result.status == CwuDynamicsStatus::kInterrupted) {
    fmt::print(stderr,
               "cdprsim: {}: interrupted at t = {:.6f} s; the rows up to it and summary.json "
               "(status interrupted) in {}\n",
               io::escape_text(scenario.file), result.stop_time, io::escape_text(out));
    return kExitInterrupted;
  }
  if (options.json) {
    fmt::print("{}\n", summary.dump(2));
  } else if (!options.quiet) {
    const CwuDynamicsSummary& s = result.summary;
    const CwuSummary& k = result.reference.summary;
    fmt::print(
        "{} ({}, {} form): theta total {:.4f} rad (reference {:.4f}), max rate {:.4f} rad/s "
        "(reference {:.4f})\n",
        scenario.name, to_string(scenario.geometry->type()), to_string(result.form), s.theta_total,
        k.theta_total, s.theta_dot_max, k.theta_dot_max);
    fmt::print(
        "R {:.5f} -> {:.5f} m; |M| max {:.4f} N m; |u| max {:.3f} V; load error max "
        "{:.3e} m; {} phases\n",
        s.radius_initial, s.radius_final, s.torque_max, s.voltage_max, s.load_error_max,
        s.phases.size());
    fmt::print(
        "events: {} saturated periods, {} current-limited steps, {} slack steps, {} out of "
        "range; energy residual max {:.3e} J; {} steps, {:.3f} s wall\n",
        s.saturated_periods, s.current_limited, s.slack_steps, s.out_of_range,
        s.energy_residual_max, s.steps, s.wall_time_s);
    fmt::print("results: {}/timeseries.csv, {}/summary.json\n", out, out);
  }
  if (result.status != CwuDynamicsStatus::kCompleted) {
    fmt::print(stderr, "cdprsim: {}: {}\n", io::escape_text(scenario.file), result.message);
    return kExitNumerical;
  }
  return kExitOk;
}

CwuCommand register_cwu_command(CLI::App& app) {
  auto options = std::make_shared<CwuOptions>();
  CLI::App* cwu = app.add_subcommand(
      "cwu", "One CWU winch lifting a hanging load; write timeseries.csv and summary.json");
  cwu->add_option("SCENARIO", options->scenario, "CWU scenario file (scenarios/cwu/*.yaml)")
      ->required();
  cwu->add_option("--out", options->out, "Output folder (default cdprsim-out/cwu-NAME)");
  cwu->add_flag("--json", options->json, "Print the summary as JSON");
  cwu->add_flag("--force", options->force,
                "Write into a non-empty --out folder that is not a cdprsim result");
  cwu->add_flag("--yes", options->yes,
                "Run even when the estimate is very large (above 5e7 steps or 1 GB of output)");
  // moment_arm: the exact form's former name, still accepted
  cwu->add_option("--form", options->form,
                  "Override the kinematic form (default: the file's, exact)")
      ->check(CLI::IsMember({"exact", "physical", "seed_literal", "moment_arm"}));
  return CwuCommand{cwu, [options]() { return run_cwu(*options); }};
}

}  // namespace cdpr::cli
