// Model files: the built-ins load and round-trip; every class of bad input is rejected with the
// file, line, column, key path and a clear message.
#include "cdpr/io/model_io.hpp"

#include <fstream>
#include <regex>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/cdpr.hpp"
#include "test_support/builtin_models.hpp"
#include "test_support/diagnostics.hpp"
#include "test_support/seed_scenarios.hpp"

namespace cdpr {
namespace {

using ::testing::HasSubstr;

// A valid RSCPR-type model; the tests below break one thing at a time.
constexpr const char* kValid = R"(schema_version: 1
name: test
frame: {d: 2.6, s: 2.0, v: 1.5}
carrier:
  mass: 5.0
segments:
  k: {anchor: k}
  h: {anchor: h}
  m: {anchor: m}
  n: {anchor: n}
runs:
  r1: [n, k]
  r2: [h]
  r3: [m]
winches:
  - {name: M1, drive: single, radius: 0.1, runs: {r1: +1}}
  - {name: M2, drive: single, radius: 0.1, runs: {r2: +1}}
  - {name: M3, drive: single, radius: 0.1, runs: {r3: +1}}
reference_position: [1.6, 1.3, -0.5]
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture lacks '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// Parses text expecting failure; returns the diagnostics.
std::vector<io::Diagnostic> errors_of(const std::string& text) {
  try {
    (void)io::parse_model(text, "model.yaml");
  } catch (const io::FileError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "model was accepted:\n" << text;
  return {};
}

void expect_error(const std::string& text, const std::string& path, int line,
                  const std::string& message) {
  (void)test::expect_diagnostic(errors_of(text), "model.yaml", path, line, message);
}

TEST(ModelIo, ValidFixtureLoads) {
  const RobotModel model = io::parse_model(kValid, "model.yaml");
  EXPECT_EQ(model.num_runs(), 3);
  EXPECT_EQ(model.anchors().size(), 4U);
  EXPECT_EQ(model.spec().mapping, MomentMapping::kExact);
}

// The test parameter lists are fixed (test_support): they must be what the data says.
TEST(BuiltinLists, MatchTheData) {
  EXPECT_EQ(test::point_mass_builtin_names(), test::point_mass_builtin_names_loaded());
  EXPECT_EQ(test::seed_scenario_names(), test::seed_scenario_names_loaded());
}

TEST(ModelIo, EveryBuiltinLoadsAndRoundTripsThroughYamlAndJson) {
  ASSERT_EQ(io::builtin_model_names(),
            (std::vector<std::string>{"rscpr", "rfcpr", "cpr-a", "cpr-b", "cpr-c", "cpr-d",
                                      "cpr-a-two-cylinder", "ipanema1", "cogiro", "greenhouse"}));
  // the 3-DOF core's models (the rigid bodies round-trip in cable_robot_test.cpp)
  const auto names = test::point_mass_builtin_names();
  ASSERT_EQ(names, (std::vector<std::string>{"rscpr", "rfcpr", "cpr-a", "cpr-b", "cpr-c", "cpr-d",
                                             "cpr-a-two-cylinder"}));
  for (const auto& name : names) {
    const RobotModel model = io::load_model(name);
    EXPECT_EQ(model.name(), name);
    for (const std::string& text : {io::model_to_yaml(model), io::model_to_json(model).dump(2)}) {
      const RobotModel again = io::parse_model(text, name + "-resolved");
      EXPECT_EQ(again.angle_map(), model.angle_map()) << name;
      EXPECT_EQ(again.seed_angle_map(), model.seed_angle_map()) << name;
      EXPECT_EQ(again.tension_map(), model.tension_map()) << name;
      EXPECT_EQ(io::model_to_json(again), io::model_to_json(model)) << name;
    }
  }
}

TEST(ModelIo, ModelFilesInTheRepositoryMatchTheEmbeddedOnes) {
  for (const auto& name : io::builtin_model_names()) {
    const io::AnyModel file =
        io::load_any_model_file(std::string(CDPR_SOURCE_DIR) + "/models/" + name + ".yaml");
    EXPECT_EQ(io::model_to_json(file.robot), io::model_to_json(io::load_cable_robot(name)));
  }
}

TEST(ModelIo, MalformedYaml) {
  expect_error(replace(kValid, "runs:\n  r1: [n, k]", "runs:\n  r1: [n, k"), "(root)", 13,
               "malformed YAML");
}

TEST(ModelIo, EmptyFile) { expect_error("", "(root)", 1, "empty"); }
TEST(ModelIo, DocumentNotAMapping) {
  expect_error("- 1\n- 2\n", "(root)", 1, "expected a mapping");
}

TEST(ModelIo, UnknownKeySuggestsTheNearestOne) {
  expect_error(replace(kValid, "  mass: 5.0", "  mass: 5.0\n  colour: red"), "carrier.colour", 6,
               "unknown key");
  expect_error(replace(kValid, "  mass: 5.0", "  mas: 5.0"), "carrier.mas", 5,
               "did you mean 'mass'?");
}

TEST(ModelIo, DuplicateKey) {
  expect_error(replace(kValid, "  mass: 5.0", "  mass: 5.0\n  mass: 6.0"), "carrier.mass", 6,
               "duplicate key");
}

TEST(ModelIo, MissingKey) {
  expect_error(replace(kValid, "  mass: 5.0\n", "  attachments: {}\n"), "carrier.mass", 5,
               "missing required key");
  expect_error(replace(kValid, "reference_position: [1.6, 1.3, -0.5]\n", ""), "reference_position",
               1, "missing required key");
}

TEST(ModelIo, WrongType) {
  expect_error(replace(kValid, "mass: 5.0", "mass: heavy"), "carrier.mass", 5,
               "expected a number, got 'heavy'");
  expect_error(replace(kValid, "[1.6, 1.3, -0.5]", "[1.6, 1.3]"), "reference_position", 19,
               "expected a sequence of 3 numbers");
  expect_error(replace(kValid, "runs: {r2: +1}", "runs: [r2]"), "winches[1].runs", 17,
               "expected a mapping");
}

TEST(ModelIo, NanAndInfinity) {
  expect_error(replace(kValid, "mass: 5.0", "mass: .nan"), "carrier.mass", 5, "finite");
  expect_error(replace(kValid, "d: 2.6", "d: .inf"), "frame.d", 3, "finite");
  expect_error(replace(kValid, "[1.6, 1.3, -0.5]", "[1.6, -.inf, -0.5]"), "reference_position[1]",
               19, "finite");
}

TEST(ModelIo, NonPositiveRadiusMassAndDimension) {
  expect_error(replace(kValid, "radius: 0.1, runs: {r2", "radius: 0.0, runs: {r2"),
               "winches[1].radius", 17, "must be > 0, got 0");
  expect_error(replace(kValid, "radius: 0.1, runs: {r3", "radius: -0.1, runs: {r3"),
               "winches[2].radius", 18, "must be > 0, got -0.1");
  expect_error(replace(kValid, "mass: 5.0", "mass: -1"), "carrier.mass", 5, "must be > 0");
  expect_error(replace(kValid, "v: 1.5", "v: 0"), "frame.v", 3, "must be > 0");
}

TEST(ModelIo, CoincidentAnchors) {
  const std::string text = replace(
      kValid, "frame: {d: 2.6, s: 2.0, v: 1.5}",
      "frame:\n  d: 2.6\n  s: 2.0\n  v: 1.5\n  anchors:\n    k: [0, 0, 0]\n    h: [2.6, 0, 0]\n"
      "    m: [2.6, 0, 0]\n    n: [0, 2, 0]");
  expect_error(text, "frame.anchors.m", 10, "coincides with anchor 'h'");
}

TEST(ModelIo, UnknownReferences) {
  expect_error(replace(kValid, "k: {anchor: k}", "k: {anchor: q}"), "segments.k.anchor", 7,
               "unknown anchor 'q'");
  expect_error(replace(kValid, "r2: [h]", "r2: [hh]"), "runs.r2[0]", 13, "unknown segment 'hh'");
  expect_error(replace(kValid, "runs: {r3: +1}", "runs: {r4: +1}"), "winches[2].runs.r4", 18,
               "unknown run 'r4'");
}

TEST(ModelIo, SchemaVersionAndEnums) {
  expect_error(replace(kValid, "schema_version: 1", "schema_version: 2"), "schema_version", 1,
               "unsupported schema_version 2");
  expect_error(replace(kValid, "drive: single, radius: 0.1, runs: {r1",
                       "drive: capstan, radius: 0.1, runs: {r1"),
               "winches[0].drive", 16, "unknown drive 'capstan'");
  expect_error(kValid + std::string("moment_mapping: adapted\n"), "moment_mapping", 20,
               "unknown mode 'adapted'");
  expect_error(replace(kValid, "runs: {r1: +1}", "runs: {r1: 2}"), "winches[0].runs.r1", 16,
               "sign must be +1");
}

TEST(ModelIo, DriveRunCountsAndSigns) {
  expect_error(replace(kValid, "drive: single, radius: 0.1, runs: {r1: +1}",
                       "drive: differential, radius: 0.1, runs: {r1: +1}"),
               "winches[0].runs", 16, "acts on 2 run(s), got 1");
}

TEST(ModelIo, RoutingSingularEverywhere) {
  // Winches 2 and 3 both drive only r2: the sign matrix has rank 2.
  std::string text = replace(kValid, "runs: {r3: +1}", "runs: {r2: -1}");
  text = replace(text, "  r2: [h]\n  r3: [m]\n", "  r2: [h, m]\n");
  expect_error(text, "winches", 14, "singular everywhere");
}

TEST(ModelIo, RoutingWhoseJacobianIsSingularEverywhere) {
  // Row 3 = row 1 + row 2 at every position.
  std::string text = replace(kValid, "r1: [n, k]", "r1: [k, m]");
  text = replace(text, "r2: [h]", "r2: [h, n]");
  text = replace(text, "r3: [m]", "r3: [k, m, h, n]");
  expect_error(text, "runs", 11, "Jacobian is singular everywhere");
}

TEST(ModelIo, RunDrivenByNoWinch) {
  expect_error(replace(kValid, "  r3: [m]\n", "  r3: [m]\n  r4: [m]\n"), "runs.r4", 15,
               "no winch drives this run");
}

TEST(ModelIo, ReferencePositionOutsideTheBox) {
  expect_error(replace(kValid, "[1.6, 1.3, -0.5]", "[1.6, 1.3, -2.0]"), "reference_position", 19,
               "inside the box");
}

TEST(ModelIo, GathersEveryErrorInFileOrder) {
  std::string text = replace(kValid, "mass: 5.0", "mass: -5.0");
  text = replace(text, "d: 2.6", "d: abc");
  text = replace(text, "  m: {anchor: m}", "  m: {anchor: m, extra: 1}");
  const auto errors = errors_of(text);
  ASSERT_EQ(errors.size(), 2U) << "range checks run once the file's types are right";
  EXPECT_EQ(errors[0].path, "frame.d");
  EXPECT_EQ(errors[1].path, "segments.m.extra");
}

TEST(ModelIo, MotorAndGearboxBlocksAreReadAndChecked) {
  const std::string motor =
      "motor: {armature_resistance: 0.6, torque_constant: 0.055, back_emf_constant: 0.055, "
      "rotor_inertia: 1.0e-4, voltage_max: 24}, gearbox: {ratio: 50, efficiency: 0.7}, ";
  const RobotModel model =
      io::parse_model(replace(kValid, "{name: M1, ", "{name: M1, " + motor), "model.yaml");
  ASSERT_TRUE(model.spec().winches[0].motor.has_value());
  EXPECT_EQ(model.spec().winches[0].motor->voltage_max, 24.0);
  EXPECT_EQ(model.spec().winches[0].gearbox->ratio, 50.0);
  expect_error(replace(kValid, "{name: M1, ",
                       "{name: M1, " + replace(motor, "efficiency: 0.7", "efficiency: 1.5")),
               "winches[0].gearbox.efficiency", 16, "must be in (0, 1]");
}

TEST(ModelIo, UnreadableFileAndUnknownBuiltin) {
  try {
    (void)io::load_model_file("/nonexistent/model.yaml");
    FAIL();
  } catch (const io::FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/model.yaml:1:1: (root): cannot open the file"));
  }
  try {
    (void)io::load_model("cpr-z");
    FAIL();
  } catch (const io::FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no built-in model"));
  }
}

TEST(ModelIo, HugeFileIsRefusedBeforeParsing) {
  const std::string text(io::kMaxFileSize + 1, '#');
  expect_error(text, "(root)", 1, "too large");
}

TEST(ModelIo, DeeplyNestedInputDoesNotCrash) {
  const std::string text = "name: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  EXPECT_FALSE(errors_of(text).empty());
}

}  // namespace
}  // namespace cdpr

namespace cdpr {
namespace {

TEST(ModelIo, QuotedNumbersAreStrings) {
  expect_error(replace(kValid, "mass: 5.0", "mass: '5.0'"), "carrier.mass", 5,
               "expected a number, got the string \"5.0\"");
  expect_error(replace(kValid, "runs: {r1: +1}", "runs: {r1: \"+1\"}"), "winches[0].runs.r1", 16,
               "expected an integer");
}

TEST(ModelIo, SecondDocumentIsRefused) {
  expect_error(kValid + std::string("---\nname: other\n"), "(root)", 21, "2 YAML documents");
}

TEST(ModelIo, DuplicateAndEmptyNames) {
  expect_error(replace(kValid, "  n: {anchor: n}", "  n: {anchor: n}\n  k: {anchor: h}"),
               "segments.k", 11, "duplicate name");
  expect_error(replace(kValid, "runs: {r1: +1}", "runs: {r1: +1, r1: -1}"), "winches[0].runs.r1",
               16, "duplicate name");
  expect_error(
      replace(kValid, "  mass: 5.0", "  mass: 5.0\n  attachments: {k: [0, 0, 0], k: [1, 0, 0]}"),
      "carrier.attachments.k", 6, "duplicate name");
  expect_error(replace(kValid, "{name: M1,", "{name: '',"), "winches[0].name", 16,
               "must not be empty");
}

TEST(ModelIo, SegmentNoRunPasses) {
  expect_error(replace(kValid, "  n: {anchor: n}", "  n: {anchor: n}\n  spare: {anchor: m}"),
               "segments.spare", 11, "no rope run passes this segment");
}

TEST(ModelIo, MissingSectionReportedOnce) {
  const auto errors = errors_of(replace(kValid, "frame: {d: 2.6, s: 2.0, v: 1.5}\n", ""));
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_EQ(errors[0].path, "frame");
  EXPECT_THAT(errors[0].message, HasSubstr("missing required key"));
}

TEST(ModelIo, BuiltinNamesMatchTheirNameKey) {
  for (const auto& name : io::builtin_model_names()) {
    EXPECT_EQ(io::load_cable_robot(name).name(), name);
  }
}

TEST(ModelIo, DirectoryIsNotAFile) {
  EXPECT_THROW(
      {
        try {
          (void)io::load_model_file(CDPR_SOURCE_DIR);
        } catch (const io::FileError& e) {
          EXPECT_THAT(e.what(), HasSubstr("is a directory"));
          throw;
        }
      },
      io::FileError);
}

}  // namespace
}  // namespace cdpr
