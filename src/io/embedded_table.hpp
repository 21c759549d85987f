// Lookups in the tables of files embedded at build time (cmake/embed.cmake): {file stem, text}.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cdpr::io::internal {

using EmbeddedFile = std::pair<std::string_view, std::string_view>;

/// The text of the entry called `name`, or an empty view if there is none.
[[nodiscard]] inline std::string_view embedded_text(std::span<const EmbeddedFile> table,
                                                    std::string_view name) {
  for (const EmbeddedFile& file : table) {
    if (file.first == name) return file.second;
  }
  return {};
}

/// The entries' names in table order.
[[nodiscard]] inline std::vector<std::string> embedded_names(std::span<const EmbeddedFile> table) {
  std::vector<std::string> names;
  names.reserve(table.size());
  for (const EmbeddedFile& file : table) names.emplace_back(file.first);
  return names;
}

}  // namespace cdpr::io::internal
