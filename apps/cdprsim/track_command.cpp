// track: a camera carrier following a moving object (docs/tracking.md).
#include "track_command.hpp"

#include <memory>

#include <fmt/core.h>

#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/scenario.hpp"
#include "confirm.hpp"
#include "exit_codes.hpp"
#include "interrupt.hpp"
#include "simulate_command.hpp"

namespace cdpr::cli {
namespace {

using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

// The summary keys of a tracking run: the motion limits beside the actuator limits, the view
// error, and the tracking block (docs/tracking.md sec. 6).
Json tracking_json(const io::TrackingScenario& scenario, const Tracker& tracker) {
  const TrackingSettings& s = scenario.settings;
  const TrackingStatistics& st = tracker.statistics();
  constexpr double kRel = 1e-9;
  const bool within = (st.v_peak.array() <= s.limits.v_max.array() * (1 + kRel)).all() &&
                      (st.a_peak.array() <= s.limits.a_max.array() * (1 + kRel)).all() &&
                      (st.j_peak.array() <= s.limits.j_max.array() * (1 + kRel)).all();
  Json out;
  out["limits"] = {{"v_max", vec(s.limits.v_max)},
                   {"a_max", vec(s.limits.a_max)},
                   {"j_max", vec(s.limits.j_max)}};
  out["view_error_max"] = st.view_error_max;
  out["tracking"] = {
      {"object", scenario.object_type},
      {"object_start_time_s", scenario.track.start_time()},
      {"object_end_time_s", scenario.track.end_time()},
      {"object_speed_max", scenario.track.max_speed()},
      {"floor_z", s.floor_z},
      {"placement",
       {{"height", s.placement.height},
        {"offset", Json::array({s.placement.offset.x(), s.placement.offset.y()})},
        {"box_min", vec(s.placement.box_min)},
        {"box_max", vec(s.placement.box_max)}}},
      {"gimbal",
       {{"rate_max", s.gimbal.v_max},
        {"accel_max", s.gimbal.a_max},
        {"jerk_max", s.gimbal.j_max},
        {"rate_peak", Json::array({st.pan_rate_peak, st.tilt_rate_peak})}}},
      {"period_s", s.period},
      {"step_points", st.step_points},
      {"view_error_max", st.view_error_max},
      {"t_view_error_max", st.t_view_error_max},
      {"view_error_rms", st.view_error_rms},
      {"lag_max", st.lag_max},
      {"t_lag_max", st.t_lag_max},
      {"lag_final", st.lag_final},
      {"target_speed_max", st.target_speed_max},
      {"target_faster_time_s", st.time_target_faster},
      {"reference_peak", {{"v", vec(st.v_peak)}, {"a", vec(st.a_peak)}, {"j", vec(st.j_peak)}}},
      {"within_limits", within}};
  return out;
}

}  // namespace

int run_track(const TrackOptions& options, Json* summary_out) {
  io::Scenario scenario = io::load_scenario(options.scenario);
  if (!scenario.tracking) {
    fmt::print(stderr,
               "cdprsim track: {}: no tracking block: this scenario has a fixed trajectory, run "
               "it with cdprsim simulate\n",
               io::escape_text(scenario.file));
    return kExitModelError;
  }
  const std::string out =
      options.out.empty() ? "cdprsim-out/" + io::safe_path_component(scenario.name) : options.out;
  if (!confirm_large_run(scenario.file, io::estimate_run(scenario), options.yes)) {
    return kExitConfirm;
  }
  const InterruptGuard interrupt;
  const io::TrackingScenario& tracking = *scenario.tracking;
  Tracker tracker(tracking.track, tracking.settings);
  RunExtras extras;
  extras.reference = &tracker;
  extras.columns = Tracker::column_names();
  extras.summary = [&] {
    tracker.finish();
    return tracking_json(tracking, tracker);
  };
  Json summary;
  const int code = run_scenario(scenario, "", out, options.force, &summary, 1, &extras);
  if (summary_out != nullptr) *summary_out = summary;
  if (summary.is_null()) return code;
  if (options.json) {
    fmt::print("{}\n", summary.dump(2));
  } else if (!options.quiet) {
    const Json& t = summary["tracking"];
    fmt::print(
        "{} ({} on {}): view error max {:.4f} rad (rms {:.4f}); lag max {:.3f} m at t = {:.2f} s, "
        "final {:.2e} m; carrier error max {:.3e} m; reference within its limits: {}\n",
        summary["scenario"].get<std::string>(), t["object"].get<std::string>(),
        summary["model"].get<std::string>(), t["view_error_max"].get<double>(),
        t["view_error_rms"].get<double>(), t["lag_max"].get<double>(), t["t_lag_max"].get<double>(),
        t["lag_final"].get<double>(), summary["carrier_error_max"].get<double>(),
        t["within_limits"].get<bool>() ? "yes" : "NO");
    if (t["target_faster_time_s"].get<double>() > 0) {
      fmt::print(
          "the object outran v_max for {:.2f} s (target speed up to {:.3f} m/s): the lag above "
          "is the distance it gained\n",
          t["target_faster_time_s"].get<double>(), t["target_speed_max"].get<double>());
    }
    fmt::print("results: {}/timeseries.csv, {}/summary.json\n", out, out);
  }
  return run_exit_code("track", code, summary, options.strict);
}

TrackCommand register_track_command(CLI::App& app) {
  auto options = std::make_shared<TrackOptions>();
  CLI::App* track = app.add_subcommand(
      "track", "A camera carrier following a moving object: online reference in the closed loop");
  track->add_option("SCENARIO", options->scenario, "Tracking scenario: built-in name or path")
      ->required();
  track->add_option("--out", options->out, "Output folder (default cdprsim-out/NAME)");
  track->add_flag("--json", options->json, "Print the summary as JSON");
  track->add_flag("--strict", options->strict, "Exit 5 if any event was flagged");
  track->add_flag("--force", options->force,
                  "Write into a non-empty --out folder that is not a cdprsim result");
  track->add_flag("--yes", options->yes,
                  "Run even when the estimate is very large (> 5e7 steps or > 1 GB)");
  return TrackCommand{track, [options] { return run_track(*options); }};
}

}  // namespace cdpr::cli
