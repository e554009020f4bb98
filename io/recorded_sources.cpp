#include "io/recorded_sources.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "io/atomic_file.hpp"
#include "nav/rotation.hpp"
#include "filters/truth_compare.hpp"

namespace shipnav::io {

// ---- IMU CSV -------------------------------------------------------------------------------------------------

ImuCsvFileSource::ImuCsvFileSource(const std::string& path, const ImuCsvOptions& options, TimeNs clock_offset_ns)
    : name_(path), lines_(path), reader_(options, path), offset_ns_(clock_offset_ns) {
  // Read up to the header so that a file lacking a column fails here, before the run starts.
  std::string_view line;
  while (reader_.report().header.empty() && lines_.next(&line)) {
    ImuSample s;
    if (reader_.feed(line, &s)) first_ = s;  // cannot happen before the header; kept for symmetry
  }
  reader_.finish();
}

std::optional<AnySample> ImuCsvFileSource::next() {
  if (first_) {
    ImuSample s = *first_;
    first_.reset();
    s.t_ns += offset_ns_;
    return AnySample(s);
  }
  if (done_) return std::nullopt;
  std::string_view line;
  while (lines_.next(&line)) {
    ImuSample s;
    if (reader_.feed(line, &s)) {
      s.t_ns += offset_ns_;
      return AnySample(s);
    }
  }
  done_ = true;
  return std::nullopt;
}

// ---- NMEA ----------------------------------------------------------------------------------------------------

namespace {

/// NOTE: early epoch flush is for live streams. Here the samples are taken after every line, so an epoch
/// flushed early could no longer be completed: when one epoch lost a sentence (a corrupt RMC / VTG / GST), the
/// next, intact epoch was emitted as soon as it matched that shorter set, and its own later sentences were
/// rejected (late_for_epoch) and its fix went out without velocity or sigmas. A file needs no early delivery
/// (the reorder window holds samples for seconds anyway): emit each epoch when the next one starts.
NmeaStreamOptions file_options(NmeaStreamOptions o) {
  o.early_epoch_flush = false;
  return o;
}

}  // namespace

NmeaFileSource::NmeaFileSource(const std::string& path, const NmeaStreamOptions& options, double reorder_window_s)
    : lines_(path), decoder_(path, file_options(options)),
      window_ns_(static_cast<TimeNs>(std::llround(reorder_window_s * 1e9))) {}

void NmeaFileSource::take() {
  NmeaSamples s = decoder_.take_samples();
  const auto put = [this](auto& v) {
    for (auto& x : v) {
      frontier_ = std::max(frontier_, x.t_ns);
      heap_.push(Item{x.t_ns, seq_++, AnySample(std::move(x))});
    }
  };
  put(s.gnss);
  put(s.heading);
  put(s.speed_log);
  put(s.rate_of_turn);
  put(s.attitude);
  max_buffered_ = std::max(max_buffered_, heap_.size());
}

std::optional<AnySample> NmeaFileSource::next() {
  for (;;) {
    if (!heap_.empty() && (eof_ || heap_.top().t <= frontier_ - window_ns_)) {
      AnySample s = std::move(const_cast<Item&>(heap_.top()).sample);
      heap_.pop();
      return s;
    }
    if (eof_) return std::nullopt;
    std::string_view line;
    if (lines_.next(&line)) {
      decoder_.feed_line(line, lines_.line_number());
    } else {
      decoder_.finish();
      eof_ = true;
    }
    take();
  }
}

// ---- truth ---------------------------------------------------------------------------------------------------

namespace {

constexpr std::array<const char*, 17> kTruthColumns = {
    "t_ns",   "lat_deg", "lon_deg", "h_m",    "vn_mps",           "ve_mps",           "vd_mps",
    "an_mps2", "ae_mps2", "ad_mps2", "omega_nb_x_radps", "omega_nb_y_radps", "omega_nb_z_radps", "q_nb_w",
    "q_nb_x", "q_nb_y",  "q_nb_z"};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t c = line.find(',', pos);
    out.push_back(line.substr(pos, c == std::string_view::npos ? std::string_view::npos : c - pos));
    if (c == std::string_view::npos) break;
    pos = c + 1;
  }
  return out;
}

}  // namespace

TruthCsvReader::TruthCsvReader(const std::string& path) : lines_(path) {
  std::string_view line;
  if (!lines_.next(&line)) throw std::invalid_argument(path + ": empty truth file");
  const auto names = split(line);
  for (const char* want : kTruthColumns) {
    int found = -1;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == want) found = static_cast<int>(i);
    }
    if (found < 0) throw std::invalid_argument(path + ": truth file lacks column " + want);
    col_.push_back(found);
  }
}

bool TruthCsvReader::advance() {
  std::string_view line;
  while (!eof_ && lines_.next(&line)) {
    if (line.empty()) continue;
    const auto f = split(line);
    std::array<double, kTruthColumns.size()> v{};
    TimeNs t = 0;
    bool ok = true;
    for (std::size_t i = 0; i < kTruthColumns.size() && ok; ++i) {
      const auto c = static_cast<std::size_t>(col_[i]);
      if (c >= f.size()) {
        ok = false;
      } else if (i == 0) {
        ok = parse_csv_time(f[c], ImuTimeUnit::kNanoseconds, &t) == CsvReject::kNone;
      } else {
        ok = parse_csv_double(f[c], &v[i]) == CsvReject::kNone;
      }
    }
    if (!ok || (b_ && t <= b_->t_ns)) {
      ++rejected_;
      continue;
    }
    TrajectoryPoint p;
    p.t_ns = t;
    p.pos = Geodetic{v[1] * rot::kDegToRad, v[2] * rot::kDegToRad, v[3]};
    p.v_n = Eigen::Vector3d(v[4], v[5], v[6]);
    p.a_n = Eigen::Vector3d(v[7], v[8], v[9]);
    p.omega_nb_b = Eigen::Vector3d(v[10], v[11], v[12]);
    p.q_nb = Eigen::Quaterniond(v[13], v[14], v[15], v[16]).normalized();
    a_ = b_;
    b_ = p;
    return true;
  }
  eof_ = true;
  return false;
}

std::optional<TrajectoryPoint> TruthCsvReader::at(TimeNs t_ns) {
  while (!b_ || b_->t_ns < t_ns) {
    if (!advance()) return std::nullopt;
  }
  if (b_->t_ns == t_ns) return b_;
  if (!a_ || a_->t_ns > t_ns) return std::nullopt;
  return filters::interpolate_truth(*a_, *b_, t_ns);
}

}  // namespace shipnav::io
