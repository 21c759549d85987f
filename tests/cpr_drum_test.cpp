// Winches with a CWU drum geometry inside the 3-D CPR (docs/dynamics.md sec. 11): J and J'p'
// against finite differences, FK(IK(p)) = p, a constant-type drum block equals no block, the rope
// paid out equals the integral of R_eff dtheta along a path out and back, the energy balance, the
// cpr-a-two-cylinder scenario and its constant-drum comparison, and bad drum blocks.
#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/cdpr.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/sim/simulator.hpp"
#include "test_support/paper_case.hpp"
#include "test_support/poses.hpp"

namespace cdpr {
namespace {

using ::testing::HasSubstr;

// A built-in model's text with its three `radius: 0.1` replaced by `drum` (a flow mapping). Only
// constant drums on cpr-a (its M1, M2 are capstans); rscpr has three single drives, each of
// which may have any winding.
std::string with_drums(const char* model, const std::string& drum) {
  std::string text(io::builtin_model_text(model));
  const std::string key = "radius: 0.1,";
  const std::string value = "drum: " + drum + ",";
  for (std::size_t at = text.find(key); at != std::string::npos;
       at = text.find(key, at + value.size())) {
    text.replace(at, key.size(), value);
  }
  return text;
}

const char* const kSpiral =
    "{type: spiral, core_radius: 0.06, rope_diameter: 0.004, turns: 30, initial_angle: 75.0, "
    "pulley: {a: 0.5, b: 0.3}}";

class DrumModels : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() == "spiral") {
      model_.emplace(io::parse_model(with_drums("rscpr", kSpiral), "spiral.yaml"));
    } else {
      model_.emplace(io::load_model("cpr-a-two-cylinder"));
    }
    poses_ = test::workspace_poses(*model_, 300, test::test_seed());
    ASSERT_GT(poses_.size(), 250U);
  }
  const RobotModel& model() const { return *model_; }
  std::optional<RobotModel> model_;
  std::vector<Vec3> poses_;
};

TEST_P(DrumModels, HasDrumsAndZeroAnglesAtReference) {
  ASSERT_TRUE(model().drum_count() > 0);
  EXPECT_LT(winch_angles(model(), model().reference_position()).norm(), 1e-12);
}

// dtheta/dp = (1/R_eff) row of C J_l: central differences, relative 1e-6.
TEST_P(DrumModels, JacobianMatchesCentralDifferences) {
  const double h = 1e-6;
  for (const Vec3& p : poses_) {
    const Mat3 J = jacobian(model(), p);
    Mat3 fd;
    for (int c = 0; c < 3; ++c) {
      Vec3 dp = Vec3::Zero();
      dp(c) = h;
      fd.col(c) = (winch_angles(model(), p + dp) - winch_angles(model(), p - dp)) / (2 * h);
    }
    ASSERT_LT((J - fd).cwiseAbs().maxCoeff(), 1e-6 * test::max_abs(J)) << p.transpose();
    // and the drum really changes it: J differs from the tables' constant-radius J somewhere
  }
}

TEST_P(DrumModels, JacobianDiffersFromTheConstantRadiusTables) {
  double worst = 0.0;
  const RobotModel constant = io::constant_drum_model(model());  // the reference radii
  for (const Vec3& p : poses_) {
    const Mat3 diff = jacobian(model(), p) - jacobian(constant, p);
    worst = std::max(worst, diff.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(worst, 1.0);  // [rad/m]: radii 10-20 % off the reference somewhere in the box
}

// theta'' = J p'' + J' p' along p(t) = p + v t: J' p' = d/dt (J p') by central differences.
TEST_P(DrumModels, JacobianDotTimesVelocityMatchesDifferences) {
  const double h = 1e-6;
  int k = 0;
  for (const Vec3& p : poses_) {
    const Vec3 v = Vec3(0.3, -0.2, 0.25) * (1.0 + 0.01 * (k++ % 7));
    const Vec3 jdot = jacobian_dot_times_velocity(model(), p, v);
    const Vec3 fd =
        (jacobian(model(), p + h * v) * v - jacobian(model(), p - h * v) * v) / (2.0 * h);
    const double scale = test::max_abs(jacobian(model(), p)) * v.squaredNorm();
    // a sector boundary within h of p makes the difference quotient straddle a kink of R_eff
    ASSERT_LT((jdot - fd).cwiseAbs().maxCoeff(), 1e-5 * scale + 1e-6 * fd.norm()) << p.transpose();
  }
}

TEST_P(DrumModels, ForwardOfInverseIsIdentity) {
  for (const Vec3& p : poses_) {
    const Vec3 theta = winch_angles(model(), p);
    const FkResult cold = forward_kinematics(model(), theta);
    ASSERT_EQ(cold.status, FkStatus::kConverged) << p.transpose();
    EXPECT_LT((cold.position - p).norm(), 1e-9) << p.transpose();
    EXPECT_LE(cold.residual, 1e-11);
    const FkResult warm = forward_kinematics(model(), theta, p + Vec3(0.01, -0.01, 0.01));
    ASSERT_EQ(warm.status, FkStatus::kConverged);
    EXPECT_LT((warm.position - p).norm(), 1e-9);
  }
}

// Wind and unwind: integrating theta' = J p' along a path from p_ref out to p and back gives the
// IK angles at p (the pay-out is the integral of R_eff dtheta) and returns to zero.
TEST_P(DrumModels, IntegratedRatesMatchTheWoundLengthOutAndBack) {
  const Vec3 p_ref = model().reference_position();
  for (std::size_t k = 0; k < poses_.size(); k += 30) {
    const Vec3 target = poses_[k];
    const Vec3 velocity = target - p_ref;
    // theta' = J p' on leg 0 (p_ref -> target) and leg 1 (back), u in [0, 1] along each
    const auto rate = [&](int leg, double u) {
      const Vec3 p = leg == 0 ? Vec3(p_ref + u * velocity) : Vec3(target - u * velocity);
      return Vec3(jacobian(model(), p) * (leg == 0 ? velocity : Vec3(-velocity)));
    };
    Vec3 theta = Vec3::Zero();
    const int n = 400;  // Simpson per step (the path is given, so this is a quadrature)
    for (int leg = 0; leg < 2; ++leg) {
      for (int i = 0; i < n; ++i) {
        const double h = 1.0 / n;
        const double u0 = i * h;
        theta += h / 6.0 * (rate(leg, u0) + 4.0 * rate(leg, u0 + h / 2) + rate(leg, u0 + h));
      }
      const Vec3 expected = leg == 0 ? winch_angles(model(), target) : Vec3::Zero();
      // Simpson on a piecewise-smooth R_eff (kinks at sector changes): O(h^2) at the kinks
      EXPECT_LT((theta - expected).cwiseAbs().maxCoeff(), 2e-5)
          << "leg " << leg << " to " << target.transpose();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(TwoCylinderAndSpiral, DrumModels,
                         ::testing::Values("two_cylinder", "spiral"));

// A `constant` drum block is the constant drum: everything agrees with `radius:` to 1e-12.
TEST(CprDrums, ConstantBlockEqualsNoBlock) {
  const RobotModel plain = io::load_model("cpr-a");
  const RobotModel block = io::parse_model(
      with_drums("cpr-a", "{type: constant, radius: 0.1, pulley: {a: 0.5, b: 0.3}}"),
      "constant.yaml");
  ASSERT_TRUE(block.drum_count() > 0);
  EXPECT_EQ(block.radii(), plain.radii());
  const DriveTrains drives = test::placeholder_drives();
  for (const Vec3& p : test::workspace_poses(plain, 200, test::test_seed())) {
    const Vec3 v(0.2, -0.3, 0.1);
    const InverseKinematicsWithRates a = inverse_kinematics_with_rates(plain, p, v);
    const InverseKinematicsWithRates b = inverse_kinematics_with_rates(block, p, v);
    ASSERT_LT((a.winch_angles - b.winch_angles).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_LT((a.jacobian - b.jacobian).cwiseAbs().maxCoeff(), 1e-12 * test::max_abs(a.jacobian));
    ASSERT_LT((a.jdot_v - b.jdot_v).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + a.jdot_v.norm()));
    const StaticsResult sa = statics(plain, p);
    const StaticsResult sb = statics(block, p);
    ASSERT_LT((sa.winch_torques - sb.winch_torques).norm(), 1e-12 * sa.winch_torques.norm());
    ASSERT_LT((sa.tensions - sb.tensions).norm(), 1e-12 * sa.tensions.norm());
    const InverseDynamicsResult da =
        inverse_dynamics(plain, drives, MomentMapping::kExact, p, v, Vec3(0.1, 0, 0), Vec3::Zero());
    const InverseDynamicsResult db =
        inverse_dynamics(block, drives, MomentMapping::kExact, p, v, Vec3(0.1, 0, 0), Vec3::Zero());
    ASSERT_LT((da.voltage - db.voltage).norm(), 1e-12 * da.voltage.norm());
  }
}

// The energy balance holds with variable-radius winches (same check as for constant drums).
TEST(CprDrums, EnergyBalanceClosesWithTwoCylinderWinches) {
  const RobotModel model = io::load_model("cpr-a-two-cylinder");
  const DriveTrains drives = test::placeholder_drives(0.7, 2e-3);
  SimulationSettings s = test::paper_settings();
  s.integrator.step = 1e-4;
  const SimulationResult r =
      simulate(model, drives, test::paper_trajectory(), test::paper_disturbance(), s);
  ASSERT_EQ(r.status, SimulationStatus::kCompleted);
  const double scale = r.energy_input + r.energy_dissipated;
  double worst = 0.0;
  for (const auto& sample : r.samples) worst = std::max(worst, std::abs(sample.energy_residual));
  EXPECT_GT(scale, 10.0);
  EXPECT_LT(worst / scale, 1e-6) << "scale " << scale << " J";
}

TEST(CprDrums, TwoCylinderScenarioRunsCleanAndComparesWithConstantDrums) {
  const io::Scenario scenario = io::load_scenario("cpr-a-two-cylinder");
  ASSERT_TRUE(scenario.compare_constant_drums);
  ASSERT_TRUE(scenario.model && scenario.model->drum_count() > 0);
  const SimulationResult r = simulate(*scenario.model, scenario.drives, scenario.trajectory,
                                      scenario.disturbance, scenario.settings);
  ASSERT_EQ(r.status, SimulationStatus::kCompleted);
  // clean of model events; the drive-limit events (the placeholder drives are undersized,
  // docs/validation.md) are left to the limit tests
  for (const Event e : {Event::kSlackRope, Event::kVoltageSaturation, Event::kCurrentSaturation,
                        Event::kLeftWorkspace, Event::kSingularJacobian, Event::kBlowUp}) {
    const int k = std::countr_zero(static_cast<unsigned>(e));
    EXPECT_EQ(r.event_counts[static_cast<std::size_t>(k)], 0) << event_name(k);
  }
  const auto comparison = io::constant_drum_comparison(scenario, r);
  ASSERT_TRUE(comparison.is_object());
  const auto summary = io::summary_json(scenario, r, comparison);
  ASSERT_TRUE(summary.contains("constant_drum_comparison"));
  const auto& c = summary["constant_drum_comparison"];
  EXPECT_EQ(c["constant_status"], "completed");
  for (const char* key : {"drums", "constant"}) {
    EXPECT_GT(c["carrier_error_max_m"][key].get<double>(), 0.0);
    EXPECT_LT(c["carrier_error_max_m"][key].get<double>(), 0.05);
    EXPECT_EQ(c["torque_max_Nm"][key].size(), 3U);
  }
  ASSERT_EQ(c["motor_angle_difference_max_rad"].size(), 3U);
  const auto& diff = c["motor_angle_difference_max_rad"];
  // Only M3 has a drum: it winds up to 2.9 rad from mid con, 1.3 rad of it into smvar where R
  // rises by up to 1.1 mm, so it needs a few mrad less (5.8e-3 rad); the capstans M1, M2 keep
  // 0.1 m and differ only through the carrier's slightly different path (~1e-6 rad).
  EXPECT_GT(diff[2].get<double>(), 3e-3);
  EXPECT_LT(diff[2].get<double>(), 1e-2);
  EXPECT_LT(diff[0].get<double>(), 1e-4);
  EXPECT_LT(diff[1].get<double>(), 1e-4);
  // the constant-drum twin has the reference radii and no drums
  const RobotModel twin = io::constant_drum_model(*scenario.model);
  EXPECT_FALSE(twin.drum_count() > 0);
  EXPECT_EQ(twin.radii(), scenario.model->radii());
  EXPECT_TRUE(io::constant_drum_comparison(io::load_scenario("cpr-a"), r).is_null());
}

// Expects a FileError with a diagnostic at this key path, on this line, saying `message`.
void expect_model_error(const std::string& text, const std::string& path, int line,
                        const std::string& message) {
  try {
    (void)io::parse_model(text, "bad.yaml");
    ADD_FAILURE() << "accepted: " << path;
  } catch (const io::FileError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    const auto& all = e.diagnostics();
    const auto found = std::find_if(all.begin(), all.end(),
                                    [&](const io::Diagnostic& x) { return x.path == path; });
    ASSERT_NE(found, all.end()) << "no diagnostic at " << path << ": " << e.what();
    const auto& d = *found;
    EXPECT_EQ(d.file, "bad.yaml");
    EXPECT_EQ(d.path, path) << d.str();
    EXPECT_EQ(d.line, line) << d.str();
    EXPECT_THAT(d.message, HasSubstr(message)) << d.str();
  }
}

int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

TEST(CprDrums, BadDrumBlocksAreRejectedAtTheirKeys) {
  const std::string base(io::builtin_model_text("cpr-a-two-cylinder"));
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = base;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return text;
  };
  {
    const std::string t = replaced("type: two_cylinder", "type: oval");
    expect_model_error(t, "winches[2].drum.type", line_of(t, "type: oval"),
                       "unknown winch type 'oval'");
  }
  {
    const std::string t = replaced("layers: 12                # [A]", "layer: 12");
    expect_model_error(t, "winches[2].drum.layer", line_of(t, "layer: 12"), "unknown key");
  }
  {
    const std::string t = replaced("large_radius: 0.079", "large_radius: 0.070");
    expect_model_error(t, "winches[2].drum.large_radius", line_of(t, "large_radius: 0.070"),
                       "must be > R_i0");
  }
  {
    const std::string t = replaced("rope_diameter: 0.003", "rope_diameter: -0.003");
    expect_model_error(t, "winches[2].drum.rope_diameter", line_of(t, "rope_diameter: -0.003"),
                       "must be > 0");
  }
  {  // d != 2 eps: refused by the geometry, reported at the block
    const std::string t = replaced("rope_diameter: 0.003", "rope_diameter: 0.004");
    expect_model_error(t, "winches[2].drum", line_of(t, "drum:\n"), "rope_diameter");
  }
  {  // the pulley inside the winding
    const std::string t =
        replaced("pulley: {a: 0.5, b: 0.3}  # [m] [A]", "pulley: {a: 0.05, b: 0.03}");
    expect_model_error(t, "winches[2].drum", line_of(t, "drum:\n"), "pulley");
  }
  {
    const std::string t = replaced("    drive: double\n    runs: {rope1_in",
                                   "    drive: double\n    radius: 0.1\n    runs: {rope1_in");
    expect_model_error(t, "winches[2].radius", line_of(t, "radius: 0.1\n"), "not both");
  }
  {  // the reference state must be inside the winding
    const std::string t = replaced("initial_layer: 7          #", "initial_layer: 12         #");
    expect_model_error(t, "winches[2].drum", line_of(t, "drum:\n"), "initial_layer");
  }
  {  // a capstan (differential drive) on a variable-radius drum: it cannot climb layers
    const std::string t = replaced(
        "{name: M1, drive: differential, radius: 0.1,",
        "{name: M1, drive: differential, drum: {type: spiral, core_radius: 0.09, rope_diameter: "
        "0.004, turns: 9, initial_angle: 20.0, pulley: {a: 0.5, b: 0.3}},");
    expect_model_error(t, "winches[0].drum", line_of(t, "{name: M1"),
                       "a differential (capstan) drive cannot wind on a variable-radius drum");
  }
  {  // ... while a constant drum block on it is a constant drum
    const std::string t = replaced("{name: M1, drive: differential, radius: 0.1,",
                                   "{name: M1, drive: differential, drum: {type: constant, "
                                   "radius: 0.1, pulley: {a: 0.5, b: 0.3}},");
    EXPECT_NO_THROW((void)io::parse_model(t, "ok.yaml"));
  }
}

TEST(CprDrums, CompareConstantDrumsNeedsDrums) {
  const std::string paper = std::string(CDPR_SOURCE_DIR) + "/scenarios/cpr-a.yaml";
  const std::string body = io::read_text_file(paper) + "compare_constant_drums: true\n";
  try {
    (void)io::parse_scenario(body, "s.yaml", "");
    ADD_FAILURE() << "accepted";
  } catch (const io::FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("compare_constant_drums: the model 'cpr-a' has only constant"));
    EXPECT_EQ(e.diagnostics().front().line, line_of(body, "compare_constant_drums"));
  }
}

// Outside a drum's winding range: IK throws a clear error, FK reports unreachable.
TEST(CprDrums, BeyondTheDrumRangeIsAnErrorNotNaN) {
  const RobotModel model = io::parse_model(
      with_drums("rscpr",
                 "{type: spiral, core_radius: 0.09, rope_diameter: 0.004, turns: 3, "
                 "initial_angle: 6.0, pulley: {a: 0.5, b: 0.3}}"),
      "short.yaml");
  try {
    (void)inverse_kinematics(model, Vec3(0.3, 0.3, -1.4));
    ADD_FAILURE() << "accepted a pose beyond the drum";
  } catch (const InvalidArgument& e) {
    EXPECT_THAT(e.what(), HasSubstr("beyond what the spiral holds"));
  }
  const FkResult fk = forward_kinematics(model, Vec3(-40.0, 0.0, 0.0));
  EXPECT_EQ(fk.status, FkStatus::kUnreachable);
}

// A run whose motion needs more rope than a drum holds stops with kOutOfRope and keeps the run
// up to there (never an exception out of simulate, never NaN samples).
TEST(CprDrums, RunningOutOfRopeStopsTheRun) {
  // the paper trajectory pays winch 1 out by about 1 m: a 3-turn spiral of ~0.1 m holds less
  const RobotModel model = io::parse_model(
      with_drums("rscpr",
                 "{type: spiral, core_radius: 0.09, rope_diameter: 0.004, turns: 3, "
                 "initial_angle: 9.0, pulley: {a: 0.5, b: 0.3}}"),
      "short.yaml");
  const SimulationResult r =
      simulate(model, test::placeholder_drives(0.7, 0.0), test::paper_trajectory(),
               test::paper_disturbance(), test::paper_settings());
  ASSERT_EQ(r.status, SimulationStatus::kOutOfRope);
  EXPECT_THAT(r.stop_reason, HasSubstr("beyond what the spiral holds"));
  EXPECT_GT(r.stop_time, 0.0);
  EXPECT_LT(r.stop_time, 3.5);
  ASSERT_GT(r.samples.size(), 2U);
  EXPECT_LE(r.samples.back().t, r.stop_time + 1e-12);
  for (const auto& sample : r.samples) {
    ASSERT_TRUE(sample.position.allFinite() && sample.angles.allFinite()) << sample.t;
  }
  EXPECT_STREQ(to_string(r.status), "out_of_rope");
}

}  // namespace
}  // namespace cdpr
