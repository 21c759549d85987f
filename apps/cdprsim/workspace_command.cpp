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
#include <tuple>
#include <vector>

#include <fmt/core.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cdpr/error.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/io/workspace_run.hpp"
#include "cdpr/statics/wrench_workspace.hpp"
#include "cdpr/version.hpp"
#include "exit_codes.hpp"
#include "interrupt.hpp"

namespace cdpr::cli {
namespace {

using Json = nlohmann::ordered_json;

struct Options {
  std::string model;
  int resolution{21};
  std::vector<double> wrench_box;
  std::vector<double> orientation;
  std::string out;
  bool force{false};
  bool json{false};
  int threads{0};
  // the actuator criterion
  std::string scenario;
  std::optional<double> v_max, a_max;
  std::vector<double> directions;  // DX DY DZ per --direction
};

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
  if (r.actuator_evaluated) row("actuator", r.actuator);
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
  if (r.actuator_evaluated && !s["actuator_binding"]["limits"].empty()) {
    fmt::print("actuator binding:");
    for (const auto& [name, count] : s["actuator_binding"]["limits"].items()) {
      fmt::print(" {} {}", io::escape_text(name), count.get<std::size_t>());
    }
    fmt::print("\n");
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
  io::WorkspaceRequest request;
  request.model = o.model;
  request.scenario = o.scenario;
  request.resolution = o.resolution;
  request.wrench_box = o.wrench_box;
  request.orientation = o.orientation;
  request.v_max = o.v_max;
  request.a_max = o.a_max;
  request.directions = o.directions;
  request.threads = o.threads;
  io::WorkspaceSetup setup;
  try {
    io::prepare_workspace(request, setup);
  } catch (const InvalidArgument& e) {
    fmt::print(stderr, "cdprsim workspace: {}\n", e.what());
    return kExitUsage;
  }
  const InterruptGuard guard;
  io::WorkspaceRun run;
  try {
    run = io::run_workspace(setup, o.out, o.force, &InterruptGuard::flag());
  } catch (const InvalidArgument& e) {
    fmt::print(stderr, "cdprsim {}\n", io::escape_text(e.what()));
    return kExitUsage;
  }
  if (run.interrupted) {
    fmt::print(stderr, "cdprsim workspace: interrupted; no summary written\n");
    return kExitInterrupted;
  }
  if (o.json) {
    fmt::print("{}\n", run.summary.dump(2));
  } else {
    print_text(setup.any->robot, run.result, run.summary);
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
  ws->add_option("--scenario", o->scenario,
                 "Actuator criterion with this scenario's drives (built-in name or path); its "
                 "reference's peak speed and acceleration and its disturbance's peak force are "
                 "the defaults of --v-max, --a-max and --wrench-box");
  ws->add_option("--v-max", o->v_max, "Actuator criterion: carrier speed to move with [m/s]");
  ws->add_option("--a-max", o->a_max,
                 "Actuator criterion: carrier acceleration to move with [m/s^2]");
  ws->add_option("--direction", o->directions,
                 "Actuator criterion: a direction of motion DX DY DZ (repeatable; each also "
                 "reversed; default: the 26 grid directions)")
      ->expected(3)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  return WorkspaceCommand{ws, [o]() { return run_workspace(*o); }};
}

}  // namespace cdpr::cli
