// The winding temperature as a state of a run (issue 12; WindingTrace, src/core/limit_monitor.hpp):
// the two-node network integrated at every step point reaches the closed-form steady rise of the
// actuator choice (steady_winding_rise), follows its independently integrated transient
// (winding_rise_after), converges at second order in the step, and is absent where the motor's
// data give no network. Then the whole path: a run of the cogiro scenario reports each winding's
// temperature, which a higher ambient raises one for one, and an overheating drive is flagged.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "cdpr/dynamics/cable_plant.hpp"
#include "cdpr/io/actuator_choice.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/sim/robot_simulation.hpp"
#include "core/limit_monitor.hpp"

namespace cdpr {
namespace {

// The RE 40's thermal data (data/actuator-catalogue.yaml), its terminal resistance 0.299 Ohm
// stood in by a round 0.3 Ohm; the current is a test value.
constexpr double kRth1 = 1.93, kRth2 = 4.65, kTauW = 42.8, kTauM = 809.0, kR = 0.3;

DriveTrain thermal_drive() {
  DriveTrain d;
  d.resistance = kR;
  d.limits.thermal_resistance_winding = kRth1;
  d.limits.thermal_resistance_housing = kRth2;
  d.limits.thermal_time_constant_winding = kTauW;
  d.limits.thermal_time_constant_motor = kTauM;
  d.limits.winding_temperature_max = 155.0;
  return d;
}

// The winding temperature after `time` s of a constant current, checked every dt.
WindingTrace heated(double current, double ambient, double time, double dt) {
  const std::vector<DriveTrain> drives{thermal_drive()};
  internal::LimitMonitor<1> monitor(drives, 1, 1e-3, ambient);
  monitor.start(0.0);
  const auto value = [&](LimitKind kind, int) {
    return kind == LimitKind::kMotorCurrent ? current : 0.0;
  };
  const long steps = std::lround(time / dt);
  for (long k = 0; k <= steps; ++k) monitor.check(static_cast<double>(k) * dt, value);
  return monitor.windings()[0];
}

TEST(WindingState, ReachesTheSteadyRiseOfTheClosedForm) {
  for (const double ambient : {-10.0, 25.0, 60.0}) {
    const double current = 8.0;  // 19.2 W at 25 degC
    const auto steady =
        io::steady_winding_rise(io::WindingLoss{kR * current * current}, ambient, kRth1 + kRth2);
    ASSERT_TRUE(steady);
    const WindingTrace w = heated(current, ambient, 30.0 * kTauM, 1.0);
    ASSERT_TRUE(w.modelled);
    EXPECT_NEAR(w.temperature_end - ambient, *steady, 1e-6 * *steady) << ambient;
    EXPECT_NEAR(w.temperature_max, w.temperature_end, 1e-9);
    // the housing sits at the loss times R_th2 above ambient
    const double loss =
        kR * current * current *
        (1.0 + kAlphaCopper * (w.temperature_end - kResistanceReferenceTemperature));
    EXPECT_NEAR(w.housing_end - ambient, loss * kRth2, 1e-6 * loss * kRth2);
  }
}

TEST(WindingState, FollowsTheTransientOfTheActuatorChoice) {
  const double current = 6.0, ambient = 40.0;
  const io::WindingLoss loss{kR * current * current};
  for (const double time : {5.0, 60.0, 600.0}) {
    const WindingTrace w = heated(current, ambient, time, 1e-3);
    // winding_rise_after: explicit Euler on at most 1000 steps, error about 1e-3 relative
    const double reference =
        io::winding_rise_after(loss, ambient, kRth1, kRth2, kTauW, kTauM, time);
    EXPECT_NEAR(w.temperature_end - ambient, reference, 2e-3 * reference) << time;
  }
}

TEST(WindingState, TrapezoidalStepsConvergeAtSecondOrder) {
  const double current = 10.0, ambient = 25.0, time = 120.0;
  const double fine = heated(current, ambient, time, 0.01).temperature_end;
  const double e1 = std::abs(heated(current, ambient, time, 2.0).temperature_end - fine);
  const double e2 = std::abs(heated(current, ambient, time, 1.0).temperature_end - fine);
  ASSERT_GT(e2, 0.0);
  EXPECT_NEAR(e1 / e2, 4.0, 0.4);  // halving the step divides the error by 2^2
}

TEST(WindingState, AbsentWithoutTheMotorsNetwork) {
  std::vector<DriveTrain> drives{thermal_drive()};
  drives[0].limits.thermal_time_constant_motor.reset();
  internal::LimitMonitor<1> monitor(drives, 1, 1e-3, 25.0);
  monitor.start(0.0);
  monitor.check(1.0, [](LimitKind, int) { return 5.0; });
  EXPECT_FALSE(monitor.windings()[0].modelled);
}

TEST(WindingState, CogiroRunReportsEachWindingAndTheAmbientShiftsIt) {
  io::Scenario sc = io::load_scenario("cogiro");
  const CablePlant plant = make_cable_plant(*sc.robot, sc.robot_drives);
  struct Discard final : RobotSampleSink {
    void write(const RobotSample&) override {}
  } discard;
  const RobotSimulationResult cool =
      simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, sc.robot_settings, discard);
  RobotSimulationSettings hot = sc.robot_settings;
  hot.ambient_temperature = 60.0;
  const RobotSimulationResult warm =
      simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, hot, discard);
  for (int w = 0; w < 8; ++w) {
    const WindingTrace& a = cool.windings[static_cast<std::size_t>(w)];
    const WindingTrace& b = warm.windings[static_cast<std::size_t>(w)];
    ASSERT_TRUE(a.modelled);
    EXPECT_GT(a.temperature_max, 25.0);
    EXPECT_LT(a.temperature_max, 30.0);  // a 10.6 s move against minutes of time constant
    // the same currents (the electrical model keeps R_25): only the loss's R(T) grows, so the
    // rise above ambient grows by about alpha_Cu (60 - 25) = 14 %
    const double ratio = (b.temperature_max - 60.0) / (a.temperature_max - 25.0);
    EXPECT_NEAR(ratio, 1.0 + kAlphaCopper * 35.0, 0.01) << w;
    EXPECT_EQ(a.time_over, 0.0);
  }
  // a 26 degC winding limit on W5 is exceeded: thermal_limit counts it, the ratio is over 1
  sc.robot_drives[4].limits.winding_temperature_max = 26.0;
  nlohmann::ordered_json events = nlohmann::ordered_json::object();
  const nlohmann::ordered_json limits = io::actuator_limits_json(
      sc.robot->winch_names(), sc.robot_drives,
      [&](LimitKind kind, int i) -> const LimitTrace& {
        return cool.limits[static_cast<std::size_t>(kind)][static_cast<std::size_t>(i)];
      },
      cool.windings, 25.0, events);
  const auto& row = limits["thermal_limit"]["winches"][4];
  EXPECT_TRUE(row["exceeded"].get<bool>());
  EXPECT_GT(row["winding_rise_ratio"].get<double>(), 1.0);
  EXPECT_EQ(events["thermal_limit"].get<int>(), 1);
  EXPECT_FALSE(limits["thermal_limit"]["winches"][0]["exceeded"].get<bool>());
}

}  // namespace
}  // namespace cdpr
