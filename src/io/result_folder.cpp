// Result folders: ownership, the marker, atomic summaries, safe names, required keys.
#include "cdpr/io/result_folder.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "cdpr/io/model_io.hpp"
#include "cdpr/version.hpp"

namespace cdpr::io {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw FileError({{path, 1, 1, "(root)", what + ": " + std::strerror(errno)}});
}

bool names_a_version(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return false;
  if (fs::file_size(file, ec) > kMaxFileSize) return false;
  const nlohmann::json j = nlohmann::json::parse(read_text_file(file.string()), nullptr, false);
  return j.is_object() && j.contains("cdprsim_version");
}

}  // namespace

bool is_result_folder(const std::string& dir) {
  std::error_code ec;
  const fs::path d(dir);
  return fs::exists(d / kResultMarker, ec) || names_a_version(d / "summary.json") ||
         names_a_version(d / "comparison.json");
}

void prepare_result_folder(const std::string& dir, bool force,
                           std::span<const std::string_view> stale) {
  std::error_code ec;
  const fs::path d(dir);
  if (fs::exists(d, ec)) {
    if (!fs::is_directory(d, ec)) {
      throw FolderRefused(fmt::format("{}: the output path exists and is not a folder", dir));
    }
    if (!fs::is_empty(d, ec) && !is_result_folder(dir) && !force) {
      throw FolderRefused(fmt::format(
          "{}: refusing to write into a folder that is not empty and is not a cdprsim result "
          "(no {} marker); its files could be overwritten. Give an empty or new --out folder, "
          "or --force to write into it anyway",
          dir, kResultMarker));
    }
  }
  fs::create_directories(d, ec);
  if (ec) throw FileError({{dir, 1, 1, "(root)", "cannot create the directory: " + ec.message()}});
  for (const std::string_view name : stale) {
    fs::remove(d / name, ec);
    if (ec)
      throw FileError({{(d / name).string(), 1, 1, "(root)", "cannot remove the stale file"}});
  }
  write_file((d / kResultMarker).string(),
             fmt::format("cdprsim {} result folder: cdprsim may replace the files it wrote "
                         "here.\n",
                         kVersion));
}

void write_file(const std::string& path, std::string_view text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) fail(path, "cannot write the file");
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) fail(path, "cannot write the file");
}

void write_file_atomic(const std::string& path, std::string_view text) {
  const std::string temp = fmt::format("{}.tmp-{}", path, ::getpid());
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (f == nullptr) fail(temp, "cannot write the file");
  // No fsync: it cost 0.2 to 14 ms a run here, and it is not what keeps a folder honest. After
  // a crash a summary whose series did not reach the disk fails its rows, bytes and CRC-32
  // check, and a summary that did not reach it fails to parse: `report` refuses both.
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  ok = std::fclose(f) == 0 && ok;
  if (!ok) {
    std::remove(temp.c_str());
    fail(temp, "cannot write the file");
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    fail(path, "cannot rename the temporary file over the file");
  }
}

std::string safe_path_component(std::string_view name) {
  std::string out;
  for (const char c : name.substr(0, 100)) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '_' || c == '-';
    out += plain ? c : '_';
  }
  for (char& c : out) {
    if (c != '.') break;
    c = '_';
  }
  for (auto it = out.rbegin(); it != out.rend() && *it == '.'; ++it) *it = '_';
  if (out.empty()) return "_";
  // Windows device names, also with an extension ("nul.txt")
  std::string stem = out.substr(0, out.find('.'));
  std::transform(stem.begin(), stem.end(), stem.begin(),
                 [](char c) { return static_cast<char>(c >= 'a' && c <= 'z' ? c - 32 : c); });
  static constexpr std::array<std::string_view, 4> kDevices = {"CON", "PRN", "AUX", "NUL"};
  const bool numbered = stem.size() == 4 &&
                        (stem.rfind("COM", 0) == 0 || stem.rfind("LPT", 0) == 0) &&
                        stem[3] >= '0' && stem[3] <= '9';
  if (numbered || std::find(kDevices.begin(), kDevices.end(), stem) != kDevices.end()) {
    out.insert(out.begin(), '_');
  }
  return out;
}

std::span<const std::string_view> required_summary_keys(SummaryKind kind) {
  static constexpr std::array<std::string_view, 17> kSimulate = {
      "cdprsim_version", "scenario",    "scenario_file",     "model",
      "moment_mapping",  "status",      "carrier_error_max", "carrier_error_rms",
      "motor_error_max", "voltage_max", "tension_min",       "tension_max",
      "events",          "steps",       "samples",           "simulated_time_s",
      "series"};
  static constexpr std::array<std::string_view, 10> kCwu = {
      "cdprsim_version", "scenario", "status",      "winch_type", "theta_total",
      "theta_dot_max",   "phases",   "voltage_max", "events",     "series"};
  static constexpr std::array<std::string_view, 25> kRobot = {"cdprsim_version",
                                                              "kind",
                                                              "scenario",
                                                              "scenario_file",
                                                              "model",
                                                              "dof",
                                                              "cables",
                                                              "winches",
                                                              "status",
                                                              "position_error_max",
                                                              "orientation_error_max",
                                                              "tilt_max",
                                                              "camera_error_max",
                                                              "center_of_mass",
                                                              "voltage_max",
                                                              "current_max",
                                                              "tension_min",
                                                              "tension_max",
                                                              "tension_bounds",
                                                              "events",
                                                              "energy",
                                                              "steps",
                                                              "samples",
                                                              "simulated_time_s",
                                                              "series"};
  // run_choose_task() and workspace_summary_json(): every key in every summary
  static constexpr std::array<std::string_view, 24> kChoose = {"cdprsim_version",
                                                               "kind",
                                                               "task",
                                                               "task_source",
                                                               "description",
                                                               "model",
                                                               "control_law",
                                                               "payload_mass_kg",
                                                               "required_box_m",
                                                               "min_fraction",
                                                               "v_max_m_per_s",
                                                               "a_max_m_per_s2",
                                                               "supply_voltage_V",
                                                               "resolution",
                                                               "candidates",
                                                               "feasible",
                                                               "ranking",
                                                               "pareto_front",
                                                               "power_comparison",
                                                               "by_motor",
                                                               "chosen",
                                                               "threads",
                                                               "files",
                                                               "status"};
  static constexpr std::array<std::string_view, 28> kWorkspace = {"cdprsim_version",
                                                                  "model",
                                                                  "model_source",
                                                                  "carrier",
                                                                  "dof",
                                                                  "runs",
                                                                  "resolution",
                                                                  "grid",
                                                                  "anchors",
                                                                  "orientation_rpy_rad",
                                                                  "wrench_box",
                                                                  "tension_bounds",
                                                                  "max_condition",
                                                                  "points",
                                                                  "counts",
                                                                  "volume_m3",
                                                                  "fraction",
                                                                  "actuator",
                                                                  "inscribed_box",
                                                                  "inscribed_box_actuator",
                                                                  "binding",
                                                                  "binding_vertices",
                                                                  "actuator_binding",
                                                                  "threads",
                                                                  "wall_time_s",
                                                                  "points_per_s",
                                                                  "files",
                                                                  "status"};
  switch (kind) {
    case SummaryKind::kCwu:
      return kCwu;
    case SummaryKind::kRobot:
      return kRobot;
    case SummaryKind::kChoose:
      return kChoose;
    case SummaryKind::kWorkspace:
      return kWorkspace;
    case SummaryKind::kSimulate:
      break;
  }
  return kSimulate;
}

std::span<const std::string_view> summary_keys(SummaryKind kind) {
  // the keys summary_json() and robot_summary_json() write beyond the required ones, the last
  // ones only for some runs (sweep_test checks the whole lists against real runs' summaries)
  static constexpr std::string_view kSimulateMore[] = {"scenario_hash",
                                                       "model_hash",
                                                       "t_carrier_error_max",
                                                       "current_max",
                                                       "t_tension_min",
                                                       "t_tension_max",
                                                       "event_detail",
                                                       "pretension",
                                                       "limits",
                                                       "rhs_evaluations",
                                                       "step_points",
                                                       "wall_time_s",
                                                       "realtime_factor",
                                                       "energy",
                                                       "gear_efficiency",
                                                       "initial_state",
                                                       "reference",
                                                       "closed_loop_modes",
                                                       "actuators",
                                                       "constant_drum_comparison",
                                                       "stop",
                                                       "blow_up"};
  static constexpr std::string_view kRobotMore[] = {"scenario_hash",
                                                    "model_hash",
                                                    "control_law",
                                                    "t_position_error_max",
                                                    "t_orientation_error_max",
                                                    "t_tilt_max",
                                                    "t_camera_error_max",
                                                    "limits",
                                                    "event_detail",
                                                    "quaternion_norm_error_max",
                                                    "step_points",
                                                    "wall_time_s",
                                                    "realtime_factor",
                                                    "stop",
                                                    "point_mass_comparison"};
  const auto join = [](SummaryKind k, std::span<const std::string_view> more) {
    const auto required = required_summary_keys(k);
    std::vector<std::string_view> keys(required.begin(), required.end());
    keys.insert(keys.end(), more.begin(), more.end());
    return keys;
  };
  // cwu_summary_json()'s keys beyond the required ones (`message` and `seed_comparison` of some
  // runs only)
  static constexpr std::string_view kCwuMore[] = {
      "file",       "form",        "message",        "R_initial",       "R_final",
      "torque_max", "current_max", "load_error_max", "theta_error_max", "units",
      "limits",     "energy",      "steps",          "wall_time_s",     "reference",
      "response",   "actuator",    "seed_comparison"};
  static const std::vector<std::string_view> simulate = join(SummaryKind::kSimulate, kSimulateMore);
  static const std::vector<std::string_view> cwu = join(SummaryKind::kCwu, kCwuMore);
  static const std::vector<std::string_view> robot = join(SummaryKind::kRobot, kRobotMore);
  switch (kind) {
    case SummaryKind::kSimulate:
      return simulate;
    case SummaryKind::kRobot:
      return robot;
    case SummaryKind::kChoose:
    case SummaryKind::kWorkspace:
      return required_summary_keys(kind);
    case SummaryKind::kCwu:
      break;
  }
  return cwu;
}

std::span<const std::string_view> required_summary_keys(bool cwu) {
  return required_summary_keys(cwu ? SummaryKind::kCwu : SummaryKind::kSimulate);
}

std::span<const std::string_view> required_comparison_keys() {
  static constexpr std::array<std::string_view, 2> kKeys = {"cdprsim_version", "rows"};
  return kKeys;
}

std::span<const std::string_view> required_series_keys() {
  static constexpr std::array<std::string_view, 4> kKeys = {"file", "rows", "bytes", "crc32"};
  return kKeys;
}

}  // namespace cdpr::io
