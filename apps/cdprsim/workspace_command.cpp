// workspace: the wrench-feasible and wrench-closure workspace of any model on a grid.
#include "workspace_command.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cdpr/error.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/statics/wrench_workspace.hpp"
#include "cdpr/version.hpp"
#include "exit_codes.hpp"
#include "interrupt.hpp"

namespace cdpr::cli {
namespace {

using Json = nlohmann::ordered_json;

// Largest wrench-box half-width and orientation angle accepted: far beyond any rig, far below
// the overflow of the products formed (as the other commands bound their numbers).
constexpr double kMaxHalfWidth = 1e9;  // [N, N m]
constexpr double kMaxAngle = 1e3;      // [rad]
constexpr int kMaxThreads = 1024;

// Files a workspace run writes: removed first when an earlier result is replaced (the summary
// first, so that the folder stops being a result at once).
constexpr std::string_view kStale[] = {"summary.json", "points.csv"};

struct Options {
  std::string model;
  int resolution{21};
  std::vector<double> wrench_box;
  std::vector<double> orientation;
  std::string out;
  bool force{false};
  bool json{false};
  int threads{0};
};

Json vec_json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

// A number JSON can hold: +-inf becomes null.
Json finite_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

std::string check_numbers(const char* option, const std::vector<double>& values, double max,
                          bool nonnegative) {
  for (const double x : values) {
    if (!std::isfinite(x)) {
      return fmt::format("cdprsim workspace: {} must be finite numbers, got {}", option, x);
    }
    if (nonnegative && x < 0.0) {
      return fmt::format("cdprsim workspace: {} are half-widths and must be >= 0, got {:g}", option,
                         x);
    }
    if (std::abs(x) > max) {
      return fmt::format(
          "cdprsim workspace: {}: {:g} is out of range: the magnitude must not "
          "exceed {:g}",
          option, x, max);
    }
  }
  return "";
}

// A CSV cell: quoted when it holds a separator, a quote or a line break (model names may).
std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// points.csv, streamed in blocks (a 201^3 grid is about 8e6 rows).
void write_points(const std::string& path, const CableRobot& robot,
                  const WrenchWorkspaceResult& result, const Vec6& half_widths) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  const auto fail = [&path]() {
    throw io::FileError(
        {{path, 1, 1, "(root)", std::string("cannot write the file: ") + std::strerror(errno)}});
  };
  if (f == nullptr) fail();
  // one text per distinct binding (kind, index, vertex)
  std::map<int, std::string> texts;
  fmt::memory_buffer buffer;
  fmt::format_to(std::back_inserter(buffer),
                 "x[m],y[m],z[m],kinematic,wrench_feasible,wrench_closure,binding\n");
  bool ok = true;
  const std::size_t M = static_cast<std::size_t>(result.resolution);
  for (std::size_t i = 0; i < result.points.size() && ok; ++i) {
    const WrenchWorkspacePoint& p = result.points[i];
    const int key = (static_cast<int>(p.binding) << 16) | ((p.index + 1) << 8) | (p.vertex + 1);
    auto it = texts.find(key);
    if (it == texts.end()) {
      it = texts.emplace(key, csv_cell(binding_text(robot, p, half_widths))).first;
    }
    const Vec3 x = result.position(static_cast<int>(i % M), static_cast<int>((i / M) % M),
                                   static_cast<int>(i / (M * M)));
    // 9 digits: far below any grid step, and half the bytes of round-trip digits
    fmt::format_to(std::back_inserter(buffer), "{:.9g},{:.9g},{:.9g},{:d},{:d},{:d},{}\n", x.x(),
                   x.y(), x.z(), p.kinematic ? 1 : 0, p.wrench_feasible ? 1 : 0,
                   p.wrench_closure ? 1 : 0, it->second);
    if (buffer.size() > (1u << 20) || i + 1 == result.points.size()) {
      ok = std::fwrite(buffer.data(), 1, buffer.size(), f) == buffer.size();
      buffer.clear();
    }
  }
  if (result.points.empty()) ok = std::fwrite(buffer.data(), 1, buffer.size(), f) == buffer.size();
  if (std::fclose(f) != 0 || !ok) fail();
}

Json summary_json(const std::string& source, const CableRobot& robot,
                  const WrenchWorkspaceResult& r, const Vec6& half_widths, double max_condition,
                  const std::string& points_file) {
  Json s;
  s["cdprsim_version"] = kVersion;
  s["model"] = robot.name();
  s["model_source"] = source;
  s["carrier"] = robot.is_rigid_body() ? "rigid_body" : "point_mass";
  s["dof"] = r.dof;
  s["runs"] = robot.num_runs();
  s["resolution"] = r.resolution;
  s["grid"] = Json{{"layout", "cell centres, x fastest"},
                   {"lower_m", vec_json(r.lower)},
                   {"cell_m", vec_json(r.cell)}};
  s["orientation_rpy_rad"] = robot.is_rigid_body() ? vec_json(r.orientation) : Json(nullptr);
  Json widths = Json::array();
  for (int i = 0; i < 6; ++i) widths.push_back(half_widths(i));
  s["wrench_box"] = Json{{"half_widths", widths}, {"vertices", r.wrench_vertices}};
  s["tension_bounds"] = Json::array({r.min_tension, finite_or_null(r.max_tension)});
  s["max_condition"] = max_condition;
  s["points"] = r.points.size();
  s["counts"] = Json{{"kinematic", r.kinematic.points},
                     {"wrench_feasible", r.wrench_feasible.points},
                     {"wrench_closure", r.wrench_closure.points}};
  const Box& box = robot.box();
  s["volume_m3"] = Json{{"frame_box", box.d * box.s * box.v},
                        {"kinematic", r.kinematic.volume_m3},
                        {"wrench_feasible", r.wrench_feasible.volume_m3},
                        {"wrench_closure", r.wrench_closure.volume_m3}};
  // issue 12's keys: `static` is the wrench-feasible criterion; `actuator` needs a scenario's
  // drives and is not evaluated here
  s["fraction"] = Json{{"kinematic", r.kinematic.fraction},
                       {"static", r.wrench_feasible.fraction},
                       {"wrench_feasible", r.wrench_feasible.fraction},
                       {"wrench_closure", r.wrench_closure.fraction},
                       {"actuator", nullptr}};
  if (r.inscribed.found) {
    const InscribedBox& b = r.inscribed;
    s["inscribed_box"] = Json{{"criterion", "wrench_feasible"},
                              {"min_m", vec_json(b.min_point)},
                              {"max_m", vec_json(b.max_point)},
                              {"points", Json::array({b.count[0], b.count[1], b.count[2]})},
                              {"volume_m3", b.volume_m3}};
  } else {
    s["inscribed_box"] = nullptr;
  }
  // counts per limit (kind and run or cable) and, for tension limits, per wrench-box vertex
  std::map<std::string, std::size_t> binding, vertices;
  std::map<int, std::string> texts;
  for (const WrenchWorkspacePoint& p : r.points) {
    if (p.binding == Binding::kNone) continue;
    const int key = (static_cast<int>(p.binding) << 16) | ((p.index + 1) << 8) | (p.vertex + 1);
    auto it = texts.find(key);
    if (it == texts.end()) it = texts.emplace(key, binding_text(robot, p, half_widths)).first;
    const std::size_t at = it->second.find('@');
    ++binding[it->second.substr(0, at)];
    if (at != std::string::npos) ++vertices[it->second.substr(at + 1)];
  }
  s["binding"] = binding;
  s["binding_vertices"] = vertices;
  s["threads"] = r.threads;
  s["wall_time_s"] = r.wall_time_s;
  s["points_per_s"] = r.wall_time_s > 0 ? Json(static_cast<double>(r.points.size()) / r.wall_time_s)
                                        : Json(nullptr);
  s["files"] = Json{{"points", points_file.empty() ? Json(nullptr) : Json(points_file)}};
  s["status"] = "complete";
  return s;
}

void print_text(const CableRobot& robot, const WrenchWorkspaceResult& r, const Json& s) {
  fmt::print("workspace of {} ({}, {} DOF, {} rope runs): {}^3 = {} points\n",
             io::escape_text(robot.name()), robot.is_rigid_body() ? "rigid body" : "point mass",
             r.dof, robot.num_runs(), r.resolution, r.points.size());
  if (robot.is_rigid_body()) {
    fmt::print("orientation rx ry rz = ({:.6f}, {:.6f}, {:.6f}) rad\n", r.orientation.x(),
               r.orientation.y(), r.orientation.z());
  }
  fmt::print("tension bounds [{:g}, {:g}] N per run, {} wrench-box vertex(es)\n", r.min_tension,
             r.max_tension, r.wrench_vertices);
  fmt::print("{:<16} {:>9} {:>13} {:>9}\n", "criterion", "points", "volume [m^3]", "fraction");
  const auto row = [](const char* name, const WorkspaceMeasure& m) {
    fmt::print("{:<16} {:>9} {:>13.6f} {:>9.4f}\n", name, m.points, m.volume_m3, m.fraction);
  };
  row("kinematic", r.kinematic);
  row("wrench_feasible", r.wrench_feasible);
  row("wrench_closure", r.wrench_closure);
  if (r.inscribed.found) {
    const InscribedBox& b = r.inscribed;
    fmt::print(
        "inscribed box (wrench-feasible): x [{:.4f}, {:.4f}] y [{:.4f}, {:.4f}] z [{:.4f}, "
        "{:.4f}] m, {} x {} x {} points, {:.6f} m^3\n",
        b.min_point.x(), b.max_point.x(), b.min_point.y(), b.max_point.y(), b.min_point.z(),
        b.max_point.z(), b.count[0], b.count[1], b.count[2], b.volume_m3);
  } else {
    fmt::print("inscribed box (wrench-feasible): none (no feasible point)\n");
  }
  if (!s["binding"].empty()) {
    fmt::print("binding:");
    for (const auto& [name, count] : s["binding"].items()) {
      fmt::print(" {} {}", io::escape_text(name), count.get<std::size_t>());
    }
    fmt::print("\n");
  }
  fmt::print("{:.3g} points/s on {} thread(s), {:.3f} s\n",
             r.wall_time_s > 0 ? static_cast<double>(r.points.size()) / r.wall_time_s : 0.0,
             r.threads, r.wall_time_s);
}

int run_workspace(const Options& o) {
  if (o.resolution < kMinWorkspaceResolution || o.resolution > kMaxWorkspaceResolution) {
    fmt::print(stderr, "cdprsim workspace: --resolution must be {}..{} points per axis, got {}\n",
               kMinWorkspaceResolution, kMaxWorkspaceResolution, o.resolution);
    return kExitUsage;
  }
  if (o.threads < 0 || o.threads > kMaxThreads) {
    fmt::print(stderr, "cdprsim workspace: --threads must be 0..{} (0: all cores), got {}\n",
               kMaxThreads, o.threads);
    return kExitUsage;
  }
  for (const std::string& error :
       {check_numbers("--wrench-box", o.wrench_box, kMaxHalfWidth, true),
        check_numbers("--orientation", o.orientation, kMaxAngle, false)}) {
    if (!error.empty()) {
      fmt::print(stderr, "{}\n", error);
      return kExitUsage;
    }
  }
  const io::AnyModel any = io::load_any_model(o.model);
  const CableRobot& robot = any.robot;
  WrenchWorkspaceOptions options;
  options.resolution = o.resolution;
  options.threads = o.threads;
  if (!o.wrench_box.empty()) {
    for (std::size_t i = 0; i < 6; ++i) {
      options.wrench_half_widths(static_cast<Eigen::Index>(i)) = o.wrench_box[i];
    }
    if (!robot.is_rigid_body() && options.wrench_half_widths.tail<3>().any()) {
      fmt::print(stderr,
                 "cdprsim workspace: model '{}' is a point-mass carrier, which takes no moment: "
                 "give --wrench-box FX FY FZ 0 0 0\n",
                 io::escape_text(robot.name()));
      return kExitUsage;
    }
  }
  if (!o.orientation.empty()) {
    if (!robot.is_rigid_body()) {
      fmt::print(stderr,
                 "cdprsim workspace: model '{}' is a point-mass carrier: --orientation applies "
                 "to rigid-body models only\n",
                 io::escape_text(robot.name()));
      return kExitUsage;
    }
    options.orientation = Vec3(o.orientation[0], o.orientation[1], o.orientation[2]);
  }

  if (!o.out.empty()) io::prepare_result_folder(o.out, o.force, kStale);
  const InterruptGuard guard;
  options.stop = &InterruptGuard::flag();
  WrenchWorkspaceResult result;
  try {
    result = evaluate_wrench_workspace(robot, options);
  } catch (const InvalidArgument& e) {
    fmt::print(stderr, "cdprsim {}\n", io::escape_text(e.what()));
    return kExitUsage;
  }
  if (result.interrupted) {
    fmt::print(stderr, "cdprsim workspace: interrupted; no summary written\n");
    return kExitInterrupted;
  }
  const std::string source =
      io::builtin_model_text(o.model).empty() ? o.model : "builtin:" + o.model;
  std::string points_file;
  if (!o.out.empty()) {
    points_file = "points.csv";
    write_points((std::filesystem::path(o.out) / points_file).string(), robot, result,
                 options.wrench_half_widths);
  }
  const Json summary = summary_json(source, robot, result, options.wrench_half_widths,
                                    options.max_condition, points_file);
  if (!o.out.empty()) {
    // last and atomically: the folder is a complete result only once this exists
    io::write_file_atomic((std::filesystem::path(o.out) / "summary.json").string(),
                          summary.dump(2) + "\n");
  }
  if (o.json) {
    fmt::print("{}\n", summary.dump(2));
  } else {
    print_text(robot, result, summary);
    if (!o.out.empty()) {
      fmt::print("results: {}/points.csv, {}/summary.json\n", io::escape_text(o.out),
                 io::escape_text(o.out));
    }
  }
  return kExitOk;
}

}  // namespace

WorkspaceCommand register_workspace_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* ws = app.add_subcommand(
      "workspace",
      "Wrench-feasible and wrench-closure workspace on a grid; write points.csv and summary.json");
  ws->add_option("MODEL", o->model, "Built-in model name or path")->required();
  ws->add_option("--resolution", o->resolution,
                 fmt::format("Grid points per axis, {}..{} (default 21)", kMinWorkspaceResolution,
                             kMaxWorkspaceResolution));
  ws->add_option("--wrench-box", o->wrench_box,
                 "Half-widths of the external wrench box about A, FX FY FZ [N] MX MY MZ [N m]: "
                 "every vertex (plus gravity) must be held (default: gravity only)")
      ->expected(6);
  ws->add_option("--orientation", o->orientation,
                 "Rigid body: carrier orientation RX RY RZ [rad], roll-pitch-yaw about fixed axes "
                 "(default: the model's reference orientation)")
      ->expected(3);
  ws->add_option("--out", o->out, "Output folder for points.csv and summary.json (default: none)");
  ws->add_flag("--force", o->force,
               "Write into a non-empty --out folder that is not a cdprsim result");
  ws->add_flag("--json", o->json, "Print the summary as JSON");
  ws->add_option("--threads", o->threads, "Worker threads (default 0: all cores)");
  return WorkspaceCommand{ws, [o]() { return run_workspace(*o); }};
}

}  // namespace cdpr::cli
