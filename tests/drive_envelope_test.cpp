// The actuator criterion of the feasible workspace (drive_envelope.hpp, issue 12): each limit
// named where its rating is exceeded, the grid directions, nesting in the static criterion,
// identical points for any thread count, and the invariant that ties it to simulate(): a point it
// accepts is held by a closed-loop run without a limit event or a continuous rating exceeded,
// and a point it rejects for a named limit shows that limit when simulated.
#include "cdpr/dynamics/drive_envelope.hpp"

#include <bit>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cdpr/cdpr.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/statics/wrench_workspace.hpp"
#include "test_support/workspace_fixture.hpp"

namespace cdpr {
namespace {

// A ratio at the edge between accepted and rejected is decided by rounding and by the PD droop
// of the simulated hold (the carrier rests a few mm from the grid point); the invariant is
// asserted with this margin on both sides.
constexpr double kRatioMargin = 0.1;
// Held this long [s]: the equilibrium start holds still from t0, so a few control periods suffice.
constexpr double kHoldTime = 0.2;

DriveTrain rated_drive() {
  DriveTrain d;
  d.resistance = 0.5;
  d.torque_constant = 2.0;
  d.back_emf = 2.0;
  d.voltage_max = 24.0;
  d.limits.motor_ratio = 20.0;
  d.limits.current_peak = 30.0;
  d.limits.current_nominal = 5.0;
  d.limits.motor_speed_max = 600.0;
  d.limits.gear_input_speed_max = 400.0;
  d.limits.gear_torque_rated = 20.0;
  d.limits.gear_torque_peak = 40.0;
  return d;
}

TEST(DriveLoad, NamesTheLimitWithTheLargestRatio) {
  const DriveTrain d = rated_drive();
  // within everything while moving; over the continuous current when holding
  DriveDemand demand{10.0, 1.0, 0.0, 6.0, 6.0};
  EXPECT_LE(drive_load(d, demand, false).ratio, 1.0);
  const DriveLoad hold = drive_load(d, demand, true);
  EXPECT_EQ(hold.limit, ActuatorLimit::kContinuousCurrent);
  EXPECT_DOUBLE_EQ(hold.ratio, 6.0 / 5.0);
  // the gearbox input speed (400 rad/s) binds before the motor's (600)
  demand = {10.0, 25.0, 0.0, 1.0, 10.0};
  EXPECT_EQ(drive_load(d, demand, false).limit, ActuatorLimit::kGearInputSpeed);
  EXPECT_DOUBLE_EQ(drive_load(d, demand, false).ratio, 25.0 * 20.0 / 400.0);
  // supply: |u| > 24 V
  demand = {1.0, 0.0, 0.0, 1.0, -30.0};
  EXPECT_EQ(drive_load(d, demand, false).limit, ActuatorLimit::kSupplyVoltage);
  // gearbox torque M - I_d theta'' against the repeated peak while moving, the rated when holding
  DriveTrain heavy = d;
  heavy.drum_inertia = 1.0;
  demand = {30.0, 0.0, -15.0, 1.0, 1.0};  // |30 + 15| = 45 N m > 40
  EXPECT_EQ(drive_load(heavy, demand, false).limit, ActuatorLimit::kGearTorque);
  demand = {25.0, 0.0, 0.0, 1.0, 1.0};
  EXPECT_EQ(drive_load(d, demand, true).limit, ActuatorLimit::kGearRatedTorque);
  EXPECT_LE(drive_load(d, demand, false).ratio, 1.0);
  // peak current
  demand = {1.0, 0.0, 0.0, 31.0, 15.5};
  EXPECT_EQ(drive_load(d, demand, false).limit, ActuatorLimit::kPeakCurrent);
  // no rating at all: only the supply judges
  DriveTrain bare;
  bare.voltage_max = 10.0;
  EXPECT_EQ(drive_load(bare, {1e6, 1e6, 0.0, 1e6, 5.0}, true).limit, ActuatorLimit::kSupplyVoltage);
}

TEST(DriveLoad, AmplifierCurrentBandAgreesWithCurrentLimited) {
  DriveTrain d = rated_drive();
  d.current_max = 8.0;
  for (const double i : {7.9, 8.0, 8.1, -8.1}) {
    const double rate = 3.0;
    const double u = d.resistance * i - d.back_emf * rate;  // u = R i + k_e q', q' = -theta'
    const DriveLoad load = drive_load(d, {1.0, rate, 0.0, i, u}, false);
    const bool cut = d.current_limited(u, -d.back_emf * rate) != u;
    EXPECT_EQ(load.limit == ActuatorLimit::kAmplifierCurrent && load.ratio > 1.0, cut) << i;
  }
}

TEST(ActuatorCriterion, GridDirectionsAreTheTwentySixUnitNeighbours) {
  const std::vector<Vec3> d = grid_directions();
  ASSERT_EQ(d.size(), 26U);
  Vec3 sum = Vec3::Zero();
  for (const Vec3& v : d) {
    EXPECT_NEAR(v.norm(), 1.0, 1e-15);
    sum += v;
  }
  EXPECT_LT(sum.norm(), 1e-14);  // symmetric: each with its reverse
}

using Rig = test::ScenarioRig;
Rig maxon_rig() { return test::scenario_rig("cpr-a-maxon"); }

WrenchWorkspaceOptions actuator_options(const Rig& s, const DriveTrains& drives, double v, double a,
                                        int resolution) {
  WrenchWorkspaceOptions o;
  o.resolution = resolution;
  WrenchWorkspaceOptions::Actuators act;
  act.model = &*s.scenario.model;
  act.drives = drives;
  act.task.speed = v;
  act.task.acceleration = a;
  act.task.mapping = s.scenario.settings.mapping;
  o.actuators = act;
  return o;
}

TEST(ActuatorCriterion, NestsInTheStaticCriterionAndIsIdenticalForAnyThreadCount) {
  const Rig s = maxon_rig();
  WrenchWorkspaceOptions o = actuator_options(s, s.scenario.drives, 0.417, 0.77, 7);
  o.wrench_half_widths(1) = 110.0;
  o.threads = 1;
  const WrenchWorkspaceResult one = evaluate_wrench_workspace(s.any.robot, o);
  o.threads = 2;
  const WrenchWorkspaceResult two = evaluate_wrench_workspace(s.any.robot, o);
  EXPECT_TRUE(test::same_points(one, two));
  ASSERT_TRUE(one.actuator_evaluated);
  EXPECT_GT(one.actuator.points, 0U);
  EXPECT_LT(one.actuator.points, one.wrench_feasible.points);
  for (const WrenchWorkspacePoint& p : one.points) {
    if (p.actuator_feasible) {
      EXPECT_TRUE(p.wrench_feasible);
    }
    if (p.wrench_feasible) {
      EXPECT_EQ(p.actuator_feasible, !(p.actuator_ratio > 1.0F));
    }
  }
  // moving asks more than holding: the hold-only set contains the moving one
  const WrenchWorkspaceResult hold =
      evaluate_wrench_workspace(s.any.robot, actuator_options(s, s.scenario.drives, 0, 0, 7));
  const WrenchWorkspaceResult still = evaluate_wrench_workspace(s.any.robot, [&] {
    WrenchWorkspaceOptions h = actuator_options(s, s.scenario.drives, 0, 0, 7);
    h.wrench_half_widths(1) = 110.0;
    return h;
  }());
  for (std::size_t i = 0; i < one.points.size(); ++i) {
    if (one.points[i].actuator_feasible) {
      EXPECT_TRUE(still.points[i].actuator_feasible) << i;
    }
  }
  EXPECT_GE(hold.actuator.points, still.actuator.points);
}

// What a closed-loop hold at p shows, judged as the criterion names it.
struct HoldRun {
  unsigned events{0};       // Event bits that held at some step point
  double gear_torque{0.0};  // peak gearbox output torque of the worst winch / its rated torque
  double current{0.0};      // peak |i| / nominal current
  bool completed{false};
};

HoldRun simulate_hold(const Rig& s, const DriveTrains& drives, const Vec3& p) {
  SimulationSettings settings = s.scenario.settings;
  settings.duration = kHoldTime;
  const Trajectory hold = Trajectory::sampled({0.0, kHoldTime}, {p, p});
  const SimulationResult r =
      simulate(*s.scenario.model, drives, hold, Disturbance::constant(Vec3::Zero()), settings);
  HoldRun out;
  out.completed = r.status == SimulationStatus::kCompleted;
  for (int k = 0; k < kNumEventKinds; ++k) {
    if (r.events[static_cast<std::size_t>(k)].steps > 0) out.events |= 1U << k;
  }
  for (int i = 0; i < kNumWinches; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const DriveLimits& l = drives[ui].limits;
    const auto& gear = r.limits[static_cast<std::size_t>(LimitKind::kGearTorque)][ui];
    const auto& current = r.limits[static_cast<std::size_t>(LimitKind::kMotorCurrent)][ui];
    if (l.gear_torque_rated)
      out.gear_torque = std::max(out.gear_torque, gear.peak / *l.gear_torque_rated);
    if (l.current_nominal) out.current = std::max(out.current, current.peak / *l.current_nominal);
  }
  return out;
}

constexpr unsigned kLimitEvents =
    static_cast<unsigned>(Event::kVoltageSaturation) |
    static_cast<unsigned>(Event::kCurrentSaturation) | static_cast<unsigned>(Event::kTorqueLimit) |
    static_cast<unsigned>(Event::kCurrentLimit) | static_cast<unsigned>(Event::kSpeedLimit);

// Accepted points hold in simulate() within every limit; rejected ones show their named limit.
void check_reproduced_by_simulate(const Rig& s, const DriveTrains& drives,
                                  std::map<ActuatorLimit, int>& rejected_seen, int& accepted_seen) {
  const WrenchWorkspaceResult ws =
      evaluate_wrench_workspace(s.any.robot, actuator_options(s, drives, 0, 0, 6));
  constexpr int kPerClass = 3;
  std::map<ActuatorLimit, int> tested;
  int accepted = 0;
  for (int iz = 0; iz < ws.resolution; ++iz) {
    for (int iy = 0; iy < ws.resolution; ++iy) {
      for (int ix = 0; ix < ws.resolution; ++ix) {
        const WrenchWorkspacePoint& p = ws.at(ix, iy, iz);
        if (!p.wrench_feasible) continue;
        const double ratio = static_cast<double>(p.actuator_ratio);
        const Vec3 x = ws.position(ix, iy, iz);
        SCOPED_TRACE(::testing::Message()
                     << "point " << x.transpose() << " " << to_string(p.actuator_limit) << " ratio "
                     << p.actuator_ratio);
        if (ratio < 1.0 - kRatioMargin && accepted < kPerClass) {
          ++accepted;
          const HoldRun run = simulate_hold(s, drives, x);
          ASSERT_TRUE(run.completed);
          EXPECT_EQ(run.events & kLimitEvents, 0U);
          EXPECT_LE(run.gear_torque, 1.0);
          EXPECT_LE(run.current, 1.0);
        } else if (ratio > 1.0 + kRatioMargin && tested[p.actuator_limit] < kPerClass) {
          ++tested[p.actuator_limit];
          const HoldRun run = simulate_hold(s, drives, x);
          ASSERT_TRUE(run.completed);
          if (const unsigned bit = actuator_limit_event(p.actuator_limit); bit != 0) {
            EXPECT_NE(run.events & bit, 0U) << "expected " << event_name(std::countr_zero(bit));
          } else if (p.actuator_limit == ActuatorLimit::kGearRatedTorque) {
            EXPECT_GT(run.gear_torque, 1.0);
          } else {
            ASSERT_EQ(p.actuator_limit, ActuatorLimit::kContinuousCurrent);
            EXPECT_GT(run.current, 1.0);
          }
        }
      }
    }
  }
  for (const auto& [limit, n] : tested) rejected_seen[limit] += n;
  accepted_seen += accepted;
}

TEST(ActuatorCriterion, AcceptedAndRejectedHoldsAreReproducedBySimulate) {
  const Rig s = maxon_rig();
  std::map<ActuatorLimit, int> rejected;
  int accepted = 0;
  // the catalogue drives: the continuous current binds in part of the frame
  check_reproduced_by_simulate(s, s.scenario.drives, rejected, accepted);
  // a low supply: the holding voltage R i leaves the torque-speed envelope
  DriveTrains low = s.scenario.drives;
  for (DriveTrain& d : low) d.voltage_max = 2.0;
  check_reproduced_by_simulate(s, low, rejected, accepted);
  // a weak gearbox rating
  DriveTrains weak = s.scenario.drives;
  for (DriveTrain& d : weak) {
    d.limits.gear_torque_rated = 6.0;
    d.limits.current_nominal.reset();
  }
  check_reproduced_by_simulate(s, weak, rejected, accepted);
  EXPECT_GT(accepted, 0);
  // every class the test means to cover was met (a test that cannot fail is a defect)
  EXPECT_GT(rejected[ActuatorLimit::kContinuousCurrent], 0);
  EXPECT_GT(rejected[ActuatorLimit::kSupplyVoltage], 0);
  EXPECT_GT(rejected[ActuatorLimit::kGearRatedTorque], 0);
}

}  // namespace
}  // namespace cdpr
