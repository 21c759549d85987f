/// @file
/// Result series read back (cdprsim report): timeseries.csv checked and streamed row by row in
/// one pass; the scenario CSV inputs use read_csv_columns().
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cdpr::io {

/// One CSV cell as RFC 4180 writes it: quoted when it holds a comma, a quote or a line break,
/// its quotes doubled; csv_line_cells() undoes it.
[[nodiscard]] std::string csv_cell(std::string_view text);

/// The cells of one CSV line, RFC 4180 quotes undone ("" inside a quoted cell is one quote), as
/// cdprsim's table writers emit them (sweep results.csv, choose choices.csv).
[[nodiscard]] std::vector<std::string> csv_line_cells(std::string_view line);

/// Longest line of a streamed series [bytes] (a row of cdprsim is about 1 KiB).
inline constexpr std::size_t kMaxCsvLine = std::size_t{1} << 20;

/// What a result series must be (from its summary.json `series` block and its model).
struct SeriesCheck {
  std::string header;                  ///< the exact first line, as the writer wrote it
  std::set<std::string> text_columns;  ///< columns of text cells (CWU `phase`)
  /// Numeric columns that may also hold `inf` or `-inf` (never `nan`): bounds that no rope
  /// limits (timeseries_unbounded_columns()).
  std::set<std::string> unbounded_columns;
};

/// Figures of a series file read in one pass.
struct SeriesRead {
  long rows{0};
  std::uint64_t bytes{0};
  std::uint32_t crc32{0};
};

/// One data row: numbers[k] for numeric column k (NaN at text columns), texts[k] the raw cells.
using SeriesRowFn = std::function<void(long row, std::span<const double> numbers,
                                       std::span<const std::string_view> cells)>;

/// Reads a result series in one streaming pass (fixed memory, any size) and calls on_row for
/// each data row. Throws FileError naming the file, line and column for: a missing or unreadable
/// file, no header line, a header that differs from check.header, an empty line, a ragged row, a
/// cell that is not a finite number in a numeric column (nan, inf, empty, text; inf and -inf are
/// numbers in check.unbounded_columns), a time (first
/// column) not strictly after the previous row's, a file without data rows.
SeriesRead read_series(const std::string& path, const SeriesCheck& check,
                       const SeriesRowFn& on_row);

}  // namespace cdpr::io
