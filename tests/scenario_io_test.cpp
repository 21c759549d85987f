// Scenario files: the built-ins load and match their copies in scenarios/; every class of bad
// input is rejected with the file, line, key path and a clear message; model, trajectory and
// disturbance files are resolved against the scenario's folder.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp

#include "cdpr/cdpr.hpp"
#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
#include "test_support/diagnostics.hpp"

namespace cdpr {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// The seed's comparison case on CPR-A (scenarios/cpr-a.yaml without its comments); the tests
// below break one thing at a time. Line numbers matter: they are asserted.
constexpr const char* kValid = R"(schema_version: 1
name: test-scenario
description: "a test scenario"
model: cpr-a
actuators:
  motor: heinzmann-sl100f
  gearbox: hfuc-14-50
  drum_inertia: 2.0e-3
  neglect_inductance: true
trajectory:
  type: trapezoid_line
  start: [1.6, 1.3, -0.5]
  end: [1.0, 0.7, -0.2]
  v_max: 0.417
  accel_time: 0.54
disturbance:
  type: sinusoid
  amplitude: [0, 110, 0]
  frequency: [0, 2, 0]
controller:
  kp: 400
  kv: 2
  feedforward: false
  period: 1.0e-3
integrator:
  method: rk4
  step: 5.0e-4
duration: 3.5
output:
  period: 1.0e-3
)";

constexpr const char* kFile = "scenario.yaml";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture lacks '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

using test::all_of;

std::vector<io::Diagnostic> errors_of(const std::string& text, const std::string& base_dir = "") {
  try {
    (void)io::parse_scenario(text, kFile, base_dir);
  } catch (const io::FileError& e) {
    EXPECT_FALSE(e.diagnostics().empty());
    return e.diagnostics();
  } catch (const std::exception& e) {
    // the loader must turn every problem into a diagnostic (the CLI reports others as bugs)
    ADD_FAILURE() << "not a FileError: " << e.what() << "\n" << text;
    return {};
  }
  ADD_FAILURE() << "scenario was accepted:\n" << text;
  return {};
}

// The diagnostic at this key path and line (test::expect_diagnostic); returns its message.
std::string expect_error(const std::string& text, const std::string& path, int line,
                         const std::string& message, const std::string& base_dir = "") {
  return test::expect_diagnostic(errors_of(text, base_dir), kFile, path, line, message);
}

// A fresh folder under /tmp, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "cdpr-scenario-test-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] const fs::path& path() const { return path_; }
  // Writes a file (creating sub-folders) and returns its full path.
  std::string write(const std::string& relative, const std::string& text) const {
    const fs::path file = path_ / relative;
    fs::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out << text;
    EXPECT_TRUE(out.good()) << file;
    return file.string();
  }

 private:
  fs::path path_;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void expect_same_drive(const DriveTrain& a, const DriveTrain& b) {
  EXPECT_DOUBLE_EQ(a.resistance, b.resistance);
  EXPECT_DOUBLE_EQ(a.inductance, b.inductance);
  EXPECT_DOUBLE_EQ(a.torque_constant, b.torque_constant);
  EXPECT_DOUBLE_EQ(a.back_emf, b.back_emf);
  EXPECT_DOUBLE_EQ(a.motor_inertia, b.motor_inertia);
  EXPECT_DOUBLE_EQ(a.drum_inertia, b.drum_inertia);
  EXPECT_DOUBLE_EQ(a.motor_damping, b.motor_damping);
  EXPECT_EQ(a.gear_model, b.gear_model);
  EXPECT_DOUBLE_EQ(a.mesh_power_band, b.mesh_power_band);
  EXPECT_DOUBLE_EQ(a.voltage_max, b.voltage_max);
  EXPECT_DOUBLE_EQ(a.current_max, b.current_max);
  EXPECT_DOUBLE_EQ(a.efficiency, b.efficiency);
}

void expect_same_settings(const SimulationSettings& a, const SimulationSettings& b) {
  EXPECT_EQ(a.mapping, b.mapping);
  EXPECT_EQ(a.controller.kp, b.controller.kp);
  EXPECT_EQ(a.controller.kv, b.controller.kv);
  EXPECT_EQ(a.controller.feedforward, b.controller.feedforward);
  EXPECT_EQ(a.controller.period, b.controller.period);
  EXPECT_EQ(a.integrator.kind, b.integrator.kind);
  EXPECT_EQ(a.integrator.step, b.integrator.step);
  EXPECT_EQ(a.integrator.rel_tol, b.integrator.rel_tol);
  EXPECT_EQ(a.integrator.abs_tol, b.integrator.abs_tol);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.output_period, b.output_period);
  EXPECT_EQ(a.initial_position.has_value(), b.initial_position.has_value());
  EXPECT_EQ(a.blow_up_limit, b.blow_up_limit);
}

// ---------------------------------------------------------------------------------------------
// Valid input

TEST(ScenarioIo, ValidFixtureResolvesEverySetting) {
  const io::Scenario s = io::parse_scenario(kValid, kFile, "");
  EXPECT_EQ(s.name, "test-scenario");
  EXPECT_EQ(s.description, "a test scenario");
  EXPECT_EQ(s.file, kFile);
  EXPECT_EQ(s.text, kValid);
  ASSERT_TRUE(s.model.has_value());
  EXPECT_EQ(s.model->name(), "cpr-a");
  EXPECT_EQ(s.settings.mapping, MomentMapping::kExact);  // the model's
  EXPECT_EQ(s.settings.controller.kp, Vec3::Constant(400.0));
  EXPECT_EQ(s.settings.controller.kv, Vec3::Constant(2.0));
  EXPECT_FALSE(s.settings.controller.feedforward);
  EXPECT_DOUBLE_EQ(s.settings.controller.period, 1e-3);
  EXPECT_EQ(s.settings.integrator.kind, IntegratorKind::kRk4);
  EXPECT_DOUBLE_EQ(s.settings.integrator.step, 5.0e-4);
  EXPECT_DOUBLE_EQ(s.settings.duration, 3.5);
  EXPECT_DOUBLE_EQ(s.settings.output_period, 1e-3);
  EXPECT_FALSE(s.settings.initial_position.has_value());
  // trapezoid: T = L / v_max + t_a with L = |end - start| = 0.9 m
  EXPECT_EQ(s.trajectory.start_position(), Vec3(1.6, 1.3, -0.5));
  EXPECT_EQ(s.trajectory.end_position(), Vec3(1.0, 0.7, -0.2));
  const double length = (Vec3(1.0, 0.7, -0.2) - Vec3(1.6, 1.3, -0.5)).norm();
  EXPECT_NEAR(s.trajectory.end_time(), length / 0.417 + 0.54, 1e-12);
  EXPECT_NEAR(s.trajectory.max_speed(), 0.417, 1e-12);
  // P_p = [0, 110 sin(4 pi t), 0] N
  for (const double t : {0.0, 0.1, 0.125, 0.77}) {
    const Vec3 f = s.disturbance.force(t);
    EXPECT_NEAR(f.x(), 0.0, 1e-12);
    EXPECT_NEAR(f.y(), 110.0 * std::sin(4.0 * M_PI * t), 1e-9) << t;
    EXPECT_NEAR(f.z(), 0.0, 1e-12);
  }
  ASSERT_EQ(s.actuator_sources.size(), 3U);
  EXPECT_THAT(s.actuator_sources[0], HasSubstr("heinzmann-sl100f"));
  EXPECT_THAT(s.actuator_sources[0], HasSubstr("hfuc-14-50"));
}

TEST(ScenarioIo, ValidFixtureIsTheBuiltinCprACase) {
  const io::Scenario fixture = io::parse_scenario(kValid, kFile, "");
  const io::Scenario builtin = io::load_scenario("cpr-a");
  expect_same_settings(fixture.settings, builtin.settings);
  for (int i = 0; i < kNumWinches; ++i) {
    expect_same_drive(fixture.drives[static_cast<std::size_t>(i)],
                      builtin.drives[static_cast<std::size_t>(i)]);
  }
  EXPECT_EQ(fixture.actuator_sources, builtin.actuator_sources);
  EXPECT_EQ(fixture.trajectory.end_time(), builtin.trajectory.end_time());
  EXPECT_EQ(fixture.disturbance.force(0.1), builtin.disturbance.force(0.1));
}

TEST(ScenarioIo, OptionalSettings) {
  std::string text =
      replace(kValid, "model: cpr-a\n", "model: cpr-a\nmoment_mapping: seed_adapted\n");
  text = replace(text, "  feedforward: false", "  feedforward: true");
  text = replace(text, "  kp: 400", "  kp: [300, 400, 500]");
  text = replace(text, "  method: rk4\n  step: 5.0e-4",
                 "  method: dopri5\n  step: 1.0e-4\n  rel_tol: 1.0e-6\n  abs_tol: 1.0e-9");
  text += "initial_position: [1.5, 1.2, -0.6]\n";
  const io::Scenario s = io::parse_scenario(text, kFile, "");
  EXPECT_EQ(s.settings.mapping, MomentMapping::kSeedAdapted);
  EXPECT_TRUE(s.settings.controller.feedforward);
  EXPECT_EQ(s.settings.controller.kp, Vec3(300, 400, 500));
  EXPECT_EQ(s.settings.integrator.kind, IntegratorKind::kDopri5);
  EXPECT_DOUBLE_EQ(s.settings.integrator.step, 1e-4);
  EXPECT_DOUBLE_EQ(s.settings.integrator.rel_tol, 1e-6);
  EXPECT_DOUBLE_EQ(s.settings.integrator.abs_tol, 1e-9);
  ASSERT_TRUE(s.settings.initial_position.has_value());
  EXPECT_EQ(*s.settings.initial_position, Vec3(1.5, 1.2, -0.6));
}

// initial_state: equilibrium by default, rest_at_reference by name or implied by
// initial_position; an unknown value and equilibrium with initial_position are errors.
TEST(ScenarioIo, InitialState) {
  EXPECT_EQ(io::parse_scenario(kValid, kFile, "").settings.initial_state,
            InitialState::kEquilibrium);
  const std::string rest = std::string(kValid) + "initial_state: rest_at_reference\n";
  EXPECT_EQ(io::parse_scenario(rest, kFile, "").settings.initial_state,
            InitialState::kRestAtReference);
  const std::string placed = std::string(kValid) + "initial_position: [1.5, 1.2, -0.6]\n";
  EXPECT_EQ(io::parse_scenario(placed, kFile, "").settings.initial_state,
            InitialState::kRestAtReference);
  const int next = static_cast<int>(std::count(kValid, kValid + std::strlen(kValid), '\n')) + 1;
  expect_error(std::string(kValid) + "initial_state: resting\n", "initial_state", next,
               "unknown initial state 'resting' (equilibrium, rest_at_reference)");
  expect_error(placed + "initial_state: equilibrium\n", "initial_state", next + 1,
               "drop initial_position");
}

TEST(ScenarioIo, EveryBuiltinLoads) {
  const auto names = io::builtin_scenario_names();
  ASSERT_EQ(names, (std::vector<std::string>{"rscpr", "rfcpr", "cpr-a", "cpr-b", "cpr-c", "cpr-d",
                                             "cpr-a-two-cylinder", "cpr-a-maxon", "greenhouse",
                                             "ipanema1", "cogiro", "track-player"}));
  for (const auto& name : names) {
    const io::Scenario s = io::load_scenario(name);
    if (name == "ipanema1") {
      ASSERT_TRUE(s.robot.has_value());
      EXPECT_EQ(s.robot_drives.size(), 8U);
      EXPECT_EQ(s.robot_settings.controller.law, RobotControlLaw::kComputedTorque);
      EXPECT_EQ(s.robot_settings.controller.pose_kp, 2500.0);
      continue;
    }
    if (name == "cogiro") {
      ASSERT_TRUE(s.robot.has_value());
      EXPECT_EQ(s.robot_drives.size(), 8U);
      EXPECT_EQ(s.robot_settings.controller.law, RobotControlLaw::kComputedTorque);
      EXPECT_DOUBLE_EQ(s.robot_drives[0].limits.motor_ratio, 100.0588);
      continue;
    }
    if (name == "greenhouse") {
      // the rigid carrier runs the general robot: its drives and gains, one per winch
      ASSERT_TRUE(s.robot.has_value());
      EXPECT_FALSE(s.model.has_value());
      EXPECT_EQ(s.robot->name(), "greenhouse");
      EXPECT_EQ(s.robot_drives.size(), 3U);
      EXPECT_EQ(s.robot_settings.controller.kp, WinchVector::Constant(3, 400.0));
      EXPECT_EQ(s.robot_settings.duration, 3.5);
      continue;
    }
    if (name == "track-player") {
      // a tracking scenario (docs/tracking.md): its reference is made online
      ASSERT_TRUE(s.tracking.has_value());
      EXPECT_EQ(s.tracking->object_type, "player");
      EXPECT_NEAR(s.settings.duration, 20.0 + io::kAutoSettleTime, 1e-12);
      continue;
    }
    EXPECT_EQ(s.file, "builtin:" + name);
    EXPECT_EQ(s.name, "paper-" + name);
    ASSERT_TRUE(s.model.has_value()) << name;
    // cpr-a-maxon: the cpr-a model on catalogue drives
    EXPECT_EQ(s.model->name(), name == "cpr-a-maxon" ? "cpr-a" : name);
    EXPECT_EQ(s.trajectory.start_position(), Vec3(1.6, 1.3, -0.5)) << name;
    EXPECT_EQ(s.trajectory.end_position(), Vec3(1.0, 0.7, -0.2)) << name;
    EXPECT_EQ(s.actuator_sources.size(), 3U) << name;
    EXPECT_NO_THROW(validate_simulation_settings(*s.model, s.drives, s.settings)) << name;
  }
}

TEST(ScenarioIo, ScenarioFilesInTheRepositoryMatchTheEmbeddedOnes) {
  for (const auto& name : io::builtin_scenario_names()) {
    const std::string path = std::string(CDPR_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
    const io::Scenario file = io::load_scenario(path);
    const io::Scenario builtin = io::load_scenario(name);
    EXPECT_EQ(file.file, path);
    EXPECT_EQ(file.text, builtin.text) << name << ": the embedded text differs from " << path;
    EXPECT_EQ(file.text, read_file(path));
    EXPECT_EQ(file.name, builtin.name);
    EXPECT_EQ(file.description, builtin.description);
    if (builtin.robot) {
      ASSERT_TRUE(file.robot.has_value());
      EXPECT_EQ(file.model_text, builtin.model_text) << name;
      continue;
    }
    ASSERT_TRUE(file.model && builtin.model);
    EXPECT_EQ(io::model_to_json(*file.model), io::model_to_json(*builtin.model)) << name;
    expect_same_settings(file.settings, builtin.settings);
    for (int i = 0; i < kNumWinches; ++i) {
      expect_same_drive(file.drives[static_cast<std::size_t>(i)],
                        builtin.drives[static_cast<std::size_t>(i)]);
    }
    EXPECT_EQ(file.actuator_sources, builtin.actuator_sources);
    EXPECT_EQ(file.trajectory.end_time(), builtin.trajectory.end_time());
    for (const double t : {0.0, 0.3, 1.1, 2.5, 3.4}) {
      EXPECT_EQ(file.trajectory.sample(t).position, builtin.trajectory.sample(t).position);
      EXPECT_EQ(file.disturbance.force(t), builtin.disturbance.force(t));
    }
  }
}

TEST(ScenarioIo, BuiltinCprADrivesAreTheCatalogueMotorWithoutInductance) {
  const io::Catalogue& catalogue = io::builtin_catalogue();
  ASSERT_EQ(catalogue.motors.count("heinzmann-sl100f"), 1U);
  ASSERT_EQ(catalogue.gearboxes.count("hfuc-14-50"), 1U);
  Motor motor = catalogue.motors.at("heinzmann-sl100f");
  ASSERT_GT(motor.armature_inductance, 0.0);  // the catalogue has one; the scenario drops it
  motor.armature_inductance = 0.0;
  const DriveTrain expected = make_drive_train(motor, catalogue.gearboxes.at("hfuc-14-50"), 2e-3);
  const io::Scenario s = io::load_scenario("cpr-a");
  for (const DriveTrain& d : s.drives) {
    expect_same_drive(d, expected);
    EXPECT_EQ(d.inductance, 0.0);
  }
}

TEST(ScenarioIo, InlineMotorAndGearboxBlocks) {
  const std::string text = replace(kValid, "  motor: heinzmann-sl100f\n  gearbox: hfuc-14-50\n",
                                   "  motor:\n    name: test motor\n    armature_resistance: 1.0\n"
                                   "    torque_constant: 0.05\n    back_emf_constant: 0.05\n"
                                   "    rotor_inertia: 1.0e-4\n    voltage_max: 48\n"
                                   "  gearbox: {ratio: 20, efficiency: 0.9}\n"
                                   "  gear_ratio: 40\n");
  const io::Scenario s = io::parse_scenario(text, kFile, "");
  Motor m;
  m.armature_resistance = 1.0;
  m.torque_constant = 0.05;
  m.back_emf_constant = 0.05;
  m.rotor_inertia = 1e-4;
  m.voltage_max = 48;
  Gearbox g;
  g.ratio = 40;  // gear_ratio overrides the block's ratio
  g.efficiency = 0.9;
  for (const DriveTrain& d : s.drives) expect_same_drive(d, make_drive_train(m, g, 2e-3));
  EXPECT_THAT(s.actuator_sources[0], HasSubstr("test motor"));
}

TEST(ScenarioIo, Coefficients) {
  const std::string text =
      replace(kValid,
              "  motor: heinzmann-sl100f\n  gearbox: hfuc-14-50\n  drum_inertia: 2.0e-3\n"
              "  neglect_inductance: true\n",
              "  coefficients: {gv: 0.057, lv: 2.755, sv: 0.2, voltage_max: 24}\n");
  const io::Scenario s = io::parse_scenario(text, kFile, "");
  for (const DriveTrain& d : s.drives) {
    expect_same_drive(d, drive_train_from_coefficients(0.057, 2.755, 0.2, 24));
    EXPECT_NEAR(d.gv(), 0.057, 1e-12);
    EXPECT_NEAR(d.lv(), 2.755, 1e-12);
    EXPECT_NEAR(d.sv(), 0.2, 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// Syntax, keys and types

TEST(ScenarioIo, MalformedYaml) {
  expect_error(replace(kValid, "  end: [1.0, 0.7, -0.2]", "  end: [1.0, 0.7, -0.2"), "(root)", 14,
               "malformed YAML");
  expect_error(replace(kValid, "  kv: 2\n", "  kv: 2\n kx: 3\n"), "(root)", 23, "malformed YAML");
}

TEST(ScenarioIo, EmptyAndNonMappingDocuments) {
  expect_error("", "(root)", 1, "empty");
  expect_error("- model: cpr-a\n", "(root)", 1, "expected a mapping");
  expect_error(std::string(kValid) + "---\nname: second\n", "(root)", 32, "2 YAML documents");
}

TEST(ScenarioIo, UnknownKeyAtTopLevel) {
  expect_error(replace(kValid, "duration: 3.5", "duraton: 3.5"), "duraton", 28,
               "unknown key (did you mean 'duration'?)");
  const std::string message =
      expect_error(std::string(kValid) + "colour: red\n", "colour", 31, "unknown key");
  EXPECT_THAT(message, HasSubstr("allowed: schema_version, name"));
  EXPECT_THAT(message, ::testing::Not(HasSubstr("did you mean")));
}

TEST(ScenarioIo, UnknownKeyInsideBlocks) {
  expect_error(replace(kValid, "  feedforward: false", "  feed_forward: false"),
               "controller.feed_forward", 23, "unknown key (did you mean 'feedforward'?)");
  expect_error(replace(kValid, "  kv: 2\n", "  kv: 2\n  ki: 5\n"), "controller.ki", 23,
               "allowed: kp, kv, feedforward, period");
  expect_error(replace(kValid, "  step: 5.0e-4", "  stpe: 5.0e-4"), "integrator.stpe", 27,
               "unknown key (did you mean 'step'?)");
  expect_error(replace(kValid, "  accel_time: 0.54", "  acel_time: 0.54"), "trajectory.acel_time",
               15, "unknown key (did you mean 'accel_time'?)");
  expect_error(replace(kValid, "  gearbox: hfuc-14-50", "  gear_box: hfuc-14-50"),
               "actuators.gear_box", 7, "unknown key (did you mean 'gearbox'?)");
  expect_error(replace(kValid, "  frequency: [0, 2, 0]", "  frequence: [0, 2, 0]"),
               "disturbance.frequence", 19, "unknown key (did you mean 'frequency'?)");
  expect_error(
      replace(kValid, "output:\n  period: 1.0e-3", "output:\n  period: 1.0e-3\n  format: csv"),
      "output.format", 31, "unknown key");
}

TEST(ScenarioIo, EveryErrorIsReported) {
  std::string text = replace(kValid, "  feedforward: false", "  feed_forward: false");
  text = replace(text, "  method: rk4", "  method: euler");
  text = replace(text, "  type: sinusoid", "  type: gust");
  const auto errors = errors_of(text);
  ASSERT_EQ(errors.size(), 3U) << all_of(errors);
  // in file order
  EXPECT_EQ(errors[0].path, "disturbance.type");
  EXPECT_EQ(errors[1].path, "controller.feed_forward");
  EXPECT_EQ(errors[2].path, "integrator.method");
}

TEST(ScenarioIo, DuplicateKey) {
  expect_error(replace(kValid, "duration: 3.5", "duration: 3.5\nduration: 4.0"), "duration", 29,
               "duplicate key");
}

TEST(ScenarioIo, MissingRequiredKeys) {
  expect_error(replace(kValid, "model: cpr-a\n", ""), "model", 1, "missing required key");
  expect_error(replace(kValid, "duration: 3.5\n", ""), "duration", 1, "missing required key");
  expect_error(
      replace(kValid, "controller:\n  kp: 400\n  kv: 2\n  feedforward: false\n  period: 1.0e-3\n",
              ""),
      "controller", 1, "missing required key");
  expect_error(replace(kValid, "integrator:\n  method: rk4\n  step: 5.0e-4\n", ""), "integrator", 1,
               "missing required key");
  expect_error(replace(kValid,
                       "trajectory:\n  type: trapezoid_line\n  start: [1.6, 1.3, -0.5]\n"
                       "  end: [1.0, 0.7, -0.2]\n  v_max: 0.417\n  accel_time: 0.54\n",
                       ""),
               "trajectory", 1, "missing required key");
  // inside a block: reported at the block
  expect_error(replace(kValid, "  kp: 400\n", ""), "controller.kp", 21, "missing required key");
  expect_error(replace(kValid, "  v_max: 0.417\n", ""), "trajectory.v_max", 11,
               "missing required key");
  expect_error(replace(kValid, "  step: 5.0e-4\n", ""), "integrator.step", 26,
               "missing required key");
}

TEST(ScenarioIo, WrongTypes) {
  expect_error(replace(kValid, "duration: 3.5", "duration: long"), "duration", 28,
               "expected a number, got 'long'");
  expect_error(replace(kValid, "  v_max: 0.417", "  v_max: \"0.417\""), "trajectory.v_max", 14,
               "expected a number, got the string \"0.417\"");
  expect_error(replace(kValid, "  kp: 400", "  kp: [400, 400]"), "controller.kp", 21,
               "expected a sequence of 3 numbers");
  expect_error(replace(kValid, "  kv: 2", "  kv: {a: 1}"), "controller.kv", 22,
               "expected a sequence of 3 numbers");
  expect_error(replace(kValid, "  start: [1.6, 1.3, -0.5]", "  start: [1.6, north, -0.5]"),
               "trajectory.start[1]", 12, "expected a number, got 'north'");
  expect_error(replace(kValid, "  feedforward: false", "  feedforward: no"),
               "controller.feedforward", 23, "expected true or false");
  expect_error(
      replace(kValid, "controller:\n  kp: 400\n  kv: 2\n  feedforward: false\n  period: 1.0e-3\n",
              "controller: 400\n"),
      "controller", 20, "expected a mapping");
  expect_error(replace(kValid, "schema_version: 1", "schema_version: \"1\""), "schema_version", 1,
               "expected an integer");
}

TEST(ScenarioIo, NanAndInfinity) {
  expect_error(replace(kValid, "  kp: 400", "  kp: .nan"), "controller.kp", 21, "finite");
  expect_error(replace(kValid, "duration: 3.5", "duration: .inf"), "duration", 28, "finite");
  expect_error(replace(kValid, "  end: [1.0, 0.7, -0.2]", "  end: [1.0, -.inf, -0.2]"),
               "trajectory.end[1]", 13, "finite");
  expect_error(replace(kValid, "  amplitude: [0, 110, 0]", "  amplitude: [0, .NaN, 0]"),
               "disturbance.amplitude[1]", 18, "finite");
  expect_error(replace(kValid, "  kv: 2", "  kv: [2, 2, .inf]"), "controller.kv[2]", 22, "finite");
}

TEST(ScenarioIo, SchemaVersionAndMapping) {
  expect_error(replace(kValid, "schema_version: 1", "schema_version: 2"), "schema_version", 1,
               "unsupported schema_version 2");
  expect_error(replace(kValid, "schema_version: 1\n", ""), "schema_version", 1,
               "missing required key");
  expect_error(std::string(kValid) + "moment_mapping: adapted\n", "moment_mapping", 31,
               "unknown mode 'adapted' (exact, seed_adapted)");
}

// ---------------------------------------------------------------------------------------------
// Values the simulator would refuse

TEST(ScenarioIo, NonPositiveDuration) {
  expect_error(replace(kValid, "duration: 3.5", "duration: -1"), "duration", 28,
               "must be > 0 s, got -1");
  expect_error(replace(kValid, "duration: 3.5", "duration: 0"), "duration", 28,
               "must be > 0 s, got 0");
}

TEST(ScenarioIo, ZeroGainLeavesTheMotorUncontrolled) {
  const std::string message =
      expect_error(replace(kValid, "  kp: 400", "  kp: 0"), "controller.kp", 21, "must be > 0");
  EXPECT_THAT(message, HasSubstr("zero gain leaves"));
  EXPECT_THAT(message, HasSubstr("uncontrolled"));
  EXPECT_THAT(expect_error(replace(kValid, "  kp: 400", "  kp: [400, 0, 400]"), "controller.kp", 21,
                           "uncontrolled"),
              HasSubstr("winch 2"));
  expect_error(replace(kValid, "  kp: 400", "  kp: -400"), "controller.kp", 21, "must be > 0");
}

TEST(ScenarioIo, NegativeDampingGainAndPeriods) {
  expect_error(replace(kValid, "  kv: 2", "  kv: -2"), "controller.kv", 22, "must be >= 0");
  expect_error(replace(kValid, "  kv: 2", "  kv: [2, -0.5, 2]"), "controller.kv", 22,
               "must be >= 0");
  expect_error(replace(kValid, "  period: 1.0e-3\nintegrator", "  period: -1.0e-3\nintegrator"),
               "controller.period", 24, "must be >= 0 s");
  expect_error(replace(kValid, "  step: 5.0e-4", "  step: 0"), "integrator.step", 27,
               "must be > 0 s");
  expect_error(replace(kValid, "output:\n  period: 1.0e-3", "output:\n  period: 0"),
               "output.period", 30, "must be > 0 s");
}

TEST(ScenarioIo, ZeroDampingGainIsAllowed) {
  const io::Scenario s = io::parse_scenario(replace(kValid, "  kv: 2", "  kv: 0"), kFile, "");
  EXPECT_EQ(s.settings.controller.kv, Vec3::Zero());
}

TEST(ScenarioIo, OutputPeriodMustBeAMultipleOfTheControlPeriod) {
  expect_error(replace(kValid, "output:\n  period: 1.0e-3", "output:\n  period: 1.5e-3"),
               "output.period", 30, "output period must be a whole multiple of the control period");
  // 2 ms is a multiple of 1 ms
  const io::Scenario s = io::parse_scenario(
      replace(kValid, "output:\n  period: 1.0e-3", "output:\n  period: 2.0e-3"), kFile, "");
  EXPECT_DOUBLE_EQ(s.settings.output_period, 2e-3);
  // an integrator step longer than the control period
  expect_error(replace(kValid, "  step: 5.0e-4", "  step: 2.0e-3"), "integrator.step", 27,
               "integrator step must not exceed the control period");
}

// ---------------------------------------------------------------------------------------------
// Enumerations and trajectories

TEST(ScenarioIo, UnknownTypesAndMethods) {
  expect_error(replace(kValid, "  type: trapezoid_line", "  type: spline"), "trajectory.type", 11,
               "unknown or missing trajectory type 'spline' (trapezoid_line, scurve_line, "
               "waypoints, csv)");
  expect_error(replace(kValid, "  type: sinusoid", "  type: gust"), "disturbance.type", 17,
               "unknown or missing disturbance type 'gust' (none, constant, sinusoid, csv)");
  expect_error(replace(kValid, "  method: rk4", "  method: euler"), "integrator.method", 26,
               "unknown method 'euler' (rk4, dopri5)");
}

TEST(ScenarioIo, TrapezoidNeedsExactlyOneOfAccelTimeAndDuration) {
  expect_error(replace(kValid, "  accel_time: 0.54", "  accel_time: 0.54\n  duration: 2.7"),
               "trajectory", 11, "give exactly one of accel_time and duration");
  expect_error(replace(kValid, "  accel_time: 0.54\n", ""), "trajectory", 11,
               "give exactly one of accel_time and duration");
  // duration alone is fine: t_a = T - L / v_max
  const io::Scenario s =
      io::parse_scenario(replace(kValid, "  accel_time: 0.54", "  duration: 2.7"), kFile, "");
  EXPECT_NEAR(s.trajectory.end_time(), 2.7, 1e-12);
}

TEST(ScenarioIo, InfeasibleTrapezoidTimingGivesTheTrajectoryMessage) {
  // L / v_max = 2.16 s: an accel time of 3 s cannot reach v_max on this line
  const std::string message =
      expect_error(replace(kValid, "  accel_time: 0.54", "  accel_time: 3.0"), "trajectory", 11,
                   "exceeds half the duration");
  EXPECT_THAT(message, HasSubstr("Trajectory::trapezoid_line"));
  EXPECT_THAT(message, HasSubstr("timing.accel_time = 3"));
  // too short a total duration
  expect_error(replace(kValid, "  accel_time: 0.54", "  duration: 2.0"), "trajectory", 11,
               "too short");
  // a zero-length line
  expect_error(replace(kValid, "  end: [1.0, 0.7, -0.2]", "  end: [1.6, 1.3, -0.5]"), "trajectory",
               11, "must differ");
}

TEST(ScenarioIo, OtherTrajectoryTypes) {
  const std::string scurve = replace(kValid, "  v_max: 0.417\n  accel_time: 0.54\n",
                                     "  v_max: 0.417\n  a_max: 1.0\n  j_max: 5.0\n");
  const io::Scenario s =
      io::parse_scenario(replace(scurve, "type: trapezoid_line", "type: scurve_line"), kFile, "");
  EXPECT_EQ(s.trajectory.end_position(), Vec3(1.0, 0.7, -0.2));
  EXPECT_LE(s.trajectory.max_speed(), 0.417 + 1e-12);

  const std::string waypoints = replace(
      kValid, "  type: trapezoid_line\n  start: [1.6, 1.3, -0.5]\n  end: [1.0, 0.7, -0.2]\n",
      "  type: waypoints\n  points: [[1.6, 1.3, -0.5], [1.3, 1.0, -0.5], [1.0, 0.7, -0.2]]\n"
      "  dwell_time: 0.1\n");
  const io::Scenario w = io::parse_scenario(waypoints, kFile, "");
  EXPECT_EQ(w.trajectory.start_position(), Vec3(1.6, 1.3, -0.5));
  EXPECT_EQ(w.trajectory.end_position(), Vec3(1.0, 0.7, -0.2));
  expect_error(replace(waypoints, "  dwell_time: 0.1", "  profile: jerky"), "trajectory.profile",
               13, "unknown profile 'jerky'");
}

// ---------------------------------------------------------------------------------------------
// Actuators

TEST(ScenarioIo, UnknownCatalogueMotorListsTheKnownNames) {
  const std::string message =
      expect_error(replace(kValid, "  motor: heinzmann-sl100f", "  motor: heinzmann-sl200"),
                   "actuators.motor", 6, "unknown catalogue motor 'heinzmann-sl200'");
  EXPECT_THAT(message, HasSubstr("known:"));
  for (const auto& [name, motor] : io::builtin_catalogue().motors) {
    EXPECT_THAT(message, HasSubstr(name));
  }
}

TEST(ScenarioIo, UnknownCatalogueGearboxListsTheKnownNames) {
  const std::string message =
      expect_error(replace(kValid, "  gearbox: hfuc-14-50", "  gearbox: hfuc-99-50"),
                   "actuators.gearbox", 7, "unknown catalogue gearbox 'hfuc-99-50'");
  EXPECT_THAT(message, HasSubstr("known:"));
  for (const auto& [name, gearbox] : io::builtin_catalogue().gearboxes) {
    EXPECT_THAT(message, HasSubstr(name));
  }
}

TEST(ScenarioIo, CoefficientsTogetherWithMotorAreRefused) {
  const std::string text =
      replace(kValid, "  drum_inertia: 2.0e-3\n",
              "  drum_inertia: 2.0e-3\n  coefficients: {gv: 0.057, lv: 2.755, sv: 0.2, "
              "voltage_max: 24}\n");
  expect_error(text, "actuators.motor", 6, "not allowed with coefficients");
  expect_error(text, "actuators.gearbox", 7, "not allowed with coefficients");
  expect_error(text, "actuators.neglect_inductance", 10, "not allowed with coefficients");
  expect_error(text, "actuators.drum_inertia", 8, "not allowed with coefficients");
}

TEST(ScenarioIo, EmptyNameIsRefused) {
  expect_error(replace(kValid, "name: test-scenario", "name: \"\""), "name", 2,
               "must not be empty");
}

TEST(ScenarioIo, WaypointKeysOfTheOtherProfileAreRefused) {
  const std::string trapezoid =
      "trajectory:\n  type: waypoints\n  points: [[1.6, 1.3, -0.5], [1.0, 0.7, -0.2]]\n"
      "  v_max: 0.3\n  accel_time: 0.5\n  a_max: 1.0\n";
  const std::string text =
      replace(kValid,
              "trajectory:\n  type: trapezoid_line\n  start: [1.6, 1.3, -0.5]\n"
              "  end: [1.0, 0.7, -0.2]\n  v_max: 0.417\n  accel_time: 0.54\n",
              trapezoid);
  expect_error(text, "trajectory.a_max", 15, "not used by profile 'trapezoid'");
}

TEST(ScenarioIo, WithoutDrumInertiaTheModelsOwnIsKept) {
  const io::Scenario s =
      io::parse_scenario(replace(kValid, "  drum_inertia: 2.0e-3\n", ""), kFile, "");
  // the built-in models declare no drum inertia
  Motor motor = io::builtin_catalogue().motors.at("heinzmann-sl100f");
  motor.armature_inductance = 0.0;
  const DriveTrain expected =
      make_drive_train(motor, io::builtin_catalogue().gearboxes.at("hfuc-14-50"), 0.0);
  EXPECT_DOUBLE_EQ(s.drives[0].total_inertia(), expected.total_inertia());
}

TEST(ScenarioIo, BadInlineMotorAndCoefficients) {
  expect_error(replace(kValid, "  motor: heinzmann-sl100f",
                       "  motor:\n    armature_resistance: 1.0\n    torque_constant: 0.05\n"
                       "    back_emf_constant: 0.05\n    voltage_max: 24"),
               "actuators.motor.rotor_inertia", 7, "missing required key");
  expect_error(replace(kValid,
                       "  motor: heinzmann-sl100f\n  gearbox: hfuc-14-50\n  drum_inertia: "
                       "2.0e-3\n  neglect_inductance: true\n",
                       "  coefficients: {gv: 0.057, lv: 2.755, sv: -0.2, voltage_max: 24}\n"),
               "actuators.coefficients", 6, "S_v is invalid");
  expect_error(replace(kValid, "  neglect_inductance: true", "  neglect_inductance: yes"),
               "actuators.neglect_inductance", 9, "expected true or false");
}

TEST(ScenarioIo, MotorWithoutGearbox) {
  // the gearbox is optional (ratio 1); gear_ratio sets the total ratio
  const std::string text = replace(kValid, "  gearbox: hfuc-14-50\n", "  gear_ratio: 50\n");
  const io::Scenario s = io::parse_scenario(text, kFile, "");
  Motor motor = io::builtin_catalogue().motors.at("heinzmann-sl100f");
  motor.armature_inductance = 0.0;
  Gearbox ratio_only;
  ratio_only.ratio = 50.0;
  for (const DriveTrain& d : s.drives)
    expect_same_drive(d, make_drive_train(motor, ratio_only, 2e-3));
  const io::Scenario direct =
      io::parse_scenario(replace(kValid, "  gearbox: hfuc-14-50\n", ""), kFile, "");
  for (const DriveTrain& d : direct.drives) {
    expect_same_drive(d, make_drive_train(motor, Gearbox{}, 2e-3));
  }
}

// actuators.winches.NAME: one winch's drive differs from the shared one; the others keep it.
TEST(ScenarioIo, PerWinchDrivesReplaceTheSharedOne) {
  const std::string text =
      replace(kValid, "  neglect_inductance: true\n",
              "  neglect_inductance: true\n  winches:\n"
              "    M3: {motor: maxon-RE40-150W-48V-148877, gearbox: maxon-GP42C-26-203119}\n"
              "    M1: {gear_ratio: 60, drum_inertia: 1.0e-3}\n");
  const io::Scenario s = io::parse_scenario(text, kFile, "");
  const io::Catalogue& cat = io::builtin_catalogue();
  Motor shared = cat.motors.at("heinzmann-sl100f");
  shared.armature_inductance = 0.0;
  Gearbox belt = cat.gearboxes.at("hfuc-14-50");
  belt.stage_ratio = belt.ratio;
  belt.ratio = 60.0;
  expect_same_drive(s.drives[0], make_drive_train(shared, belt, 1e-3));
  expect_same_drive(s.drives[1], make_drive_train(shared, cat.gearboxes.at("hfuc-14-50"), 2e-3));
  Motor re40 = cat.motors.at("maxon-RE40-150W-48V-148877");
  re40.armature_inductance = 0.0;  // neglect_inductance holds for every winch
  expect_same_drive(s.drives[2],
                    make_drive_train(re40, cat.gearboxes.at("maxon-GP42C-26-203119"), 2e-3));
  ASSERT_EQ(s.actuator_sources.size(), 3U);
  EXPECT_THAT(s.actuator_sources[0], HasSubstr("total ratio set to 60"));
  EXPECT_THAT(s.actuator_sources[2], HasSubstr("maxon-RE40-150W-48V-148877"));
  EXPECT_THAT(s.actuator_sources[2], HasSubstr("maxon-GP42C-26-203119"));
  EXPECT_NE(s.drives[2].torque_constant, s.drives[1].torque_constant);
}

// A winch that names its own gearbox takes the gearbox's ratio, not the shared belt's.
TEST(ScenarioIo, PerWinchGearboxDropsTheSharedBeltRatio) {
  const std::string text = replace(kValid, "  neglect_inductance: true\n",
                                   "  neglect_inductance: true\n  gear_ratio: 100\n  winches:\n"
                                   "    M2: {gearbox: maxon-GP42C-26-203119}\n");
  const io::Scenario s = io::parse_scenario(text, kFile, "");
  const io::Catalogue& cat = io::builtin_catalogue();
  EXPECT_DOUBLE_EQ(s.drives[0].limits.motor_ratio, 100.0);
  EXPECT_DOUBLE_EQ(s.drives[1].limits.motor_ratio, cat.gearboxes.at("maxon-GP42C-26-203119").ratio);
  EXPECT_DOUBLE_EQ(s.drives[2].limits.motor_ratio, 100.0);
  EXPECT_DOUBLE_EQ(s.drives[1].limits.belt_ratio, 1.0);
  EXPECT_DOUBLE_EQ(s.drives[0].limits.belt_ratio, 100.0 / cat.gearboxes.at("hfuc-14-50").ratio);
}

// Every winch may bring its own motor; then the shared one may be absent.
TEST(ScenarioIo, PerWinchMotorsWithoutASharedOne) {
  const std::string each =
      "  winches:\n    M1: {motor: heinzmann-sl100f}\n    M2: {motor: heinzmann-sl100f}\n"
      "    M3: {motor: maxon-RE40-150W-48V-148877}\n";
  const io::Scenario s =
      io::parse_scenario(replace(kValid, "  motor: heinzmann-sl100f\n", each), kFile, "");
  EXPECT_NE(s.drives[2].torque_constant, s.drives[0].torque_constant);
  // one winch left without a motor is named
  const std::string two =
      "  winches:\n    M1: {motor: heinzmann-sl100f}\n    M3: {motor: heinzmann-sl100f}\n";
  expect_error(replace(kValid, "  motor: heinzmann-sl100f\n", two), "actuators.winches", 7,
               "winch(es) M2 have no motor: give actuators.motor for all");
}

TEST(ScenarioIo, PerWinchBlocksAreStrict) {
  const auto with = [](const std::string& winches) {
    return replace(kValid, "  neglect_inductance: true\n",
                   "  neglect_inductance: true\n  winches:\n" + winches);
  };
  expect_error(with("    M4: {gear_ratio: 60}\n"), "actuators.winches.M4", 11,
               "the model has no winch 'M4' (its winches: M1, M2, M3)");
  expect_error(with("    M1: {gear_ratios: 60}\n"), "actuators.winches.M1.gear_ratios", 11,
               "unknown key (did you mean 'gear_ratio'?)");
  expect_error(with("    M1: {neglect_inductance: false}\n"),
               "actuators.winches.M1.neglect_inductance", 11, "unknown key");
  expect_error(with("    M1: {motor: heinzmann-sl200}\n"), "actuators.winches.M1.motor", 11,
               "unknown catalogue motor 'heinzmann-sl200'");
  expect_error(with("    M1: {gear_ratio: -3}\n"), "actuators.winches.M1.gear_ratio", 11,
               "must be > 0, got -3");
  expect_error(with("    M1: {drum_inertia: -1}\n"), "actuators.winches.M1.drum_inertia", 11,
               "must be >= 0, got -1");
  expect_error(replace(kValid, "  neglect_inductance: true\n",
                       "  neglect_inductance: true\n  winches: [M1, M2]\n"),
               "actuators.winches", 10, "expected a mapping from winch names");
}

// ambient_temperature: around the motors and their windings' start (WindingTrace) [degC]
TEST(ScenarioIo, AmbientTemperature) {
  EXPECT_EQ(io::parse_scenario(kValid, kFile, "").settings.ambient_temperature, 25.0);
  const io::Scenario warm =
      io::parse_scenario(std::string(kValid) + "ambient_temperature: 40\n", kFile, "");
  EXPECT_EQ(warm.settings.ambient_temperature, 40.0);
  const int line = 1 + static_cast<int>(std::count(kValid, kValid + std::strlen(kValid), '\n'));
  expect_error(std::string(kValid) + "ambient_temperature: -300\n", "ambient_temperature", line,
               "must be above -273.15 and at most 1000 degC, got -300");
  expect_error(std::string(kValid) + "ambient_temperature: warm\n", "ambient_temperature", line,
               "");
  // a rigid body's run takes it too
  std::string robot(io::builtin_scenario_text("cogiro"));
  robot += "ambient_temperature: 35\n";
  EXPECT_EQ(io::parse_scenario(robot, kFile, "").robot_settings.ambient_temperature, 35.0);
}

TEST(ScenarioIo, MissingMotor) {
  expect_error(replace(kValid, "  motor: heinzmann-sl100f\n", ""), "actuators.motor", 6,
               "missing required key");
}

TEST(ScenarioIo, MissingTrajectoryOrDisturbanceType) {
  expect_error(replace(kValid, "  type: trapezoid_line\n", ""), "trajectory.type", 11,
               "unknown or missing trajectory type ''");
  expect_error(replace(kValid, "  type: sinusoid\n", ""), "disturbance.type", 17,
               "unknown or missing disturbance type ''");
  expect_error(replace(kValid, "  type: trapezoid_line", "  type: [a, b]"), "trajectory.type", 11,
               "unknown or missing trajectory type");
}

// ---------------------------------------------------------------------------------------------
// Files referenced by the scenario

// The cpr-a model text with another name, to tell it from the built-in.
std::string model_file_text(const std::string& name) {
  return replace(std::string(io::builtin_model_text("cpr-a")), "name: cpr-a", "name: " + name);
}

TEST(ScenarioIo, RelativeModelPathResolvesAgainstTheScenarioFolder) {
  const TempDir dir;
  dir.write("robots/my-robot.yaml", model_file_text("my-robot"));
  const std::string scenario = dir.write(
      "cases/run.yaml", replace(kValid, "model: cpr-a", "model: ../robots/my-robot.yaml"));
  const io::Scenario s = io::load_scenario(scenario);
  ASSERT_TRUE(s.model.has_value());
  EXPECT_EQ(s.model->name(), "my-robot");
  EXPECT_EQ(s.file, scenario);
  EXPECT_EQ(io::model_to_json(*s.model).at("carrier"),
            io::model_to_json(io::load_model("cpr-a")).at("carrier"));
  // the same through parse_scenario and an explicit base folder
  const io::Scenario again =
      io::parse_scenario(read_file(scenario), kFile, (dir.path() / "cases").string());
  EXPECT_EQ(again.model->name(), "my-robot");
}

TEST(ScenarioIo, MissingModelFile) {
  const TempDir dir;
  const std::string message =
      expect_error(replace(kValid, "model: cpr-a", "model: nowhere/robot.yaml"), "model", 4,
                   "cannot open the file", dir.path().string());
  EXPECT_THAT(message, HasSubstr((dir.path() / "nowhere/robot.yaml").string()));
}

TEST(ScenarioIo, ErrorInTheModelFileIsReportedInTheScenario) {
  const TempDir dir;
  const std::string model_text =
      replace(model_file_text("broken"), "name: M2, drive: differential, radius: 0.1",
              "name: M2, drive: differential, radius: -0.1");
  const std::string model = dir.write("broken.yaml", model_text);
  int model_line = 0;
  {
    std::istringstream lines(model_text);
    std::string line;
    for (int n = 1; std::getline(lines, line); ++n) {
      if (line.find("radius: -0.1") != std::string::npos) model_line = n;
    }
  }
  ASSERT_GT(model_line, 0);
  const std::string scenario =
      dir.write("run.yaml", replace(kValid, "model: cpr-a", "model: broken.yaml"));
  try {
    (void)io::load_scenario(scenario);
    ADD_FAILURE() << "a scenario with a broken model was accepted";
  } catch (const io::FileError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    const io::Diagnostic& d = e.diagnostics().front();
    EXPECT_EQ(d.file, scenario);
    EXPECT_EQ(d.line, 4);  // the scenario's model: line
    EXPECT_EQ(d.path, "model");
    // the model file's own diagnostic, with its file and line
    EXPECT_THAT(d.message, HasSubstr(model + ":" + std::to_string(model_line) + ":"));
    EXPECT_THAT(d.message, HasSubstr("winches[1].radius: must be > 0"));
  }
}

TEST(ScenarioIo, CsvTrajectoryIsASplineThroughTheSamples) {
  const TempDir dir;
  // columns found by name: another order and an extra column are fine
  dir.write("path/ref.csv",
            "z[m], t[s], x[m], y[m], note\n"
            "-0.5,0.0,1.6,1.3,0\n"
            "-0.45,0.5,1.5,1.2,1\n"
            "-0.3,1.2,1.3,1.0,2\n"
            "\n"
            "-0.2,2.0,1.0,0.7,3\n");
  const std::string text =
      replace(kValid,
              "  type: trapezoid_line\n  start: [1.6, 1.3, -0.5]\n  end: [1.0, 0.7, -0.2]\n"
              "  v_max: 0.417\n  accel_time: 0.54\n",
              "  type: csv\n  file: path/ref.csv\n");
  const io::Scenario s = io::parse_scenario(text, kFile, dir.path().string());
  const std::vector<double> times = {0.0, 0.5, 1.2, 2.0};
  const std::vector<Vec3> points = {Vec3(1.6, 1.3, -0.5), Vec3(1.5, 1.2, -0.45),
                                    Vec3(1.3, 1.0, -0.3), Vec3(1.0, 0.7, -0.2)};
  EXPECT_DOUBLE_EQ(s.trajectory.start_time(), 0.0);
  EXPECT_DOUBLE_EQ(s.trajectory.end_time(), 2.0);
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_LT((s.trajectory.sample(times[k]).position - points[k]).norm(), 1e-12) << k;
  }
  // clamped at rest (the default end condition): zero velocity at both ends
  EXPECT_LT(s.trajectory.sample(0.0).velocity.norm(), 1e-12);
  EXPECT_LT(s.trajectory.sample(2.0).velocity.norm(), 1e-12);
  // between the samples: the same spline as Trajectory::sampled
  const Trajectory expected = Trajectory::sampled(times, points, SplineEnd::kClampedAtRest);
  for (const double t : {0.1, 0.7, 1.6, 1.99}) {
    EXPECT_LT((s.trajectory.sample(t).position - expected.sample(t).position).norm(), 1e-12) << t;
    EXPECT_LT((s.trajectory.sample(t).velocity - expected.sample(t).velocity).norm(), 1e-10) << t;
  }
  // the natural end condition
  const io::Scenario n = io::parse_scenario(
      replace(text, "  file: path/ref.csv\n", "  file: path/ref.csv\n  spline_end: natural\n"),
      kFile, dir.path().string());
  const Trajectory natural = Trajectory::sampled(times, points, SplineEnd::kNatural);
  EXPECT_LT((n.trajectory.sample(0.3).position - natural.sample(0.3).position).norm(), 1e-12);
  EXPECT_GT(n.trajectory.sample(0.0).velocity.norm(), 1e-3);
}

// A csv-trajectory scenario reading `file` relative to dir.
std::string csv_trajectory_scenario(const std::string& file) {
  return replace(kValid,
                 "  type: trapezoid_line\n  start: [1.6, 1.3, -0.5]\n  end: [1.0, 0.7, -0.2]\n"
                 "  v_max: 0.417\n  accel_time: 0.54\n",
                 "  type: csv\n  file: " + file + "\n");
}

TEST(ScenarioIo, BadCsvTrajectory) {
  const TempDir dir;
  const std::string missing = dir.write("no-z.csv", "t[s],x[m],y[m]\n0,1.6,1.3\n1,1.0,0.7\n");
  std::string message = expect_error(csv_trajectory_scenario("no-z.csv"), "trajectory.file", 12,
                                     "missing column 'z[m]'", dir.path().string());
  EXPECT_THAT(message, HasSubstr(missing + ":1:"));

  const std::string bad = dir.write(
      "bad-cell.csv", "t[s],x[m],y[m],z[m]\n0,1.6,1.3,-0.5\n0.5,1.5,1.2,-0.45\n1,1.3,abc,-0.3\n");
  message = expect_error(csv_trajectory_scenario("bad-cell.csv"), "trajectory.file", 12,
                         "expected a finite number, got 'abc'", dir.path().string());
  EXPECT_THAT(message, HasSubstr(bad + ":4:3:"));  // line 4, column 3 of the CSV file

  dir.write("nan-cell.csv", "t[s],x[m],y[m],z[m]\n0,1.6,1.3,-0.5\n1,nan,1.2,-0.45\n");
  message = expect_error(csv_trajectory_scenario("nan-cell.csv"), "trajectory.file", 12,
                         "expected a finite number", dir.path().string());
  EXPECT_THAT(message, HasSubstr("nan-cell.csv:3:2:"));

  dir.write("short-row.csv", "t[s],x[m],y[m],z[m]\n0,1.6,1.3,-0.5\n1,1.0,0.7\n");
  message = expect_error(csv_trajectory_scenario("short-row.csv"), "trajectory.file", 12,
                         "expected a finite number", dir.path().string());
  EXPECT_THAT(message, HasSubstr("short-row.csv:3:4:"));

  // times must increase: the trajectory module's message
  dir.write("backwards.csv", "t[s],x[m],y[m],z[m]\n0,1.6,1.3,-0.5\n1,1.5,1.2,-0.45\n0.5,1,1,-1\n");
  expect_error(csv_trajectory_scenario("backwards.csv"), "trajectory", 11,
               "Trajectory::", dir.path().string());

  expect_error(csv_trajectory_scenario("absent.csv"), "trajectory.file", 12, "cannot open the file",
               dir.path().string());
}

TEST(ScenarioIo, CsvCellWithTrailingGarbageIsRefused) {
  // "1.2abc" is not a number, even though strtod reads a prefix of it
  const TempDir dir;
  dir.write("garbage.csv", "t[s],x[m],y[m],z[m]\n0,1.6,1.3,-0.5\n1,1.0,1.2abc,-0.2\n");
  const std::string message =
      expect_error(csv_trajectory_scenario("garbage.csv"), "trajectory.file", 12,
                   "expected a finite number, got '1.2abc'", dir.path().string());
  EXPECT_THAT(message, HasSubstr("garbage.csv:3:3:"));
}

TEST(ScenarioIo, CsvFileWithWindowsLineEndsIsRead) {
  const TempDir dir;
  dir.write("crlf.csv", "t[s],x[m],y[m],z[m]\r\n0,1.6,1.3,-0.5\r\n1,1.0,0.7,-0.2\r\n");
  const io::Scenario s =
      io::parse_scenario(csv_trajectory_scenario("crlf.csv"), kFile, dir.path().string());
  EXPECT_LT((s.trajectory.end_position() - Vec3(1.0, 0.7, -0.2)).norm(), 1e-15);
}

// A csv-disturbance scenario reading `file`.
std::string csv_disturbance_scenario(const std::string& file) {
  return replace(kValid, "  type: sinusoid\n  amplitude: [0, 110, 0]\n  frequency: [0, 2, 0]\n",
                 "  type: csv\n  file: " + file + "\n");
}

TEST(ScenarioIo, CsvDisturbance) {
  const TempDir dir;
  dir.write("data/wind.csv", "t[s],Fx[N],Fy[N],Fz[N]\n0,0,0,0\n1,10,-20,5\n2,10,40,5\n");
  const io::Scenario s =
      io::parse_scenario(csv_disturbance_scenario("data/wind.csv"), kFile, dir.path().string());
  EXPECT_LT((s.disturbance.force(0.0) - Vec3(0, 0, 0)).norm(), 1e-12);
  EXPECT_LT((s.disturbance.force(1.0) - Vec3(10, -20, 5)).norm(), 1e-12);
  EXPECT_LT((s.disturbance.force(0.5) - Vec3(5, -10, 2.5)).norm(), 1e-12);  // linear
  EXPECT_LT((s.disturbance.force(1.5) - Vec3(10, 10, 5)).norm(), 1e-12);
  EXPECT_LT((s.disturbance.force(3.0) - Vec3(10, 40, 5)).norm(), 1e-12);  // held
}

TEST(ScenarioIo, BadCsvDisturbance) {
  const TempDir dir;
  const std::string missing = dir.write("no-fz.csv", "t[s],Fx[N],Fy[N]\n0,0,0\n1,1,1\n");
  std::string message = expect_error(csv_disturbance_scenario("no-fz.csv"), "disturbance.file", 18,
                                     "missing column 'Fz[N]'", dir.path().string());
  EXPECT_THAT(message, HasSubstr(missing + ":1:"));

  const std::string bad =
      dir.write("bad.csv", "t[s],Fx[N],Fy[N],Fz[N]\n0,0,0,0\n1,1,1,1\n2,2,two,2\n3,3,3,3\n");
  message = expect_error(csv_disturbance_scenario("bad.csv"), "disturbance.file", 18,
                         "expected a finite number, got 'two'", dir.path().string());
  EXPECT_THAT(message, HasSubstr(bad + ":4:3:"));

  dir.write("backwards.csv", "t[s],Fx[N],Fy[N],Fz[N]\n0,0,0,0\n1,1,1,1\n1,2,2,2\n");
  expect_error(csv_disturbance_scenario("backwards.csv"), "disturbance", 17,
               "times must increase strictly", dir.path().string());
}

TEST(ScenarioIo, OtherDisturbances) {
  const io::Scenario none = io::parse_scenario(
      replace(kValid, "  type: sinusoid\n  amplitude: [0, 110, 0]\n  frequency: [0, 2, 0]\n",
              "  type: none\n"),
      kFile, "");
  EXPECT_EQ(none.disturbance.force(0.3), Vec3::Zero());
  const io::Scenario constant = io::parse_scenario(
      replace(kValid, "  type: sinusoid\n  amplitude: [0, 110, 0]\n  frequency: [0, 2, 0]\n",
              "  type: constant\n  force: [1, 2, 3]\n"),
      kFile, "");
  EXPECT_EQ(constant.disturbance.force(0.3), Vec3(1, 2, 3));
  const io::Scenario absent =
      io::parse_scenario(replace(kValid,
                                 "disturbance:\n  type: sinusoid\n  amplitude: [0, 110, 0]\n"
                                 "  frequency: [0, 2, 0]\n",
                                 ""),
                         kFile, "");
  EXPECT_EQ(absent.disturbance.force(0.3), Vec3::Zero());
  expect_error(replace(kValid, "  frequency: [0, 2, 0]", "  frequency: [0, -2, 0]"), "disturbance",
               17, "frequency must be >= 0");
}

TEST(ScenarioIo, TextHashIsFnv1a) {
  EXPECT_EQ(io::text_hash(""), "cbf29ce484222325");
  EXPECT_EQ(io::text_hash("a"), "af63dc4c8601ec8c");
  EXPECT_NE(io::text_hash(kValid), io::text_hash(replace(kValid, "kp: 400", "kp: 401")));
}

}  // namespace
}  // namespace cdpr
