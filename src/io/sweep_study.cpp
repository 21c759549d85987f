// Study files (docs/sweep.md): strict YAML -> Study; the runs' values and variant texts.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <set>

#include <boost/math/distributions/normal.hpp>
#include <fmt/format.h>

#include "cdpr/error.hpp"
#include "cdpr/io/actuator_choice.hpp"
#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/cwu_scenario.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/io/sweep.hpp"
#include "cdpr/io/workspace_run.hpp"
#include "shortest_double.hpp"
#include "strict_yaml.hpp"

namespace cdpr::io {
namespace {

using internal::MapReader;
using internal::ReadContext;

// Figures of the machine, not of the run: a table that holds them differs with --jobs.
constexpr std::string_view kTimingKeys[] = {"wall_time_s", "realtime_factor", "threads",
                                            "points_per_s"};

std::string format_number(double x) {
  char buffer[80];
  return {buffer, internal::shortest_double(buffer, x)};
}

StudyPosition position_of(const YAML::Node& node) {
  return {node.Mark().line + 1, node.Mark().column + 1};
}

// The node at steps below root, or a message saying which step is missing.
std::string walk(YAML::Node root, const std::vector<KeyStep>& steps, const std::string& where,
                 YAML::Node* found) {
  YAML::Node node;
  node.reset(root);
  std::string done;
  for (const KeyStep& step : steps) {
    const std::string at = done.empty() ? "the document" : "'" + done + "'";
    if (step.index < 0) {
      if (!node.IsMap()) return fmt::format("{} in {} is not a mapping", at, where);
      if (!node[step.key].IsDefined()) {
        std::vector<std::string> keys;
        for (const auto& item : node) keys.push_back(item.first.as<std::string>());
        return fmt::format("no key '{}' under {} in {} (keys: {})", excerpt(step.key), at, where,
                           fmt::join(keys, ", "));
      }
      node.reset(node[step.key]);
      done += (done.empty() ? "" : ".") + step.key;
    } else {
      if (!node.IsSequence()) return fmt::format("{} in {} is not a sequence", at, where);
      if (static_cast<std::size_t>(step.index) >= node.size()) {
        return fmt::format("index {} is past the end of {} in {} ({} entries)", step.index, at,
                           where, node.size());
      }
      node.reset(node[static_cast<std::size_t>(step.index)]);
      done += fmt::format("[{}]", step.index);
    }
  }
  if (!node.IsScalar()) {
    return fmt::format("'{}' in {} is a {}: name one of its values (e.g. '{}[0]' or '{}.KEY')",
                       done, where, node.IsMap() ? "mapping" : "sequence", done, done);
  }
  if (found != nullptr) found->reset(node);
  return "";
}

// SplitMix64 (Steele, Lea, Flood 2014): decorrelates the per-parameter seeds of one study seed.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A point of (0, 1) from 53 random bits; the standard fixes mt19937_64's output everywhere,
// unlike std::uniform_real_distribution's, so the draws are the same on every platform.
double unit(std::mt19937_64& engine) {
  return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53;
}

// The value of a sampled parameter at unit point u: the distribution's quantile, or a choice.
std::string sampled_value(const StudyParameter& p, double u) {
  if (!p.choices.empty()) {
    const auto n = p.choices.size();
    return p.choices[std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)))];
  }
  if (p.distribution == "normal") {
    return format_number(boost::math::quantile(boost::math::normal(p.a, p.b), u));
  }
  if (p.distribution == "log_uniform") {
    return format_number(std::exp(std::log(p.a) + u * (std::log(p.b) - std::log(p.a))));
  }
  return format_number(p.a + u * (p.b - p.a));
}

// A list of values: numbers (in shortest round-trip digits) or, if any is not a number, texts.
void read_list(ReadContext& context, const YAML::Node& node, const std::string& path,
               std::vector<std::string>& values, bool& numeric) {
  if (node.size() == 0) {
    context.error(node, path, "an empty list: give at least one value");
    return;
  }
  std::vector<std::string> texts;
  std::vector<double> numbers;
  numeric = true;
  for (std::size_t k = 0; k < node.size(); ++k) {
    const YAML::Node item = node[k];
    if (!item.IsScalar()) {
      context.error(item, fmt::format("{}[{}]", path, k), "expected a number or a word");
      return;
    }
    texts.push_back(item.Scalar());
    double x = 0.0;
    if (item.Tag() != "!" && YAML::convert<double>::decode(item, x) && std::isfinite(x)) {
      numbers.push_back(x);
    } else {
      numeric = false;
    }
  }
  if (numeric) {
    for (const double x : numbers) values.push_back(format_number(x));
  } else {
    values = texts;
  }
}

// The distribution keys of a parameter: uniform (low, high), log_uniform (low > 0), normal
// (mean, sd > 0).
void read_distribution(ReadContext& context, const MapReader& m, StudyParameter& p) {
  p.distribution = m.string("distribution", true).value_or("");
  if (p.distribution == "uniform" || p.distribution == "log_uniform") {
    for (const char* key : {"mean", "sd"}) {
      if (m.has(key)) {
        context.error(m.get(key, false), m.child_path(key),
                      "not a parameter of " + p.distribution + " (low, high)");
      }
    }
    p.a = m.number("low", true).value_or(0.0);
    p.b = m.number("high", true).value_or(1.0);
    if (!(p.a < p.b)) context.error(m.get("high", true), m.child_path("high"), "must be > low");
    if (p.distribution == "log_uniform" && !(p.a > 0)) {
      context.error(m.get("low", true), m.child_path("low"), "must be > 0 for log_uniform");
    }
  } else if (p.distribution == "normal") {
    for (const char* key : {"low", "high"}) {
      if (m.has(key)) {
        context.error(m.get(key, false), m.child_path(key), "not a parameter of normal (mean, sd)");
      }
    }
    p.a = m.number("mean", true).value_or(0.0);
    p.b = m.number("sd", true).value_or(1.0);
    if (!(p.b > 0)) context.error(m.get("sd", true), m.child_path("sd"), "must be > 0");
  } else if (m.has("distribution")) {
    context.error(
        m.get("distribution", false), m.child_path("distribution"),
        "unknown distribution '" + excerpt(p.distribution) + "' (uniform, normal, log_uniform)");
  }
}

// One parameter's values: a list, a range, or a distribution (docs/sweep.md sec. 2).
void read_parameter(ReadContext& context, const YAML::Node& node, StudyParameter& p,
                    StudyDesign design) {
  const std::string path = "parameters." + p.path;
  const bool grid = design == StudyDesign::kGrid;
  if (node.IsSequence()) {
    std::vector<std::string> values;
    read_list(context, node, path, values, p.numeric);
    if (grid) {
      p.levels = std::move(values);
    } else {
      p.choices = std::move(values);
    }
    return;
  }
  if (!node.IsMap()) {
    context.error(node, path,
                  "expected a list of values, {range: [a, b], count: n} or {distribution: ...}");
    return;
  }
  if (node["range"].IsDefined()) {
    const MapReader m(context, node, path, {"range", "count", "scale"});
    const YAML::Node range = m.get("range", true);
    if (!range.IsSequence() || range.size() != 2) {
      context.error(range, m.child_path("range"), "expected [low, high]");
      return;
    }
    const auto lo = internal::read_number(context, range[0], m.child_path("range") + "[0]");
    const auto hi = internal::read_number(context, range[1], m.child_path("range") + "[1]");
    const std::string scale = m.string("scale", false).value_or("linear");
    if (scale != "linear" && scale != "log") {
      context.error(m.get("scale", false), m.child_path("scale"),
                    "unknown scale '" + excerpt(scale) + "' (linear, log)");
    }
    if (!lo || !hi) return;
    if (!(*lo <= *hi)) {
      context.error(range, m.child_path("range"), "low must not exceed high");
      return;
    }
    if (scale == "log" && !(*lo > 0)) {
      context.error(range, m.child_path("range"), "a log scale needs low > 0");
      return;
    }
    if (!grid) {
      if (m.has("count")) {
        context.error(m.get("count", false), m.child_path("count"),
                      "the design's samples set the count (a range is sampled uniformly)");
      }
      p.distribution = scale == "log" ? "log_uniform" : "uniform";
      p.a = *lo;
      p.b = *hi;
      if (p.distribution == "uniform" && !(p.a < p.b)) {
        context.error(range, m.child_path("range"), "a sampled range needs low < high");
      }
      return;
    }
    const auto count = m.integer("count", true);
    if (!count) return;
    if (*count < 1 || (*count == 1 && *lo != *hi) || *count > 1000000) {
      context.error(m.get("count", true), m.child_path("count"),
                    "must be >= 2 (1 only for low = high) and at most 1000000");
      return;
    }
    for (int k = 0; k < *count; ++k) {
      const double s = *count == 1 ? 0.0 : static_cast<double>(k) / (*count - 1);
      double x = scale == "log" ? std::exp(std::log(*lo) + s * (std::log(*hi) - std::log(*lo)))
                                : *lo + s * (*hi - *lo);
      if (k == 0) x = *lo;
      if (k == *count - 1) x = *hi;  // the ends exactly as written
      p.levels.push_back(format_number(x));
    }
    return;
  }
  if (node["distribution"].IsDefined()) {
    if (grid) {
      const MapReader m(context, node, path,
                        {"distribution", "low", "high", "mean", "sd", "count", "seed"});
      read_distribution(context, m, p);
      const auto count = m.integer("count", true);
      const auto seed = m.integer("seed", true);
      if (!count || !seed || !context.ok()) return;
      if (*count < 1 || *count > 1000000) {
        context.error(m.get("count", true), m.child_path("count"), "must be in [1, 1000000]");
        return;
      }
      std::mt19937_64 engine(splitmix64(static_cast<std::uint64_t>(*seed)));
      for (int k = 0; k < *count; ++k) p.levels.push_back(sampled_value(p, unit(engine)));
      return;
    }
    const MapReader m(context, node, path, {"distribution", "low", "high", "mean", "sd"});
    read_distribution(context, m, p);
    return;
  }
  const MapReader m(context, node, path, {"range", "distribution"});
  context.error(node, path, "give a list, {range: [a, b], count: n} or {distribution: ...}");
}

// The design: `grid`, or {type: latin_hypercube | monte_carlo, samples: n, seed: s}.
void read_design(ReadContext& context, const MapReader& root, Study& study) {
  if (!root.has("design")) return;
  const YAML::Node node = root.get("design", false);
  std::string type;
  std::optional<MapReader> m;
  if (node.IsScalar()) {
    type = node.Scalar();
  } else {
    m.emplace(context, node, "design",
              std::initializer_list<std::string_view>{"type", "samples", "seed"});
    if (!m->valid()) return;
    type = m->string("type", true).value_or("");
  }
  if (type == "grid") {
    if (m && (m->has("samples") || m->has("seed"))) {
      context.error(node, "design",
                    "a grid takes no samples or seed (its size is the product of "
                    "the parameters' counts)");
    }
    return;
  }
  if (type != "latin_hypercube" && type != "monte_carlo") {
    context.error(node, "design",
                  "unknown design '" + excerpt(type) + "' (grid, latin_hypercube, monte_carlo)");
    return;
  }
  if (!m) {
    context.error(node, "design", "give {type: " + type + ", samples: n, seed: s}");
    return;
  }
  study.design = type == "monte_carlo" ? StudyDesign::kMonteCarlo : StudyDesign::kLatinHypercube;
  const auto samples = m->integer("samples", true);
  const auto seed = m->integer("seed", true);
  if (samples && (*samples < 1 || *samples > 100000000)) {
    context.error(m->get("samples", true), "design.samples", "must be in [1, 100000000]");
  }
  if (seed && *seed < 0) context.error(m->get("seed", true), "design.seed", "must be >= 0");
  study.samples = samples.value_or(0);
  study.seed = static_cast<std::uint64_t>(seed.value_or(0));
}

// Latin hypercube (McKay, Beckman, Conover 1979): each parameter's n samples fall one in each
// of n equal strata of (0, 1), in an independent random order; Monte Carlo: plain draws.
void draw_samples(Study& study) {
  const long n = study.samples;
  for (std::size_t p = 0; p < study.parameters.size(); ++p) {
    std::mt19937_64 engine(splitmix64(study.seed ^ splitmix64(p + 1)));
    std::vector<double>& u = study.parameters[p].draws;
    u.resize(static_cast<std::size_t>(n));
    if (study.design == StudyDesign::kMonteCarlo) {
      for (double& x : u) x = unit(engine);
      continue;
    }
    std::vector<long> order(static_cast<std::size_t>(n));
    for (long k = 0; k < n; ++k) order[static_cast<std::size_t>(k)] = k;
    for (long k = n - 1; k > 0; --k) {  // Fisher-Yates on the portable draws
      const auto j = std::min(k, static_cast<long>(unit(engine) * static_cast<double>(k + 1)));
      std::swap(order[static_cast<std::size_t>(k)], order[static_cast<std::size_t>(j)]);
    }
    for (long k = 0; k < n; ++k) {
      u[static_cast<std::size_t>(k)] =
          (static_cast<double>(order[static_cast<std::size_t>(k)]) + unit(engine)) /
          static_cast<double>(n);
    }
  }
}

// path relative to base_dir (unless absolute or base_dir empty)
std::string resolve_path(const std::string& base_dir, const std::string& path) {
  std::filesystem::path p(path);
  if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(base_dir) / p;
  return p.string();
}

// The kinds a base can be, by the key that names one explicitly (`base: {cwu: NAME}`): the
// command that runs it, its file kind and its built-in files.
struct BaseKindInfo {
  StudyBaseKind kind;
  const char* key;
  internal::FileKind file_kind;
  std::string_view (*builtin)(std::string_view);
};
constexpr BaseKindInfo kBaseKinds[] = {
    {StudyBaseKind::kSimulate, "simulate", internal::FileKind::kScenario, builtin_scenario_text},
    {StudyBaseKind::kCwu, "cwu", internal::FileKind::kCwuScenario, builtin_cwu_scenario_text},
    {StudyBaseKind::kChoose, "choose", internal::FileKind::kChooseTask, builtin_choose_task_text},
};
// What `base` may be, for the messages.
constexpr const char* kBaseKindsText =
    "a scenario (simulate), a CWU scenario (cwu), a choose task (choose) or {workspace: MODEL}";

// A workspace base is a mapping of `cdprsim workspace`'s settings (its options' names with _):
// the model, the scenario of the actuator criterion, the grid and the task.
constexpr std::string_view kWorkspaceKeys[] = {"workspace",   "scenario",  "resolution",
                                               "v_max",       "a_max",     "wrench_box",
                                               "orientation", "directions"};

// A list of numbers at key (empty when absent); nullopt after an error.
std::optional<std::vector<double>> read_numbers(ReadContext& context, const MapReader& m,
                                                std::string_view key) {
  std::vector<double> out;
  const YAML::Node node = m.get(key, false);
  if (!node.IsDefined()) return out;
  if (!node.IsSequence()) {
    context.error(node, m.child_path(key), "expected a list of numbers");
    return std::nullopt;
  }
  for (std::size_t k = 0; k < node.size(); ++k) {
    const auto x =
        internal::read_number(context, node[k], fmt::format("{}[{}]", m.child_path(key), k));
    if (!x) return std::nullopt;
    out.push_back(*x);
  }
  return out;
}

// The settings of a workspace base (at `path`: "base" in the study, "" in a variant's tree).
WorkspaceRequest read_workspace_settings(ReadContext& context, const YAML::Node& node,
                                         const std::string& path, const std::string& base_dir) {
  const MapReader m(
      context, node, path,
      std::span<const std::string_view>(std::begin(kWorkspaceKeys), std::end(kWorkspaceKeys)));
  WorkspaceRequest request;
  if (!m.valid()) return request;
  const auto resolve = [&](const std::string& name, bool model) {
    const bool builtin =
        model ? !builtin_model_text(name).empty() : !builtin_scenario_text(name).empty();
    return builtin ? name : resolve_path(base_dir, name);
  };
  if (const auto model = m.string("workspace", true)) request.model = resolve(*model, true);
  if (const auto scenario = m.string("scenario", false)) {
    request.scenario = resolve(*scenario, false);
  }
  request.resolution = m.integer("resolution", false).value_or(request.resolution);
  request.v_max = m.number("v_max", false);
  request.a_max = m.number("a_max", false);
  request.wrench_box = read_numbers(context, m, "wrench_box").value_or(std::vector<double>{});
  request.orientation = read_numbers(context, m, "orientation").value_or(std::vector<double>{});
  if (const YAML::Node d = m.get("directions", false); d.IsDefined()) {
    if (!d.IsSequence()) {
      context.error(d, m.child_path("directions"), "expected a list of [DX, DY, DZ]");
    } else {
      for (std::size_t k = 0; k < d.size(); ++k) {
        const std::string at = fmt::format("{}[{}]", m.child_path("directions"), k);
        if (const auto v = internal::read_vec3(context, d[k], at)) {
          request.directions.insert(request.directions.end(), {v->x(), v->y(), v->z()});
        }
      }
    }
  }
  request.threads = 1;  // the sweep runs the variants in parallel
  return request;
}

// A workspace base {workspace: MODEL, ...}: its settings are the tree its parameters are set in
// (as a scenario's keys are), its model (or its scenario's, with the actuator criterion) the
// tree of the `model.` ones. Checked by prepare_workspace(), which `cdprsim workspace` calls.
bool read_workspace_base(ReadContext& context, const YAML::Node& at, const MapReader& m,
                         const std::string& base_dir, Study& study) {
  study.kind = StudyBaseKind::kWorkspace;
  study.base = m.string("workspace", true).value_or("");
  study.base_dir = base_dir;
  YAML::Emitter out;
  out << at;
  study.scenario_text = std::string(out.c_str()) + "\n";
  const WorkspaceRequest request = read_workspace_settings(context, at, "base", base_dir);
  if (!context.ok()) return false;
  try {
    WorkspaceSetup setup;
    prepare_workspace(request, setup);
    study.base_file = setup.source;
    if (!request.scenario.empty()) {
      study.model_text = load_scenario(request.scenario).model_text;
    } else {
      const std::string_view builtin = builtin_model_text(request.model);
      study.model_text = builtin.empty() ? read_text_file(request.model) : std::string(builtin);
    }
    study.model_name = setup.source;
  } catch (const FileError& e) {
    for (const auto& d : e.diagnostics()) {
      context.error(at, "base", "the base workspace is not valid: " + d.str());
    }
    return false;
  } catch (const InvalidArgument& e) {
    context.error(at, "base", std::string("the base workspace is not valid: ") + e.what());
    return false;
  }
  return true;
}

// The base's kind and file from `base`: a built-in name (of one kind only), a file told by its
// top-level keys (internal::detect_file_kind(), the table the loaders use to refuse a file of
// another kind), or a mapping {KIND: NAME} that says the kind. False after recording an error.
bool read_base_kind(ReadContext& context, const YAML::Node& at, const std::string& base_dir,
                    Study& study) {
  std::string name;
  const BaseKindInfo* explicit_kind = nullptr;
  if (at.IsMap()) {
    std::vector<std::string_view> keys;
    for (const auto& info : kBaseKinds) keys.push_back(info.key);
    keys.insert(keys.end(), std::begin(kWorkspaceKeys), std::end(kWorkspaceKeys));
    const MapReader m(context, at, "base", std::span<const std::string_view>(keys));
    if (!m.valid()) return false;
    if (m.has("workspace")) return read_workspace_base(context, at, m, base_dir, study);
    for (const auto key : kWorkspaceKeys) {
      if (m.has(key)) {
        context.error(m.get(key, false), m.child_path(key),
                      "a setting of a workspace base: base: {workspace: MODEL, " +
                          std::string(key) + ": ...}");
        return false;
      }
    }
    for (const auto& info : kBaseKinds) {
      if (!m.has(info.key)) continue;
      if (explicit_kind != nullptr) {
        context.error(at, "base", "name one base: one of simulate, cwu, choose, workspace");
        return false;
      }
      explicit_kind = &info;
    }
    if (explicit_kind == nullptr) {
      context.error(
          at, "base",
          "name the base's kind: {simulate: SCENARIO}, {cwu: SCENARIO}, {choose: TASK} or "
          "{workspace: MODEL, ...}");
      return false;
    }
    const auto value = m.string(explicit_kind->key, true);
    if (!value) return false;
    name = *value;
  } else {
    const auto value = internal::read_string(context, at, "base");
    if (!value) return false;
    name = *value;
  }
  study.base = name;
  // a built-in name: of the kind given, else of the one kind that has it
  std::vector<const BaseKindInfo*> builtin;
  for (const auto& info : kBaseKinds) {
    if ((explicit_kind == nullptr || explicit_kind == &info) && !info.builtin(name).empty()) {
      builtin.push_back(&info);
    }
  }
  if (builtin.size() > 1) {
    context.error(at, "base",
                  fmt::format("'{}' is a built-in {} and a built-in {}: say which, e.g. base: "
                              "{{{}: {}}}",
                              excerpt(name), builtin[0]->key, builtin[1]->key, builtin[1]->key,
                              excerpt(name)));
    return false;
  }
  if (builtin.size() == 1) {
    study.kind = builtin[0]->kind;
    study.base_file = "builtin:" + name;
    study.scenario_text = std::string(builtin[0]->builtin(name));
    return true;
  }
  study.base_file = resolve_path(base_dir, name);
  study.base_dir = std::filesystem::path(study.base_file).parent_path().string();
  study.scenario_text = read_text_file(study.base_file);
  if (explicit_kind != nullptr) {
    study.kind = explicit_kind->kind;
    return true;
  }
  // the file's kind by its keys; a file that is no YAML map is left to the scenario loader,
  // which reports it at its line
  std::optional<internal::FileKind> file_kind;
  std::string looks_like;
  try {
    file_kind = internal::detect_file_kind(YAML::Load(study.scenario_text), &looks_like);
  } catch (const YAML::Exception&) {
    file_kind.reset();
  }
  study.kind = StudyBaseKind::kSimulate;
  if (!file_kind) return true;
  for (const auto& info : kBaseKinds) {
    if (info.file_kind == *file_kind) {
      study.kind = info.kind;
      return true;
    }
  }
  context.error(at, "base",
                fmt::format("{} is {}: a study's base is {}", excerpt(study.base_file), looks_like,
                            kBaseKindsText));
  return false;
}

// The base's texts and kind, checked by its kind's loader; errors at the `base` key.
void read_base(ReadContext& context, const MapReader& root, const std::string& base_dir,
               Study& study) {
  const YAML::Node at = root.get("base", true);
  if (!at.IsDefined()) return;
  study.base_position = position_of(at);
  const auto what = [&] {
    return study.kind == StudyBaseKind::kCwu      ? "CWU scenario"
           : study.kind == StudyBaseKind::kChoose ? "choose task"
                                                  : "scenario";
  };
  try {
    if (!read_base_kind(context, at, base_dir, study)) return;
    if (study.kind == StudyBaseKind::kWorkspace) return;  // checked by read_workspace_base()
    try {
      if (study.kind == StudyBaseKind::kCwu) {
        (void)parse_cwu_scenario(study.scenario_text, study.base_file);
        return;
      }
      if (study.kind == StudyBaseKind::kChoose) {
        study.model_text = parse_choose_task(study.scenario_text, study.base_file, study.base_dir,
                                             builtin_catalogue())
                               .model_text;
      } else {
        const Scenario scenario =
            parse_scenario(study.scenario_text, study.base_file, study.base_dir);
        study.robot = scenario.robot.has_value();
        study.model_text = scenario.model_text;
      }
      // the model's origin, for the variants' diagnostics
      const YAML::Node document = YAML::Load(study.scenario_text);
      const std::string reference = document["model"].as<std::string>();
      study.model_name = builtin_model_text(reference).empty()
                             ? (std::filesystem::path(study.base_dir) / reference).string()
                             : "builtin:" + reference;
    } catch (const FileError& e) {
      for (const auto& d : e.diagnostics()) {
        context.error(at, "base", fmt::format("the base {} is not valid: {}", what(), d.str()));
      }
    }
  } catch (const FileError& e) {  // an unreadable base file
    for (const auto& d : e.diagnostics()) {
      context.error(at, "base", fmt::format("the base {} is not valid: {}", what(), d.str()));
    }
  }
}

}  // namespace

std::vector<KeyStep> parse_key_path(std::string_view path) {
  std::vector<KeyStep> steps;
  std::size_t k = 0;
  const auto fail = [&](const char* why) {
    throw InvalidArgument(fmt::format("bad key path '{}': {}", excerpt(path), why));
  };
  if (path.empty()) fail("empty");
  while (k < path.size()) {
    if (path[k] == '[') {
      const std::size_t close = path.find(']', k);
      if (close == std::string_view::npos || close == k + 1) fail("expected [INDEX]");
      int index = 0;
      for (std::size_t j = k + 1; j < close; ++j) {
        if (path[j] < '0' || path[j] > '9' || index > 100000) fail("an index is a number >= 0");
        index = index * 10 + (path[j] - '0');
      }
      steps.push_back({"", index});
      k = close + 1;
      if (k < path.size() && path[k] == '.') {
        ++k;
        if (k == path.size()) fail("ends with '.'");
      } else if (k < path.size() && path[k] != '[') {
        fail("expected '.' or '[' after ']'");
      }
      continue;
    }
    const std::size_t end = path.find_first_of(".[", k);
    const std::string_view key = path.substr(k, end == std::string_view::npos ? end : end - k);
    if (key.empty()) fail("an empty key");
    steps.push_back({std::string(key), -1});
    k = end == std::string_view::npos ? path.size() : end;
    if (k < path.size() && path[k] == '.') {
      ++k;
      if (k == path.size()) fail("ends with '.'");
    }
  }
  return steps;
}

const char* to_string(StudyBaseKind kind) {
  switch (kind) {
    case StudyBaseKind::kCwu:
      return "cwu";
    case StudyBaseKind::kChoose:
      return "choose";
    case StudyBaseKind::kWorkspace:
      return "workspace";
    case StudyBaseKind::kSimulate:
      break;
  }
  return "simulate";
}

long Study::runs() const {
  if (design != StudyDesign::kGrid) return samples;
  long n = 1;
  for (const auto& p : parameters) {
    const auto k = static_cast<long>(p.levels.size());
    // saturates instead of overflowing: parse_study() refuses grids above 1e8 runs
    if (k > 0 && n > std::numeric_limits<long>::max() / k) return std::numeric_limits<long>::max();
    n *= k;
  }
  return n;
}

std::vector<std::string> Study::values(long run) const {
  std::vector<std::string> out(parameters.size());
  if (design != StudyDesign::kGrid) {
    for (std::size_t p = 0; p < parameters.size(); ++p) {
      out[p] = sampled_value(parameters[p], parameters[p].draws[static_cast<std::size_t>(run)]);
    }
    return out;
  }
  // mixed radix, the first parameter the slowest (nested loops in the file's order)
  for (std::size_t p = parameters.size(); p-- > 0;) {
    const auto n = static_cast<long>(parameters[p].levels.size());
    out[p] = parameters[p].levels[static_cast<std::size_t>(run % n)];
    run /= n;
  }
  return out;
}

Study parse_study(std::string_view text, const std::string& file_name,
                  const std::string& base_dir) {
  ReadContext context(file_name);
  const auto document = internal::parse_document(context, text);
  context.throw_if_errors();
  const MapReader root(
      context, *document, "",
      {"schema_version", "name", "description", "base", "design", "parameters", "metrics", "keep"});
  context.throw_if_errors();
  internal::check_schema_version(context, root, kStudySchemaVersion);
  Study study;
  study.file = file_name;
  study.text = std::string(text);
  study.hash = text_hash(text);
  study.name =
      root.string("name", false).value_or(std::filesystem::path(file_name).stem().string());
  (void)root.string("description", false);  // checked (a string), not used
  read_base(context, root, base_dir, study);
  read_design(context, root, study);
  const YAML::Node parameters = root.get("parameters", true);
  if (parameters.IsDefined() && !parameters.IsMap()) {
    context.error(parameters, "parameters", "expected a mapping of key paths to their values");
  } else if (parameters.IsDefined() &&
             internal::check_named_map(context, parameters, "parameters")) {
    if (parameters.size() == 0) context.error(parameters, "parameters", "name at least one");
    const YAML::Node scenario_tree =
        study.scenario_text.empty() ? YAML::Node() : YAML::Load(study.scenario_text);
    const YAML::Node model_tree =
        study.model_text.empty() ? YAML::Node() : YAML::Load(study.model_text);
    bool varies_model_file = false, varies_model_keys = false;
    for (const auto& item : parameters) {
      StudyParameter p;
      p.path = item.first.as<std::string>();
      p.position = position_of(item.first);
      const std::string at = "parameters." + p.path;
      std::vector<KeyStep> steps;
      try {
        steps = parse_key_path(p.path);
      } catch (const InvalidArgument& e) {
        context.error(item.first, at, e.what());
        continue;
      }
      // a CWU scenario names no model: `model.` is then a key of its own file
      p.in_model = steps.size() > 1 && steps[0].index < 0 && steps[0].key == "model" &&
                   study.kind != StudyBaseKind::kCwu;
      p.target_path = p.in_model ? p.path.substr(6) : p.path;
      if (p.in_model) steps.erase(steps.begin());
      varies_model_keys = varies_model_keys || p.in_model;
      varies_model_file = varies_model_file || p.path == "model";
      if (!p.in_model && (p.path == "schema_version" || p.path == "name")) {
        context.error(item.first, at, "not a parameter (each run is named by its number)");
      }
      if (study.kind == StudyBaseKind::kWorkspace &&
          (p.path == "workspace" || p.path == "scenario")) {
        context.error(item.first, at,
                      "not a parameter of a workspace base: vary the model's keys (model.KEY) "
                      "or the grid's settings");
      }
      read_parameter(context, item.second, p, study.design);
      if (!study.scenario_text.empty()) {
        const std::string where = p.in_model ? "the model " + study.model_name
                                  : study.kind == StudyBaseKind::kWorkspace ? "the workspace base"
                                                                            : study.base_file;
        const std::string missing =
            walk(p.in_model ? model_tree : scenario_tree, steps, where, nullptr);
        if (!missing.empty()) context.error(item.first, at, missing);
      }
      study.parameters.push_back(std::move(p));
    }
    if (varies_model_file && varies_model_keys) {
      context.error(parameters, "parameters",
                    "vary either the model file (`model`) or keys inside it (`model.KEY`), not "
                    "both: the keys are checked against the base's model");
    }
  }
  const SummaryKind summary_kind = study.kind == StudyBaseKind::kCwu      ? SummaryKind::kCwu
                                   : study.kind == StudyBaseKind::kChoose ? SummaryKind::kChoose
                                   : study.kind == StudyBaseKind::kWorkspace
                                       ? SummaryKind::kWorkspace
                                   : study.robot ? SummaryKind::kRobot
                                                 : SummaryKind::kSimulate;
  const std::span<const std::string_view> keys = summary_keys(summary_kind);
  const YAML::Node metrics = root.get("metrics", true);
  if (metrics.IsDefined() && (!metrics.IsSequence() || metrics.size() == 0)) {
    context.error(metrics, "metrics", "expected a list of summary.json key paths");
  } else if (metrics.IsDefined()) {
    std::set<std::string> seen;
    for (std::size_t k = 0; k < metrics.size(); ++k) {
      const std::string at = fmt::format("metrics[{}]", k);
      const auto name = internal::read_string(context, metrics[k], at);
      if (!name) continue;
      if (!seen.insert(*name).second) {
        context.error(metrics[k], at, "'" + excerpt(*name) + "' is listed twice");
        continue;
      }
      // the table names each column once: its own columns and the parameters' come first
      const bool own =
          *name == "run" || *name == "status" || *name == "events" || *name == "message";
      const bool parameter = std::any_of(study.parameters.begin(), study.parameters.end(),
                                         [&](const StudyParameter& p) { return p.path == *name; });
      if (own || parameter) {
        context.error(metrics[k], at,
                      fmt::format("'{}' is {}: the table's header names each column once", *name,
                                  own ? "a column of every table (the run's number, status, events "
                                        "and message)"
                                      : "a parameter's column"));
        continue;
      }
      try {
        const std::vector<KeyStep> steps = parse_key_path(*name);
        const std::string& top = steps[0].key;
        if (std::find(std::begin(kTimingKeys), std::end(kTimingKeys), top) !=
            std::end(kTimingKeys)) {
          context.error(metrics[k], at,
                        "'" + top +
                            "' is a timing of the machine: the table holds results only "
                            "(byte-identical for any --jobs)");
        } else if (top == "series") {
          context.error(metrics[k], at,
                        "'series' describes a result folder's timeseries.csv: a sweep's runs "
                        "write none (only the kept ones, in runs/)");
        } else if (std::find(keys.begin(), keys.end(), top) == keys.end()) {
          const std::string hint = internal::suggest(top, keys);
          context.error(metrics[k], at,
                        fmt::format("'{}' is not a summary.json key of a {} run{}", excerpt(top),
                                    summary_kind == SummaryKind::kCwu         ? "CWU"
                                    : summary_kind == SummaryKind::kChoose    ? "choose"
                                    : summary_kind == SummaryKind::kWorkspace ? "workspace"
                                    : summary_kind == SummaryKind::kRobot     ? "general robot's"
                                                                              : "3-DOF",
                                    hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
        }
      } catch (const InvalidArgument& e) {
        context.error(metrics[k], at, e.what());
        continue;
      }
      study.metrics.push_back(*name);
    }
  }
  // a sampled design holds every run's draw of every parameter (8 bytes each) from the start
  constexpr double kMaxDraws = 1e7;
  if (study.design != StudyDesign::kGrid &&
      static_cast<double>(study.samples) * static_cast<double>(study.parameters.size()) >
          kMaxDraws) {
    context.error(root.get("design", true), "design.samples",
                  fmt::format("{} samples of {} parameters are {:.3g} draws, each held in memory: "
                              "at most {:g} (split the study into several)",
                              study.samples, study.parameters.size(),
                              static_cast<double>(study.samples) *
                                  static_cast<double>(study.parameters.size()),
                              kMaxDraws));
  }
  context.throw_if_errors();
  if (study.design != StudyDesign::kGrid) draw_samples(study);
  const long runs = study.runs();
  if (study.design == StudyDesign::kGrid && runs > 100000000) {
    context.error(parameters, "parameters",
                  fmt::format("the grid has {} runs: at most 100000000",
                              runs == std::numeric_limits<long>::max() ? std::string("over 9e18")
                                                                       : std::to_string(runs)));
  }
  const YAML::Node keep = root.get("keep", false);
  if (keep.IsDefined() && !keep.IsSequence()) {
    context.error(keep, "keep", "expected a list of run numbers (0-based)");
  } else if (keep.IsDefined()) {
    std::set<long> seen;
    for (std::size_t k = 0; k < keep.size(); ++k) {
      const std::string at = fmt::format("keep[{}]", k);
      const auto run = internal::read_integer(context, keep[k], at);
      if (!run) continue;
      if (*run < 0 || *run >= runs) {
        context.error(keep[k], at, fmt::format("no run {} (runs 0 to {})", *run, runs - 1));
      } else if (seen.insert(*run).second) {
        study.keep.push_back(*run);
      }
    }
    std::sort(study.keep.begin(), study.keep.end());
  }
  context.throw_if_errors();
  return study;
}

Study load_study(const std::string& path) {
  const std::string text = read_text_file(path);
  return parse_study(text, path, std::filesystem::path(path).parent_path().string());
}

namespace {

// The base's trees, parsed once per thread and cloned for each variant: yaml-cpp's scanner is
// a third of a variant's load, its Clone() a small part of that. Per thread because yaml-cpp
// nodes share state even when only read.
struct BaseTrees {
  std::string scenario_text, model_text;
  YAML::Node scenario, model;
};

const BaseTrees& base_trees(const Study& study) {
  thread_local BaseTrees trees;
  if (trees.scenario_text != study.scenario_text || trees.model_text != study.model_text) {
    trees.scenario_text = study.scenario_text;
    trees.model_text = study.model_text;
    trees.scenario.reset(YAML::Load(study.scenario_text));
    trees.model.reset(YAML::Load(study.model_text));
  }
  return trees;
}

}  // namespace

Variant make_variant(const Study& study, long run) {
  const std::vector<std::string> values = study.values(run);
  const BaseTrees& base = base_trees(study);
  YAML::Node scenario = YAML::Clone(base.scenario);
  YAML::Node model;
  bool model_loaded = false;
  std::vector<std::string> parts;
  for (std::size_t p = 0; p < study.parameters.size(); ++p) {
    const StudyParameter& parameter = study.parameters[p];
    if (parameter.in_model && !model_loaded) {
      model.reset(YAML::Clone(base.model));
      model_loaded = true;
    }
    YAML::Node target;
    const std::string missing = walk(parameter.in_model ? model : scenario,
                                     parse_key_path(parameter.target_path), "", &target);
    if (!missing.empty()) throw InvalidArgument(missing);  // parse_study() found every path
    target = values[p];
    parts.push_back(parameter.path + " = " + values[p]);
  }
  Variant variant;
  YAML::Emitter scenario_out;
  scenario_out << scenario;
  variant.scenario_text = std::string(scenario_out.c_str()) + "\n";
  if (model_loaded) {
    YAML::Emitter model_out;
    model_out << model;
    variant.model_text = std::string(model_out.c_str()) + "\n";
  }
  variant.label = fmt::format("run {} ({})", run, fmt::join(parts, ", "));
  return variant;
}

// runs <= 1e8 and count <= 1e6: the products fit a 64-bit long
long Shard::first(long runs) const { return (index - 1) * runs / count; }
long Shard::end(long runs) const { return index * runs / count; }

Shard parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  const auto number = [&](std::string_view digits) {
    if (digits.empty() || digits.size() > 6 ||
        digits.find_first_not_of("0123456789") != std::string_view::npos) {
      throw InvalidArgument(fmt::format("--shard '{}': expected i/N, e.g. 2/8", excerpt(text)));
    }
    return std::stoi(std::string(digits));
  };
  if (slash == std::string_view::npos) {
    throw InvalidArgument(fmt::format("--shard '{}': expected i/N, e.g. 2/8", excerpt(text)));
  }
  Shard shard{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    throw InvalidArgument(fmt::format("--shard '{}': i must be in 1..N and N >= 1", excerpt(text)));
  }
  return shard;
}

WorkspaceRequest workspace_request(const Study& study, const Variant& variant, long run) {
  const std::string file = fmt::format("{} base (sweep run {})", study.file, run);
  ReadContext context(file);
  const auto document = internal::parse_document(context, variant.scenario_text);
  context.throw_if_errors();
  WorkspaceRequest request = read_workspace_settings(context, *document, "", study.base_dir);
  context.throw_if_errors();
  if (!variant.model_text.empty()) {
    request.model_text =
        ModelText{variant.model_text, fmt::format("{} (sweep run {})", study.model_name, run)};
  }
  return request;
}

}  // namespace cdpr::io
