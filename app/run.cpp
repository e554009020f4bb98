#include "app/run.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <ostream>
#include <queue>
#include <stdexcept>
#include <thread>
#include <variant>

#include "app/dds_publisher.hpp"
#include "io/nav_csv_writer.hpp"
#include "io/nmea_output.hpp"
#include "io/recorded_sources.hpp"
#include "io/sample_merge.hpp"
#include "io/track_recorder.hpp"
#include "io/udp_source.hpp"
#include "nav/rotation.hpp"

namespace shipnav::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Time slots for decimating the outputs: a row when the solution enters a new slot of `interval`.
class Decimator {
 public:
  explicit Decimator(double interval_s) : interval_ns_(static_cast<TimeNs>(std::llround(interval_s * 1e9))) {}
  bool due(TimeNs t) {
    if (interval_ns_ <= 0) return true;
    const TimeNs slot = t >= 0 ? t / interval_ns_ : -((-t + interval_ns_ - 1) / interval_ns_);
    if (last_ && *last_ == slot) return false;
    last_ = slot;
    return true;
  }

 private:
  TimeNs interval_ns_;
  std::optional<TimeNs> last_;
};

/// A live sample from UDP waiting to be merged (ordered by time, then arrival).
struct Live {
  TimeNs t = 0;
  std::uint64_t seq = 0;
  io::AnySample sample;
  bool operator>(const Live& o) const { return t != o.t ? t > o.t : seq > o.seq; }
};

}  // namespace

filters::NavigatorOptions navigator_options(const io::Config& cfg) {
  filters::NavigatorOptions o;
  o.output_interval_s = cfg.filter.output_interval_s;
  o.alignment = cfg.filter.alignment;
  return o;
}

RunSummary run_navigation(const RunOptions& options) {
  const io::Config& cfg = options.config;
  const io::InputConfig& in = cfg.input;
  const auto wall0 = Clock::now();
  RunSummary sum;

  // ---- inputs ----
  std::string imu_path = in.imu_csv;
  std::vector<std::string> nmea_paths;
  std::string truth_path = in.truth_csv;
  if (!in.voyage_dir.empty()) {
    const fs::path d(in.voyage_dir);
    if (!fs::is_directory(d)) throw std::invalid_argument("input.voyage_dir: '" + in.voyage_dir + "' is not a directory");
    if (imu_path.empty()) imu_path = (d / "imu.csv").string();
    for (const char* f : {"gnss.nmea", "heading.nmea", "speedlog.nmea"}) {
      if (fs::exists(d / f)) nmea_paths.push_back((d / f).string());
    }
    if (truth_path.empty() && fs::exists(d / "truth.csv")) truth_path = (d / "truth.csv").string();
  }
  for (const auto& f : in.nmea_files) nmea_paths.push_back(f.path);
  if (imu_path.empty()) {
    throw std::invalid_argument("input: no IMU data configured (set input.imu_csv or input.voyage_dir)");
  }
  if (in.udp.enabled && !options.realtime) {
    throw std::invalid_argument("input.udp.enabled: live UDP input needs `shipnav run --realtime`");
  }

  io::SampleMerger merger;
  auto imu_src = std::make_unique<io::ImuCsvFileSource>(imu_path, in.imu_csv_options, in.imu_clock_offset_ns);
  const io::ImuCsvFileSource* imu_view = imu_src.get();
  merger.add(std::move(imu_src));  // first: at equal times the filter predicts before it updates
  io::NmeaStreamOptions nopt;
  nopt.parse.checksum = in.nmea_checksum;
  std::vector<const io::NmeaFileSource*> nmea;  // owned by the merger, which outlives the loop
  for (const auto& p : nmea_paths) {
    auto src = std::make_unique<io::NmeaFileSource>(p, nopt);
    nmea.push_back(src.get());
    merger.add(std::move(src));
  }
  std::optional<io::TruthCsvReader> truth;
  if (!truth_path.empty()) truth.emplace(truth_path);

  std::optional<io::UdpSource> udp;
  std::optional<io::NmeaStreamDecoder> udp_decoder;
  if (in.udp.enabled) {
    io::UdpSourceOptions uo;
    uo.bind_address = in.udp.bind_address;
    uo.port = static_cast<std::uint16_t>(in.udp.port);
    uo.multicast_group = in.udp.multicast_group;
    udp.emplace(uo);
    udp_decoder.emplace(udp->name(), nopt);
  }

  // ---- outputs ----
  const io::OutputConfig& out_cfg = cfg.output;
  std::unique_ptr<io::NavCsvWriter> csv;
  std::unique_ptr<io::NmeaOutput> nmea_out;
  io::TrackRecorder tracks(io::make_track_recorder_options(out_cfg));
  if (options.write_outputs) {
    if (!out_cfg.directory.empty()) fs::create_directories(out_cfg.directory);
    if (out_cfg.nav_csv) {
      csv = std::make_unique<io::NavCsvWriter>(out_cfg.path("nav.csv"), truth.has_value());
      sum.outputs.push_back(csv->path());
    }
    nmea_out = std::make_unique<io::NmeaOutput>(io::make_nmea_output_options(out_cfg));
  }
  Decimator csv_slots(out_cfg.nav_csv_interval_s);
  filters::TruthComparator comparator;

  // Optional DDS output (dds.enabled); publishing never blocks the loop.
  DdsPublisher dds(cfg.dds);
  Eigen::Vector3d last_gyro_b_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_accel_b_mps2 = Eigen::Vector3d::Zero();

  // ---- the filter ----
  filters::NavigatorOptions nav_opt = navigator_options(cfg);
  nav_opt.bias_seed = options.bias_seed;
  io::NavNmeaAux aux;
  const auto on_solution = [&](const filters::NavSolution& s) {
    ++sum.solutions;
    std::optional<Eigen::Matrix<double, 9, 1>> err;
    if (truth && s.valid) {
      if (const auto tp = truth->at(s.t_ns)) {
        err = filters::solution_error(s, *tp);
        comparator.add(s, *tp);
      }
    }
    if (csv && csv_slots.due(s.t_ns)) csv->write(s, err);
    if (nmea_out) nmea_out->push(s, aux);
    tracks.push(s);
    dds.publish(s, last_gyro_b_radps, last_accel_b_mps2);
    if (options.on_solution) options.on_solution(s);
  };
  filters::Navigator navigator(cfg.filter.ekf, nav_opt, on_solution);

  const auto deliver = [&](const io::AnySample& sample) {
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, ImuSample>) {
            ++sum.imu_samples;
            const double inv_dt = x.kind == ImuKind::kRate ? 1.0 : 1.0 / (1e-9 * static_cast<double>(x.dt_ns));
            last_gyro_b_radps = x.gyro * inv_dt;
            last_accel_b_mps2 = x.accel * inv_dt;
            aux.omega_ib_b_radps = last_gyro_b_radps;
            navigator.push(x);
          } else if constexpr (std::is_same_v<T, GnssFix>) {
            ++sum.gnss_fixes;
            aux.last_fix_quality = x.quality;
            navigator.push(x);
          } else if constexpr (std::is_same_v<T, HeadingSample>) {
            ++sum.headings;
            navigator.push(x);
          } else if constexpr (std::is_same_v<T, SpeedLogSample>) {
            ++sum.speed_log_samples;
            navigator.push(x);
          } else {
            ++sum.unused_samples;
          }
        },
        sample);
  };

  // ---- the loop: merge files (and live UDP), pace when asked, stop on request ----
  std::priority_queue<Live, std::vector<Live>, std::greater<Live>> live;
  std::uint64_t live_seq = 0;
  const auto take_udp = [&](int timeout_ms) {
    if (!udp) return false;
    bool any = false;
    if (auto d = udp->receive(timeout_ms)) {
      udp_decoder->feed_datagram(d->data, d->number, d->receive_time_ns, d->truncated);
      std::vector<io::UdpDatagram> more;
      udp->receive_pending(&more);
      for (const auto& m : more) udp_decoder->feed_datagram(m.data, m.number, m.receive_time_ns, m.truncated);
      sum.udp_datagrams += 1 + more.size();
      any = true;
    }
    io::NmeaSamples s = udp_decoder->take_samples();
    auto put = [&](auto& v) {
      for (auto& x : v) live.push(Live{x.t_ns, live_seq++, io::AnySample(std::move(x))});
    };
    put(s.gnss);
    put(s.heading);
    put(s.speed_log);
    put(s.rate_of_turn);
    put(s.attitude);
    return any;
  };

  std::optional<io::MergedSample> pending = merger.next();
  const TimeNs t0 = pending ? pending->t_ns : 0;
  sum.first_sample_ns = t0;
  // NOTE: with live input a sample is held for input.udp.hold_s of wall time before it is delivered, so that
  // datagrams stamped at the same instant, which travel through the network, are merged before it.
  const double hold_s = udp ? in.udp.hold_s : 0.0;
  auto last_udp = Clock::now();
  for (;;) {
    if (options.stop && options.stop->load(std::memory_order_relaxed)) {
      sum.interrupted = true;
      break;
    }
    const bool have_live = !live.empty();
    if (!pending && !have_live) {
      if (!udp) break;
      // Files done: keep listening until the stream falls silent.
      if (take_udp(100)) {
        last_udp = Clock::now();
      } else if (std::chrono::duration<double>(Clock::now() - last_udp).count() > in.udp.idle_timeout_s) {
        break;
      }
      continue;
    }
    const bool from_live = have_live && (!pending || live.top().t < pending->t_ns);
    const TimeNs t = from_live ? live.top().t : pending->t_ns;
    if (options.realtime) {
      const auto due = wall0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                   1e-9 * static_cast<double>(t - t0) / options.speed + hold_s));
      const auto now = Clock::now();
      if (now < due) {
        const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(due - now).count();
        const int slice = static_cast<int>(std::min<long long>(100, std::max<long long>(1, wait_ms)));
        if (udp) {
          if (take_udp(slice)) last_udp = Clock::now();
        } else {
          std::this_thread::sleep_for(std::chrono::milliseconds(slice));
        }
        continue;  // re-evaluate: a live sample may now come first, or the stop flag may be set
      }
    }
    if (from_live) {
      deliver(live.top().sample);
      live.pop();
    } else {
      deliver(pending->sample);
      sum.last_sample_ns = pending->t_ns;
      pending = merger.next();
    }
    if (udp && !options.realtime) take_udp(0);
  }
  if (udp_decoder) {
    udp_decoder->finish();
    take_udp(0);
    while (!live.empty()) {
      deliver(live.top().sample);
      live.pop();
    }
  }
  navigator.finish();

  // ---- wrap up ----
  sum.initialized = navigator.initialized();
  sum.init_time_ns = navigator.init_time_ns();
  sum.alignment_status = navigator.alignment_status();
  sum.final_solution = navigator.solution();
  if (truth) sum.truth = comparator.stats();
  {
    const io::ImuCsvReport& r = imu_view->report();
    sum.inputs.push_back({r.source, r.accepted, r.rejected, r.summary()});
  }
  for (const io::NmeaFileSource* n : nmea) {
    const io::NmeaStreamReport& r = n->report();
    sum.inputs.push_back({r.source, r.accepted, r.rejected, r.summary()});
  }
  if (udp_decoder) {
    const io::NmeaStreamReport& r = udp_decoder->report();
    sum.inputs.push_back({r.source, r.accepted, r.rejected, r.summary()});
  }
  if (csv) {
    csv->close();
    if (!csv->error().empty()) {
      sum.problems.push_back(fmt::format("{} ({} rows not written)", csv->error(), csv->rows_lost()));
    }
  }
  if (nmea_out) {
    nmea_out->close();
    const io::NmeaOutputStatus& st = nmea_out->status();
    if (!st.log.ok) sum.problems.push_back("NMEA log: " + st.log.last_error);
    if (!st.udp.ok) sum.problems.push_back("NMEA UDP: " + st.udp.last_error);
    if (!nmea_out->options().log_path.empty()) sum.outputs.push_back(nmea_out->options().log_path);
  }
  if (options.write_outputs && (out_cfg.kml || out_cfg.gpx)) {
    tracks.finish();
    try {
      const io::TrackFiles f = tracks.write(out_cfg.directory, "track", out_cfg.kml, out_cfg.gpx);
      if (f.kml) sum.outputs.push_back(out_cfg.path("track.kml"));
      if (f.gpx) sum.outputs.push_back(out_cfg.path("track.gpx"));
    } catch (const std::exception& e) {
      sum.problems.push_back(std::string("tracks: ") + e.what());
    }
  }
  sum.dds = dds.finish(2.0);
  sum.wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  return sum;
}

void print_run_summary(std::ostream& out, const RunSummary& s) {
  constexpr double kR2D = rot::kRadToDeg;
  fmt::print(out, "shipnav run\n===========\n");
  fmt::print(out, "data   {:.1f} s of sensor time in {:.2f} s wall ({:.0f}x real time){}\n", s.data_span_s(), s.wall_s,
             s.wall_s > 0 ? s.data_span_s() / s.wall_s : 0.0, s.interrupted ? "  [interrupted]" : "");
  fmt::print(out, "inputs IMU {}  GNSS {}  heading {}  speed log {}  not fused {}{}\n", s.imu_samples, s.gnss_fixes,
             s.headings, s.speed_log_samples, s.unused_samples,
             s.udp_datagrams ? fmt::format("  (UDP datagrams {})", s.udp_datagrams) : std::string());
  for (const InputStats& i : s.inputs) {
    fmt::print(out, "  {:<40} accepted {:>9}  rejected {:>6}{}\n", i.name, i.accepted, i.rejected,
               i.rejected ? "  " + i.detail : std::string());
  }
  if (!s.initialized) {
    fmt::print(out, "filter not initialised: {}\n", s.alignment_status);
  } else {
    const filters::NavSolution& f = s.final_solution;
    const filters::HealthReport& h = f.health;
    fmt::print(out, "filter aligned at +{:.1f} s; {} solutions; final mode {}{}\n",
               1e-9 * static_cast<double>(s.init_time_ns - s.first_sample_ns), s.solutions, filters::to_string(f.mode),
               f.alerts ? " alerts " + filters::alerts_to_string(f.alerts) : std::string());
    fmt::print(out, "  GNSS fused {} rejected {}; heading fused {} rejected {}; speed log fused {} rejected {}; IMU rejected {}\n",
               h.gnss_position.fused, h.gnss_position.rejected_total(), h.heading.fused, h.heading.rejected_total(),
               h.speed_log.fused, h.speed_log.rejected_total(), h.imu.rejected_total());
    fmt::print(out, "  final gyro bias [{:.5f} {:.5f} {:.6f}] deg/s  accel bias [{:.5f} {:.5f} {:.5f}] m/s^2\n",
               f.state.gyro_bias_b.x() * kR2D, f.state.gyro_bias_b.y() * kR2D, f.state.gyro_bias_b.z() * kR2D,
               f.state.accel_bias_b.x(), f.state.accel_bias_b.y(), f.state.accel_bias_b.z());
  }
  if (s.truth) {
    const filters::TruthErrorStats& t = *s.truth;
    fmt::print(out, "accuracy against truth ({} epochs; estimate - truth):\n", t.epochs);
    fmt::print(out, "  {:<16} {:>10} {:>10} {:>10}   {:>10} {:>10} {:>10}   {}\n", "", "RMS N/x", "RMS E/y", "RMS D/z",
               "max N/x", "max E/y", "max D/z", "inside 3 sigma");
    const auto row = [&out](const char* name, const filters::AxisStats& a, double scale, int decimals) {
      fmt::print(out, "  {:<16} {:>10.{}f} {:>10.{}f} {:>10.{}f}   {:>10.{}f} {:>10.{}f} {:>10.{}f}   {:.1f}% {:.1f}% {:.1f}%\n",
                 name, a.rms.x() * scale, decimals, a.rms.y() * scale, decimals, a.rms.z() * scale, decimals,
                 a.max_abs.x() * scale, decimals, a.max_abs.y() * scale, decimals, a.max_abs.z() * scale, decimals,
                 100 * a.inside_3sigma.x(), 100 * a.inside_3sigma.y(), 100 * a.inside_3sigma.z());
    };
    row("position [m]", t.position_ned_m, 1.0, 3);
    row("velocity [m/s]", t.velocity_ned_mps, 1.0, 4);
    row("roll/pitch/hdg", t.rpy_rad, kR2D, 4);
    fmt::print(out, "  horizontal position: RMS {:.3f} m, max {:.3f} m\n", t.horizontal_rms_m, t.horizontal_max_m);
  }
  if (!s.dds.empty()) fmt::print(out, "{}\n", s.dds);
  for (const auto& o : s.outputs) fmt::print(out, "wrote {}\n", o);
  for (const auto& p : s.problems) fmt::print(out, "PROBLEM {}\n", p);
}

}  // namespace shipnav::app
