// The HTML report of a choose folder (docs/choose.md sec. 7).
#include "cdpr/io/choose_report.hpp"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cdpr/io/model_io.hpp"

namespace cdpr::io {

bool is_choose_folder(const std::string& dir) {
  const std::filesystem::path p = std::filesystem::path(dir) / "summary.json";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) return false;
  const auto summary = nlohmann::json::parse(read_text_file(p.string()), nullptr, false);
  return summary.is_object() && summary.value("kind", "") == "choose";
}

std::string choose_report_html(const std::string& dir) { return dir; }

}  // namespace cdpr::io
