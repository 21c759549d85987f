// Task files of `cdprsim choose` (docs/choose.md sec. 2): strict YAML, every problem at its
// file:line:col and key path.
#include <filesystem>
#include <set>
#include <string>

#include <fmt/format.h>

#include "cdpr/error.hpp"
#include "cdpr/io/actuator_choice.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/safe_text.hpp"
#include "embedded_table.hpp"
#include "strict_yaml.hpp"

namespace cdpr::internal {
extern const std::pair<std::string_view, std::string_view> kBuiltinChooseTasks[];
extern const int kBuiltinChooseTasksCount;
}  // namespace cdpr::internal

namespace cdpr::io {
namespace {

using internal::MapReader;
using internal::ReadContext;

const std::span<const internal::EmbeddedFile> kTasks(
    cdpr::internal::kBuiltinChooseTasks,
    static_cast<std::size_t>(cdpr::internal::kBuiltinChooseTasksCount));

// Largest figures accepted: far beyond any cable camera, far below what would overflow.
constexpr double kMaxSpeed = 100.0;          // [m/s]
constexpr double kMaxAcceleration = 1000.0;  // [m/s^2]
constexpr double kMaxVoltage = 1000.0;       // [V]
constexpr double kMaxForce = 1e6;            // [N]

// A number at `key` in (lo, hi] (or [lo, hi] with closed_low).
std::optional<double> bounded(ReadContext& context, const MapReader& map, std::string_view key,
                              bool required, double lo, double hi, bool closed_low,
                              const char* unit) {
  const auto v = map.number(key, required);
  if (!v) return v;
  if (!(closed_low ? *v >= lo : *v > lo) || !(*v <= hi)) {
    context.error(map.get(key, false), map.child_path(key),
                  fmt::format("must be {} {:g} and <= {:g} {}, got {:g}", closed_low ? ">=" : ">",
                              lo, hi, unit, *v));
    return std::nullopt;
  }
  return v;
}

// A list of catalogue ids of one kind, or `all` (every entry of the actuator catalogue).
std::vector<std::string> read_ids(ReadContext& context, const MapReader& map, std::string_view key,
                                  const std::map<std::string, std::string>& origin,
                                  const std::set<std::string>& known, const char* kind) {
  std::vector<std::string> ids;
  const YAML::Node node = map.get(key, false);
  const std::string path = map.child_path(key);
  const auto from_catalogue = [&](const std::string& id) {
    const auto it = origin.find(id);
    return it != origin.end() && it->second.find("actuator-catalogue") != std::string::npos;
  };
  if (!node.IsDefined() || (node.IsScalar() && node.Scalar() == "all")) {
    for (const std::string& id : known) {
      if (from_catalogue(id)) ids.push_back(id);
    }
    return ids;
  }
  if (!node.IsSequence()) {
    context.error(node, path, fmt::format("expected `all` or a list of {} ids", kind));
    return ids;
  }
  std::set<std::string> seen;
  for (std::size_t k = 0; k < node.size(); ++k) {
    const std::string at = fmt::format("{}[{}]", path, k);
    const auto id = internal::read_string(context, node[k], at);
    if (!id) continue;
    if (known.count(*id) == 0) {
      context.error(node[k], at, fmt::format("unknown catalogue {} '{}'", kind, excerpt(*id)));
    } else if (!seen.insert(*id).second) {
      context.error(node[k], at, fmt::format("'{}' is listed twice", excerpt(*id)));
    } else {
      ids.push_back(*id);
    }
  }
  return ids;
}

std::string resolve(const std::string& base_dir, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() || base_dir.empty() ? path
                                             : (std::filesystem::path(base_dir) / p).string();
}

}  // namespace

std::vector<std::string> builtin_choose_task_names() { return internal::embedded_names(kTasks); }

std::string_view builtin_choose_task_text(std::string_view name) {
  return internal::embedded_text(kTasks, name);
}

namespace {

ChooseTask parse_task(std::string_view text, const std::string& file_name,
                      const std::string& base_dir, const Catalogue& catalogue,
                      const ModelText* model_text) {
  ReadContext context(file_name);
  const auto document = internal::parse_document(context, text);
  context.throw_if_errors();
  internal::check_file_kind(context, *document, internal::FileKind::kChooseTask);
  context.throw_if_errors();
  const MapReader root(context, *document, "",
                       {"schema_version", "task", "description", "model", "payload_mass",
                        "workspace", "min_fraction", "v_max", "a_max", "disturbance",
                        "supply_voltage", "budget", "max_motor_mass", "ambient_temperature",
                        "drums", "candidates", "duty", "control", "resolution"});
  context.throw_if_errors();
  internal::check_schema_version(context, root, kChooseTaskSchemaVersion);
  ChooseTask task;
  task.file = file_name;
  task.text = std::string(text);
  task.name = root.string("task", true).value_or("");
  task.description = root.string("description", false).value_or("");

  // the model: a built-in name or a path relative to the task
  if (const auto reference = root.string("model", true)) {
    try {
      std::string name = *reference;
      if (model_text != nullptr) {  // a sweep's variant of the model the task names
        task.model_text = model_text->text;
        name = model_text->file_name;
      } else if (const auto builtin = builtin_model_text(*reference); !builtin.empty()) {
        task.model_text = std::string(builtin);
        name = "builtin:" + *reference;
      } else {
        name = resolve(base_dir, *reference);
        task.model_text = read_text_file(name);
      }
      AnyModel any = parse_any_model(task.model_text, name);
      // a 3-winch point mass runs on the seed's core, any other robot on the general plant
      task.general = !any.point_mass;
      task.model = any.point_mass ? any.point_mass->spec() : any.robot.spec();
    } catch (const FileError& e) {
      for (const auto& d : e.diagnostics()) {
        context.error(root.get("model", false), "model", "in " + d.str());
      }
    }
  }

  // payload range [kg]
  if (const YAML::Node node = root.get("payload_mass", true); node.IsDefined()) {
    if (!node.IsSequence() || node.size() != 2) {
      context.error(node, "payload_mass", "expected [min, max] [kg]");
    } else {
      const auto lo = internal::read_number(context, node[0], "payload_mass[0]");
      const auto hi = internal::read_number(context, node[1], "payload_mass[1]");
      if (lo && hi) {
        if (!(*lo > 0.0) || !(*hi >= *lo) || !(*hi <= 1e5)) {
          context.error(
              node, "payload_mass",
              fmt::format("must satisfy 0 < min <= max <= 1e5 kg, got [{:g}, {:g}]", *lo, *hi));
        } else {
          task.payload_min = *lo;
          task.payload_max = *hi;
        }
      }
    }
  }

  // required workspace: a box, or as much as possible
  if (const YAML::Node node = root.get("workspace", true); node.IsDefined()) {
    if (node.IsScalar() && node.Scalar() == "as_much_as_possible") {
      task.min_fraction = 0.0;
    } else {
      const MapReader box(context, node, "workspace", {"min", "max"});
      const auto lo = box.vec3("min", true), hi = box.vec3("max", true);
      if (lo && hi) {
        if (!((lo->array() < hi->array()).all())) {
          context.error(node, "workspace", "min must be below max on every axis");
        } else {
          task.required_box = {*lo, *hi};
        }
      }
    }
  }
  if (const auto f = bounded(context, root, "min_fraction", false, 0.0, 1.0, true, "")) {
    task.min_fraction = *f;
  }
  task.v_max = bounded(context, root, "v_max", true, 0.0, kMaxSpeed, false, "m/s").value_or(0.0);
  task.a_max =
      bounded(context, root, "a_max", true, 0.0, kMaxAcceleration, false, "m/s^2").value_or(0.0);
  task.supply_voltage =
      bounded(context, root, "supply_voltage", true, 0.0, kMaxVoltage, false, "V").value_or(0.0);
  task.budget = bounded(context, root, "budget", false, 0.0, 1e9, false, "EUR");
  task.max_motor_mass = bounded(context, root, "max_motor_mass", false, 0.0, 1e4, false, "kg");
  if (const auto t =
          bounded(context, root, "ambient_temperature", false, -100.0, 200.0, true, "degC")) {
    task.ambient_temperature = *t;
  }
  if (root.has("disturbance")) {
    const MapReader dist(context, root.get("disturbance", false), "disturbance",
                         {"amplitude", "frequency"});
    const auto a = dist.vec3("amplitude", true), f = dist.vec3("frequency", true);
    if (a && f) {
      if (!((a->array().abs() <= kMaxForce).all()) || !((f->array() >= 0.0).all()) ||
          !((f->array() <= 1e3).all())) {
        context.error(root.get("disturbance", false), "disturbance",
                      "amplitude must be within +-1e6 N and frequency in [0, 1e3] Hz");
      } else {
        task.disturbance_amplitude = *a;
        task.disturbance_frequency = *f;
      }
    }
  }

  // drums
  if (const YAML::Node node = root.get("drums", true); node.IsDefined()) {
    if (!node.IsSequence() || node.size() == 0) {
      context.error(node, "drums", "expected a list of {radius, inertia}");
    } else {
      for (std::size_t k = 0; k < node.size(); ++k) {
        const MapReader drum(context, node[k], fmt::format("drums[{}]", k), {"radius", "inertia"});
        const auto r = bounded(context, drum, "radius", true, 0.0, 10.0, false, "m");
        const auto j = bounded(context, drum, "inertia", true, 0.0, 1e3, true, "kg m^2");
        if (r && j) task.drums.push_back({*r, *j});
      }
    }
  }

  // candidates
  std::set<std::string> motors, gearboxes;
  for (const auto& [id, m] : catalogue.motors) motors.insert(id);
  for (const auto& [id, g] : catalogue.gearboxes) gearboxes.insert(id);
  if (root.has("candidates")) {
    const MapReader cand(context, root.get("candidates", false), "candidates",
                         {"motors", "gearboxes", "direct_drive"});
    task.motors = read_ids(context, cand, "motors", catalogue.origin, motors, "motor");
    task.gearboxes = read_ids(context, cand, "gearboxes", catalogue.origin, gearboxes, "gearbox");
    if (cand.has("direct_drive")) {
      task.direct_drive =
          internal::read_bool(context, cand.get("direct_drive", false), "candidates.direct_drive")
              .value_or(true);
    }
  } else {
    const MapReader none(context, YAML::Node(YAML::NodeType::Map), "candidates", {});
    task.motors = read_ids(context, none, "motors", catalogue.origin, motors, "motor");
    task.gearboxes = read_ids(context, none, "gearboxes", catalogue.origin, gearboxes, "gearbox");
  }
  if (task.motors.empty()) context.error_at_path("candidates.motors", "no candidate motor");

  // the duty trajectory
  {
    const MapReader duty(context, root.get("duty", true), "duty", {"waypoints", "dwell_time"});
    const YAML::Node points = duty.get("waypoints", true);
    if (points.IsDefined()) {
      if (!points.IsSequence() || points.size() < 2) {
        context.error(points, "duty.waypoints", "expected a list of at least 2 [x, y, z] [m]");
      } else {
        for (std::size_t k = 0; k < points.size(); ++k) {
          if (const auto p =
                  internal::read_vec3(context, points[k], fmt::format("duty.waypoints[{}]", k))) {
            task.duty_waypoints.push_back(*p);
          }
        }
      }
    }
    task.duty_dwell =
        bounded(context, duty, "dwell_time", false, 0.0, 1e4, true, "s").value_or(0.0);
  }

  // control
  if (root.has("control")) {
    const MapReader control(context, root.get("control", false), "control",
                            {"bandwidth", "damping", "period", "step"});
    task.control.bandwidth = bounded(context, control, "bandwidth", false, 0.0, 1e3, false, "Hz")
                                 .value_or(task.control.bandwidth);
    task.control.damping = bounded(context, control, "damping", false, 0.0, 10.0, false, "")
                               .value_or(task.control.damping);
    task.control.period = bounded(context, control, "period", false, 0.0, 1.0, false, "s")
                              .value_or(task.control.period);
    task.control.step =
        bounded(context, control, "step", false, 0.0, 1.0, false, "s").value_or(task.control.step);
    if (task.control.step > task.control.period * (1 + 1e-12)) {
      context.error(control.get("step", false), "control.step",
                    "the integrator step must not exceed the control period");
    }
  }
  if (const auto m = root.integer("resolution", false)) {
    if (*m < kMinWorkspaceResolution || *m > kMaxWorkspaceResolution) {
      context.error(root.get("resolution", false), "resolution",
                    fmt::format("must be {}..{} points per axis, got {}", kMinWorkspaceResolution,
                                kMaxWorkspaceResolution, *m));
    } else {
      task.resolution = *m;
    }
  }
  context.throw_if_errors();

  // what needs the whole task: the box and waypoints inside the frame, a buildable trajectory
  const Box& frame = task.model.box;
  const auto in_frame = [&](const Vec3& p) {
    return p.x() >= 0 && p.x() <= frame.d && p.y() >= 0 && p.y() <= frame.s && p.z() >= -frame.v &&
           p.z() <= 0;
  };
  if (task.required_box &&
      (!in_frame(task.required_box->first) || !in_frame(task.required_box->second))) {
    context.error_at_path("workspace", "the required box must lie inside the model's frame box");
  }
  for (std::size_t k = 0; k < task.duty_waypoints.size(); ++k) {
    if (!in_frame(task.duty_waypoints[k])) {
      context.error_at_path(fmt::format("duty.waypoints[{}]", k),
                            "must lie inside the model's frame box");
    }
  }
  try {
    (void)Trajectory::waypoints(
        task.duty_waypoints, TrapezoidLegs{task.v_max, task.v_max / task.a_max}, task.duty_dwell);
  } catch (const InvalidArgument& e) {
    context.error_at_path("duty.waypoints", e.what());
  }
  context.throw_if_errors();
  return task;
}

}  // namespace

ChooseTask parse_choose_task(std::string_view text, const std::string& file_name,
                             const std::string& base_dir, const Catalogue& catalogue) {
  return parse_task(text, file_name, base_dir, catalogue, nullptr);
}

ChooseTask parse_choose_task(std::string_view text, const std::string& file_name,
                             const std::string& base_dir, const Catalogue& catalogue,
                             const ModelText& model) {
  return parse_task(text, file_name, base_dir, catalogue, &model);
}

ChooseTask load_choose_task(const std::string& name_or_path) {
  if (const auto text = builtin_choose_task_text(name_or_path); !text.empty()) {
    return parse_choose_task(text, "builtin:" + name_or_path, "", builtin_catalogue());
  }
  if (name_or_path.find_first_of("/.") == std::string::npos) {
    std::string known;
    for (const auto& n : builtin_choose_task_names()) known += (known.empty() ? "" : ", ") + n;
    throw FileError({{name_or_path, 1, 1, "(root)",
                      "no built-in task '" + excerpt(name_or_path) + "' (known: " + known +
                          "); give a path to a task file"}});
  }
  const std::string text = read_text_file(name_or_path);
  return parse_choose_task(text, name_or_path,
                           std::filesystem::path(name_or_path).parent_path().string(),
                           builtin_catalogue());
}

}  // namespace cdpr::io
