/// @file
/// Strict YAML reading: unknown, duplicate, missing and mistyped keys become diagnostics with the
/// file, line, column and key path. Internal to cdpr::io.
#pragma once

#include <initializer_list>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cdpr/dynamics/drive_train.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/model/robot_model.hpp"
#include "cdpr/types.hpp"

namespace cdpr::io::internal {

/// Collects diagnostics and remembers where each key path sits in the file.
class ReadContext {
 public:
  explicit ReadContext(std::string file) : file_(std::move(file)) {}

  void error(const YAML::Mark& mark, std::string path, std::string message);
  void error(const YAML::Node& at, std::string path, std::string message) {
    error(at.Mark(), std::move(path), std::move(message));
  }
  /// An error for a key path found later (e.g. by model validation): placed at the path's node,
  /// or its nearest recorded parent.
  void error_at_path(const std::string& path, std::string message);
  void remember(const std::string& path, const YAML::Mark& mark) { marks_.emplace(path, mark); }

  [[nodiscard]] bool ok() const { return diagnostics_.empty(); }
  [[nodiscard]] const std::string& file() const { return file_; }
  /// Throws FileError if any diagnostic was recorded.
  void throw_if_errors();

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
  std::map<std::string, YAML::Mark> marks_;
};

/// A mapping node whose keys are checked against an allowed set on construction.
class MapReader {
 public:
  /// Records an error unless node is a mapping; flags unknown keys (with a suggestion) and
  /// duplicate keys.
  MapReader(ReadContext& context, const YAML::Node& node, std::string path,
            std::initializer_list<std::string_view> allowed)
      : MapReader(context, node, std::move(path),
                  std::span<const std::string_view>(allowed.begin(), allowed.size())) {}
  /// The same with the allowed keys built at run time (tables of fields).
  MapReader(ReadContext& context, const YAML::Node& node, std::string path,
            std::span<const std::string_view> allowed);

  [[nodiscard]] bool valid() const { return valid_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string child_path(std::string_view key) const;

  /// The value of key; a missing required key is an error. Returns an undefined node if absent.
  [[nodiscard]] YAML::Node get(std::string_view key, bool required) const;
  [[nodiscard]] bool has(std::string_view key) const;

  [[nodiscard]] std::optional<double> number(std::string_view key, bool required) const;
  [[nodiscard]] std::optional<std::string> string(std::string_view key, bool required) const;
  [[nodiscard]] std::optional<int> integer(std::string_view key, bool required) const;
  [[nodiscard]] std::optional<Vec3> vec3(std::string_view key, bool required) const;

 private:
  ReadContext& context_;
  YAML::Node node_;
  std::string path_;
  bool valid_{false};
};

/// Scalar readers for a node already in hand; each records an error and returns nullopt on
/// mismatch. Numbers must be finite.
[[nodiscard]] std::optional<double> read_number(ReadContext& context, const YAML::Node& node,
                                                const std::string& path);
[[nodiscard]] std::optional<std::string> read_string(ReadContext& context, const YAML::Node& node,
                                                     const std::string& path);
[[nodiscard]] std::optional<int> read_integer(ReadContext& context, const YAML::Node& node,
                                              const std::string& path);
[[nodiscard]] std::optional<Vec3> read_vec3(ReadContext& context, const YAML::Node& node,
                                            const std::string& path);
/// true/false only (not yes/no/on/off or quoted strings).
[[nodiscard]] std::optional<bool> read_bool(ReadContext& context, const YAML::Node& node,
                                            const std::string& path);

/// A number at key that must be > 0 (>= 0 with allow_zero); the error sits at the key. fallback
/// when absent or bad.
double positive(ReadContext& context, const MapReader& map, std::string_view key, bool required,
                double fallback, bool allow_zero = false);

/// Checks a mapping whose keys are user-chosen names (anchors, segments, runs): each name must be
/// a non-empty plain string and appear once. Returns false (after recording errors) otherwise.
bool check_named_map(ReadContext& context, const YAML::Node& node, const std::string& path);

/// Motor and gearbox blocks (fields in docs/model-format.md); nullopt after recording errors.
[[nodiscard]] std::optional<Motor> read_motor(ReadContext& context, const YAML::Node& node,
                                              const std::string& path);
[[nodiscard]] std::optional<Gearbox> read_gearbox(ReadContext& context, const YAML::Node& node,
                                                  const std::string& path);

/// A motor or gearbox given as a catalogue name (data/motors.yaml) or as an inline block; sets
/// label to say which, with the entry's source. nullopt (after recording errors) otherwise.
[[nodiscard]] std::optional<Motor> read_motor_reference(ReadContext& context,
                                                        const YAML::Node& node,
                                                        const std::string& path,
                                                        std::string& label);
[[nodiscard]] std::optional<Gearbox> read_gearbox_reference(ReadContext& context,
                                                            const YAML::Node& node,
                                                            const std::string& path,
                                                            std::string& label);

/// data/motors.yaml's text with only entry `id` of `section` ("motors" or "gearboxes") left:
/// every other line blanked, newlines kept, so diagnostics keep the file's lines and columns.
/// Empty when the section has no entry `id`. What read_motor_reference() and
/// read_gearbox_reference() parse of that file.
[[nodiscard]] std::string motors_file_entry(std::string_view text, std::string_view section,
                                            std::string_view id);

/// The gear mesh options of an actuator block: `gear_efficiency` (passive | constant | ideal,
/// default passive) and `gear_power_band` [W] (> 0, passive only). Errors at their keys.
[[nodiscard]] GearOptions read_gear_options(ReadContext& context, const MapReader& block);

/// Reads the required root key schema_version and records an error unless it equals expected.
void check_schema_version(ReadContext& context, const MapReader& root, int expected);

/// The kinds of cdprsim input file, told apart by their distinctive top-level keys.
enum class FileKind { kModel, kScenario, kCwuScenario, kCatalogue, kChooseTask };

/// Records one error at the root when the document has none of the expected kind's distinctive
/// top-level keys but some of another kind's: what the file looks like and which command takes
/// it, instead of a list of unknown keys. Returns false then.
bool check_file_kind(ReadContext& context, const YAML::Node& document, FileKind expected);
/// The kind whose distinctive top-level keys the document holds most of (the first kind on a
/// tie), by the table check_file_kind() uses; nullopt when it holds none. `name` (if given)
/// receives its description ("a CWU (winch) scenario file").
[[nodiscard]] std::optional<FileKind> detect_file_kind(const YAML::Node& document,
                                                       std::string* name = nullptr);

/// Parses text into a document node, turning parser errors and size limits into diagnostics.
[[nodiscard]] std::optional<YAML::Node> parse_document(ReadContext& context, std::string_view text);

/// The closest allowed key to a misspelt one, or empty when none is close.
[[nodiscard]] std::string suggest(std::string_view key, std::span<const std::string_view> allowed);
[[nodiscard]] inline std::string suggest(std::string_view key,
                                         std::initializer_list<std::string_view> allowed) {
  return suggest(key, std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

}  // namespace cdpr::io::internal
