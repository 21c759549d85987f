/// @file
/// Result series written as they are produced: an append-only CSV file with a large block buffer
/// that keeps the row count, the byte count and the CRC-32 of every byte written (the `series`
/// block of summary.json, checked by `cdprsim report`), and the SampleSink that formats
/// simulate()'s samples into it with the shortest round-trip representation of each double.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cdpr/sim/simulator.hpp"

namespace cdpr::io {

/// What a finished series file holds (summary.json `series`).
struct SeriesInfo {
  std::string file;        ///< name inside the result folder, e.g. "timeseries.csv"
  long rows{0};            ///< data rows, the header not counted
  std::uint64_t bytes{0};  ///< file size, header included
  std::uint32_t crc32{0};  ///< CRC-32 (IEEE 802.3, as zlib and `crc32(1)`) of the whole file
};

/// {"file": ..., "rows": N, "bytes": B, "crc32": "8 lowercase hex digits"}.
[[nodiscard]] nlohmann::ordered_json series_json(const SeriesInfo& info);
/// The 8 lowercase hex digits of a CRC-32.
[[nodiscard]] std::string crc32_hex(std::uint32_t crc);

/// An append-only file written through one fixed buffer: memory does not grow with the file.
/// Throws FileError when the file cannot be opened or a block cannot be written.
class SeriesFile {
 public:
  /// One block [bytes]: large enough that a write is cheap beside its formatting, small enough
  /// that its pages stay in cache (each page's first touch is a page fault, about 9 us on a small
  /// VM: a 1 MB block cost 2.3 ms a run).
  static constexpr std::size_t kBufferSize = std::size_t{1} << 16;

  /// Creates (truncates) `dir/name`.
  SeriesFile(const std::string& dir, std::string name);
  ~SeriesFile();
  SeriesFile(const SeriesFile&) = delete;
  SeriesFile& operator=(const SeriesFile&) = delete;

  /// Room for at least n more bytes (n <= kBufferSize): write at the pointer, then commit().
  [[nodiscard]] char* reserve(std::size_t n);
  void commit(char* end) noexcept { used_ = static_cast<std::size_t>(end - buffer_.get()); }
  /// Appends a whole line plus '\n' (the header); counts no row.
  void write_line(std::string_view line);
  /// Counts one data row (the caller has written it, newline included).
  void count_row() noexcept { ++rows_; }
  /// Flushes, closes and returns the file's figures. Idempotent.
  SeriesInfo close();
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  void flush();

  std::string path_, name_;
  std::FILE* file_{nullptr};
  std::unique_ptr<char[]> buffer_;
  std::size_t used_{0};
  long rows_{0};
  std::uint64_t bytes_{0};
  std::uint32_t crc_state_{0};  ///< CRC-32 of the bytes flushed so far
  bool closed_{false};
};

/// timeseries.csv of a simulate() run (docs/scenario-format.md sec. 7.1): the header of
/// timeseries_header(model), then one row per sample as it arrives. No heap allocation per row.
class TimeseriesWriter final : public SampleSink {
 public:
  /// Creates dir/name and writes its header. `source_columns` (at most kMaxSourceColumns names
  /// with units) end every row with SimulationSample::source_columns (a ReferenceSource's).
  TimeseriesWriter(const std::string& dir, const RobotModel& model,
                   std::string name = "timeseries.csv",
                   const std::vector<std::string>& source_columns = {});
  void write(const SimulationSample& sample) override;
  /// Largest t written so far [s] (NaN before the first row).
  [[nodiscard]] double last_time() const noexcept { return last_t_; }
  [[nodiscard]] long rows() const noexcept { return rows_; }
  SeriesInfo close() { return file_.close(); }

 private:
  SeriesFile file_;
  std::size_t max_row_bytes_;
  int source_columns_{0};
  long rows_{0};
  double last_t_;
};

/// Hands every sample to `target` on a thread of its own, so formatting, CRC and disk writes
/// overlap the simulation. The samples pass through a single-producer single-consumer ring of
/// kSlots copies: memory stays bounded (kSlots x sizeof(SimulationSample), about 0.3 MB) however
/// long the run, and the producer waits while the ring is full. An exception of `target` (a
/// write error) is rethrown to the producer by the next write() or by finish(). SIGINT and
/// SIGTERM stay with the other threads (the run's interrupt flag is polled there).
class BackgroundSink final : public SampleSink {
 public:
  /// Ring capacity [samples], a power of 2. The writer only just keeps up with the paper case's
  /// simulation, so the ring must absorb its bursts (a block's write): 64 or 128 slots made the
  /// simulation thread wait 2-4 ms a run, 512 gained nothing over 256 (282 KB).
  static constexpr std::uint32_t kSlots = 256;
  explicit BackgroundSink(SampleSink& target);
  /// Drains and joins; an error then is dropped (finish() reports it).
  ~BackgroundSink() override;
  BackgroundSink(const BackgroundSink&) = delete;
  BackgroundSink& operator=(const BackgroundSink&) = delete;
  void write(const SimulationSample& sample) override;
  /// Waits until `target` has every sample, stops the thread; rethrows its error. Idempotent.
  void finish();

 private:
  void run() noexcept;
  void stop() noexcept;
  void rethrow_if_failed();

  // the consumer is woken once per kWakeBatch samples (and at the end), not per sample
  static constexpr std::uint32_t kWakeBatch = 128;
  SampleSink& target_;
  std::unique_ptr<SimulationSample[]> slots_;
  std::atomic<std::uint32_t> head_{0};  ///< samples pushed (producer), mod 2^32
  std::atomic<std::uint32_t> tail_{0};  ///< samples handed on (consumer), mod 2^32
  std::atomic<std::uint32_t> wake_{
      0};  ///< bumped per batch and at the stop: the consumer sleeps on it
  std::atomic<bool> closing_{false};
  std::atomic<bool> failed_{false};
  std::exception_ptr error_;  ///< written by the consumer before failed_
  std::thread thread_;
};

}  // namespace cdpr::io
