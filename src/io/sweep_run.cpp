// Sweeps run (docs/sweep.md sec. 3-5): the runs of a study on a thread pool, the journal that
// makes them resumable, the results table, its index, shard merging and the Slurm script.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "cdpr/error.hpp"
#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/choose_run.hpp"
#include "cdpr/io/csv_table.hpp"
#include "cdpr/io/cwu_scenario.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/io/scenario_run.hpp"
#include "cdpr/io/sweep.hpp"
#include "cdpr/io/workspace_run.hpp"
#include "cdpr/parallel.hpp"
#include "cdpr/version.hpp"
#include "crc32.hpp"
#include "shortest_double.hpp"

namespace cdpr::io {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

constexpr const char* kResults = "results.csv";
constexpr const char* kJournal = "journal.csv";
constexpr const char* kIndex = "index.json";
constexpr const char* kStudyCopy = "study.yaml";
constexpr std::string_view kStale[] = {kIndex, kResults, kJournal, kStudyCopy};
// The statuses of a row, in the order index.json counts them.
constexpr std::string_view kStatuses[] = {"completed", "blow_up", "out_of_rope", "out_of_range",
                                          "refused",   "invalid", "error"};

std::string in_dir(const std::string& dir, std::string_view name) {
  return (fs::path(dir) / name).string();
}

std::string header_line(const Study& study) {
  std::string h = "run";
  // (appended piece by piece: g++ 12 warns falsely on `"," + string` here, -Wrestrict)
  for (const auto& p : study.parameters) h.append(",").append(csv_cell(p.path));
  for (const auto& m : study.metrics) h.append(",").append(csv_cell(m));
  return h.append(",status,events,message");
}

// A summary field by key path; null when absent.
Json at_path(const Json& summary, const std::string& path) {
  const Json* node = &summary;
  for (const KeyStep& step : parse_key_path(path)) {
    if (step.index < 0) {
      if (!node->is_object() || !node->contains(step.key)) return nullptr;
      node = &(*node)[step.key];
    } else {
      if (!node->is_array() || static_cast<std::size_t>(step.index) >= node->size()) {
        return nullptr;
      }
      node = &(*node)[static_cast<std::size_t>(step.index)];
    }
  }
  return *node;
}

std::string shortest(double x) {
  char buffer[80];
  return {buffer, internal::shortest_double(buffer, x)};
}

// Compact JSON with every float in shortest round-trip digits (nlohmann's dump() writes 17).
void compact_json(const Json& value, std::string& out) {
  if (value.is_number_float()) {
    out += shortest(value.get<double>());
  } else if (value.is_array()) {
    out += '[';
    for (std::size_t k = 0; k < value.size(); ++k) {
      if (k > 0) out += ',';
      compact_json(value[k], out);
    }
    out += ']';
  } else if (value.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, item] : value.items()) {
      if (!first) out += ',';
      first = false;
      out += Json(key).dump();
      out += ':';
      compact_json(item, out);
    }
    out += '}';
  } else {
    out += value.dump();
  }
}

// A metric's cell: numbers in shortest round-trip digits, texts as they are, absent or null
// empty, a block as compact JSON.
std::string metric_cell(const Json& value) {
  if (value.is_null()) return "";
  if (value.is_number_float()) return shortest(value.get<double>());
  if (value.is_string()) return csv_cell(value.get<std::string>());
  std::string text;
  compact_json(value, text);
  return csv_cell(text);
}

// `slack_rope=12;torque_limit=300`: the events a run flagged, with their step points.
std::string events_cell(const Json& summary) {
  std::string out;
  if (!summary.contains("events")) return out;
  for (const auto& [name, count] : summary["events"].items()) {
    if (count.is_number() && count.get<long>() > 0) {
      out += fmt::format("{}{}={}", out.empty() ? "" : ";", name, count.get<long>());
    }
  }
  return out;
}

// One message on one line (a cell of the table).
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

struct Row {
  long run{0};
  std::string status;
  std::string line;  ///< the CSV line, without its newline
};

std::string kept_dir(long run) { return fmt::format("runs/run-{:06d}", run); }

// What one run of a variant gave: its row's status, message and metrics' summary (null when
// it did not run), and the warning of a variant the loaders refuse.
struct RunOutcome {
  std::string status{"completed"};
  std::string message;
  Json summary;
  std::string warning;
  bool interrupted{false};
};

// A variant its kind's loader refused: status invalid, and a warning at the study's position
// of the parameter the loader names (else of the first model parameter, else of the base).
RunOutcome invalid_variant(const Study& study, const Variant& variant, const FileError& e) {
  std::string messages;
  StudyPosition where = study.base_position;
  std::string what = "base";
  for (const auto& d : e.diagnostics()) {
    messages += (messages.empty() ? "" : "; ") + d.path + ": " + d.message;
    for (const auto& p : study.parameters) {
      const std::string& target = p.target_path;
      const bool model_error = d.path == "model" || d.path.rfind("model", 0) == 0;
      if ((!p.in_model &&
           (d.path == target || d.path.rfind(target + ".", 0) == 0 ||
            d.path.rfind(target + "[", 0) == 0 || target.rfind(d.path + ".", 0) == 0 ||
            target.rfind(d.path + "[", 0) == 0)) ||
          (p.in_model && model_error && d.message.find(target) != std::string::npos)) {
        where = p.position;
        what = "parameters." + p.path;
        break;
      }
    }
  }
  if (what == "base") {  // a model key refused: the first model parameter
    for (const auto& p : study.parameters) {
      if (p.in_model) {
        where = p.position;
        what = "parameters." + p.path;
        break;
      }
    }
  }
  RunOutcome out;
  out.warning = fmt::format("{}:{}:{}: {}: {}: the loaders refuse this variant: {}", study.file,
                            where.line, where.column, what, variant.label, messages);
  out.status = "invalid";
  out.message = one_line(messages);
  return out;
}

// A variant above the run-size thresholds (run_estimate.hpp) is not run: a sweep asks nothing,
// and its table must not depend on a flag. Empty: run it.
std::optional<RunOutcome> too_large(const RunEstimate& e, std::string_view command) {
  if (!e.needs_confirmation()) return std::nullopt;
  RunOutcome out;
  out.status = "refused";
  out.message = fmt::format(
      "a large run: {}; a sweep runs none above {:.0e} steps or {:.0f} GB (run it alone with "
      "cdprsim {} --yes)",
      e.text(), kMaxStepsUnconfirmed, kMaxBytesUnconfirmed / 1e9, command);
  return out;
}

// A scenario base: run_scenario(), the function `cdprsim simulate` calls.
RunOutcome run_simulate_variant(const Study& study, const Variant& variant, long run,
                                const std::string& kept, const std::atomic<bool>* stop) {
  const std::string file = fmt::format("{} (sweep run {})", study.base_file, run);
  Scenario scenario;
  try {
    scenario =
        variant.model_text.empty()
            ? parse_scenario(variant.scenario_text, file, study.base_dir)
            : parse_scenario(variant.scenario_text, file, study.base_dir,
                             ModelText{variant.model_text,
                                       fmt::format("{} (sweep run {})", study.model_name, run)});
  } catch (const FileError& e) {
    return invalid_variant(study, variant, e);
  }
  if (auto refused = too_large(estimate_run(scenario), "simulate")) return *refused;
  ScenarioRunOptions options;
  options.stop = stop;
  options.out_dir = kept;
  options.force = true;  // a kept folder an interrupted sweep left is this run's
  const ScenarioRunResult result = run_scenario(std::move(scenario), options);
  RunOutcome out;
  if (result.refused) {
    out.status = "refused";
    out.message = one_line(
        fmt::format("reference refused before simulating: at t = {} s, p = ({}, {}, {}) m, {}",
                    metric_cell(result.refused->t), metric_cell(result.refused->position.x()),
                    metric_cell(result.refused->position.y()),
                    metric_cell(result.refused->position.z()), result.refused->reason));
    return out;
  }
  out.summary = result.summary;
  out.status = to_string(result.status);
  out.interrupted = result.status == SimulationStatus::kInterrupted;
  if (result.status == SimulationStatus::kBlowUp) {
    out.message = fmt::format("numerical blow-up at t = {} s",
                              metric_cell(study.robot ? result.stop_time : result.blow_up_time));
  }
  if (result.status == SimulationStatus::kOutOfRope) {
    out.message = one_line(
        fmt::format("stopped at t = {} s: {}", metric_cell(result.stop_time), result.stop_reason));
  }
  return out;
}

// Takes a summary-only run's samples: its memory stays bounded whatever its duration.
class DiscardCwuSamples final : public CwuSampleSink {
 public:
  void write(const CwuDynamicsSample&) override {}
};

// A CWU scenario base: run_cwu_scenario() streaming into the kept folder (CwuRunFolder), as
// `cdprsim cwu` runs it; an interrupted run leaves no row (redone on resume).
RunOutcome run_cwu_variant(const Study& study, const Variant& variant, long run,
                           const std::string& kept, const std::atomic<bool>* stop) {
  CwuScenario scenario;
  try {
    scenario = parse_cwu_scenario(variant.scenario_text,
                                  fmt::format("{} (sweep run {})", study.base_file, run));
  } catch (const FileError& e) {
    return invalid_variant(study, variant, e);
  }
  if (auto refused = too_large(estimate_cwu_run(scenario), "cwu")) return *refused;
  DiscardCwuSamples discard;
  std::optional<CwuRunFolder> folder;
  if (!kept.empty()) folder.emplace(kept, scenario, true);  // a folder an interrupted sweep left
  const CwuDynamicsResult result =
      run_cwu_scenario(scenario, std::nullopt, {folder ? &folder->sink() : &discard, stop});
  RunOutcome out;
  out.summary = folder ? folder->finish(result) : cwu_summary_json(scenario, result);
  out.status = to_string(result.status);
  out.message = one_line(result.message);
  out.interrupted = result.status == CwuDynamicsStatus::kInterrupted;
  return out;
}

// A choose task base: run_choose_task(), the function `cdprsim choose` calls, on one thread (the
// sweep runs the variants in parallel); a kept run writes the choose folder.
RunOutcome run_choose_variant(const Study& study, const Variant& variant, long run,
                              const std::string& kept, const std::atomic<bool>* stop) {
  const std::string file = fmt::format("{} (sweep run {})", study.base_file, run);
  ChooseTask task;
  try {
    task =
        variant.model_text.empty()
            ? parse_choose_task(variant.scenario_text, file, study.base_dir, builtin_catalogue())
            : parse_choose_task(variant.scenario_text, file, study.base_dir, builtin_catalogue(),
                                ModelText{variant.model_text,
                                          fmt::format("{} (sweep run {})", study.model_name, run)});
  } catch (const FileError& e) {
    return invalid_variant(study, variant, e);
  }
  if (auto refused = too_large(estimate_choose_run(task), "choose")) return *refused;
  ChooseRunOptions options;
  options.out_dir = kept;
  options.force = true;  // a kept folder an interrupted sweep left is this run's
  options.threads = 1;
  options.stop = stop;
  const ChooseRun result = run_choose_task(task, options);
  RunOutcome out;
  out.interrupted = result.interrupted;
  out.summary = result.summary;
  return out;
}

// A workspace base: prepare_workspace() and run_workspace(), the functions `cdprsim workspace`
// calls, on one thread; a kept run writes the workspace folder.
RunOutcome run_workspace_variant(const Study& study, const Variant& variant, long run,
                                 const std::string& kept, const std::atomic<bool>* stop) {
  WorkspaceSetup setup;
  try {
    prepare_workspace(workspace_request(study, variant, run), setup);
  } catch (const FileError& e) {
    return invalid_variant(study, variant, e);
  } catch (const InvalidArgument& e) {
    // a setting out of range, named by the command's option: --v-max is the key v_max
    std::string key(e.what());
    key = key.rfind("--", 0) == 0 ? key.substr(2, key.find_first_of(" :") - 2) : "";
    std::replace(key.begin(), key.end(), '-', '_');
    if (key == "direction") key = "directions";
    return invalid_variant(study, variant, FileError({{study.file, 0, 0, key, e.what()}}));
  }
  const WorkspaceRun result = run_workspace(setup, kept, true, stop);
  RunOutcome out;
  out.interrupted = result.interrupted;
  out.summary = result.summary;
  return out;
}

// Runs one variant; never throws (every outcome is a row).
Row run_one(const Study& study, long run, const std::string& out_dir, const std::atomic<bool>* stop,
            std::string* warning, bool* interrupted) {
  const std::vector<std::string> values = study.values(run);
  RunOutcome out;
  try {
    const Variant variant = make_variant(study, run);
    const std::string kept = std::binary_search(study.keep.begin(), study.keep.end(), run)
                                 ? in_dir(out_dir, kept_dir(run))
                                 : std::string();
    switch (study.kind) {
      case StudyBaseKind::kCwu:
        out = run_cwu_variant(study, variant, run, kept, stop);
        break;
      case StudyBaseKind::kChoose:
        out = run_choose_variant(study, variant, run, kept, stop);
        break;
      case StudyBaseKind::kWorkspace:
        out = run_workspace_variant(study, variant, run, kept, stop);
        break;
      case StudyBaseKind::kSimulate:
        out = run_simulate_variant(study, variant, run, kept, stop);
        break;
    }
  } catch (const std::exception& e) {
    out = RunOutcome{};
    out.status = "error";
    out.message = one_line(e.what());
  }
  *warning = out.warning;
  *interrupted = out.interrupted;
  Row row{run, out.status, std::to_string(run)};
  // (appended piece by piece: g++ 12 warns falsely on `"," + string` here, -Wrestrict)
  for (const auto& v : values) row.line.append(",").append(csv_cell(v));
  for (const auto& m : study.metrics) {
    row.line.append(",").append(metric_cell(at_path(out.summary, m)));
  }
  row.line.append(",").append(out.status).append(",").append(csv_cell(events_cell(out.summary)));
  row.line.append(",").append(csv_cell(out.message));
  return row;
}

// The first journal line: which study and shard its rows belong to.
std::string journal_tag(const Study& study, const Shard& shard, long runs) {
  return fmt::format("# cdprsim sweep journal: study {} runs {} shard {}/{}", study.hash, runs,
                     shard.index, shard.count);
}

// The rows of an earlier, interrupted sweep of the same study and shard. A torn last line (the
// process killed mid-write) and anything after it is dropped.
std::vector<Row> read_journal(const std::string& path, const std::string& tag,
                              const std::string& header, long first, long end) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::vector<Row> rows;
  std::size_t k = 0;
  int line_number = 0;
  std::set<long> seen;
  while (k < text.size()) {
    const std::size_t nl = text.find('\n', k);
    if (nl == std::string::npos) break;  // torn: redone
    const std::string line = text.substr(k, nl - k);
    k = nl + 1;
    ++line_number;
    if (line_number == 1 || line_number == 2) {
      if (line != (line_number == 1 ? tag : header)) {
        throw FolderRefused(fmt::format(
            "{}: the journal is of another study, shard or cdprsim table layout ({}); remove "
            "the folder to start over",
            path, line_number == 1 ? "its first line differs" : "its header differs"));
      }
      continue;
    }
    const std::vector<std::string> cells = csv_line_cells(line);
    long run = -1;
    try {
      std::size_t used = 0;
      run = std::stol(cells[0], &used);
      if (used != cells[0].size()) run = -1;
    } catch (const std::exception&) {
      run = -1;
    }
    if (run < first || run >= end || cells.size() < 4 || !seen.insert(run).second) {
      throw FolderRefused(
          fmt::format("{}:{}: not a row of this shard's journal; remove the "
                      "folder to start over",
                      path, line_number));
    }
    rows.push_back({run, cells[cells.size() - 3], line});
  }
  return rows;
}

Json status_counts_json(const std::vector<Row>& rows) {
  Json counts = Json::object();
  for (const std::string_view s : kStatuses) {
    counts[std::string(s)] =
        std::count_if(rows.begin(), rows.end(), [&](const Row& r) { return r.status == s; });
  }
  return counts;
}

Json study_json(const Study& study) {
  Json parameters = Json::array();
  for (const auto& p : study.parameters) {
    Json entry = {{"path", p.path}, {"in_model", p.in_model}, {"numeric", p.numeric}};
    if (!p.levels.empty()) entry["levels"] = p.levels;
    if (!p.distribution.empty()) {
      entry["distribution"] = p.distribution;
      entry["a"] = p.a;
      entry["b"] = p.b;
    }
    if (!p.choices.empty()) entry["choices"] = p.choices;
    parameters.push_back(entry);
  }
  const char* design = study.design == StudyDesign::kGrid             ? "grid"
                       : study.design == StudyDesign::kLatinHypercube ? "latin_hypercube"
                                                                      : "monte_carlo";
  return {{"name", study.name},
          {"file", kStudyCopy},
          {"hash", study.hash},
          {"base", study.base},
          {"base_file", study.base_file},
          {"base_kind", to_string(study.kind)},
          {"model_kind", study.robot ? "robot" : "point_mass"},
          {"design", design},
          {"samples", study.samples},
          {"seed", study.seed},
          {"parameters", parameters},
          {"metrics", study.metrics}};
}

// results.csv (rows in run order) and then index.json, both atomically; returns the outcome.
SweepOutcome write_table(const std::string& dir, const std::string& header, const Json& study_block,
                         std::vector<Row> rows, const Shard& shard, long runs, long total,
                         const std::vector<long>& kept) {
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.run < b.run; });
  std::string table = header + "\n";
  for (const Row& r : rows) table += r.line + "\n";
  write_file_atomic(in_dir(dir, kResults), table);
  const bool complete = static_cast<long>(rows.size()) == total;
  Json kept_json = Json::array();
  for (const long run : kept) {
    if (fs::exists(in_dir(dir, kept_dir(run)) + "/summary.json")) {
      kept_json.push_back({{"run", run}, {"dir", kept_dir(run)}});
    }
  }
  const Json index = {
      {"cdprsim_version", kVersion},
      {"kind", "sweep"},
      {"study", study_block},
      {"runs_total", runs},
      {"shard",
       {{"index", shard.index},
        {"count", shard.count},
        {"first", shard.first(runs)},
        {"end", shard.end(runs)}}},
      {"runs", total},
      {"complete", complete},
      {"status_counts", status_counts_json(rows)},
      {"kept", kept_json},
      {"results",
       {{"file", kResults},
        {"rows", rows.size()},
        {"bytes", table.size()},
        {"crc32", fmt::format("{:08x}", internal::crc32_update(0, table.data(), table.size()))}}}};
  // last and atomic: a folder is a sweep result only with its index
  write_file_atomic(in_dir(dir, kIndex), index.dump(2) + "\n");
  SweepOutcome out;
  out.total = total;
  out.done = static_cast<long>(rows.size());
  out.complete = complete;
  for (const auto& [name, count] : index["status_counts"].items()) {
    out.status_counts.emplace_back(name, count.get<long>());
  }
  return out;
}

}  // namespace

SweepOutcome run_sweep(const Study& study, const SweepOptions& options) {
  const std::string& dir = options.out_dir;
  const long runs = study.runs();
  const long first = options.shard.first(runs), end = options.shard.end(runs);
  const std::string tag = journal_tag(study, options.shard, runs);
  const std::string header = header_line(study);
  const std::string journal_path = in_dir(dir, kJournal);
  std::vector<Row> rows;
  const bool earlier = fs::exists(journal_path);
  if (earlier && !options.resume) {
    bool complete = false;
    try {
      complete = read_sweep_index(dir).value("complete", false);
    } catch (const FileError&) {
      complete = false;
    }
    if (!complete) {
      throw FolderRefused(dir +
                          " holds an unfinished sweep: --resume continues it (remove the "
                          "folder to start over)");
    }
  }
  if (earlier && options.resume) {
    rows = read_journal(journal_path, tag, header, first, end);
    // index.json goes first: the folder is not a result while it runs again
    fs::remove(in_dir(dir, kIndex));
  } else {
    prepare_result_folder(dir, false, kStale);
    fs::remove_all(in_dir(dir, "runs"));
    write_file(in_dir(dir, kStudyCopy), study.text);
  }
  // the journal rewritten with the rows kept (a torn line gone), then appended to
  {
    std::string text = tag + "\n" + header + "\n";
    for (const Row& r : rows) text += r.line + "\n";
    write_file_atomic(journal_path, text);
  }
  std::FILE* journal = std::fopen(journal_path.c_str(), "ab");
  if (journal == nullptr) {
    throw FileError({{journal_path, 0, 0, "(file)", "cannot open the journal for appending"}});
  }
  const auto resumed = static_cast<long>(rows.size());
  std::set<long> done;
  for (const Row& r : rows) done.insert(r.run);
  std::vector<long> todo;
  for (long k = first; k < end; ++k) {
    if (done.count(k) == 0) todo.push_back(k);
  }
  std::mutex mutex;
  bool write_failed = false;
  const long total = end - first;
  long finished = static_cast<long>(rows.size());
  if (options.on_start) options.on_start(finished, total);
  cdpr::parallel_for(todo.size(), options.jobs, 1, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i != hi; ++i) {
      if (options.stop != nullptr && options.stop->load()) return;
      std::string warning;
      bool stopped = false;
      Row row = run_one(study, todo[i], dir, options.stop, &warning, &stopped);
      const std::lock_guard<std::mutex> lock(mutex);
      if (!warning.empty() && options.on_warning) options.on_warning(warning);
      if (stopped) continue;  // no row: redone on resume
      const std::string line = row.line + "\n";
      // one write and a flush a row: a kill leaves at most a torn last line
      if (std::fwrite(line.data(), 1, line.size(), journal) != line.size() ||
          std::fflush(journal) != 0) {
        write_failed = true;
      }
      rows.push_back(std::move(row));
      ++finished;
      if (options.on_run) options.on_run(finished, total);
    }
  });
  const bool closed = std::fclose(journal) == 0;
  if (write_failed || !closed) {
    throw FileError({{journal_path, 0, 0, "(file)", "writing the journal failed (disk full?)"}});
  }
  std::vector<long> kept;
  for (const long run : study.keep) {
    if (run >= first && run < end) kept.push_back(run);
  }
  SweepOutcome written = write_table(dir, header, study_json(study), std::move(rows), options.shard,
                                     runs, total, kept);
  written.resumed = resumed;
  return written;
}

nlohmann::ordered_json read_sweep_index(const std::string& dir) {
  const std::string path = in_dir(dir, kIndex);
  Json index;
  try {
    index = Json::parse(read_text_file(path));
  } catch (const Json::exception& e) {
    throw FileError({{path, 0, 0, "(root)", std::string("not JSON: ") + e.what()}});
  }
  const auto refuse = [&](const std::string& key, const std::string& message) {
    throw FileError({{path, 0, 0, key, message}});
  };
  if (!index.is_object() || index.value("kind", "") != "sweep") {
    refuse("kind", "not a sweep index (kind must be \"sweep\")");
  }
  for (const char* key : {"cdprsim_version", "study", "runs_total", "shard", "runs", "complete",
                          "status_counts", "kept", "results"}) {
    if (!index.contains(key)) refuse(key, "missing");
  }
  const Json& results = index["results"];
  for (const char* key : {"file", "rows", "bytes", "crc32"}) {
    if (!results.contains(key)) refuse(std::string("results.") + key, "missing");
  }
  // the table must be the one the index describes: rows, size and CRC-32
  const std::string table_path = in_dir(dir, results["file"].get<std::string>());
  const std::string table = read_text_file(table_path);
  const long lines = static_cast<long>(std::count(table.begin(), table.end(), '\n')) - 1;
  const std::string crc =
      fmt::format("{:08x}", internal::crc32_update(0, table.data(), table.size()));
  if (lines != results["rows"].get<long>() || table.size() != results["bytes"].get<std::size_t>() ||
      crc != results["crc32"].get<std::string>()) {
    throw FileError(
        {{table_path, 0, 0, "(file)",
          fmt::format("does not match index.json ({} rows, {} bytes, CRC-32 {}; the "
                      "index says {} rows, {} bytes, {})",
                      lines, table.size(), crc, results["rows"].get<long>(),
                      results["bytes"].get<std::size_t>(), results["crc32"].get<std::string>())}});
  }
  return index;
}

Json sweep_report_json(const std::string& dir) {
  const Json index = read_sweep_index(dir);
  const std::string path = in_dir(dir, index["results"]["file"].get<std::string>());
  std::istringstream in(read_text_file(path));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> columns = csv_line_cells(line);
  const Json& study = index["study"];
  std::set<std::string> numeric;
  for (const auto& p : study["parameters"]) {
    if (p.value("numeric", false)) numeric.insert(p["path"].get<std::string>());
  }
  for (const auto& m : study["metrics"]) numeric.insert(m.get<std::string>());
  Json rows = Json::array();
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string> cells = csv_line_cells(line);
    if (cells.size() != columns.size()) {
      throw FileError({{path, line_number, 1, "(row)",
                        fmt::format("{} cells, the header has {}", cells.size(), columns.size())}});
    }
    Json row = Json::array();
    for (std::size_t c = 0; c < cells.size(); ++c) {
      // a number column's cell is a number or empty (a failed run); anything else is text
      double x = 0.0;
      std::size_t used = 0;
      bool number = false;
      if ((c == 0 || numeric.count(columns[c]) > 0) && !cells[c].empty()) {
        try {
          x = std::stod(cells[c], &used);
          number = used == cells[c].size();
        } catch (const std::exception&) {
          number = false;
        }
      }
      if (number) {
        row.push_back(x);
      } else if (cells[c].empty()) {
        row.push_back(nullptr);
      } else {
        row.push_back(cells[c]);
      }
    }
    rows.push_back(std::move(row));
  }
  Json kept = Json::array();
  for (const auto& entry : index["kept"]) {
    const std::string rel = entry["dir"].get<std::string>();
    kept.push_back({{"run", entry["run"]}, {"dir", rel}, {"report", rel + "/report.html"}});
  }
  Json parameters = Json::array(), metrics = Json::array();
  for (const auto& p : study["parameters"]) parameters.push_back(p["path"]);
  for (const auto& m : study["metrics"]) metrics.push_back(m);
  return {{"index", index},
          {"columns", columns},
          {"parameters", parameters},
          {"metrics", metrics},
          {"rows", rows},
          {"kept", kept},
          {"study_yaml", read_text_file(in_dir(dir, kStudyCopy))}};
}

SweepOutcome merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw InvalidArgument("sweep merge: name at least one shard folder");
  // the merged folder is cleared before the shards' tables are read: it must be none of them
  std::error_code error;
  const fs::path out = fs::weakly_canonical(out_dir, error);
  for (const auto& dir : dirs) {
    if (!error && fs::weakly_canonical(dir, error) == out) {
      throw FolderRefused("sweep merge: --out " + out_dir + " is one of the shard folders");
    }
  }
  std::vector<Json> indices;
  for (const auto& dir : dirs) {
    Json index = read_sweep_index(dir);
    if (!index["complete"].get<bool>()) {
      throw FileError({{in_dir(dir, kIndex), 0, 0, "complete",
                        "this shard is not complete: run it again with --resume"}});
    }
    indices.push_back(std::move(index));
  }
  const Json& first = indices.front();
  const int count = first["shard"]["count"].get<int>();
  std::map<int, std::size_t> by_index;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const Json& index = indices[k];
    const std::string at = in_dir(dirs[k], kIndex);
    if (index["study"]["hash"] != first["study"]["hash"]) {
      throw FileError({{at, 0, 0, "study.hash", "a shard of another study than " + dirs[0]}});
    }
    if (index["shard"]["count"].get<int>() != count) {
      throw FileError({{at, 0, 0, "shard.count",
                        fmt::format("cut into {} shards, {} into {}",
                                    index["shard"]["count"].get<int>(), dirs[0], count)}});
    }
    if (!by_index.emplace(index["shard"]["index"].get<int>(), k).second) {
      throw FileError(
          {{at, 0, 0, "shard.index",
            fmt::format("shard {} is given twice", index["shard"]["index"].get<int>())}});
    }
  }
  for (int i = 1; i <= count; ++i) {
    if (by_index.count(i) == 0) {
      throw FileError({{in_dir(dirs[0], kIndex), 0, 0, "shard",
                        fmt::format("shard {}/{} is missing from the folders given", i, count)}});
    }
  }
  const std::string study_text = read_text_file(in_dir(dirs[0], kStudyCopy));
  prepare_result_folder(out_dir, false, kStale);
  fs::remove_all(in_dir(out_dir, "runs"));
  write_file(in_dir(out_dir, kStudyCopy), study_text);
  // the rows of every shard in shard order (each holds a contiguous, ordered slice)
  std::string header;
  std::vector<Row> rows;
  std::vector<long> kept;
  for (const auto& [i, k] : by_index) {
    const std::string table = read_text_file(in_dir(dirs[k], kResults));
    std::istringstream in(table);
    std::string line;
    std::getline(in, line);
    if (header.empty()) header = line;
    if (line != header) {
      throw FileError(
          {{in_dir(dirs[k], kResults), 1, 1, "(header)", "differs from the first shard's header"}});
    }
    while (std::getline(in, line)) {
      const std::vector<std::string> cells = csv_line_cells(line);
      rows.push_back({std::stol(cells[0]), cells[cells.size() - 3], line});
    }
    for (const auto& entry : indices[k]["kept"]) {
      const std::string rel = entry["dir"].get<std::string>();
      fs::create_directories(fs::path(in_dir(out_dir, rel)).parent_path());
      fs::copy(in_dir(dirs[k], rel), in_dir(out_dir, rel), fs::copy_options::recursive);
      kept.push_back(entry["run"].get<long>());
    }
  }
  const long runs = first["runs_total"].get<long>();
  if (static_cast<long>(rows.size()) != runs) {
    throw FileError({{in_dir(dirs[0], kIndex), 0, 0, "runs_total",
                      fmt::format("the shards hold {} rows of {} runs", rows.size(), runs)}});
  }
  // the merged folder is the unsharded sweep's: its table and index as one run writes them
  std::sort(kept.begin(), kept.end());
  return write_table(out_dir, header, first["study"], std::move(rows), Shard{1, 1}, runs, runs,
                     kept);
}

std::string slurm_script(const Study& study, const std::string& study_path,
                         const SlurmOptions& options) {
  const auto quote = [](const std::string& s) {  // one shell word
    std::string out = "'";
    for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
  };
  std::string script = "#!/bin/bash\n";
  script += fmt::format("#SBATCH --job-name=cdprsim-{}\n", safe_path_component(study.name));
  script += fmt::format("#SBATCH --array=1-{}\n", options.shards);
  script += "#SBATCH --ntasks=1\n";
  script += fmt::format("#SBATCH --cpus-per-task={}\n", options.cpus_per_task);
  if (!options.time_limit.empty()) script += "#SBATCH --time=" + options.time_limit + "\n";
  if (!options.partition.empty()) script += "#SBATCH --partition=" + options.partition + "\n";
  script += fmt::format("#SBATCH --output={}/slurm-%A_%a.out\n", options.out_dir);
  script += fmt::format(
      "#\n"
      "# cdprsim sweep of {} ({} runs) as a Slurm job array of {} shards, written by cdprsim {}.\n"
      "# Submit:  sbatch {}/sweep.sbatch\n"
      "# Then:    {} sweep merge {}/shard-* --out {}/merged\n"
      "# Each task is resumable: a requeued or resubmitted task continues its shard's journal.\n"
      "set -euo pipefail\n"
      "shard=\"${{SLURM_ARRAY_TASK_ID:?run this script with sbatch}}\"\n"
      "exec {} sweep {} --out {}/shard-\"$shard\" --shard \"$shard\"/{} --jobs "
      "\"${{SLURM_CPUS_PER_TASK:-{}}}\" --resume\n",
      study.name, study.runs(), options.shards, kVersion, options.out_dir, options.cdprsim,
      options.out_dir, options.out_dir, quote(options.cdprsim), quote(study_path),
      quote(options.out_dir), options.shards, options.cpus_per_task);
  return script;
}

}  // namespace cdpr::io
