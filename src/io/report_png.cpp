// Report panels as PNG files through gnuplot.
#include "cdpr/io/report_png.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cdpr/io/model_io.hpp"
#include "cdpr/io/report.hpp"

extern char** environ;

namespace cdpr::io {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

// A series of one panel: a column, drawn solid or dashed (a reference).
struct Series {
  std::string column;
  std::string title;
  bool dashed{false};
};

struct Panel {
  std::string file;  ///< without folder
  std::string title;
  std::string ylabel;
  std::vector<Series> series;
};

// gnuplot single-quoted string: a quote is doubled, nothing else is special.
std::string gp_string(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') out += '\'';
    if (c == '\n' || c == '\r') continue;
    out += c;
  }
  return out + "'";
}

// A run or panel name as part of a file name.
std::string file_part(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    out += ok ? c : '_';
  }
  return out.empty() ? "run" : out;
}

std::optional<std::string> find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && access(candidate.c_str(), X_OK) == 0) {
      return candidate.string();
    }
  }
  return std::nullopt;
}

// The column index of a name in a run (-1 if absent).
int column_index(const Json& run, const std::string& name) {
  const Json& columns = run["columns"];
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (columns[k] == name) return static_cast<int>(k);
  }
  return -1;
}

// One whitespace-separated data file per run: the columns in DATA order (gnuplot column k + 1).
void write_data_file(const Json& run, const fs::path& path) {
  const Json& data = run["data"];
  const std::size_t rows = data.empty() ? 0 : data[0].size();
  std::string text;
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < data.size(); ++c) {
      const Json& v = data[c][r];
      text += v.is_number() ? fmt::format("{:.9g}", v.get<double>()) : std::string("NaN");
      text += c + 1 < data.size() ? ' ' : '\n';
    }
  }
  write_text_file(path.string(), text);
}

std::string unit_of(const std::string& column) {
  const auto open = column.find('[');
  const auto close = column.rfind(']');
  return open != std::string::npos && close > open ? column.substr(open + 1, close - open - 1) : "";
}

std::vector<Panel> simulate_panels(const Json& run) {
  const std::string name = run["name"].get<std::string>();
  std::vector<Panel> panels;
  const auto xyz_panel = [&](const char* id, const char* what, const std::vector<std::string>& base,
                             const char* unit, bool with_ref) {
    Panel p{file_part(name) + "-" + id + ".png",
            fmt::format("{}: {}", name, what),
            fmt::format("{} [{}]", what, unit),
            {}};
    for (const auto& b : base) {
      p.series.push_back({b + "[" + unit + "]", b, false});
      if (with_ref) p.series.push_back({b + "_ref[" + unit + "]", b + " reference", true});
    }
    panels.push_back(std::move(p));
  };
  xyz_panel("a_position", "carrier position", {"x", "y", "z"}, "m", true);
  xyz_panel("b_motor_angles", "motor angles", {"q1", "q2", "q3"}, "rad", true);
  Panel forces{
      file_part(name) + "-c_rope_forces.png", name + ": rope forces", "rope force [N]", {}};
  for (const auto& column : run["columns"]) {
    const std::string c = column.get<std::string>();
    if (c.rfind("T_", 0) == 0 && c.find("_ref[") == std::string::npos) {
      const std::string base = c.substr(0, c.find('['));
      forces.series.push_back({c, base, false});
      forces.series.push_back({base + "_ref[N]", base + " reference", true});
    }
  }
  panels.push_back(std::move(forces));
  xyz_panel("d_carrier_deviation", "carrier deviation", {"ex", "ey", "ez"}, "m", false);
  xyz_panel("e_motor_deviations", "motor deviations", {"eq1", "eq2", "eq3"}, "rad", false);
  xyz_panel("f_control", "control signals", {"u1", "u2", "u3"}, "V", true);
  return panels;
}

std::vector<Panel> cwu_panels() {
  struct Figure {
    const char* file;
    const char* title;
    std::vector<Series> series;
  };
  const std::vector<Figure> figures = {
      {"fig24a_load_position",
       "load position",
       {{"y[m]", "y", false}, {"y_ref[m]", "y reference", true}}},
      {"fig24b_load_velocity", "load velocity", {{"y'[m/s]", "y'", false}}},
      {"fig25a_theta",
       "winch angle theta",
       {{"theta[rad]", "theta", false}, {"theta_ref[rad]", "theta reference", true}}},
      {"fig25b_theta_rate", "winch rate theta'", {{"theta'[rad/s]", "theta'", false}}},
      {"fig26a_radius", "winding radius R", {{"R[m]", "R", false}}},
      {"fig26b_radius_rate", "radius rate R'", {{"R'[m/s]", "R'", false}}},
      {"fig27a_free_length", "free rope length l_w", {{"l_w[m]", "l_w", false}}},
      {"fig27b_free_length_rate", "free length rate l_w'", {{"l_w'[m/s]", "l_w'", false}}},
      {"fig28a_gamma", "rope angle gamma", {{"gamma[rad]", "gamma", false}}},
      {"fig28b_gamma_rate", "rope angle rate gamma'", {{"gamma'[rad/s]", "gamma'", false}}},
      {"fig29a_control", "control signal u", {{"u[V]", "u", false}}},
      {"fig29b_load_torque", "load torque M", {{"M[N m]", "M", false}}}};
  std::vector<Panel> panels;
  for (const auto& f : figures) {
    panels.push_back({std::string(f.file) + ".png", f.title,
                      fmt::format("{} [{}]", f.title, unit_of(f.series[0].column)), f.series});
  }
  return panels;
}

// The panel's plot commands for one run's data file; series whose column is absent are skipped.
std::string plot_lines(const Json& run, const std::string& data_file,
                       const std::vector<Series>& series, int* colour) {
  std::string out;
  for (const auto& s : series) {
    const int k = column_index(run, s.column);
    if (k < 0) continue;
    if (!s.dashed) ++*colour;
    out += fmt::format("{}{} using 1:{} with lines lw 1.5 lc {} dt {} title {}",
                       out.empty() ? "" : ", ", gp_string(data_file), k + 1, *colour,
                       s.dashed ? 2 : 1, gp_string(s.title));
  }
  return out;
}

std::string event_bands(const Json& run) {
  std::string out;
  int n = 0;
  for (const auto& e : run["events"]) {
    if (++n > 200) break;  // a band per interval; beyond that the plot is one red smear anyway
    if (!e["t_start"].is_number() || !e["t_end"].is_number()) continue;
    out += fmt::format(
        "set object {} rect from {:.9g}, graph 0 to {:.9g}, graph 1 behind fc rgb '#f4b6b6' "
        "fs solid 0.5 noborder\n",
        n, e["t_start"].get<double>(), e["t_end"].get<double>());
  }
  return out;
}

void run_gnuplot(const std::string& gnuplot, const fs::path& script, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::string arg0 = "gnuplot";
  std::string arg1 = script.string();
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, gnuplot.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw ToolError(fmt::format("cannot start {}: {}", gnuplot, std::strerror(rc)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw ToolError("waiting for gnuplot failed");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    std::string message = text.str();
    if (message.size() > 2000) message = message.substr(0, 2000) + "...";
    throw ToolError(fmt::format("gnuplot failed (status {}): {}", WEXITSTATUS(status), message));
  }
}

// A temporary folder removed on scope exit.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "cdprsim-png-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw FileError({{pattern, 1, 1, "(root)", "cannot create a temporary folder"}});
    }
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

}  // namespace

std::vector<std::string> write_report_pngs(const Json& data, const std::string& out_dir) {
  const auto gnuplot = find_on_path("gnuplot");
  if (!gnuplot) {
    throw ToolError(
        "gnuplot is not on PATH: --png draws the panels with gnuplot's pngcairo terminal; install "
        "it (Debian: apt-get install gnuplot-nox) or leave out --png");
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir, ec)) {
    throw FileError({{out_dir, 1, 1, "(root)", "cannot create the PNG folder"}});
  }
  const TempDir temp;
  const std::string kind = data.value("kind", "simulate");
  const Json& runs = data["runs"];
  std::vector<std::string> data_files;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    data_files.push_back((temp.path / fmt::format("run{}.dat", r)).string());
    write_data_file(runs[r], data_files.back());
  }

  std::string script =
      "set terminal pngcairo size 1000,560 font 'sans,10' noenhanced\n"
      "set grid\nset key outside right top\nset xlabel 't [s]'\nset datafile missing 'NaN'\n";
  std::vector<std::string> written;
  const auto output = [&](const std::string& file) {
    const std::string path = (fs::path(out_dir) / file).string();
    written.push_back(path);
    script += "set output " + gp_string(path) + "\n";
  };
  const auto panel_script = [&](const Panel& panel, std::size_t r) {
    int colour = 0;
    const std::string lines = plot_lines(runs[r], data_files[r], panel.series, &colour);
    if (lines.empty()) return;
    output(panel.file);
    script += "unset object\n" + event_bands(runs[r]);
    script +=
        "set title " + gp_string(panel.title) + "\nset ylabel " + gp_string(panel.ylabel) + "\n";
    script += "plot " + lines + "\n";
  };
  if (kind == "cwu") {
    const std::string name = runs.empty() ? "cwu" : runs[0]["name"].get<std::string>();
    for (Panel panel : cwu_panels()) {
      panel.title = name + ": " + panel.title;
      panel_script(panel, 0);
    }
  } else {
    for (std::size_t r = 0; r < runs.size(); ++r) {
      for (const Panel& panel : simulate_panels(runs[r])) panel_script(panel, r);
    }
    if (kind == "compare") {
      for (int i = 1; i <= 3; ++i) {
        const std::string column = fmt::format("q{}[rad]", i);
        std::string lines;
        for (std::size_t r = 0; r < runs.size(); ++r) {
          const int k = column_index(runs[r], column);
          if (k < 0) continue;
          lines += fmt::format("{}{} using 1:{} with lines lw 1.5 lc {} title {}",
                               lines.empty() ? "" : ", ", gp_string(data_files[r]), k + 1, r + 1,
                               gp_string(runs[r]["name"].get<std::string>()));
        }
        if (lines.empty()) continue;
        output(fmt::format("overlay-q{}.png", i));
        script += fmt::format(
            "unset object\nset title 'motor angle q{} across configurations'\n"
            "set ylabel 'q{} [rad]'\nplot {}\n",
            i, i, lines);
      }
    }
  }
  script += "unset output\n";
  const fs::path script_file = temp.path / "panels.gp";
  write_text_file(script_file.string(), script);
  run_gnuplot(*gnuplot, script_file, temp.path / "gnuplot.log");
  return written;
}

}  // namespace cdpr::io
