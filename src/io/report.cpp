// A result folder read back into the report's DATA JSON, and the self-contained HTML file.
#include "cdpr/io/report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "cdpr/io/csv_table.hpp"
#include "cdpr/io/cwu_scenario.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/io/series_writer.hpp"
#include "cdpr/io/sweep.hpp"
#include "cdpr/version.hpp"

namespace cdpr::internal {
extern const std::pair<std::string_view, std::string_view> kWebAssets[];
extern const int kWebAssetsCount;
}  // namespace cdpr::internal

namespace cdpr::io {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

std::string_view web_asset(std::string_view name) {
  for (int i = 0; i < internal::kWebAssetsCount; ++i) {
    if (internal::kWebAssets[i].first == name) return internal::kWebAssets[i].second;
  }
  return {};
}

std::string path_in(const std::string& dir, const char* file) {
  return (fs::path(dir) / file).string();
}

// Line and column (1-based) of a byte offset, for JSON parse errors.
std::pair<int, int> line_column(std::string_view text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t k = 0; k < std::min(offset, text.size()); ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

Json read_json_object(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw FileError({{path, 1, 1, "(root)", "missing file"}});
  const std::string text = read_text_file(path);
  Json value;
  try {
    value = Json::parse(text);
  } catch (const Json::parse_error& e) {
    const auto [line, column] = line_column(text, e.byte > 0 ? e.byte - 1 : 0);
    throw FileError({{path, line, column, "(root)", "malformed JSON: " + std::string(e.what())}});
  }
  if (!value.is_object()) throw FileError({{path, 1, 1, "(root)", "expected a JSON object"}});
  return value;
}

std::string string_or(const Json& object, const char* key, std::string fallback = "") {
  const auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : fallback;
}

// 7 significant digits (the contract); JSON has no NaN, so non-finite values become null.
Json number7(double x) {
  if (!std::isfinite(x)) return Json(nullptr);
  char buffer[32];
  const auto [end, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, 7);
  double rounded = x;
  if (ec == std::errc()) std::from_chars(buffer, end, rounded);
  return Json(rounded);
}

// The simulate event columns; in other CSVs any unit-less column that holds only 0 and 1.
bool is_known_event(std::string_view name) {
  static const std::set<std::string, std::less<>> kKnown = [] {
    std::set<std::string, std::less<>> names;
    for (int e = 0; e < kNumEventKinds; ++e) names.insert(event_name(e));
    return names;
  }();
  return kKnown.find(name) != kKnown.end();
}

// The summary's `series` block (result_folder.hpp lists the keys): rows, bytes, crc32.
struct SeriesClaim {
  long rows{0};
  std::uint64_t bytes{0};
  std::string crc32;
};

// Refuses a summary without a required key or with a malformed series block.
SeriesClaim check_summary(const Json& summary, const std::string& path, SummaryKind kind) {
  const bool cwu = kind == SummaryKind::kCwu;
  for (const std::string_view key : required_summary_keys(kind)) {
    if (!summary.contains(key)) {
      throw FileError({{path, 1, 1, std::string(key),
                        "missing required key: not a complete cdprsim result (re-run the case "
                        "with this cdprsim)"}});
    }
  }
  const Json& series = summary["series"];
  for (const std::string_view key : required_series_keys()) {
    if (!series.is_object() || !series.contains(key)) {
      throw FileError({{path, 1, 1, "series." + std::string(key), "missing required key"}});
    }
  }
  const auto bad = [&](const char* key, const char* what) {
    throw FileError({{path, 1, 1, std::string("series.") + key, what}});
  };
  if (series["file"] != "timeseries.csv") bad("file", "expected \"timeseries.csv\"");
  if (!series["rows"].is_number_unsigned()) bad("rows", "expected a row count (integer >= 0)");
  if (!series["bytes"].is_number_unsigned()) bad("bytes", "expected a byte count (integer >= 0)");
  const Json& crc = series["crc32"];
  if (!crc.is_string() || crc.get<std::string>().size() != 8 ||
      crc.get<std::string>().find_first_not_of("0123456789abcdef") != std::string::npos) {
    bad("crc32", "expected 8 lowercase hex digits");
  }
  SeriesClaim claim{series["rows"].get<long>(), series["bytes"].get<std::uint64_t>(),
                    crc.get<std::string>()};
  if (!cwu && summary["samples"] != series["rows"]) {
    throw FileError({{path, 1, 1, "samples",
                      fmt::format("{} samples, but series.rows says {}", summary["samples"].dump(),
                                  claim.rows)}});
  }
  return claim;
}

// The series read in one pass: every stride-th row (and the last) of each column, and the
// event intervals on every row.
struct SeriesData {
  Json columns = Json::array(), data = Json::array(), text_columns = Json::object(),
       events = Json::array();
};

SeriesData read_run_series(const std::string& path, const SeriesCheck& check,
                           const SeriesClaim& claim, std::size_t stride) {
  struct Column {
    std::string name;
    bool text{false}, candidate{false}, known{false}, all01{true};
    std::vector<double> values;
    std::vector<std::string> texts;
    long open{-1};  ///< first row of the flagged stretch in progress
    double open_t{0.0}, last_t{0.0};
  };
  struct Interval {
    std::size_t column;
    double t_start, t_end;
    long samples;
  };
  std::vector<Column> columns;
  {
    std::size_t start = 0;
    while (start <= check.header.size()) {
      const std::size_t comma = std::min(check.header.find(',', start), check.header.size());
      std::string name = check.header.substr(start, comma - start);
      const bool text = check.text_columns.count(name) > 0;
      const bool known = is_known_event(name);
      const bool candidate = !text && (known || name.find('[') == std::string::npos);
      Column col;
      col.name = std::move(name);
      col.text = text;
      col.candidate = candidate;
      col.known = known;
      columns.push_back(std::move(col));
      start = comma + 1;
    }
  }
  std::vector<Interval> intervals;
  const auto last_row = claim.rows - 1;
  const SeriesRead read = read_series(
      path, check,
      [&](long row, std::span<const double> numbers, std::span<const std::string_view> cells) {
        const bool keep = row % static_cast<long>(stride) == 0 || row == last_row;
        const double t = numbers[0];
        for (std::size_t c = 0; c < columns.size(); ++c) {
          Column& col = columns[c];
          if (col.text) {
            if (keep) col.texts.emplace_back(cells[c]);
            continue;
          }
          const double v = numbers[c];
          if (keep) col.values.push_back(v);
          if (!col.candidate) continue;
          col.all01 = col.all01 && (v == 0.0 || v == 1.0);
          if (v != 0.0 && col.open < 0) {
            col.open = row;
            col.open_t = t;
          } else if (v == 0.0 && col.open >= 0) {
            intervals.push_back({c, col.open_t, col.last_t, row - col.open});
            col.open = -1;
          }
          col.last_t = t;
        }
      });
  for (std::size_t c = 0; c < columns.size(); ++c) {  // stretches flagged up to the last row
    Column& col = columns[c];
    if (col.candidate && col.open >= 0) {
      intervals.push_back({c, col.open_t, col.last_t, read.rows - col.open});
    }
  }
  const auto mismatch = [&](const std::string& what) {
    throw FileError({{path, 1, 1, "(series)",
                      what + " (summary.json series block): the series is truncated, extended "
                             "or changed since the run wrote it"}});
  };
  if (read.rows != claim.rows) {
    mismatch(fmt::format("{} data rows, but the summary says {}", read.rows, claim.rows));
  }
  if (read.bytes != claim.bytes) {
    mismatch(fmt::format("{} bytes, but the summary says {}", read.bytes, claim.bytes));
  }
  if (crc32_hex(read.crc32) != claim.crc32) {
    mismatch(fmt::format("CRC-32 {}, but the summary says {}", crc32_hex(read.crc32), claim.crc32));
  }

  const auto is_event = [](const Column& col) { return col.candidate && (col.known || col.all01); };
  SeriesData out;
  for (Column& col : columns) {
    if (col.text) {
      out.text_columns[col.name] = std::move(col.texts);
      continue;
    }
    if (is_event(col)) continue;
    out.columns.push_back(col.name);
    Json values = Json::array();
    for (const double v : col.values) values.push_back(number7(v));
    out.data.push_back(std::move(values));
  }
  std::stable_sort(intervals.begin(), intervals.end(), [](const Interval& a, const Interval& b) {
    return a.t_start != b.t_start ? a.t_start < b.t_start : a.column < b.column;
  });
  for (const Interval& i : intervals) {
    if (!is_event(columns[i.column])) continue;
    out.events.push_back({{"kind", columns[i.column].name},
                          {"t_start", number7(i.t_start)},
                          {"t_end", number7(i.t_end)},
                          {"samples", i.samples}});
  }
  return out;
}

// A YAML node as JSON: plain scalars that read as numbers or booleans become those.
Json yaml_to_json(const YAML::Node& node) {
  if (node.IsMap()) {
    Json out = Json::object();
    for (const auto& kv : node) out[kv.first.Scalar()] = yaml_to_json(kv.second);
    return out;
  }
  if (node.IsSequence()) {
    Json out = Json::array();
    for (const auto& item : node) out.push_back(yaml_to_json(item));
    return out;
  }
  if (!node.IsScalar()) return Json(nullptr);
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return Json(s);  // quoted: a string even if it looks like a number
  if (s == "true") return Json(true);
  if (s == "false") return Json(false);
  if (s == "null" || s == "~") return Json(nullptr);
  long long integer = 0;
  if (auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), integer);
      ec == std::errc() && end == s.data() + s.size()) {
    return Json(integer);
  }
  double number = 0.0;
  if (auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), number);
      ec == std::errc() && end == s.data() + s.size()) {
    return Json(number);
  }
  return Json(s);
}

YAML::Node load_yaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw FileError(
        {{file, e.mark.line + 1, e.mark.column + 1, "(root)", "malformed YAML: " + e.msg}});
  }
}

// A source text kept next to summary.json, else the built-in named there.
struct SourceText {
  std::string text;
  std::string file;  ///< where it came from, for diagnostics
};

SourceText source_text(const std::string& dir, const char* file_name, std::string_view builtin_name,
                       std::string_view builtin_text, const char* what) {
  const std::string path = path_in(dir, file_name);
  std::error_code ec;
  if (fs::exists(path, ec)) return {read_text_file(path), path};
  if (!builtin_text.empty())
    return {std::string(builtin_text), "builtin:" + std::string(builtin_name)};
  throw FileError({{path, 1, 1, "(root)",
                    fmt::format("missing, and summary.json names no built-in {} ('{}') to fall "
                                "back to; re-run the case with this cdprsim to write it",
                                what, builtin_name)}});
}

std::string strip_builtin(const std::string& file) {
  return file.rfind("builtin:", 0) == 0 ? file.substr(8) : "";
}

Json geometry_json(const RobotModel& model) {
  const auto& spec = model.spec();
  Json anchors = Json::array();
  for (const auto& a : model.anchors()) {
    anchors.push_back({{"name", a.name}, {"p", {a.p_W.x(), a.p_W.y(), a.p_W.z()}}});
  }
  Json segments = Json::array();
  for (const auto& run : spec.runs) {
    std::set<int> seen;  // a doubled rope lists a segment twice: draw it once per run
    for (const int j : run.segments) {
      if (!seen.insert(j).second) continue;
      const Segment& s = spec.segments[static_cast<std::size_t>(j)];
      segments.push_back({{"name", s.name},
                          {"anchor", s.anchor},
                          {"attachment", {s.p_AC.x(), s.p_AC.y(), s.p_AC.z()}},
                          {"run", run.name},
                          {"tension_column", "T_" + run.name + "[N]"}});
    }
  }
  return {{"box", {{"d", model.box().d}, {"s", model.box().s}, {"v", model.box().v}}},
          {"anchors", anchors},
          {"segments", segments},
          {"carrier_columns", {"x[m]", "y[m]", "z[m]"}},
          {"reference_columns", {"x_ref[m]", "y_ref[m]", "z_ref[m]"}},
          {"min_tension", spec.min_tension}};
}

Json vec3_json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

// A general robot: one segment per cable (its attachment b_j in the carrier frame, its force
// column F_<cable>[N]) and the body: the carrier's points in its frame, placed at each sample by
// the pose columns (R = Rz(yaw) Ry(pitch) Rx(roll), docs/conventions.md sec. 7).
Json robot_geometry_json(const CableRobot& robot) {
  Json anchors = Json::array();
  for (const auto& a : robot.anchors())
    anchors.push_back({{"name", a.name}, {"p", vec3_json(a.p_W)}});
  Json segments = Json::array();
  const CableSet& cables = robot.cables();
  for (int c = 0; c < robot.num_cables(); ++c) {
    const std::string& name = robot.cable_name(c);
    segments.push_back({{"name", name},
                        {"anchor", robot.cable_anchor(c)},
                        {"attachment", vec3_json(cables.attachments.col(c))},
                        {"run", name},
                        {"tension_column", "F_" + name + "[N]"}});
  }
  const Vec6 reference = xyz_rpy_from_pose(robot.reference_pose());
  Json body = {
      {"rigid", robot.is_rigid_body()},
      {"dof", robot.dof()},
      {"mass", robot.mass()},
      {"center_of_mass", vec3_json(robot.center_of_mass())},
      {"reference_orientation", {reference(3), reference(4), reference(5)}},
      {"orientation_columns", {"roll[rad]", "pitch[rad]", "yaw[rad]"}},
      {"camera_columns", {"camera_x[m]", "camera_y[m]", "camera_z[m]"}},
      {"camera_reference_columns", {"camera_x_ref[m]", "camera_y_ref[m]", "camera_z_ref[m]"}}};
  return {{"box", {{"d", robot.box().d}, {"s", robot.box().s}, {"v", robot.box().v}}},
          {"anchors", anchors},
          {"segments", segments},
          {"carrier_columns", {"x[m]", "y[m]", "z[m]"}},
          {"reference_columns", {"x_ref[m]", "y_ref[m]", "z_ref[m]"}},
          {"min_tension", robot.min_tension()},
          {"max_tension", robot.max_tension()},
          {"body", body}};
}

Json winch_json(const std::string& scenario_text, const std::string& file) {
  const YAML::Node root = load_yaml(scenario_text, file);
  const YAML::Node winch = root.IsMap() ? root["winch"] : YAML::Node();
  if (!winch || !winch.IsMap() || !winch["type"] || !winch["type"].IsScalar()) {
    throw FileError({{file, 1, 1, "winch", "the CWU scenario has no winch block with a type"}});
  }
  const YAML::Node load = root["load"];
  Json mass = nullptr;
  if (load && load.IsMap() && load["mass"]) mass = yaml_to_json(load["mass"]);
  return {
      {"type", winch["type"].Scalar()}, {"parameters", yaml_to_json(winch)}, {"load_mass", mass}};
}

// One result folder: summary, decimated columns, events, sources, geometry or winch. The summary
// is checked first, then the sources (the model gives the series' header), then the series in
// one pass against the summary's series block.
Json run_json(const std::string& dir, ReportKind kind, const ReportOptions& options) {
  const std::string summary_path = path_in(dir, "summary.json");
  Json summary = read_json_object(summary_path);
  const bool cwu = kind == ReportKind::kCwu;
  const SummaryKind summary_kind = cwu                          ? SummaryKind::kCwu
                                   : kind == ReportKind::kRobot ? SummaryKind::kRobot
                                                                : SummaryKind::kSimulate;
  const SeriesClaim claim = check_summary(summary, summary_path, summary_kind);

  Json run;
  run["name"] = fs::path(dir).lexically_normal().filename().string();
  if (run["name"].get<std::string>().empty()) {
    run["name"] = fs::path(dir).lexically_normal().parent_path().filename().string();
  }
  SeriesCheck check;
  if (cwu) {
    const std::string name = strip_builtin(string_or(summary, "file"));
    const SourceText scenario =
        source_text(dir, "scenario.yaml", name, builtin_cwu_scenario_text(name), "CWU scenario");
    run["model_yaml"] = "";
    run["scenario_yaml"] = scenario.text;
    run["geometry"] = nullptr;
    run["winch"] = winch_json(scenario.text, scenario.file);
    check.header = cwu_csv_header();
    check.text_columns = {"phase"};
  } else if (kind == ReportKind::kRobot) {
    const std::string scenario_name = strip_builtin(string_or(summary, "scenario_file"));
    const std::string model_name = string_or(summary, "model");
    const SourceText scenario = source_text(dir, "scenario.yaml", scenario_name,
                                            builtin_scenario_text(scenario_name), "scenario");
    const SourceText model =
        source_text(dir, "model.yaml", model_name, builtin_model_text(model_name), "model");
    const CableRobot robot = parse_cable_robot(model.text, model.file);
    run["model_yaml"] = model.text;
    run["scenario_yaml"] = scenario.text;
    run["geometry"] = robot_geometry_json(robot);
    run["winch"] = nullptr;
    check.header = robot_timeseries_header(robot);
  } else {
    const std::string scenario_name = strip_builtin(string_or(summary, "scenario_file"));
    const std::string model_name = string_or(summary, "model");
    const SourceText scenario = source_text(dir, "scenario.yaml", scenario_name,
                                            builtin_scenario_text(scenario_name), "scenario");
    const SourceText model =
        source_text(dir, "model.yaml", model_name, builtin_model_text(model_name), "model");
    const RobotModel robot = parse_model(model.text, model.file);
    run["model_yaml"] = model.text;
    run["scenario_yaml"] = scenario.text;
    run["geometry"] = geometry_json(robot);
    run["winch"] = nullptr;
    check.header = timeseries_header(robot);
    // a tracking run (cdprsim track) ends its rows with the tracker's columns
    if (summary.contains("tracking")) {
      for (const auto& c : Tracker::column_names()) check.header += "," + c;
    }
    check.unbounded_columns = timeseries_unbounded_columns(robot);
  }

  const auto n = static_cast<std::size_t>(claim.rows);
  const auto max_samples = static_cast<std::size_t>(std::max(2, options.max_samples));
  std::size_t stride = 1;
  if (n > max_samples) stride = (n - 1 + max_samples - 2) / (max_samples - 1);
  SeriesData series = read_run_series(path_in(dir, "timeseries.csv"), check, claim, stride);

  run["summary"] = summary;
  run["columns"] = std::move(series.columns);
  run["data"] = std::move(series.data);
  run["text_columns"] = std::move(series.text_columns);
  run["stride"] = stride;
  run["events"] = std::move(series.events);
  // the keys in the order the browser side has always received them
  Json ordered;
  for (const char* key : {"name", "summary", "columns", "data", "text_columns", "stride", "events",
                          "model_yaml", "scenario_yaml", "geometry", "winch"}) {
    ordered[key] = std::move(run[key]);
  }
  return ordered;
}

// uPlot's banner comment holds the project's web address; the report must hold none, and its
// name, version and licence are in the Licences block.
std::string_view without_banner(std::string_view js) {
  if (js.rfind("/*!", 0) == 0) {
    const std::size_t end = js.find("*/");
    if (end != std::string_view::npos) js.remove_prefix(end + 2);
    while (!js.empty() && (js.front() == '\n' || js.front() == '\r')) js.remove_prefix(1);
  }
  return js;
}

std::string title_of(ReportKind kind, const Json& runs) {
  if (kind == ReportKind::kCompare) {
    // the configurations and maps in run order, each once: "cpr-a, cpr-b (exact, seed_adapted)"
    std::vector<std::string> models, mappings;
    for (const auto& run : runs) {
      const Json& s = run.at("summary");
      for (auto [list, key] :
           {std::pair{&models, "model"}, std::pair{&mappings, "moment_mapping"}}) {
        const std::string value = string_or(s, key, "?");
        if (std::find(list->begin(), list->end(), value) == list->end()) list->push_back(value);
      }
    }
    return fmt::format("cdprsim compare: {} ({})", fmt::join(models, ", "),
                       fmt::join(mappings, ", "));
  }
  const Json& s = runs.at(0).at("summary");
  if (kind == ReportKind::kRobot) {
    const auto count = [&](const char* key) {
      const auto it = s.find(key);
      return it != s.end() && it->is_number_integer() ? it->dump() : std::string("?");
    };
    return fmt::format("cdprsim simulate: {} ({}, {}-DOF, {} cables, {} winches)",
                       string_or(s, "scenario", "?"), string_or(s, "model", "?"), count("dof"),
                       count("cables"), count("winches"));
  }
  if (kind == ReportKind::kCwu) {
    return fmt::format("cdprsim cwu: {} ({} winch)", string_or(s, "scenario", "?"),
                       string_or(s, "winch_type", "?"));
  }
  return fmt::format("cdprsim simulate: {} ({}, {})", string_or(s, "scenario", "?"),
                     string_or(s, "model", "?"), string_or(s, "moment_mapping", "?"));
}

}  // namespace

std::string_view to_string(ReportKind kind) noexcept {
  switch (kind) {
    case ReportKind::kSimulate:
      return "simulate";
    case ReportKind::kCompare:
      return "compare";
    case ReportKind::kCwu:
      return "cwu";
    case ReportKind::kRobot:
      return "robot";
    case ReportKind::kSweep:
      return "sweep";
  }
  return "simulate";
}

ReportKind detect_report_kind(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw FileError({{dir, 1, 1, "(root)", "no such result folder"}});
  if (!fs::is_directory(dir, ec)) {
    throw FileError({{dir, 1, 1, "(root)", "not a folder (give the folder a run wrote)"}});
  }
  if (fs::exists(path_in(dir, "index.json"), ec) &&
      read_json_object(path_in(dir, "index.json")).value("kind", "") == "sweep") {
    return ReportKind::kSweep;
  }
  if (fs::exists(path_in(dir, "comparison.json"), ec)) return ReportKind::kCompare;
  const std::string summary = path_in(dir, "summary.json");
  if (!fs::exists(summary, ec)) {
    throw FileError({{summary, 1, 1, "(root)",
                      "missing file: not a result folder of simulate, compare or cwu (it holds "
                      "neither summary.json nor comparison.json)"}});
  }
  const Json object = read_json_object(summary);
  if (const auto it = object.find("kind"); it != object.end()) {
    if (*it == "robot") return ReportKind::kRobot;
    throw FileError({{summary, 1, 1, "kind",
                      fmt::format("unknown result kind {}: this cdprsim reports \"robot\" "
                                  "folders (and folders without a kind: simulate, cwu)",
                                  it->dump())}});
  }
  return object.contains("winch_type") ? ReportKind::kCwu : ReportKind::kSimulate;
}

Json report_data(const std::string& dir, const ReportOptions& options) {
  const ReportKind kind = detect_report_kind(dir);
  Json comparison = nullptr;
  Json runs = Json::array();
  if (kind == ReportKind::kCompare) {
    const std::string path = path_in(dir, "comparison.json");
    comparison = read_json_object(path);
    for (const std::string_view key : required_comparison_keys()) {
      if (!comparison.contains(key)) {
        throw FileError({{path, 1, 1, std::string(key), "missing required key"}});
      }
    }
    if (!comparison["rows"].is_array()) {
      throw FileError({{path, 1, 1, "rows", "expected an array of runs"}});
    }
    for (std::size_t k = 0; k < comparison["rows"].size(); ++k) {
      const Json& row = comparison["rows"][k];
      const std::string folder = row.is_object() ? string_or(row, "folder") : "";
      if (folder.empty()) {
        throw FileError({{path, 1, 1, fmt::format("rows[{}].folder", k), "missing run folder"}});
      }
      // the folder as written may be relative to where compare ran: its name is under DIR
      runs.push_back(run_json(path_in(dir, fs::path(folder).filename().string().c_str()),
                              ReportKind::kSimulate, options));
    }
  } else if (kind != ReportKind::kSweep) {
    runs.push_back(run_json(dir, kind, options));
  }
  Json out;
  out["format"] = kReportFormat;
  out["kind"] = to_string(kind);
  Json sweep = kind == ReportKind::kSweep ? sweep_report_json(dir) : Json();
  out["title"] =
      kind == ReportKind::kSweep
          ? fmt::format("cdprsim sweep: {} ({} runs on {})",
                        sweep["index"]["study"].value("name", "?"), sweep["index"].value("runs", 0),
                        sweep["index"]["study"].value("base", "?"))
          : title_of(kind, runs);
  out["generator"] = std::string("cdprsim ") + kVersion;
  out["source_folder"] = dir;
  out["max_samples"] = options.max_samples;
  out["comparison"] = std::move(comparison);
  out["runs"] = std::move(runs);
  if (kind == ReportKind::kSweep) out["sweep"] = std::move(sweep);
  return out;
}

std::string report_licences() {
  const Json package = Json::parse(web_asset("uplot-package.json"), nullptr, false);
  const std::string name = package.is_object() ? string_or(package, "name", "uplot") : "uplot";
  const std::string version = package.is_object() ? string_or(package, "version", "?") : "?";
  return fmt::format("{} {}\n\n{}", name, version, web_asset("uplot-LICENSE"));
}

std::string report_html(const Json& data) {
  const std::string title = string_or(data, "title", "cdprsim report");
  // invalid UTF-8 (e.g. in a YAML comment) is replaced, not thrown
  const std::string json = data.dump(-1, ' ', false, Json::error_handler_t::replace);
  std::string html;
  html.reserve(json.size() + 200000);
  html += "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>";
  html += html_escape(title);
  html += "</title>\n<style>";
  html += web_asset("uPlot.min.css");
  html += "\n";
  html += web_asset("report.css");
  html += "</style>\n</head><body>\n<div id=\"cdpr-app\"></div>\n";
  html += "<script type=\"application/json\" id=\"cdpr-data\">";
  html += escape_script_text(json);
  html += "</script>\n<script type=\"text/plain\" id=\"cdpr-licenses\">";
  html += escape_script_text(report_licences());
  html += "</script>\n<script>";
  html += without_banner(web_asset("uPlot.iife.min.js"));
  html += "</script>\n<script>";
  html += web_asset("dom.js");
  html += "</script>\n<script>";
  html += web_asset("report.js");
  html += "</script>\n</body></html>\n";
  return html;
}

void write_text_file(const std::string& path, std::string_view text) {
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  std::ofstream out(path, std::ios::binary);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) throw FileError({{path, 1, 1, "(root)", "cannot write the file"}});
}

}  // namespace cdpr::io
