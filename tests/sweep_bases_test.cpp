// Parameter studies on the bases beyond a simulate scenario (docs/sweep.md sec. 1.1): how the
// base's kind is known, key paths and metrics checked against that kind, and the table's
// invariants (identical for any thread count, after a resume and after merging shards) for
// every kind.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/choose_run.hpp"
#include "cdpr/io/cwu_scenario.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/sweep.hpp"
#include "cdpr/io/workspace_run.hpp"
#include "test_support/sweep_fixture.hpp"

namespace cdpr {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

using test::slurp;

class SweepBases : public test::SweepTest {
 protected:
  SweepBases() : SweepTest("sweep-bases") {}
  void SetUp() override {
    TempDirTest::SetUp();
    // the seed's CWU case shortened to a 30 mm lift in 0.6 s: its con and first variable
    // sector, a tenth of the cost
    std::string text(io::builtin_cwu_scenario_text("seed-two-cylinder"));
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"end_y: -0.335", "end_y: -0.785"},
          {"duration: 8.2", "duration: 0.6"},
          {"duration: 8.5", "duration: 0.7"}}) {
      const auto at = text.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      text.replace(at, from.size(), to);
    }
    write("cwu-short.yaml", text);
    // the nominal-power study cut to one motor, one drum, a 3^3 grid and a short duty move:
    // 6 candidates in 0.3 s
    std::string task(io::builtin_choose_task_text("nominal-power-study"));
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"task: nominal-power-study", "task: tiny-choice"},
          {"  - {radius: 0.05, inertia: 1.0e-3}\n", ""},
          {"  - {radius: 0.1, inertia: 2.0e-3}\n", ""},
          {"motors: [maxon-RE40-150W-48V-148877, "
           "maxon-EC90flat-400W-30V-607930]",
           "motors: [maxon-RE40-150W-48V-148877]"},
          {"waypoints: [[0.8, 0.6, -1.1], [1.8, 1.4, -0.4], [0.8, 1.4, "
           "-0.7], [0.8, 0.6, -1.1]]",
           "waypoints: [[1.0, 0.8, -0.9], [1.2, 0.9, -0.8]]"},
          {"resolution: 9", "resolution: 3"}}) {
      const auto at = task.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      task.replace(at, from.size(), to);
    }
    write("tiny-task.yaml", task);
  }
  io::Study study(const std::string& base, const std::string& body) const {
    const std::string path = write("study.yaml", "schema_version: 1\nbase: " + base + "\n" + body);
    return io::load_study(path);
  }
  std::string study_error(const std::string& base, const std::string& body) const {
    try {
      (void)study(base, body);
    } catch (const io::FileError& e) {
      return e.what();
    }
    return "";
  }

  // Every top-level key of a real summary is one summary_keys(kind) lists, and a study on base
  // (varying `parameter`) takes them all as metrics, but the timings, `status` and `events`
  // (the table's own columns).
  void expect_every_key_a_metric(const nlohmann::ordered_json& summary, io::SummaryKind kind,
                                 const std::string& base, const std::string& parameter) const {
    const auto keys = io::summary_keys(kind);
    std::string metrics;
    for (const auto& [key, value] : summary.items()) {
      EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << base << ": " << key;
      if (key == "threads" || key == "wall_time_s" || key == "points_per_s" || key == "status" ||
          key == "events") {
        continue;
      }
      metrics += (metrics.empty() ? "" : ", ") + key;
    }
    EXPECT_EQ(study_error(base, "parameters: {" + parameter + "}\nmetrics: [" + metrics + "]\n"),
              "");
  }
  // The table of s is the same on 1 and 2 threads, after an interruption and --resume, and
  // from 3 shards merged; index.json too (merged and whole). Returns the table.
  std::string expect_table_invariant(const io::Study& s) const {
    run(s, "one", 1);
    run(s, "two", 2);
    EXPECT_EQ(table("one"), table("two"));
    std::atomic<bool> stop{false};
    const io::SweepOutcome cut =
        run(s, "cut", 1, {}, false, &stop, [&](long done, long) { stop = done >= 1; });
    EXPECT_FALSE(cut.complete);
    const io::SweepOutcome resumed = run(s, "cut", 2, {}, true);
    EXPECT_TRUE(resumed.complete);
    EXPECT_EQ(resumed.resumed, cut.done);
    EXPECT_EQ(table("cut"), table("one"));
    std::vector<std::string> dirs;
    for (int i = 3; i >= 1; --i) {  // merged in any order
      run(s, "shard-" + std::to_string(i), 1, io::Shard{i, 3});
      dirs.push_back((dir_ / ("shard-" + std::to_string(i))).string());
    }
    EXPECT_TRUE(io::merge_sweeps(dirs, (dir_ / "merged").string()).complete);
    EXPECT_EQ(table("merged"), table("one"));
    EXPECT_EQ(slurp(dir_ / "merged/index.json"), slurp(dir_ / "one/index.json"));
    return table("one");
  }
};

// A CWU base is known by its built-in name, by its file's top-level keys or by `{cwu: FILE}`;
// a file of a kind no sweep runs is one error saying what it looks like.
TEST_F(SweepBases, CwuBaseIsToldByNameByKeysOrExplicitly) {
  const std::string body = "parameters: {load.mass: [0.064]}\nmetrics: [theta_total]\n";
  EXPECT_EQ(study("seed-two-cylinder", body).kind, io::StudyBaseKind::kCwu);
  EXPECT_EQ(study("cwu-short.yaml", body).kind, io::StudyBaseKind::kCwu);
  EXPECT_EQ(study("{cwu: cwu-short.yaml}", body).kind, io::StudyBaseKind::kCwu);
  EXPECT_EQ(study("cwu-short.yaml", body).base_file, (dir_ / "cwu-short.yaml").string());
  EXPECT_EQ(study("cpr-a", "parameters: {controller.kp: [400]}\nmetrics: [steps]\n").kind,
            io::StudyBaseKind::kSimulate);
  write("model.yaml", std::string(io::builtin_model_text("cpr-a")));
  EXPECT_THAT(study_error("model.yaml", body),
              HasSubstr(":2:7: base: " + (dir_ / "model.yaml").string() +
                        " is a model file: a study's base is"));
  // a CWU scenario named as a simulate base is refused by the scenario loader, in one line
  EXPECT_THAT(study_error("{simulate: cwu-short.yaml}", body),
              HasSubstr("base: the base scenario is not valid: "));
  EXPECT_THAT(study_error("{simulate: cwu-short.yaml}", body),
              HasSubstr("it looks like a CWU (winch) scenario file"));
  EXPECT_THAT(study_error("{cwu: a, simulate: b}", body), HasSubstr("base: name one base"));
  EXPECT_THAT(study_error("{cuw: a}", body), HasSubstr("base.cuw: unknown key"));
}

// Parameters are key paths in the CWU file (it names no model: `model.` is a missing key, as
// any other), metrics keys of a CWU summary.
TEST_F(SweepBases, CwuKeyPathsAndMetricsAreCheckedAgainstTheCwuKind) {
  EXPECT_THAT(study_error("cwu-short.yaml",
                          "parameters: {model.carrier.mass: [1]}\nmetrics: [theta_total]\n"),
              HasSubstr(":3:14: parameters.model.carrier.mass: no key 'model' under the document"));
  EXPECT_THAT(study_error("cwu-short.yaml",
                          "parameters: {winch.small_radiu: [1]}\nmetrics: [theta_total]\n"),
              HasSubstr("no key 'small_radiu' under 'winch'"));
  EXPECT_THAT(
      study_error("cwu-short.yaml", "parameters: {load.mass: [1]}\nmetrics: [carrier_error_max]\n"),
      HasSubstr("'carrier_error_max' is not a summary.json key of a CWU run"));
  EXPECT_THAT(
      study_error("cwu-short.yaml", "parameters: {load.mass: [1]}\nmetrics: [wall_time_s]\n"),
      HasSubstr("a timing of the machine"));
}

// A sampled design holds every draw in memory from the start: a design of more than 1e7 draws
// is refused at the study's line, before any is drawn (found by reading the fuzzed loader).
TEST_F(SweepBases, SampledDesignsOfTooManyDrawsAreRefused) {
  const std::string parameters =
      "parameters:\n  load.mass: {range: [0.05, 0.1]}\n  controller.kp: {range: [50, 100]}\n"
      "metrics: [theta_total]\n";
  EXPECT_THAT(study_error("cwu-short.yaml", parameters + "design: {type: latin_hypercube, samples: "
                                                         "5000001, seed: 1}\n"),
              HasSubstr(":7:9: design.samples: 5000001 samples of 2 parameters are 1e+07 draws"));
  EXPECT_EQ(study("cwu-short.yaml",
                  parameters + "design: {type: monte_carlo, samples: 5000000, seed: 1}\n")
                .runs(),
            5000000);
}

// Every top-level key of a real CWU summary is a metric a study may name (but the timing, and
// status and events, the table's own columns).
TEST_F(SweepBases, EveryCwuSummaryKeyIsAValidMetric) {
  for (const char* name : {"seed-two-cylinder", "multi-row"}) {
    io::CwuScenario scenario = io::load_cwu_scenario(name);
    scenario.settings.duration = 0.05;
    const auto summary = io::cwu_summary_json(scenario, io::run_cwu_scenario(scenario));
    expect_every_key_a_metric(summary, io::SummaryKind::kCwu, name, "load.mass: [0.064]");
  }
}

// The CWU table does not depend on threads, resumes or shards; a kept run is the folder `cdprsim
// cwu` writes, and its figures are the same scenario's run alone; a variant the loader refuses
// keeps its row.
TEST_F(SweepBases, CwuTableIsIdenticalForThreadsResumeAndShards) {
  const io::Study s = study("cwu-short.yaml",
                            "parameters:\n"
                            "  load.mass: [0, 0.064, 0.5]\n"
                            "  controller.kp: [50, 100]\n"
                            "metrics: [theta_total, load_error_max, energy.gear_loss_J, "
                            "limits.torque_limit.peak]\n"
                            "keep: [3]\n");
  const std::string t = expect_table_invariant(s);
  EXPECT_THAT(t, HasSubstr("run,load.mass,controller.kp,theta_total,load_error_max,"
                           "energy.gear_loss_J,limits.torque_limit.peak,status,events,message\n"
                           "0,0,50,,,,,invalid,,\"load.mass: must be > 0 kg"));
  EXPECT_THAT(t, HasSubstr("\n3,0.064,100,"));
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 7);
  const auto index = io::read_sweep_index((dir_ / "one").string());
  EXPECT_EQ(index["study"]["base_kind"], "cwu");
  EXPECT_EQ(index["status_counts"]["invalid"], 2);
  EXPECT_EQ(index["status_counts"]["completed"], 4);
  // the kept run: the cwu command's folder, with the figures of the variant run alone
  const fs::path kept = dir_ / "one/runs/run-000003";
  ASSERT_TRUE(fs::exists(kept / "timeseries.csv"));
  const auto summary = nlohmann::json::parse(slurp(kept / "summary.json"));
  const io::Variant v = io::make_variant(s, 3);
  const io::CwuScenario alone = io::parse_cwu_scenario(v.scenario_text, "v");
  EXPECT_EQ(alone.settings.load_mass, 0.064);
  EXPECT_EQ(alone.settings.controller.kp, 100.0);
  EXPECT_EQ(summary["theta_total"].get<double>(), io::run_cwu_scenario(alone).summary.theta_total);
  EXPECT_EQ(summary["winch_type"], "two_cylinder");
}

// A choose base: known by name, keys or `{choose: FILE}`; its parameters key paths in the task
// and (`model.`) in the model it names, its metrics keys of a choose summary.
TEST_F(SweepBases, ChooseBaseIsToldAndItsKeysChecked) {
  const std::string body = "parameters: {v_max: [0.4]}\nmetrics: [chosen]\n";
  EXPECT_EQ(study("nominal-power-study", body).kind, io::StudyBaseKind::kChoose);
  EXPECT_EQ(study("tiny-task.yaml", body).kind, io::StudyBaseKind::kChoose);
  EXPECT_EQ(study("{choose: tiny-task.yaml}", body).kind, io::StudyBaseKind::kChoose);
  EXPECT_EQ(study("tiny-task.yaml", body).model_name, "builtin:cpr-a");
  EXPECT_THAT(study_error("tiny-task.yaml", "parameters: {v_mx: [0.4]}\nmetrics: [chosen]\n"),
              HasSubstr(":3:14: parameters.v_mx: no key 'v_mx' under the document"));
  EXPECT_THAT(
      study_error("tiny-task.yaml", "parameters: {model.frame.dd: [2]}\nmetrics: [chosen]\n"),
      HasSubstr("no key 'dd' under 'frame' in the model builtin:cpr-a"));
  EXPECT_THAT(study_error("tiny-task.yaml", "parameters: {v_max: [0.4]}\nmetrics: [chosn]\n"),
              HasSubstr("'chosen'"));
  EXPECT_THAT(study_error("tiny-task.yaml", "parameters: {v_max: [0.4]}\nmetrics: [threads]\n"),
              HasSubstr("a timing of the machine"));
  // every key of a real choose summary is a metric (but the thread count)
  io::ChooseRunOptions options;
  options.threads = 1;
  const auto summary =
      io::run_choose_task(io::load_choose_task((dir_ / "tiny-task.yaml").string()), options)
          .summary;
  expect_every_key_a_metric(summary, io::SummaryKind::kChoose, "tiny-task.yaml", "v_max: [0.4]");
}

// The choose table does not depend on threads, resumes or shards; a kept run is the choose
// command's folder with the figures of the variant chosen alone; a refused variant keeps its row.
TEST_F(SweepBases, ChooseTableIsIdenticalForThreadsResumeAndShards) {
  const io::Study s = study("tiny-task.yaml",
                            "parameters:\n"
                            "  payload_mass[1]: [15, 40]\n"
                            "  v_max: [0, 0.2, 0.417]\n"
                            "metrics: [chosen, feasible, 'ranking[0].feasible_fraction', "
                            "'ranking[0].gearbox']\n"
                            "keep: [2]\n");
  const std::string t = expect_table_invariant(s);
  EXPECT_THAT(t, HasSubstr("run,payload_mass[1],v_max,chosen,feasible,ranking[0].feasible_fraction,"
                           "ranking[0].gearbox,status,events,message\n0,15,0,,,,,invalid,,"
                           "\"v_max: must be > 0"));
  EXPECT_THAT(t, HasSubstr("\n2,15,0.417,2,1,1,maxon-GP42C-26-203119,completed,,\n"));
  const auto index = io::read_sweep_index((dir_ / "one").string());
  EXPECT_EQ(index["study"]["base_kind"], "choose");
  EXPECT_EQ(index["status_counts"]["invalid"], 2);
  EXPECT_EQ(index["status_counts"]["completed"], 4);
  // the kept run: the choose command's folder, with the variant's own figures
  const fs::path kept = dir_ / "one/runs/run-000002";
  ASSERT_TRUE(fs::exists(kept / "choices.csv"));
  ASSERT_TRUE(fs::exists(kept / "chosen/run/summary.json"));
  const auto summary = nlohmann::json::parse(slurp(kept / "summary.json"));
  io::ChooseRunOptions options;
  options.threads = 2;
  const io::Variant v = io::make_variant(s, 2);
  const auto alone = io::run_choose_task(
      io::parse_choose_task(v.scenario_text, "v", dir_.string(), io::builtin_catalogue()), options);
  EXPECT_EQ(summary["ranking"].dump(), nlohmann::json(alone.summary["ranking"]).dump());
}

// A workspace base is the mapping {workspace: MODEL, ...} of the workspace command's settings:
// its parameters are those settings and (`model.`) the model's keys; its metrics keys of a
// workspace summary; its settings checked by the command's own checks.
TEST_F(SweepBases, WorkspaceBaseIsItsSettingsAndItsModel) {
  const std::string body = "parameters: {resolution: [3]}\nmetrics: [fraction.static]\n";
  const io::Study s = study("{workspace: cpr-a, resolution: 4}", body);
  EXPECT_EQ(s.kind, io::StudyBaseKind::kWorkspace);
  EXPECT_EQ(s.base_file, "builtin:cpr-a");
  EXPECT_THAT(study_error("{workspace: cpr-a}", body),
              HasSubstr(":3:14: parameters.resolution: no key 'resolution' under the document in "
                        "the workspace base (keys: workspace)"));
  EXPECT_THAT(
      study_error("{workspace: cpr-a, resolution: 1}", body),
      HasSubstr(":2:7: base: the base workspace is not valid: --resolution must be 2..201"));
  EXPECT_THAT(study_error("{workspace: cpr-a, resolutin: 4}", body),
              HasSubstr("base.resolutin: unknown key"));
  EXPECT_THAT(study_error("{workspace: cpr-a, scenario: cpr-b}", body),
              HasSubstr("scenario 'paper-cpr-b' runs model 'cpr-b', not 'cpr-a'"));
  EXPECT_THAT(study_error("{cwu: x, resolution: 4}", body),
              HasSubstr("base.resolution: a setting of a workspace base"));
  EXPECT_THAT(study_error("{workspace: cpr-a, resolution: 4}",
                          "parameters: {workspace: [cpr-b]}\nmetrics: [fraction.static]\n"),
              HasSubstr("not a parameter of a workspace base"));
  EXPECT_THAT(study_error("{workspace: cpr-a, resolution: 4}",
                          "parameters: {resolution: [3]}\nmetrics: [points_per_s]\n"),
              HasSubstr("a timing of the machine"));
  EXPECT_THAT(study_error("{workspace: cpr-a, resolution: 4}",
                          "parameters: {resolution: [3]}\nmetrics: [fractions]\n"),
              HasSubstr("not a summary.json key of a workspace run (did you mean 'fraction'?)"));
  // every key of a real workspace summary is a metric (but the timings)
  io::WorkspaceSetup setup;
  io::WorkspaceRequest request;
  request.model = "cpr-a";
  request.scenario = "cpr-a-maxon";
  request.resolution = 3;
  io::prepare_workspace(request, setup);
  const auto summary = io::run_workspace(setup, "", false, nullptr).summary;
  expect_every_key_a_metric(summary, io::SummaryKind::kWorkspace,
                            "{workspace: cpr-a, scenario: cpr-a-maxon, resolution: 3}",
                            "model.carrier.mass: [20]");
}

// The workspace table does not depend on threads, resumes or shards; model keys vary the
// scenario's model; a kept run is the workspace command's folder with the figures of the same
// settings run alone; a setting the command refuses keeps its row (invalid, at its parameter).
TEST_F(SweepBases, WorkspaceTableIsIdenticalForThreadsResumeAndShards) {
  const io::Study s = study("{workspace: cpr-a, scenario: cpr-a-maxon, resolution: 4, v_max: 0.2}",
                            "parameters:\n"
                            "  model.carrier.mass: [10, 40]\n"
                            "  resolution: [1, 3, 4]\n"
                            "metrics: [fraction.actuator, fraction.static, volume_m3.actuator, "
                            "points]\n"
                            "keep: [5]\n");
  const std::string t = expect_table_invariant(s);
  EXPECT_THAT(t, HasSubstr("run,model.carrier.mass,resolution,fraction.actuator,fraction.static,"
                           "volume_m3.actuator,points,status,events,message\n0,10,1,,,,,invalid,,"
                           "\"resolution: --resolution must be 2..201"));
  EXPECT_THAT(t, HasSubstr("\n5,40,4,"));
  EXPECT_THAT(t, HasSubstr(",64,completed,,\n"));
  const auto index = io::read_sweep_index((dir_ / "one").string());
  EXPECT_EQ(index["study"]["base_kind"], "workspace");
  EXPECT_EQ(index["status_counts"]["invalid"], 2);
  EXPECT_EQ(index["status_counts"]["completed"], 4);
  const fs::path kept = dir_ / "one/runs/run-000005";
  ASSERT_TRUE(fs::exists(kept / "points.csv"));
  const auto summary = nlohmann::json::parse(slurp(kept / "summary.json"));
  const io::Variant v = io::make_variant(s, 5);
  io::WorkspaceSetup setup;
  io::prepare_workspace(io::workspace_request(s, v, 5), setup);
  const auto alone = io::run_workspace(setup, "", false, nullptr).summary;
  EXPECT_EQ(summary["fraction"].dump(), nlohmann::json(alone["fraction"]).dump());
  EXPECT_EQ(summary["points"], 64);
  // the heavier carrier changes the static workspace: the model keys reached the scenario's model
  io::WorkspaceSetup light;
  io::prepare_workspace(io::workspace_request(s, io::make_variant(s, 2), 2), light);
  EXPECT_NE(nlohmann::json(io::run_workspace(light, "", false, nullptr).summary["fraction"]).dump(),
            summary["fraction"].dump());
}

}  // namespace
}  // namespace cdpr
