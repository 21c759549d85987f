/// @file
/// A whole result CSV in memory: a header line, then rows of comma-separated cells. Used to read
/// timeseries.csv back (cdprsim report); the scenario CSV inputs use read_csv_columns().
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <vector>

namespace cdpr::io {

struct CsvColumn {
  std::string name;                ///< header text, e.g. "x[m]"
  bool text{false};                ///< true: cells kept as strings in `texts`
  std::vector<double> values;      ///< numeric column: one value per row (NaN for "nan")
  std::vector<std::string> texts;  ///< text column: one cell per row
};

struct CsvTable {
  std::string file;
  std::vector<CsvColumn> columns;
  std::size_t rows{0};
  /// The column of that header name, or nullptr.
  [[nodiscard]] const CsvColumn* find(const std::string& name) const;
};

/// Largest CSV read back [bytes]; a result of hours at 1 kHz stays below it.
inline constexpr std::size_t kMaxCsvSize = std::size_t{1} << 30;

/// Reads a CSV with a header line. Columns named in text_columns keep their cells as text; every
/// other cell must be one number (finite, or nan/inf as written for a blown-up state). Blank
/// lines are skipped. Throws FileError naming the file, line and column for an unreadable or
/// empty file, a duplicate header name, a row with another cell count than the header (ragged)
/// or a non-numeric cell.
[[nodiscard]] CsvTable read_csv_table(const std::string& path,
                                      const std::set<std::string>& text_columns);

}  // namespace cdpr::io
