// Tracking scenarios and the Tracker in the closed loop (docs/tracking.md): object tracks,
// placement, gimbal, the run's statistics, and located errors for bad `tracking` blocks.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/cdpr.hpp"
#include "cdpr/error.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/tracking/tracker.hpp"
#include "test_support/diagnostics.hpp"

namespace cdpr {
namespace {

using ::testing::HasSubstr;

constexpr const char* kFile = "track.yaml";

// A small valid tracking scenario; line numbers below count from its first line.
constexpr const char* kValid = R"(schema_version: 1
name: track-test
model: cpr-a
actuators:
  coefficients: {gv: 0.057, lv: 2.755, sv: 0.02, voltage_max: 48}
tracking:
  object:
    type: vehicle
    corners: [[1.0, 0.8], [1.6, 0.8], [1.6, 1.2]]
    speed: 0.3
    duration: 3
  placement:
    height: -0.5
    margin: 0.5
  limits:
    v_max: 0.4
    a_max: [1.0, 1.0, 0.5]
    j_max: 5
  gimbal:
    rate_max: 3
    accel_max: 20
    jerk_max: 200
controller:
  kp: 400
  kv: 2
  period: 1.0e-3
integrator:
  method: rk4
  step: 5.0e-4
duration: auto
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expect_error(const std::string& text, const std::string& path, int line,
                  const std::string& message) {
  std::vector<io::Diagnostic> errors;
  try {
    (void)io::parse_scenario(text, kFile, "");
    ADD_FAILURE() << "no error for " << path;
  } catch (const io::FileError& e) {
    errors = e.diagnostics();
  }
  (void)test::expect_diagnostic(errors, kFile, path, line, message);
}

TEST(TrackingScenario, ParsesTheBlock) {
  const io::Scenario s = io::parse_scenario(kValid, kFile, "");
  ASSERT_TRUE(s.tracking);
  EXPECT_EQ(s.tracking->object_type, "vehicle");
  const TrackingSettings& t = s.tracking->settings;
  EXPECT_DOUBLE_EQ(t.period, 1e-3);
  EXPECT_DOUBLE_EQ(t.floor_z, -1.5);  // the frame's lowest plane
  EXPECT_EQ(t.limits.a_max, Vec3(1.0, 1.0, 0.5));
  EXPECT_EQ(t.placement.box_min, Vec3(0.5, 0.5, -1.0));
  EXPECT_NEAR(s.settings.duration, 3.0 + io::kAutoSettleTime, 1e-12);
  // the precomputed twin starts where the tracker does
  const Tracker tracker(s.tracking->track, t);
  EXPECT_LT((s.trajectory.start_position() - tracker.start_position()).norm(), 1e-12);
}

TEST(TrackingScenario, BadInputIsLocated) {
  expect_error(replace(kValid, "    type: vehicle", "    type: boat"), "tracking.object.type", 8,
               "unknown or missing object type 'boat'");
  expect_error(replace(kValid, "    speed: 0.3", "    speed: -0.3"), "tracking.object.speed", 10,
               "> 0");
  expect_error(replace(kValid, "    a_max: [1.0, 1.0, 0.5]", "    a_max: [1.0, 0.0, 0.5]"),
               "tracking.limits.a_max", 17, "must be > 0 m/s^2");
  expect_error(replace(kValid, "    j_max: 5", "    jerk: 5"), "tracking.limits.jerk", 18,
               "unknown key");
  expect_error(replace(kValid, "    height: -0.5", "    height: -1.4"), "tracking.placement.height",
               13, "feasible box");
  expect_error(replace(kValid, "    margin: 0.5", "    margin: 1.2"), "tracking.placement.margin",
               14, "leaves no room");
  expect_error(replace(kValid, "  period: 1.0e-3", "  period: 0"), "controller.period", 26,
               "needs period > 0");
  expect_error(replace(kValid, "tracking:\n", "trajectory: {type: csv, file: x.csv}\ntracking:\n"),
               "trajectory", 6, "drop the trajectory");
  expect_error(replace(kValid, "    rate_max: 3", "    rate_max: fast"), "tracking.gimbal.rate_max",
               20, "");
}

// A recorded track: t[s], x[m], y[m] in any column order; a bad cell is named by file, line and
// column inside the scenario's error at tracking.object.file.
TEST(TrackingScenario, ReadsACsvTrack) {
  const auto dir = std::filesystem::temp_directory_path() / "cdpr-track-csv";
  std::filesystem::create_directories(dir);
  const auto write = [&](const char* name, const char* text) { std::ofstream(dir / name) << text; };
  write("good.csv", "y[m],t[s],x[m]\n1.0,0,1.2\n1.1,0.5,1.3\n1.1,2.0,1.6\n");
  write("bad.csv", "t[s],x[m],y[m]\n0,1.2,1.0\n0.5,1.3,fast\n");
  const std::string object =
      "    type: vehicle\n    corners: [[1.0, 0.8], [1.6, 0.8], [1.6, 1.2]]\n"
      "    speed: 0.3\n    duration: 3\n";
  const std::string csv = replace(kValid, object, "    type: csv\n    file: good.csv\n");
  const io::Scenario s = io::parse_scenario(csv, kFile, dir.string());
  ASSERT_TRUE(s.tracking);
  EXPECT_EQ(s.tracking->object_type, "csv");
  EXPECT_EQ(s.tracking->track.position(0.25), Vec2(1.25, 1.05));
  EXPECT_NEAR(s.settings.duration, 2.0 + io::kAutoSettleTime, 1e-12);
  try {
    (void)io::parse_scenario(replace(csv, "good.csv", "bad.csv"), kFile, dir.string());
    ADD_FAILURE() << "a bad cell was accepted";
  } catch (const io::FileError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    const io::Diagnostic& d = e.diagnostics().front();
    EXPECT_EQ(d.path, "tracking.object.file");
    EXPECT_EQ(d.line, 9);
    EXPECT_THAT(d.message, HasSubstr("bad.csv:3:3: y[m]: expected a finite number, got 'fast'"));
  }
  std::filesystem::remove_all(dir);
}

TEST(ObjectTrack, GeneratorsAreSeededAndStayInTheirArea) {
  PlayerTrackSpec spec;
  spec.area = FloorArea{Vec2(0.5, 0.5), Vec2(2.0, 1.5)};
  spec.start = Vec2(1.0, 1.0);
  spec.speed_min = 0.2;
  spec.speed_max = 1.0;
  spec.turn_min = 0.3;
  spec.turn_max = 1.0;
  spec.duration = 30;
  spec.seed = 11;
  const ObjectTrack a = player_track(spec), b = player_track(spec);
  EXPECT_EQ(a.points(), b.points());  // deterministic
  spec.seed = 12;
  EXPECT_NE(player_track(spec).points(), a.points());
  for (const Vec2& p : a.points()) {
    ASSERT_TRUE((p.array() >= spec.area.min.array()).all() &&
                (p.array() <= spec.area.max.array()).all());
  }
  EXPECT_LE(a.max_speed(), spec.speed_max * (1 + 1e-9));
  const ObjectTrack rows = row_track(0.5, 2.0, 0.6, 0.3, 3, 0.25, 1.0);
  EXPECT_NEAR(rows.end_time(), 3 * (1.5 / 0.25 + 1.0) + 2 * 0.3 / 0.25, 1e-12);
  EXPECT_EQ(rows.position(1e9), Vec2(2.0, 1.2));
  EXPECT_THROW((void)vehicle_track({Vec2(1, 1), Vec2(1, 1)}, 0.5, 10), InvalidArgument);
  EXPECT_THROW(ObjectTrack({0.0, 0.0}, {Vec2::Zero(), Vec2::Ones()}), InvalidArgument);
}

TEST(Tracker, PlacementClipsAndAimsTheGimbal) {
  PlacementRule rule{-0.5, Vec2(0.0, -0.3), Vec3(0.5, 0.5, -1.0), Vec3(2.0, 1.5, -0.3)};
  const PlacementTarget in = place(rule, Vec2(1.0, 1.0), Vec2(0.2, 0.1));
  EXPECT_EQ(in.position, Vec3(1.0, 0.7, -0.5));
  EXPECT_EQ(in.velocity, Vec3(0.2, 0.1, 0.0));
  EXPECT_FALSE(in.clipped);
  const PlacementTarget out = place(rule, Vec2(2.5, 0.6), Vec2(0.2, 0.1));
  EXPECT_EQ(out.position, Vec3(2.0, 0.5, -0.5));
  EXPECT_EQ(out.velocity, Vec3::Zero());  // held at the box on x and y
  EXPECT_TRUE(out.clipped);
  // the optical axis at (pan, tilt) sees a point along it with zero error
  const Vec3 camera(1.0, 1.0, -0.5);
  const double pan = 0.7, tilt = 0.4;
  EXPECT_NEAR(view_error(camera, pan, tilt, camera + 2.0 * optical_axis(pan, tilt)), 0.0, 1e-15);
  EXPECT_NEAR(view_error(camera, pan, -tilt, camera + optical_axis(pan + std::numbers::pi, tilt)),
              0.0, 1e-15);
  EXPECT_NEAR(view_error(camera, 0.0, 0.0, camera + Vec3(1.0, 0.0, -1.0)), std::numbers::pi / 4,
              1e-15);
}

// The whole loop: the online reference drives simulate(); a reachable object's target is
// reached and held, the limits hold at every step point, and the reference the run followed is
// the one the tracker makes alone (it does not depend on the carrier).
TEST(Tracker, RunsInTheClosedLoop) {
  const io::Scenario s = io::parse_scenario(replace(kValid, "duration: auto", "duration: 6"), kFile,
                                            "");  // the vehicle stops at 3 s
  Tracker tracker(s.tracking->track, s.tracking->settings);
  const SimulationResult r = simulate(*s.model, s.drives, s.trajectory, s.disturbance, s.settings,
                                      RunHooks{nullptr, nullptr, &tracker});
  tracker.finish();
  ASSERT_EQ(r.status, SimulationStatus::kCompleted);
  const TrackingStatistics& st = tracker.statistics();
  const MotionLimits& l = s.tracking->settings.limits;
  EXPECT_GT(st.step_points, 6000);
  EXPECT_TRUE((st.v_peak.array() <= l.v_max.array() * (1 + 1e-9)).all()) << st.v_peak;
  EXPECT_TRUE((st.a_peak.array() <= l.a_max.array() * (1 + 1e-9)).all()) << st.a_peak;
  EXPECT_TRUE((st.j_peak.array() <= l.j_max.array() * (1 + 1e-9)).all()) << st.j_peak;
  EXPECT_GT(st.v_peak.x(), 0.29);  // it moved with the vehicle (0.3 m/s)
  EXPECT_LT(st.lag_final, 1e-9);   // reached the stopped vehicle's target and held it
  const SimulationSample& last = r.samples.back();
  EXPECT_LT((last.position_ref - tracker.target(last.t).position).norm(), 1e-9);
  EXPECT_LT(st.view_error_max, 0.5);
  EXPECT_LT(r.statistics.carrier_error_max, 0.02);
  // at every recorded sample the run's reference is the precomputed twin's at the ticks
  double worst = 0.0;
  for (const SimulationSample& x : r.samples) {
    worst = std::max(worst, (x.position_ref - s.trajectory.sample(x.t).position).norm());
  }
  EXPECT_LT(worst, 1e-9);
  // the source's columns: object, target, pan, tilt, view error, lag
  EXPECT_EQ(Tracker::column_names().size(), 9U);
  EXPECT_DOUBLE_EQ(last.source_columns[0], s.tracking->track.position(last.t).x());
}

TEST(Tracker, AFasterObjectGivesABoundedReportedLag) {
  // a vehicle at 0.8 m/s on a 0.5 m/s carrier: one 1 m leg, then it stops
  const ObjectTrack track({0.0, 1.25, 10.0}, {Vec2(0.6, 1.0), Vec2(1.6, 1.0), Vec2(1.6, 1.0)});
  TrackingSettings settings;
  settings.placement =
      PlacementRule{-0.5, Vec2::Zero(), Vec3(0.5, 0.5, -1.0), Vec3(2.1, 1.5, -0.5)};
  settings.limits = MotionLimits{Vec3::Constant(0.5), Vec3::Constant(1.0), Vec3::Constant(5.0)};
  settings.gimbal = AxisLimits{3.0, 20.0, 200.0};
  settings.floor_z = -1.5;
  settings.period = 1e-3;
  Tracker tracker(track, settings);
  for (int k = 0; k <= 6000; ++k) {
    const double t = k * 1e-3;
    tracker.control_tick(t);
    const Vec3 p = tracker.sample(t).position;
    tracker.observe(t, p, Vec3::Zero());
  }
  tracker.finish();
  const TrackingStatistics& st = tracker.statistics();
  EXPECT_NEAR(st.time_target_faster, 1.25, 2e-3);
  // the speed deficit over the leg plus the start from rest (v/a + a/j at 0.8 m/s)
  EXPECT_GT(st.lag_max, 0.3 * 1.25);
  EXPECT_LT(st.lag_max, 0.3 * 1.25 + 0.8 * (0.5 + 0.2));
  EXPECT_LT(st.lag_final, 1e-9);
}

}  // namespace
}  // namespace cdpr
