#include "io/track_recorder.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/utc_time.hpp"

namespace shipnav::io {

void TrackRecorderOptions::validate() const {
  if (!(interval_s >= 0.0 && interval_s <= 86400.0)) {
    throw std::invalid_argument("TrackRecorderOptions.interval_s must be in [0, 86400] s");
  }
}

TrackRecorderOptions make_track_recorder_options(const OutputConfig& cfg) {
  TrackRecorderOptions o;
  o.interval_s = cfg.track_interval_s;
  return o;
}

TrackRecorder::TrackRecorder(TrackRecorderOptions options) : opt_(std::move(options)) {
  opt_.validate();
  interval_ns_ = static_cast<TimeNs>(std::llround(opt_.interval_s * 1e9));
}

bool TrackRecorder::push(const filters::NavSolution& sol) {
  ++counters_.solutions;
  const Geodetic& p = sol.state.kin.pos;
  if (!sol.valid || sol.mode == filters::FilterMode::kUninitialized || !std::isfinite(p.lat_rad) ||
      !std::isfinite(p.lon_rad) || !std::isfinite(p.h_m) || std::fabs(p.lat_rad) > 1.5707963267948966) {
    ++counters_.skipped_invalid;
    return false;
  }
  TrackPoint pt;
  pt.t_ns = sol.t_ns;
  pt.lat_rad = p.lat_rad;
  pt.lon_rad = p.lon_rad;
  pt.h_m = p.h_m;
  pt.coasting = sol.mode != filters::FilterMode::kGnssAided;
  if (!points_.empty() && pt.t_ns <= points_.back().t_ns) {
    ++counters_.skipped_time;
    return false;
  }
  last_valid_ = pt;
  const std::int64_t slot = interval_ns_ > 0 ? floor_div(pt.t_ns, interval_ns_) : pt.t_ns;
  const bool new_slot = !last_slot_ || slot != *last_slot_;
  const bool mode_change = !points_.empty() && points_.back().coasting != pt.coasting;
  if (!new_slot && !mode_change) return false;
  if (new_slot) last_slot_ = slot;
  points_.push_back(pt);
  ++counters_.recorded;
  return true;
}

void TrackRecorder::finish() {
  if (!last_valid_) return;
  if (!points_.empty() && points_.back().t_ns >= last_valid_->t_ns) return;
  points_.push_back(*last_valid_);
  ++counters_.recorded;
}

std::size_t TrackRecorder::outage_count() const {
  std::size_t n = 0;
  for (const auto& s : segments()) n += s.coasting ? 1 : 0;
  return n;
}

FileStats TrackRecorder::write_kml(const std::string& path) const {
  return io::write_kml(path, points_, opt_.writer);
}

FileStats TrackRecorder::write_gpx(const std::string& path) const {
  return io::write_gpx(path, points_, opt_.writer);
}

TrackFiles TrackRecorder::write(const std::string& directory, const std::string& base_name, bool kml,
                                bool gpx) const {
  TrackFiles out;
  if (!kml && !gpx) return out;
  if (points_.empty()) throw std::invalid_argument("track '" + base_name + "': no valid solution was recorded");
  if (base_name.empty() || base_name.find('/') != std::string::npos) {
    throw std::invalid_argument("track base name '" + base_name + "' must be a non-empty file name");
  }
  ensure_directory(directory);
  const std::string stem = directory.empty() ? base_name : directory + "/" + base_name;
  if (kml) out.kml = write_kml(stem + ".kml");
  if (gpx) out.gpx = write_gpx(stem + ".gpx");
  return out;
}

}  // namespace shipnav::io
