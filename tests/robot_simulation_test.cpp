// The general robot's closed loop (sim/robot_simulation.hpp) on the one kernel: a point mass
// reproduces the 3-DOF loop, the greenhouse pendulum closes its energy ledger and keeps its
// quaternion unit, every figure is independent of the recording period, and a fully constrained
// 8-cable robot follows a move with feedforward.
#include "cdpr/sim/robot_simulation.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/dynamics/cable_plant.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"

namespace {

using namespace cdpr;

class KeepSamples final : public RobotSampleSink {
 public:
  void write(const RobotSample& s) override { samples.push_back(s); }
  std::vector<RobotSample> samples;
};

RobotSimulationSettings general_settings(const io::Scenario& sc) {
  const SimulationSettings& s = sc.settings;
  RobotSimulationSettings r;
  r.controller.kp = s.controller.kp;
  r.controller.kv = s.controller.kv;
  r.controller.feedforward = s.controller.feedforward;
  r.controller.period = s.controller.period;
  r.integrator = s.integrator;
  r.duration = s.duration;
  r.output_period = s.output_period;
  return r;
}

TEST(RobotSimulation, PointMassRunsAsTheThreeDofLoop) {
  for (const char* name : {"cpr-a", "rscpr"}) {
    SCOPED_TRACE(name);
    io::Scenario sc = io::load_scenario(name);
    ASSERT_TRUE(sc.model.has_value());
    sc.settings.initial_state = InitialState::kRestAtReference;  // as the general loop starts
    const SimulationResult seed =
        simulate(*sc.model, sc.drives, sc.trajectory, sc.disturbance, sc.settings);
    const CableRobot robot = io::load_cable_robot(sc.model->name());
    const CablePlant plant = make_cable_plant(robot, sc.drives);
    KeepSamples keep;
    const RobotSimulationResult general =
        simulate_robot(robot, plant, sc.trajectory, sc.disturbance, general_settings(sc), keep);
    ASSERT_EQ(keep.samples.size(), seed.samples.size());
    double worst = 0.0, worst_u = 0.0;
    for (std::size_t k = 0; k < seed.samples.size(); ++k) {
      ASSERT_EQ(keep.samples[k].t, seed.samples[k].t);
      worst = std::max(
          worst, (keep.samples[k].pose.position - seed.samples[k].position).cwiseAbs().maxCoeff());
      worst_u = std::max(worst_u,
                         (keep.samples[k].voltage - seed.samples[k].voltage).cwiseAbs().maxCoeff());
    }
    std::printf("[ %s on the general loop: max |p - p_3dof| %.2e m, |u - u_3dof| %.2e V ]\n", name,
                worst, worst_u);
    EXPECT_LT(worst, 1e-9);
    EXPECT_LT(worst_u, 1e-6);
    EXPECT_NEAR(general.position_error_max.value, seed.statistics.carrier_error_max, 1e-9);
    EXPECT_EQ(general.orientation_error_max.value, 0.0);
    // the same actuator limits, checked at the same step points (LimitMonitor)
    for (int k = 0; k < kNumLimitKinds; ++k) {
      for (int i = 0; i < 3; ++i) {
        const LimitTrace& a =
            general.limits[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
        const LimitTrace& b = seed.limits[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
        EXPECT_NEAR(a.peak, b.peak, 1e-9 * std::max(1.0, b.peak)) << k << " " << i;
        EXPECT_NEAR(a.rms, b.rms, 1e-9 * std::max(1.0, b.rms)) << k << " " << i;
        EXPECT_EQ(a.intervals_total, b.intervals_total) << k << " " << i;
      }
    }
    const auto torque =
        static_cast<std::size_t>(std::countr_zero(static_cast<unsigned>(Event::kTorqueLimit)));
    EXPECT_EQ(general.events[torque].steps, seed.events[torque].steps);
  }
}

TEST(RobotSimulation, GreenhousePendulumClosesItsLedger) {
  const io::Scenario sc = io::load_scenario("greenhouse");
  ASSERT_TRUE(sc.robot.has_value());
  const CablePlant plant = make_cable_plant(*sc.robot, sc.robot_drives);
  KeepSamples keep;
  const RobotSimulationResult r =
      simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, sc.robot_settings, keep);
  ASSERT_EQ(r.status, SimulationStatus::kCompleted);
  // at rest the centre of mass hangs below A: the tilt of c = (0.06, 0, -0.25) m
  const double rest_tilt = std::atan2(0.06, 0.25);
  EXPECT_NEAR(keep.samples.front().tilt, rest_tilt, 1e-12);
  EXPECT_NEAR(keep.samples.front().orientation_error, 0.0, 1e-12);
  std::printf(
      "[ greenhouse: orientation error max %.4f rad at %.3f s, tilt max %.4f rad (rest %.4f), "
      "camera point error max %.4f m, A error max %.4f m; ledger residual %.2e J of %.1f J; "
      "|q| - 1 <= %.1e ]\n",
      r.orientation_error_max.value, r.orientation_error_max.t, r.tilt_max.value, rest_tilt,
      r.camera_error_max.value, r.position_error_max.value, r.energy_residual_max, r.energy_input,
      r.quaternion_norm_error_max);
  EXPECT_GT(r.orientation_error_max.value, 0.05);  // the motion swings the carrier
  EXPECT_GT(r.tilt_max.value, rest_tilt + 0.05);
  EXPECT_LT(r.energy_residual_max, 1e-7 * r.energy_input);
  EXPECT_LT(r.quaternion_norm_error_max, 1e-12);
  EXPECT_GT(r.energy_gear_loss, 0.0);
  // the camera point moves more than A: the swing adds to the tracking error
  EXPECT_GT(r.camera_error_max.value, r.position_error_max.value);
}

TEST(RobotSimulation, FiguresDoNotDependOnTheRecordingPeriod) {
  const io::Scenario sc = io::load_scenario("greenhouse");
  const CablePlant plant = make_cable_plant(*sc.robot, sc.robot_drives);
  RobotSimulationSettings fine = sc.robot_settings, coarse = sc.robot_settings;
  fine.output_period = 1e-3;
  coarse.output_period = 0.25;
  KeepSamples a, b;
  const RobotSimulationResult ra =
      simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, fine, a);
  const RobotSimulationResult rb =
      simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, coarse, b);
  EXPECT_GT(a.samples.size(), 10 * b.samples.size());
  EXPECT_EQ(ra.step_points, rb.step_points);
  EXPECT_EQ(ra.orientation_error_max.value, rb.orientation_error_max.value);
  EXPECT_EQ(ra.orientation_error_max.t, rb.orientation_error_max.t);
  EXPECT_EQ(ra.tilt_max.value, rb.tilt_max.value);
  EXPECT_EQ(ra.tension_min, rb.tension_min);
  EXPECT_EQ(ra.energy_residual_max, rb.energy_residual_max);
  for (int k = 0; k < kNumLimitKinds; ++k) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(ra.limits[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)].peak,
                rb.limits[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)].peak);
    }
  }
  EXPECT_EQ(a.samples.back().pose.position, b.samples.back().pose.position);
}

TEST(RobotSimulation, FullyConstrainedRobotFollowsAMove) {
  const io::Scenario paper = io::load_scenario("cpr-a");  // its drive train, on all 8 winches
  const CableRobot robot = io::load_cable_robot("ipanema1");
  const std::vector<DriveTrain> drives(8, paper.drives[0]);
  const CablePlant plant = make_cable_plant(robot, drives);
  const Vec3 start = robot.reference_pose().position;
  const Trajectory move = Trajectory::trapezoid_line(start, start + Vec3(0.3, 0.2, 0.1), 0.3,
                                                     TrapezoidTiming{0.4, 0.0});
  RobotSimulationSettings s;
  s.controller.kp = WinchVector::Constant(8, 400.0);
  s.controller.kv = WinchVector::Constant(8, 2.0);
  s.controller.feedforward = true;
  s.controller.period = 1e-3;
  s.integrator.step = 5e-4;
  s.duration = move.duration() + 0.5;
  s.output_period = 1e-2;
  KeepSamples keep;
  const RobotSimulationResult r = simulate_robot(robot, plant, move, Disturbance{}, s, keep);
  ASSERT_EQ(r.status, SimulationStatus::kCompleted);
  std::printf(
      "[ ipanema1, 0.37 m move with feedforward: position error max %.2e m, orientation error "
      "max %.2e rad, tensions %.1f..%.1f N, ledger residual %.2e J of %.1f J ]\n",
      r.position_error_max.value, r.orientation_error_max.value, r.tension_min, r.tension_max,
      r.energy_residual_max, r.energy_input);
  EXPECT_LT(r.position_error_max.value, 5e-3);
  EXPECT_LT(r.orientation_error_max.value, 1e-2);
  EXPECT_LT(r.energy_residual_max, 1e-7 * std::max(1.0, r.energy_input));
  EXPECT_NEAR((keep.samples.back().pose.position - move.end_position()).norm(), 0.0, 1e-3);
}

// The built-in cogiro scenario: a suspended 8-cable robot of 91 kg on catalogue drives. Every
// rating is met at every step point: the RMS current (thermal) and the motor speed with the
// margins its file states (0.80, 0.79 of the ratings), the rest with a wide one.
TEST(RobotSimulation, CogiroMovesInsideEveryRating) {
  const io::Scenario sc = io::load_scenario("cogiro");
  const CablePlant plant = make_cable_plant(*sc.robot, sc.robot_drives);
  KeepSamples keep;
  const RobotSimulationResult r =
      simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, sc.robot_settings, keep);
  ASSERT_EQ(r.status, SimulationStatus::kCompleted);
  double current_rms = 0.0, speed = 0.0, torque = 0.0;
  const auto& current = r.limits[static_cast<std::size_t>(LimitKind::kMotorCurrent)];
  const auto& motor_speed = r.limits[static_cast<std::size_t>(LimitKind::kMotorSpeed)];
  const auto& gear_torque = r.limits[static_cast<std::size_t>(LimitKind::kGearTorque)];
  for (std::size_t w = 0; w < 8; ++w) {
    const DriveLimits& lim = sc.robot_drives[w].limits;
    ASSERT_TRUE(lim.current_nominal && motor_speed[w].limit && gear_torque[w].limit);
    current_rms = std::max(current_rms, current[w].rms / *lim.current_nominal);
    speed = std::max(speed, motor_speed[w].peak / *motor_speed[w].limit);
    torque = std::max(torque, gear_torque[w].peak / *gear_torque[w].limit);
  }
  std::printf(
      "[ cogiro computed torque: position error max %.2e m, orientation %.2e rad, tensions "
      "%.1f..%.1f N in [%.0f, %.0f]; of the ratings: RMS current %.3f, speed %.3f, gearbox "
      "torque %.3f ]\n",
      r.position_error_max.value, r.orientation_error_max.value, r.tension_min, r.tension_max,
      sc.robot->min_tension(), sc.robot->max_tension(), current_rms, speed, torque);
  for (const EventTrace& e : r.events) EXPECT_EQ(e.steps, 0);
  EXPECT_GE(r.tension_min, sc.robot->min_tension());
  EXPECT_LE(r.tension_max, sc.robot->max_tension());
  EXPECT_LT(current_rms, 0.9);
  EXPECT_LT(speed, 0.9);
  EXPECT_LT(torque, 0.5);
  EXPECT_LT(r.position_error_max.value, 1e-3);
  EXPECT_LT(r.orientation_error_max.value, 1e-3);
  EXPECT_LT(r.energy_residual_max, 2e-6 * r.energy_input);
  EXPECT_NEAR((keep.samples.back().pose.position - sc.trajectory.end_position()).norm(), 0.0, 1e-3);
}

// The built-in ipanema1 scenario: computed torque in pose space with the exact tension
// distribution, on catalogue drives; the same move under the winch PD law with feedforward.
TEST(RobotSimulation, ComputedTorqueKeepsTheTensionsInsideTheirBounds) {
  const io::Scenario sc = io::load_scenario("ipanema1");
  ASSERT_EQ(sc.robot_settings.controller.law, RobotControlLaw::kComputedTorque);
  const CablePlant plant = make_cable_plant(*sc.robot, sc.robot_drives);
  KeepSamples keep;
  const RobotSimulationResult r =
      simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, sc.robot_settings, keep);
  ASSERT_EQ(r.status, SimulationStatus::kCompleted);
  RobotSimulationSettings pd = sc.robot_settings;
  pd.controller.law = RobotControlLaw::kWinchPd;
  pd.controller.kp = WinchVector::Constant(8, 400.0);
  pd.controller.kv = WinchVector::Constant(8, 2.0);
  pd.controller.feedforward = true;
  KeepSamples keep_pd;
  const RobotSimulationResult p =
      simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, pd, keep_pd);
  std::printf(
      "[ ipanema1 computed torque: position error max %.2e m, orientation %.2e rad, tensions "
      "%.1f..%.1f N in [%.0f, %.0f]; winch PD + feedforward: %.2e m, %.2e rad, %.1f..%.1f N ]\n",
      r.position_error_max.value, r.orientation_error_max.value, r.tension_min, r.tension_max,
      sc.robot->min_tension(), sc.robot->max_tension(), p.position_error_max.value,
      p.orientation_error_max.value, p.tension_min, p.tension_max);
  EXPECT_GE(r.tension_min, sc.robot->min_tension());
  EXPECT_LE(r.tension_max, sc.robot->max_tension());
  EXPECT_EQ(r.events[0].steps, 0);  // no slack step
  EXPECT_LT(r.position_error_max.value, 2e-3);
  EXPECT_LT(r.orientation_error_max.value, 1e-3);
  EXPECT_LT(r.energy_residual_max, 2e-6 * r.energy_input);
  // the pose loop holds the orientation the winch loop lets drift
  EXPECT_LT(r.orientation_error_max.value, 0.1 * p.orientation_error_max.value);
  // what is left of the ledger is RK4's error: halving the step divides it by about 2^4
  RobotSimulationSettings half = sc.robot_settings;
  half.integrator.step /= 2;
  KeepSamples keep_half;
  const RobotSimulationResult h =
      simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, half, keep_half);
  std::printf("[ ledger residual %.2e J at %.2g s, %.2e J at %.2g s ]\n", r.energy_residual_max,
              sc.robot_settings.integrator.step, h.energy_residual_max, half.integrator.step);
  EXPECT_LT(h.energy_residual_max, r.energy_residual_max / 12);
}

TEST(RobotSimulation, BadSettingsAreRefusedByName) {
  const io::Scenario sc = io::load_scenario("greenhouse");
  const CablePlant plant = make_cable_plant(*sc.robot, sc.robot_drives);
  KeepSamples keep;
  RobotSimulationSettings s = sc.robot_settings;
  s.controller.kp(1) = 0.0;
  try {
    (void)simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, s, keep);
    FAIL() << "a zero gain was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("kp of winch 2"), std::string::npos) << e.what();
  }
  s = sc.robot_settings;
  s.output_period = 1.5e-3;
  EXPECT_THROW((void)simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, s, keep),
               InvalidArgument);
  s = sc.robot_settings;
  s.controller.law = RobotControlLaw::kComputedTorque;  // pose_kp 0
  EXPECT_THROW((void)simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance, s, keep),
               InvalidArgument);
  EXPECT_TRUE(keep.samples.empty());
}

// An interrupt right after a recorded sample stops at that very instant: the stop's row amends
// it, so the series never holds two rows with the same time (report refuses such a series).
TEST(RobotSimulation, AnInterruptNeverRepeatsARow) {
  const io::Scenario sc = io::load_scenario("greenhouse");
  const CablePlant plant = make_cable_plant(*sc.robot, sc.robot_drives);
  std::atomic<bool> stop{false};
  class StopAfter final : public RobotSampleSink {
   public:
    explicit StopAfter(std::atomic<bool>& flag) : flag_(flag) {}
    void write(const RobotSample& s) override {
      times.push_back(s.t);
      if (times.size() == 100) flag_ = true;
    }
    std::vector<double> times;

   private:
    std::atomic<bool>& flag_;
  } sink(stop);
  const RobotSimulationResult r = simulate_robot(*sc.robot, plant, sc.trajectory, sc.disturbance,
                                                 sc.robot_settings, sink, &stop);
  EXPECT_EQ(r.status, SimulationStatus::kInterrupted);
  ASSERT_GE(sink.times.size(), 100U);
  for (std::size_t k = 1; k < sink.times.size(); ++k) ASSERT_LT(sink.times[k - 1], sink.times[k]);
  EXPECT_EQ(r.samples_recorded, static_cast<long>(sink.times.size()));
  EXPECT_EQ(sink.times.back(), r.stop_time);
}

// The controller block of a robot scenario: the law's own keys, located errors otherwise.
TEST(RobotSimulation, ControlLawKeysAreCheckedAtTheirLine) {
  const std::string base(io::builtin_scenario_text("ipanema1"));
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      (void)io::parse_scenario(text, "s.yaml", "");
    } catch (const io::FileError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of(base), "");
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = base;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  EXPECT_THAT(error_of(replaced("law: computed_torque", "law: sliding_mode")),
              ::testing::HasSubstr("controller.law: unknown control law 'sliding_mode'"));
  EXPECT_THAT(error_of(replaced("  pose_kv: 100", "  pose_kv: 100\n  kp: 400")),
              ::testing::HasSubstr("controller.kp: not used by computed_torque"));
  EXPECT_THAT(error_of(replaced("  pose_kp: 2500", "  pose_kp: 0")),
              ::testing::HasSubstr("controller.pose_kp: must be > 0"));
  EXPECT_THAT(error_of(replaced("law: computed_torque", "law: winch_pd")),
              ::testing::HasSubstr("controller.pose_kp: only with law: computed_torque"));
  const std::string seed(io::builtin_scenario_text("cpr-a"));
  std::string text = seed;
  text.replace(text.find("  kp: 400"), 9, "  law: winch_pd\n  kp: 400");
  EXPECT_THAT(error_of(text),
              ::testing::HasSubstr("controller.law: for models run as the general"));
}

}  // namespace
