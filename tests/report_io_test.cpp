// Result CSVs read back and the report's DATA JSON (docs/report-format.md): decimation with the
// last row kept, events merged on the full series, text columns, the built-in fallback for old
// folders, the `</` escape, and bad input named with file and line.
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp

#include "cdpr/dynamics/cable_plant.hpp"
#include "cdpr/io/csv_table.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/report.hpp"
#include "cdpr/io/result_folder.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/scenario.hpp"
#include "cdpr/io/series_writer.hpp"
#include "cdpr/sim/robot_simulation.hpp"
#include "test_support/temp_dir.hpp"

namespace cdpr {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class ReportIo : public test::TempDirTest {
 protected:
  ReportIo() : TempDirTest("report") {}
  // A complete simulate folder: timeseries.csv through SeriesFile (so its series block is
  // right) and a summary with every required key.
  void write_run_folder(const std::string& header, const std::vector<std::string>& rows,
                        nlohmann::ordered_json summary) const {
    io::SeriesFile csv(dir_.string(), "timeseries.csv");
    csv.write_line(header);
    for (const auto& row : rows) {
      const std::string line = row + "\n";
      char* out = csv.reserve(line.size());
      std::copy(line.begin(), line.end(), out);
      csv.commit(out + line.size());
      csv.count_row();
    }
    const io::SeriesInfo info = csv.close();
    for (const std::string_view key : io::required_summary_keys(false)) {
      if (!summary.contains(key)) summary[std::string(key)] = 0;
    }
    summary["samples"] = info.rows;
    summary["series"] = io::series_json(info);
    write("summary.json", summary.dump());
  }
};

// A simulate folder of 10 rows, as written before model.yaml/scenario.yaml existed.
TEST_F(ReportIo, SimulateDataDecimatesAndMergesEvents) {
  const RobotModel model = io::load_model("cpr-a");
  const std::string header = io::timeseries_header(model);
  const int columns = static_cast<int>(std::count(header.begin(), header.end(), ',')) + 1;
  // the event columns close the header, slack_rope first
  const int slack = columns - kNumEventKinds;
  const int flags[10] = {0, 1, 1, 0, 0, 0, 0, 0, 1, 1};
  std::vector<std::string> rows;
  for (int r = 0; r < 10; ++r) {
    std::string csv;
    for (int c = 0; c < columns; ++c) {
      if (c > 0) csv += ",";
      if (c == 0) {
        csv += std::to_string(0.001 * r);
      } else if (c >= slack) {  // the event columns: slack_rope flagged, the others not
        csv += c == slack ? std::to_string(flags[r]) : "0";
      } else {
        csv += "1.23456789";
      }
    }
    rows.push_back(csv);
  }
  write_run_folder(header, rows,
                   {{"scenario", "paper-cpr-a"},
                    {"scenario_file", "builtin:cpr-a"},
                    {"model", "cpr-a"},
                    {"moment_mapping", "exact"}});
  const auto data = io::report_data(dir_.string(), {4});
  EXPECT_EQ(data["format"], "cdprsim-report/1");
  EXPECT_EQ(data["kind"], "simulate");
  const auto& run = data["runs"][0];
  EXPECT_EQ(run["stride"], 3);
  ASSERT_EQ(run["data"][0].size(), 4U);  // rows 0, 3, 6, 9: the last one kept
  EXPECT_DOUBLE_EQ(run["data"][0][3].get<double>(), 0.009);
  EXPECT_DOUBLE_EQ(run["data"][1][0].get<double>(), 1.234568);  // 7 significant digits
  EXPECT_EQ(run["columns"].size(), static_cast<std::size_t>(columns - kNumEventKinds));
  ASSERT_EQ(run["events"].size(), 2U);
  EXPECT_EQ(run["events"][0]["kind"], "slack_rope");
  EXPECT_DOUBLE_EQ(run["events"][0]["t_start"].get<double>(), 0.001);
  EXPECT_DOUBLE_EQ(run["events"][0]["t_end"].get<double>(), 0.002);
  EXPECT_EQ(run["events"][1]["samples"], 2);
  EXPECT_EQ(run["model_yaml"], std::string(io::builtin_model_text("cpr-a")));
  EXPECT_EQ(run["geometry"]["segments"].size(), 8U);
  EXPECT_EQ(run["geometry"]["segments"][0]["tension_column"], "T_rope1_out[N]");
}

TEST_F(ReportIo, HtmlEscapesScriptEnds) {
  const std::string header = io::timeseries_header(io::load_model("cpr-a"));
  std::string row = "0";
  for (std::size_t c = 1;
       c < static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1; ++c)
    row += ",0";
  write_run_folder(header, {row},
                   {{"scenario", "s"}, {"model", "cpr-a"}, {"scenario_file", "x.yaml"}});
  write("scenario.yaml", "name: s # </script><script>alert(1)</script>\n");
  const std::string html = io::report_html(io::report_data(dir_.string()));
  EXPECT_EQ(html.rfind("<!doctype html>", 0), 0U);
  EXPECT_THAT(html, HasSubstr("<\\/script><script>alert(1)<\\/script>"));
  // the data, licences, uPlot, dom.js and report script blocks, nothing from the inlined texts
  std::size_t ends = 0;
  for (std::size_t k = html.find("</script"); k != std::string::npos;
       k = html.find("</script", k + 1)) {
    ++ends;
  }
  EXPECT_EQ(ends, 5U);
  EXPECT_THAT(io::report_licences(), HasSubstr("MIT License"));
  EXPECT_EQ(html.find("https://"), std::string::npos);
}

TEST_F(ReportIo, FolderErrors) {
  const auto message = [](const std::string& dir) -> std::string {
    try {
      (void)io::report_data(dir);
    } catch (const io::FileError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(message((dir_ / "nosuch").string()), HasSubstr("no such result folder"));
  EXPECT_THAT(message(dir_.string()), HasSubstr("summary.json:1:1: (root): missing file"));
  write("summary.json", "{\"a\": 1,\n \"b\": }");
  EXPECT_THAT(message(dir_.string()), HasSubstr("summary.json:2:7: (root): malformed JSON"));
}

// A general robot's folder (summary kind robot) as simulate writes it: 0.2 s of the greenhouse
// case through RobotRunFolder. The summary holds every key the reader requires, and the DATA
// carries the body: the carrier's points in its frame and the pose columns.
TEST_F(ReportIo, RobotFolderGivesTheBody) {
  io::Scenario scenario = io::load_scenario("greenhouse");
  ASSERT_TRUE(scenario.robot.has_value());
  scenario.robot_settings.duration = 0.2;
  const std::string dir = (dir_ / "greenhouse").string();
  {
    io::RobotRunFolder folder(dir, scenario);
    const CablePlant plant = make_cable_plant(*scenario.robot, scenario.robot_drives);
    const RobotSimulationResult result =
        simulate_robot(*scenario.robot, plant, scenario.trajectory, scenario.disturbance,
                       scenario.robot_settings, folder.sink());
    const nlohmann::ordered_json summary = folder.finish(result);
    for (const std::string_view key : io::required_summary_keys(io::SummaryKind::kRobot)) {
      EXPECT_TRUE(summary.contains(key)) << key;
    }
  }
  EXPECT_EQ(io::detect_report_kind(dir), io::ReportKind::kRobot);
  const auto data = io::report_data(dir, {50});
  EXPECT_EQ(data["kind"], "robot");
  EXPECT_EQ(data["title"], "cdprsim simulate: greenhouse (greenhouse, 6-DOF, 4 cables, 3 winches)");
  const auto& run = data["runs"][0];
  EXPECT_EQ(run["stride"], 5);  // 201 rows to at most 50
  EXPECT_EQ(run["data"][0].size(), 41U);
  const auto& g = run["geometry"];
  ASSERT_EQ(g["segments"].size(), 4U);
  EXPECT_EQ(g["segments"][0]["tension_column"], "F_k[N]");
  EXPECT_EQ(g["segments"][0]["attachment"], nlohmann::ordered_json::array({0.0, 0.0, 0.0}));
  EXPECT_EQ(g["body"]["center_of_mass"], nlohmann::ordered_json::array({0.06, 0.0, -0.25}));
  EXPECT_EQ(g["body"]["rigid"], true);
  EXPECT_NEAR(g["body"]["reference_orientation"][1].get<double>(), 0.2355449807, 1e-9);
  const auto& columns = run["columns"];
  for (const auto& c : g["body"]["orientation_columns"]) {
    EXPECT_NE(std::find(columns.begin(), columns.end(), c), columns.end()) << c;
  }
  for (const auto& c : g["body"]["camera_columns"]) {
    EXPECT_NE(std::find(columns.begin(), columns.end(), c), columns.end()) << c;
  }
  // the event flag columns are events, not curves
  EXPECT_EQ(std::find(columns.begin(), columns.end(), "slack_rope"), columns.end());
  // a robot summary without a required key is refused by name
  nlohmann::ordered_json summary =
      nlohmann::ordered_json::parse(io::read_text_file(dir + "/summary.json"));
  summary.erase("tilt_max");
  std::ofstream(dir + "/summary.json") << summary.dump();
  try {
    (void)io::report_data(dir);
    ADD_FAILURE() << "a robot summary without tilt_max was accepted";
  } catch (const io::FileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("summary.json:1:1: tilt_max: missing required key"));
  }
}

}  // namespace
}  // namespace cdpr
