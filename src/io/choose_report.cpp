// The HTML reports of a choose folder and a workspace folder (docs/choose.md sec. 7): inline
// SVG and tables, and the workspace's 3-D view (workspace_view.hpp, its one script).
#include "cdpr/io/choose_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cdpr/io/model_io.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/version.hpp"
#include "workspace_view.hpp"

namespace cdpr::io {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void refuse(const std::string& file, const std::string& message) {
  throw FileError({{file, 1, 1, "(root)", message}});
}

Json read_json(const std::string& path) {
  Json j = Json::parse(read_text_file(path), nullptr, false);
  if (!j.is_object()) refuse(path, "not a JSON object");
  return j;
}

std::string number_or(const Json& v, const char* format, const char* otherwise) {
  return v.is_number() ? fmt::format(fmt::runtime(format), v.get<double>()) : otherwise;
}

// Feasible fraction against drive mass: every candidate with a known mass, the front ringed.
std::string front_svg(const Json& ranking, const Json& front) {
  constexpr double kW = 640, kH = 360, kL = 60, kB = 40, kT = 15, kR = 15;
  double max_mass = 0;
  for (const Json& e : ranking) {
    if (e["mass_kg"].is_number()) max_mass = std::max(max_mass, e["mass_kg"].get<double>());
  }
  if (max_mass <= 0) return "<p>No candidate has a mass in the catalogue.</p>";
  const double xmax = std::ceil(max_mass * 1.1);
  const auto X = [&](double m) { return kL + (kW - kL - kR) * m / xmax; };
  const auto Y = [&](double f) { return kT + (kH - kT - kB) * (1.0 - f); };
  std::string s = fmt::format(
      "<svg viewBox=\"0 0 {} {}\" width=\"{}\" height=\"{}\" role=\"img\" "
      "aria-label=\"feasible fraction against drive mass\">",
      kW, kH, kW, kH);
  s += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" "
      "stroke=\"#888\"/>",
      kL, kT, kW - kL - kR, kH - kT - kB);
  for (int k = 0; k <= 4; ++k) {
    const double f = k / 4.0;
    s += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"end\">{:.2f}</text>",
                     kL - 4, Y(f) + 4, f);
    const double m = xmax * k / 4.0;
    s +=
        fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">{:.1f}</text>",
                    X(m), kH - kB + 14, m);
  }
  s += fmt::format(
      "<text x=\"{}\" y=\"{}\" font-size=\"12\" text-anchor=\"middle\">drive mass, "
      "3 motors + gearheads [kg]</text>",
      (kL + kW - kR) / 2, kH - 6);
  s += fmt::format(
      "<text x=\"14\" y=\"{}\" font-size=\"12\" transform=\"rotate(-90 14 {})\" "
      "text-anchor=\"middle\">feasible fraction of the required box</text>",
      (kT + kH - kB) / 2, (kT + kH - kB) / 2);
  std::set<int> on_front;
  for (const Json& f : front) on_front.insert(f["index"].get<int>());
  for (const Json& e : ranking) {
    if (!e["mass_kg"].is_number()) continue;
    const double x = X(e["mass_kg"].get<double>()), y = Y(e["feasible_fraction"].get<double>());
    const bool ok = e["feasible"].get<bool>();
    const int index = e["index"].get<int>();
    s += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"5\" fill=\"{}\" stroke=\"{}\" "
        "stroke-width=\"{}\"><title>#{} {} + {} R={} m: {}</title></circle>",
        x, y, ok ? "#2a9d3a" : "#bbb", on_front.count(index) ? "#d62728" : "#555",
        on_front.count(index) ? 3 : 1, index, html_escape(e["motor"].get<std::string>()),
        html_escape(e["gearbox"].is_string() ? e["gearbox"].get<std::string>() : "direct"),
        e["drum_radius"].get<double>(),
        html_escape(ok ? "feasible" : "rejected by " + e["rejected_by"].get<std::string>()));
  }
  return s + "</svg>";
}

// A workspace folder's grid points: the 3-D view and the z-slices (web/src/workspace3d.js).
std::string workspace_figures(const std::string& points_csv, const Json& summary) {
  return internal::workspace_view_section(
      internal::read_workspace_points(points_csv, summary["resolution"].get<int>()), summary);
}

}  // namespace

bool is_workspace_folder(const std::string& dir) {
  const std::filesystem::path p = std::filesystem::path(dir) / "summary.json";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) return false;
  const auto summary = nlohmann::json::parse(read_text_file(p.string()), nullptr, false);
  return summary.is_object() && !summary.contains("kind") && summary.contains("grid") &&
         summary.contains("inscribed_box") && summary.contains("fraction");
}

std::string workspace_report_html(const std::string& dir) {
  const std::filesystem::path root(dir);
  const std::string summary_path = (root / "summary.json").string();
  const Json w = read_json(summary_path);
  for (const char* key : {"model", "resolution", "fraction", "files", "status"}) {
    if (!w.contains(key)) refuse(summary_path, std::string("no key '") + key + "'");
  }
  if (w["status"] != "complete") refuse(summary_path, "status is not complete");
  if (!w["files"]["points"].is_string()) refuse(summary_path, "no points file (run with --out)");
  const bool actuator = w["fraction"]["actuator"].is_number();
  std::string h =
      "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>cdprsim "
      "workspace: " +
      html_escape(w["model"].get<std::string>()) +
      "</title><style>body{font-family:sans-serif;margin:1.5em;max-width:1200px}"
      "table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px}"
      "</style>" +
      internal::workspace_view_style() + "</head><body>";
  h += fmt::format("<h1>cdprsim workspace: {}</h1><p>{}^3 grid over the frame box, cdprsim {}.</p>",
                   html_escape(w["model"].get<std::string>()), w["resolution"].get<int>(),
                   html_escape(w.value("cdprsim_version", std::string(kVersion))));
  h += "<table><tr><th>criterion</th><th>fraction of the frame box</th></tr>";
  for (const auto& [name, v] : w["fraction"].items()) {
    h += fmt::format("<tr><td>{}</td><td>{}</td></tr>", html_escape(name),
                     v.is_number() ? fmt::format("{:.4f}", v.get<double>()) : "-");
  }
  h += "</table>";
  h += "<h2>Grid points: 3-D view and z-slices</h2>";
  h += actuator ? "<p>Each grid point is feasible (green) or coloured by the first criterion "
                  "it fails: kinematic, static (wrench-feasible), actuator (a drive's limits).</p>"
                : "<p>Each grid point is feasible (green) or coloured by the first criterion it "
                  "fails: kinematic, static (wrench-feasible).</p>";
  h += workspace_figures((root / w["files"]["points"].get<std::string>()).string(), w);
  return h + internal::workspace_view_script() + "</body></html>\n";
}

bool is_choose_folder(const std::string& dir) {
  const std::filesystem::path p = std::filesystem::path(dir) / "summary.json";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) return false;
  const auto summary = nlohmann::json::parse(read_text_file(p.string()), nullptr, false);
  return summary.is_object() && summary.value("kind", "") == "choose";
}

std::string choose_report_html(const std::string& dir) {
  const std::filesystem::path root(dir);
  const std::string summary_path = (root / "summary.json").string();
  const Json s = read_json(summary_path);
  for (const char* key : {"task", "model", "ranking", "pareto_front", "chosen", "status"}) {
    if (!s.contains(key)) refuse(summary_path, std::string("no key '") + key + "'");
  }
  if (s["status"] != "complete") refuse(summary_path, "status is not complete");
  std::string h =
      "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>cdprsim choose: " +
      html_escape(s["task"].get<std::string>()) +
      "</title><style>body{font-family:sans-serif;margin:1.5em;max-width:1200px}"
      "table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px}"
      ".ok{color:#2a7a30}.no{color:#999}</style>" +
      internal::workspace_view_style() + "</head><body>";
  h +=
      fmt::format("<h1>cdprsim choose: {}</h1><p>{}</p>", html_escape(s["task"].get<std::string>()),
                  html_escape(s.value("description", "")));
  h += fmt::format(
      "<p>Model <b>{}</b>, {} candidates, {} feasible; supply {} V, v_max {} m/s, a_max {} "
      "m/s&sup2;. cdprsim {}.</p>",
      html_escape(s["model"].get<std::string>()), s.value("candidates", 0), s.value("feasible", 0),
      s.value("supply_voltage_V", 0.0), s.value("v_max_m_per_s", 0.0),
      s.value("a_max_m_per_s2", 0.0),
      html_escape(s.value("cdprsim_version", std::string(kVersion))));
  h += "<h2>Pareto front</h2><p>Green: feasible; grey: rejected; red ring: on the front "
       "(feasible fraction up, mass and price down). Hover a point for its verdict.</p>";
  h += front_svg(s["ranking"], s["pareto_front"]);
  if (s.contains("power_comparison") && s["power_comparison"].is_object()) {
    const Json& p = s["power_comparison"];
    h += "<h2>Nominal power</h2><table><tr><th></th><th>lower power</th><th>higher "
         "power</th></tr>";
    for (const char* key :
         {"motor", "motor_power_W", "gearbox", "drum_radius", "feasible_fraction", "rejected_by",
          "carrier_error_max_m", "torque_constant_Nm_per_A", "speed_constant_rad_per_s_per_V",
          "rope_force_per_ampere_N_per_A", "rope_force_continuous_N", "rope_speed_no_load_m_per_s",
          "reflected_rotor_mass_kg"}) {
      const auto cell = [&](const Json& v) {
        return v.is_number()   ? fmt::format("{:.4g}", v.get<double>())
               : v.is_string() ? html_escape(v.get<std::string>())
                               : std::string("-");
      };
      h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td></tr>", key,
                       cell(p["lower_power"][key]), cell(p["higher_power"][key]));
    }
    h += "</table>";
  }
  h += "<h2>Ranking</h2><table><tr><th>rank</th><th>#</th><th>motor</th><th>gearbox</th><th>R "
       "[m]</th><th>fraction</th><th>carrier error [mm]</th><th>mass [kg]</th><th>price "
       "[EUR]</th><th>verdict</th></tr>";
  for (const Json& e : s["ranking"]) {
    const bool ok = e["feasible"].get<bool>();
    h += fmt::format(
        "<tr class=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.3f}</td>"
        "<td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
        ok ? "ok" : "no", e["rank"].get<int>(), e["index"].get<int>(),
        html_escape(e["motor"].get<std::string>()),
        html_escape(e["gearbox"].is_string() ? e["gearbox"].get<std::string>() : "direct"),
        e["drum_radius"].get<double>(), e["feasible_fraction"].get<double>(),
        e["duty"]["status"].get<std::string>().rfind("refused", 0) == 0
            ? std::string("-")
            : fmt::format("{:.1f}", 1e3 * e["duty"]["carrier_error_max_m"].get<double>()),
        number_or(e["mass_kg"], "{:.2f}", "not in catalogue"),
        number_or(e["price_EUR"], "{:.0f}", "not in catalogue"),
        html_escape(ok ? "feasible" : "rejected by " + e["rejected_by"].get<std::string>()));
  }
  h += "</table>";
  if (s["chosen"].is_number()) {
    const int k = s["chosen"].get<int>();
    h += fmt::format("<h2>Chosen: candidate {}</h2>", k);
    const std::string ws = (root / "chosen" / "workspace" / "summary.json").string();
    const Json w = read_json(ws);
    h += fmt::format(
        "<p>Workspace at the heavier payload (frame grid {}^3): static {:.3f}, actuator {:.3f} "
        "of the frame box.</p>",
        w["resolution"].get<int>(), w["fraction"]["static"].get<double>(),
        w["fraction"]["actuator"].get<double>());
    h += workspace_figures((root / "chosen" / "workspace" / "points.csv").string(), w);
    const Json run = read_json((root / "chosen" / "run" / "summary.json").string());
    h += fmt::format(
        "<p>Closed-loop duty run: carrier error max {:.1f} mm, voltage max {:.2f} V. <a "
        "href=\"chosen/run/report.html\">Its report</a> (the seed's panels, events "
        "shaded).</p>",
        1e3 * run.value("carrier_error_max", 0.0), run.value("voltage_max", 0.0));
  } else {
    h += "<h2>Chosen</h2><p>No candidate is feasible: nothing was run.</p>";
  }
  return h + internal::workspace_view_script() + "</body></html>\n";
}

}  // namespace cdpr::io
