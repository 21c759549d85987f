// Motor and gearbox blocks (model files, scenarios) and the catalogue that names them.
#include <fmt/format.h>

#include "actuator_fields.hpp"
#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/safe_text.hpp"
#include "embedded_table.hpp"
#include "strict_yaml.hpp"

namespace cdpr::internal {
extern const std::pair<std::string_view, std::string_view> kBuiltinData[];
extern const int kBuiltinDataCount;
}  // namespace cdpr::internal

namespace cdpr::io {
namespace internal {

namespace {

const char* rule_text(Bound bound) {
  switch (bound) {
    case Bound::kPositive:
      return "> 0";
    case Bound::kNonNegative:
      return ">= 0";
    case Bound::kFraction:
      return "in (0, 1]";
    case Bound::kFinite:
      return "finite";
  }
  return "";
}

bool in_bound(double v, Bound bound) {
  switch (bound) {
    case Bound::kPositive:
      return v > 0.0;
    case Bound::kNonNegative:
      return v >= 0.0;
    case Bound::kFraction:
      return v > 0.0 && v <= 1.0;
    case Bound::kFinite:
      return true;  // read_number already refuses NaN and Inf
  }
  return false;
}

// A number of the block with its physical range; the error sits at the key.
std::optional<double> bounded(ReadContext& context, const MapReader& reader, std::string_view key,
                              bool required, Bound bound, const char* unit) {
  const auto value = reader.number(key, required);
  if (!value) return std::nullopt;
  if (!in_bound(*value, bound)) {
    context.error(
        reader.get(key, required), reader.child_path(key),
        fmt::format("must be {}{}{}, got {}", rule_text(bound), *unit ? " " : "", unit, *value));
  }
  return value;
}

double bounded(ReadContext& context, const MapReader& reader, std::string_view key, bool required,
               double fallback, Bound bound, const char* unit) {
  return bounded(context, reader, key, required, bound, unit).value_or(fallback);
}

// The allowed keys of a block: its fixed keys, then the table's optional ones.
template <typename Struct, std::size_t N>
std::vector<std::string_view> keys_with(std::initializer_list<std::string_view> fixed,
                                        const std::array<OptionalField<Struct>, N>& table) {
  std::vector<std::string_view> keys(fixed);
  for (const auto& field : table) keys.push_back(field.key);
  return keys;
}

template <typename Struct, std::size_t N>
void read_optional_fields(ReadContext& context, const MapReader& reader,
                          const std::array<OptionalField<Struct>, N>& table, Struct& out) {
  for (const auto& field : table) {
    out.*field.member = bounded(context, reader, field.key, false, field.bound, field.unit);
  }
}

}  // namespace

std::optional<Motor> read_motor(ReadContext& context, const YAML::Node& node,
                                const std::string& path) {
  static const std::vector<std::string_view> kKeys = keys_with(
      {"name", "armature_resistance", "armature_inductance", "torque_constant", "back_emf_constant",
       "rotor_inertia", "viscous_friction", "voltage_max", "current_max", "source"},
      kMotorOptionalFields);
  const MapReader reader(context, node, path, kKeys);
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
  read_optional_fields(context, reader, kMotorOptionalFields, motor);
  return motor;
}

std::optional<Gearbox> read_gearbox(ReadContext& context, const YAML::Node& node,
                                    const std::string& path) {
  static const std::vector<std::string_view> kKeys =
      keys_with({"name", "ratio", "inertia", "efficiency", "source"}, kGearboxOptionalFields);
  const MapReader reader(context, node, path, kKeys);
  if (!reader.valid()) return std::nullopt;
  Gearbox gearbox;
  gearbox.name = reader.string("name", false).value_or("");
  gearbox.ratio = bounded(context, reader, "ratio", true, 0.0, Bound::kPositive, "");
  gearbox.inertia =
      bounded(context, reader, "inertia", false, 0.0, Bound::kNonNegative, "kg m^2 (motor side)");
  gearbox.efficiency = bounded(context, reader, "efficiency", false, 1.0, Bound::kFraction, "");
  gearbox.source = reader.string("source", false).value_or("");
  read_optional_fields(context, reader, kGearboxOptionalFields, gearbox);
  return gearbox;
}

// The file is ours and block style: a top-level key starts in column 0, an entry's name in
// column 2.
std::string motors_file_entry(std::string_view text, std::string_view section,
                              std::string_view id) {
  std::string out;
  out.reserve(text.size());
  bool in_section = false, in_entry = false, found = false;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t stop = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, stop - start);
    const bool top = !line.empty() && line[0] != ' ' && line[0] != '#';
    if (top) {
      in_section = line.substr(0, line.find(':')) == section;
      in_entry = false;
    } else if (in_section && line.size() > 2 && line.substr(0, 2) == "  " && line[2] != ' ' &&
               line[2] != '#') {
      in_entry = line.substr(2, line.find(':') - 2) == id;
      found = found || in_entry;
    }
    if (in_entry || (top && (in_section || line.rfind("schema_version", 0) == 0))) {
      out += line;
    } else if (top) {
      out += line.substr(0, line.find(':'));
      out += ": {}";  // the other section, present and empty
    }
    out += '\n';
    start = stop + 1;
  }
  return found ? out : std::string();
}

namespace {

// Entry `id` of `section` ("motors" or "gearboxes") of data/motors.yaml alone, or nothing when
// the file has no such entry. Parsing only the entry named: the whole file cost 10 M
// instructions, most of a scenario's load.
std::optional<Catalogue> builtin_motors_entry(std::string_view section, const std::string& id) {
  const std::span<const internal::EmbeddedFile> files{
      cdpr::internal::kBuiltinData, static_cast<std::size_t>(cdpr::internal::kBuiltinDataCount)};
  const std::string text = motors_file_entry(internal::embedded_text(files, "motors"), section, id);
  if (text.empty()) return std::nullopt;
  return parse_catalogue(text, "builtin:data/motors.yaml");
}

}  // namespace

std::optional<Motor> read_motor_reference(ReadContext& context, const YAML::Node& node,
                                          const std::string& path, std::string& label) {
  if (!node.IsDefined()) return std::nullopt;
  if (!node.IsScalar()) {
    auto motor = read_motor(context, node, path);
    if (motor) label = "scenario motor '" + motor->name + "' (" + motor->source + ")";
    return motor;
  }
  // the small file's entry first: parsing the whole catalogue costs more than a paper-case run
  const std::optional<Catalogue> one = builtin_motors_entry("motors", node.Scalar());
  const Catalogue& catalogue = one ? *one : builtin_catalogue();
  const auto it = catalogue.motors.find(node.Scalar());
  if (it == catalogue.motors.end()) {
    std::string known;
    for (const auto& [key, value] : catalogue.motors) known += (known.empty() ? "" : ", ") + key;
    context.error(
        node, path,
        "unknown catalogue motor '" + excerpt(node.Scalar()) + "' (known: " + known + ")");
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
  const std::optional<Catalogue> one = builtin_motors_entry("gearboxes", node.Scalar());
  const Catalogue& catalogue = one ? *one : builtin_catalogue();
  const auto it = catalogue.gearboxes.find(node.Scalar());
  if (it == catalogue.gearboxes.end()) {
    std::string known;
    for (const auto& [key, value] : catalogue.gearboxes) known += (known.empty() ? "" : ", ") + key;
    context.error(
        node, path,
        "unknown catalogue gearbox '" + excerpt(node.Scalar()) + "' (known: " + known + ")");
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
  internal::check_file_kind(context, *document, internal::FileKind::kCatalogue);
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
          catalogue.origin[name] = file_name;
        }
      } else if (auto gearbox = internal::read_gearbox(context, item.second, path)) {
        if (gearbox->name.empty()) gearbox->name = name;
        catalogue.gearboxes.emplace(name, *gearbox);
        catalogue.origin[name] = file_name;
      }
    }
  }
  context.throw_if_errors();
  return catalogue;
}

Catalogue load_catalogue_file(const std::string& path) {
  const std::string text = read_text_file(path);
  internal::ReadContext context(path);
  const auto document = internal::parse_document(context, text);
  context.throw_if_errors();
  if (document->IsMap() && (*document)["gearheads"].IsDefined()) {
    return parse_actuator_catalogue(text, path);
  }
  return parse_catalogue(text, path);
}

void merge_catalogue(Catalogue& into, const Catalogue& more) {
  std::vector<Diagnostic> clashes;
  const auto clash = [&](const std::string& id) {
    const auto a = into.origin.find(id);
    const auto b = more.origin.find(id);
    clashes.push_back({b == more.origin.end() ? "catalogue" : b->second, 1, 1, id,
                       "id already defined in " +
                           (a == into.origin.end() ? std::string("the catalogue") : a->second)});
  };
  for (const auto& [id, motor] : more.motors) {
    if (into.motors.count(id) || into.gearboxes.count(id)) clash(id);
  }
  for (const auto& [id, gearbox] : more.gearboxes) {
    if (into.motors.count(id) || into.gearboxes.count(id)) clash(id);
  }
  if (!clashes.empty()) throw FileError(std::move(clashes));
  into.motors.insert(more.motors.begin(), more.motors.end());
  into.gearboxes.insert(more.gearboxes.begin(), more.gearboxes.end());
  into.compatible.insert(more.compatible.begin(), more.compatible.end());
  into.origin.insert(more.origin.begin(), more.origin.end());
  into.price_eur.insert(more.price_eur.begin(), more.price_eur.end());
  into.assigned_power_w.insert(more.assigned_power_w.begin(), more.assigned_power_w.end());
}

const Catalogue& builtin_catalogue() {
  static const Catalogue catalogue = [] {
    const std::span<const internal::EmbeddedFile> files{
        cdpr::internal::kBuiltinData, static_cast<std::size_t>(cdpr::internal::kBuiltinDataCount)};
    Catalogue merged;
    if (const auto text = internal::embedded_text(files, "motors"); !text.empty()) {
      merged = parse_catalogue(text, "builtin:data/motors.yaml");
    }
    if (const auto text = internal::embedded_text(files, "actuator-catalogue"); !text.empty()) {
      merge_catalogue(merged,
                      parse_actuator_catalogue(text, "builtin:data/actuator-catalogue.yaml"));
    }
    return merged;
  }();
  return catalogue;
}

}  // namespace cdpr::io
