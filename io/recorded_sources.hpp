#pragma once
/// @file
/// @brief Streaming sample sources over recorded files, for `shipnav run`: memory stays bounded (one read block
/// per file plus the samples decoded but not yet merged), however long the voyage.
///   ImuCsvFileSource     IMU CSV (io/imu_csv_reader.hpp options), clock offset to UTC applied
///   NmeaFileSource       one NMEA log -> one time-ordered source of every kind in it (a short reorder buffer
///                        behind the decoder)
///   TruthCsvReader       the simulator's truth.csv, read forward, interpolated at a requested time
/// Every file's rejections are kept in its report (counted by reason, with line numbers).
#include <functional>
#include <limits>
#include <queue>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/imu_csv_reader.hpp"
#include "io/line_reader.hpp"
#include "io/nmea_stream.hpp"
#include "io/sample_merge.hpp"
#include "nav/trajectory_generator.hpp"

namespace shipnav::io {

class ImuCsvFileSource final : public SampleSource {
 public:
  /// Opens the file (IoError) and reads up to the header (ImuCsvFormatError for a missing column).
  ImuCsvFileSource(const std::string& path, const ImuCsvOptions& options, TimeNs clock_offset_ns = 0);
  std::optional<AnySample> next() override;
  const std::string& name() const override { return name_; }
  /// Counts so far (complete once next() returned nullopt).
  const ImuCsvReport& report() const noexcept { return reader_.report(); }

 private:
  std::string name_;
  LineReader lines_;
  ImuCsvLineReader reader_;
  TimeNs offset_ns_;
  std::optional<ImuSample> first_;  ///< read while looking for the header
  bool done_ = false;
};

/// One NMEA log read on demand, as one time-ordered source of every kind it holds (GNSS fixes, headings,
/// speed log, rate of turn, attitude). The decoder emits a GNSS epoch only when the next one starts, so kinds
/// come out of it slightly out of step: samples wait in a reorder buffer until the file has reached
/// `reorder_window_s` past them (memory: that window's worth of samples, whatever the file's length). A sample
/// later than the window is delivered where it stands and the merge counts it as out of order. The decoder runs
/// with early_epoch_flush off (whatever `options` says): each GNSS epoch is emitted when the next one starts, so
/// every sentence of an epoch joins its fix even when a neighbouring epoch lost sentences to corruption.
class NmeaFileSource final : public SampleSource {
 public:
  /// Opens the file (IoError).
  NmeaFileSource(const std::string& path, const NmeaStreamOptions& options, double reorder_window_s = 5.0);
  std::optional<AnySample> next() override;
  const std::string& name() const override { return lines_.path(); }
  /// The decoder's report (complete once next() returned nullopt).
  const NmeaStreamReport& report() const { return decoder_.report(); }
  /// Most samples held in the reorder buffer at once (for the memory test).
  std::size_t max_buffered() const noexcept { return max_buffered_; }

 private:
  struct Item {
    TimeNs t = 0;
    std::uint64_t seq = 0;
    AnySample sample;
    bool operator>(const Item& o) const { return t != o.t ? t > o.t : seq > o.seq; }
  };
  void take();
  LineReader lines_;
  NmeaStreamDecoder decoder_;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap_;
  TimeNs window_ns_;
  TimeNs frontier_ = std::numeric_limits<TimeNs>::min();
  std::uint64_t seq_ = 0;
  std::size_t max_buffered_ = 0;
  bool eof_ = false;
};

/// Reads the simulator's truth CSV forward and interpolates it (linear in position / velocity / acceleration /
/// body rate, SLERP in attitude) at non-decreasing query times.
class TruthCsvReader {
 public:
  /// Throws IoError, or std::invalid_argument for a header lacking a column.
  explicit TruthCsvReader(const std::string& path);
  /// The truth at t_ns, or nullopt outside the file's time span (or after a bad row). Queries must not go back.
  std::optional<TrajectoryPoint> at(TimeNs t_ns);
  std::uint64_t rejected_rows() const noexcept { return rejected_; }

 private:
  bool advance();
  LineReader lines_;
  std::vector<int> col_;  ///< column index of each needed field
  std::optional<TrajectoryPoint> a_, b_;
  bool eof_ = false;
  std::uint64_t rejected_ = 0;
};

}  // namespace shipnav::io
