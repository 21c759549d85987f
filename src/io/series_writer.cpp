// Result series streamed to disk in fixed blocks, with their row count, size and CRC-32.
#include "cdpr/io/series_writer.hpp"

#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <limits>

#include <fmt/format.h>
#include <pthread.h>

#include "cdpr/error.hpp"
#include "cdpr/io/model_io.hpp"
#include "cdpr/io/results.hpp"
#include "crc32.hpp"
#include "shortest_double.hpp"

namespace cdpr::io {
namespace {

// A shortest round-trip double is at most 24 characters ("-2.2250738585072014e-308").
constexpr std::size_t kMaxDoubleChars = 24;

char* put(char* out, double value) {
  *out++ = ',';
  return internal::shortest_double(out, value);
}

char* put3(char* out, const Vec3& v) {
  out = put(out, v.x());
  out = put(out, v.y());
  return put(out, v.z());
}

}  // namespace

std::string crc32_hex(std::uint32_t crc) { return fmt::format("{:08x}", crc); }

nlohmann::ordered_json series_json(const SeriesInfo& info) {
  return {{"file", info.file},
          {"rows", info.rows},
          {"bytes", info.bytes},
          {"crc32", crc32_hex(info.crc32)}};
}

SeriesFile::SeriesFile(const std::string& dir, std::string name)
    : path_((std::filesystem::path(dir) / name).string()),
      name_(std::move(name)),
      buffer_(new char[kBufferSize]) {
  file_ = std::fopen(path_.c_str(), "wb");
  if (file_ == nullptr) {
    throw FileError(
        {{path_, 1, 1, "(root)", std::string("cannot create the file: ") + std::strerror(errno)}});
  }
  std::setvbuf(file_, nullptr, _IONBF, 0);  // our buffer is the only one
}

SeriesFile::~SeriesFile() {
  if (file_ != nullptr) std::fclose(file_);
}

void SeriesFile::flush() {
  if (used_ == 0) return;
  crc_state_ = internal::crc32_update(crc_state_, buffer_.get(), used_);
  if (std::fwrite(buffer_.get(), 1, used_, file_) != used_) {
    throw FileError(
        {{path_, 1, 1, "(root)", std::string("cannot write the file: ") + std::strerror(errno)}});
  }
  bytes_ += used_;
  used_ = 0;
}

char* SeriesFile::reserve(std::size_t n) {
  if (kBufferSize - used_ < n) flush();
  return buffer_.get() + used_;
}

void SeriesFile::write_line(std::string_view line) {
  std::size_t done = 0;
  while (done < line.size()) {  // a header may exceed one block
    const std::size_t n = std::min(line.size() - done, kBufferSize / 2);
    char* out = reserve(n);
    std::memcpy(out, line.data() + done, n);
    commit(out + n);
    done += n;
  }
  char* out = reserve(1);
  *out++ = '\n';
  commit(out);
}

SeriesInfo SeriesFile::close() {
  if (!closed_) {
    flush();
    const bool ok = std::fflush(file_) == 0;
    const int close_status = std::fclose(file_);
    file_ = nullptr;
    closed_ = true;
    if (!ok || close_status != 0) {
      throw FileError(
          {{path_, 1, 1, "(root)", std::string("cannot write the file: ") + std::strerror(errno)}});
    }
  }
  return {name_, rows_, bytes_, crc_state_};
}

TimeseriesWriter::TimeseriesWriter(const std::string& dir, const RobotModel& model,
                                   std::string name, const std::vector<std::string>& source_columns)
    : file_(dir, std::move(name)),
      source_columns_(static_cast<int>(source_columns.size())),
      last_t_(std::numeric_limits<double>::quiet_NaN()) {
  if (source_columns_ > kMaxSourceColumns) {
    throw InvalidArgument("at most " + std::to_string(kMaxSourceColumns) + " source columns");
  }
  const auto numbers = static_cast<std::size_t>(timeseries_number_columns(model) + source_columns_);
  // + the scratch room shortest_double() may write past the last cell
  max_row_bytes_ = numbers * (kMaxDoubleChars + 1) + 2 * kNumEventKinds + 1 + 48;
  std::string header = timeseries_header(model);
  for (const auto& c : source_columns) header += "," + c;
  file_.write_line(header);
}

void TimeseriesWriter::write(const SimulationSample& s) {
  char* out = file_.reserve(max_row_bytes_);
  out = internal::shortest_double(out, s.t);
  out = put3(out, s.position);
  out = put3(out, s.position_ref);
  out = put3(out, s.position - s.position_ref);
  out = put3(out, s.angles);
  out = put3(out, s.angles_ref);
  out = put3(out, s.angles - s.angles_ref);
  for (Eigen::Index r = 0; r < s.tensions.size(); ++r) out = put(out, s.tensions(r));
  for (Eigen::Index r = 0; r < s.tensions_ref.size(); ++r) out = put(out, s.tensions_ref(r));
  out = put3(out, s.voltage);
  out = put3(out, s.voltage_ref);
  out = put3(out, s.current);
  out = put3(out, s.torques);
  out = put3(out, s.disturbance);
  out = put(out, s.energy_residual);
  for (Eigen::Index j = 0; j < s.loop_lower.size(); ++j) {
    out = put(out, s.loop_lower(j));
    out = put(out, s.loop_upper(j));
  }
  out = put(out, s.tension_margin);
  for (Eigen::Index l = 0; l < s.line_forces.size(); ++l) out = put(out, s.line_forces(l));
  for (int e = 0; e < kNumEventKinds; ++e) {
    *out++ = ',';
    *out++ = ((s.events >> e) & 1U) != 0 ? '1' : '0';
  }
  for (int c = 0; c < source_columns_; ++c) {
    out = put(out, s.source_columns[static_cast<std::size_t>(c)]);
  }
  *out++ = '\n';
  file_.commit(out);
  file_.count_row();
  ++rows_;
  last_t_ = s.t;
}

BackgroundSink::BackgroundSink(SampleSink& target)
    : target_(target), slots_(new SimulationSample[kSlots]) {
  static_assert((kSlots & (kSlots - 1)) == 0 && kSlots % kWakeBatch == 0);
  thread_ = std::thread([this] { run(); });
}

BackgroundSink::~BackgroundSink() { stop(); }

void BackgroundSink::rethrow_if_failed() {
  if (failed_.load(std::memory_order_acquire)) {
    stop();
    std::rethrow_exception(error_);
  }
}

void BackgroundSink::write(const SimulationSample& sample) {
  rethrow_if_failed();
  const std::uint32_t h = head_.load(std::memory_order_relaxed);
  for (std::uint32_t t = tail_.load(std::memory_order_acquire); h - t == kSlots;
       t = tail_.load(std::memory_order_acquire)) {
    tail_.wait(t, std::memory_order_acquire);  // full: until the consumer frees a slot
    rethrow_if_failed();
  }
  slots_[h % kSlots] = sample;
  head_.store(h + 1, std::memory_order_release);
  if ((h + 1) % kWakeBatch == 0) {
    wake_.fetch_add(1, std::memory_order_seq_cst);
    wake_.notify_one();
  }
}

void BackgroundSink::run() noexcept {
  // signals go to the threads that poll the interrupt flag
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  pthread_setname_np(pthread_self(), "cdprsim-writer");  // for top, perf and gdb
  std::uint32_t t = tail_.load(std::memory_order_relaxed);
  for (;;) {
    // wake_ first: a batch or the stop that changes it after this load ends the wait below
    const std::uint32_t w = wake_.load(std::memory_order_seq_cst);
    const std::uint32_t h = head_.load(std::memory_order_acquire);
    if (h == t) {
      if (closing_.load(std::memory_order_seq_cst)) return;
      wake_.wait(w, std::memory_order_acquire);
      continue;
    }
    try {
      for (; t != h; ++t) {
        target_.write(slots_[t % kSlots]);
        tail_.store(t + 1, std::memory_order_release);
        // a producer waiting on a full ring wakes once per batch freed, not per slot
        if ((t + 1) % kWakeBatch == 0) tail_.notify_one();
      }
      tail_.notify_one();  // the ring is empty: a waiting producer has room
    } catch (...) {
      error_ = std::current_exception();
      failed_.store(true, std::memory_order_release);
      tail_.store(t + 1, std::memory_order_release);  // wakes a producer waiting on a full ring
      tail_.notify_one();
      return;
    }
  }
}

void BackgroundSink::stop() noexcept {
  if (!thread_.joinable()) return;
  closing_.store(true, std::memory_order_seq_cst);
  wake_.fetch_add(1, std::memory_order_seq_cst);
  wake_.notify_one();
  thread_.join();
}

void BackgroundSink::finish() {
  stop();
  if (failed_.load(std::memory_order_acquire)) std::rethrow_exception(error_);
}

}  // namespace cdpr::io
