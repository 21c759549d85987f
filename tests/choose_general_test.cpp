// CPR-ACM on any robot (actuator_choice.hpp, issues 11 and 12): a task on IPAnema 1 (a rigid
// body on 8 winches) is judged on the general plant. Its duty scenario written as a file
// reproduces its run; its feasible fraction is the workspace grid's actuator criterion at both
// payload ends, counted here from evaluate_wrench_workspace() on robots built in the test; a
// rigid body's inertia scales with the payload; the drive mass counts every winch.
#include <algorithm>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/cdpr.hpp"
#include "cdpr/dynamics/cable_plant.hpp"
#include "cdpr/io/actuator_choice.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/sim/robot_simulation.hpp"

namespace cdpr::io {
namespace {

// IPAnema 1 (25 kg) with 20..30 kg platforms, three catalogue drives, a coarse grid.
constexpr const char* kTask = R"(schema_version: 1
task: ipanema1-test
model: ipanema1
payload_mass: [20, 30]
workspace:
  min: [1.0, 0.5, -1.5]
  max: [3.0, 2.5, -0.5]
min_fraction: 0.5
v_max: 0.25
a_max: 0.5
disturbance:
  amplitude: [0, 20, 0]
  frequency: [0, 2, 0]
supply_voltage: 48
drums:
  - {radius: 0.025, inertia: 1.0e-3}
  - {radius: 0.05, inertia: 2.0e-3}
candidates:
  motors: [maxon-RE65-250W-48V-353297, maxon-RE40-150W-48V-148877]
  gearboxes: [maxon-GP81A-25-110410, maxon-GP81A-14-110409, maxon-GP52C-43-223089]
  direct_drive: false
duty:
  waypoints: [[2.0, 1.5, -1.0], [2.4, 1.8, -0.8], [2.0, 1.5, -1.0]]
  dwell_time: 0.2
control:
  bandwidth: 8.0
  damping: 1.0
  period: 1.0e-3
  step: 5.0e-4
resolution: 5
)";

ChooseTask general_task() { return parse_choose_task(kTask, "task.yaml", "", builtin_catalogue()); }

TEST(ChooseGeneral, AnyRobotIsJudgedOnTheGeneralPlant) {
  const ChooseTask task = general_task();
  EXPECT_TRUE(task.general);
  EXPECT_EQ(task.model.name, "ipanema1");
  EXPECT_EQ(task.model.winches.size(), 8U);
  const std::vector<DriveCandidate> c = enumerate_candidates(task, builtin_catalogue());
  ASSERT_EQ(c.size(), 6U);  // RE 65 with both GP 81 A, RE 40 with the GP 52 C; two drums
  const Scenario sc = candidate_scenario(task, c[0]);
  ASSERT_TRUE(sc.robot.has_value());
  EXPECT_FALSE(sc.model.has_value());
  EXPECT_EQ(sc.robot_drives.size(), 8U);
  EXPECT_EQ(sc.robot_settings.controller.law, RobotControlLaw::kComputedTorque);
  const double wn = 2.0 * std::numbers::pi * 8.0;
  EXPECT_DOUBLE_EQ(sc.robot_settings.controller.pose_kp, wn * wn);
  EXPECT_DOUBLE_EQ(sc.robot_settings.controller.pose_kv, 2.0 * wn);
  // the seed's point masses stay on their core
  const ChooseTask seed = load_choose_task("nominal-power-study");
  EXPECT_FALSE(seed.general);
  EXPECT_TRUE(candidate_scenario(seed, enumerate_candidates(seed, builtin_catalogue())[0])
                  .model.has_value());
}

TEST(ChooseGeneral, RigidBodyInertiaScalesWithThePayload) {
  const ChooseTask task = general_task();
  const DriveCandidate c = enumerate_candidates(task, builtin_catalogue())[0];
  const CableRobot nominal = load_cable_robot("ipanema1");
  const CableRobot heavy = candidate_robot(task, c, 2.0 * nominal.mass());
  EXPECT_DOUBLE_EQ(heavy.mass(), 2.0 * nominal.mass());
  EXPECT_LT((heavy.inertia() - 2.0 * nominal.inertia()).norm(), 1e-12 * nominal.inertia().norm());
  for (const Winch& w : heavy.spec().winches) {
    EXPECT_EQ(w.radius, c.drum.radius);
    EXPECT_EQ(w.drum_inertia, c.drum.inertia);
  }
}

TEST(ChooseGeneral, DutyScenarioFileReproducesTheRun) {
  const ChooseTask task = general_task();
  const DriveCandidate c = enumerate_candidates(task, builtin_catalogue())[0];
  const Scenario sc = candidate_scenario(task, c);
  const auto dir = std::filesystem::temp_directory_path() / "cdpr_choose_general_scenario";
  std::filesystem::create_directories(dir);
  write_file((dir / "model.yaml").string(), sc.model_text);
  const Scenario back = parse_scenario(sc.text, (dir / "scenario.yaml").string(), dir.string());
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(back.robot.has_value());
  EXPECT_EQ(back.robot->mass(), 30.0);
  EXPECT_EQ(back.robot_settings.controller.pose_kp, sc.robot_settings.controller.pose_kp);
  EXPECT_EQ(back.robot_settings.controller.pose_kv, sc.robot_settings.controller.pose_kv);
  EXPECT_EQ(back.robot_settings.duration, sc.robot_settings.duration);
  ASSERT_EQ(back.robot_drives.size(), 8U);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(back.robot_drives[i].torque_constant, sc.robot_drives[i].torque_constant);
    EXPECT_EQ(back.robot_drives[i].voltage_max, task.supply_voltage);
  }
  struct Discard final : RobotSampleSink {
    void write(const RobotSample&) override {}
  } discard;
  const RobotSimulationResult a =
      simulate_robot(*sc.robot, make_cable_plant(*sc.robot, sc.robot_drives), sc.trajectory,
                     sc.disturbance, sc.robot_settings, discard);
  const RobotSimulationResult b =
      simulate_robot(*back.robot, make_cable_plant(*back.robot, back.robot_drives), back.trajectory,
                     back.disturbance, back.robot_settings, discard);
  ASSERT_EQ(a.status, SimulationStatus::kCompleted);
  EXPECT_EQ(a.position_error_max.value, b.position_error_max.value);
  EXPECT_EQ(a.current_max, b.current_max);
  // evaluate_candidate reports that run, and prices and masses every winch's drive
  const ChoiceResult r = evaluate_candidate(task, c);
  EXPECT_EQ(r.carrier_error_max, a.position_error_max.value);
  EXPECT_EQ(r.voltage_peak, a.voltage_max);
  EXPECT_EQ(r.current_peak, a.current_max);
  EXPECT_GT(r.carrier_error_rms, 0.0);
  EXPECT_LE(r.carrier_error_rms, r.carrier_error_max);
  ASSERT_TRUE(c.motor.mass && c.gearbox && c.gearbox->mass);
  ASSERT_TRUE(r.drive_mass.has_value());
  EXPECT_DOUBLE_EQ(*r.drive_mass, 8.0 * (*c.motor.mass + *c.gearbox->mass));
  EXPECT_EQ(r.pose_kp, sc.robot_settings.controller.pose_kp);
}

// The feasible fraction: the grid points inside the required box that the actuator criterion
// passes at both payload ends, with robots and drives built here from the model file.
TEST(ChooseGeneral, FeasibleFractionIsTheActuatorCriterionAtBothPayloads) {
  const ChooseTask task = general_task();
  const std::vector<DriveCandidate> candidates = enumerate_candidates(task, builtin_catalogue());
  const ModelSpec base = load_cable_robot("ipanema1").spec();
  int feasible_candidates = 0;
  bool some_between = false;
  for (const DriveCandidate& c : candidates) {
    if (c.drum.radius != 0.025) continue;  // one drum: feasible and rejected candidates both
    SCOPED_TRACE(c.motor_id + " + " + c.gearbox_id);
    Motor motor = c.motor;
    motor.voltage_max = 48.0;
    WrenchWorkspaceOptions o;
    o.resolution = 5;
    o.wrench_half_widths << 0, 20, 0, 0, 0, 0;
    WrenchWorkspaceOptions::Actuators a;
    a.robot_drives.assign(8, make_drive_train(motor, *c.gearbox, c.drum.inertia));
    a.task.speed = 0.25;
    a.task.acceleration = 0.5;
    o.actuators = a;
    std::vector<char> pass;
    WrenchWorkspaceResult ws;
    for (const double mass : {20.0, 30.0}) {
      ModelSpec spec = base;
      *spec.inertia *= mass / spec.carrier_mass;
      spec.carrier_mass = mass;
      for (Winch& w : spec.winches) {
        w.radius = c.drum.radius;
        w.drum_inertia = c.drum.inertia;
      }
      const CableRobot robot(spec);
      ws = evaluate_wrench_workspace(robot, o);
      if (pass.empty()) pass.assign(ws.points.size(), 1);
      for (std::size_t i = 0; i < ws.points.size(); ++i) {
        pass[i] = static_cast<char>(pass[i] && ws.points[i].actuator_feasible);
      }
    }
    int in_box = 0, feasible = 0;
    for (std::size_t i = 0; i < pass.size(); ++i) {
      const int n = static_cast<int>(i);
      const Vec3 p = ws.position(n % 5, (n / 5) % 5, n / 25);
      if ((p.array() < Vec3(1.0, 0.5, -1.5).array()).any() ||
          (p.array() > Vec3(3.0, 2.5, -0.5).array()).any()) {
        continue;
      }
      ++in_box;
      feasible += pass[i] ? 1 : 0;
    }
    ASSERT_GT(in_box, 0);
    const ChoiceResult r = evaluate_candidate(task, c);
    EXPECT_DOUBLE_EQ(r.feasible_fraction, static_cast<double>(feasible) / in_box);
    some_between =
        some_between || (r.feasible_fraction > 0.0 && r.feasible_fraction < 1.0) || !r.feasible;
    if (!r.feasible) {
      EXPECT_FALSE(r.rejected_by.empty());
    }
    feasible_candidates += r.feasible ? 1 : 0;
  }
  // the comparison can go either way: some candidates pass, some do not
  EXPECT_TRUE(some_between);
  EXPECT_GT(feasible_candidates, 0);
}

}  // namespace
}  // namespace cdpr::io
