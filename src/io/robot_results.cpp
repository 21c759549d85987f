// The result folder of a general robot's run: timeseries.csv and summary.json.
#include <cmath>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/scenario_run.hpp"
#include "cdpr/version.hpp"
#include "shortest_double.hpp"

namespace cdpr::io {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::string_view kStaleArray[] = {"summary.json", "repro.yaml"};

std::string in_dir(const std::string& dir, const char* name) {
  return (std::filesystem::path(dir) / name).string();
}

Json vec3(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json finite_or_null(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

char* put(char* out, double x) {
  *out++ = ',';
  return internal::shortest_double(out, x);
}

}  // namespace

std::string robot_timeseries_header(const CableRobot& robot) {
  std::string h =
      "t[s],x[m],y[m],z[m],roll[rad],pitch[rad],yaw[rad],x_ref[m],y_ref[m],z_ref[m],"
      "tilt[rad],orientation_error[rad],camera_x[m],camera_y[m],camera_z[m],camera_x_ref[m],"
      "camera_y_ref[m],camera_z_ref[m]";
  for (const std::string& w : robot.winch_names()) {
    h += fmt::format(",theta_{0}[rad],theta_ref_{0}[rad],u_{0}[V],i_{0}[A],M_{0}[N m]", w);
  }
  for (int c = 0; c < robot.num_cables(); ++c) h += ",F_" + robot.cable_name(c) + "[N]";
  h += ",energy_residual[J]";
  for (int e = 0; e < kNumEventKinds; ++e) h += fmt::format(",{}", event_name(e));
  return h;
}

// Formats each sample into the series file, shortest round-trip digits, no allocation a row.
class RobotRunFolder::Writer final : public RobotSampleSink {
 public:
  Writer(const std::string& dir, const CableRobot& robot)
      : file_(dir, "timeseries.csv"),
        // 25 bytes a number at most, 2 an event flag, the formatter's 48 bytes of scratch
        max_row_bytes_(
            static_cast<std::size_t>(18 + 5 * robot.num_winches() + robot.num_cables() + 1) * 25 +
            2 * kNumEventKinds + 64) {
    file_.write_line(robot_timeseries_header(robot));
  }

  void write(const RobotSample& s) override {
    char* out = file_.reserve(max_row_bytes_);
    out = internal::shortest_double(out, s.t);
    const Vec6 pose = xyz_rpy_from_pose(s.pose);
    for (int k = 0; k < 6; ++k) out = put(out, pose(k));
    for (int k = 0; k < 3; ++k) out = put(out, s.position_ref(k));
    out = put(out, s.tilt);
    out = put(out, s.orientation_error);
    for (int k = 0; k < 3; ++k) out = put(out, s.camera(k));
    for (int k = 0; k < 3; ++k) out = put(out, s.camera_ref(k));
    for (Eigen::Index i = 0; i < s.angles.size(); ++i) {
      out = put(out, s.angles(i));
      out = put(out, s.angles_ref(i));
      out = put(out, s.voltage(i));
      out = put(out, s.current(i));
      out = put(out, s.torques(i));
    }
    for (Eigen::Index c = 0; c < s.tensions.size(); ++c) out = put(out, s.tensions(c));
    out = put(out, s.energy_residual);
    for (int e = 0; e < kNumEventKinds; ++e) {
      *out++ = ',';
      *out++ = ((s.events >> e) & 1U) != 0 ? '1' : '0';
    }
    *out++ = '\n';
    file_.commit(out);
    file_.count_row();
  }

  SeriesInfo close() { return file_.close(); }

 private:
  SeriesFile file_;
  std::size_t max_row_bytes_;
};

RobotRunFolder::RobotRunFolder(std::string dir, const Scenario& scenario, bool force)
    : dir_((prepare_result_folder(dir, force, kStaleArray), std::move(dir))), scenario_(scenario) {
  write_file(in_dir(dir_, "model.yaml"), scenario.model_text);
  write_file(in_dir(dir_, "scenario.yaml"), scenario.text);
  writer_ = std::make_unique<Writer>(dir_, *scenario.robot);
}

RobotRunFolder::~RobotRunFolder() = default;

RobotSampleSink& RobotRunFolder::sink() noexcept { return *writer_; }

Json point_mass_comparison_json(const RobotSimulationResult& body,
                                const RobotSimulationResult& twin,
                                double hanging_point_deviation_max, double camera_deviation_max) {
  return {{"twin",
           "the carrier as a point mass at its hanging point (same mass, cables, drives, "
           "controller and reference)"},
          {"twin_position_error_max", twin.position_error_max.value},
          {"position_error_max", body.position_error_max.value},
          {"hanging_point_deviation_max", hanging_point_deviation_max},
          {"camera_deviation_max", camera_deviation_max},
          {"twin_tension_min", finite_or_null(twin.tension_min)},
          {"twin_tension_max", finite_or_null(twin.tension_max)}};
}

Json robot_summary_json(const Scenario& scenario, const RobotSimulationResult& result,
                        const Json& point_mass) {
  const CableRobot& robot = *scenario.robot;
  const double simulated = result.stop_time > 0.0 && result.status != SimulationStatus::kCompleted
                               ? result.stop_time - scenario.trajectory.start_time()
                               : scenario.robot_settings.duration;
  Json out;
  out["cdprsim_version"] = kVersion;
  out["kind"] = "robot";
  out["scenario"] = scenario.name;
  out["scenario_file"] = scenario.file;
  out["scenario_hash"] = text_hash(scenario.text);
  out["model"] = robot.name();
  out["model_hash"] = text_hash(scenario.model_text);
  out["dof"] = robot.dof();
  out["cables"] = robot.num_cables();
  out["winches"] = robot.num_winches();
  out["status"] = to_string(result.status);
  out["control_law"] = to_string(scenario.robot_settings.controller.law);
  // every figure below is over every step point, not over the recorded samples
  out["position_error_max"] = result.position_error_max.value;
  out["t_position_error_max"] = result.position_error_max.t;
  out["orientation_error_max"] = result.orientation_error_max.value;
  out["t_orientation_error_max"] = result.orientation_error_max.t;
  out["tilt_max"] = result.tilt_max.value;
  out["t_tilt_max"] = result.tilt_max.t;
  out["camera_error_max"] = result.camera_error_max.value;
  out["t_camera_error_max"] = result.camera_error_max.t;
  out["center_of_mass"] = vec3(robot.center_of_mass());
  out["voltage_max"] = result.voltage_max;
  out["current_max"] = result.current_max;
  out["tension_min"] = finite_or_null(result.tension_min);
  out["tension_max"] = finite_or_null(result.tension_max);
  out["tension_bounds"] = Json::array({robot.min_tension(), robot.max_tension()});
  Json events = events_json(result.events);
  const std::vector<std::string>& names = robot.winch_names();
  out["limits"] = actuator_limits_json(
      names, scenario.robot_drives,
      [&](LimitKind kind, int i) -> const LimitTrace& {
        return result.limits[static_cast<std::size_t>(kind)][static_cast<std::size_t>(i)];
      },
      result.windings, scenario.robot_settings.ambient_temperature, events);
  out["events"] = events;
  out["event_detail"] = event_detail_json(result.events);
  out["energy"] = {{"input_J", result.energy_input},
                   {"dissipated_J", result.energy_dissipated},
                   {"gear_loss_J", result.energy_gear_loss},
                   {"residual_max_J", result.energy_residual_max}};
  out["quaternion_norm_error_max"] = result.quaternion_norm_error_max;
  out["steps"] = result.integrator_steps;
  out["step_points"] = result.step_points;
  out["samples"] = result.samples_recorded;
  out["simulated_time_s"] = simulated;
  out["wall_time_s"] = result.wall_time_s;
  out["realtime_factor"] = result.wall_time_s > 0.0 ? simulated / result.wall_time_s : 0.0;
  if (result.status != SimulationStatus::kCompleted) {
    out["stop"] = {{"t", result.stop_time},
                   {"reason", result.stop_reason.empty() ? std::string(to_string(result.status))
                                                         : result.stop_reason}};
  }
  if (!point_mass.is_null()) out["point_mass_comparison"] = point_mass;
  return out;
}

Json RobotRunFolder::finish(const RobotSimulationResult& result, const Json& point_mass) {
  const SeriesInfo series = writer_->close();
  Json out = robot_summary_json(scenario_, result, point_mass);
  out["series"] = series_json(series);
  // last and atomic: a folder with a summary.json is complete
  write_file_atomic(in_dir(dir_, "summary.json"), out.dump(2) + "\n");
  return out;
}

}  // namespace cdpr::io
