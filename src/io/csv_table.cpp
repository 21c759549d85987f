// Result series read back in one streaming pass (cdprsim report).
#include "cdpr/io/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "cdpr/io/model_io.hpp"
#include "cdpr/io/safe_text.hpp"
#include "crc32.hpp"

namespace cdpr::io {
namespace {

// Splits a line at commas (the files cdprsim writes never quote a cell).
void split(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(
        line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

bool parse_number(std::string_view cell, double& value) {
  if (cell.empty()) return false;
  if (cell.front() == '+') cell.remove_prefix(1);
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  return ec == std::errc() && end == cell.data() + cell.size();
}

}  // namespace

SeriesRead read_series(const std::string& path, const SeriesCheck& check,
                       const SeriesRowFn& on_row) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw FileError({{path, 1, 1, "(root)", "cannot open the file: no such file"}});
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw FileError({{path, 1, 1, "(root)", "is a directory, not a CSV file"}});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError({{path, 1, 1, "(root)", "cannot open the file"}});

  std::vector<std::string_view> header_names;
  split(check.header, header_names);
  std::vector<bool> is_text(header_names.size()), may_be_infinite(header_names.size());
  for (std::size_t k = 0; k < header_names.size(); ++k) {
    is_text[k] = check.text_columns.count(std::string(header_names[k])) > 0;
    may_be_infinite[k] = check.unbounded_columns.count(std::string(header_names[k])) > 0;
  }
  std::vector<double> numbers(header_names.size());
  std::vector<std::string_view> cells;
  std::uint32_t crc = 0;
  SeriesRead read;
  int line_number = 0;
  double last_t = 0.0;
  std::string carry;  // a line split across two blocks
  std::vector<char> block(std::size_t{1} << 20);

  const auto fail = [&](int column, const std::string& key, const std::string& what) {
    throw FileError({{path, line_number, column, key, what}});
  };
  const auto on_line = [&](std::string_view line) {
    ++line_number;
    if (line_number == 1) {
      if (line == check.header) return;
      split(line, cells);
      for (std::size_t k = 0; k < std::max(cells.size(), header_names.size()); ++k) {
        const std::string_view got = k < cells.size() ? cells[k] : "(none)";
        const std::string_view want = k < header_names.size() ? header_names[k] : "(none)";
        if (got != want) {
          fail(static_cast<int>(k) + 1, "(header)",
               fmt::format("the header differs from the one the run's model gives: column {} is "
                           "'{}', expected '{}'",
                           k + 1, excerpt(got), want));
        }
      }
      fail(1, "(header)", "the header differs from the one the run's model gives");
    }
    if (line.empty()) fail(1, "(row)", "empty line inside the series");
    split(line, cells);
    if (cells.size() != header_names.size()) {
      fail(1, "(row)",
           fmt::format("ragged row: {} cells, the header has {} columns", cells.size(),
                       header_names.size()));
    }
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (is_text[k]) {
        numbers[k] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      double value = 0.0;
      const bool number = parse_number(cells[k], value) &&
                          (std::isfinite(value) || (may_be_infinite[k] && std::isinf(value)));
      if (!number) {
        fail(static_cast<int>(k) + 1, std::string(header_names[k]),
             "expected a finite number, got '" + excerpt(cells[k]) + "'");
      }
      numbers[k] = value;
    }
    if (read.rows > 0 && !(numbers[0] > last_t)) {
      fail(1, std::string(header_names[0]),
           fmt::format("time {} is not after the previous row's {} (the rows must be strictly "
                       "increasing in time)",
                       numbers[0], last_t));
    }
    last_t = numbers[0];
    on_row(read.rows, numbers, cells);
    ++read.rows;
  };

  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    crc = internal::crc32_update(crc, block.data(), got);
    read.bytes += got;
    std::string_view rest(block.data(), got);
    while (true) {
      const std::size_t nl = rest.find('\n');
      if (nl == std::string_view::npos) {
        if (carry.size() + rest.size() > kMaxCsvLine) {
          throw FileError({{path, line_number + 1, 1, "(row)",
                            fmt::format("line longer than {} bytes", kMaxCsvLine)}});
        }
        carry.append(rest);
        break;
      }
      if (carry.empty()) {
        on_line(rest.substr(0, nl));
      } else {
        carry.append(rest.substr(0, nl));
        on_line(carry);
        carry.clear();
      }
      rest.remove_prefix(nl + 1);
    }
  }
  if (!carry.empty()) on_line(carry);  // a last line without its newline
  if (line_number == 0) {
    throw FileError({{path, 1, 1, "(header)", "missing header line (empty file)"}});
  }
  if (read.rows == 0) {
    throw FileError({{path, 2, 1, "(row)", "no data rows (the file holds only its header)"}});
  }
  read.crc32 = crc;
  return read;
}

std::string csv_cell(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::vector<std::string> csv_line_cells(std::string_view line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted) {
      if (c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
        cells.back() += '"';
        ++k;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

}  // namespace cdpr::io
