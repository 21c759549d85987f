// sweep, sweep merge, sweep slurm: parameter studies on all cores and on a Slurm cluster.
#include "sweep_command.hpp"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <unistd.h>

#include "cdpr/error.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/sweep.hpp"
#include "exit_codes.hpp"
#include "interrupt.hpp"
#include "progress.hpp"

namespace cdpr::cli {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::string study, out, shard;
  int jobs{0};
  bool resume{false};
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  std::string slurm_study, slurm_out, slurm_time, slurm_partition;
  int slurm_shards{0};
  int slurm_cpus{1};
};

// "4 runs: 3 completed, 1 blow_up"
std::string counts_text(const io::SweepOutcome& outcome) {
  std::string text;
  for (const auto& [status, count] : outcome.status_counts) {
    if (count > 0) text += fmt::format("{}{} {}", text.empty() ? "" : ", ", count, status);
  }
  return text.empty() ? "none" : text;
}

int run_sweep_command(const Options& o) {
  if (o.study.empty()) {
    fmt::print(stderr, "cdprsim sweep: give a STUDY file (or the merge or slurm subcommand)\n");
    return kExitUsage;
  }
  if (o.out.empty()) {
    fmt::print(stderr, "cdprsim sweep: --out DIR is required\n");
    return kExitUsage;
  }
  io::Shard shard;
  if (!o.shard.empty()) {
    try {
      shard = io::parse_shard(o.shard);
    } catch (const InvalidArgument& e) {
      fmt::print(stderr, "cdprsim sweep: {}\n", e.what());
      return kExitUsage;
    }
  }
  const io::Study study = io::load_study(o.study);
  const InterruptGuard interrupt;
  CountProgress progress("sweep " + io::excerpt(study.name));
  long resumed = 0;
  io::SweepOptions options;
  options.out_dir = o.out;
  options.jobs = o.jobs;
  options.shard = shard;
  options.resume = o.resume;
  options.stop = &InterruptGuard::flag();
  options.on_start = [&](long earlier, long /*total*/) { resumed = earlier; };
  options.on_run = [&](long done, long total) { progress.update(done, total, resumed); };
  options.on_warning = [&](const std::string& message) {
    progress.clear();
    fmt::print(stderr, "{}\n", io::escape_text(message));
  };
  const io::SweepOutcome outcome = io::run_sweep(study, options);
  progress.clear();
  const std::string where =
      shard.count > 1 ? fmt::format(" (shard {}/{})", shard.index, shard.count) : "";
  if (!outcome.complete) {
    fmt::print(stderr,
               "cdprsim sweep: interrupted: {} of {} runs in {}/results.csv; continue with "
               "`cdprsim sweep {} --out {}{} --resume`\n",
               outcome.done, outcome.total, io::escape_text(o.out), io::escape_text(o.study),
               io::escape_text(o.out), o.shard.empty() ? "" : " --shard " + o.shard);
    return kExitInterrupted;
  }
  fmt::print("sweep {}{}: {} runs ({}{}); results: {}/results.csv, {}/index.json\n",
             io::escape_text(study.name), where, outcome.total, counts_text(outcome),
             outcome.resumed > 0 ? fmt::format(", {} from the earlier run", outcome.resumed) : "",
             io::escape_text(o.out), io::escape_text(o.out));
  return kExitOk;
}

int run_merge(const Options& o) {
  const io::SweepOutcome outcome = io::merge_sweeps(o.merge_dirs, o.merge_out);
  fmt::print("merged {} shard folders: {} runs ({}); results: {}/results.csv, {}/index.json\n",
             o.merge_dirs.size(), outcome.total, counts_text(outcome), io::escape_text(o.merge_out),
             io::escape_text(o.merge_out));
  return kExitOk;
}

// The running executable's absolute path (the script calls this very binary).
std::string self_path() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string("cdprsim") : self.string();
}

int run_slurm(const Options& o) {
  const io::Study study = io::load_study(o.slurm_study);  // checked before any script exists
  io::SlurmOptions options;
  options.shards = o.slurm_shards;
  const std::string out =
      o.slurm_out.empty() ? fs::path(o.slurm_study).stem().string() + "-sweep" : o.slurm_out;
  options.out_dir = fs::absolute(out).lexically_normal().string();
  options.cdprsim = self_path();
  options.cpus_per_task = o.slurm_cpus;
  options.time_limit = o.slurm_time;
  options.partition = o.slurm_partition;
  if (options.out_dir.find_first_of(" \t\n'\"$`\\") != std::string::npos) {
    fmt::print(stderr,
               "cdprsim sweep slurm: --out '{}': Slurm's #SBATCH --output takes no quoting; "
               "use a path without blanks, quotes or $\n",
               io::escape_text(options.out_dir));
    return kExitUsage;
  }
  const std::string study_path = fs::absolute(o.slurm_study).lexically_normal().string();
  fs::create_directories(options.out_dir);
  const std::string script = options.out_dir + "/sweep.sbatch";
  io::write_file_atomic(script, io::slurm_script(study, study_path, options));
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  fmt::print("{}\nsubmit: sbatch {}\nthen:   {} sweep merge {}/shard-* --out {}/merged\n", script,
             script, options.cdprsim, options.out_dir, options.out_dir);
  return kExitOk;
}

}  // namespace

int run_demo_sweep(const std::string& dir, std::string* line) {
  static constexpr const char* kStudy =
      "# cdprsim demo: carrier mass x position gain on the paper case (docs/sweep.md)\n"
      "schema_version: 1\n"
      "name: demo-mass-kp\n"
      "base: cpr-a\n"
      "parameters:\n"
      "  model.carrier.mass: [18.0, 22.0]    # [kg]\n"
      "  controller.kp: {range: [300, 500], count: 2}    # [V/rad]\n"
      "metrics: [carrier_error_max, tension_min, voltage_max, energy.gear_loss_J]\n"
      "keep: [3]\n";
  const io::Study study = io::parse_study(kStudy, "demo-mass-kp.yaml", "");
  const InterruptGuard interrupt;
  io::SweepOptions options;
  options.out_dir = dir;
  options.resume = true;  // an interrupted demo continues its sweep
  options.stop = &InterruptGuard::flag();
  const io::SweepOutcome outcome = io::run_sweep(study, options);
  if (!outcome.complete) return kExitInterrupted;
  if (line != nullptr) {
    // the carrier error's range over the runs, from the table's index-checked report data
    const nlohmann::ordered_json sweep = io::sweep_report_json(dir);
    const auto k = static_cast<std::size_t>(
        std::find(sweep["columns"].begin(), sweep["columns"].end(), "carrier_error_max") -
        sweep["columns"].begin());
    double lo = 1e300, hi = -1e300;
    for (const auto& row : sweep["rows"]) {
      if (!row[k].is_number()) continue;
      lo = std::min(lo, row[k].get<double>());
      hi = std::max(hi, row[k].get<double>());
    }
    *line = fmt::format(
        "sweep carrier mass 18..22 kg x kp 300..500 V/rad on cpr-a: {} runs ({}), max carrier "
        "error {:.3f}..{:.3f} mm (cdprsim sweep)",
        outcome.total, counts_text(outcome), 1e3 * lo, 1e3 * hi);
  }
  return kExitOk;
}

SweepCommand register_sweep_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* sweep = app.add_subcommand(
      "sweep", "Parameter study: run every variant of a scenario; write results.csv, index.json");
  sweep->add_option("STUDY", o->study, "Study file (docs/sweep.md)");
  sweep->add_option("--out", o->out, "Output folder (results.csv, index.json, journal.csv)");
  sweep->add_option("--jobs", o->jobs, "Threads (default 0: every core)")
      ->check(CLI::Range(0, 4096));
  sweep->add_option("--shard", o->shard, "Run slice i of N only (1-based, e.g. 2/8)");
  sweep->add_flag("--resume", o->resume,
                  "Continue an interrupted sweep in --out without redoing its finished runs");
  sweep->fallthrough(false);

  CLI::App* merge =
      sweep->add_subcommand("merge", "Merge complete shard folders into the unsharded table");
  merge->add_option("DIR", o->merge_dirs, "Shard folders (every shard of one study)")
      ->required()
      ->expected(1, -1);
  merge->add_option("--out", o->merge_out, "Output folder")->required();

  CLI::App* slurm =
      sweep->add_subcommand("slurm", "Write an sbatch script running the study as a job array");
  slurm->add_option("STUDY", o->slurm_study, "Study file")->required();
  slurm->add_option("--shards", o->slurm_shards, "Array tasks (shards)")
      ->required()
      ->check(CLI::Range(1, 100000));
  slurm->add_option("--out", o->slurm_out,
                    "Folder of the script and the shard folders (default STUDY-sweep)");
  slurm->add_option("--cpus", o->slurm_cpus, "CPUs (threads) per task (default 1)")
      ->check(CLI::Range(1, 4096));
  slurm->add_option("--time", o->slurm_time, "#SBATCH --time, e.g. 01:00:00 (default: none)");
  slurm->add_option("--partition", o->slurm_partition, "#SBATCH --partition (default: none)");

  return SweepCommand{sweep, [o, merge, slurm]() {
                        if (merge->parsed()) return run_merge(*o);
                        if (slurm->parsed()) return run_slurm(*o);
                        return run_sweep_command(*o);
                      }};
}

}  // namespace cdpr::cli
