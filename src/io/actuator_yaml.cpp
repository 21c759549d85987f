// Motor and gearbox blocks (model files, scenarios) and the catalogue that names them.
#include <fmt/format.h>

#include "cdpr/io/catalogue.hpp"
#include "embedded_table.hpp"
#include "strict_yaml.hpp"

namespace cdpr::internal {
extern const std::pair<std::string_view, std::string_view> kBuiltinData[];
extern const int kBuiltinDataCount;
}  // namespace cdpr::internal

namespace cdpr::io {
namespace internal {

namespace {

enum class Bound { kPositive, kNonNegative, kFraction };

// A number of the block with its physical range; the error sits at the key.
double bounded(ReadContext& context, const MapReader& reader, const char* key, bool required,
               double fallback, Bound bound, const char* unit) {
  const auto value = reader.number(key, required);
  if (!value) return fallback;
  const double v = *value;
  const bool ok = bound == Bound::kPositive      ? v > 0.0
                  : bound == Bound::kNonNegative ? v >= 0.0
                                                 : (v > 0.0 && v <= 1.0);
  if (!ok) {
    const char* rule = bound == Bound::kPositive      ? "> 0"
                       : bound == Bound::kNonNegative ? ">= 0"
                                                      : "in (0, 1]";
    context.error(reader.get(key, required), reader.child_path(key),
                  fmt::format("must be {}{}{}, got {}", rule, *unit ? " " : "", unit, v));
  }
  return v;
}

}  // namespace

std::optional<Motor> read_motor(ReadContext& context, const YAML::Node& node,
                                const std::string& path) {
  const MapReader reader(
      context, node, path,
      {"name", "armature_resistance", "armature_inductance", "torque_constant", "back_emf_constant",
       "rotor_inertia", "viscous_friction", "voltage_max", "current_max", "source"});
  if (!reader.valid()) return std::nullopt;
  Motor motor;
  motor.name = reader.string("name", false).value_or("");
  const auto read = [&](const char* key, bool required, Bound bound, const char* unit) {
    return bounded(context, reader, key, required, 0.0, bound, unit);
  };
  motor.armature_resistance = read("armature_resistance", true, Bound::kPositive, "ohm");
  motor.armature_inductance = read("armature_inductance", false, Bound::kNonNegative, "H");
  motor.torque_constant = read("torque_constant", true, Bound::kPositive, "N m/A");
  motor.back_emf_constant = read("back_emf_constant", true, Bound::kNonNegative, "V s/rad");
  motor.rotor_inertia = read("rotor_inertia", true, Bound::kNonNegative, "kg m^2");
  motor.viscous_friction = read("viscous_friction", false, Bound::kNonNegative, "N m s/rad");
  motor.voltage_max = read("voltage_max", true, Bound::kPositive, "V");
  motor.current_max = read("current_max", false, Bound::kNonNegative, "A");
  motor.source = reader.string("source", false).value_or("");
  return motor;
}

std::optional<Gearbox> read_gearbox(ReadContext& context, const YAML::Node& node,
                                    const std::string& path) {
  const MapReader reader(context, node, path, {"name", "ratio", "inertia", "efficiency", "source"});
  if (!reader.valid()) return std::nullopt;
  Gearbox gearbox;
  gearbox.name = reader.string("name", false).value_or("");
  gearbox.ratio = bounded(context, reader, "ratio", true, 0.0, Bound::kPositive, "");
  gearbox.inertia =
      bounded(context, reader, "inertia", false, 0.0, Bound::kNonNegative, "kg m^2 (motor side)");
  gearbox.efficiency = bounded(context, reader, "efficiency", false, 1.0, Bound::kFraction, "");
  gearbox.source = reader.string("source", false).value_or("");
  return gearbox;
}

std::optional<Motor> read_motor_reference(ReadContext& context, const YAML::Node& node,
                                          const std::string& path, std::string& label) {
  if (!node.IsDefined()) return std::nullopt;
  if (!node.IsScalar()) {
    auto motor = read_motor(context, node, path);
    if (motor) label = "scenario motor '" + motor->name + "' (" + motor->source + ")";
    return motor;
  }
  const Catalogue& catalogue = builtin_catalogue();
  const auto it = catalogue.motors.find(node.Scalar());
  if (it == catalogue.motors.end()) {
    std::string known;
    for (const auto& [key, value] : catalogue.motors) known += (known.empty() ? "" : ", ") + key;
    context.error(node, path,
                  "unknown catalogue motor '" + node.Scalar() + "' (known: " + known + ")");
    return std::nullopt;
  }
  label = "catalogue motor '" + node.Scalar() + "' (" + it->second.source + ")";
  return it->second;
}

std::optional<Gearbox> read_gearbox_reference(ReadContext& context, const YAML::Node& node,
                                              const std::string& path, std::string& label) {
  if (!node.IsDefined()) return std::nullopt;
  if (!node.IsScalar()) {
    auto gearbox = read_gearbox(context, node, path);
    if (gearbox) label = "scenario gearbox '" + gearbox->name + "' (" + gearbox->source + ")";
    return gearbox;
  }
  const Catalogue& catalogue = builtin_catalogue();
  const auto it = catalogue.gearboxes.find(node.Scalar());
  if (it == catalogue.gearboxes.end()) {
    std::string known;
    for (const auto& [key, value] : catalogue.gearboxes) known += (known.empty() ? "" : ", ") + key;
    context.error(node, path,
                  "unknown catalogue gearbox '" + node.Scalar() + "' (known: " + known + ")");
    return std::nullopt;
  }
  label = "catalogue gearbox '" + node.Scalar() + "' (" + it->second.source + ")";
  return it->second;
}

}  // namespace internal

Catalogue parse_catalogue(std::string_view text, const std::string& file_name) {
  internal::ReadContext context(file_name);
  const auto document = internal::parse_document(context, text);
  context.throw_if_errors();
  const internal::MapReader root(context, *document, "", {"schema_version", "motors", "gearboxes"});
  context.throw_if_errors();
  internal::check_schema_version(context, root, 1);
  Catalogue catalogue;
  for (const char* section : {"motors", "gearboxes"}) {
    const YAML::Node node = root.get(section, true);
    if (!node.IsDefined()) continue;
    if (!node.IsMap()) {
      context.error(node, section, "expected a mapping name: {...}");
      continue;
    }
    if (!internal::check_named_map(context, node, section)) continue;
    for (const auto& item : node) {
      const std::string name = item.first.Scalar();
      const std::string path = std::string(section) + "." + name;
      if (std::string(section) == "motors") {
        if (auto motor = internal::read_motor(context, item.second, path)) {
          if (motor->name.empty()) motor->name = name;
          catalogue.motors.emplace(name, *motor);
        }
      } else if (auto gearbox = internal::read_gearbox(context, item.second, path)) {
        if (gearbox->name.empty()) gearbox->name = name;
        catalogue.gearboxes.emplace(name, *gearbox);
      }
    }
  }
  context.throw_if_errors();
  return catalogue;
}

const Catalogue& builtin_catalogue() {
  static const Catalogue catalogue = [] {
    const std::string_view text = internal::embedded_text(
        {cdpr::internal::kBuiltinData, static_cast<std::size_t>(cdpr::internal::kBuiltinDataCount)},
        "motors");
    return text.empty() ? Catalogue{} : parse_catalogue(text, "builtin:data/motors.yaml");
  }();
  return catalogue;
}

}  // namespace cdpr::io
