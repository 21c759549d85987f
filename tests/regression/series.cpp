#include "regression/series.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "cdpr/io/cwu_scenario.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/sim/simulator.hpp"
#include "test_support/seed_scenarios.hpp"

namespace cdpr::regression {
namespace {

constexpr std::string_view kSeedMap = "seed-map:";
constexpr std::string_view kCwu = "cwu:";

bool on_grid(double t) {
  const double k = std::round(t / kPeriod);
  return std::abs(t - k * kPeriod) < 1e-9;
}

Series run_cpr(const std::string& scenario_name, bool seed_map) {
  const io::Scenario sc = io::load_scenario(scenario_name);
  SimulationSettings settings = sc.settings;
  if (seed_map) settings.mapping = MomentMapping::kSeedAdapted;
  const SimulationResult r =
      simulate(*sc.model, sc.drives, sc.trajectory, sc.disturbance, settings);
  Series s;
  s.columns = {"t[s]", "x[m]", "y[m]", "z[m]"};
  for (const char* q : {"q%d[rad]", "u%d[V]", "i%d[A]", "M%d[N m]"}) {
    for (int i = 1; i <= 3; ++i) {
      char name[16];
      std::snprintf(name, sizeof name, q, i);
      s.columns.emplace_back(name);
    }
  }
  for (int r_ = 0; r_ < sc.model->num_runs(); ++r_) {
    s.columns.push_back("T_" + sc.model->spec().runs[static_cast<std::size_t>(r_)].name + "[N]");
  }
  s.columns.push_back("energy_residual[J]");
  for (const SimulationSample& x : r.samples) {
    if (!on_grid(x.t)) continue;
    std::vector<double> row{x.t, x.position.x(), x.position.y(), x.position.z()};
    for (int i = 0; i < 3; ++i) row.push_back(x.angles(i));
    for (int i = 0; i < 3; ++i) row.push_back(x.voltage(i));
    for (int i = 0; i < 3; ++i) row.push_back(x.current(i));
    for (int i = 0; i < 3; ++i) row.push_back(x.torques(i));
    for (int k = 0; k < x.tensions.size(); ++k) row.push_back(x.tensions(k));
    row.push_back(x.energy_residual);
    s.rows.push_back(std::move(row));
  }
  return s;
}

Series run_cwu(const std::string& scenario_name) {
  const io::CwuScenario sc = io::load_cwu_scenario(scenario_name);
  const CwuDynamicsResult r = io::run_cwu_scenario(sc);
  Series s;
  s.columns = {"t[s]",
               "y[m]",
               "theta[rad]",
               "theta_dot[rad/s]",
               "effective_radius[m]",
               "l_w[m]",
               "torque[N m]",
               "voltage[V]",
               "current[A]",
               "force[N]",
               "energy_residual[J]"};
  for (const CwuDynamicsSample& x : r.samples) {
    if (!on_grid(x.t)) continue;
    s.rows.push_back({x.t, x.y, x.theta, x.theta_dot, x.effective_radius, x.l_w, x.torque,
                      x.voltage, x.current, x.force, x.energy_residual});
  }
  return s;
}

}  // namespace

std::vector<std::string> case_names() {
  std::vector<std::string> names = test::seed_scenario_names();
  names.push_back(std::string(kSeedMap) + "cpr-a");
  names.push_back(std::string(kSeedMap) + "rfcpr");
  for (const std::string& c : io::builtin_cwu_scenario_names())
    names.push_back(std::string(kCwu) + c);
  return names;
}

Series run_case(const std::string& name) {
  if (name.starts_with(kSeedMap)) return run_cpr(name.substr(kSeedMap.size()), true);
  if (name.starts_with(kCwu)) return run_cwu(name.substr(kCwu.size()));
  return run_cpr(name, false);
}

std::string file_name(const std::string& name) {
  std::string f = name;
  for (char& c : f) {
    if (c == ':') c = '_';
  }
  return f + ".csv";
}

std::string to_csv(const Series& series) {
  std::string out;
  for (std::size_t c = 0; c < series.columns.size(); ++c) {
    if (c) out += ',';
    out += series.columns[c];
  }
  out += '\n';
  char buf[32];
  for (const auto& row : series.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out += ',';
      const auto res = std::to_chars(buf, buf + sizeof buf, row[c]);
      out.append(buf, res.ptr);
    }
    out += '\n';
  }
  return out;
}

Series read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Series s;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty");
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) s.columns.push_back(cell);
  }
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    std::vector<double> row;
    const char* p = line.data();
    const char* end = line.data() + line.size();
    while (p <= end) {
      const char* comma = std::find(p, end, ',');
      double v = 0.0;
      const auto res = std::from_chars(p, comma, v);
      if (res.ec != std::errc() || res.ptr != comma) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": not a number");
      }
      row.push_back(v);
      p = comma + 1;
    }
    if (row.size() != s.columns.size()) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": wrong cell count");
    }
    s.rows.push_back(std::move(row));
  }
  return s;
}

}  // namespace cdpr::regression
