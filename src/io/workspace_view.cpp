// A workspace folder's points.csv read for the reports, and the report's 3-D view of it.
#include "workspace_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string_view>

#include <fmt/format.h>

#include "cdpr/io/csv_table.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/safe_text.hpp"
#include "embedded_table.hpp"

namespace cdpr::internal {
extern const std::pair<std::string_view, std::string_view> kWebAssets[];
extern const int kWebAssetsCount;
}  // namespace cdpr::internal

namespace cdpr::io::internal {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void refuse(const std::string& file, int line, const std::string& message) {
  throw FileError({{file, line, 1, "(root)", message}});
}

std::string_view web_asset(std::string_view name) {
  return embedded_text(std::span(cdpr::internal::kWebAssets,
                                 static_cast<std::size_t>(cdpr::internal::kWebAssetsCount)),
                       name);
}

// The class names and legend labels, in PointClass order.
Json classes_json(bool actuator) {
  return Json::array(
      {Json{{"name", "feasible"},
            {"label", actuator ? "feasible: kinematic, static and actuator"
                               : "feasible: kinematic and static (wrench-feasible)"}},
       Json{{"name", "kinematic"}, {"label", "fails the kinematic criterion"}},
       Json{{"name", "static"}, {"label", "fails the static criterion (not wrench-feasible)"}},
       Json{{"name", "actuator"}, {"label", "fails the actuator criterion"}}});
}

Json box_json(const Json& box) {
  if (!box.is_object()) return nullptr;
  return Json{{"min_m", box["min_m"]},
              {"max_m", box["max_m"]},
              {"points", box["points"]},
              {"volume_m3", box["volume_m3"]}};
}

}  // namespace

WorkspacePoints read_workspace_points(const std::string& path, int resolution) {
  if (resolution < 2) refuse(path, 1, "resolution below 2");
  std::ifstream in(path);
  if (!in) refuse(path, 1, "cannot open the file");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = csv_line_cells(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) refuse(path, 1, "no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  };
  WorkspacePoints p;
  p.resolution = resolution;
  p.actuator = std::find(header.begin(), header.end(), "actuator") != header.end();
  const std::size_t c_xyz[3] = {column("x[m]"), column("y[m]"), column("z[m]")};
  const std::size_t c_kin = column("kinematic"), c_static = column("wrench_feasible"),
                    c_closure = column("wrench_closure"), c_binding = column("binding");
  const std::size_t c_act = p.actuator ? column("actuator") : 0;
  const std::size_t c_act_binding = p.actuator ? column("actuator_binding") : 0;
  const std::size_t c_ratio = p.actuator ? column("actuator_ratio") : 0;
  const auto M = static_cast<std::size_t>(resolution);
  const std::size_t n = M * M * M;
  p.cls.reserve(n);
  p.binding.reserve(n);
  p.ratio.reserve(n);
  p.closure.reserve(n);
  // the first row on each grid line gives the axis value; every other row must repeat it
  std::array<std::vector<std::string>, 3> axis_text;
  std::map<std::string, std::uint32_t> index;
  std::size_t k = 0;
  while (std::getline(in, line)) {
    const int line_no = static_cast<int>(std::min<std::size_t>(k + 2, 1u << 30));
    if (k >= n) refuse(path, line_no, fmt::format("more than {}^3 rows", resolution));
    const std::vector<std::string> c = csv_line_cells(line);
    if (c.size() != header.size()) {
      refuse(path, line_no,
             fmt::format("a row with {} cells, the header has {}", c.size(), header.size()));
    }
    const std::size_t i[3] = {k % M, (k / M) % M, k / (M * M)};
    for (int a = 0; a < 3; ++a) {
      std::vector<std::string>& axis = axis_text[static_cast<std::size_t>(a)];
      const std::string& cell = c[c_xyz[a]];
      if (i[a] == axis.size()) {
        char* end = nullptr;
        const double x = std::strtod(cell.c_str(), &end);
        if (cell.empty() || *end != '\0' || !std::isfinite(x)) {
          refuse(path, line_no, "not a finite coordinate: " + excerpt(cell));
        }
        std::vector<double>& values = p.axes[static_cast<std::size_t>(a)];
        if (!values.empty() && !(x > values.back())) {
          refuse(path, line_no,
                 fmt::format("row {} is off the grid: {} is {}, not above the grid line before",
                             k + 1, header[c_xyz[a]], excerpt(cell)));
        }
        axis.push_back(cell);
        p.axes[static_cast<std::size_t>(a)].push_back(x);
      } else if (axis[i[a]] != cell) {
        refuse(path, line_no,
               fmt::format("row {} is off the grid: {} is {}, its grid line has {}", k + 1,
                           header[c_xyz[a]], excerpt(cell), axis[i[a]]));
      }
    }
    const bool kinematic = c[c_kin] == "1", wrench = c[c_static] == "1";
    const bool actuator = p.actuator ? c[c_act] == "1" : wrench;
    const PointClass cls = !kinematic  ? PointClass::kKinematic
                           : !wrench   ? PointClass::kStatic
                           : !actuator ? PointClass::kActuator
                                       : PointClass::kFeasible;
    p.cls.push_back(cls);
    p.closure.push_back(c[c_closure] == "1" ? 1 : 0);
    const std::string& why = p.actuator && wrench ? c[c_act_binding] : c[c_binding];
    const auto it = index.try_emplace(why, static_cast<std::uint32_t>(p.bindings.size())).first;
    if (it->second == p.bindings.size()) p.bindings.push_back(why);
    p.binding.push_back(it->second);
    const std::string& ratio = p.actuator ? c[c_ratio] : std::string();
    p.ratio.push_back(ratio.empty() ? std::nan("") : std::strtod(ratio.c_str(), nullptr));
    ++k;
  }
  if (k != n) refuse(path, 1, fmt::format("{} rows, expected {}^3", k, resolution));
  return p;
}

// The largest view the script turns smoothly (docs/report-format.md, "Size and speed": a 41^3
// grid's rotate frame took 34 ms; 150 000 points, about 53^3, about 0.1 s).
constexpr std::size_t kMaxViewPoints = 150000;

std::string workspace_view_style() {
  return fmt::format("<style>{}</style>", web_asset("workspace3d.css"));
}

std::string workspace_view_script() {
  return fmt::format("<script>{}</script><script>{}</script>", web_asset("dom.js"),
                     web_asset("workspace3d.js"));
}

std::string workspace_view_section(const WorkspacePoints& points, const Json& summary) {
  const auto M = static_cast<std::size_t>(points.resolution);
  // a grid larger than the view can turn is shown at every step-th point along each axis
  std::size_t step = 1;
  const auto cube = [](std::size_t m) { return m * m * m; };
  while (cube((M + step - 1) / step) > kMaxViewPoints) ++step;
  std::vector<std::size_t> pick;  // the grid indices shown, per axis
  for (std::size_t i = 0; i < M; i += step) pick.push_back(i);
  const std::size_t m = pick.size();
  std::vector<std::size_t> rows;  // view point -> row of points.csv
  rows.reserve(cube(m));
  for (const std::size_t iz : pick) {
    for (const std::size_t iy : pick) {
      for (const std::size_t ix : pick) rows.push_back(ix + M * (iy + M * iz));
    }
  }
  Json w;
  w["format"] = "cdprsim-workspace-view/1";
  w["resolution"] = m;
  w["decimation"] =
      step > 1 ? Json{{"step", step}, {"grid_resolution", M}, {"grid_points", cube(M)}} : Json();
  Json axes = Json::object();
  for (std::size_t a = 0; a < 3; ++a) {
    Json axis = Json::array();
    for (const std::size_t i : pick) axis.push_back(points.axes[a][i]);
    axes[std::string(1, static_cast<char>('x' + a))] = std::move(axis);
  }
  w["axes"] = std::move(axes);
  // the frame box: the grid's cells, lower corner + M cells
  const Json& grid = summary.at("grid");
  Json lower = grid.at("lower_m"), upper = Json::array();
  for (std::size_t a = 0; a < 3; ++a) {
    upper.push_back(lower[a].get<double>() +
                    static_cast<double>(M) * grid.at("cell_m")[a].get<double>());
  }
  w["frame_box"] = Json{{"min", lower}, {"max", upper}};
  Json anchors = Json::array();
  if (summary.contains("anchors") && summary["anchors"].is_array()) {
    for (const Json& a : summary["anchors"]) {
      anchors.push_back(Json{{"name", a.at("name")}, {"p", a.at("p_m")}});
    }
  }
  w["anchors"] = anchors;
  w["classes"] = classes_json(points.actuator);
  std::vector<int> cls, closure;
  std::vector<std::uint32_t> binding;
  // decimated: only the bindings the shown points use (legend groups of none are not drawn)
  std::vector<std::string> bindings = step == 1 ? points.bindings : std::vector<std::string>{};
  std::vector<std::int64_t> renumber(points.bindings.size(), -1);
  Json ratio = Json::array();
  for (const std::size_t r : rows) {
    cls.push_back(static_cast<int>(points.cls[r]));
    closure.push_back(points.closure[r]);
    if (step == 1) {
      binding.push_back(points.binding[r]);
    } else {
      std::int64_t& b = renumber[points.binding[r]];
      if (b < 0) {
        b = static_cast<std::int64_t>(bindings.size());
        bindings.push_back(points.bindings[points.binding[r]]);
      }
      binding.push_back(static_cast<std::uint32_t>(b));
    }
    if (points.actuator) {
      // three digits: what a reader compares with 1; NaN (not evaluated) becomes null
      const double x = points.ratio[r];
      ratio.push_back(std::isfinite(x) ? Json(std::stod(fmt::format("{:.3g}", x))) : Json());
    }
  }
  w["class"] = cls;
  w["closure"] = closure;
  w["bindings"] = bindings;
  w["binding"] = binding;
  w["ratio"] = points.actuator ? std::move(ratio) : Json();
  // a rigid body's grid is at one orientation (roll, pitch, yaw [rad]); null for a point mass
  w["orientation_rpy_rad"] = summary.value("orientation_rpy_rad", Json());
  w["inscribed_box"] = box_json(summary.value("inscribed_box", Json()));
  w["inscribed_box_actuator"] = box_json(summary.value("inscribed_box_actuator", Json()));
  return "<section class=\"cdpr-ws3d\"><script type=\"application/json\" "
         "class=\"cdpr-ws3d-data\">" +
         escape_script_text(w.dump(-1, ' ', false, Json::error_handler_t::replace)) +
         "</script><noscript>The 3-D view needs JavaScript; the z-slices below show the same "
         "points.</noscript></section>";
}

}  // namespace cdpr::io::internal
