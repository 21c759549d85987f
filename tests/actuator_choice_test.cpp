// CPR-ACM (actuator_choice.hpp, issue 12): the enumeration lists only catalogue-compatible
// combinations in a fixed order; a candidate's evaluation is a pure function (the same result
// in any order, on any thread); its duty scenario written as a file reproduces its run; every
// rejected candidate names a check; a rejection by a drive limit in the workspace is reproduced by
// a closed-loop hold; bad task files are refused at file:line:col.
#include "cdpr/io/actuator_choice.hpp"

#include <algorithm>
#include <bit>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdpr/cdpr.hpp"
#include "cdpr/dynamics/drive_envelope.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/scenario.hpp"

namespace cdpr::io {
namespace {

using ::testing::HasSubstr;

std::string study_text() { return std::string(builtin_choose_task_text("nominal-power-study")); }

ChooseTask parse(const std::string& text) {
  return parse_choose_task(text, "task.yaml", "", builtin_catalogue());
}

std::string task_error(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const FileError& e) {
    return e.what();
  }
  return "(loaded)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

// A smaller copy of the study for the slower tests: one drum, a coarse grid.
ChooseTask small_study() {
  std::string text = study_text();
  text = replaced(text, "  - {radius: 0.05, inertia: 1.0e-3}\n", "");
  text = replaced(text, "  - {radius: 0.1, inertia: 2.0e-3}\n", "");
  text = replaced(text, "resolution: 9", "resolution: 5");
  return parse(text);
}

bool same(const ChoiceResult& a, const ChoiceResult& b) {
  return a.index == b.index && a.feasible == b.feasible && a.rejected_by == b.rejected_by &&
         a.failed == b.failed && a.feasible_fraction == b.feasible_fraction &&
         a.static_fraction == b.static_fraction && a.workspace_binding == b.workspace_binding &&
         a.duty_events == b.duty_events && a.carrier_error_max == b.carrier_error_max &&
         a.current_peak == b.current_peak && a.current_rms == b.current_rms &&
         a.voltage_peak == b.voltage_peak && a.winding_rise_run == b.winding_rise_run &&
         a.drive_mass == b.drive_mass && a.drive_price == b.drive_price;
}

TEST(ChooseTask, EnumeratesOnlyCompatibleCombinationsInAFixedOrder) {
  const ChooseTask task = parse(study_text());
  const Catalogue& cat = builtin_catalogue();
  const std::vector<DriveCandidate> c = enumerate_candidates(task, cat);
  // RE 40 (148877): direct + GP 42 C 15/26/43 + GP 52 C 15/43; EC 90 flat 400 W: direct only
  // (maxon lists no gearhead for it); three drums each
  ASSERT_EQ(c.size(), (6U + 1U) * 3U);
  for (std::size_t k = 0; k < c.size(); ++k) {
    EXPECT_EQ(c[k].index, static_cast<int>(k));
    if (c[k].gearbox_id.empty()) continue;
    const auto& listed = cat.compatible.at(c[k].motor_id);
    const auto& back = cat.compatible.at(c[k].gearbox_id);
    EXPECT_TRUE(std::count(listed.begin(), listed.end(), c[k].gearbox_id) > 0 ||
                std::count(back.begin(), back.end(), c[k].motor_id) > 0)
        << c[k].motor_id << " + " << c[k].gearbox_id;
  }
  EXPECT_EQ(c.front().motor_id, "maxon-RE40-150W-48V-148877");
  EXPECT_TRUE(c.front().gearbox_id.empty());  // direct drive first
  EXPECT_EQ(c.back().motor_id, "maxon-EC90flat-400W-30V-607930");
  // the same list again (the shard boundary is an index)
  const std::vector<DriveCandidate> again = enumerate_candidates(task, cat);
  for (std::size_t k = 0; k < c.size(); ++k) {
    EXPECT_EQ(again[k].motor_id + again[k].gearbox_id, c[k].motor_id + c[k].gearbox_id);
    EXPECT_EQ(again[k].drum.radius, c[k].drum.radius);
  }
  // prices and masses come from the catalogue or stay absent: the GP 62 A has no price
  for (const DriveCandidate& d : c) {
    EXPECT_EQ(d.motor_price.has_value(), cat.price_eur.count(d.motor_id) > 0);
  }
}

TEST(ChooseTask, EvaluationIsPureAndIdenticalOnAnyThread) {
  const ChooseTask task = small_study();
  const std::vector<DriveCandidate> c = enumerate_candidates(task, builtin_catalogue());
  std::vector<ChoiceResult> forward(c.size()), backward(c.size()), threaded(c.size());
  for (std::size_t k = 0; k < c.size(); ++k) forward[k] = evaluate_candidate(task, c[k]);
  for (std::size_t k = c.size(); k-- > 0;) backward[k] = evaluate_candidate(task, c[k], 2);
  std::vector<std::thread> pool;
  for (std::size_t k = 0; k < c.size(); ++k) {
    pool.emplace_back([&, k] { threaded[k] = evaluate_candidate(task, c[k]); });
  }
  for (auto& t : pool) t.join();
  int feasible = 0, rejected = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    EXPECT_TRUE(same(forward[k], backward[k])) << k;
    EXPECT_TRUE(same(forward[k], threaded[k])) << k;
    // every rejection names a check, every feasible candidate none
    EXPECT_EQ(forward[k].feasible, forward[k].rejected_by.empty()) << k;
    EXPECT_EQ(forward[k].feasible, forward[k].failed.empty()) << k;
    if (!forward[k].feasible) {
      EXPECT_EQ(forward[k].rejected_by, forward[k].failed.front());
    }
    (forward[k].feasible ? feasible : rejected) += 1;
    EXPECT_LE(forward[k].feasible_fraction, forward[k].static_fraction);
  }
  EXPECT_GT(feasible, 0);
  EXPECT_GT(rejected, 0);
  // ranking: feasible first, then by fraction; the front is feasible and non-dominated
  const std::vector<int> order = rank_choices(forward);
  for (std::size_t r = 1; r < order.size(); ++r) {
    const ChoiceResult& a = forward[static_cast<std::size_t>(order[r - 1])];
    const ChoiceResult& b = forward[static_cast<std::size_t>(order[r])];
    EXPECT_TRUE(a.feasible >= b.feasible);
    if (a.feasible == b.feasible) {
      EXPECT_GE(a.feasible_fraction, b.feasible_fraction);
    }
  }
  for (const int k : pareto_front(forward))
    EXPECT_TRUE(forward[static_cast<std::size_t>(k)].feasible);
}

TEST(ChooseTask, DutyScenarioFileReproducesTheRun) {
  const ChooseTask task = small_study();
  const std::vector<DriveCandidate> c = enumerate_candidates(task, builtin_catalogue());
  const DriveCandidate& chosen = c[2];  // RE 40 + GP 42 C 26:1
  ASSERT_EQ(chosen.gearbox_id, "maxon-GP42C-26-203119");
  const Scenario sc = candidate_scenario(task, chosen);
  const auto dir = std::filesystem::temp_directory_path() / "cdpr_choose_scenario";
  std::filesystem::create_directories(dir);
  write_file((dir / "model.yaml").string(), sc.model_text);
  const Scenario back = parse_scenario(sc.text, (dir / "scenario.yaml").string(), dir.string());
  ASSERT_TRUE(back.model.has_value());
  EXPECT_EQ(back.model->spec().pretension, sc.model->spec().pretension);
  EXPECT_EQ(back.settings.controller.kp, sc.settings.controller.kp);
  EXPECT_EQ(back.settings.controller.kv, sc.settings.controller.kv);
  EXPECT_EQ(back.settings.duration, sc.settings.duration);
  for (int i = 0; i < kNumWinches; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    EXPECT_EQ(back.drives[ui].torque_constant, sc.drives[ui].torque_constant);
    EXPECT_EQ(back.drives[ui].voltage_max, task.supply_voltage);
    EXPECT_EQ(back.drives[ui].limits.current_nominal, sc.drives[ui].limits.current_nominal);
  }
  const SimulationResult a =
      simulate(*sc.model, sc.drives, sc.trajectory, sc.disturbance, sc.settings);
  const SimulationResult b =
      simulate(*back.model, back.drives, back.trajectory, back.disturbance, back.settings);
  EXPECT_EQ(a.statistics.carrier_error_max, b.statistics.carrier_error_max);
  EXPECT_EQ(a.statistics.current_max, b.statistics.current_max);
  // and evaluate_candidate reports that run
  const ChoiceResult r = evaluate_candidate(task, chosen);
  EXPECT_EQ(r.carrier_error_max, a.statistics.carrier_error_max);
  EXPECT_EQ(r.voltage_peak, a.statistics.voltage_max);
  std::filesystem::remove_all(dir);
}

// A candidate rejected by a drive limit of the workspace: a closed-loop hold of its model at a
// point where the criterion names that limit at the hold shows it in simulate().
TEST(ChooseTask, ReportedWorkspaceLimitIsReproducedBySimulate) {
  const ChooseTask task = small_study();
  const std::vector<DriveCandidate> c = enumerate_candidates(task, builtin_catalogue());
  int checked = 0;
  for (const DriveCandidate& cand : c) {
    const ChoiceResult r = evaluate_candidate(task, cand);
    if (r.rejected_by.rfind("workspace:continuous_current", 0) != 0 &&
        r.rejected_by.rfind("workspace:supply_voltage", 0) != 0) {
      continue;
    }
    const RobotModel model = candidate_model(task, cand, task.payload_max);
    const DriveTrains drives = candidate_drives(task, cand);
    WrenchWorkspaceOptions o = candidate_workspace_options(task, model, drives);
    o.wrench_half_widths.setZero();
    o.actuators->task.speed = 0.0;  // hold only
    o.actuators->task.acceleration = 0.0;
    const CableRobot robot(model.spec());
    const WrenchWorkspaceResult ws = evaluate_wrench_workspace(robot, o);
    const Scenario sc = candidate_scenario(task, cand);
    for (int i = 0; i < static_cast<int>(ws.points.size()) && checked < 6; ++i) {
      const WrenchWorkspacePoint& p = ws.points[static_cast<std::size_t>(i)];
      if (!p.wrench_feasible || !(p.actuator_ratio > 1.2F)) continue;
      const int M = ws.resolution;
      const Vec3 x = ws.position(i % M, (i / M) % M, i / (M * M));
      SimulationSettings s = sc.settings;
      s.duration = 0.2;
      const SimulationResult run = simulate(model, drives, Trajectory::sampled({0.0, 0.2}, {x, x}),
                                            Disturbance::constant(Vec3::Zero()), s);
      const auto w = static_cast<std::size_t>(p.actuator_winch);
      SCOPED_TRACE(::testing::Message() << cand.motor_id << " + " << cand.gearbox_id << " at "
                                        << x.transpose() << ": " << to_string(p.actuator_limit));
      if (p.actuator_limit == ActuatorLimit::kContinuousCurrent) {
        const LimitTrace& t = run.limits[static_cast<std::size_t>(LimitKind::kMotorCurrent)][w];
        EXPECT_GT(t.peak, *drives[w].limits.current_nominal);
        ++checked;
      } else if (p.actuator_limit == ActuatorLimit::kSupplyVoltage) {
        const int bit = std::countr_zero(static_cast<unsigned>(Event::kVoltageSaturation));
        EXPECT_GT(run.events[static_cast<std::size_t>(bit)].steps, 0);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 0);
}

// The optional constraints reject by name, and a figure the catalogue lacks is never assumed.
TEST(ChooseTask, ConstraintsRejectByNameAndUnknownPricesAreNotGuessed) {
  std::string text = replaced(study_text(), "ambient_temperature: 25",
                              "ambient_temperature: 25\nbudget: 1500\nmax_motor_mass: 0.9");
  text = replaced(text, "motors: [maxon-RE40-150W-48V-148877, maxon-EC90flat-400W-30V-607930]",
                  "motors: [maxon-RE40-150W-48V-148877, maxon-EC90flat-400W-30V-607930, "
                  "maxon-RE65-250W-48V-353297]");
  const ChooseTask task = parse(text);
  const Catalogue& cat = builtin_catalogue();
  const std::vector<DriveCandidate> c = enumerate_candidates(task, cat);
  std::set<std::string> seen;
  for (const DriveCandidate& d : c) {
    if (d.drum.radius != 0.03) continue;  // one drum is enough here
    const ChoiceResult r = evaluate_candidate(task, d);
    const double mass = *d.motor.mass;
    SCOPED_TRACE(d.motor_id + " + " + (d.gearbox_id.empty() ? "direct" : d.gearbox_id));
    const auto has = [&](const std::string& check) {
      return std::find(r.failed.begin(), r.failed.end(), check) != r.failed.end();
    };
    EXPECT_EQ(has("max_motor_mass"), mass > 0.9);
    if (d.gearbox && !d.gearbox_price) {
      // the GP 81 A pages show no price: the budget cannot be shown to hold
      EXPECT_FALSE(r.drive_price.has_value());
      EXPECT_TRUE(has("budget: price not in catalogue"));
    } else {
      ASSERT_TRUE(r.drive_price.has_value());
      EXPECT_DOUBLE_EQ(*r.drive_price, 3 * (*d.motor_price + (d.gearbox ? *d.gearbox_price : 0.0)));
      EXPECT_EQ(has("budget"), *r.drive_price > 1500);
    }
    for (const auto& f : r.failed) seen.insert(f.substr(0, f.find(':')));
  }
  EXPECT_TRUE(seen.count("max_motor_mass") > 0 && seen.count("budget") > 0);
}

TEST(ChooseTask, BadTasksAreRefusedAtTheirKey) {
  const std::string text = study_text();
  EXPECT_THAT(task_error(replaced(text, "v_max:", "v_maxx:")),
              HasSubstr("task.yaml:20:1: v_maxx: unknown key"));
  EXPECT_THAT(task_error(replaced(text, "maxon-RE40-150W-48V-148877", "maxon-RE99")),
              HasSubstr("candidates.motors[0]: unknown catalogue motor 'maxon-RE99'"));
  EXPECT_THAT(task_error(replaced(text, "supply_voltage: 48", "supply_voltage: -48")),
              HasSubstr("supply_voltage: must be > 0"));
  EXPECT_THAT(task_error(replaced(text, "payload_mass: [10, 15]", "payload_mass: [15, 10]")),
              HasSubstr("payload_mass: must satisfy 0 < min <= max"));
  EXPECT_THAT(task_error(replaced(text, "min: [0.75, 0.55, -1.2]", "min: [0.75, 0.55, -2.2]")),
              HasSubstr("workspace: the required box must lie inside"));
  // any robot is accepted (choose_general_test.cpp), inside its own frame
  EXPECT_TRUE(parse(replaced(text, "model: cpr-a ", "model: ipanema1 ")).general);
  EXPECT_THAT(task_error(replaced(text, "resolution: 9", "resolution: 1")),
              HasSubstr("resolution: must be 2..201"));
  EXPECT_THAT(task_error(replaced(text, "{radius: 0.03,", "{radius: 0,")),
              HasSubstr("drums[0].radius: must be > 0"));
  EXPECT_THAT(task_error(study_text()), HasSubstr("(loaded)"));
}

}  // namespace
// ---- the winding's temperature (docs/choose.md sec. 3.5) ----

// The RE 40's thermal data (data/actuator-catalogue.yaml); the loss is a test value.
constexpr double kRth1 = 1.93, kRth2 = 4.65, kTauW = 42.8, kTauM = 809.0;

TEST(WindingTemperature, SteadyRiseSolvesTheLossAtItsOwnTemperature) {
  for (const double p25 : {1.0, 10.0, 25.0}) {
    for (const double ambient : {-20.0, 25.0, 60.0}) {
      const WindingLoss loss{p25};
      const auto rise = steady_winding_rise(loss, ambient, kRth1 + kRth2);
      ASSERT_TRUE(rise);
      EXPECT_NEAR(*rise, loss.at(ambient + *rise) * (kRth1 + kRth2), 1e-12 * *rise);
      // the same root by plain fixed-point iteration (a contraction here: alpha P R < 1)
      double t = 0.0;
      for (int k = 0; k < 2000; ++k) t = loss.at(ambient + t) * (kRth1 + kRth2);
      EXPECT_NEAR(*rise, t, 1e-9 * t);
      // hotter than the resistance at 25 degC would make it wherever the winding is above 25
      if (ambient + *rise > kResistanceReferenceTemperature) {
        EXPECT_GT(*rise, p25 * (kRth1 + kRth2));
      }
    }
  }
}

TEST(WindingTemperature, RunawayAboveTheCriticalLoss) {
  const double critical = 1.0 / (kAlphaCopper * (kRth1 + kRth2));  // about 39 W here
  EXPECT_FALSE(steady_winding_rise(WindingLoss{critical}, 25.0, kRth1 + kRth2));
  EXPECT_FALSE(steady_winding_rise(WindingLoss{2.0 * critical}, 25.0, kRth1 + kRth2));
  const auto near = steady_winding_rise(WindingLoss{0.99 * critical}, 25.0, kRth1 + kRth2);
  ASSERT_TRUE(near);
  EXPECT_GT(*near, 50.0 * 0.99 * critical * (kRth1 + kRth2));  // 1 / (1 - 0.99) = 100x
}

TEST(WindingTemperature, TransientRisesToTheSteadyRise) {
  const WindingLoss loss{12.0};
  const double steady = *steady_winding_rise(loss, 40.0, kRth1 + kRth2);
  double previous = 0.0;
  for (const double time : {1.0, 10.0, 100.0, 1000.0, 5000.0}) {
    const double rise = winding_rise_after(loss, 40.0, kRth1, kRth2, kTauW, kTauM, time);
    EXPECT_GT(rise, previous) << time;
    EXPECT_LT(rise, steady) << time;
    previous = rise;
  }
  // many housing time constants: at the steady rise (the slow mode decays as exp(-t / ~tau_m))
  EXPECT_NEAR(winding_rise_after(loss, 40.0, kRth1, kRth2, kTauW, kTauM, 20.0 * kTauM), steady,
              0.01 * steady);
  // a short run heats the winding's capacity alone: P(T_amb) t / C_w
  const double t = 0.01 * kTauW;
  EXPECT_NEAR(winding_rise_after(loss, 40.0, kRth1, kRth2, kTauW, kTauM, t),
              loss.at(40.0) * t / (kTauW / kRth1), 0.01 * loss.at(40.0) * t / (kTauW / kRth1));
}

}  // namespace cdpr::io
