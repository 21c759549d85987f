// CWU dynamics and control (cwu_dynamics.hpp) and the CWU scenario loader (cwu_scenario.hpp).
#include "cdpr/cwu/cwu_dynamics.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "cdpr/io/cwu_scenario.hpp"
#include "cdpr/io/model_io.hpp"

namespace cdpr {
namespace {

using Seed = CwusoftSeedFigures;

std::string scenario_path(const std::string& name) {
  return std::string(CDPR_SOURCE_DIR) + "/scenarios/cwu/" + name + ".yaml";
}

// A 12 V geared motor with C_M = C_E (energy-conserving drive train), gear efficiency eta.
DriveTrain test_drive(double eta, double inductance) {
  Motor motor;
  motor.armature_resistance = 2.0;
  motor.armature_inductance = inductance;
  motor.torque_constant = 0.02;
  motor.back_emf_constant = 0.02;
  motor.rotor_inertia = 1.5e-6;
  motor.viscous_friction = 1e-6;
  motor.voltage_max = 12.0;
  Gearbox gear;
  gear.ratio = 30.0;
  gear.efficiency = eta;
  return make_drive_train(motor, gear, 1e-5);
}

CwuDynamicsSettings test_settings(const CwuCase& c) {
  CwuDynamicsSettings s;
  s.load_mass = c.load_mass;
  s.gravity = c.gravity;
  s.controller.kp = 100.0;
  s.controller.kv = 0.8;
  s.controller.period = 1e-3;
  s.step = 1e-4;
  s.output_period = 1e-2;
  return s;
}

class EnergyBalance : public ::testing::TestWithParam<double> {};

// residual = E - E0 - (E_in - E_diss) with the gear loss (1/eta - 1) k_t i theta' in E_diss: pure
// integration error for C_M = C_E, whatever eta. Over the first con and smvar phases (1.5 s).
TEST_P(EnergyBalance, ClosesWithSmallStep) {
  const CwuCase c = cwusoft_seed_case();
  for (const double inductance : {0.0, 0.5e-3}) {
    CwuDynamicsSettings s = test_settings(c);
    s.step = 2.5e-5;
    s.duration = 1.5;
    const CwuDynamicsResult r =
        simulate_cwu(c.geometry, test_drive(GetParam(), inductance), c.trajectory, s);
    ASSERT_EQ(r.status, CwuDynamicsStatus::kCompleted);
    ASSERT_GT(r.summary.energy_input, 0.0);
    EXPECT_GE(r.summary.phases.size(), 2U);
    const double rel = r.summary.energy_residual_max / r.summary.energy_input;
    EXPECT_LT(rel, 1e-6) << "eta " << GetParam() << " L " << inductance << ": residual "
                         << r.summary.energy_residual_max << " J of " << r.summary.energy_input
                         << " J in";
    if (GetParam() < 1.0) {
      // the gear loss is counted (and large against the residual)
      EXPECT_GT(r.summary.energy_dissipated, 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(CwuDynamics, EnergyBalance, ::testing::Values(1.0, 0.7));

// Exact inverse-model feedforward, continuous control, no saturation: the load follows the
// reference to integration accuracy, in every form.
TEST(CwuDynamics, ExactFeedforwardFollowsReference) {
  const CwuCase c = cwusoft_seed_case();
  for (const CwuForm form : {CwuForm::kExact, CwuForm::kPhysical, CwuForm::kSeedLiteral}) {
    CwuDynamicsSettings s = test_settings(c);
    s.form = form;
    s.controller.feedforward = true;
    s.controller.kp = 1.0;
    s.controller.kv = 0.0;
    s.controller.period = 0.0;
    s.step = 1e-4;
    const CwuDynamicsResult r = simulate_cwu(c.geometry, test_drive(1.0, 0.0), c.trajectory, s);
    ASSERT_EQ(r.status, CwuDynamicsStatus::kCompleted);
    EXPECT_EQ(r.summary.saturated_periods, 0);
    EXPECT_LT(r.summary.load_error_max, 1e-6) << to_string(form);
    EXPECT_NEAR(r.summary.theta_total, r.reference.summary.theta_total, 1e-4) << to_string(form);
  }
}

TEST(CwuScenario, SeedScenarioIsTheSeedCase) {
  const io::CwuScenario sc = io::load_cwu_scenario(scenario_path("seed-two-cylinder"));
  const CwuCase c = cwusoft_seed_case();
  ASSERT_TRUE(sc.geometry.has_value());
  EXPECT_EQ(sc.geometry->type(), WinchType::kTwoCylinder);
  for (const double theta : {0.0, 3.0, 10.0, 28.0}) {
    EXPECT_NEAR(sc.geometry->radius(theta), c.geometry.radius(theta), 1e-12) << theta;
    EXPECT_NEAR(sc.geometry->l_w(theta), c.geometry.l_w(theta), 1e-12) << theta;
    EXPECT_NEAR(sc.geometry->gamma(theta), c.geometry.gamma(theta), 1e-12) << theta;
  }
  EXPECT_EQ(sc.geometry->pulley().branch, TangentBranch::kMinus);  // gamma falls (seed Fig. 28)
  EXPECT_DOUBLE_EQ(sc.settings.load_mass, c.load_mass);
  EXPECT_DOUBLE_EQ(sc.trajectory.end_time(), c.trajectory.end_time());
  EXPECT_NE(sc.actuator_source.find("PLACEHOLDER"), std::string::npos);
}

// PD tracking of the seed case (no feedforward, as the seed): the lag of a pure PD against the
// back-EMF k_e theta' ~ 2.5 V is ~ k_e theta'_max / K_p = 0.025 rad, i.e. < 1 mm of load error.
TEST(CwuScenario, SeedCasePdTracking) {
  const io::CwuScenario sc = io::load_cwu_scenario(scenario_path("seed-two-cylinder"));
  const CwuDynamicsResult r = io::run_cwu_scenario(sc);
  ASSERT_EQ(r.status, CwuDynamicsStatus::kCompleted) << r.message;
  const CwuDynamicsSummary& s = r.summary;
  EXPECT_LT(s.load_error_max, 1e-3);
  EXPECT_LT(s.theta_error_max, 0.06);
  EXPECT_EQ(s.saturated_periods, 0);
  EXPECT_EQ(s.slack_steps, 0);
  EXPECT_NEAR(s.theta_total, Seed::theta_total, 0.015 * Seed::theta_total);
  EXPECT_NEAR(s.theta_dot_max, Seed::theta_dot_max, 0.015 * Seed::theta_dot_max);
  EXPECT_NEAR(s.radius_initial, Seed::radius_first_con, 1e-4);
  // held at the end: the response settles on the reference
  EXPECT_NEAR(s.theta_total, r.reference.summary.theta_total, 2e-3);
  EXPECT_LT(s.energy_residual_max, 1e-6 * s.energy_input + 1e-9);
  std::printf(
      "seed PD: theta_total %.4f (ref %.4f), rate max %.4f (ref %.4f), load err %.3e m, "
      "theta err %.3e rad, |u| %.3f V, |M| %.5f N m, %.3f s wall\n",
      s.theta_total, r.reference.summary.theta_total, s.theta_dot_max,
      r.reference.summary.theta_dot_max, s.load_error_max, s.theta_error_max, s.voltage_max,
      s.torque_max, s.wall_time_s);
}

// The response crosses the same sector boundaries as the reference, within 0.05 s.
TEST(CwuScenario, PhasesMatchReference) {
  const io::CwuScenario sc = io::load_cwu_scenario(scenario_path("seed-two-cylinder"));
  const CwuDynamicsResult r = io::run_cwu_scenario(sc);
  const auto& ref = r.reference.summary.phases;
  const auto& got = r.summary.phases;
  ASSERT_EQ(got.size(), ref.size());
  for (std::size_t k = 0; k < ref.size(); ++k) {
    EXPECT_EQ(got[k].phase, ref[k].phase) << k;
    EXPECT_NEAR(got[k].t_start, ref[k].t_start, 0.05) << k;
    if (k + 1 < ref.size()) {
      EXPECT_NEAR(got[k].t_end, ref[k].t_end, 0.05) << k;
    }
  }
  ASSERT_GE(got.size(), 2U);
  EXPECT_EQ(got[0].phase.kind, PhaseKind::kCon);
  EXPECT_EQ(got[1].phase.kind, PhaseKind::kSmvar);
  EXPECT_NEAR(got[0].t_end, Seed::con_end, 0.05);
  EXPECT_NEAR(got[1].t_end, Seed::smvar_end, 0.05);
  const nlohmann::ordered_json j = io::cwu_summary_json(sc, r);
  ASSERT_EQ(j["phases"].size(), got.size());
  EXPECT_EQ(j["phases"][0]["kind"], "con");
  EXPECT_EQ(j["phases"][1]["kind"], "smvar");
  EXPECT_EQ(j["reference"]["phases"].size(), ref.size());
}

// The seed scenario as shipped: power balance F y' + M theta' = 0 (eq. 32) with the torque of the
// rope about the drum axis, M = -F x (moment arm of the line through B = (a, b) in the direction
// gamma), at every sample of the reference and of the closed-loop response. Holds to round-off
// for the file's (default) form, which must therefore be exact; the physical form misses by
// F y' dl_w/dtheta / R_eff (~1e-4 W, against rope powers of 0.04 W).
TEST(CwuScenario, SeedScenarioBalancesPowerWithTheMomentArm) {
  const io::CwuScenario sc = io::load_cwu_scenario(scenario_path("seed-two-cylinder"));
  ASSERT_TRUE(sc.geometry.has_value());
  const PulleyPosition& pulley = sc.geometry->pulley();
  const auto arm = [&](double gamma) {
    return std::abs(pulley.a * std::sin(gamma) - pulley.b * std::cos(gamma));
  };
  struct Worst {
    double reference{0.0};
    double response{0.0};
  };
  const auto worst = [&](std::optional<CwuForm> form) {
    const CwuDynamicsResult r = io::run_cwu_scenario(sc, form);
    EXPECT_EQ(r.status, CwuDynamicsStatus::kCompleted) << r.message;
    Worst w;
    for (const CwuSample& s : r.reference.samples) {
      const double p = s.force * s.y_dot - s.force * arm(s.gamma) * s.theta_dot;
      w.reference = std::max(w.reference, std::abs(p));
    }
    for (const CwuDynamicsSample& s : r.samples) {
      const double p = s.force * s.y_dot - s.force * arm(s.gamma) * s.theta_dot;
      w.response = std::max(w.response, std::abs(p));
    }
    return w;
  };
  EXPECT_EQ(sc.settings.form, CwuForm::kExact);
  // ... which is also what a file without `form` gets
  std::string text = io::read_text_file(scenario_path("seed-two-cylinder"));
  const std::size_t at = text.find("\nform: ");
  ASSERT_NE(at, std::string::npos);
  text.erase(at + 1, text.find('\n', at + 1) - at);
  EXPECT_EQ(io::parse_cwu_scenario(text, "no-form.yaml").settings.form, CwuForm::kExact);
  const Worst by_default = worst(std::nullopt);
  const Worst physical = worst(CwuForm::kPhysical);
  EXPECT_LT(by_default.reference, 1e-9);
  EXPECT_LT(by_default.response, 1e-9);
  EXPECT_GT(physical.reference, 1e-5);
  EXPECT_GT(physical.response, 1e-5);
  std::printf(
      "seed scenario max |F y' + M theta'| [W]: default %.2e / %.2e, physical %.2e / %.2e "
      "(reference / response)\n",
      by_default.reference, by_default.response, physical.reference, physical.response);
}

TEST(CwuScenario, SummaryJsonHasRequiredKeys) {
  const io::CwuScenario sc = io::load_cwu_scenario(scenario_path("seed-two-cylinder"));
  const CwuDynamicsResult r = io::run_cwu_scenario(sc, CwuForm::kSeedLiteral);
  const nlohmann::ordered_json j = io::cwu_summary_json(sc, r);
  for (const char* key :
       {"theta_total", "theta_dot_max", "phases", "R_initial", "R_final", "torque_max",
        "voltage_max", "load_error_max", "theta_error_max", "events", "form", "steps",
        "wall_time_s", "reference", "response", "seed_comparison"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["form"], "seed_literal");
  EXPECT_TRUE(j["phases"].is_array());
  for (const auto& p : j["phases"]) {
    EXPECT_TRUE(p.contains("kind") && p.contains("t_start") && p.contains("t_end"));
  }
  EXPECT_DOUBLE_EQ(j["theta_total"].get<double>(), j["response"]["theta_total"].get<double>());
  EXPECT_DOUBLE_EQ(j["seed_comparison"]["theta_total"]["seed"].get<double>(), 28.82);
  EXPECT_TRUE(j["seed_comparison"]["theta_total"].contains("response_diff_percent"));
  EXPECT_GT(j["voltage_max"].get<double>(), 0.0);
  EXPECT_GT(j["torque_max"].get<double>(), 0.0);
}

TEST(CwuScenario, OtherWinchTypesRun) {
  for (const char* name : {"standard-drum", "spiral", "multi-row", "constant-drum"}) {
    const io::CwuScenario sc = io::load_cwu_scenario(scenario_path(name));
    const CwuDynamicsResult r = io::run_cwu_scenario(sc);
    EXPECT_EQ(r.status, CwuDynamicsStatus::kCompleted) << name << ": " << r.message;
    EXPECT_LT(r.summary.load_error_max, 2e-3) << name;
    EXPECT_EQ(r.summary.saturated_periods, 0) << name;
    EXPECT_NEAR(r.summary.theta_total, r.reference.summary.theta_total,
                1e-3 * r.reference.summary.theta_total)
        << name;
    EXPECT_GE(r.summary.phases.size(), 1U) << name;
  }
}

// Bad input: each edit of the seed scenario gives a diagnostic at the right path.
struct BadCase {
  const char* what;
  const char* from;
  const char* to;
  const char* path;
  const char* message;
};

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, Rejected) {
  const BadCase& b = GetParam();
  std::string text = io::read_text_file(scenario_path("seed-two-cylinder"));
  const auto at = text.find(b.from);
  ASSERT_NE(at, std::string::npos) << b.from;
  text.replace(at, std::string(b.from).size(), b.to);
  try {
    (void)io::parse_cwu_scenario(text, "bad.yaml");
    FAIL() << b.what << ": accepted";
  } catch (const io::FileError& e) {
    bool found = false;
    for (const auto& d : e.diagnostics()) {
      if (d.path == b.path && d.message.find(b.message) != std::string::npos) {
        found = true;
        EXPECT_EQ(d.file, "bad.yaml");
        EXPECT_GT(d.line, 1);
        EXPECT_GT(d.column, 0);
      }
    }
    EXPECT_TRUE(found) << b.what << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(
    CwuScenario, BadScenario,
    ::testing::Values(
        BadCase{"unknown key", "  layers: 8\n", "  layers: 8\n  layerz: 3\n", "winch.layerz",
                "unknown key"},
        BadCase{"missing key", "  v_max: 0.063\n", "", "trajectory.v_max", "missing"},
        BadCase{"rope diameter 0", "rope_diameter: 0.0008", "rope_diameter: 0.0",
                "winch.rope_diameter", "must be > 0"},
        BadCase{"negative rope diameter", "rope_diameter: 0.0008", "rope_diameter: -0.0008",
                "winch.rope_diameter", "must be > 0"},
        BadCase{"R~ < R", "large_radius: 0.014", "large_radius: 0.013", "winch.large_radius",
                "must be > R_i0"},
        BadCase{"negative mass", "mass: 0.064", "mass: -0.064", "load.mass", "must be > 0 kg"},
        BadCase{"zero gain", "kp: 100.0", "kp: 0.0", "controller.kp", "zero gain"},
        BadCase{"unknown form", "form: exact", "form: exactly", "form", "unknown form"},
        BadCase{"unknown type", "type: two_cylinder", "type: two_cylindre", "winch.type",
                "unknown winch type"}),
    [](const ::testing::TestParamInfo<BadCase>& param_info) {
      std::string name = param_info.param.what;
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

TEST(CwuScenario, GeometryErrorsReportedAtWinch) {
  // d != 2 (R~ - R): caught by WinchGeometry, reported against the winch block
  std::string text = io::read_text_file(scenario_path("seed-two-cylinder"));
  text.replace(text.find("rope_diameter: 0.0008"), 21, "rope_diameter: 0.0009");
  EXPECT_THROW((void)io::parse_cwu_scenario(text, "bad.yaml"), io::FileError);
}

TEST(CwuDynamics, RejectsBadSettings) {
  const CwuCase c = cwusoft_seed_case();
  CwuDynamicsSettings s = test_settings(c);
  s.controller.kp = 0.0;
  EXPECT_THROW((void)simulate_cwu(c.geometry, test_drive(1.0, 0.0), c.trajectory, s),
               InvalidArgument);
  s = test_settings(c);
  s.load_mass = -1.0;
  EXPECT_THROW((void)simulate_cwu(c.geometry, test_drive(1.0, 0.0), c.trajectory, s),
               InvalidArgument);
  s = test_settings(c);
  s.step = 2e-3;  // > control period
  EXPECT_THROW((void)simulate_cwu(c.geometry, test_drive(1.0, 0.0), c.trajectory, s),
               InvalidArgument);
}

// Voltage saturation is flagged when the supply is too low for the motion.
TEST(CwuDynamics, FlagsVoltageSaturation) {
  const CwuCase c = cwusoft_seed_case();
  DriveTrain d = test_drive(1.0, 0.0);
  d.voltage_max = 1.0;  // below the ~2.5 V back-EMF at full speed
  const CwuDynamicsResult r = simulate_cwu(c.geometry, d, c.trajectory, test_settings(c));
  EXPECT_GT(r.summary.saturated_periods, 0);
  EXPECT_LE(r.summary.voltage_max, 1.0 + 1e-12);
}

// The current limit of an L = 0 amplifier cuts u to k_e theta' -+ R i_max: every sample keeps
// |i| <= i_max, the periods are counted and flagged, and the energy balance still closes. With
// L > 0 the current is a state: exceeding the limit is flagged, not enforced.
TEST(CwuDynamics, CurrentLimit) {
  const CwuCase c = cwusoft_seed_case();
  const CwuDynamicsSettings settings = test_settings(c);
  const CwuDynamicsResult free_run =
      simulate_cwu(c.geometry, test_drive(1.0, 0.0), c.trajectory, settings);
  EXPECT_EQ(free_run.summary.current_limited, 0);
  const double i_free = free_run.summary.current_max;
  ASSERT_GT(i_free, 0.0);

  DriveTrain d = test_drive(1.0, 0.0);
  d.current_max = 0.5 * i_free;
  const CwuDynamicsResult r = simulate_cwu(c.geometry, d, c.trajectory, settings);
  EXPECT_GT(r.summary.current_limited, 0);
  EXPECT_LE(r.summary.current_max, d.current_max * (1 + 1e-9));
  bool flagged = false;
  for (const CwuDynamicsSample& smp : r.samples) {
    flagged = flagged || (smp.events & static_cast<unsigned>(CwuDynamicsEvent::kCurrentSaturation));
  }
  EXPECT_TRUE(flagged);
  EXPECT_LT(r.summary.energy_residual_max, 1e-6 * r.summary.energy_input);

  DriveTrain dl = test_drive(1.0, 0.5e-3);
  dl.current_max = 0.5 * i_free;
  const CwuDynamicsResult rl = simulate_cwu(c.geometry, dl, c.trajectory, settings);
  EXPECT_GT(rl.summary.current_limited, 0);
  EXPECT_GT(rl.summary.current_max, dl.current_max);
}

}  // namespace
}  // namespace cdpr

namespace cdpr {
namespace {

// The CWU loop checks the drive's ratings on every step: a gearbox rated below the seed case's
// peak torque flags steps and reports the peak ratio; without ratings nothing is flagged.
TEST(CwuDynamics, ActuatorLimitsOnEveryStep) {
  io::CwuScenario s = io::load_cwu_scenario("seed-two-cylinder");
  const CwuDynamicsResult free_run = io::run_cwu_scenario(s);
  const CwuDynamicsSummary& f = free_run.summary;
  EXPECT_FALSE(f.gear_torque.limit);
  EXPECT_EQ(f.gear_torque.steps_over + f.motor_current.steps_over + f.motor_speed.steps_over, 0);
  ASSERT_GT(f.gear_torque.peak, 0.0);
  s.drive.limits.gear_torque_rated = 0.5 * f.gear_torque.peak;
  s.drive.limits.current_peak = 2.0 * f.motor_current.peak;
  const CwuDynamicsResult r = io::run_cwu_scenario(s);
  EXPECT_GT(r.summary.gear_torque.steps_over, 0);
  EXPECT_NEAR(r.summary.gear_torque.peak / *r.summary.gear_torque.limit, 2.0, 1e-12);
  EXPECT_EQ(r.summary.motor_current.steps_over, 0);
  bool flagged = false;
  for (const auto& sample : r.samples) {
    flagged = flagged || (sample.events & static_cast<unsigned>(CwuDynamicsEvent::kTorqueLimit));
  }
  EXPECT_TRUE(flagged);
}

}  // namespace
}  // namespace cdpr

namespace cdpr {
namespace {

// Collects what a run streams; optionally raises a stop flag once a sample reaches t_stop.
class CollectingSink final : public CwuSampleSink {
 public:
  std::vector<CwuDynamicsSample> samples;
  std::atomic<bool>* stop{nullptr};
  double t_stop{0.0};
  void write(const CwuDynamicsSample& s) override {
    samples.push_back(s);
    if (stop != nullptr && s.t >= t_stop) stop->store(true);
  }
};

// A sink gets every row the result would hold, in order, and the result keeps none: what
// `cdprsim cwu` streams to disk is the in-memory run, row for row.
TEST(CwuDynamics, SinkGetsTheRowsTheResultWouldKeep) {
  const io::CwuScenario s = io::load_cwu_scenario("seed-two-cylinder");
  const CwuDynamicsResult kept = io::run_cwu_scenario(s);
  CollectingSink sink;
  const CwuDynamicsResult streamed = io::run_cwu_scenario(s, std::nullopt, {&sink, nullptr});
  EXPECT_TRUE(streamed.samples.empty());
  ASSERT_EQ(sink.samples.size(), kept.samples.size());
  ASSERT_GT(kept.samples.size(), 100U);
  for (std::size_t k = 0; k < kept.samples.size(); ++k) {
    EXPECT_EQ(sink.samples[k].t, kept.samples[k].t) << k;
    EXPECT_EQ(sink.samples[k].theta, kept.samples[k].theta) << k;
    EXPECT_EQ(sink.samples[k].events, kept.samples[k].events) << k;
  }
  EXPECT_EQ(streamed.summary.theta_total, kept.summary.theta_total);
  EXPECT_EQ(streamed.summary.radius_final, kept.summary.radius_final);
  EXPECT_EQ(streamed.summary.phases.size(), kept.summary.phases.size());
}

// The stop flag ends the run at the next control instant: status interrupted, the time it
// stopped, the rows up to it (the one held back included), and a summary that says so.
TEST(CwuDynamics, StopFlagInterruptsWithTheRowsUpToIt) {
  const io::CwuScenario s = io::load_cwu_scenario("seed-two-cylinder");
  std::atomic<bool> stop{false};
  CollectingSink sink;
  sink.stop = &stop;
  sink.t_stop = 1.0;
  const CwuDynamicsResult r = io::run_cwu_scenario(s, std::nullopt, {&sink, &stop});
  EXPECT_EQ(r.status, CwuDynamicsStatus::kInterrupted);
  EXPECT_EQ(to_string(r.status), "interrupted");
  // the flag goes up as the row at t = 1 is written, one sample after it was taken (a row is
  // held back until the next, so a stop can still flag it); the run ends at the next control
  // instant
  EXPECT_GE(r.stop_time, 1.0);
  EXPECT_LE(r.stop_time, 1.0 + s.settings.output_period + s.settings.controller.period + 1e-12);
  ASSERT_FALSE(sink.samples.empty());
  EXPECT_LE(sink.samples.back().t, r.stop_time);
  EXPECT_GE(sink.samples.back().t, 1.0);
  EXPECT_NE(r.message.find("interrupted at t = "), std::string::npos) << r.message;
  const auto summary = io::cwu_summary_json(s, r);
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_EQ(summary["stop"]["t"].get<double>(), r.stop_time);
  // not stopped: it completes
  std::atomic<bool> never{false};
  CollectingSink all;
  EXPECT_EQ(io::run_cwu_scenario(s, std::nullopt, {&all, &never}).status,
            CwuDynamicsStatus::kCompleted);
  EXPECT_GT(all.samples.size(), sink.samples.size());
}

// The estimate before a run: steps from the RK4 step, rows from the output period, bytes from
// the row size the built-in CWU scenarios write (290-362 bytes).
TEST(CwuScenario, EstimateCountsStepsRowsAndBytes) {
  io::CwuScenario s = io::load_cwu_scenario("constant-drum");
  const io::RunEstimate e = io::estimate_cwu_run(s);
  EXPECT_NEAR(e.steps, 8.5 / 1e-4 + 8.2 / 1e-2, 1e-6);  // the run's, the reference's
  EXPECT_EQ(e.rows, 851.0);
  EXPECT_GT(e.bytes, 851.0 * 290.0);
  EXPECT_LT(e.bytes, 851.0 * 400.0);
  EXPECT_FALSE(e.needs_confirmation());
  s.settings.duration = 1e9;
  EXPECT_TRUE(io::estimate_cwu_run(s).needs_confirmation());
  s.settings.duration = 8.5;
  s.settings.step = 1e-12;
  EXPECT_TRUE(io::estimate_cwu_run(s).needs_confirmation());
  // a short run of a long trajectory: its reference kinematics still solves all of it
  s.settings.step = 1e-4;
  s.trajectory = Trajectory::trapezoid_line(Vec3(0, -0.815, 0), Vec3(0, -0.335, 0), 1e-6,
                                            TrapezoidTiming{0.0, 9e5});
  EXPECT_TRUE(io::estimate_cwu_run(s).needs_confirmation());
}

}  // namespace
}  // namespace cdpr

namespace cdpr {
namespace {

// timeseries.csv of a CWU folder reads back to the very doubles of the run (shortest round-trip
// cells, as simulate's): every number column of every row, the phase by name, the flags as 0/1.
TEST(CwuScenario, TimeseriesCellsRoundTripExactly) {
  const io::CwuScenario s = io::load_cwu_scenario("seed-two-cylinder");
  const CwuDynamicsResult r = io::run_cwu_scenario(s);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("cdpr-cwu-roundtrip-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  (void)io::write_cwu_results(dir.string(), s, r);
  std::ifstream file(dir / "timeseries.csv");
  std::string line;
  std::getline(file, line);
  EXPECT_EQ(line, io::cwu_csv_header());
  std::size_t rows = 0;
  for (const CwuDynamicsSample& x : r.samples) {
    ASSERT_TRUE(std::getline(file, line));
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = std::min(line.find(',', start), line.size());
      cells.push_back(line.substr(start, comma - start));
      if (comma == line.size()) break;
      start = comma + 1;
    }
    ASSERT_EQ(cells.size(), 24U) << line;
    const double numbers[] = {x.t,         x.y,         x.y_ref,     x.y_dot,      x.theta,
                              x.theta_ref, x.theta_dot, x.radius,    x.radius_dot, x.l_w,
                              x.l_w_dot,   x.gamma,     x.gamma_dot, x.c_theta,    x.torque,
                              x.voltage,   x.current,   x.force};
    for (std::size_t k = 0; k < std::size(numbers); ++k) {
      EXPECT_EQ(std::stod(cells[k]), numbers[k]) << "row " << rows << " column " << k;
    }
    EXPECT_EQ(cells[18], to_string(x.phase));
    EXPECT_EQ(std::stod(cells[19]), x.energy_residual) << "row " << rows;
    EXPECT_EQ(cells[22],
              (x.events & static_cast<unsigned>(CwuDynamicsEvent::kSlackRope)) ? "1" : "0");
    ++rows;
  }
  EXPECT_FALSE(std::getline(file, line));
  EXPECT_GT(rows, 800U);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cdpr
