#pragma once
/// @file
/// @brief Collects the track of a run from the navigation solutions and writes it as KML 2.2 and GPX 1.1 at
/// the end (io/track_writer, atomic writes). GNSS outages (every mode other than GNSS-aided) become their own
/// segments (KML style #coasting, GPX trkseg with shipnav:coasting = true and fix none).
///
/// Sampling: one point per interval_s on the solution time axis (the first valid solution in each slot
/// floor(t / interval), so 1 s points fall on whole UTC seconds), plus a point at every change between aided
/// and coasting (so a segment boundary is exact to one solution, not one interval), plus the last solution
/// (finish()). Invalid solutions (not valid, uninitialised, non-finite position) and solutions whose time does
/// not advance are skipped and counted.
///
/// NOTE: points are kept in memory (32 bytes each: a 30-day voyage at 1 s is ~80 MB); choose interval_s
/// accordingly for very long runs.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "filters/nav_solution.hpp"
#include "io/output_config.hpp"
#include "io/track_writer.hpp"

namespace shipnav::io {

struct TrackRecorderOptions {
  double interval_s = 1.0;  ///< >= 0; 0 records every valid solution
  TrackWriterOptions writer;
  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

struct TrackRecorderCounters {
  std::uint64_t solutions = 0;       ///< push() calls
  std::uint64_t recorded = 0;        ///< points kept
  std::uint64_t skipped_invalid = 0; ///< not valid / uninitialised / non-finite
  std::uint64_t skipped_time = 0;    ///< time not after the previous recorded point
};

/// The options of the `output` config section (track_interval_s); the writer options keep their defaults.
TrackRecorderOptions make_track_recorder_options(const OutputConfig& cfg);

/// What write() wrote.
struct TrackFiles {
  std::optional<FileStats> kml;
  std::optional<FileStats> gpx;
};

class TrackRecorder {
 public:
  /// Throws std::invalid_argument for invalid options.
  explicit TrackRecorder(TrackRecorderOptions options = {});

  /// Takes one solution (time order); returns true when a point was recorded.
  bool push(const filters::NavSolution& sol);
  /// End of the run: records the last valid solution if it is not already the last point. Idempotent.
  void finish();

  const std::vector<TrackPoint>& points() const noexcept { return points_; }
  std::vector<TrackSegment> segments() const { return split_track_segments(points_); }
  /// Number of coasting (outage) segments.
  std::size_t outage_count() const;
  const TrackRecorderCounters& counters() const noexcept { return counters_; }

  std::string kml() const { return render_kml(points_, opt_.writer); }
  std::string gpx() const { return render_gpx(points_, opt_.writer); }
  /// Writes `<path>` atomically (IoError on failure; the previous file, if any, is left untouched).
  FileStats write_kml(const std::string& path) const;
  FileStats write_gpx(const std::string& path) const;
  /// Writes the enabled files into `directory` (created if needed) as `<base_name>.kml` / `<base_name>.gpx`.
  /// Throws IoError; std::invalid_argument if there are no points (an empty track is not a track).
  TrackFiles write(const std::string& directory, const std::string& base_name, bool kml, bool gpx) const;

 private:
  TrackRecorderOptions opt_;
  TimeNs interval_ns_ = 0;
  std::vector<TrackPoint> points_;
  std::optional<std::int64_t> last_slot_;
  std::optional<TrackPoint> last_valid_;  // most recent valid solution, recorded or not
  TrackRecorderCounters counters_;
};

}  // namespace shipnav::io
