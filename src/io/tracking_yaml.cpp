// A scenario's `tracking` block (docs/tracking.md sec. 5): the object, the placement, the
// carrier's and the gimbal's limits. Strict as the rest of the scenario: every error names the
// file, line, column and key path.
#include "tracking_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "cdpr/io/safe_text.hpp"
#include "cdpr/kinematics/workspace.hpp"

namespace cdpr::io::internal {
namespace {

// A sequence of n numbers at node; nullopt after recording an error.
std::optional<std::vector<double>> read_numbers(ReadContext& context, const YAML::Node& node,
                                                const std::string& path, std::size_t n) {
  if (!node.IsSequence() || node.size() != n) {
    context.error(node, path, fmt::format("expected a sequence of {} numbers", n));
    return std::nullopt;
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = read_number(context, node[i], fmt::format("{}[{}]", path, i));
    if (!x) return std::nullopt;
    out.push_back(*x);
  }
  return out;
}

std::optional<Vec2> read_point(ReadContext& context, const MapReader& map, std::string_view key,
                               bool required) {
  const YAML::Node node = map.get(key, required);
  if (!node.IsDefined()) return std::nullopt;
  const auto xy = read_numbers(context, node, map.child_path(key), 2);
  if (!xy) return std::nullopt;
  return Vec2((*xy)[0], (*xy)[1]);
}

// A [min, max] pair with 0 <= min <= max (> 0 for max).
std::optional<std::array<double, 2>> read_range(ReadContext& context, const MapReader& map,
                                                std::string_view key, const char* unit) {
  const YAML::Node node = map.get(key, true);
  if (!node.IsDefined()) return std::nullopt;
  const auto r = read_numbers(context, node, map.child_path(key), 2);
  if (!r) return std::nullopt;
  if (!((*r)[0] >= 0 && (*r)[1] >= (*r)[0] && (*r)[1] > 0)) {
    context.error(node, map.child_path(key),
                  fmt::format("expected [min, max] {} with 0 <= min <= max and max > 0", unit));
    return std::nullopt;
  }
  return std::array<double, 2>{(*r)[0], (*r)[1]};
}

// A limit: one number for every axis or [x, y, z], each > 0.
std::optional<Vec3> read_limit(ReadContext& context, const MapReader& map, std::string_view key,
                               const char* unit) {
  const YAML::Node node = map.get(key, true);
  if (!node.IsDefined()) return std::nullopt;
  std::optional<Vec3> v;
  if (node.IsScalar()) {
    if (const auto x = read_number(context, node, map.child_path(key))) v = Vec3::Constant(*x);
  } else {
    v = read_vec3(context, node, map.child_path(key));
  }
  if (v && !(v->array() > 0).all()) {
    context.error(node, map.child_path(key), fmt::format("must be > 0 {} on every axis", unit));
    return std::nullopt;
  }
  return v;
}

std::string resolve(const std::string& base_dir, const std::string& path) {
  if (path.empty() || path.front() == '/' || base_dir.empty()) return path;
  return (std::filesystem::path(base_dir) / path).string();
}

// The object's track, by type.
std::optional<ObjectTrack> read_object(ReadContext& context, const YAML::Node& node,
                                       const std::string& base_dir, const FloorArea& floor,
                                       std::string& type) {
  const std::string path = "tracking.object";
  type = node.IsMap() && node["type"].IsDefined() && node["type"].IsScalar() ? node["type"].Scalar()
                                                                             : "";
  const auto build = [&](auto&& make) -> std::optional<ObjectTrack> {
    try {
      return make();
    } catch (const InvalidArgument& e) {
      context.error(node, path, e.what());
      return std::nullopt;
    }
  };
  if (type == "player") {
    const MapReader m(context, node, path,
                      {"type", "seed", "area", "start", "speed", "turn_time", "duration"});
    PlayerTrackSpec spec;
    spec.area = floor;
    if (m.has("area")) {
      const MapReader a(context, m.get("area", false), path + ".area", {"min", "max"});
      const auto lo = read_point(context, a, "min", true), hi = read_point(context, a, "max", true);
      if (lo && hi) spec.area = FloorArea{*lo, *hi};
    }
    spec.start =
        read_point(context, m, "start", false).value_or(0.5 * (spec.area.min + spec.area.max));
    const auto seed = m.integer("seed", true);
    if (seed && *seed < 0) context.error(m.get("seed", true), path + ".seed", "must be >= 0");
    spec.seed = static_cast<std::uint64_t>(std::max(0, seed.value_or(0)));
    const auto speed = read_range(context, m, "speed", "m/s");
    const auto turn = read_range(context, m, "turn_time", "s");
    spec.duration = positive(context, m, "duration", true, 0.0);
    if (!speed || !turn || !context.ok()) return std::nullopt;
    spec.speed_min = (*speed)[0];
    spec.speed_max = (*speed)[1];
    spec.turn_min = (*turn)[0];
    spec.turn_max = (*turn)[1];
    if (!(spec.turn_min > 0)) {
      context.error(m.get("turn_time", true), path + ".turn_time", "min must be > 0 s");
      return std::nullopt;
    }
    return build([&] { return player_track(spec); });
  }
  if (type == "vehicle") {
    const MapReader m(context, node, path, {"type", "corners", "speed", "duration"});
    std::vector<Vec2> corners;
    const YAML::Node list = m.get("corners", true);
    if (list.IsDefined() && !list.IsSequence()) {
      context.error(list, path + ".corners", "expected a sequence of [x, y] corners");
    } else if (list.IsDefined()) {
      for (std::size_t k = 0; k < list.size(); ++k) {
        if (const auto xy =
                read_numbers(context, list[k], fmt::format("{}.corners[{}]", path, k), 2)) {
          corners.emplace_back((*xy)[0], (*xy)[1]);
        }
      }
    }
    const double speed = positive(context, m, "speed", true, 0.0);
    const double duration = positive(context, m, "duration", true, 0.0);
    if (!context.ok()) return std::nullopt;
    return build([&] { return vehicle_track(corners, speed, duration); });
  }
  if (type == "row") {
    const MapReader m(context, node, path,
                      {"type", "x_start", "x_end", "y_first", "spacing", "rows", "speed", "dwell"});
    const auto x0 = m.number("x_start", true), x1 = m.number("x_end", true),
               y0 = m.number("y_first", true);
    const double spacing = m.number("spacing", false).value_or(0.0);
    const auto rows = m.integer("rows", true);
    const double speed = positive(context, m, "speed", true, 0.0);
    const double dwell = positive(context, m, "dwell", false, 0.0, true);
    if (!x0 || !x1 || !y0 || !rows || !context.ok()) return std::nullopt;
    return build([&] { return row_track(*x0, *x1, *y0, spacing, *rows, speed, dwell); });
  }
  if (type == "csv") {
    const MapReader m(context, node, path, {"type", "file"});
    const auto file = m.string("file", true);
    if (!file) return std::nullopt;
    try {
      const auto cols = read_csv_columns(resolve(base_dir, *file), {"t[s]", "x[m]", "y[m]"});
      std::vector<Vec2> points;
      for (std::size_t k = 0; k < cols[0].size(); ++k) points.emplace_back(cols[1][k], cols[2][k]);
      return build([&] { return ObjectTrack(cols[0], points); });
    } catch (const FileError& e) {
      for (const auto& d : e.diagnostics())
        context.error(m.get("file", true), path + ".file", d.str());
      return std::nullopt;
    }
  }
  context.error(
      node.IsMap() && node["type"].IsDefined() ? YAML::Node(node["type"]) : node, path + ".type",
      "unknown or missing object type '" + excerpt(type) + "' (player, vehicle, row, csv)");
  return std::nullopt;
}

}  // namespace

void read_tracking(ReadContext& context, const MapReader& root, const std::string& base_dir,
                   Scenario& scenario) {
  const MapReader t(context, root.get("tracking", true), "tracking",
                    {"object", "floor_z", "placement", "limits", "gimbal"});
  if (!t.valid()) return;
  if (root.has("trajectory")) {
    context.error(root.get("trajectory", false), "trajectory",
                  "a tracking scenario makes its reference online: drop the trajectory");
  }
  if (root.has("compare_constant_drums")) {
    context.error(root.get("compare_constant_drums", false), "compare_constant_drums",
                  "not with tracking: the comparison reruns a fixed reference");
  }
  if (!scenario.model) {
    if (scenario.robot) {
      context.error(root.get("model", true), "model",
                    "tracking runs on the 3-DOF point-mass core (CPR models); this model is a "
                    "general cable robot");
    }
    return;
  }
  const RobotModel& model = *scenario.model;
  const Box& box = model.box();
  TrackingScenario tracking;
  TrackingSettings& s = tracking.settings;

  // placement: the frame box shrunk by the margin, below the anchor plane
  const MapReader p(context, t.get("placement", true), "tracking.placement",
                    {"height", "offset", "margin"});
  const double margin = positive(context, p, "margin", false, 0.0, true);
  s.placement.box_min = Vec3(margin, margin, -box.v + margin);
  s.placement.box_max =
      Vec3(box.d - margin, box.s - margin, std::min(0.0, model.anchor_plane_z()) - margin);
  if (!(s.placement.box_min.array() <= s.placement.box_max.array()).all()) {
    context.error(
        p.get("margin", false), "tracking.placement.margin",
        fmt::format("leaves no room in the frame box ({} x {} x {} m)", box.d, box.s, box.v));
  }
  if (const auto h = p.number("height", true)) {
    s.placement.height = *h;
    if (!(*h >= s.placement.box_min.z() && *h <= s.placement.box_max.z())) {
      context.error(p.get("height", true), "tracking.placement.height",
                    fmt::format("must lie in the feasible box, z in [{}, {}] m",
                                s.placement.box_min.z(), s.placement.box_max.z()));
    }
  }
  s.placement.offset = read_point(context, p, "offset", false).value_or(Vec2::Zero());
  s.floor_z = t.number("floor_z", false).value_or(-box.v);
  if (s.floor_z >= s.placement.height) {
    context.error(t.has("floor_z") ? t.get("floor_z", false) : p.get("height", true),
                  "tracking.floor_z", "the floor must lie below the camera height");
  }

  const MapReader l(context, t.get("limits", true), "tracking.limits", {"v_max", "a_max", "j_max"});
  s.limits.v_max = read_limit(context, l, "v_max", "m/s").value_or(Vec3::Ones());
  s.limits.a_max = read_limit(context, l, "a_max", "m/s^2").value_or(Vec3::Ones());
  s.limits.j_max = read_limit(context, l, "j_max", "m/s^3").value_or(Vec3::Ones());
  const MapReader g(context, t.get("gimbal", true), "tracking.gimbal",
                    {"rate_max", "accel_max", "jerk_max"});
  s.gimbal.v_max = positive(context, g, "rate_max", true, 1.0);
  s.gimbal.a_max = positive(context, g, "accel_max", true, 1.0);
  s.gimbal.j_max = positive(context, g, "jerk_max", true, 1.0);

  // where a player may run by default: where its placement target is not clipped, on the floor
  const Vec2 lo(s.placement.box_min.x(), s.placement.box_min.y());
  const Vec2 hi(s.placement.box_max.x(), s.placement.box_max.y());
  const FloorArea floor{(lo - s.placement.offset).cwiseMax(Vec2::Zero()),
                        (hi - s.placement.offset).cwiseMin(Vec2(box.d, box.s))};
  const YAML::Node object = t.get("object", true);
  if (!object.IsDefined()) return;
  auto track = read_object(context, object, base_dir, floor, tracking.object_type);
  if (!track) return;
  tracking.track = std::move(*track);
  scenario.tracking = std::move(tracking);
}

void finish_tracking(ReadContext& context, Scenario& scenario) {
  if (!scenario.tracking || !context.ok()) return;
  TrackingSettings& s = scenario.tracking->settings;
  s.period = scenario.settings.controller.period;
  if (!(s.period > 0)) {
    context.error_at_path("controller.period",
                          "a tracking scenario replans every control period: it needs period > 0");
    return;
  }
  // the precomputed twin holds one spline piece per tick (about 140 bytes): at most 280 MB
  constexpr double kMaxTicks = 2e6;
  if (!(scenario.settings.duration / s.period <= kMaxTicks)) {
    context.error_at_path("duration",
                          fmt::format("more than {:g} control ticks: a tracking run's reference "
                                      "is precomputed for the checks before it (docs/tracking.md)",
                                      kMaxTicks));
    return;
  }
  try {
    scenario.trajectory =
        tracking_reference(scenario.tracking->track, s, scenario.settings.duration);
  } catch (const InvalidArgument& e) {
    context.error_at_path("tracking", e.what());
  }
}

}  // namespace cdpr::io::internal
