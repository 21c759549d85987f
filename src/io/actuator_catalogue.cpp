// data/actuator-catalogue.yaml: manufacturer figures in the manufacturers' units, every key
// carrying its unit. Read strictly and converted to SI once here (docs/model-format.md sec. 5.2).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include <fmt/format.h>

#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/safe_text.hpp"
#include "strict_yaml.hpp"

namespace cdpr::io {
namespace internal {
namespace {

constexpr double kRpm = std::numbers::pi / 30.0;  // rpm -> rad/s
// powers of ten divide, which rounds once (0.463 mH -> 0.000463 H, not 0.00046300000000000003)
constexpr double kGcm2 = 1e7;   // g cm^2 per kg m^2
constexpr double kKgcm2 = 1e4;  // kg cm^2 per kg m^2
constexpr double kMilli = 1e3;

// The figures of one entry: strings, numbers (null or absent = not sourced), errors at the key.
class Entry {
 public:
  Entry(ReadContext& context, const MapReader& reader) : context_(context), reader_(reader) {}

  std::optional<std::string> text(std::string_view key, bool required) const {
    return reader_.string(key, required);
  }

  // A number >= 0 (> 0 with positive); null means "not sourced" and is allowed unless required.
  std::optional<double> number(std::string_view key, bool required, bool positive = true) const {
    const YAML::Node node = reader_.get(key, required);
    if (!node.IsDefined()) return std::nullopt;
    if (node.IsNull()) {
      if (required) context_.error(node, reader_.child_path(key), "required figure is null");
      return std::nullopt;
    }
    const auto v = read_number(context_, node, reader_.child_path(key));
    if (v && (positive ? !(*v > 0.0) : *v < 0.0)) {
      context_.error(node, reader_.child_path(key),
                     fmt::format("must be {} 0, got {}", positive ? ">" : ">=", *v));
      return std::nullopt;
    }
    return v;
  }

  // A finite number of any sign (temperatures).
  std::optional<double> signed_number(std::string_view key) const {
    const YAML::Node node = reader_.get(key, false);
    if (!node.IsDefined() || node.IsNull()) return std::nullopt;
    return read_number(context_, node, reader_.child_path(key));
  }

  void integer(std::string_view key) const {
    if (reader_.has(key)) (void)reader_.integer(key, false);
  }

  // [lo, hi] with 0 < lo <= hi.
  std::optional<std::pair<double, double>> range(std::string_view key) const {
    const YAML::Node node = reader_.get(key, false);
    if (!node.IsDefined()) return std::nullopt;
    const std::string path = reader_.child_path(key);
    if (!node.IsSequence() || node.size() != 2) {
      context_.error(node, path, "expected a range [low, high]");
      return std::nullopt;
    }
    const auto lo = read_number(context_, node[0], path + "[0]");
    const auto hi = read_number(context_, node[1], path + "[1]");
    if (!lo || !hi) return std::nullopt;
    if (!(*lo > 0.0 && *lo <= *hi)) {
      context_.error(node, path, fmt::format("expected 0 < low <= high, got [{}, {}]", *lo, *hi));
      return std::nullopt;
    }
    return std::pair{*lo, *hi};
  }

  // A list of catalogue ids.
  std::vector<std::string> ids(std::string_view key) const {
    std::vector<std::string> out;
    const YAML::Node node = reader_.get(key, false);
    if (!node.IsDefined()) return out;
    const std::string path = reader_.child_path(key);
    if (!node.IsSequence()) {
      context_.error(node, path, "expected a sequence of catalogue ids");
      return out;
    }
    for (std::size_t k = 0; k < node.size(); ++k) {
      const std::string item_path = fmt::format("{}[{}]", path, k);
      context_.remember(item_path, node[k].Mark());
      if (auto id = read_string(context_, node[k], item_path)) out.push_back(*id);
    }
    return out;
  }

  // The value of key must be one of `choices`.
  std::optional<std::string> choice(std::string_view key, bool required,
                                    std::initializer_list<std::string_view> choices) const {
    auto value = text(key, required);
    if (!value) return value;
    for (const auto c : choices) {
      if (*value == c) return value;
    }
    std::string list;
    for (const auto c : choices) list += (list.empty() ? "" : ", ") + std::string(c);
    context_.error(reader_.get(key, required), reader_.child_path(key),
                   fmt::format("unknown value '{}' ({})", excerpt(*value), list));
    return std::nullopt;
  }

  // Two keys that name the same figure must agree (the catalogue's aliases); the error sits at
  // the second. Returns the figure.
  std::optional<double> same(std::string_view key_a, std::optional<double> a,
                             std::string_view key_b, std::optional<double> b) const {
    if (a && b && *a != *b) {
      context_.error(
          reader_.get(key_b, false), reader_.child_path(key_b),
          fmt::format("{} differs from {} = {} (both name the same figure)", *b, key_a, *a));
    }
    return a ? a : b;
  }
  std::optional<double> same(std::string_view key_a, std::string_view key_b) const {
    return same(key_a, number(key_a, false), key_b, number(key_b, false));
  }

  [[nodiscard]] const MapReader& reader() const { return reader_; }

 private:
  ReadContext& context_;
  const MapReader& reader_;
};

// `source: {url, edition, archived_copy}` as one line.
std::string read_source(ReadContext& context, const MapReader& entry) {
  const MapReader s(context, entry.get("source", true), entry.child_path("source"),
                    {"url", "edition", "archived_copy"});
  if (!s.valid()) return {};
  std::string text = s.string("url", true).value_or("");
  if (const auto e = s.string("edition", true)) text += "; " + *e;
  if (const auto a = s.string("archived_copy", false)) text += "; archived copy " + *a;
  return text;
}

// checks: values computed from the entry's own figures. Recomputed here, so an edited or
// mistyped figure is refused instead of loaded.
void verify_checks(ReadContext& context, const MapReader& entry, double kn_rpm_per_v,
                   double kt_mnm_per_a, double voltage, double resistance,
                   std::optional<double> i0_a, std::optional<double> stall_mnm,
                   std::optional<double> no_load_rpm) {
  if (!entry.has("checks")) return;
  const MapReader c(context, entry.get("checks", false), entry.child_path("checks"),
                    {"kn_x_kt_over_30000_per_pi", "stall_torque_kt_U_over_R_mNm",
                     "no_load_speed_kn_U_minus_I0R_rpm", "flag", "note"});
  if (!c.valid()) return;
  const auto compare = [&](std::string_view key, double computed, double tolerance,
                           const char* from) -> std::optional<double> {
    const auto stated = c.number(key, true);
    if (stated && std::abs(*stated - computed) > tolerance) {
      context.error(c.get(key, true), c.child_path(key),
                    fmt::format("stated {}, but {} gives {:.6g}: a figure of this entry was "
                                "changed or mistyped",
                                *stated, from, computed));
    }
    return stated;
  };
  const double product = kn_rpm_per_v * kt_mnm_per_a / (30000.0 / std::numbers::pi);
  compare("kn_x_kt_over_30000_per_pi", product, 6e-4,
          "speed_constant_rpm_per_V * torque_constant_mNm_per_A / (30000/pi)");
  const double stall = kt_mnm_per_a * voltage / resistance;
  compare("stall_torque_kt_U_over_R_mNm", stall, 0.51,
          "torque_constant_mNm_per_A * nominal_voltage_V / terminal_resistance_Ohm");
  double no_load = 0.0;
  if (i0_a) {
    no_load = kn_rpm_per_v * (voltage - *i0_a * resistance);
    compare("no_load_speed_kn_U_minus_I0R_rpm", no_load, 0.51,
            "speed_constant_rpm_per_V * (nominal_voltage_V - no_load_current * "
            "terminal_resistance_Ohm)");
  }
  (void)c.string("note", false);
  // flag: true exactly where a check deviates from its catalogue figure by more than 2 %
  const YAML::Node flag_node = c.get("flag", true);
  if (!flag_node.IsDefined()) return;
  const auto flag = read_bool(context, flag_node, c.child_path("flag"));
  bool off = std::abs(product - 1.0) > 0.02;
  if (stall_mnm) off = off || std::abs(stall / *stall_mnm - 1.0) > 0.02;
  if (i0_a && no_load_rpm) off = off || std::abs(no_load / *no_load_rpm - 1.0) > 0.02;
  if (flag && *flag != off) {
    context.error(flag_node, c.child_path("flag"),
                  fmt::format("is {}, but the checks {} deviate by more than 2 %", *flag,
                              off ? "do" : "do not"));
  }
}

std::optional<Motor> read_catalogue_motor(ReadContext& context, const YAML::Node& node,
                                          const std::string& path, std::string& id,
                                          std::vector<std::string>& compatible) {
  const MapReader reader(context, node, path,
                         {"id",
                          "manufacturer",
                          "model",
                          "variant",
                          "order_number",
                          "motor_type",
                          "assigned_power_W",
                          "nominal_voltage_V",
                          "no_load_speed_rpm",
                          "no_load_current_mA",
                          "nominal_speed_rpm",
                          "nominal_torque_mNm",
                          "nominal_current_A",
                          "stall_torque_mNm",
                          "stall_current_A",
                          "max_efficiency_pct",
                          "terminal_resistance_Ohm",
                          "terminal_inductance_mH",
                          "torque_constant_mNm_per_A",
                          "speed_constant_rpm_per_V",
                          "speed_torque_gradient_rpm_per_mNm",
                          "mechanical_time_constant_ms",
                          "rotor_inertia_gcm2",
                          "thermal_resistance_housing_ambient_K_per_W",
                          "thermal_resistance_winding_housing_K_per_W",
                          "thermal_time_constant_winding_s",
                          "thermal_time_constant_motor_s",
                          "max_winding_temperature_degC",
                          "max_speed_rpm",
                          "pole_pairs",
                          "phases",
                          "commutator_segments",
                          "mass_g",
                          "ambient_temperature_range_degC",
                          "price_EUR_1to4",
                          "compatible_gearheads",
                          "source",
                          "confidence",
                          "checks"});
  if (!reader.valid()) return std::nullopt;
  const Entry e(context, reader);
  id = e.text("id", true).value_or("");
  const auto manufacturer = e.text("manufacturer", true);
  const auto model = e.text("model", true);
  const auto variant = e.text("variant", false);
  const auto order = e.text("order_number", false);
  (void)e.choice("motor_type", true, {"brushed_dc", "brushless_ec"});
  (void)e.choice("confidence", true, {"datasheet-text", "secondary"});
  (void)e.text("ambient_temperature_range_degC", false);
  for (const char* key : {"pole_pairs", "phases", "commutator_segments"}) e.integer(key);
  for (const char* key :
       {"assigned_power_W", "max_efficiency_pct", "speed_torque_gradient_rpm_per_mNm",
        "mechanical_time_constant_ms", "price_EUR_1to4"}) {
    (void)e.number(key, false);
  }
  const auto voltage = e.number("nominal_voltage_V", true);
  const auto resistance = e.number("terminal_resistance_Ohm", true);
  const auto inductance = e.number("terminal_inductance_mH", false, false);
  const auto kt = e.number("torque_constant_mNm_per_A", true);
  const auto kn = e.number("speed_constant_rpm_per_V", true);
  const auto inertia = e.number("rotor_inertia_gcm2", true, false);
  const auto i0 = e.number("no_load_current_mA", false, false);
  const auto n0 = e.number("no_load_speed_rpm", false);
  const auto stall_torque = e.number("stall_torque_mNm", false);
  compatible = e.ids("compatible_gearheads");

  Motor motor;
  motor.name = fmt::format("{} {}{}{}", manufacturer.value_or(""), model.value_or(""),
                           variant ? ", " + *variant : "", order ? " (" + *order + ")" : "");
  motor.source = read_source(context, reader);
  if (!voltage || !resistance || !kt || !kn || !inertia) return std::nullopt;
  verify_checks(context, reader, *kn, *kt, *voltage, *resistance,
                i0 ? std::optional(*i0 / kMilli) : std::nullopt, stall_torque, n0);

  // SI, once: mNm -> N m, mH -> H, gcm2 -> kg m^2, rpm -> rad/s, rpm/V -> V s/rad
  motor.armature_resistance = *resistance;
  motor.armature_inductance = inductance.value_or(0.0) / kMilli;
  motor.torque_constant = *kt / kMilli;
  motor.back_emf_constant = 1.0 / (*kn * kRpm);
  motor.rotor_inertia = *inertia / kGcm2;
  motor.voltage_max = *voltage;
  const auto scaled = [](std::optional<double> v, double factor) {
    return v ? std::optional(*v * factor) : std::nullopt;
  };
  const auto milli = [](std::optional<double> v) {
    return v ? std::optional(*v / kMilli) : std::nullopt;
  };
  motor.current_nominal = e.number("nominal_current_A", false);
  motor.torque_nominal = milli(e.number("nominal_torque_mNm", false));
  motor.current_peak = e.number("stall_current_A", false);
  motor.torque_peak = milli(stall_torque);
  motor.speed_max = scaled(e.number("max_speed_rpm", false), kRpm);
  motor.no_load_speed = scaled(n0, kRpm);
  motor.no_load_current = milli(i0);
  motor.nominal_speed = scaled(e.number("nominal_speed_rpm", false, false), kRpm);
  motor.thermal_resistance_housing = e.number("thermal_resistance_housing_ambient_K_per_W", false);
  motor.thermal_resistance_winding = e.number("thermal_resistance_winding_housing_K_per_W", false);
  motor.thermal_time_constant_winding = e.number("thermal_time_constant_winding_s", false);
  motor.thermal_time_constant_motor = e.number("thermal_time_constant_motor_s", false);
  motor.winding_temperature_max = e.signed_number("max_winding_temperature_degC");
  motor.mass = milli(e.number("mass_g", false));
  // Derived, not catalogue figures: the no-load loss C_M I_0 at the no-load speed, as a Coulomb
  // torque (kept, unused) and as the viscous B = C_M I_0 / w_0 the dynamics use.
  if (motor.no_load_current && motor.no_load_speed) {
    motor.friction_torque = motor.torque_constant * *motor.no_load_current;
    motor.viscous_friction = *motor.friction_torque / *motor.no_load_speed;
  }
  return motor;
}

// "343/8" -> 42.875; nullopt (after an error) unless two positive integers.
std::optional<double> fraction(ReadContext& context, const MapReader& reader,
                               std::string_view key) {
  const auto text = reader.string(key, false);
  if (!text) return std::nullopt;
  long num = 0, den = 0;
  char slash = 0;
  char rest = 0;
  if (std::sscanf(text->c_str(), "%ld %c %ld %c", &num, &slash, &den, &rest) != 3 || slash != '/' ||
      num <= 0 || den <= 0) {
    context.error(
        reader.get(key, false), reader.child_path(key),
        "expected a reduction 'a/b' of two positive integers, got '" + excerpt(*text) + "'");
    return std::nullopt;
  }
  return static_cast<double>(num) / static_cast<double>(den);
}

std::optional<Gearbox> read_catalogue_gearbox(ReadContext& context, const YAML::Node& node,
                                              const std::string& path, std::string& id,
                                              std::vector<std::string>& compatible) {
  const MapReader reader(context, node, path,
                         {"id",
                          "manufacturer",
                          "model",
                          "version",
                          "note",
                          "order_number",
                          "gearhead_type",
                          "reduction",
                          "ratio_nominal",
                          "reduction_absolute",
                          "ratio_exact",
                          "stages",
                          "max_continuous_torque_Nm",
                          "max_intermittent_torque_Nm",
                          "max_efficiency_pct",
                          "mass_inertia_gcm2",
                          "average_backlash_no_load_deg",
                          "max_continuous_input_speed_rpm",
                          "max_intermittent_input_speed_rpm",
                          "max_motor_shaft_diameter_mm",
                          "max_transmittable_power_continuous_W",
                          "max_transmittable_power_intermittent_W",
                          "gearhead_length_L1_mm",
                          "mass_g",
                          "mass_kg",
                          "direction_drive_to_output",
                          "price_EUR_1to4",
                          "status",
                          "nominal_output_torque_T2N_Nm",
                          "max_acceleration_torque_T2B_Nm",
                          "max_output_torque_T2B_Nm",
                          "max_torque_T2a_Nm",
                          "emergency_stop_torque_Nm",
                          "efficiency_full_load_pct",
                          "efficiency_full_load_pct_range",
                          "mass_moment_of_inertia_J1_kgcm2",
                          "mass_moment_of_inertia_J1_kgcm2_range",
                          "nominal_input_speed_n1N_rpm",
                          "mean_thermal_input_speed_n1N_rpm",
                          "max_input_speed_n1Max_rpm",
                          "max_input_speed_n1Limit_rpm",
                          "max_input_speed_rpm",
                          "idle_torque_T012_Nm",
                          "running_noise_dB",
                          "service_life_h",
                          "service_life_L10h_h",
                          "backlash_arcmin",
                          "max_torsional_backlash_arcmin",
                          "torsional_rigidity_Nm_per_arcmin_range",
                          "compatible_motors",
                          "source",
                          "confidence"});
  if (!reader.valid()) return std::nullopt;
  const Entry e(context, reader);
  id = e.text("id", true).value_or("");
  const auto manufacturer = e.text("manufacturer", true);
  const auto model = e.text("model", true);
  const auto order = e.text("order_number", false);
  (void)e.choice("gearhead_type", true, {"planetary", "strain_wave", "spur"});
  (void)e.choice("confidence", true, {"datasheet-text", "secondary"});
  for (const char* key : {"version", "note", "reduction", "direction_drive_to_output", "status",
                          "running_noise_dB", "service_life_h", "max_torsional_backlash_arcmin"}) {
    (void)e.text(key, false);
  }
  e.integer("stages");
  for (const char* key :
       {"average_backlash_no_load_deg", "max_motor_shaft_diameter_mm",
        "max_transmittable_power_continuous_W", "max_transmittable_power_intermittent_W",
        "gearhead_length_L1_mm", "price_EUR_1to4", "max_torque_T2a_Nm", "idle_torque_T012_Nm",
        "service_life_L10h_h", "backlash_arcmin"}) {
    (void)e.number(key, false);
  }
  (void)e.range("torsional_rigidity_Nm_per_arcmin_range");
  const auto nominal = e.number("ratio_nominal", true);
  compatible = e.ids("compatible_motors");

  Gearbox gearbox;
  gearbox.name = fmt::format("{} {}{}", manufacturer.value_or(""), model.value_or(""),
                             order ? " (" + *order + ")" : "");
  gearbox.source = read_source(context, reader);

  // ratio: the exact reduction where the catalogue gives it, else the nominal one
  const auto exact = fraction(context, reader, "reduction_absolute");
  if (const auto stated = e.number("ratio_exact", false); stated && exact) {
    if (std::abs(*stated - *exact) > 5.1e-5 * std::max(1.0, *exact)) {
      context.error(reader.get("ratio_exact", false), reader.child_path("ratio_exact"),
                    fmt::format("{} differs from reduction_absolute = {:.6g}", *stated, *exact));
    }
  }
  if (!nominal) return std::nullopt;
  gearbox.ratio = exact.value_or(*nominal);

  // input inertia: one figure, else the largest hub or range end (depends on the motor shaft)
  if (const auto j = e.number("mass_inertia_gcm2", false, false)) {
    gearbox.inertia = *j / kGcm2;
  } else if (reader.has("mass_moment_of_inertia_J1_kgcm2")) {
    const YAML::Node hubs = reader.get("mass_moment_of_inertia_J1_kgcm2", false);
    const std::string hub_path = reader.child_path("mass_moment_of_inertia_J1_kgcm2");
    if (!hubs.IsMap() || hubs.size() == 0) {
      context.error(hubs, hub_path, "expected a mapping hub: inertia [kg cm^2]");
    } else {
      for (const auto& hub : hubs) {
        const std::string p = hub_path + "." + hub.first.Scalar();
        if (const auto v = read_number(context, hub.second, p)) {
          gearbox.inertia = std::max(gearbox.inertia, *v / kKgcm2);
        }
      }
    }
  } else if (const auto r = e.range("mass_moment_of_inertia_J1_kgcm2_range")) {
    gearbox.inertia = r->second / kKgcm2;
  }

  // efficiency: the catalogue's maximum (maxon) or full-load figure; of a range the lower end
  const auto pct = e.same("efficiency_full_load_pct", "max_efficiency_pct");
  const auto pct_range = e.range("efficiency_full_load_pct_range");
  if (pct) {
    gearbox.efficiency = *pct / 100.0;
  } else if (pct_range) {
    gearbox.efficiency = pct_range->first / 100.0;
  } else {
    context.error(node, path,
                  "no efficiency: give max_efficiency_pct, efficiency_full_load_pct or "
                  "efficiency_full_load_pct_range");
  }
  if (!(gearbox.efficiency > 0.0 && gearbox.efficiency <= 1.0)) {
    context.error(node, path,
                  fmt::format("efficiency {} % is not in (0, 100]", gearbox.efficiency * 100.0));
  }

  // limits: continuous and intermittent output torque, emergency-stop torque, input speeds
  // (Beckhoff's T2N, T2B, n1Max / n1Limit and n1N have same-unit aliases in maxon's names)
  gearbox.torque_rated = e.same("nominal_output_torque_T2N_Nm", "max_continuous_torque_Nm");
  const auto t2b = e.same("max_acceleration_torque_T2B_Nm", "max_output_torque_T2B_Nm");
  gearbox.torque_repeated_peak =
      e.same(t2b && reader.has("max_output_torque_T2B_Nm") ? "max_output_torque_T2B_Nm"
                                                           : "max_acceleration_torque_T2B_Nm",
             t2b, "max_intermittent_torque_Nm", e.number("max_intermittent_torque_Nm", false));
  gearbox.torque_momentary = e.number("emergency_stop_torque_Nm", false);
  const auto rpm = [](std::optional<double> v) {
    return v ? std::optional(*v * kRpm) : std::nullopt;
  };
  const auto n1_max = e.same("max_input_speed_n1Max_rpm", "max_input_speed_n1Limit_rpm");
  gearbox.input_speed_max =
      rpm(e.same(reader.has("max_input_speed_n1Limit_rpm") ? "max_input_speed_n1Limit_rpm"
                                                           : "max_input_speed_n1Max_rpm",
                 n1_max, "max_input_speed_rpm", e.number("max_input_speed_rpm", false)));
  if (!gearbox.input_speed_max) {
    gearbox.input_speed_max = rpm(e.number("max_intermittent_input_speed_rpm", false));
  }
  const auto n1n = e.same("nominal_input_speed_n1N_rpm", "mean_thermal_input_speed_n1N_rpm");
  gearbox.input_speed_rated = rpm(n1n ? n1n : e.number("max_continuous_input_speed_rpm", false));
  const auto grams = e.number("mass_g", false);
  const auto kilos = e.number("mass_kg", false);
  if (grams || kilos) gearbox.mass = grams ? *grams / kMilli : *kilos;
  return gearbox;
}

}  // namespace
}  // namespace internal

Catalogue parse_actuator_catalogue(std::string_view text, const std::string& file_name) {
  internal::ReadContext context(file_name);
  const auto document = internal::parse_document(context, text);
  context.throw_if_errors();
  internal::check_file_kind(context, *document, internal::FileKind::kCatalogue);
  context.throw_if_errors();
  const internal::MapReader root(context, *document, "",
                                 {"schema_version", "catalogue", "motors", "gearheads"});
  context.throw_if_errors();
  internal::check_schema_version(context, root, 1);
  (void)root.string("catalogue", true);
  Catalogue catalogue;
  std::map<std::string, YAML::Mark> seen;
  std::vector<std::pair<std::string, YAML::Node>> listed;  // "motors[3]", node of the id list
  for (const char* section : {"motors", "gearheads"}) {
    const YAML::Node list = root.get(section, true);
    if (!list.IsDefined()) continue;
    if (!list.IsSequence()) {
      context.error(list, section, "expected a sequence of entries (- id: ...)");
      continue;
    }
    const bool motors = std::string_view(section) == "motors";
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string path = fmt::format("{}[{}]", section, k);
      std::string id;
      std::vector<std::string> compatible;
      bool ok = false;
      if (motors) {
        auto motor = internal::read_catalogue_motor(context, list[k], path, id, compatible);
        if (motor && !id.empty()) ok = catalogue.motors.emplace(id, std::move(*motor)).second;
      } else {
        auto gearbox = internal::read_catalogue_gearbox(context, list[k], path, id, compatible);
        if (gearbox && !id.empty())
          ok = catalogue.gearboxes.emplace(id, std::move(*gearbox)).second;
      }
      if (id.empty()) continue;
      const YAML::Node id_node = list[k]["id"];
      if (const auto [it, fresh] = seen.emplace(id, id_node.Mark()); !fresh) {
        context.error(
            id_node, path + ".id",
            fmt::format("duplicate id '{}' (first at line {})", excerpt(id), it->second.line + 1));
        continue;
      }
      if (!ok) continue;
      catalogue.origin[id] = file_name;
      catalogue.compatible[id] = compatible;
      // figures the entry reader validated as numbers (an error there has stopped the load)
      const auto figure = [&](const char* key, std::map<std::string, double>& into) {
        const YAML::Node n = list[k][key];
        if (!n.IsDefined() || !n.IsScalar() || n.IsNull()) return;
        try {
          into[id] = n.as<double>();
        } catch (const YAML::Exception&) {
        }
      };
      figure("price_EUR_1to4", catalogue.price_eur);
      if (motors) figure("assigned_power_W", catalogue.assigned_power_w);
      listed.emplace_back(path, list[k][motors ? "compatible_gearheads" : "compatible_motors"]);
    }
  }
  // every compatible id names an entry of the other kind
  for (const auto& [path, node] : listed) {
    if (!node.IsDefined() || !node.IsSequence()) continue;
    const bool motor = path.rfind("motors", 0) == 0;
    for (std::size_t k = 0; k < node.size(); ++k) {
      const std::string id = node[k].IsScalar() ? node[k].Scalar() : "";
      const bool known = motor ? catalogue.gearboxes.count(id) > 0 : catalogue.motors.count(id) > 0;
      if (!known) {
        context.error(
            node[k],
            fmt::format("{}.{}[{}]", path, motor ? "compatible_gearheads" : "compatible_motors", k),
            fmt::format("'{}' is not a {} of this catalogue", excerpt(id),
                        motor ? "gearhead" : "motor"));
      }
    }
  }
  context.throw_if_errors();
  return catalogue;
}

}  // namespace cdpr::io
