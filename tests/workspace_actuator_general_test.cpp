// The actuator criterion of the workspace for any cable robot (issues 11, 12): the general
// plant's demand (plant_inverse_dynamics) judged by drive_load, on IPAnema 1 with the drives of
// scenarios/ipanema1.yaml. The worst instant the grid reports is recomputed here by an
// independent loop over modes, directions and wrench-box vertices; a hold balances gravity
// within the tension bounds; and the general path agrees with the seed's RobotModel path on a
// 3-winch point mass in the exact map.
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cdpr/cdpr.hpp"
#include "cdpr/dynamics/cable_plant.hpp"
#include "cdpr/dynamics/drive_envelope.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/statics/wrench_workspace.hpp"
#include "test_support/workspace_fixture.hpp"

namespace cdpr {
namespace {

// IPAnema 1 as its scenario runs it: the robot, its drives and the grid options with them.
using GeneralRig = test::ScenarioRig;
GeneralRig ipanema_rig() { return test::scenario_rig("ipanema1"); }

WrenchWorkspaceOptions general_options(const GeneralRig& r, double v, double a) {
  WrenchWorkspaceOptions o;
  WrenchWorkspaceOptions::Actuators act;
  act.robot_drives = r.scenario.robot_drives;
  act.task.speed = v;
  act.task.acceleration = a;
  o.actuators = act;
  o.wrench_half_widths(1) = 20.0;  // the scenario's gust along y: two vertices
  return o;
}

// The worst instant, recomputed from the plant and the ratings alone: every mode, direction and
// vertex, plant_inverse_dynamics() for the demand, drive_load() for the drives and the tension
// bounds for the cables.
struct Worst {
  double ratio{-1.0};
  ActuatorLimit limit{ActuatorLimit::kNone};
  int winch{-1};
  ActuatorMode mode{ActuatorMode::kHold};
  int direction{-1};
  int vertex{-1};  // index into the evaluator's vertices
};

Worst recompute(const CablePlant& plant, const WrenchWorkspaceEvaluator& ev, const Vec3& p,
                double v, double a) {
  const double t_min = ev.min_tension(), t_max = ev.max_tension();
  const Pose pose{p, ev.orientation()};
  std::vector<Vec3> dirs;  // the 26 grid directions, in their documented order
  for (int k = -1; k <= 1; ++k) {
    for (int j = -1; j <= 1; ++j) {
      for (int i = -1; i <= 1; ++i) {
        if (i != 0 || j != 0 || k != 0) dirs.push_back(Vec3(i, j, k).normalized());
      }
    }
  }
  Worst w;
  const auto instant = [&](ActuatorMode mode, int dir, const Vec3& vel, const Vec3& acc) {
    for (int f = 0; f < ev.num_vertices(); ++f) {
      Vec6 twist = Vec6::Zero(), twist_rate = Vec6::Zero();
      twist.head<3>() = vel;
      twist_rate.head<3>() = acc;
      const PlantInverse inv = plant_inverse_dynamics(
          plant, pose, twist, twist_rate, ev.vertex_wrench(f), t_min, t_max, TensionMethod::kExact);
      const auto take = [&](double ratio, ActuatorLimit limit, int winch) {
        if (ratio > w.ratio) w = {ratio, limit, winch, mode, dir, f};
      };
      // one cable per winch on ipanema1 (cable j on winch j): the bounds are checked
      EXPECT_TRUE(inv.bounds_checked);
      if (!inv.feasible) {
        // no bounded tensions: the cable furthest outside in the closed-form tensions (those
        // nearest the middle of the bounds), 1 + violation / (t_max - t_min); no drive judged
        const CableState cs = cable_state(plant.cables, pose);
        const TensionDistribution near = distribute_tensions(
            cs.structure, -inv.required_wrench, t_min, t_max, TensionMethod::kClosedForm, 6);
        EXPECT_FALSE(near.feasible);
        int cable = 0;
        double out = -1e300;
        for (int j = 0; j < near.tensions.size(); ++j) {
          const double o = std::max(t_min - near.tensions(j), near.tensions(j) - t_max);
          if (o > out) {
            out = o;
            cable = j;
          }
        }
        EXPECT_NEAR(std::max(out, 0.0), near.bound_violation, 1e-9 * t_max);
        take(std::max(1.0 + std::max(out, 0.0) / (t_max - t_min), std::nextafter(1.0, 2.0)),
             ActuatorLimit::kCableTension, cable);
        continue;
      }
      for (int i = 0; i < plant.num_winches(); ++i) {
        const DriveDemand d{inv.torques(i), inv.winch_rates(i), inv.winch_accel(i), inv.current(i),
                            inv.voltage(i)};
        const DriveLoad load =
            drive_load(plant.drives[static_cast<std::size_t>(i)], d, mode == ActuatorMode::kHold);
        // a non-finite demand is exceeded, and no ratio above the documented cap is reported
        take(load.ratio <= kUnboundedActuatorRatio ? load.ratio : kUnboundedActuatorRatio,
             load.limit, i);
      }
    }
  };
  instant(ActuatorMode::kHold, -1, Vec3::Zero(), Vec3::Zero());
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    const int dk = static_cast<int>(k);
    instant(ActuatorMode::kStart, dk, Vec3::Zero(), a * dirs[k]);
    instant(ActuatorMode::kAccelerate, dk, v * dirs[k], a * dirs[k]);
    instant(ActuatorMode::kBrake, dk, v * dirs[k], -a * dirs[k]);
  }
  return w;
}

// Random wrench-feasible points of the frame box (seeded).
std::vector<Vec3> feasible_points(const CableRobot& robot, const WrenchWorkspaceEvaluator& ev,
                                  int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Box& b = robot.box();
  std::vector<Vec3> out;
  for (int tries = 0; static_cast<int>(out.size()) < count && tries < 100 * count; ++tries) {
    const Vec3 p(b.d * u(rng), b.s * u(rng), -b.v * u(rng));
    if (ev.classify(p).wrench_feasible) out.push_back(p);
  }
  return out;
}

TEST(GeneralActuatorCriterion, ReportedWorstInstantIsReproducedByAnIndependentLoop) {
  const GeneralRig r = ipanema_rig();
  const CableRobot& robot = r.any.robot;
  const CablePlant plant = make_cable_plant(robot, r.scenario.robot_drives);
  std::map<ActuatorLimit, int> seen;
  int infeasible = 0;
  // the scenario's task, and a brisk one under which the distribution fails for some motions
  for (const auto& [v, a] : {std::pair{0.25, 0.5}, std::pair{1.0, 25.0}}) {
    const WrenchWorkspaceEvaluator ev(robot, general_options(r, v, a));
    ASSERT_EQ(ev.num_vertices(), 2);
    const std::vector<Vec3> points = feasible_points(robot, ev, 200, 11);
    ASSERT_EQ(points.size(), 200U);
    for (const Vec3& p : points) {
      SCOPED_TRACE(::testing::Message() << "v " << v << " a " << a << " p " << p.transpose());
      const WrenchWorkspacePoint pt = ev.classify(p);
      const Worst w = recompute(plant, ev, p, v, a);
      ASSERT_TRUE(std::isfinite(pt.actuator_ratio));
      EXPECT_EQ(pt.actuator_limit, w.limit);
      EXPECT_EQ(pt.actuator_winch, w.winch);
      EXPECT_EQ(pt.actuator_mode, w.mode);
      EXPECT_EQ(pt.actuator_direction, w.direction);
      EXPECT_EQ(pt.actuator_vertex, ev.vertex_code(w.vertex));
      EXPECT_EQ(pt.actuator_ratio, static_cast<float>(w.ratio));
      EXPECT_EQ(pt.actuator_feasible, !(w.ratio > 1.0));
      ++seen[w.limit];
      infeasible += pt.actuator_feasible ? 0 : 1;
    }
  }
  // the classes the test means to cover occurred: the tensions and a drive limit bind
  EXPECT_GT(seen[ActuatorLimit::kCableTension], 0);
  EXPECT_GT(seen.size(), 1U);
  EXPECT_GT(infeasible, 0);
}

TEST(GeneralActuatorCriterion, HoldBalancesGravityWithinTheTensionBounds) {
  const GeneralRig r = ipanema_rig();
  const CableRobot& robot = r.any.robot;
  const CablePlant plant = make_cable_plant(robot, r.scenario.robot_drives);
  const WrenchWorkspaceEvaluator ev(robot, general_options(r, 0.0, 0.0));
  const std::vector<Vec3> points = feasible_points(robot, ev, 200, 5);
  ASSERT_EQ(points.size(), 200U);
  const double t_min = robot.min_tension(), t_max = robot.max_tension();
  for (const Vec3& p : points) {
    SCOPED_TRACE(::testing::Message() << "p " << p.transpose());
    const Pose pose{p, ev.orientation()};
    const PlantInverse hold = plant_inverse_dynamics(
        plant, pose, Vec6::Zero(), Vec6::Zero(), Vec6::Zero(), t_min, t_max, TensionMethod::kExact);
    ASSERT_TRUE(hold.feasible);
    EXPECT_GE(hold.tensions.minCoeff(), t_min - 1e-9);
    EXPECT_LE(hold.tensions.maxCoeff(), t_max + 1e-9);
    // A^T t + w_gravity = 0 [N, N m]
    const CableState cs = cable_state(robot.cables(), pose);
    const Vec6 residual = cs.structure * hold.tensions + robot.gravity_wrench(pose);
    EXPECT_LT(residual.norm(), 1e-9);
    // a point where the drives hold the carrier is one the grid calls feasible at hold
    const WrenchWorkspacePoint pt = ev.classify(p);
    EXPECT_NE(pt.actuator_limit, ActuatorLimit::kCableTension);
  }
}

// On a 3-winch point mass in the exact map the general plant's demand is the seed's: the same
// verdict at every point of an 11^3 grid of cpr-a on the cpr-a-maxon drives and ratios equal to
// 1e-9 relative (the two solve the same 3 x 3 system by different factorisations).
TEST(GeneralActuatorCriterion, EqualsTheRobotModelPathOnAPointMassInTheExactMap) {
  const io::Scenario sc = io::load_scenario("cpr-a-maxon");
  ASSERT_TRUE(sc.model);
  ASSERT_EQ(sc.settings.mapping, MomentMapping::kExact);
  const io::AnyModel any = io::parse_any_model(sc.model_text, "cpr-a");
  WrenchWorkspaceOptions o;
  o.resolution = 11;
  o.wrench_half_widths(1) = 110.0;
  o.actuators = WrenchWorkspaceOptions::Actuators{};
  o.actuators->task.speed = 0.417;
  o.actuators->task.acceleration = 0.77;
  o.actuators->model = &*sc.model;
  o.actuators->drives = sc.drives;
  const WrenchWorkspaceEvaluator seed(any.robot, o);
  o.actuators->model = nullptr;
  o.actuators->robot_drives.assign(sc.drives.begin(), sc.drives.end());
  const WrenchWorkspaceEvaluator general(any.robot, o);
  ASSERT_EQ(general.actuators()->plant() != nullptr, true);
  ASSERT_EQ(seed.actuators()->plant() == nullptr, true);
  std::vector<Vec6> wrenches;
  for (int k = 0; k < seed.num_vertices(); ++k) wrenches.push_back(seed.vertex_wrench(k));
  const WrenchWorkspaceResult grid = evaluate_wrench_workspace(any.robot, [&] {
    WrenchWorkspaceOptions s = o;
    s.actuators.reset();
    return s;
  }());
  int compared = 0, infeasible = 0;
  for (int iz = 0; iz < 11; ++iz) {
    for (int iy = 0; iy < 11; ++iy) {
      for (int ix = 0; ix < 11; ++ix) {
        if (!grid.at(ix, iy, iz).wrench_feasible) continue;
        const Vec3 p = grid.position(ix, iy, iz);
        SCOPED_TRACE(::testing::Message() << "p " << p.transpose());
        const ActuatorCheck a = seed.actuators()->check(p, wrenches);
        const ActuatorCheck b = general.actuators()->check(p, wrenches);
        EXPECT_EQ(a.feasible, b.feasible);
        EXPECT_EQ(a.limit, b.limit);
        EXPECT_EQ(a.winch, b.winch);
        EXPECT_EQ(a.mode, b.mode);
        EXPECT_EQ(a.direction, b.direction);
        EXPECT_EQ(a.force, b.force);
        EXPECT_NEAR(b.ratio, a.ratio, 1e-9 * a.ratio);
        ++compared;
        infeasible += a.feasible ? 0 : 1;
      }
    }
  }
  EXPECT_GT(compared, 100);
  EXPECT_GT(infeasible, 0);
  EXPECT_LT(infeasible, compared);
}

// Identical points for 1 and 2 threads on the general plant (each point depends on its indices
// only), and the actuator class nested in the static one.
TEST(GeneralActuatorCriterion, IdenticalForAnyThreadCountAndNestedInTheStaticCriterion) {
  const GeneralRig r = ipanema_rig();
  WrenchWorkspaceOptions o = general_options(r, 0.25, 0.5);
  o.resolution = 7;
  o.threads = 1;
  const WrenchWorkspaceResult one = evaluate_wrench_workspace(r.any.robot, o);
  o.threads = 2;
  const WrenchWorkspaceResult two = evaluate_wrench_workspace(r.any.robot, o);
  EXPECT_TRUE(test::same_points(one, two));
  ASSERT_TRUE(one.actuator_evaluated);
  EXPECT_GT(one.actuator.points, 0U);
  EXPECT_LT(one.actuator.points, one.wrench_feasible.points);
  for (const WrenchWorkspacePoint& p : one.points) {
    EXPECT_TRUE(!p.actuator_feasible || p.wrench_feasible);
  }
}

// A demand no drive can deliver (here a zero supply: |u| / 0) is exceeded with the documented
// finite ratio, on either source, so that points.csv and the report carry it (HUGE_VAL cast to
// the point's float used to write "inf").
TEST(GeneralActuatorCriterion, NonFiniteRatioIsExceededWithTheFiniteCap) {
  const GeneralRig r = ipanema_rig();
  WrenchWorkspaceOptions o = general_options(r, 0.0, 0.0);
  for (DriveTrain& d : o.actuators->robot_drives) d.voltage_max = 0.0;
  const WrenchWorkspaceEvaluator general(r.any.robot, o);
  const test::ScenarioRig seed = test::scenario_rig("cpr-a-maxon");
  WrenchWorkspaceOptions s;
  s.actuators = WrenchWorkspaceOptions::Actuators{};
  s.actuators->model = &*seed.scenario.model;
  s.actuators->drives = seed.scenario.drives;
  for (DriveTrain& d : s.actuators->drives) d.voltage_max = 0.0;
  const WrenchWorkspaceEvaluator point_mass(seed.any.robot, s);
  for (const WrenchWorkspaceEvaluator* ev : {&general, &point_mass}) {
    const std::vector<Vec3> points = feasible_points(ev->robot(), *ev, 5, 3);
    ASSERT_EQ(points.size(), 5U);
    for (const Vec3& p : points) {
      const WrenchWorkspacePoint pt = ev->classify(p);
      EXPECT_FALSE(pt.actuator_feasible);
      EXPECT_EQ(pt.actuator_limit, ActuatorLimit::kSupplyVoltage);
      EXPECT_EQ(pt.actuator_ratio, static_cast<float>(kUnboundedActuatorRatio));
    }
  }
}

TEST(GeneralActuatorCriterion, RefusesUnboundedTensionsAndWrongDriveCounts) {
  const GeneralRig r = ipanema_rig();
  WrenchWorkspaceOptions o = general_options(r, 0.0, 0.0);
  o.max_tension = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)WrenchWorkspaceEvaluator(r.any.robot, o), InvalidArgument);
  o = general_options(r, 0.0, 0.0);
  o.actuators->robot_drives.pop_back();
  EXPECT_THROW((void)WrenchWorkspaceEvaluator(r.any.robot, o), InvalidArgument);
  // the RobotModel path takes 3-winch point masses only
  const io::Scenario sc = io::load_scenario("cpr-a-maxon");
  o = general_options(r, 0.0, 0.0);
  o.actuators->model = &*sc.model;
  EXPECT_THROW((void)WrenchWorkspaceEvaluator(r.any.robot, o), InvalidArgument);
}

}  // namespace
}  // namespace cdpr

namespace cdpr {
namespace {

// Every built-in model runs the criterion on the general plant (the ipanema1 scenario's drive on
// each winch): rigid bodies (ipanema1, cogiro, greenhouse) and the point masses alike, with
// finite ratios, the actuator class inside the static one, and, where points are wrench-feasible,
// the criterion evaluated at every one of them.
TEST(GeneralActuatorCriterion, RunsOnEveryBuiltInModel) {
  const io::Scenario ip = io::load_scenario("ipanema1");
  int evaluated_models = 0;
  for (const std::string& name : io::builtin_model_names()) {
    SCOPED_TRACE(name);
    const CableRobot robot = io::load_cable_robot(name);
    WrenchWorkspaceOptions o;
    o.resolution = 5;
    o.actuators = WrenchWorkspaceOptions::Actuators{};
    o.actuators->robot_drives.assign(static_cast<std::size_t>(robot.num_winches()),
                                     ip.robot_drives.front());
    o.actuators->task.speed = 0.25;
    o.actuators->task.acceleration = 0.5;
    o.actuators->task.directions = {Vec3(1, 0, 0), Vec3(0, 1, 1)};
    const WrenchWorkspaceResult r = evaluate_wrench_workspace(robot, o);
    ASSERT_TRUE(r.actuator_evaluated);
    int evaluated = 0;
    for (const WrenchWorkspacePoint& p : r.points) {
      if (p.actuator_feasible) {
        EXPECT_TRUE(p.wrench_feasible);
      }
      if (p.wrench_feasible) {
        EXPECT_TRUE(std::isfinite(p.actuator_ratio));
        EXPECT_GE(p.actuator_winch, 0);
        ++evaluated;
      }
    }
    EXPECT_EQ(static_cast<std::size_t>(evaluated), r.wrench_feasible.points);
    evaluated_models += evaluated > 0 ? 1 : 0;
  }
  EXPECT_GE(evaluated_models, 8);  // all but greenhouse (no kinematic point at a fixed pose)
}

}  // namespace
}  // namespace cdpr
