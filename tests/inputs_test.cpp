// Issue 10 parts 5 and 6: physical limits the user must see (the rope's rated load, a duration
// that stops before the trajectory, tolerances a double cannot reach) and messages that are safe
// to print (escaped excerpts, binary files, byte-order marks, files of the wrong kind).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>  // getpid

#include "cdpr/cdpr.hpp"
#include "cdpr/io/catalogue.hpp"
#include "cdpr/io/csv_table.hpp"
#include "cdpr/io/cwu_scenario.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/results.hpp"
#include "cdpr/io/safe_text.hpp"
#include "cdpr/io/scenario.hpp"

namespace cdpr {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture lacks '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The diagnostics a loader throws for text (none if it accepts it).
template <typename Load>
std::vector<io::Diagnostic> diagnostics_of(Load load) {
  try {
    load();
  } catch (const io::FileError& e) {
    return e.diagnostics();
  }
  return {};
}

std::vector<io::Diagnostic> model_errors(const std::string& text) {
  return diagnostics_of([&] { (void)io::parse_model(text, "model.yaml"); });
}
std::vector<io::Diagnostic> scenario_errors(const std::string& text) {
  return diagnostics_of([&] { (void)io::parse_scenario(text, "scenario.yaml", ""); });
}

std::string model_text() { return std::string(io::builtin_model_text("cpr-a")); }
std::string scenario_text() { return std::string(io::builtin_scenario_text("cpr-a")); }

bool has_raw_control(const std::string& text) {
  for (const char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if ((b < 0x20 && b != '\n') || b == 0x7F) return true;
  }
  return false;
}

// A file under the test's temporary folder, removed with it.
class TempFile {
 public:
  TempFile(const std::string& name, const std::string& text)
      : path_(fs::temp_directory_path() / ("cdpr-inputs-" + std::to_string(::getpid()) + name)) {
    std::ofstream(path_, std::ios::binary) << text;
  }
  ~TempFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  [[nodiscard]] std::string path() const { return path_.string(); }

 private:
  fs::path path_;
};

// ---- part 5: the rope's rated load ----

TEST(RopeRating, DefaultIsTheSourcedRopeOverItsSafetyFactor) {
  const RobotModel model = io::load_model("cpr-a");
  EXPECT_DOUBLE_EQ(model.spec().max_tension, 21.2e3 / 5.0);
  EXPECT_DOUBLE_EQ(model.spec().max_tension, kDefaultMaxTension);
  // the resolved model prints it, and reads back
  EXPECT_THAT(io::model_to_yaml(model), HasSubstr("max_tension: 4240"));
  EXPECT_DOUBLE_EQ(io::parse_model(io::model_to_yaml(model), "shown.yaml").spec().max_tension,
                   4240.0);
}

TEST(RopeRating, IsReadStrictly) {
  const std::string base = model_text();
  EXPECT_DOUBLE_EQ(io::parse_model(base + "max_tension: 900\n", "m.yaml").spec().max_tension,
                   900.0);
  for (const char* bad :
       {"max_tension: 0\n", "max_tension: -5\n", "max_tension: .inf\n", "max_tension: \"900\"\n"}) {
    const auto errors = model_errors(base + bad);
    ASSERT_EQ(errors.size(), 1u) << bad;
    EXPECT_EQ(errors[0].path, "max_tension") << bad;
    EXPECT_GT(errors[0].line, 1) << errors[0].str();
  }
  const auto below = model_errors(base + "min_tension: 50\nmax_tension: 40\n");
  ASSERT_EQ(below.size(), 1u);
  EXPECT_EQ(below[0].path, "max_tension");
  EXPECT_THAT(below[0].message, HasSubstr("must be >= min_tension (50 N)"));
}

TEST(RopeRating, TrajectoryCheckReportsThePeakAndRefusesAboveTheRating) {
  const io::Scenario s = io::load_scenario("cpr-a");
  const RobotModel& model = *s.model;
  RequiredTension peak;
  EXPECT_FALSE(check_trajectory(model, s.drives, MomentMapping::kExact, s.trajectory, s.disturbance,
                                1e-3, s.settings.duration, &peak));
  // the paper case needs about 300 N of its 4240 N rating (the run achieves 10.7..303 N)
  EXPECT_GT(peak.value, 200.0);
  EXPECT_LT(peak.value, 400.0);
  ASSERT_GE(peak.run, 0);
  EXPECT_GE(peak.t, 0.0);

  // the same rig on a rope rated below that peak is refused where the peak is first exceeded
  ModelSpec weak = model.spec();
  weak.max_tension = 0.5 * peak.value;
  const RobotModel weak_model(weak);
  RequiredTension weak_peak;
  const auto issue = check_trajectory(weak_model, s.drives, MomentMapping::kExact, s.trajectory,
                                      s.disturbance, 1e-3, s.settings.duration, &weak_peak);
  ASSERT_TRUE(issue);
  EXPECT_THAT(issue->reason, HasSubstr("above its rated load max_tension = "));
  EXPECT_THAT(issue->reason, HasSubstr("in rope run '"));
  EXPECT_THAT(issue->reason, HasSubstr("the reference's largest is "));
  EXPECT_LE(issue->t, weak_peak.t);
  EXPECT_DOUBLE_EQ(weak_peak.value, peak.value);  // the peak does not depend on the rating
}

// ---- part 5: duration and the trajectory's end ----

TEST(ScenarioDuration, AutoIsTheTrajectoryEndPlusTheSettleTime) {
  const io::Scenario s = io::parse_scenario(
      replace(scenario_text(), "duration: 3.5 ", "duration: auto"), "scenario.yaml", "");
  EXPECT_TRUE(s.duration_auto);
  EXPECT_DOUBLE_EQ(s.settings.duration, s.trajectory.duration() + io::kAutoSettleTime);
  EXPECT_TRUE(s.warnings.empty());
  const auto quoted =
      scenario_errors(replace(scenario_text(), "duration: 3.5 ", "duration: \"auto\""));
  ASSERT_EQ(quoted.size(), 1u);
  EXPECT_EQ(quoted[0].path, "duration");
}

TEST(ScenarioDuration, ShorterThanTheTrajectoryWarnsAtTheKey) {
  const std::string text = replace(scenario_text(), "duration: 3.5 ", "duration: 1.0 ");
  const io::Scenario s = io::parse_scenario(text, "scenario.yaml", "");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_THAT(
      s.warnings[0],
      ::testing::MatchesRegex(R"(scenario\.yaml:[0-9]+:11: duration: warning: .*not finished.*)"));
  EXPECT_TRUE(io::load_scenario("cpr-a").warnings.empty());
}

TEST(ScenarioDuration, SummarySaysWhetherTheReferenceFinished) {
  for (const bool short_run : {true, false}) {
    io::Scenario s = io::parse_scenario(
        replace(scenario_text(), "duration: 3.5 ", short_run ? "duration: 0.2 " : "duration: auto"),
        "scenario.yaml", "");
    const SimulationResult result =
        simulate(*s.model, s.drives, s.trajectory, s.disturbance, s.settings);
    const auto summary = io::summary_json(s, result, nullptr);
    ASSERT_TRUE(summary.contains("reference")) << summary.dump();
    EXPECT_EQ(summary["reference"]["finished"].get<bool>(), !short_run);
    EXPECT_NEAR(summary["reference"]["end_time_s"].get<double>(), s.trajectory.end_time(), 1e-12);
    EXPECT_DOUBLE_EQ(summary["reference"]["max_tension_N"].get<double>(), 4240.0);
  }
}

// ---- part 5: tolerances a double cannot reach ----

TEST(ScenarioTolerances, BelowDoublePrecisionAreRefusedAtTheirKeys) {
  const std::string dopri = replace(scenario_text(), "method: rk4", "method: dopri5");
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"rel_tol", "1.0e-300"}, {"abs_tol", "1.0e-20"}}) {
    const std::string text =
        replace(dopri, "  step: 5.0e-4", "  step: 5.0e-4\n  " + key + ": " + value);
    const auto errors = scenario_errors(text);
    ASSERT_EQ(errors.size(), 1u) << key;
    EXPECT_EQ(errors[0].path, "integrator." + key);
    EXPECT_THAT(errors[0].message, HasSubstr("must be >= 1e-14"));
    EXPECT_GT(errors[0].line, 1);
  }
  // the smallest accepted values load
  (void)io::parse_scenario(
      replace(dopri, "  step: 5.0e-4", "  step: 5.0e-4\n  rel_tol: 1.0e-14\n  abs_tol: 1.0e-14"),
      "scenario.yaml", "");
}

// ---- part 6: escaped excerpts ----

TEST(SafeText, EscapesControlsAndBytesThatAreNotUtf8) {
  EXPECT_EQ(io::escape_text("a\x1b[31mb"), "a\\x1b[31mb");
  EXPECT_EQ(io::escape_text(std::string("n\0l", 3)), "n\\x00l");
  EXPECT_EQ(io::escape_text("t\tn\nr\r\x7f"), "t\\tn\\nr\\r\\x7f");
  EXPECT_EQ(io::escape_text("bad \xff\xc3"), "bad \\xff\\xc3");
  EXPECT_EQ(io::escape_text("overlong \xc0\xaf"), "overlong \\xc0\\xaf");
  EXPECT_EQ(io::escape_text("csi \xc2\x9b"
                            "2J"),
            "csi \\u{009b}2J");
  EXPECT_EQ(io::escape_text("rtl \xe2\x80\xae"), "rtl \\u{202e}");
  EXPECT_EQ(io::escape_text("Filipovi\xc4\x87 \xe2\x88\x87"), "Filipovi\xc4\x87 \xe2\x88\x87");
  EXPECT_TRUE(io::has_control_characters("x\x1b"));
  EXPECT_FALSE(io::has_control_characters("multi\nline\ttext \xc4\x87"));
}

TEST(SafeText, ExcerptKeepsAtMostSixtyCharacters) {
  const std::string long_text(1000, 'x');
  EXPECT_EQ(io::excerpt(long_text), std::string(60, 'x') + "... (940 more bytes)");
  EXPECT_EQ(io::excerpt("short"), "short");
  // counted in characters: a cut never splits a UTF-8 sequence
  std::string accents;
  for (int i = 0; i < 70; ++i) accents += "\xc4\x87";
  EXPECT_EQ(io::excerpt(accents), accents.substr(0, 120) + "... (20 more bytes)");
}

TEST(SafeText, FindsBinaryDataAndStripsTheByteOrderMark) {
  EXPECT_EQ(io::find_binary("plain: text\n"), std::string_view::npos);
  EXPECT_EQ(io::find_binary(std::string("ab\0c", 4)), 2u);
  EXPECT_EQ(io::find_binary("ab\xfe"), 2u);
  EXPECT_EQ(io::strip_bom("\xEF\xBB\xBFt[s]"), "t[s]");
  EXPECT_EQ(io::strip_bom("t[s]"), "t[s]");
}

TEST(SafeMessages, BinaryFileIsOneShortLine) {
  std::string binary;
  for (int i = 0; i < 37000; ++i) binary += static_cast<char>((i * 7919) % 256);
  for (const auto& errors : {model_errors(binary), scenario_errors(binary)}) {
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_THAT(errors[0].message, HasSubstr("not a YAML text file"));
    EXPECT_LT(errors[0].str().size(), 300u) << errors[0].str();
    EXPECT_FALSE(has_raw_control(errors[0].str())) << errors[0].str();
  }
}

TEST(SafeMessages, TerminalEscapesInAYamlFileNeverReachTheMessage) {
  // a YAML escape in a value, a raw ESC in a key and in a value, a long value: escaped excerpts
  const std::string base = model_text();
  const std::vector<std::string> cases = {
      replace(base, "name: cpr-a", "name: \"\\e[2J\\e]0;owned\\a\""),
      replace(base, "moment_mapping: exact", "moment_mapping: \"ex\x1b[31mact\""),
      replace(base, "moment_mapping: exact", "moment_mapping: " + std::string(5000, 'q')),
      base + "col\x1b[2Jour: 1\n",
      replace(base, "drive: differential", "drive: \"\\e[5m\""),
  };
  for (const auto& text : cases) {
    const auto errors = model_errors(text);
    ASSERT_FALSE(errors.empty());
    for (const auto& e : errors) {
      EXPECT_FALSE(has_raw_control(e.str())) << io::escape_text(e.str());
      EXPECT_LT(e.str().size(), 600u) << e.str();
    }
  }
  EXPECT_THAT(model_errors(cases[0])[0].message, HasSubstr("\\x1b[2J"));
}

TEST(SafeMessages, CsvCellsAreQuotedAsEscapedExcerpts) {
  const TempFile csv("-cells.csv", "t[s],x[m]\n0,\x1b[31m" + std::string(500, '9') + "z\n");
  try {
    (void)io::read_series(csv.path(), {"t[s],x[m]", {}, {}},
                          [](long, std::span<const double>, std::span<const std::string_view>) {});
    FAIL() << "accepted";
  } catch (const io::FileError& e) {
    EXPECT_FALSE(has_raw_control(e.what())) << e.what();
    EXPECT_THAT(std::string(e.what()), HasSubstr("\\x1b[31m"));
    EXPECT_LT(std::string(e.what()).size(), 300u);
  }
}

TEST(SafeMessages, HtmlEscapeLeavesNoMarkupOrAttributeBreak) {
  EXPECT_EQ(io::html_escape(R"(<b a="1">x & y</b>)"),
            "&lt;b a=&quot;1&quot;&gt;x &amp; y&lt;/b&gt;");
  EXPECT_EQ(io::html_escape("RE 40 \xC3\xB8 40 mm"), "RE 40 \xC3\xB8 40 mm");  // UTF-8 kept
  EXPECT_EQ(io::html_escape("&amp;"), "&amp;amp;");  // escaped once more, never decoded
}

// ---- part 6: byte-order marks ----

TEST(ByteOrderMark, CsvFilesReadAsWithout) {
  const std::string body = "t[s],x[m],y[m],z[m]\n0,1.6,1.3,-0.5\n1,1.0,0.7,-0.2\n";
  const TempFile with("-bom.csv", "\xEF\xBB\xBF" + body);
  const TempFile without("-plain.csv", body);
  const auto columns = io::read_csv_columns(with.path(), {"t[s]", "x[m]", "y[m]", "z[m]"});
  EXPECT_EQ(columns, io::read_csv_columns(without.path(), {"t[s]", "x[m]", "y[m]", "z[m]"}));
  // a result series is cdprsim's own bytes: one re-saved with a BOM is not the run's series
  const auto ignore = [](long, std::span<const double>, std::span<const std::string_view>) {};
  const io::SeriesCheck check{"t[s],x[m],y[m],z[m]", {}, {}};
  EXPECT_NO_THROW((void)io::read_series(without.path(), check, ignore));
  EXPECT_THROW((void)io::read_series(with.path(), check, ignore), io::FileError);
}

// ---- part 6: a file of the wrong kind ----

TEST(WrongKind, OneLineNamingWhatTheFileLooksLike) {
  const std::string catalogue = [] {
    std::ifstream in(std::string(CDPR_SOURCE_DIR) + "/data/motors.yaml");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  const std::string cwu(io::builtin_cwu_scenario_text("spiral"));
  ASSERT_FALSE(cwu.empty());
  struct Case {
    std::vector<io::Diagnostic> errors;
    const char* looks_like;
    const char* command;
  };
  const std::vector<Case> cases = {
      {model_errors(scenario_text()), "a scenario file", "cdprsim simulate"},
      {model_errors(catalogue), "a motor and gearbox catalogue", "cdprsim catalogue"},
      {scenario_errors(model_text()), "a model file", "cdprsim validate"},
      {scenario_errors(cwu), "a CWU (winch) scenario file", "cdprsim cwu"},
      {scenario_errors(catalogue), "a motor and gearbox catalogue", "cdprsim catalogue"},
      {diagnostics_of([&] { (void)io::parse_cwu_scenario(scenario_text(), "c.yaml"); }),
       "a scenario file", "cdprsim simulate"},
      {diagnostics_of([&] { (void)io::parse_cwu_scenario(catalogue, "c.yaml"); }),
       "a motor and gearbox catalogue", "cdprsim catalogue"},
      {diagnostics_of([&] { (void)io::parse_catalogue(model_text(), "k.yaml"); }), "a model file",
       "cdprsim validate"},
  };
  for (const auto& c : cases) {
    ASSERT_EQ(c.errors.size(), 1u) << c.looks_like;
    EXPECT_EQ(c.errors[0].path, "(root)");
    EXPECT_THAT(c.errors[0].message, HasSubstr(std::string("it looks like ") + c.looks_like));
    EXPECT_THAT(c.errors[0].message, HasSubstr(c.command));
    EXPECT_THAT(c.errors[0].message, Not(HasSubstr("unknown key")));
  }
  // a file of the right kind with a stray key of another kind is judged on its own keys
  const auto stray = scenario_errors(scenario_text() + "winch: {}\n");
  ASSERT_EQ(stray.size(), 1u);
  EXPECT_THAT(stray[0].message, HasSubstr("unknown key"));
}

}  // namespace
}  // namespace cdpr
