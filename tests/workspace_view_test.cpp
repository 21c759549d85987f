// points.csv read for the workspace report and its 3-D view (src/io/workspace_view.hpp).
#include "io/workspace_view.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "cdpr/io/model_io.hpp"

namespace {

namespace fs = std::filesystem;
using cdpr::io::internal::PointClass;
using cdpr::io::internal::read_workspace_points;

constexpr const char* kHeader =
    "x[m],y[m],z[m],kinematic,wrench_feasible,wrench_closure,binding,actuator,actuator_binding,"
    "actuator_ratio\n";

// A 2^3 grid with one point of every class (the rest feasible).
std::string grid_rows(const std::string& off_grid_x = "1.5") {
  std::string s;
  const char* xs[2] = {"0.5", "1.5"};
  for (int k = 0; k < 8; ++k) {
    const std::string x = k == 3 ? off_grid_x : xs[k % 2];
    s += x + "," + ((k / 2) % 2 ? "0.75" : "0.25") + "," + (k / 4 ? "-0.25" : "-0.75");
    switch (k) {
      case 0:
        s += ",0,0,0,above_anchors,0,none,\n";
        break;
      case 1:
        s += ",1,0,0,t_min:r1@+fy,0,none,\n";
        break;
      case 2:
        s += ",1,1,1,none,0,continuous_current:M3@hold/+fy,1.25\n";
        break;
      default:
        s += ",1,1,0,none,1,gear_input_speed:M1@accelerate(+x)/-fy,0.5\n";
    }
  }
  return s;
}

class PointsFile : public ::testing::Test {
 protected:
  fs::path path_ = fs::temp_directory_path() / ("cdpr-ws3d-" + std::to_string(::getpid()) + ".csv");
  void write(const std::string& text) { std::ofstream(path_) << text; }
  void TearDown() override { fs::remove(path_); }
  // "line N: WHAT" of the FileError reading the file as a 2^3 grid, WHAT the first of the known
  // reasons its message names; "accepted" when it reads
  std::string refusal() {
    try {
      (void)read_workspace_points(path_.string(), 2);
      return "accepted";
    } catch (const cdpr::io::FileError& e) {
      const std::string m = e.what(), at = path_.string() + ":";
      const std::size_t k = m.find(at);
      const int line = k == std::string::npos ? 0 : std::stoi(m.substr(k + at.size()));
      for (const char* what : {"not above", "off the grid"}) {
        if (m.find(what) != std::string::npos) return "line " + std::to_string(line) + ": " + what;
      }
      return m;
    }
  }
};

TEST_F(PointsFile, ClassIsTheFirstFailedCriterionAndBindingItsLimit) {
  write(kHeader + grid_rows());
  const auto p = read_workspace_points(path_.string(), 2);
  ASSERT_EQ(p.cls.size(), 8u);
  EXPECT_TRUE(p.actuator);
  EXPECT_EQ(p.cls[0], PointClass::kKinematic);
  EXPECT_EQ(p.cls[1], PointClass::kStatic);
  EXPECT_EQ(p.cls[2], PointClass::kActuator);
  EXPECT_EQ(p.cls[3], PointClass::kFeasible);
  // the kinematic and static failures name the binding column, the wrench-feasible points the
  // actuator's (at feasible points its tightest limit)
  EXPECT_EQ(p.bindings[p.binding[0]], "above_anchors");
  EXPECT_EQ(p.bindings[p.binding[1]], "t_min:r1@+fy");
  EXPECT_EQ(p.bindings[p.binding[2]], "continuous_current:M3@hold/+fy");
  EXPECT_EQ(p.bindings[p.binding[7]], "gear_input_speed:M1@accelerate(+x)/-fy");
  EXPECT_EQ(p.bindings.size(), 4u);  // each text once
  EXPECT_EQ(p.closure[2], 1);
  EXPECT_EQ(p.closure[3], 0);
  EXPECT_TRUE(std::isnan(p.ratio[0]));
  EXPECT_EQ(p.ratio[2], 1.25);
  EXPECT_EQ(p.axes[0], (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(p.axes[1], (std::vector<double>{0.25, 0.75}));
  EXPECT_EQ(p.axes[2], (std::vector<double>{-0.75, -0.25}));
}

TEST_F(PointsFile, RowOffTheGridIsRefusedWithItsLine) {
  write(kHeader + grid_rows("1.25"));
  EXPECT_EQ(refusal(), "line 5: off the grid");
}

TEST_F(PointsFile, GridLinesMustIncrease) {
  std::string rows = grid_rows();
  rows.replace(rows.find("1.5,"), 4, "0.4,");  // x of row 2 below row 1's
  write(kHeader + rows);
  EXPECT_EQ(refusal(), "line 3: not above");
}

TEST_F(PointsFile, WrongRowCountOrWidthIsRefused) {
  write(kHeader + grid_rows());
  EXPECT_THROW((void)read_workspace_points(path_.string(), 3), cdpr::io::FileError);
  write(kHeader + grid_rows() + "0.5,0.25,-0.75,1,1,0,none,1,none,0.1\n");
  EXPECT_THROW((void)read_workspace_points(path_.string(), 2), cdpr::io::FileError);
  write(std::string(kHeader) + "0.5,0.25\n");
  EXPECT_THROW((void)read_workspace_points(path_.string(), 2), cdpr::io::FileError);
}

// A model's names reach the page inside the data block: none may end it early.
TEST_F(PointsFile, SectionKeepsNamesInsideItsDataBlock) {
  std::string rows = grid_rows();
  rows.replace(rows.find("t_min:r1@+fy"), 12, "t_min:</script><b>@+fy");
  write(kHeader + rows);
  const auto p = read_workspace_points(path_.string(), 2);
  const auto summary = nlohmann::ordered_json::parse(
      R"({"grid": {"lower_m": [0, 0, -1], "cell_m": [1, 0.5, 0.5]},
          "anchors": [{"name": "k</script>", "p_m": [0, 0, 0]}], "inscribed_box": null})");
  const std::string html = cdpr::io::internal::workspace_view_section(p, summary);
  EXPECT_EQ(html.find("</script>"), html.rfind("</script>"));
  EXPECT_NE(html.find("<\\/script><b>"), std::string::npos);
  EXPECT_NE(html.find("\"frame_box\":{\"min\":[0,0,-1],\"max\":[2.0,1.0,0.0]}"), std::string::npos)
      << html.substr(0, 400);
}

}  // namespace
