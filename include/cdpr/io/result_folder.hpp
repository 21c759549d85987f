/// @file
/// Result folders (docs/reliability.md): a run writes only into a folder it owns, and a folder
/// is a result only when complete. The marker `.cdprsim` is written first, summary.json (or
/// comparison.json) last and atomically; the required summary keys are listed here, once, for
/// the writers' tests and the reader (`cdprsim report`).
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace cdpr::io {

/// Written first into every result folder: its presence says the folder is cdprsim's.
inline constexpr const char* kResultMarker = ".cdprsim";

/// A --out folder cdprsim will not write into (not empty and not a cdprsim result, or not a
/// folder). The CLI maps it to its usage exit code.
class FolderRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// True when dir holds the marker, or (folders from before the marker) a summary.json or
/// comparison.json that names a cdprsim_version.
[[nodiscard]] bool is_result_folder(const std::string& dir);

/// Makes dir a folder this run owns: refuses (FolderRefused) a non-directory, or a non-empty
/// folder that is not a cdprsim result unless force; creates it; removes the stale `stale`
/// files of an earlier run (the summary first: the folder stops being a result at once); writes
/// the marker. Throws FileError when the folder cannot be created or written.
void prepare_result_folder(const std::string& dir, bool force,
                           std::span<const std::string_view> stale);

/// Writes path whole (truncating). Throws FileError.
void write_file(const std::string& path, std::string_view text);
/// Writes path through a temporary file in the same folder, closed and renamed over it: a
/// reader sees the old file, no file, or the whole new one. Not fsynced (see the .cpp). Throws
/// FileError.
void write_file_atomic(const std::string& path, std::string_view text);

/// A name safe as one path component under an output root: every byte outside [A-Za-z0-9._-]
/// becomes '_', leading dots and trailing dots become '_' (no "." or ".."), an empty name
/// becomes "_", Windows device names (CON, NUL, COM1, ...) get a '_' prefix, at most 100 bytes.
[[nodiscard]] std::string safe_path_component(std::string_view name);

/// The kinds of run folder a summary.json describes: a 3-DOF `simulate` run, a `cwu` run, a
/// general robot's run (`"kind": "robot"`, a rigid body or more winches), an actuator choice
/// (`"kind": "choose"`) or a workspace grid.
enum class SummaryKind { kSimulate, kCwu, kRobot, kChoose, kWorkspace };

/// The top-level keys a summary.json must hold, by folder kind (report refuses a summary
/// without one of them).
[[nodiscard]] std::span<const std::string_view> required_summary_keys(SummaryKind kind);
/// The same, for a simulate (false) or cwu (true) folder.
[[nodiscard]] std::span<const std::string_view> required_summary_keys(bool cwu);
/// Every top-level key a summary.json of that kind may hold: the required ones, the others
/// summary_json() and robot_summary_json() write, and those of some runs only (`stop`,
/// `blow_up`, the comparisons); cwu, choose and workspace: those cwu_summary_json(),
/// run_choose_task() and workspace_summary_json() write.
[[nodiscard]] std::span<const std::string_view> summary_keys(SummaryKind kind);
/// The top-level keys of a compare folder's comparison.json.
[[nodiscard]] std::span<const std::string_view> required_comparison_keys();
/// The keys of the `series` block.
[[nodiscard]] std::span<const std::string_view> required_series_keys();

}  // namespace cdpr::io
