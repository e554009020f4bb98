// io/track_recorder: sampling on the solution time axis, mode changes recorded exactly, invalid / non-advancing
// solutions skipped and counted, outage segments in KML and GPX, atomic writes, and the files validated by
// tests/io/track_oracle.py (python3-gpxpy for GPX 1.1, xml.etree for KML) against the recorded points.
#include "io/track_recorder.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "io/utc_time.hpp"
#include "nav/rotation.hpp"
#include "tests/io/python_oracle.hpp"

namespace shipnav::io {
namespace {

using filters::FilterMode;
using filters::NavSolution;
namespace fs = std::filesystem;
constexpr double kDeg = rot::kDegToRad;
const TimeNs kT0 = 1767225600LL * kNsPerSecond;

NavSolution solution(TimeNs t, FilterMode mode) {
  NavSolution s;
  s.t_ns = t;
  s.valid = true;
  s.mode = mode;
  const double dt = to_seconds(t - kT0);
  // A ship steaming north-east at ~5 m/s from Tokyo Bay (lat != lon everywhere, as the oracle requires).
  s.state.kin.pos = {(35.3 + 3e-5 * dt) * kDeg, (139.7 + 4e-5 * dt) * kDeg, 40.0 + 0.01 * dt};
  return s;
}

/// Mode of the voyage at time dt [s]: aided, an outage (heading coasting) 60..90 s, free inertial 90..100 s,
/// aided again.
FilterMode mode_at(double dt) {
  if (dt >= 60.0 && dt < 90.0) return FilterMode::kHeadingCoasting;
  if (dt >= 90.0 && dt < 100.0) return FilterMode::kFreeInertial;
  return FilterMode::kGnssAided;
}

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) {
    path = fs::temp_directory_path() / ("shipnav_track_recorder_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

TEST(TrackRecorder, SamplesOncePerIntervalAndAtEveryModeChange) {
  TrackRecorderOptions o;
  o.interval_s = 5.0;
  TrackRecorder rec(o);
  // 150 s of 10 Hz solutions, starting 0.05 s after a whole second.
  const TimeNs start = kT0 + 50'000'000;
  for (int i = 0; i < 1500; ++i) {
    const TimeNs t = start + i * 100'000'000LL;
    rec.push(solution(t, mode_at(to_seconds(t - kT0))));
  }
  rec.finish();
  const auto& p = rec.points();
  // Slots of 5 s: 0..145 s -> 30 points; the mode changes at 60 s and 100 s fall on slot starts (already
  // recorded there), the change at 90 s (coasting -> free inertial) keeps the coasting flag: no extra point.
  // Plus the last solution (149.95 s) from finish(): 31.
  ASSERT_EQ(p.size(), 31u);
  EXPECT_EQ(p.front().t_ns, start);
  EXPECT_EQ(p.back().t_ns, start + 1499 * 100'000'000LL);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    EXPECT_EQ(floor_mod(p[i].t_ns - kT0, 5 * kNsPerSecond), 50'000'000) << i;  // first solution of each slot
  }
  const auto segs = rec.segments();
  ASSERT_EQ(segs.size(), 3u);
  EXPECT_FALSE(segs[0].coasting);
  EXPECT_TRUE(segs[1].coasting);
  EXPECT_FALSE(segs[2].coasting);
  EXPECT_EQ(rec.outage_count(), 1u);
  // The outage segment starts with the first coasting solution (60.05 s) and ends before 100.05 s.
  EXPECT_EQ(p[segs[1].begin].t_ns, kT0 + 60'050'000'000LL);
  EXPECT_EQ(p[segs[2].begin].t_ns, kT0 + 100'050'000'000LL);
  EXPECT_EQ(rec.counters().solutions, 1500u);
  EXPECT_EQ(rec.counters().recorded, 31u);
  rec.finish();  // idempotent
  EXPECT_EQ(rec.points().size(), 31u);
}

TEST(TrackRecorder, ModeChangeInsideAnIntervalIsRecordedAtOnce) {
  TrackRecorderOptions o;
  o.interval_s = 10.0;
  TrackRecorder rec(o);
  EXPECT_TRUE(rec.push(solution(kT0, FilterMode::kGnssAided)));
  EXPECT_FALSE(rec.push(solution(kT0 + 1 * kNsPerSecond, FilterMode::kGnssAided)));
  EXPECT_TRUE(rec.push(solution(kT0 + 3'300'000'000LL, FilterMode::kFreeInertial)));  // outage starts
  EXPECT_FALSE(rec.push(solution(kT0 + 4 * kNsPerSecond, FilterMode::kHeadingCoasting)));  // still coasting
  EXPECT_TRUE(rec.push(solution(kT0 + 7'700'000'000LL, FilterMode::kGnssAided)));  // GNSS back
  EXPECT_TRUE(rec.push(solution(kT0 + 10 * kNsPerSecond, FilterMode::kGnssAided)));  // next slot
  ASSERT_EQ(rec.points().size(), 4u);
  EXPECT_TRUE(rec.points()[1].coasting);
  EXPECT_EQ(rec.points()[1].t_ns, kT0 + 3'300'000'000LL);
  EXPECT_EQ(rec.segments().size(), 3u);
}

TEST(TrackRecorder, InvalidAndNonAdvancingSolutionsAreSkippedAndCounted) {
  TrackRecorderOptions o;
  o.interval_s = 0.0;  // every solution
  TrackRecorder rec(o);
  NavSolution bad = solution(kT0, FilterMode::kGnssAided);
  bad.valid = false;
  EXPECT_FALSE(rec.push(bad));
  NavSolution uninit = solution(kT0, FilterMode::kUninitialized);
  EXPECT_FALSE(rec.push(uninit));
  NavSolution nan = solution(kT0, FilterMode::kGnssAided);
  nan.state.kin.pos.h_m = std::nan("");
  EXPECT_FALSE(rec.push(nan));
  EXPECT_TRUE(rec.push(solution(kT0 + 1, FilterMode::kGnssAided)));
  EXPECT_FALSE(rec.push(solution(kT0 + 1, FilterMode::kGnssAided)));  // same time
  EXPECT_FALSE(rec.push(solution(kT0, FilterMode::kGnssAided)));      // back in time
  EXPECT_TRUE(rec.push(solution(kT0 + 2, FilterMode::kGnssAided)));
  EXPECT_EQ(rec.counters().skipped_invalid, 3u);
  EXPECT_EQ(rec.counters().skipped_time, 2u);
  EXPECT_EQ(rec.counters().recorded, 2u);
  EXPECT_NO_THROW((void)rec.kml());  // render_kml refuses time going back: the recorder never feeds it that
  EXPECT_THROW(TrackRecorder(TrackRecorderOptions{-1.0, {}}), std::invalid_argument);
}

TEST(TrackRecorder, EmptyTrackIsAnError) {
  TrackRecorder rec;
  TempDir dir("empty");
  EXPECT_THROW(rec.write(dir.path.string(), "track", true, true), std::invalid_argument);
  EXPECT_FALSE(rec.write(dir.path.string(), "track", false, false).kml.has_value());  // nothing asked for
}

void write_points_csv(const std::string& path, const std::vector<TrackPoint>& pts) {
  std::ofstream f(path, std::ios::binary);
  f.precision(17);
  f << "t_iso,lat_deg,lon_deg,h_m,coasting\n";
  for (const auto& p : pts) {
    f << format_iso8601_utc(p.t_ns) << ',' << p.lat_rad / kDeg << ',' << p.lon_rad / kDeg << ',' << p.h_m << ','
      << (p.coasting ? 1 : 0) << '\n';
  }
}

TEST(TrackRecorder, WritesKmlAndGpxWithOutageSegmentsThatValidate) {
  TrackRecorderOptions o;
  o.interval_s = 2.0;
  o.writer.altitude_mode = KmlAltitudeMode::kAbsolute;
  o.writer.name = "voyage <1> & outage";  // escaped in the XML
  TrackRecorder rec(o);
  for (int i = 0; i < 1500; ++i) {
    const TimeNs t = kT0 + i * 100'000'000LL;
    rec.push(solution(t, mode_at(to_seconds(t - kT0))));
  }
  rec.finish();
  TempDir dir("files");
  const std::string out_dir = (dir.path / "run" / "out").string();  // created, parents included
  const TrackFiles files = rec.write(out_dir, "track", true, true);
  ASSERT_TRUE(files.kml.has_value());
  ASSERT_TRUE(files.gpx.has_value());
  EXPECT_EQ(files.kml->path, out_dir + "/track.kml");
  EXPECT_GT(files.gpx->bytes, 0u);
  // No temporary files left behind by the atomic writes.
  std::size_t n_files = 0;
  for (const auto& e : fs::directory_iterator(out_dir)) {
    ++n_files;
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
  EXPECT_EQ(n_files, 2u);
  std::stringstream kml;
  kml << std::ifstream(out_dir + "/track.kml").rdbuf();
  EXPECT_NE(kml.str().find("#coasting"), std::string::npos);
  EXPECT_NE(kml.str().find("voyage &lt;1&gt; &amp; outage"), std::string::npos);
  std::stringstream gpx;
  gpx << std::ifstream(out_dir + "/track.gpx").rdbuf();
  EXPECT_NE(gpx.str().find("<fix>none</fix>"), std::string::npos);
  EXPECT_EQ(rec.segments().size(), 3u);

  const auto python = shipnav::test::python_with_module("gpxpy");
  if (!python) GTEST_SKIP() << "no Python 3 with gpxpy (Debian package python3-gpxpy)";
  write_points_csv(out_dir + "/points.csv", rec.points());
  const std::string script = std::string(SHIPNAV_SOURCE_DIR) + "/tests/io/track_oracle.py";
  EXPECT_EQ(shipnav::test::run_python(*python, script,
                                      "'" + out_dir + "/track.gpx' '" + out_dir + "/track.kml' '" + out_dir +
                                          "/points.csv' absolute"),
            0);
  // The oracle can say no: a track whose outage flags differ from the file must be refused.
  std::vector<TrackPoint> wrong = rec.points();
  for (auto& p : wrong) p.coasting = false;
  write_points_csv(out_dir + "/wrong.csv", wrong);
  EXPECT_NE(shipnav::test::run_python(*python, script,
                                      "'" + out_dir + "/track.gpx' '" + out_dir + "/track.kml' '" + out_dir +
                                          "/wrong.csv' absolute"),
            0);
}

TEST(TrackRecorder, FromTheOutputConfigSection) {
  const Config c = load_config_string("output: {track_interval_s: 2.5}");
  const TrackRecorderOptions o = make_track_recorder_options(c.output);
  EXPECT_DOUBLE_EQ(o.interval_s, 2.5);
}

}  // namespace
}  // namespace shipnav::io
