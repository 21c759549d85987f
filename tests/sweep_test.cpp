// Parameter studies: the study file's checks, the designs, the variants, and the table's
// invariants (identical for any thread count, after a resume and after merging shards).
#include "cdpr/io/sweep.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/error.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/io/scenario_run.hpp"
#include "test_support/sweep_fixture.hpp"

namespace cdpr {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

using test::slurp;

class Sweep : public test::SweepTest {
 protected:
  Sweep() : SweepTest("sweep") {}
  void SetUp() override {
    TempDirTest::SetUp();
    // the paper case, shortened to 0.3 s: the same code paths at a tenth of the cost
    std::string text(io::builtin_scenario_text("cpr-a"));
    const auto at = text.find("duration: 3.5");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 13, "duration: 0.3");
    write("short.yaml", text);
  }
  // A study of `body` (after schema_version and base) on the short paper case.
  io::Study study(const std::string& body, const std::string& base = "short.yaml") const {
    const std::string path = write("study.yaml", "schema_version: 1\nbase: " + base + "\n" + body);
    return io::load_study(path);
  }
  // The message of the FileError loading the study throws, or "".
  std::string study_error(const std::string& body) const {
    try {
      (void)study(body);
    } catch (const io::FileError& e) {
      return e.what();
    }
    return "";
  }

  static constexpr const char* kMassKp =
      "parameters:\n"
      "  model.carrier.mass: [18.0, 22.0]\n"
      "  controller.kp: {range: [300, 500], count: 3}\n"
      "metrics: [carrier_error_max, tension_min, energy.gear_loss_J]\n";
};

TEST(SweepKeyPath, StepsOfKeysAndIndices) {
  const auto steps = io::parse_key_path("winches[2].radius");
  ASSERT_EQ(steps.size(), 3U);
  EXPECT_EQ(steps[0].key, "winches");
  EXPECT_EQ(steps[1].index, 2);
  EXPECT_EQ(steps[2].key, "radius");
  EXPECT_EQ(io::parse_key_path("disturbance.amplitude[1]").size(), 3U);
  EXPECT_EQ(io::parse_key_path("a[0][1]").size(), 3U);
  for (const char* bad : {"", "a..b", "a.", "a[", "a[]", "a[x]", "a[1]b", ".a"}) {
    EXPECT_THROW((void)io::parse_key_path(bad), InvalidArgument) << bad;
  }
}

// The keys a summary may hold include every key it must hold.
TEST(SweepSummaryKeys, IncludeTheRequiredOnes) {
  for (const auto kind : {io::SummaryKind::kSimulate, io::SummaryKind::kRobot}) {
    const auto all = io::summary_keys(kind);
    for (const std::string_view key : io::required_summary_keys(kind)) {
      EXPECT_NE(std::find(all.begin(), all.end(), key), all.end()) << key;
    }
  }
}

TEST(SweepShard, SlicesCoverEveryRunOnce) {
  for (const long runs : {1L, 7L, 100L}) {
    for (const int count : {1, 3, 8}) {
      long next = 0;
      for (int i = 1; i <= count; ++i) {
        const io::Shard shard{i, count};
        EXPECT_EQ(shard.first(runs), next);
        EXPECT_GE(shard.end(runs), shard.first(runs));
        next = shard.end(runs);
      }
      EXPECT_EQ(next, runs);
    }
  }
  EXPECT_EQ(io::parse_shard("2/8").index, 2);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/3", "1/3/4"}) {
    EXPECT_THROW((void)io::parse_shard(bad), InvalidArgument) << bad;
  }
}

TEST_F(Sweep, StudyErrorsNameFileLineColumnAndKey) {
  const std::string file = (dir_ / "study.yaml").string();
  EXPECT_THAT(study_error(std::string(kMassKp) + "colour: red\n"),
              HasSubstr(file + ":7:1: colour: unknown key"));
  EXPECT_THAT(study_error("parameters:\n  controller.kq: [1, 2]\nmetrics: [steps]\n"),
              HasSubstr(file + ":4:3: parameters.controller.kq: no key 'kq' under 'controller'"));
  EXPECT_THAT(study_error("parameters:\n  model.carrier.mas: [1, 2]\nmetrics: [steps]\n"),
              HasSubstr(":4:3: parameters.model.carrier.mas: no key 'mas' under 'carrier' in the "
                        "model builtin:cpr-a"));
  EXPECT_THAT(study_error("parameters:\n  trajectory.end[3]: [1, 2]\nmetrics: [steps]\n"),
              HasSubstr("parameters.trajectory.end[3]: index 3 is past the end"));
  EXPECT_THAT(study_error("parameters:\n  trajectory: [1, 2]\nmetrics: [steps]\n"),
              HasSubstr("is a mapping: name one of its values"));
  EXPECT_THAT(study_error("parameters:\n  controller.kp: [1, 2]\nmetrics: [carrier_eror_max]\n"),
              HasSubstr(":5:11: metrics[0]: 'carrier_eror_max' is not a summary.json key of a "
                        "3-DOF run (did you mean 'carrier_error_max'?)"));
  EXPECT_THAT(study_error("parameters:\n  controller.kp: [1, 2]\nmetrics: [wall_time_s]\n"),
              HasSubstr("is a timing of the machine"));
  EXPECT_THAT(study_error("parameters:\n  controller.kp: [1, 2]\nmetrics: [status]\n"),
              HasSubstr("metrics[0]: 'status' is a column of every table"));
  EXPECT_THAT(study_error("parameters:\n  model: [cpr-a]\nmetrics: [model]\n"),
              HasSubstr("'model' is a parameter's column"));
  EXPECT_THAT(study_error("parameters:\n  controller.kp: {range: [1, 2]}\nmetrics: [steps]\n"),
              HasSubstr("parameters.controller.kp.count: missing required key"));
  EXPECT_THAT(study_error("parameters:\n  controller.kp: [1, 2]\nmetrics: [steps]\nkeep: [2]\n"),
              HasSubstr("keep[0]: no run 2 (runs 0 to 1)"));
  EXPECT_THAT(study_error("design: {type: sobol}\nparameters:\n  controller.kp: [1]\nmetrics: "
                          "[steps]\n"),
              HasSubstr("unknown design 'sobol'"));
  EXPECT_THAT(study_error("parameters:\n  controller.kp: {distribution: normal, mean: 400, sd: "
                          "-1, count: 2, seed: 1}\nmetrics: [steps]\n"),
              HasSubstr("parameters.controller.kp.sd: must be > 0"));
  EXPECT_THAT(study_error("parameters:\n  controller.kp: [1, 2]\n  controller.kp: [3]\nmetrics: "
                          "[steps]\n"),
              HasSubstr("duplicate"));
  // a base that does not exist, and a base that is not valid
  EXPECT_THAT(study_error("parameters: {controller.kp: [1]}\nmetrics: [steps]\n").empty(), true);
  try {
    (void)study("parameters: {controller.kp: [1]}\nmetrics: [steps]\n", "nowhere.yaml");
    ADD_FAILURE() << "a missing base was accepted";
  } catch (const io::FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr(":2:7: base: the base scenario is not valid"));
  }
}

// Malformed studies are FileErrors, never another exception or a crash.
TEST_F(Sweep, MalformedStudiesAreFileErrors) {
  const char* bodies[] = {
      "parameters: [controller.kp]\nmetrics: [steps]\n",
      "parameters: {? [a, b] : [1]}\nmetrics: [steps]\n",
      "parameters: {controller.kp: {range: [1]}}\nmetrics: [steps]\n",
      "parameters: {controller.kp: {range: [a, b], count: 2}}\nmetrics: [steps]\n",
      "parameters: {controller.kp: {range: [1, 2], count: 1e9}}\nmetrics: [steps]\n",
      "parameters: {controller.kp: {range: [2, 1], count: 2}}\nmetrics: [steps]\n",
      "parameters: {controller.kp: [[1, 2]]}\nmetrics: [steps]\n",
      "parameters: {controller.kp: []}\nmetrics: [steps]\n",
      "parameters: {controller.kp: {values: [1]}}\nmetrics: [steps]\n",
      "parameters: {controller.kp: {distribution: cauchy, count: 2, seed: 1}}\nmetrics: [steps]\n",
      "parameters: {controller.kp: [1]}\nmetrics: {a: 1}\n",
      "parameters: {controller.kp: [1]}\nmetrics: [[steps]]\n",
      "parameters: {controller.kp: [1]}\nmetrics: [steps.]\n",
      "parameters: {controller.kp: [1]}\nmetrics: [steps]\nkeep: all\n",
      "parameters: {controller.kp: [1]}\nmetrics: [steps]\ndesign: {type: latin_hypercube}\n",
      "parameters: {controller.kp: [1]}\nmetrics: [steps]\ndesign: [grid]\n",
      "parameters: {'controller..kp': [1]}\nmetrics: [steps]\n",
      "parameters: {controller.kp[0]: [1]}\nmetrics: [steps]\n",
      "parameters: {model.: [1]}\nmetrics: [steps]\n",
      "parameters: {schema_version: [1]}\nmetrics: [steps]\n",
      "parameters:\n  controller.kp: [1]\nmetrics: [steps]\nbase: cpr-b\n",
      "[1, 2, 3]\n",
      "parameters:\n  controller.kp: {range: [1, 2], count: 1000000}\n  controller.kv: {range: [1, "
      "2], count: 1000000}\n  trajectory.v_max: {range: [0.1, 0.2], count: 1000000}\n  "
      "duration: {range: [1, 2], count: 1000000}\nmetrics: [steps]\n",
  };
  for (const char* body : bodies) {
    try {
      (void)study(body);
      ADD_FAILURE() << "accepted: " << body;
    } catch (const io::FileError& e) {
      EXPECT_THAT(e.what(), HasSubstr("study.yaml:")) << body;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a FileError (" << e.what() << "): " << body;
    }
  }
}

TEST_F(Sweep, GridRunsInNestedLoopOrderWithExactEnds) {
  const io::Study s = study(kMassKp);
  ASSERT_EQ(s.runs(), 6);
  EXPECT_EQ(s.values(0), (std::vector<std::string>{"18", "300"}));
  EXPECT_EQ(s.values(1), (std::vector<std::string>{"18", "400"}));
  EXPECT_EQ(s.values(5), (std::vector<std::string>{"22", "500"}));
  // the variant is read by the normal loaders: the values arrive in the model and scenario
  const io::Variant v = io::make_variant(s, 4);
  const io::Scenario scenario = io::parse_scenario(v.scenario_text, "variant", dir_.string(),
                                                   io::ModelText{v.model_text, "variant model"});
  EXPECT_EQ(scenario.model->spec().carrier_mass, 22.0);
  EXPECT_EQ(scenario.settings.controller.kp, Vec3::Constant(400.0));
  EXPECT_EQ(v.label, "run 4 (model.carrier.mass = 22, controller.kp = 400)");
}

// Latin hypercube: every parameter's n samples fall one in each of n strata of its range; the
// same seed gives the same design, another seed another.
TEST_F(Sweep, LatinHypercubeHitsEveryStratumOnce) {
  const std::string body =
      "design: {type: latin_hypercube, samples: 20, seed: SEED}\n"
      "parameters:\n"
      "  model.carrier.mass: {range: [18, 22]}\n"
      "  controller.kp: {distribution: uniform, low: 300, high: 500}\n"
      "metrics: [carrier_error_max]\n";
  const auto with_seed = [&](const char* seed) {
    std::string b = body;
    b.replace(b.find("SEED"), 4, seed);
    return study(b);
  };
  const io::Study s = with_seed("7");
  ASSERT_EQ(s.runs(), 20);
  std::set<int> mass_strata, kp_strata;
  for (long k = 0; k < 20; ++k) {
    const auto v = s.values(k);
    mass_strata.insert(static_cast<int>((std::stod(v[0]) - 18.0) / 4.0 * 20));
    kp_strata.insert(static_cast<int>((std::stod(v[1]) - 300.0) / 200.0 * 20));
  }
  EXPECT_EQ(mass_strata.size(), 20U);
  EXPECT_EQ(kp_strata.size(), 20U);
  EXPECT_EQ(with_seed("7").values(3), s.values(3));
  EXPECT_NE(with_seed("8").values(3), s.values(3));
}

TEST_F(Sweep, MonteCarloAndGridDrawsAreReproducible) {
  const io::Study mc = study(
      "design: {type: monte_carlo, samples: 50, seed: 3}\n"
      "parameters:\n"
      "  trajectory.v_max: {distribution: normal, mean: 0.4, sd: 0.01}\n"
      "  integrator.method: [rk4, dopri5]\n"
      "metrics: [carrier_error_max]\n");
  double sum = 0.0;
  int adapted = 0;
  for (long k = 0; k < 50; ++k) {
    sum += std::stod(mc.values(k)[0]);
    adapted += mc.values(k)[1] == "dopri5" ? 1 : 0;
  }
  EXPECT_NEAR(sum / 50, 0.4, 4 * 0.01 / std::sqrt(50.0));
  EXPECT_GT(adapted, 10);
  EXPECT_LT(adapted, 40);
  const io::Study grid = study(
      "parameters:\n"
      "  controller.kp: {distribution: log_uniform, low: 100, high: 1000, count: 4, seed: 11}\n"
      "metrics: [carrier_error_max]\n");
  ASSERT_EQ(grid.runs(), 4);
  for (long k = 0; k < 4; ++k) {
    const double kp = std::stod(grid.values(k)[0]);
    EXPECT_GE(kp, 100.0);
    EXPECT_LE(kp, 1000.0);
  }
}

// The table does not depend on the number of threads, byte for byte; a kept run has its whole
// folder; index.json describes the table.
TEST_F(Sweep, TableIsIdenticalForOneAndTwoThreads) {
  const io::Study s = study(std::string(kMassKp) + "keep: [4]\n");
  const io::SweepOutcome one = run(s, "one", 1);
  const io::SweepOutcome two = run(s, "two", 2);
  EXPECT_TRUE(one.complete);
  EXPECT_EQ(one.done, 6);
  EXPECT_EQ(table("one"), table("two"));
  const std::string t = table("one");
  EXPECT_THAT(t, HasSubstr("run,model.carrier.mass,controller.kp,carrier_error_max,tension_min,"
                           "energy.gear_loss_J,status,events,message\n0,18,300,"));
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 7);
  EXPECT_THAT(t, Not(HasSubstr("wall")));
  EXPECT_TRUE(fs::exists(dir_ / "one/runs/run-000004/summary.json"));
  const auto index = io::read_sweep_index((dir_ / "one").string());
  EXPECT_TRUE(index["complete"].get<bool>());
  EXPECT_EQ(index["kept"][0]["dir"], "runs/run-000004");
  // a run of the sweep equals the same scenario run alone
  const io::Variant v = io::make_variant(s, 4);
  const io::ScenarioRunResult alone = io::run_scenario(
      io::parse_scenario(v.scenario_text, "v", dir_.string(), io::ModelText{v.model_text, "m"}),
      {});
  const auto summary = nlohmann::json::parse(slurp(dir_ / "one/runs/run-000004/summary.json"));
  EXPECT_EQ(summary["carrier_error_max"].get<double>(),
            alone.summary["carrier_error_max"].get<double>());
}

// An interrupted sweep leaves a table of its finished runs and an index saying incomplete;
// --resume redoes none of them, drops a torn journal line, and ends with the uninterrupted
// table.
TEST_F(Sweep, ResumeAfterAnInterruptionRedoesNothingFinished) {
  const io::Study s = study(kMassKp);
  run(s, "reference", 2);
  std::atomic<bool> stop{false};
  const io::SweepOutcome first =
      run(s, "cut", 1, {}, false, &stop, [&](long done, long) { stop = done >= 2; });
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.done, 2);
  EXPECT_FALSE(io::read_sweep_index((dir_ / "cut").string())["complete"].get<bool>());
  const std::string partial = table("cut");
  EXPECT_EQ(std::count(partial.begin(), partial.end(), '\n'), 3);
  // without --resume the unfinished folder is refused
  EXPECT_THROW(run(s, "cut", 1), io::FolderRefused);
  // a kill during a write leaves a torn line
  { std::ofstream(dir_ / "cut/journal.csv", std::ios::app) << "5,22,50"; }
  long ran = 0;
  const io::SweepOutcome second = run(s, "cut", 2, {}, true, nullptr, [&](long, long) { ++ran; });
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(second.resumed, 2);
  EXPECT_EQ(ran, 4);
  EXPECT_EQ(table("cut"), table("reference"));
  // resuming a complete sweep runs nothing and changes nothing
  ran = 0;
  run(s, "cut", 2, {}, true, nullptr, [&](long, long) { ++ran; });
  EXPECT_EQ(ran, 0);
  EXPECT_EQ(table("cut"), table("reference"));
  // another study's folder is not resumed
  const io::Study other = study(std::string(kMassKp) + "keep: [1]\n");
  EXPECT_THROW(run(other, "cut", 1, {}, true), io::FolderRefused);
}

TEST_F(Sweep, ShardsMergeIntoTheUnshardedTableBitForBit) {
  const io::Study s = study(std::string(kMassKp) + "keep: [1, 5]\n");
  run(s, "whole", 2);
  std::vector<std::string> dirs;
  for (int i = 1; i <= 4; ++i) {  // 6 runs in 4 shards: slices of 1 and 2
    run(s, "shard-" + std::to_string(i), 1, io::Shard{i, 4});
    dirs.push_back((dir_ / ("shard-" + std::to_string(i))).string());
  }
  const io::SweepOutcome merged = io::merge_sweeps(dirs, (dir_ / "merged").string());
  EXPECT_TRUE(merged.complete);
  EXPECT_EQ(table("merged"), table("whole"));
  EXPECT_EQ(slurp(dir_ / "merged/index.json"), slurp(dir_ / "whole/index.json"));
  EXPECT_TRUE(fs::exists(dir_ / "merged/runs/run-000005/summary.json"));
  // a missing shard, a repeated one and an incomplete one are refused by name
  try {
    (void)io::merge_sweeps({dirs[0], dirs[1], dirs[2]}, (dir_ / "m2").string());
    ADD_FAILURE() << "a missing shard was merged";
  } catch (const io::FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("shard 4/4 is missing"));
  }
  EXPECT_THROW(
      (void)io::merge_sweeps({dirs[0], dirs[0], dirs[1], dirs[2], dirs[3]}, (dir_ / "m3").string()),
      io::FileError);
  EXPECT_THROW((void)io::merge_sweeps(dirs, dirs[1]), io::FolderRefused);
  // a table changed after the run no longer matches its index
  std::ofstream(dir_ / "shard-2/results.csv", std::ios::app) << "9,1,2,3\n";
  EXPECT_THROW((void)io::merge_sweeps(dirs, (dir_ / "m4").string()), io::FileError);
}

// Runs that fail keep their row: a variant the loaders refuse (a zero gain), a reference
// outside the workspace; the warning names the study's line of the parameter and the run.
TEST_F(Sweep, FailedRunsKeepTheirRowWithTheirStatus) {
  const io::Study s = study(
      "parameters:\n"
      "  controller.kp: [0, 400]\n"
      "  trajectory.start[0]: [1.6, 9.0]\n"
      "metrics: [carrier_error_max]\n");
  std::vector<std::string> warnings;
  io::SweepOptions options;
  options.out_dir = (dir_ / "out").string();
  options.jobs = 2;
  options.on_warning = [&](const std::string& m) { warnings.push_back(m); };
  const io::SweepOutcome outcome = io::run_sweep(s, options);
  EXPECT_TRUE(outcome.complete);
  const std::string t = table("out");
  EXPECT_THAT(t, HasSubstr("\n0,0,1.6,,invalid,,controller.kp: must be > 0 V/rad"));
  EXPECT_THAT(t, HasSubstr("\n1,0,9,,invalid,"));
  EXPECT_THAT(t, HasSubstr("\n2,400,1.6,0."));
  EXPECT_THAT(t, HasSubstr(",completed,"));
  EXPECT_THAT(t, HasSubstr("\n3,400,9,,refused,,\"reference refused before simulating"));
  ASSERT_EQ(warnings.size(), 2U);
  EXPECT_THAT(warnings[0],
              HasSubstr((dir_ / "study.yaml").string() + ":4:3: parameters.controller.kp: run "));
  const auto index = io::read_sweep_index((dir_ / "out").string());
  EXPECT_EQ(index["status_counts"]["invalid"], 2);
  EXPECT_EQ(index["status_counts"]["refused"], 1);
  EXPECT_EQ(index["status_counts"]["completed"], 1);
}

TEST_F(Sweep, SlurmScriptIsAJobArrayOfResumableShards) {
  const io::Study s = study(kMassKp);
  io::SlurmOptions options;
  options.shards = 3;
  options.out_dir = "/scratch/study-sweep";
  options.cdprsim = "/opt/cdprsim/bin/cdprsim";
  options.cpus_per_task = 2;
  options.time_limit = "00:10:00";
  const std::string script = io::slurm_script(s, "/home/me/study.yaml", options);
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0U);
  EXPECT_THAT(script, HasSubstr("\n#SBATCH --array=1-3\n"));
  EXPECT_THAT(script, HasSubstr("\n#SBATCH --cpus-per-task=2\n"));
  EXPECT_THAT(script, HasSubstr("\n#SBATCH --time=00:10:00\n"));
  EXPECT_THAT(script, HasSubstr("\n#SBATCH --output=/scratch/study-sweep/slurm-%A_%a.out\n"));
  EXPECT_THAT(script, Not(HasSubstr("--partition")));
  EXPECT_THAT(script,
              HasSubstr("exec '/opt/cdprsim/bin/cdprsim' sweep '/home/me/study.yaml' --out "
                        "'/scratch/study-sweep'/shard-\"$shard\" --shard \"$shard\"/3 --jobs "
                        "\"${SLURM_CPUS_PER_TASK:-2}\" --resume\n"));
  EXPECT_THAT(script, HasSubstr("sweep merge /scratch/study-sweep/shard-* --out "
                                "/scratch/study-sweep/merged"));
  // every #SBATCH line precedes the first command (sbatch stops reading them there)
  EXPECT_LT(script.rfind("#SBATCH"), script.find("set -euo"));
}

// The summary keys a study may name are those the runs write: every top-level key of a real
// 3-DOF and a real general-robot summary is accepted as a metric (but the timings, and status
// and events, which every table has as columns).
TEST_F(Sweep, EverySummaryKeyIsAValidMetric) {
  for (const char* base : {"short.yaml", "greenhouse"}) {
    io::Scenario scenario = io::load_scenario(base[0] == 's' ? (dir_ / base).string() : base);
    if (scenario.robot) scenario.robot_settings.duration = 0.05;
    const io::SummaryKind kind =
        scenario.robot ? io::SummaryKind::kRobot : io::SummaryKind::kSimulate;
    const io::ScenarioRunResult r = io::run_scenario(std::move(scenario), {});
    ASSERT_FALSE(r.refused);
    std::string metrics = "metrics: [";
    bool first = true;
    for (const auto& [key, value] : r.summary.items()) {
      // timings are refused; status and events are the table's own columns
      EXPECT_NE(std::find(io::summary_keys(kind).begin(), io::summary_keys(kind).end(), key),
                io::summary_keys(kind).end())
          << base << ": " << key;
      if (key == "wall_time_s" || key == "realtime_factor" || key == "status" || key == "events") {
        continue;
      }
      metrics += (first ? "" : ", ") + key;
      first = false;
    }
    try {
      (void)study("parameters: {duration: [0.1]}\n" + metrics + "]\n", base);
    } catch (const io::FileError& e) {
      ADD_FAILURE() << base << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace cdpr
