// The model files embedded at build time (cmake/embed.cmake).
#include <string_view>
#include <utility>

#include "cdpr/io/model_io.hpp"
#include "embedded_table.hpp"

namespace cdpr::internal {
extern const std::pair<std::string_view, std::string_view> kBuiltinModels[];
extern const int kBuiltinModelsCount;
}  // namespace cdpr::internal

namespace cdpr::io {
namespace {
const std::span<const internal::EmbeddedFile> kModels(
    cdpr::internal::kBuiltinModels, static_cast<std::size_t>(cdpr::internal::kBuiltinModelsCount));
}  // namespace

std::vector<std::string> builtin_model_names() { return internal::embedded_names(kModels); }

std::string_view builtin_model_text(std::string_view name) {
  return internal::embedded_text(kModels, name);
}

}  // namespace cdpr::io
