/// @file
/// Parameter studies (docs/sweep.md): a study file names a base (a scenario, a CWU scenario, a
/// choose task or a workspace), the parameters to vary by their key path in the base file or
/// (prefix `model.`) in the model file it names, a design (grid, Latin hypercube, Monte Carlo)
/// and the summary.json fields to keep. Each run is a variant of the base's YAML trees read by
/// the base kind's strict loader and run in-process by the function its command calls
/// (run_scenario(), run_cwu_scenario(), ...); the results table has one row per run, whatever
/// happened to it, and is byte-identical for any number of threads, after a resume and after
/// merging shards.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "cdpr/io/workspace_run.hpp"

namespace cdpr::io {

inline constexpr int kStudySchemaVersion = 1;

/// One step of a key path: a mapping key or a sequence index.
struct KeyStep {
  std::string key;  ///< empty for an index
  int index{-1};
};
/// `controller.kp`, `winches[2].radius`: keys joined by dots, indices in brackets. Throws
/// InvalidArgument for a malformed path.
[[nodiscard]] std::vector<KeyStep> parse_key_path(std::string_view path);

/// Where a study entry sits in its file (1-based), for the errors of the runs it makes.
struct StudyPosition {
  int line{0};
  int column{0};
};

/// One varied parameter: its key path and the values of the runs.
struct StudyParameter {
  std::string path;         ///< as written in the study (`model.carrier.mass`)
  bool in_model{false};     ///< `model.` prefix: a key path into the model file
  std::string target_path;  ///< the path inside its file (prefix removed)
  StudyPosition position;   ///< of the parameter's key in the study
  /// Grid: the parameter's own values (its factor levels). Latin hypercube and Monte Carlo:
  /// empty, the values come from `distribution` or `choices`.
  std::vector<std::string> levels;
  bool numeric{true};  ///< every value a number (written with shortest round-trip digits)
  /// Sampled designs: a continuous distribution (uniform, normal, log_uniform) by its quantile,
  /// or a uniform choice among `choices` (a list).
  std::string distribution;
  double a{0.0}, b{0.0};  ///< uniform/log_uniform: low, high; normal: mean, sd
  std::vector<std::string> choices;
  /// Sampled designs: the unit-interval point of every run (Latin hypercube strata or plain
  /// draws) that the quantile or the choice turns into its value.
  std::vector<double> draws;
};

enum class StudyDesign { kGrid, kLatinHypercube, kMonteCarlo };

/// What a study's runs are: the command whose in-process function runs each variant.
enum class StudyBaseKind {
  kSimulate,   ///< a scenario (`cdprsim simulate`): 3-DOF core or general robot
  kCwu,        ///< a CWU scenario (`cdprsim cwu`): one winch, a hanging load
  kChoose,     ///< a choose task (`cdprsim choose`): the actuator choice of a task
  kWorkspace,  ///< `{workspace: MODEL, ...}` (`cdprsim workspace`): a workspace grid
};
/// "simulate", "cwu", "choose", "workspace": the command's name, as index.json and the docs
/// write it.
[[nodiscard]] const char* to_string(StudyBaseKind kind);

/// A study file read and checked (every key path found in the base's trees).
struct Study {
  std::string file;
  std::string text;
  std::string hash;  ///< text_hash(text): shards and resumes must be of the same study
  std::string name;
  std::string base;  ///< as written: a built-in name or a path
  StudyPosition base_position;
  StudyBaseKind kind{StudyBaseKind::kSimulate};
  std::string base_file;  ///< resolved: "builtin:NAME" or the path read
  std::string base_dir;   ///< the base file's folder (relative paths inside it)
  /// The base file's text: a scenario, a CWU scenario or a choose task; for a workspace base
  /// its settings mapping (the tree the parameters without the `model.` prefix are set in).
  std::string scenario_text;
  std::string model_name;  ///< the base model's file (built-in or path), for model.* variants
  /// The model the base names (a workspace base with a scenario: the scenario's model, which
  /// its actuator criterion runs); empty for a CWU scenario, which names none.
  std::string model_text;
  bool robot{false};  ///< the base runs the general robot (summary kind robot)
  StudyDesign design{StudyDesign::kGrid};
  long samples{0};  ///< sampled designs
  std::uint64_t seed{0};
  std::vector<StudyParameter> parameters;
  std::vector<std::string> metrics;  ///< summary.json key paths
  std::vector<long> keep;            ///< runs whose whole result folders are kept
  /// The number of runs: the product of the levels (grid) or the samples.
  [[nodiscard]] long runs() const;
  /// The parameter values of run k (0-based), as their text in the table and the variant.
  [[nodiscard]] std::vector<std::string> values(long run) const;
};

/// Parses and checks a study file (docs/sweep.md): strict keys, the base's kind (from its name
/// or its file's top-level keys, or an explicit `base: {cwu: NAME}`), every parameter's key
/// path in the base file or its model, every metric a summary.json key of the base's kind. Throws
/// FileError with every problem (FILE:LINE:COL: key.path: message).
[[nodiscard]] Study parse_study(std::string_view text, const std::string& file_name,
                                const std::string& base_dir);
[[nodiscard]] Study load_study(const std::string& path);

/// The base file's and model's texts of run k: the base's trees with the run's values set.
struct Variant {
  std::string scenario_text;  ///< the base file's (a scenario, a CWU scenario, a task)
  std::string model_text;     ///< empty unless a model.* parameter changed it
  std::string label;          ///< `run 3 (model.carrier.mass = 18, controller.kp = 400)`
};
[[nodiscard]] Variant make_variant(const Study& study, long run);

/// The workspace settings of run k of a workspace base (the variant's `scenario_text`; paths
/// relative to the study's folder study.base_dir), on one thread, with a model.* variant's model
/// text in place of the file. Throws FileError with every problem, at the settings' key paths.
[[nodiscard]] WorkspaceRequest workspace_request(const Study& study, const Variant& variant,
                                                 long run);

/// A deterministic slice of the runs: shard `index` (1-based) of `count` holds runs
/// [floor((index-1) R / count), floor(index R / count)).
struct Shard {
  int index{1};
  int count{1};
  [[nodiscard]] long first(long runs) const;
  [[nodiscard]] long end(long runs) const;
};
/// "i/N" with 1 <= i <= N. Throws InvalidArgument.
[[nodiscard]] Shard parse_shard(std::string_view text);

struct SweepOptions {
  std::string out_dir;
  int jobs{0};  ///< threads; 0: every core
  Shard shard;
  bool resume{false};  ///< continue the folder's unfinished sweep (or start one)
  const std::atomic<bool>* stop{nullptr};
  /// Called once before the runs: rows found from an earlier sweep (--resume) of this shard's
  /// total.
  std::function<void(long resumed, long total)> on_start;
  /// Called after each run (from any thread, serialised): runs done of this shard's total.
  std::function<void(long done, long total)> on_run;
  /// Called for a variant the loaders refused, with its located message (serialised).
  std::function<void(const std::string& message)> on_warning;
};

struct SweepOutcome {
  long total{0};    ///< runs of this shard
  long done{0};     ///< rows in the table
  long resumed{0};  ///< rows found from an earlier, interrupted sweep
  bool complete{false};
  std::vector<std::pair<std::string, long>> status_counts;  ///< in the table's status order
};

/// Runs the study's shard into options.out_dir: results.csv (rows in run order), the journal
/// it is rebuilt from, the kept runs' folders under runs/, index.json last and atomically.
/// Throws FolderRefused (a folder that is not the same study's sweep), FileError.
SweepOutcome run_sweep(const Study& study, const SweepOptions& options);

/// Merges complete shard folders of one study into out_dir; its results.csv is the unsharded
/// run's, byte for byte. Throws FileError naming the shard that does not fit.
SweepOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir);

/// A sweep folder's index.json, checked: results.csv present with the row count and CRC-32 it
/// records. Throws FileError.
[[nodiscard]] nlohmann::ordered_json read_sweep_index(const std::string& dir);

/// The `sweep` block of a sweep folder's report data (docs/report-format.md): index.json
/// (checked as read_sweep_index() does), the table's columns and cells (numbers as numbers,
/// empty cells null), which columns are parameters and metrics, and each kept run's folder and
/// report (`runs/run-NNNNNN/report.html`, written next to the sweep's). Throws FileError.
[[nodiscard]] nlohmann::ordered_json sweep_report_json(const std::string& dir);

struct SlurmOptions {
  int shards{1};
  std::string out_dir;     ///< the shard folders' parent (absolute in the script)
  std::string cdprsim;     ///< the executable (absolute)
  int cpus_per_task{1};    ///< threads per shard (`--jobs`)
  std::string time_limit;  ///< `#SBATCH --time`, empty: the cluster's default
  std::string partition;   ///< `#SBATCH --partition`, empty: the default
};
/// A ready-to-submit sbatch script: one array task per shard, each a resumable `cdprsim sweep
/// --shard i/N` into OUT/shard-i; the merge command in its comments.
[[nodiscard]] std::string slurm_script(const Study& study, const std::string& study_path,
                                       const SlurmOptions& options);

}  // namespace cdpr::io
