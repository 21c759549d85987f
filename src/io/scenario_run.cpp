// One scenario run to its summary, with or without a result folder (simulate, sweep).
#include "cdpr/io/scenario_run.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "cdpr/dynamics/cable_plant.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/sim/robot_simulation.hpp"
#include "cdpr/sim/simulator.hpp"

namespace cdpr::io {
namespace {

using Json = nlohmann::ordered_json;

// Forwards the samples to the folder (if any), the caller's callback and a second sink (if
// any): the 3-DOF run's copy for the constant-drum comparison, or a hanging carrier's twin track.
template <typename Sink, typename Sample>
class Tee final : public Sink {
 public:
  Tee(Sink* out, const std::function<void(double)>& on_sample, Sink* also)
      : out_(out), on_sample_(on_sample), also_(also) {}
  void write(const Sample& sample) override {
    if (out_ != nullptr) out_->write(sample);
    if (on_sample_) on_sample_(sample.t);
    if (also_ != nullptr) also_->write(sample);
  }

 private:
  Sink* out_;
  const std::function<void(double)>& on_sample_;
  Sink* also_;
};

// Keeps every sample: only when the constant-drum comparison needs the whole run (that
// scenario's memory grows with its length).
class KeepSink final : public SampleSink {
 public:
  explicit KeepSink(std::vector<SimulationSample>& out) : out_(out) {}
  void write(const SimulationSample& sample) override { out_.push_back(sample); }

 private:
  std::vector<SimulationSample>& out_;
};

// The twin's positions at the recorded instants, then the body's deviation from them: the
// twin runs first, so memory holds one position a sample.
class TwinTrack final : public RobotSampleSink {
 public:
  void write(const RobotSample& s) override {
    if (comparing) {
      if (next_ < path_.size()) {
        a_max = std::max(a_max, (s.pose.position - path_[next_]).norm());
        // where the camera would be on the twin's path at rest orientation: A_twin + R_rest c
        const Vec3 rest = path_[next_] + (s.camera_ref - s.position_ref);
        camera_max = std::max(camera_max, (s.camera - rest).norm());
      }
      ++next_;
    } else {
      path_.push_back(s.pose.position);
    }
  }
  bool comparing{false};
  double a_max{0.0};       ///< max |A - A_twin| over the samples [m]
  double camera_max{0.0};  ///< max |camera - (A_twin + R_rest c)| [m]

 private:
  std::vector<Vec3> path_;
  std::size_t next_{0};
};

class DiscardSink final : public SampleSink {
 public:
  void write(const SimulationSample& /*sample*/) override {}
};

ScenarioRunResult run_point_mass(Scenario scenario, const ScenarioRunOptions& options) {
  ScenarioRunResult out;
  if (scenario.tracking && options.reference == nullptr) {
    throw InvalidArgument("scenario '" + scenario.name +
                          "' has a tracking block: its reference comes from the tracker, run it "
                          "with cdprsim track");
  }
  const RobotModel& model = *scenario.model;
  const SimulationSettings& s = scenario.settings;
  const double check_period = s.controller.period > 0 ? s.controller.period : s.output_period;
  // The check is physical, so it uses the exact map whatever the run's mapping: under the
  // seed's adapted map the tensions are the map's artefact and are flagged per step instead.
  RequiredTension need;
  const auto issue =
      check_trajectory(model, scenario.drives, MomentMapping::kExact, scenario.trajectory,
                       scenario.disturbance, check_period, s.duration, &need, options.stop);
  scenario.reference_tension = need;
  if (issue && issue->interrupted) {
    out.status = SimulationStatus::kInterrupted;
    out.stop_time = issue->t;
    out.interrupted_in_check = true;
    return out;
  }
  if (issue) {
    out.refused = ReferenceRefusal{issue->t, issue->position, issue->reason};
    return out;
  }
  std::optional<RunFolder> folder;
  if (!options.out_dir.empty()) {
    folder.emplace(options.out_dir, scenario, options.force, options.source_columns);
  }
  // the constant-drum comparison is sample by sample: that scenario keeps its samples
  std::vector<SimulationSample> kept;
  SimulationResult result;
  {
    KeepSink keep(kept);
    Tee<SampleSink, SimulationSample> sink(folder ? &folder->sink() : nullptr, options.on_sample,
                                           scenario.compare_constant_drums ? &keep : nullptr);
    result = simulate(model, scenario.drives, scenario.trajectory, scenario.disturbance, s,
                      RunHooks{&sink, options.stop, options.reference});
  }
  result.samples = std::move(kept);
  // repeat: run the same (deterministic) simulation again and report the median wall time,
  // so a timing is not that of a cold process
  std::vector<double> walls{result.wall_time_s};
  for (int k = 1; k < options.repeat && options.reference == nullptr &&
                  result.status != SimulationStatus::kInterrupted;
       ++k) {
    DiscardSink discard;
    walls.push_back(simulate(model, scenario.drives, scenario.trajectory, scenario.disturbance, s,
                             RunHooks{&discard, options.stop})
                        .wall_time_s);
  }
  std::sort(walls.begin(), walls.end());
  result.wall_time_s = walls[walls.size() / 2];
  const Json comparison = result.status == SimulationStatus::kInterrupted
                              ? Json()
                              : constant_drum_comparison(scenario, result);  // null unless asked
  const Json extra = options.extra_summary ? options.extra_summary() : Json();
  if (folder) {
    out.summary = folder->finish(result, comparison, extra);
  } else {
    out.summary = summary_json(scenario, result, comparison);
    if (!extra.is_null()) out.summary.merge_patch(extra);
    if (result.status == SimulationStatus::kInterrupted && !out.summary.contains("stop")) {
      out.summary["stop"] = {{"t", result.stop_time},
                             {"reason", "interrupted (SIGINT or SIGTERM)"}};
    }
  }
  out.status = result.status;
  out.stop_time = result.stop_time;
  out.blow_up_time = result.blow_up_time;
  out.stop_reason = result.stop_reason;
  return out;
}

ScenarioRunResult run_robot(const Scenario& scenario, const ScenarioRunOptions& options) {
  ScenarioRunResult out;
  const CableRobot& robot = *scenario.robot;
  const CablePlant plant = make_cable_plant(robot, scenario.robot_drives);
  // the reference must stay inside the frame box: checked at every control instant
  const RobotSimulationSettings& s = scenario.robot_settings;
  const double period = s.controller.period > 0 ? s.controller.period : s.output_period;
  const long n = static_cast<long>(std::ceil(s.duration / period - 1e-9));
  const Box& box = robot.box();
  for (long k = 0; k <= n; ++k) {
    const double t =
        scenario.trajectory.start_time() + std::min(static_cast<double>(k) * period, s.duration);
    if (options.stop != nullptr && (k & 4095) == 0 && options.stop->load()) {
      out.status = SimulationStatus::kInterrupted;
      out.stop_time = t;
      out.interrupted_in_check = true;
      return out;
    }
    const Vec3 p = scenario.trajectory.sample(t).position;
    if (p.x() < 0 || p.x() > box.d || p.y() < 0 || p.y() > box.s || p.z() < -box.v || p.z() > 0) {
      out.refused = ReferenceRefusal{t, p, "the reference leaves the workspace box"};
      return out;
    }
  }
  std::optional<RobotRunFolder> folder;
  if (!options.out_dir.empty()) folder.emplace(options.out_dir, scenario, options.force);
  // a hanging carrier runs next to its point-mass twin: what the swing changes
  std::optional<TwinTrack> twin;
  RobotSimulationResult twin_result;
  if (robot.hanging_point()) {
    twin.emplace();
    const CableRobot point = robot.point_mass_twin();
    const CablePlant twin_plant = make_cable_plant(point, scenario.robot_drives);
    twin_result = simulate_robot(point, twin_plant, scenario.trajectory, scenario.disturbance, s,
                                 *twin, options.stop);
    twin->comparing = true;
  }
  RobotSimulationResult result;
  {
    Tee<RobotSampleSink, RobotSample> sink(folder ? &folder->sink() : nullptr, options.on_sample,
                                           twin ? &*twin : nullptr);
    result = simulate_robot(robot, plant, scenario.trajectory, scenario.disturbance, s, sink,
                            options.stop);
  }
  const Json comparison =
      twin && twin_result.status == SimulationStatus::kCompleted
          ? point_mass_comparison_json(result, twin_result, twin->a_max, twin->camera_max)
          : Json();
  out.summary = folder ? folder->finish(result, comparison)
                       : robot_summary_json(scenario, result, comparison);
  out.status = result.status;
  out.stop_time = result.stop_time;
  out.stop_reason = result.stop_reason;
  return out;
}

}  // namespace

ScenarioRunResult run_scenario(Scenario scenario, const ScenarioRunOptions& options) {
  if (scenario.robot) return run_robot(scenario, options);
  return run_point_mass(std::move(scenario), options);
}

}  // namespace cdpr::io
