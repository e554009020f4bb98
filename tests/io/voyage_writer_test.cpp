// Tests of the CSV writer (round-trip precision, layouts) and of write_voyage (files, line counts, parseable
// content, determinism, error contract) on hand-made voyages and on a short simulated one.
#include "io/voyage_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "io/csv_writer.hpp"
#include "io/nmea_emit.hpp"
#include "io/utc_time.hpp"
#include "nav/rotation.hpp"

namespace shipnav::io {
namespace {

namespace fs = std::filesystem;
constexpr double kD2R = rot::kDegToRad;
constexpr double kR2D = rot::kRadToDeg;
constexpr TimeNs kT0 = 1767225600LL * kNsPerSecond;  // 2026-01-01T00:00:00Z

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  return out;
}

std::vector<std::string> lines_of(const std::string& text, const char* eol) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  const std::size_t n = std::char_traits<char>::length(eol);
  while (pos < text.size()) {
    const std::size_t e = text.find(eol, pos);
    if (e == std::string::npos) {
      ADD_FAILURE() << "unterminated last line";
      break;
    }
    out.push_back(text.substr(pos, e - pos));
    pos = e + n;
  }
  return out;
}

double to_double(const std::string& s) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_TRUE(r.ec == std::errc() && r.ptr == s.data() + s.size()) << "'" << s << "'";
  return v;
}

std::int64_t to_int(const std::string& s) {
  std::int64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_TRUE(r.ec == std::errc() && r.ptr == s.data() + s.size()) << "'" << s << "'";
  return v;
}

// Verifies framing and checksum of one NMEA line (without CR LF) and returns its fields.
std::vector<std::string> nmea_fields(const std::string& line) {
  EXPECT_LE(line.size() + 2, 82u) << line;
  EXPECT_EQ(line[0], '$') << line;
  const std::size_t star = line.rfind('*');
  EXPECT_EQ(star + 3, line.size()) << line;
  unsigned x = 0;
  for (std::size_t i = 1; i < star; ++i) x ^= static_cast<unsigned char>(line[i]);
  EXPECT_EQ(x, std::stoul(line.substr(star + 1), nullptr, 16)) << line;
  return split(line.substr(0, star), ',');
}

// Splits "\\c:<ms>*hh\\$..." into the TAG-block time [ms] (checksum verified) and the sentence.
std::string strip_tag(const std::string& line, std::int64_t* unix_ms) {
  EXPECT_EQ(line.rfind("\\c:", 0), 0u) << line;
  const std::size_t end = line.find('\\', 1);
  if (end == std::string::npos) {
    ADD_FAILURE() << "unterminated TAG block: " << line;
    return line;
  }
  const std::string body = line.substr(1, end - 1);  // "c:<ms>*hh"
  const std::size_t star = body.find('*');
  unsigned x = 0;
  for (std::size_t i = 0; i < star; ++i) x ^= static_cast<unsigned char>(body[i]);
  EXPECT_EQ(x, std::stoul(body.substr(star + 1), nullptr, 16)) << line;
  *unix_ms = to_int(body.substr(2, star - 2));
  return line.substr(end + 1);
}

// Degrees from "ddmm.mmmmm" / "dddmm.mmmmm" + hemisphere.
double dm_to_deg(const std::string& v, const std::string& hemi, int deg_digits) {
  const double deg = to_double(v.substr(0, static_cast<std::size_t>(deg_digits)));
  const double min = to_double(v.substr(static_cast<std::size_t>(deg_digits)));
  const double a = deg + min / 60.0;
  return (hemi == "S" || hemi == "W") ? -a : a;
}

class TempDir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("shipnav_voyage_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

// ---------------------------------------------------------------------------------------------------------
// CSV

TEST(CsvWriter, DoublesRoundTripBitExactly) {
  std::mt19937_64 rng(7);
  std::vector<double> values = {0.0,  -0.0, 1.0, -1.0, M_PI, 1e-300, 4.9e-324, 1.7976931348623157e308,
                                0.1,  35.6213372001234567, -179.99999999999997, 1e22, 123456789.123456789};
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> e(-300, 300);
  for (int i = 0; i < 5000; ++i) values.push_back(std::ldexp(u(rng), e(rng)));
  CsvWriter w;
  for (const double v : values) w.add_double(v);
  w.end_row();
  const std::vector<std::string> cells = split(w.data().substr(0, w.size() - 1), ',');
  ASSERT_EQ(cells.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double back = to_double(cells[i]);
    EXPECT_EQ(std::memcmp(&back, &values[i], sizeof(double)), 0) << cells[i];  // bit-exact, sign of zero too
  }
}

TEST(CsvWriter, FixedTextQuotingAndRows) {
  CsvWriter w;
  w.header({"a_m", "b", "c"});
  w.add_fixed(2.5, 3).add_text("x,y").add_text("say \"hi\"");
  w.end_row();
  w.add_int(-9223372036854775807LL - 1).add_empty().add_double(std::numeric_limits<double>::quiet_NaN());
  w.end_row();
  EXPECT_EQ(w.data(), "a_m,b,c\n2.500,\"x,y\",\"say \"\"hi\"\"\"\n-9223372036854775808,,nan\n");
  EXPECT_EQ(w.rows(), 3u);
  EXPECT_THROW(w.add_fixed(1.0, 18), std::invalid_argument);
}

std::vector<ImuSample> make_imu(ImuKind kind, int n) {
  std::vector<ImuSample> v;
  for (int i = 0; i < n; ++i) {
    ImuSample s;
    s.t_ns = kT0 + i * 10'000'000LL;
    s.kind = kind;
    s.dt_ns = kind == ImuKind::kIncrement ? 10'000'000 : 0;
    s.gyro = Eigen::Vector3d(1e-4 * i, -7.292115e-5, 0.01 / (i + 1));
    s.accel = Eigen::Vector3d(0.01 * std::sin(i), -0.02, -9.80665 + 1e-7 * i);
    if (kind == ImuKind::kIncrement) {
      s.gyro *= 0.01;
      s.accel *= 0.01;
    }
    v.push_back(s);
  }
  return v;
}

TEST_F(TempDir, ImuCsvRateAndIncrementLayoutsRoundTrip) {
  fs::create_directories(dir_);
  for (const ImuKind kind : {ImuKind::kRate, ImuKind::kIncrement}) {
    const auto imu = make_imu(kind, 50);
    const fs::path p = dir_ / "imu.csv";
    const FileStats st = write_imu_csv(p.string(), imu, kind);
    const std::string text = read_all(p);
    EXPECT_EQ(st.bytes, text.size());
    EXPECT_EQ(st.lines, 51u);
    const auto rows = lines_of(text, "\n");
    ASSERT_EQ(rows.size(), 51u);
    if (kind == ImuKind::kRate) {
      EXPECT_EQ(rows[0], "t_ns,gyro_x_radps,gyro_y_radps,gyro_z_radps,accel_x_mps2,accel_y_mps2,accel_z_mps2");
    } else {
      EXPECT_EQ(rows[0], "t_ns,dt_ns,dtheta_x_rad,dtheta_y_rad,dtheta_z_rad,dv_x_mps,dv_y_mps,dv_z_mps");
    }
    const std::size_t off = kind == ImuKind::kIncrement ? 2 : 1;
    for (std::size_t i = 0; i < imu.size(); ++i) {
      const auto c = split(rows[i + 1], ',');
      ASSERT_EQ(c.size(), 6 + off);
      EXPECT_EQ(to_int(c[0]), imu[i].t_ns);
      if (off == 2) {
        EXPECT_EQ(to_int(c[1]), imu[i].dt_ns);
      }
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(to_double(c[off + static_cast<std::size_t>(k)]), imu[i].gyro[k]);  // exact round trip
        EXPECT_EQ(to_double(c[off + 3 + static_cast<std::size_t>(k)]), imu[i].accel[k]);
      }
    }
  }
}

TEST_F(TempDir, ImuCsvRefusesMixedKindsAndTimeGoingBack) {
  fs::create_directories(dir_);
  auto imu = make_imu(ImuKind::kRate, 5);
  imu[3].kind = ImuKind::kIncrement;
  EXPECT_THROW(write_imu_csv((dir_ / "a.csv").string(), imu, ImuKind::kRate), std::invalid_argument);
  imu = make_imu(ImuKind::kRate, 5);
  imu[3].t_ns = imu[2].t_ns;
  EXPECT_THROW(write_imu_csv((dir_ / "a.csv").string(), imu, ImuKind::kRate), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_ / "a.csv"));  // refused before anything was written
  EXPECT_TRUE(fs::is_empty(dir_));
}

std::vector<TrajectoryPoint> make_truth(int n, double lat0_deg = 35.6213372, double lon0_deg = 139.9) {
  std::vector<TrajectoryPoint> v;
  for (int i = 0; i < n; ++i) {
    TrajectoryPoint p;
    p.t_ns = kT0 + i * 100'000'000LL;
    p.pos = Geodetic{(lat0_deg + 1e-7 * i) * kD2R, (lon0_deg - 3e-7 * i) * kD2R, 0.3 * std::sin(0.7 * i)};
    p.v_n = Eigen::Vector3d(5.5, -2.25 + 0.01 * i, 0.05 * std::cos(i));
    p.a_n = Eigen::Vector3d(0.001 * i, -0.002, 0.3 * std::sin(i));
    const double yaw = (350.0 + 2.0 * i) * kD2R;  // crosses north: heading_deg wraps to [0, 360)
    p.q_nb = rot::euler_to_quat(rot::Euler{0.05 * std::sin(i), -0.01, rot::wrap_pi(yaw)});
    p.omega_nb_b = Eigen::Vector3d(0.01 * std::cos(i), 1e-3, 2.0 * kD2R);
    v.push_back(p);
  }
  return v;
}

TEST_F(TempDir, TruthCsvRoundTripsBelowOneMillimetreAndTwelveDigits) {
  fs::create_directories(dir_);
  const auto truth = make_truth(20, -89.99999, -179.99999);
  const fs::path p = dir_ / "truth.csv";
  write_truth_csv(p.string(), truth);
  const auto rows = lines_of(read_all(p), "\n");
  ASSERT_EQ(rows.size(), 21u);
  EXPECT_EQ(rows[0],
            "t_ns,lat_deg,lon_deg,h_m,vn_mps,ve_mps,vd_mps,roll_deg,pitch_deg,heading_deg,an_mps2,ae_mps2,ad_mps2,"
            "omega_nb_x_radps,omega_nb_y_radps,omega_nb_z_radps,q_nb_w,q_nb_x,q_nb_y,q_nb_z");
  constexpr double kR = 6378137.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const auto c = split(rows[i + 1], ',');
    ASSERT_EQ(c.size(), 20u);
    const TrajectoryPoint& t = truth[i];
    EXPECT_EQ(to_int(c[0]), t.t_ns);
    // Position: the degrees carry the full double; only the two rad<->deg multiplications round, each by at
    // most 1 ulp of a ~pi value (4.4e-16 rad = 2.8e-9 m), so the error is < 1e-8 m, far below the 1 mm asked.
    EXPECT_LT(std::abs(to_double(c[1]) * kD2R - t.pos.lat_rad) * kR, 1e-8);
    EXPECT_LT(std::abs(to_double(c[2]) * kD2R - t.pos.lon_rad) * kR, 1e-8);
    EXPECT_EQ(to_double(c[3]), t.pos.h_m);
    for (int k = 0; k < 3; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      EXPECT_EQ(to_double(c[4 + ku]), t.v_n[k]);
      EXPECT_EQ(to_double(c[10 + ku]), t.a_n[k]);
      EXPECT_EQ(to_double(c[13 + ku]), t.omega_nb_b[k]);
    }
    EXPECT_EQ(to_double(c[16]), t.q_nb.w());
    EXPECT_EQ(to_double(c[19]), t.q_nb.z());
    // Euler angles agree with the quaternion to 1e-12 relative (one rad->deg conversion).
    const rot::Euler e = rot::quat_to_euler(t.q_nb);
    EXPECT_NEAR(to_double(c[7]), e.roll_rad * kR2D, 1e-12 * std::max(1.0, std::abs(e.roll_rad * kR2D)));
    const double hdg = to_double(c[9]);
    EXPECT_GE(hdg, 0.0);
    EXPECT_LT(hdg, 360.0);
    EXPECT_NEAR(hdg, rot::wrap_two_pi(e.yaw_rad) * kR2D, 1e-12 * 360.0);
  }
}

// ---------------------------------------------------------------------------------------------------------
// write_voyage on a hand-made voyage

SimulatedVoyage hand_made_voyage() {
  SimulatedVoyage v;
  v.config.seed = 42;
  v.config.start_time_ns = kT0;
  v.config.duration_s = 3.0;
  v.config.imu.rate_hz = 100.0;
  v.config.truth_rate_hz = 10.0;
  v.config.gnss.geoid_separation_m = 36.7;
  v.config.gnss.outages = {{1.5, 1.7}};
  v.config.speed_log.enabled = true;
  v.config.imu.errors.gyro_bias_radps = Eigen::Vector3d(1.0, -2.0, 0.5) * kD2R / 3600.0;  // deg/h
  v.config.imu.errors.accel_bias_mps2 = Eigen::Vector3d(0.1, 0.0, -0.2) * 9.80665e-3;     // mg
  v.config.imu.errors.gyro_arw_radps_rthz = Eigen::Vector3d::Constant(0.1 * kD2R / 60.0);  // 0.1 deg/sqrt(h)
  v.injected.seed = 42;
  v.injected.imu = v.config.imu.errors;
  v.injected.gyro_bias_mean_radps = v.config.imu.errors.gyro_bias_radps;
  v.injected.accel_bias_mean_mps2 = v.config.imu.errors.accel_bias_mps2;
  v.injected.wave_periods_s = {8.0, 11.0, 6.5, 9.0};
  v.imu = make_imu(ImuKind::kRate, 300);
  v.truth = make_truth(30);
  for (int i = 0; i < 3; ++i) {
    GnssFix f;
    f.t_ns = kT0 + i * kNsPerSecond;
    f.lat_rad = (35.6 + 1e-5 * i) * kD2R;
    f.lon_rad = (139.9 - 2e-5 * i) * kD2R;
    f.h_m = 46.712 + 0.01 * i;
    f.sigma_pos_ned_m = Eigen::Vector3d(0.02, 0.02, 0.05);
    f.has_velocity = i != 1;  // one fix without velocity
    f.v_n_mps = Eigen::Vector3d(-5.0, -0.5, 0.0);
    f.quality = GnssQuality::kRtkFixed;
    f.num_satellites = 14;
    f.hdop = 0.75;
    v.gnss.push_back(f);
  }
  for (int i = 0; i < 30; ++i) {
    HeadingSample h;
    h.t_ns = kT0 + i * 100'000'000LL;
    h.heading_rad = rot::wrap_two_pi((355.0 + 0.5 * i) * kD2R);
    h.source = HeadingSource::kGyrocompassHdt;
    h.valid = i != 7;
    v.heading.push_back(h);
  }
  for (int i = 0; i < 3; ++i) {
    SpeedLogSample s;
    s.t_ns = kT0 + i * kNsPerSecond;
    s.v_longitudinal_mps = 5.0 + 0.1 * i;
    s.v_transverse_mps = -0.2;
    s.ground_referenced = true;
    v.speed_log.push_back(s);
  }
  return v;
}

TEST_F(TempDir, WritesAllFilesWithExpectedCountsAndContent) {
  const SimulatedVoyage v = hand_made_voyage();
  const VoyageFiles out = write_voyage(v, (dir_ / "sub" / "dir").string());  // parents are created
  const fs::path d = dir_ / "sub" / "dir";
  const std::vector<std::pair<std::string, std::uint64_t>> expected = {
      {"imu.csv", 301}, {"gnss.nmea", 15}, {"heading.nmea", 30}, {"speedlog.nmea", 3}, {"truth.csv", 31},
      {"injected.json", 0 /* checked below */}, {"summary.txt", 0}};
  ASSERT_EQ(out.files.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const WrittenFile& f = out.files[i];
    EXPECT_EQ(f.name, expected[i].first);
    EXPECT_EQ(f.path, (d / f.name).string());
    const std::string text = read_all(f.path);
    EXPECT_EQ(f.bytes, text.size()) << f.name;
    EXPECT_EQ(f.lines, static_cast<std::uint64_t>(std::count(text.begin(), text.end(), '\n'))) << f.name;
    if (expected[i].second > 0) {
      EXPECT_EQ(f.lines, expected[i].second) << f.name;
    }
  }
  // No temporary file anywhere.
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos);

  // gnss.nmea: GGA, RMC, VTG, GST, ZDA per fix, CR LF, valid checksums, content consistent with the fixes.
  const auto g = lines_of(read_all(d / "gnss.nmea"), "\r\n");
  ASSERT_EQ(g.size(), 15u);
  const char* order[] = {"$GNGGA", "$GNRMC", "$GNVTG", "$GNGST", "$GNZDA"};
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto f = nmea_fields(g[i]);
    EXPECT_EQ(f[0], order[i % 5]) << g[i];
    const GnssFix& fix = v.gnss[i / 5];
    if (i % 5 == 0) {
      const UtcDateTime u = utc_from_time(fix.t_ns);
      char hhmmss[16];
      std::snprintf(hhmmss, sizeof hhmmss, "%02d%02d%02d.00", u.hour, u.minute, u.second);
      EXPECT_EQ(f[1], hhmmss);
      // 1e-5 arc minute = 1.85 cm: position within 1 cm of the fix; MSL + separation = ellipsoidal height.
      EXPECT_NEAR(dm_to_deg(f[2], f[3], 2), fix.lat_rad * kR2D, 1e-5 / 60.0 * 0.51);
      EXPECT_NEAR(dm_to_deg(f[4], f[5], 3), fix.lon_rad * kR2D, 1e-5 / 60.0 * 0.51);
      EXPECT_NEAR(to_double(f[9]) + to_double(f[11]), fix.h_m, 1.0e-3);
      EXPECT_EQ(f[6], "4");
    }
    if (i % 5 == 1) {
      EXPECT_EQ(f[9], "010126");
      if (fix.has_velocity) {
        EXPECT_NEAR(to_double(f[7]) * kMpsPerKnot, std::hypot(5.0, 0.5), 0.0005 * kMpsPerKnot);
        EXPECT_NEAR(to_double(f[8]), std::atan2(-0.5, -5.0) * kR2D + 360.0, 0.005);
      } else {
        EXPECT_EQ(f[7], "");
        EXPECT_EQ(f[8], "");
      }
    }
    if (i % 5 == 2) {
      EXPECT_EQ(f[9], fix.has_velocity ? "D" : "N");
    }
    if (i % 5 == 4) {
      EXPECT_EQ(f[4], "2026");
    }
  }

  // heading.nmea: HDT, the invalid sample written as a null field.
  // Each line carries the sample time in a TAG block (HDT has no time field).
  const auto h = lines_of(read_all(d / "heading.nmea"), "\r\n");
  ASSERT_EQ(h.size(), 30u);
  for (std::size_t i = 0; i < h.size(); ++i) {
    std::int64_t ms = 0;
    const auto f = nmea_fields(strip_tag(h[i], &ms));
    EXPECT_EQ(ms, v.heading[i].t_ns / 1'000'000);
    ASSERT_EQ(f.size(), 3u);
    EXPECT_EQ(f[0], "$HEHDT");
    EXPECT_EQ(f[2], "T");
    if (i == 7) {
      EXPECT_EQ(f[1], "");
    } else {
      const double err = rot::wrap_pi((to_double(f[1]) - v.heading[i].heading_rad * kR2D) * kD2R) * kR2D;
      EXPECT_LE(std::abs(err), 0.005 + 1e-9);  // 2 decimals: half a unit in the last place
    }
  }

  // speedlog.nmea: VBW with ground speeds.
  const auto s = lines_of(read_all(d / "speedlog.nmea"), "\r\n");
  ASSERT_EQ(s.size(), 3u);
  std::int64_t ms0 = 0;
  const auto f0 = nmea_fields(strip_tag(s[0], &ms0));
  EXPECT_EQ(ms0, v.speed_log[0].t_ns / 1'000'000);
  EXPECT_EQ(f0, (std::vector<std::string>{"$VDVBW", "", "", "V", "9.72", "-0.39", "A"}));

  // injected.json: parseable, SI and human units consistent.
  const auto j = nlohmann::json::parse(read_all(d / "injected.json"));
  EXPECT_EQ(j["seed"], 42);
  EXPECT_EQ(j["start_time_utc"], "2026-01-01T00:00:00Z");
  EXPECT_EQ(j["start_time_ns"], kT0);
  const auto& hu = j["imu"]["errors_human"];
  EXPECT_NEAR(hu["gyro_bias_deg_per_h"][0].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(hu["gyro_bias_deg_per_h"][1].get<double>(), -2.0, 1e-12);
  EXPECT_NEAR(hu["accel_bias_mg"][2].get<double>(), -0.2, 1e-12);
  EXPECT_NEAR(hu["gyro_arw_deg_per_rt_h"][0].get<double>(), 0.1, 1e-12);
  EXPECT_EQ(j["imu"]["errors_si"]["gyro_bias_radps"][0].get<double>(), v.config.imu.errors.gyro_bias_radps.x());
  EXPECT_NEAR(j["imu"]["realised_bias_mean"]["gyro_deg_per_h"][2].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(j["sea_state"]["wave_periods_s"].size(), 4u);
  EXPECT_EQ(j["hull"]["turn_heel_factor"], 0.0);  // the rigid hull of the default config
  EXPECT_EQ(j["hull"]["speed_trim_deg_per_mps2"], 0.0);
  EXPECT_EQ(j["gnss"]["lever_arm_b_m"][2], -10.0);
  EXPECT_EQ(j["gnss"]["outages"][0]["start_s"], 1.5);
  EXPECT_EQ(j["sensor_rates_hz"]["imu"], 100.0);
  EXPECT_EQ(j["counts"]["heading"], 30);

  const std::string summary = read_all(d / "summary.txt");
  EXPECT_NE(summary.find("seed: 42"), std::string::npos);
  EXPECT_NE(summary.find("imu.csv: 301 lines"), std::string::npos) << summary;
}

TEST_F(TempDir, OutputIsByteIdenticalForIdenticalInput) {
  const SimulatedVoyage v = hand_made_voyage();
  const VoyageFiles a = write_voyage(v, (dir_ / "a").string());
  const VoyageFiles b = write_voyage(v, (dir_ / "b").string());
  ASSERT_EQ(a.files.size(), b.files.size());
  for (std::size_t i = 0; i < a.files.size(); ++i) {
    EXPECT_EQ(read_all(a.files[i].path), read_all(b.files[i].path)) << a.files[i].name;
  }
  // Rewriting into the same directory replaces the files with the same bytes.
  const std::string before = read_all(a.files[1].path);
  write_voyage(v, (dir_ / "a").string());
  EXPECT_EQ(read_all(a.files[1].path), before);
}

TEST_F(TempDir, HeadingSourcesSpeedLogAbsenceAndTagBlocks) {
  SimulatedVoyage v = hand_made_voyage();
  write_voyage(v, dir_.string());
  ASSERT_TRUE(fs::exists(dir_ / "speedlog.nmea"));
  for (HeadingSample& h : v.heading) h.source = HeadingSource::kGyrocompassThs;
  v.heading[2].source = HeadingSource::kSimulated;
  v.speed_log.clear();
  VoyageWriterOptions opt;
  opt.gnss_talker = "GP";
  opt.heading_talker = "IN";
  opt.time_tags = NmeaTimeTags::kAll;
  const VoyageFiles out = write_voyage(v, dir_.string(), opt);
  // No speed-log samples: no speedlog.nmea, and the stale one from the first run is gone.
  EXPECT_FALSE(fs::exists(dir_ / "speedlog.nmea"));
  ASSERT_EQ(out.removed_stale.size(), 1u);
  EXPECT_EQ(out.files.size(), 6u);
  const auto h = lines_of(read_all(dir_ / "heading.nmea"), "\r\n");
  ASSERT_EQ(h.size(), 30u);
  for (std::size_t i = 0; i < h.size(); ++i) {
    std::int64_t ms = 0;
    const auto f = nmea_fields(strip_tag(h[i], &ms));
    EXPECT_EQ(ms, v.heading[i].t_ns / 1'000'000);
    EXPECT_EQ(f[0], "$INTHS");
    EXPECT_EQ(f[2], i == 7 ? "V" : (i == 2 ? "S" : "A"));
  }
  // kAll: the GNSS sentences are tagged too.
  const auto g = lines_of(read_all(dir_ / "gnss.nmea"), "\r\n");
  ASSERT_EQ(g.size(), 15u);
  for (std::size_t i = 0; i < g.size(); ++i) {
    std::int64_t ms = 0;
    EXPECT_EQ(nmea_fields(strip_tag(g[i], &ms))[0].substr(0, 3), "$GP");
    EXPECT_EQ(ms, v.gnss[i / 5].t_ns / 1'000'000);
  }
  // kNone: plain sentences everywhere.
  opt.time_tags = NmeaTimeTags::kNone;
  write_voyage(v, dir_.string(), opt);
  for (const auto& line : lines_of(read_all(dir_ / "heading.nmea"), "\r\n")) EXPECT_EQ(line[0], '$') << line;
}

TEST_F(TempDir, RefusesUnwritableVoyagesBeforeTouchingTheDisk) {
  SimulatedVoyage v = hand_made_voyage();
  v.heading[3].source = HeadingSource::kMagnetic;
  EXPECT_THROW(write_voyage(v, dir_.string()), std::invalid_argument);
  v = hand_made_voyage();
  v.gnss[2].t_ns = v.gnss[1].t_ns;
  EXPECT_THROW(write_voyage(v, dir_.string()), std::invalid_argument);
  v = hand_made_voyage();
  v.imu[5].kind = ImuKind::kIncrement;
  EXPECT_THROW(write_voyage(v, dir_.string()), std::invalid_argument);
  v = hand_made_voyage();
  v.gnss[0].lat_rad = std::nan("");
  EXPECT_THROW(write_voyage(v, dir_.string()), NmeaError);
  v = hand_made_voyage();
  VoyageWriterOptions opt;
  opt.gnss_talker = "gps";
  EXPECT_THROW(write_voyage(v, dir_.string(), opt), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_));  // nothing was created
  // An output directory that cannot exist: IoError naming the path.
  fs::create_directories(dir_);
  std::ofstream(dir_ / "file") << "x";
  try {
    write_voyage(hand_made_voyage(), (dir_ / "file" / "out").string());
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("file/out"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------------------
// A short simulated voyage end to end

TEST_F(TempDir, ShortSimulatedVoyage) {
  SimulatorConfig c;
  c.seed = 3;
  c.duration_s = 60.0;
  c.imu.rate_hz = 50.0;
  c.truth_rate_hz = 10.0;
  c.voyage = default_voyage_profile(c.duration_s);
  c.speed_log.enabled = true;
  c.heading.sentence = HeadingSource::kGyrocompassThs;
  const SimulatedVoyage v = simulate_voyage(c);
  ASSERT_FALSE(v.gnss.empty());
  const VoyageFiles out = write_voyage(v, dir_.string());
  ASSERT_EQ(out.files.size(), 7u);
  EXPECT_EQ(out.files[0].lines, v.imu.size() + 1);
  EXPECT_EQ(out.files[1].lines, 5 * v.gnss.size());
  EXPECT_EQ(out.files[2].lines, v.heading.size());
  EXPECT_EQ(out.files[3].lines, v.speed_log.size());
  EXPECT_EQ(out.files[4].lines, v.truth.size() + 1);
  // Every NMEA line frames and checksums correctly, and GGA positions match the fixes within 1e-5'.
  const auto g = lines_of(read_all(dir_ / "gnss.nmea"), "\r\n");
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto f = nmea_fields(g[i]);
    if (i % 5 == 0) {
      const GnssFix& fix = v.gnss[i / 5];
      EXPECT_NEAR(dm_to_deg(f[2], f[3], 2), fix.lat_rad * kR2D, 1e-5 / 60.0 * 0.51);
      EXPECT_NEAR(dm_to_deg(f[4], f[5], 3), fix.lon_rad * kR2D, 1e-5 / 60.0 * 0.51);
      EXPECT_NEAR(to_double(f[9]) + to_double(f[11]), fix.h_m, 1.0e-3);
    }
  }
  std::int64_t ms = 0;
  for (const auto& line : lines_of(read_all(dir_ / "heading.nmea"), "\r\n")) nmea_fields(strip_tag(line, &ms));
  for (const auto& line : lines_of(read_all(dir_ / "speedlog.nmea"), "\r\n")) nmea_fields(strip_tag(line, &ms));
  const auto j = nlohmann::json::parse(read_all(dir_ / "injected.json"));
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["counts"]["imu"], v.imu.size());
}

}  // namespace
}  // namespace shipnav::io
