// The general cable robot (issue 11): the 6-DOF built-ins load with their geometry, every seed
// model gives the same cables as RobotModel's lines, the gravity wrench, the 3-DOF core refusing
// rigid bodies with one message, and every class of bad rigid-body model rejected at its key.
#include "cdpr/model/cable_robot.hpp"

#include <algorithm>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/io/model_io.hpp"
#include "test_support/builtin_models.hpp"
#include "test_support/diagnostics.hpp"

namespace cdpr {
namespace {

using ::testing::HasSubstr;

// An IPAnema-type cube: 4 top and 4 bottom corner anchors of a 4 x 3 x 2 m frame, a small
// platform; the tests below break one thing at a time.
constexpr const char* kCube = R"(schema_version: 1
name: cube
frame:
  d: 4.0
  s: 3.0
  v: 2.0
  anchors:
    a1: [0.0, 3.0, 0.0]
    a2: [4.0, 3.0, 0.0]
    a3: [4.0, 0.0, 0.0]
    a4: [0.0, 0.0, 0.0]
    a5: [0.0, 3.0, -2.0]
    a6: [4.0, 3.0, -2.0]
    a7: [4.0, 0.0, -2.0]
    a8: [0.0, 0.0, -2.0]
carrier:
  mass: 25.0
  center_of_mass: [0.0, 0.0, 0.01]
  inertia: {xx: 0.1, yy: 0.1, zz: 0.15}
  attachments:
    c1: [-0.06, 0.06, -0.03]
    c2: [0.06, 0.06, -0.03]
    c3: [0.06, -0.06, -0.03]
    c4: [-0.06, -0.06, -0.03]
    c5: [-0.06, 0.06, 0.03]
    c6: [0.06, 0.06, 0.03]
    c7: [0.06, -0.06, 0.03]
    c8: [-0.06, -0.06, 0.03]
segments: {c1: {anchor: a1}, c2: {anchor: a2}, c3: {anchor: a3}, c4: {anchor: a4},
           c5: {anchor: a5}, c6: {anchor: a6}, c7: {anchor: a7}, c8: {anchor: a8}}
runs: {r1: [c1], r2: [c2], r3: [c3], r4: [c4], r5: [c5], r6: [c6], r7: [c7], r8: [c8]}
winches:
  - {name: W1, drive: single, radius: 0.05, runs: {r1: +1}}
  - {name: W2, drive: single, radius: 0.05, runs: {r2: +1}}
  - {name: W3, drive: single, radius: 0.05, runs: {r3: +1}}
  - {name: W4, drive: single, radius: 0.05, runs: {r4: +1}}
  - {name: W5, drive: single, radius: 0.05, runs: {r5: +1}}
  - {name: W6, drive: single, radius: 0.05, runs: {r6: +1}}
  - {name: W7, drive: single, radius: 0.05, runs: {r7: +1}}
  - {name: W8, drive: single, radius: 0.05, runs: {r8: +1}}
reference_position: [2.0, 1.5, -1.0]
reference_orientation: [0.1, -0.2, 0.3]
min_tension: 10.0
max_tension: 720.0
)";

// A point mass with 3 single drums (RSCPR-type).
constexpr const char* kPointMass = R"(schema_version: 1
name: point
frame: {d: 2.6, s: 2.0, v: 1.5}
carrier:
  mass: 5.0
segments: {k: {anchor: k}, h: {anchor: h}, m: {anchor: m}, n: {anchor: n}}
runs: {r1: [n, k], r2: [h], r3: [m]}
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

// 1-based line of the first occurrence of needle.
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

std::vector<io::Diagnostic> errors_of(const std::string& text) {
  try {
    (void)io::parse_cable_robot(text, "robot.yaml");
  } catch (const io::FileError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "model was accepted:\n" << text;
  return {};
}

void expect_error(const std::string& text, const std::string& path, int line,
                  const std::string& message) {
  (void)test::expect_diagnostic(errors_of(text), "robot.yaml", path, line, message);
}

TEST(CableRobot, CubeFixtureIsValid) {
  const CableRobot robot = io::parse_cable_robot(kCube, "robot.yaml");
  EXPECT_EQ(robot.dof(), 6);
  EXPECT_EQ(robot.num_cables(), 8);
  EXPECT_EQ(robot.num_winches(), 8);
  const Mat3 R = robot.reference_pose().rotation();
  // roll-pitch-yaw about fixed axes: R = Rz(0.3) Ry(-0.2) Rx(0.1)
  const Mat3 expected =
      (Eigen::AngleAxisd(0.3, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.2, Vec3::UnitY()) *
       Eigen::AngleAxisd(0.1, Vec3::UnitX()))
          .toRotationMatrix();
  EXPECT_LT((R - expected).norm(), 1e-15);
}

TEST(CableRobot, BuiltinRigidBodiesHaveSixDofAndEightCables) {
  for (const std::string name : {"ipanema1", "cogiro"}) {
    SCOPED_TRACE(name);
    const CableRobot robot = io::load_cable_robot(name);
    EXPECT_TRUE(robot.is_rigid_body());
    EXPECT_EQ(robot.dof(), 6);
    EXPECT_EQ(robot.num_cables(), 8);
    EXPECT_EQ(robot.num_runs(), 8);
    EXPECT_EQ(robot.num_winches(), 8);
    // one run of one cable per winch: B and S are identities
    EXPECT_EQ(robot.run_cables(), RunCableMatrix::Identity(8, 8));
    EXPECT_EQ(robot.winch_runs(), RunWinchMatrix::Identity(8, 8));
    EXPECT_GT(robot.min_tension(), 0.0);
    EXPECT_GT(robot.max_tension(), robot.min_tension());
    // the inertia tensor is symmetric positive definite
    const Mat3& I = robot.inertia();
    EXPECT_EQ(I, I.transpose());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues().minCoeff(), 0.0);
    // every attachment point inside the box at the reference pose
    const Pose& pose = robot.reference_pose();
    for (int l = 0; l < robot.num_cables(); ++l) {
      const Vec3 p = pose.position + pose.rotation() * robot.cables().attachments.col(l);
      EXPECT_GE(p.x(), 0.0);
      EXPECT_LE(p.x(), robot.box().d);
      EXPECT_GE(p.y(), 0.0);
      EXPECT_LE(p.y(), robot.box().s);
      EXPECT_GE(p.z(), -robot.box().v);
      EXPECT_LE(p.z(), 0.0);
    }
  }
  const CableRobot ipanema = io::load_cable_robot("ipanema1");
  EXPECT_DOUBLE_EQ(ipanema.mass(), 25.0);
  EXPECT_DOUBLE_EQ(ipanema.max_tension(), 720.0);
  // fully constrained: four anchors at the top (z = 0), four at the floor (z = -v)
  EXPECT_EQ((ipanema.cables().anchors.row(2).array() == 0.0).count(), 4);
  EXPECT_EQ((ipanema.cables().anchors.row(2).array() == -ipanema.box().v).count(), 4);
  const CableRobot cogiro = io::load_cable_robot("cogiro");
  EXPECT_DOUBLE_EQ(cogiro.mass(), 91.058);
  EXPECT_DOUBLE_EQ(cogiro.min_tension(), 100.0);
  // suspended: every anchor above every attachment point at the reference pose
  EXPECT_LT(cogiro.reference_pose().position.z() + 1.0, cogiro.cables().anchors.row(2).minCoeff());
}

TEST(CableRobot, EverySeedModelHasThreeDofAndTheLinesOfRobotModel) {
  for (const auto& name : test::point_mass_builtin_names()) {
    SCOPED_TRACE(name);
    const RobotModel model = io::load_model(name);
    const CableRobot robot = io::load_cable_robot(name);
    EXPECT_EQ(robot.dof(), 3);
    EXPECT_FALSE(robot.is_rigid_body());
    ASSERT_EQ(robot.num_cables(), model.num_lines());
    for (int l = 0; l < model.num_lines(); ++l) {
      EXPECT_EQ(robot.cable_name(l), model.line_name(l));
      // RobotModel's line point is the anchor minus the attachment offset
      EXPECT_EQ(Vec3(robot.cables().anchors.col(l) - robot.cables().attachments.col(l)),
                Vec3(model.line_points().col(l)));
    }
    for (int s = 0; s < model.num_segments(); ++s) {
      EXPECT_EQ(robot.cable_of_segment(s), model.line_of_segment(s));
    }
    EXPECT_EQ(Eigen::MatrixXd(robot.run_cables()), Eigen::MatrixXd(model.run_lines()));
    ASSERT_EQ(robot.num_winches(), 3);
    EXPECT_EQ(Vec3(robot.winch_radii()), model.radii());
    EXPECT_EQ(robot.reference_pose().position, model.reference_position());
    EXPECT_TRUE(robot.reference_pose().orientation.isApprox(Quat::Identity()));
    EXPECT_EQ(robot.mass(), model.mass());
    EXPECT_EQ(robot.min_tension(), model.spec().min_tension);
    EXPECT_EQ(robot.max_tension(), model.spec().max_tension);
    // S: each winch's runs with their signs
    for (int i = 0; i < 3; ++i) {
      for (const auto& drive : model.spec().winches[static_cast<std::size_t>(i)].runs) {
        EXPECT_EQ(robot.winch_runs()(drive.run, i), drive.sign);
      }
    }
  }
}

TEST(CableRobot, EveryBuiltinRoundTripsThroughYamlAndJson) {
  for (const auto& name : io::builtin_model_names()) {
    SCOPED_TRACE(name);
    const CableRobot robot = io::load_cable_robot(name);
    for (const std::string& text : {io::model_to_yaml(robot), io::model_to_json(robot).dump(2)}) {
      const CableRobot again = io::parse_cable_robot(text, name + "-resolved");
      EXPECT_EQ(io::model_to_json(again), io::model_to_json(robot));
      EXPECT_EQ(again.cables().anchors, robot.cables().anchors);
      EXPECT_EQ(again.cables().attachments, robot.cables().attachments);
      EXPECT_EQ(again.inertia(), robot.inertia());
    }
  }
}

TEST(CableRobot, ShowPrintsBodyDofAndCables) {
  const std::string text = io::model_to_yaml(io::load_cable_robot("cogiro"));
  EXPECT_THAT(text, HasSubstr("# carrier: rigid body, 6 DOF, mass 91.058 kg; 8 cables"));
  EXPECT_THAT(text, HasSubstr("#   c1: a1 (0.3725, 0.1139, -0.1089) -> (0.5032, -0.4928, 0.0000)"));
  EXPECT_THAT(text, HasSubstr("  inertia:\n    xx: 36.598"));
}

// w = [m g_vec; (R c) x m g_vec], g_vec = (0, 0, -g): written out component by component.
TEST(CableRobot, GravityWrenchIsTheWeightAtTheRotatedCentreOfMass) {
  const CableRobot robot = io::load_cable_robot("cogiro");
  Pose pose;
  pose.position = Vec3(7.0, 5.0, -3.0);
  pose.orientation = Quat(Eigen::AngleAxisd(0.4, Vec3(1.0, 2.0, 3.0).normalized()));
  const Vec6 w = robot.gravity_wrench(pose);
  const double mg = 91.058 * 9.81;
  EXPECT_NEAR(w(0), 0.0, 0.0);
  EXPECT_NEAR(w(1), 0.0, 0.0);
  EXPECT_NEAR(w(2), -mg, 1e-12 * mg);
  const Vec3 c = pose.rotation() * Vec3(-0.034, -0.013, 0.264);
  // (c x f) with f = (0, 0, -mg): (c_y (-mg), -c_x (-mg), 0)
  EXPECT_NEAR(w(3), -c.y() * mg, 1e-12 * mg);
  EXPECT_NEAR(w(4), c.x() * mg, 1e-12 * mg);
  EXPECT_NEAR(w(5), 0.0, 1e-12 * mg);
  // independent of the position; a point mass has no moment
  pose.position.setZero();
  EXPECT_EQ(robot.gravity_wrench(pose), w);
  const CableRobot point = io::load_cable_robot("rscpr");
  const Vec6 wp = point.gravity_wrench(pose);
  EXPECT_EQ(wp.tail<3>(), Vec3::Zero());
  EXPECT_DOUBLE_EQ(wp(2), -20.0 * 9.81);
}

TEST(CableRobot, RobotModelRefusesARigidBodyWithOneMessage) {
  try {
    (void)io::load_model("ipanema1");
    FAIL() << "ipanema1 was accepted by RobotModel";
  } catch (const io::FileError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1U) << e.what();
    const auto& d = e.diagnostics()[0];
    EXPECT_EQ(d.path, "carrier.inertia");
    EXPECT_THAT(d.message,
                HasSubstr("model 'ipanema1' is a 6-DOF rigid-body robot with 8 winches; the "
                          "3-DOF core (the seed's dynamics, compare, report) takes point-mass "
                          "carriers with 3 winches"));
  }
  ModelSpec spec = io::load_cable_robot("cogiro").spec();
  EXPECT_THROW((void)RobotModel(spec), ModelError);
  ASSERT_TRUE(RobotModel::unsupported_reason(spec));
  EXPECT_FALSE(RobotModel::unsupported_reason(io::load_model("rscpr").spec()));
}

TEST(CableRobot, RobotModelRefusesAPointMassWithoutThreeWinches) {
  // four single drums, one a rope: a valid 3-DOF CableRobot, not a RobotModel
  const std::string text = replace(replace(kPointMass, "runs: {r1: [n, k], r2: [h], r3: [m]}",
                                           "runs: {r1: [n], r2: [h], r3: [m], r4: [k]}"),
                                   "reference_position",
                                   "  - {name: M4, drive: single, radius: 0.1, runs: {r4: +1}}\n"
                                   "reference_position");
  const CableRobot robot = io::parse_cable_robot(text, "robot.yaml");
  EXPECT_EQ(robot.dof(), 3);
  EXPECT_EQ(robot.num_winches(), 4);
  try {
    (void)io::parse_model(text, "robot.yaml");
    FAIL();
  } catch (const io::FileError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1U) << e.what();
    EXPECT_EQ(e.diagnostics()[0].path, "winches");
    EXPECT_THAT(e.diagnostics()[0].message,
                HasSubstr("is a 3-DOF point-mass robot with 4 winches"));
  }
}

TEST(CableRobot, AnchorsBelowARigidBodyAreAllowed) {
  // the cube's bottom anchors are 1 m below the carrier: no "below the lowest anchor" rule
  EXPECT_NO_THROW((void)io::parse_cable_robot(kCube, "robot.yaml"));
  // a point mass above its lowest anchor is still refused
  const std::string text = replace(kPointMass, "frame: {d: 2.6, s: 2.0, v: 1.5}",
                                   "frame: {d: 2.6, s: 2.0, v: 1.5, anchors: {k: [0, 0, 0], "
                                   "h: [2.6, 0, 0], m: [2.6, 2, 0], n: [0, 2, -1.0]}}");
  expect_error(text, "reference_position", line_of(text, "reference_position"),
               "strictly below the lowest anchor");
}

TEST(CableRobot, InertiaNotPositiveDefinite) {
  const std::string text = replace(kCube, "inertia: {xx: 0.1, yy: 0.1, zz: 0.15}",
                                   "inertia: {xx: 0.1, yy: -0.1, zz: 0.15}");
  expect_error(text, "carrier.inertia", line_of(text, "inertia:"), "is not positive definite");
  // products large enough to make it indefinite
  const std::string products = replace(kCube, "inertia: {xx: 0.1, yy: 0.1, zz: 0.15}",
                                       "inertia: {xx: 0.1, yy: 0.1, zz: 0.15, xy: 0.2}");
  expect_error(products, "carrier.inertia", line_of(products, "inertia:"),
               "is not positive definite");
}

TEST(CableRobot, InertiaNotFinite) {
  const std::string text = replace(kCube, "inertia: {xx: 0.1, yy: 0.1, zz: 0.15}",
                                   "inertia: {xx: .nan, yy: 0.1, zz: 0.15}");
  expect_error(text, "carrier.inertia.xx", line_of(text, "inertia:"), "finite");
}

TEST(CableRobot, InertiaViolatingTheTriangleInequality) {
  const std::string text = replace(kCube, "inertia: {xx: 0.1, yy: 0.1, zz: 0.15}",
                                   "inertia: {xx: 0.1, yy: 0.1, zz: 0.25}");
  expect_error(text, "carrier.inertia", line_of(text, "inertia:"),
               "physically impossible: the principal moments 0.1, 0.1, 0.25 kg m^2 violate the "
               "triangle inequality");
  // on the boundary (a flat plate: I_z = I_x + I_y) it is accepted
  EXPECT_NO_THROW(
      (void)io::parse_cable_robot(replace(kCube, "inertia: {xx: 0.1, yy: 0.1, zz: 0.15}",
                                          "inertia: {xx: 0.1, yy: 0.1, zz: 0.2}"),
                                  "robot.yaml"));
}

TEST(CableRobot, InertiaNeedsItsMoments) {
  const std::string text =
      replace(kCube, "inertia: {xx: 0.1, yy: 0.1, zz: 0.15}", "inertia: {xx: 0.1, yy: 0.1}");
  expect_error(text, "carrier.inertia.zz", line_of(text, "inertia:"), "missing required key");
}

TEST(CableRobot, CoincidentAttachmentPoints) {
  const std::string text = replace(kCube, "c5: [-0.06, 0.06, 0.03]", "c5: [-0.06, 0.06, -0.03]");
  expect_error(text, "carrier.attachments.c5", line_of(text, "c5: [-0.06"),
               "coincides with the attachment point of segment 'c1'");
}

TEST(CableRobot, CollinearAttachmentPoints) {
  std::string text = kCube;
  for (int j = 1; j <= 8; ++j) {
    const std::string key = "c" + std::to_string(j) + ": [";
    const auto at = text.find(key);
    const auto end = text.find(']', at);
    text.replace(at, end - at + 1, key + std::to_string(0.01 * j) + ", 0.0, 0.0]");
  }
  expect_error(text, "carrier.attachments", line_of(text, "attachments:"),
               "all 8 attachment points lie on one line");
}

TEST(CableRobot, ReferencePoseOutsideTheBox) {
  // A inside, but the platform sticks out of the wall x = 0
  const std::string text = replace(kCube, "reference_position: [2.0, 1.5, -1.0]",
                                   "reference_position: [0.05, 1.5, -1.0]");
  expect_error(text, "reference_position", line_of(text, "reference_position"),
               "outside the box [0,d] x [0,s] x [-v,0]");
}

TEST(CableRobot, CenterOfMassWithoutInertia) {
  const std::string text =
      replace(kPointMass, "  mass: 5.0\n", "  mass: 5.0\n  center_of_mass: [0.1, 0.0, 0.0]\n");
  expect_error(text, "carrier.center_of_mass", line_of(text, "center_of_mass"),
               "needs carrier.inertia");
  // zero is the point mass's own centre: accepted
  EXPECT_NO_THROW((void)io::parse_cable_robot(
      replace(kPointMass, "  mass: 5.0\n", "  mass: 5.0\n  center_of_mass: [0, 0, 0]\n"),
      "robot.yaml"));
}

TEST(CableRobot, OrientationWithoutInertia) {
  const std::string text = std::string(kPointMass) + "reference_orientation: [0.0, 0.0, 0.5]\n";
  expect_error(text, "reference_orientation", line_of(text, "reference_orientation"),
               "needs carrier.inertia");
}

TEST(CableRobot, StructureMatrixRankDeficientAtTheReferencePose) {
  // upper cables on the top face, lower ones on the bottom face: at the centre the pairs leave
  // the rotation about y free (rank 5); crossed, as in kCube, they hold it
  std::string text = replace(kCube, "reference_orientation: [0.1, -0.2, 0.3]\n", "");
  for (int j = 1; j <= 8; ++j) {
    const std::string key = "c" + std::to_string(j) + ": [";
    const auto at = text.find(key);
    const auto comma = text.rfind(',', text.find(']', at));
    text.replace(comma, text.find(']', at) - comma, j <= 4 ? ", 0.03" : ", -0.03");
  }
  expect_error(text, "reference_position", line_of(text, "reference_position"),
               "structure matrix has rank 5 < 6");
}

TEST(CableRobot, MoreCablesThanKMaxCables) {
  std::string text = kCube;
  std::string segments, runs, winches;
  for (int j = 9; j <= kMaxCables + 1; ++j) {
    const std::string c = "c" + std::to_string(j), r = "r" + std::to_string(j);
    segments += ", " + c + ": {anchor: a1}";
    runs += ", " + r + ": [" + c + "]";
    winches += "  - {name: W" + std::to_string(j) + ", drive: single, radius: 0.05, runs: {" + r +
               ": +1}}\n";
  }
  text = replace(text, "c8: {anchor: a8}}", "c8: {anchor: a8}" + segments + "}");
  text = replace(text, "r8: [c8]}", "r8: [c8]" + runs + "}");
  text = replace(text, "reference_position", winches + "reference_position");
  expect_error(text, "segments", line_of(text, "segments:"),
               "at most 16 segments (cables, kMaxCables) are supported, got 17");
}

TEST(CableRobot, WinchCountTheModelCannotUse) {
  // a point mass with 2 winches cannot control 3 DOF
  const std::string text = replace(
      replace(kPointMass, "runs: {r1: [n, k], r2: [h], r3: [m]}", "runs: {r1: [n, k], r2: [h, m]}"),
      "  - {name: M3, drive: single, radius: 0.1, runs: {r3: +1}}\n", "");
  expect_error(text, "winches", line_of(text, "winches:"),
               "a 3-DOF point mass needs at least 3 winches to control its pose, got 2");
  // a rigid body with 6 cables on 8 winches: runs r7, r8 repeat cables, so the routing over-
  // constrains it; with 5 winches on 5 runs it cannot control 6 DOF
  std::string five = kCube;
  for (int j = 6; j <= 8; ++j) {
    const std::string n = std::to_string(j);
    five = replace(five, ", c" + n + ": {anchor: a" + n + "}", "");
    five = replace(five, ", r" + n + ": [c" + n + "]", "");
    five = replace(
        five, "  - {name: W" + n + ", drive: single, radius: 0.05, runs: {r" + n + ": +1}}\n", "");
    five = replace(five, "    c" + n + ": [", "    x" + n + ": [");
  }
  five = replace(five, "    x6: [0.06, 0.06, 0.03]\n", "");
  five = replace(five, "    x7: [0.06, -0.06, 0.03]\n", "");
  five = replace(five, "    x8: [-0.06, -0.06, 0.03]\n", "");
  expect_error(five, "segments", line_of(five, "segments:"), "needs at least 6 cables");
  expect_error(five, "winches", line_of(five, "winches:"),
               "a 6-DOF rigid body needs at least 6 winches to control its pose, got 5");
}

// A hanging carrier (issue 11, the greenhouse case): an RSCPR-type robot whose rigid carrier has
// every rope at A and its centre of mass below and beside A.
constexpr const char* kHanging = R"(schema_version: 1
name: hanging
frame: {d: 2.6, s: 2.0, v: 1.5}
carrier:
  mass: 20.0
  center_of_mass: [0.06, 0.0, -0.25]
  inertia: {xx: 0.25, yy: 0.37, zz: 0.42}
  attachments:
    k: [0.0, 0.0, 0.0]
    h: [0.0, 0.0, 0.0]
    m: [0.0, 0.0, 0.0]
    n: [0.0, 0.0, 0.0]
segments: {k: {anchor: k}, h: {anchor: h}, m: {anchor: m}, n: {anchor: n}}
runs: {r1: [n, k], r2: [h], r3: [m]}
winches:
  - {name: M1, drive: single, radius: 0.1, runs: {r1: +1}}
  - {name: M2, drive: single, radius: 0.1, runs: {r2: +1}}
  - {name: M3, drive: single, radius: 0.1, runs: {r3: +1}}
reference_position: [1.6, 1.3, -0.5]
)";

TEST(CableRobot, HangingCarrierIsAccepted) {
  // every cable at one point: 3 DOF held by the cables (rank 3), the tilt left to gravity
  const CableRobot robot = io::parse_cable_robot(kHanging, "robot.yaml");
  EXPECT_TRUE(robot.is_rigid_body());
  EXPECT_EQ(robot.dof(), 6);
  EXPECT_EQ(robot.num_cables(), 4);
  EXPECT_EQ(robot.num_winches(), 3);
  EXPECT_EQ(robot.cables().attachments, CablePoints::Zero(3, 4));
  // the common point need not be A
  EXPECT_NO_THROW((void)io::parse_cable_robot(
      replace(replace(replace(replace(kHanging, "k: [0.0, 0.0, 0.0]", "k: [0.0, 0.0, 0.05]"),
                              "h: [0.0, 0.0, 0.0]", "h: [0.0, 0.0, 0.05]"),
                      "m: [0.0, 0.0, 0.0]", "m: [0.0, 0.0, 0.05]"),
              "n: [0.0, 0.0, 0.0]", "n: [0.0, 0.0, 0.05]"),
      "robot.yaml"));
  // the built-in greenhouse carrier: cpr-a's routing, a 20 kg body hanging from A
  const CableRobot greenhouse = io::load_cable_robot("greenhouse");
  EXPECT_EQ(greenhouse.num_cables(), 4);
  EXPECT_EQ(greenhouse.num_runs(), 4);
  EXPECT_EQ(greenhouse.num_winches(), 3);
  EXPECT_EQ(greenhouse.cables().attachments, CablePoints::Zero(3, 4));
  EXPECT_EQ(greenhouse.run_cables(), io::load_cable_robot("cpr-a").run_cables());
  EXPECT_EQ(greenhouse.cables().anchors, io::load_cable_robot("cpr-a").cables().anchors);
  // its reference orientation is the rest pose: the centre of mass straight below A
  const Vec3 c_W = greenhouse.reference_pose().rotation() * greenhouse.center_of_mass();
  EXPECT_LT(std::hypot(c_W.x(), c_W.y()), 1e-10);
  EXPECT_LT(c_W.z(), 0.0);
}

TEST(CableRobot, HangingCarrierWithItsCentreOfMassOnThePointIsRefused) {
  // nothing exerts a moment about the point: the orientation is undetermined
  const std::string text =
      replace(kHanging, "center_of_mass: [0.06, 0.0, -0.25]", "center_of_mass: [0.0, 0.0, 0.0]");
  expect_error(text, "carrier.center_of_mass", line_of(text, "center_of_mass"),
               "the centre of mass lies on it: neither the cables nor gravity exert a moment "
               "about it, so the carrier's orientation is undetermined");
  expect_error(text, "carrier.center_of_mass", line_of(text, "center_of_mass"),
               "make the carrier a point mass");
  // no key: the default centre (A) is refused at the carrier
  const std::string absent = replace(kHanging, "  center_of_mass: [0.06, 0.0, -0.25]\n", "");
  expect_error(absent, "carrier.center_of_mass", line_of(absent, "carrier:"),
               "orientation is undetermined");
}

TEST(CableRobot, PartlyCoincidentAttachmentsAreStillRefused) {
  // three ropes at A, one elsewhere: not a hanging carrier, the coincidence check applies
  const std::string text = replace(kHanging, "n: [0.0, 0.0, 0.0]", "n: [0.05, 0.0, 0.0]");
  expect_error(text, "carrier.attachments.h", line_of(text, "h: [0.0"),
               "coincides with the attachment point of segment 'k'");
}

TEST(CableRobot, TooManyWinches) {
  std::string text = kCube;
  std::string winches;
  for (int j = 9; j <= kMaxWinches + 1; ++j) {
    winches +=
        "  - {name: W" + std::to_string(j) + ", drive: single, radius: 0.05, runs: {r1: +1}}\n";
  }
  text = replace(text, "reference_position", winches + "reference_position");
  expect_error(text, "winches", line_of(text, "winches:"), "a model has 1 to 16 winches, got 17");
}

}  // namespace
}  // namespace cdpr
