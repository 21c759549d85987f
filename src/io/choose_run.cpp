// One actuator choice, from a task to its summary and folder (docs/choose.md).
#include "cdpr/io/choose_run.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "cdpr/io/csv_table.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/scenario_run.hpp"
#include "cdpr/io/workspace_results.hpp"
#include "cdpr/parallel.hpp"
#include "cdpr/version.hpp"

namespace cdpr::io {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kNotInCatalogue = "not in catalogue";
// Files of a choose folder (the summary first, so that it stops being a result at once).
constexpr std::string_view kStale[] = {"summary.json", "choices.csv"};

Json known(const std::optional<double>& v) { return v ? Json(*v) : Json(kNotInCatalogue); }
// The steady winding rise: "runaway" where none exists, "not in catalogue" without thermal data.
constexpr std::string_view kRunaway = "runaway";
Json rise_json(const ChoiceResult& r) {
  return r.thermal_runaway ? Json(kRunaway) : known(r.winding_rise_continuous);
}
std::string cell(const std::optional<double>& v) {
  return v ? fmt::format("{:.6g}", *v) : std::string(kNotInCatalogue);
}
Json events_list(unsigned bits) {
  Json list = Json::array();
  for (int k = 0; k < kNumEventKinds; ++k) {
    if ((bits & (1U << k)) != 0) list.push_back(event_name(k));
  }
  return list;
}

Json entry_json(const DriveCandidate& c, const ChoiceResult& r, int rank) {
  Json e;
  e["rank"] = rank;
  e["index"] = c.index;
  e["motor"] = c.motor_id;
  e["gearbox"] = c.gearbox_id.empty() ? Json(nullptr) : Json(c.gearbox_id);
  e["gear_ratio"] = r.gear_ratio;
  e["drum_radius"] = c.drum.radius;
  e["drum_inertia"] = c.drum.inertia;
  e["motor_power_W"] = known(c.motor_power);
  e["feasible"] = r.feasible;
  e["feasible_fraction"] = r.feasible_fraction;
  e["static_fraction"] = r.static_fraction;
  if (!r.feasible) e["rejected_by"] = r.rejected_by;
  e["failed"] = r.failed;
  e["workspace_binding"] = r.workspace_binding.empty() ? Json(nullptr) : Json(r.workspace_binding);
  e["duty"] = Json{{"status", r.duty_status},
                   {"events", events_list(r.duty_events)},
                   {"carrier_error_max_m", r.carrier_error_max},
                   {"carrier_error_rms_m", r.carrier_error_rms},
                   {"motor_torque_peak_Nm", r.motor_torque_peak},
                   {"motor_torque_rms_Nm", r.motor_torque_rms},
                   {"current_peak_A", r.current_peak},
                   {"current_rms_A", r.current_rms},
                   {"voltage_peak_V", r.voltage_peak},
                   {"kp_V_per_rad", r.kp.x()},
                   {"kv_V_s_per_rad", r.kv.x()}};
  if (r.pose_kp > 0.0) {  // the general plant: computed torque in pose space
    e["duty"].erase("kp_V_per_rad");
    e["duty"].erase("kv_V_s_per_rad");
    e["duty"]["pose_kp_per_s2"] = r.pose_kp;
    e["duty"]["pose_kv_per_s"] = r.pose_kv;
  }
  e["winding"] = Json{{"rise_one_run_K", known(r.winding_rise_run)},
                      {"rise_continuous_K", rise_json(r)},
                      {"temperature_max_degC", known(r.winding_temperature_max)}};
  e["mass_kg"] = known(r.drive_mass);
  e["motor_mass_kg"] = known(r.motor_mass);
  e["price_EUR"] = known(r.drive_price);
  e["at_the_rope"] = Json{{"force_per_ampere_N_per_A", r.rope_force_per_ampere},
                          {"continuous_force_N", r.rope_force_continuous},
                          {"no_load_speed_m_per_s", r.rope_speed_no_load},
                          {"reflected_rotor_mass_kg", r.reflected_mass}};
  return e;
}

void write_choices(const std::string& path, const std::vector<DriveCandidate>& candidates,
                   const std::vector<ChoiceResult>& results, const std::vector<int>& rank_of,
                   const std::set<int>& front) {
  std::string text =
      "index,rank,motor,gearbox,gear_ratio[-],drum_radius[m],drum_inertia[kg m^2],feasible,"
      "rejected_by,feasible_fraction[-],static_fraction[-],carrier_error_max[m],"
      "motor_torque_peak[N m],motor_torque_rms[N m],current_peak[A],voltage_peak[V],"
      "winding_rise_continuous[K],mass[kg],price[EUR],pareto\n";
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const DriveCandidate& c = candidates[k];
    const ChoiceResult& r = results[k];
    text += fmt::format(
        "{},{},{},{},{:.9g},{:.9g},{:.9g},{:d},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},"
        "{:.6g},{},{},{},{:d}\n",
        c.index, rank_of[k], csv_cell(c.motor_id),
        c.gearbox_id.empty() ? "direct" : csv_cell(c.gearbox_id), r.gear_ratio, c.drum.radius,
        c.drum.inertia, r.feasible ? 1 : 0, csv_cell(r.rejected_by), r.feasible_fraction,
        r.static_fraction, r.carrier_error_max, r.motor_torque_peak, r.motor_torque_rms,
        r.current_peak, r.voltage_peak,
        r.thermal_runaway ? std::string(kRunaway) : cell(r.winding_rise_continuous),
        cell(r.drive_mass), cell(r.drive_price), front.count(c.index) > 0 ? 1 : 0);
  }
  write_file(path, text);
}

// The best candidate of each motor (ranking order) and, between the lowest and the highest
// power class, what the data say at the rope (docs/choose.md sec. 6).
Json power_comparison(const std::vector<DriveCandidate>& candidates,
                      const std::vector<ChoiceResult>& results, const std::vector<int>& ranking,
                      Json& by_motor) {
  std::map<std::string, int> best;  // motor -> candidate index
  for (const int k : ranking) {
    const auto& c = candidates[static_cast<std::size_t>(k)];
    best.emplace(c.motor_id, k);
  }
  by_motor = Json::object();
  int low = -1, high = -1;
  for (const auto& [motor, k] : best) {
    const auto& c = candidates[static_cast<std::size_t>(k)];
    const auto& r = results[static_cast<std::size_t>(k)];
    by_motor[motor] = Json{{"best_index", k},
                           {"motor_power_W", known(c.motor_power)},
                           {"gearbox", c.gearbox_id.empty() ? Json(nullptr) : Json(c.gearbox_id)},
                           {"drum_radius", c.drum.radius},
                           {"feasible", r.feasible},
                           {"feasible_fraction", r.feasible_fraction},
                           {"rejected_by", r.feasible ? Json(nullptr) : Json(r.rejected_by)},
                           {"carrier_error_max_m", r.carrier_error_max}};
    if (!c.motor_power) continue;
    const auto power = [&](int i) { return *candidates[static_cast<std::size_t>(i)].motor_power; };
    if (low < 0 || *c.motor_power < power(low)) low = k;
    if (high < 0 || *c.motor_power > power(high)) high = k;
  }
  if (low < 0 || high < 0 || low == high) return nullptr;
  const auto side = [&](int k) {
    const auto& c = candidates[static_cast<std::size_t>(k)];
    const auto& r = results[static_cast<std::size_t>(k)];
    return Json{{"motor", c.motor_id},
                {"motor_power_W", *c.motor_power},
                {"gearbox", c.gearbox_id.empty() ? Json(nullptr) : Json(c.gearbox_id)},
                {"gear_ratio", r.gear_ratio},
                {"drum_radius", c.drum.radius},
                {"feasible", r.feasible},
                {"feasible_fraction", r.feasible_fraction},
                {"rejected_by", r.feasible ? Json(nullptr) : Json(r.rejected_by)},
                {"workspace_binding", r.workspace_binding},
                {"carrier_error_max_m", r.carrier_error_max},
                {"torque_constant_Nm_per_A", c.motor.torque_constant},
                {"speed_constant_rad_per_s_per_V", 1.0 / c.motor.back_emf_constant},
                {"rotor_inertia_kg_m2", c.motor.rotor_inertia},
                {"rope_force_per_ampere_N_per_A", r.rope_force_per_ampere},
                {"rope_force_continuous_N", r.rope_force_continuous},
                {"rope_speed_no_load_m_per_s", r.rope_speed_no_load},
                {"reflected_rotor_mass_kg", r.reflected_mass}};
  };
  const auto& rl = results[static_cast<std::size_t>(low)];
  const auto& rh = results[static_cast<std::size_t>(high)];
  const bool lower_wins =
      rl.feasible_fraction > rh.feasible_fraction ||
      (rl.feasible_fraction == rh.feasible_fraction && rl.feasible && !rh.feasible) ||
      (rl.feasible_fraction == rh.feasible_fraction && rl.feasible == rh.feasible &&
       rl.carrier_error_max < rh.carrier_error_max);
  return Json{{"lower_power", side(low)},
              {"higher_power", side(high)},
              {"lower_power_wins", lower_wins},
              {"criterion",
               "feasible fraction of the required box, then feasibility, then the "
               "duty run's carrier error"}};
}

}  // namespace

ChooseRun run_choose_task(const ChooseTask& task, const ChooseRunOptions& options) {
  const std::vector<DriveCandidate> candidates = enumerate_candidates(task, builtin_catalogue());
  if (!options.out_dir.empty()) {
    prepare_result_folder(options.out_dir, options.force, kStale);
    std::filesystem::remove_all(std::filesystem::path(options.out_dir) / "chosen");
  }

  // every candidate is a pure function of its index: any split over threads gives the same
  const int threads = cdpr::thread_count(options.threads);
  std::vector<ChoiceResult> results(candidates.size());
  std::atomic<bool> stopped{false};
  const auto interrupted = [&] { return options.stop != nullptr && options.stop->load(); };
  cdpr::parallel_for(candidates.size(), threads, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      if (interrupted()) {
        stopped.store(true);
        return;
      }
      results[k] = evaluate_candidate(task, candidates[k], 1);
    }
  });
  ChooseRun out;
  if (stopped.load() || interrupted()) {
    out.interrupted = true;
    return out;
  }
  const std::vector<int> ranking = rank_choices(results);
  const std::vector<int> front_list = pareto_front(results);
  const std::set<int> front(front_list.begin(), front_list.end());
  std::vector<int> rank_of(candidates.size());
  for (std::size_t r = 0; r < ranking.size(); ++r) {
    rank_of[static_cast<std::size_t>(ranking[r])] = static_cast<int>(r) + 1;
  }
  const bool any_feasible =
      !ranking.empty() && results[static_cast<std::size_t>(ranking[0])].feasible;

  Json summary;
  summary["cdprsim_version"] = kVersion;
  summary["kind"] = "choose";
  summary["task"] = task.name;
  summary["task_source"] = task.file;
  summary["description"] = task.description;
  summary["model"] = task.model.name;
  summary["control_law"] = task.general ? "computed_torque" : "winch_pd";
  summary["payload_mass_kg"] = Json::array({task.payload_min, task.payload_max});
  summary["required_box_m"] =
      task.required_box ? Json{{"min",
                                {task.required_box->first.x(), task.required_box->first.y(),
                                 task.required_box->first.z()}},
                               {"max",
                                {task.required_box->second.x(), task.required_box->second.y(),
                                 task.required_box->second.z()}}}
                        : Json("as_much_as_possible");
  summary["min_fraction"] = task.min_fraction;
  summary["v_max_m_per_s"] = task.v_max;
  summary["a_max_m_per_s2"] = task.a_max;
  summary["supply_voltage_V"] = task.supply_voltage;
  summary["resolution"] = task.resolution;
  summary["candidates"] = candidates.size();
  summary["feasible"] = std::count_if(results.begin(), results.end(),
                                      [](const ChoiceResult& r) { return r.feasible; });
  Json ranking_json = Json::array();
  for (std::size_t r = 0; r < ranking.size(); ++r) {
    const auto k = static_cast<std::size_t>(ranking[r]);
    ranking_json.push_back(entry_json(candidates[k], results[k], static_cast<int>(r) + 1));
  }
  summary["ranking"] = ranking_json;
  Json front_json = Json::array();
  for (const int k : front_list) {
    const auto& c = candidates[static_cast<std::size_t>(k)];
    const auto& r = results[static_cast<std::size_t>(k)];
    front_json.push_back(
        Json{{"index", k},
             {"motor", c.motor_id},
             {"gearbox", c.gearbox_id.empty() ? Json(nullptr) : Json(c.gearbox_id)},
             {"drum_radius", c.drum.radius},
             {"feasible_fraction", r.feasible_fraction},
             {"mass_kg", known(r.drive_mass)},
             {"price_EUR", known(r.drive_price)}});
  }
  summary["pareto_front"] = front_json;
  Json by_motor;
  summary["power_comparison"] = power_comparison(candidates, results, ranking, by_motor);
  summary["by_motor"] = by_motor;
  summary["chosen"] = any_feasible ? Json(ranking[0]) : Json(nullptr);
  summary["threads"] = threads;

  if (!options.out_dir.empty()) {
    const std::filesystem::path dir(options.out_dir);
    write_choices((dir / "choices.csv").string(), candidates, results, rank_of, front);
    Json files = Json{{"choices", "choices.csv"}, {"workspace", nullptr}, {"run", nullptr}};
    if (any_feasible) {
      // the chosen combination: its workspace (heavier payload) and its duty run
      const DriveCandidate& c = candidates[static_cast<std::size_t>(ranking[0])];
      const CandidateWorkspace cw(task, c, task.payload_max, threads);
      const CableRobot& robot = cw.robot;
      const WrenchWorkspaceOptions& wo = cw.options;
      const WrenchWorkspaceEvaluator evaluator(robot, wo);
      const WrenchWorkspaceResult ws = evaluate_wrench_workspace(robot, wo);
      const std::string ws_dir = (dir / "chosen" / "workspace").string();
      prepare_result_folder(ws_dir, false, {});
      Json source = Json{{"drives", "choose"},
                         {"candidate", c.index},
                         {"motor", c.motor_id},
                         {"gearbox", c.gearbox_id.empty() ? Json(nullptr) : Json(c.gearbox_id)},
                         {"speed_m_per_s", task.v_max},
                         {"acceleration_m_per_s2", task.a_max},
                         {"directions", "grid26"},
                         {"supply_voltage_V", task.supply_voltage}};
      (void)write_workspace_folder(ws_dir, "choose:" + task.name, robot, ws, evaluator, wo, source);
      const Scenario sc = candidate_scenario(task, c);
      const std::string run_dir = (dir / "chosen" / "run").string();
      if (sc.robot) {
        ScenarioRunOptions run;
        run.out_dir = run_dir;
        (void)run_scenario(sc, run);
      } else {
        RunFolder run(run_dir, sc);
        RunHooks hooks;
        hooks.sink = &run.sink();
        const SimulationResult result =
            simulate(*sc.model, sc.drives, sc.trajectory, sc.disturbance, sc.settings, hooks);
        (void)run.finish(result);
      }
      files["workspace"] = "chosen/workspace";
      files["run"] = "chosen/run";
    }
    summary["files"] = files;
    summary["status"] = "complete";
    write_file_atomic((dir / "summary.json").string(), summary.dump(2) + "\n");
  } else {
    summary["files"] = nullptr;
    summary["status"] = "complete";
  }
  out.any_feasible = any_feasible;
  out.threads = threads;
  out.candidates = candidates;
  out.results = std::move(results);
  out.ranking = ranking;
  out.front = front_list;
  out.summary = std::move(summary);
  return out;
}

}  // namespace cdpr::io
