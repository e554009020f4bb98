#pragma once
/// @file
/// @brief Streaming sample sources over recorded files, for `shipnav run`: memory stays bounded (one read block
/// per file plus the samples decoded but not yet merged), however long the voyage.
///   ImuCsvFileSource     IMU CSV (io/imu_csv_reader.hpp options), clock offset to UTC applied
///   NmeaFileSources      one NMEA log -> five time-ordered sources (gnss, heading, speed log, rate of turn,
///                        attitude) sharing one io::NmeaStreamDecoder that reads on demand
///   TruthCsvReader       the simulator's truth.csv, read forward, interpolated at a requested time
/// Every file's rejections are kept in its report (counted by reason, with line numbers).
#include <deque>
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

/// One NMEA log read on demand. Call sources() once and add them all to a SampleMerger; the object must
/// outlive the merge.
class NmeaFileSources {
 public:
  NmeaFileSources(const std::string& path, const NmeaStreamOptions& options);
  ~NmeaFileSources();
  NmeaFileSources(const NmeaFileSources&) = delete;
  NmeaFileSources& operator=(const NmeaFileSources&) = delete;

  /// The five per-kind sources (named "<path>:gnss", ...), in the order of SampleMerger::add_nmea.
  std::vector<std::unique_ptr<SampleSource>> sources();
  /// The decoder's report (complete once every source is exhausted).
  const NmeaStreamReport& report() const;

  struct State;

 private:
  std::shared_ptr<State> state_;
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
