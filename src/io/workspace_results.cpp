// Workspace result folders: points.csv (streamed) and summary.json (last, atomically).
#include "cdpr/io/workspace_results.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "cdpr/io/csv_table.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/version.hpp"

namespace cdpr::io {
namespace {

using Json = nlohmann::ordered_json;

Json vec_json(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

// A number JSON can hold: +-inf becomes null.
Json finite_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

}  // namespace

// points.csv, streamed in blocks (a 201^3 grid is about 8e6 rows).
void write_workspace_points(const std::string& path, const CableRobot& robot,
                            const WrenchWorkspaceResult& result,
                            const WrenchWorkspaceEvaluator* evaluator, const Vec6& half_widths) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  const auto fail = [&path]() {
    throw FileError(
        {{path, 1, 1, "(root)", std::string("cannot write the file: ") + std::strerror(errno)}});
  };
  if (f == nullptr) fail();
  // one text per distinct binding (kind, index, vertex)
  std::map<int, std::string> texts;
  std::map<std::string, std::string> actuator_texts;
  const bool actuator = result.actuator_evaluated && evaluator != nullptr;
  fmt::memory_buffer buffer;
  fmt::format_to(std::back_inserter(buffer),
                 "x[m],y[m],z[m],kinematic,wrench_feasible,wrench_closure,binding{}\n",
                 actuator ? ",actuator,actuator_binding,actuator_ratio" : "");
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
    fmt::format_to(std::back_inserter(buffer), "{:.9g},{:.9g},{:.9g},{:d},{:d},{:d},{}", x.x(),
                   x.y(), x.z(), p.kinematic ? 1 : 0, p.wrench_feasible ? 1 : 0,
                   p.wrench_closure ? 1 : 0, it->second);
    if (actuator) {
      // the ratio is only meaningful where the criterion ran (wrench-feasible points)
      fmt::format_to(std::back_inserter(buffer), ",{:d},{},{}", p.actuator_feasible ? 1 : 0,
                     csv_cell(actuator_binding_text(robot, p, *evaluator, half_widths)),
                     p.wrench_feasible ? fmt::format("{:.6g}", p.actuator_ratio) : "");
    }
    fmt::format_to(std::back_inserter(buffer), "\n");
    if (buffer.size() > (1u << 20) || i + 1 == result.points.size()) {
      ok = std::fwrite(buffer.data(), 1, buffer.size(), f) == buffer.size();
      buffer.clear();
    }
  }
  if (result.points.empty()) ok = std::fwrite(buffer.data(), 1, buffer.size(), f) == buffer.size();
  if (std::fclose(f) != 0 || !ok) fail();
}

Json workspace_summary_json(const std::string& source, const CableRobot& robot,
                            const WrenchWorkspaceResult& r,
                            const WrenchWorkspaceEvaluator& evaluator, const Vec6& half_widths,
                            double max_condition, const std::string& points_file,
                            const Json& actuator_source) {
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
  // the anchors, for the report's 3-D view (the frame box is the grid's cells)
  Json anchors = Json::array();
  for (const Anchor& a : robot.anchors()) {
    anchors.push_back(Json{{"name", a.name}, {"p_m", vec_json(a.p_W)}});
  }
  s["anchors"] = anchors;
  s["orientation_rpy_rad"] = robot.is_rigid_body() ? vec_json(r.orientation) : Json(nullptr);
  Json widths = Json::array();
  for (int i = 0; i < 6; ++i) widths.push_back(half_widths(i));
  s["wrench_box"] = Json{{"half_widths", widths}, {"vertices", r.wrench_vertices}};
  s["tension_bounds"] = Json::array({r.min_tension, finite_or_null(r.max_tension)});
  s["max_condition"] = max_condition;
  s["points"] = r.points.size();
  const auto if_evaluated = [&r](auto value) {
    return r.actuator_evaluated ? Json(value) : Json(nullptr);
  };
  s["counts"] = Json{{"kinematic", r.kinematic.points},
                     {"wrench_feasible", r.wrench_feasible.points},
                     {"wrench_closure", r.wrench_closure.points},
                     {"actuator", if_evaluated(r.actuator.points)}};
  const Box& box = robot.box();
  s["volume_m3"] = Json{{"frame_box", box.d * box.s * box.v},
                        {"kinematic", r.kinematic.volume_m3},
                        {"wrench_feasible", r.wrench_feasible.volume_m3},
                        {"wrench_closure", r.wrench_closure.volume_m3},
                        {"actuator", if_evaluated(r.actuator.volume_m3)}};
  // issue 12's keys: `static` is the wrench-feasible criterion; `actuator` needs drives (a
  // scenario's, or the model's own) and is null without them
  s["fraction"] = Json{{"kinematic", r.kinematic.fraction},
                       {"static", r.wrench_feasible.fraction},
                       {"wrench_feasible", r.wrench_feasible.fraction},
                       {"wrench_closure", r.wrench_closure.fraction},
                       {"actuator", if_evaluated(r.actuator.fraction)}};
  s["actuator"] = actuator_source;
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
  if (r.actuator_evaluated && r.inscribed_actuator.found) {
    const InscribedBox& b = r.inscribed_actuator;
    s["inscribed_box_actuator"] =
        Json{{"criterion", "actuator"},
             {"min_m", vec_json(b.min_point)},
             {"max_m", vec_json(b.max_point)},
             {"points", Json::array({b.count[0], b.count[1], b.count[2]})},
             {"volume_m3", b.volume_m3}};
  } else {
    s["inscribed_box_actuator"] = nullptr;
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
  // actuator-infeasible points per limit and winch (LIMIT:WINCH), and per mode
  if (r.actuator_evaluated) {
    std::map<std::string, std::size_t> limits, modes;
    for (const WrenchWorkspacePoint& p : r.points) {
      if (!p.wrench_feasible || p.actuator_feasible) continue;
      const std::string text = actuator_binding_text(robot, p, evaluator, half_widths);
      ++limits[text.substr(0, text.find('@'))];
      ++modes[to_string(p.actuator_mode)];
    }
    s["actuator_binding"] = Json{{"limits", limits}, {"modes", modes}};
  } else {
    s["actuator_binding"] = nullptr;
  }
  s["threads"] = r.threads;
  s["wall_time_s"] = r.wall_time_s;
  s["points_per_s"] = r.wall_time_s > 0 ? Json(static_cast<double>(r.points.size()) / r.wall_time_s)
                                        : Json(nullptr);
  s["files"] = Json{{"points", points_file.empty() ? Json(nullptr) : Json(points_file)}};
  s["status"] = "complete";
  return s;
}

Json write_workspace_folder(const std::string& dir, const std::string& source,
                            const CableRobot& robot, const WrenchWorkspaceResult& result,
                            const WrenchWorkspaceEvaluator& evaluator,
                            const WrenchWorkspaceOptions& options, const Json& actuator_source) {
  write_workspace_points((std::filesystem::path(dir) / "points.csv").string(), robot, result,
                         &evaluator, options.wrench_half_widths);
  Json summary =
      workspace_summary_json(source, robot, result, evaluator, options.wrench_half_widths,
                             options.max_condition, "points.csv", actuator_source);
  write_file_atomic((std::filesystem::path(dir) / "summary.json").string(), summary.dump(2) + "\n");
  return summary;
}

}  // namespace cdpr::io
