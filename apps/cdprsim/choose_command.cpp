// choose: CPR-ACM, the actuator choice for a task (docs/choose.md).
#include "choose_command.hpp"

#include <memory>
#include <set>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cdpr/io/choose_run.hpp"
#include "cdpr/io/safe_text.hpp"
#include "confirm.hpp"
#include "exit_codes.hpp"
#include "interrupt.hpp"

namespace cdpr::cli {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kMaxThreads = 1024;
}  // namespace

int run_choose(const ChooseOptions& o) {
  if (o.threads < 0 || o.threads > kMaxThreads) {
    fmt::print(stderr, "cdprsim choose: --threads must be 0..{} (0: all cores), got {}\n",
               kMaxThreads, o.threads);
    return kExitUsage;
  }
  const io::ChooseTask task = io::load_choose_task(o.task);
  // every candidate runs the same duty: one of them is what the gate weighs
  if (!confirm_large_run(task.file, io::estimate_choose_run(task), o.yes)) return kExitConfirm;
  const InterruptGuard guard;
  io::ChooseRunOptions options;
  options.out_dir = o.out;
  options.force = o.force;
  options.threads = o.threads;
  options.stop = &InterruptGuard::flag();
  const io::ChooseRun run = io::run_choose_task(task, options);
  if (run.interrupted) {
    fmt::print(stderr, "cdprsim choose: interrupted; no summary written\n");
    return kExitInterrupted;
  }
  const std::vector<io::DriveCandidate>& candidates = run.candidates;
  const std::vector<io::ChoiceResult>& results = run.results;
  const std::vector<int>& ranking = run.ranking;
  const std::set<int> front(run.front.begin(), run.front.end());
  const bool any_feasible = run.any_feasible;
  const Json& summary = run.summary;

  if (o.quiet) {
  } else if (o.json) {
    fmt::print("{}\n", summary.dump(2));
  } else {
    fmt::print("task {}: {} candidates on {} ({} feasible)\n", io::escape_text(task.name),
               candidates.size(), io::escape_text(task.model.name),
               summary["feasible"].get<long>());
    fmt::print("{:>4} {:<34} {:<30} {:>7} {:>8} {:>9} {:>8} {:>9}  {}\n", "rank", "motor",
               "gearbox", "R [m]", "fraction", "err [mm]", "mass kg", "price EUR", "verdict");
    for (std::size_t r = 0; r < ranking.size(); ++r) {
      const auto k = static_cast<std::size_t>(ranking[r]);
      const auto& c = candidates[k];
      const auto& x = results[k];
      const bool ran = x.duty_status.rfind("refused", 0) != 0;
      fmt::print("{:>4} {:<34} {:<30} {:>7.3f} {:>8.3f} {:>9} {:>8} {:>9}  {}{}\n", r + 1,
                 io::escape_text(c.motor_id),
                 io::escape_text(c.gearbox_id.empty() ? "direct" : c.gearbox_id), c.drum.radius,
                 x.feasible_fraction,
                 ran ? fmt::format("{:.2f}", 1e3 * x.carrier_error_max) : std::string("-"),
                 x.drive_mass ? fmt::format("{:.2f}", *x.drive_mass) : "n/a",
                 x.drive_price ? fmt::format("{:.0f}", *x.drive_price) : "n/a",
                 x.feasible ? "feasible" : "rejected: " + io::escape_text(x.rejected_by),
                 front.count(c.index) > 0 ? " [front]" : "");
    }
    if (!o.out.empty()) {
      fmt::print("results: {}/choices.csv, {}/summary.json{}\n", io::escape_text(o.out),
                 io::escape_text(o.out), any_feasible ? ", chosen/workspace, chosen/run" : "");
    }
  }
  return any_feasible ? kExitOk : kExitInfeasible;
}

ChooseCommand register_choose_command(CLI::App& app) {
  auto o = std::make_shared<ChooseOptions>();
  CLI::App* cmd = app.add_subcommand(
      "choose",
      "CPR-ACM: rank motor x gearbox x drum choices from the catalogue for a task (TASK.yaml or "
      "a built-in task, e.g. nominal-power-study)");
  cmd->add_option("TASK", o->task, "Task file or built-in task name")->required();
  cmd->add_option("--out", o->out,
                  "Output folder: choices.csv, chosen/workspace, chosen/run, summary.json");
  cmd->add_flag("--force", o->force,
                "Write into a non-empty --out folder that is not a cdprsim result");
  cmd->add_flag("--yes", o->yes,
                "Run even when a candidate's duty run is estimated very large (above 5e7 steps "
                "or 1 GB of output)");
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  cmd->add_option("--threads", o->threads, "Worker threads (default 0: all cores)");
  return ChooseCommand{cmd, [o]() { return run_choose(*o); }};
}

}  // namespace cdpr::cli
