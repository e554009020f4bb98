// io/nav_nmea: the navigation solution as IN-talker NMEA sentences. Round trip through our parser within the
// printed resolution, validity by mode (quality 6 / mode E while coasting), the 82-character limit at extreme
// values, the rate-of-turn sign and its two sources, and pynmea2 (python3-nmea2) as an independent oracle that
// compares each sentence with the solution it was made from.
#include "io/nav_nmea.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "io/nmea_emit.hpp"
#include "io/nmea_parse.hpp"
#include "io/utc_time.hpp"
#include "nav/earth.hpp"
#include "nav/rotation.hpp"
#include "tests/io/python_oracle.hpp"

namespace shipnav::io {
namespace {

using filters::FilterMode;
using filters::NavSolution;
constexpr double kDeg = rot::kDegToRad;
constexpr double kR2D = rot::kRadToDeg;
constexpr double kKn = 1852.0 / 3600.0;
const TimeNs kT0 = 1767225600LL * kNsPerSecond;  // 2026-01-01T00:00:00Z

// Printed resolutions (half a unit of the last digit, plus a little for the binary -> decimal conversions):
constexpr double kLatLonTolDeg = 0.5e-5 / 60.0 + 1e-12;  // minutes with 5 decimals
constexpr double kAngleTolDeg = 0.005 + 1e-9;            // courses, headings, roll, pitch: 2 decimals
constexpr double kKnTol = 0.0005 + 1e-9;                 // SOG: 3 decimals
constexpr double kDpmTol = 0.05 + 1e-9;                  // ROT: 1 decimal deg/min
constexpr double kSigmaTolDeg = 0.0005 + 1e-9;           // PASHR sigmas: 3 decimals

NavSolution make_solution(double lat_deg, double lon_deg, double h_m, const Eigen::Vector3d& v_n,
                          const rot::Euler& rpy, FilterMode mode, TimeNs t = kT0 + 3723'450'000'000LL) {
  NavSolution s;
  s.t_ns = t;
  s.valid = true;
  s.mode = mode;
  s.health.mode = mode;
  s.state.kin.t_ns = t;
  s.state.kin.pos = {lat_deg * kDeg, lon_deg * kDeg, h_m};
  s.state.kin.v_n = v_n;
  s.state.kin.q_nb = rot::euler_to_quat(rpy);
  s.rpy = rpy;
  s.sigma_rpy_rad = Eigen::Vector3d(0.01, 0.02, 0.1) * kDeg;
  return s;
}

NavSolution typical(FilterMode mode = FilterMode::kGnssAided) {
  return make_solution(35.45, 139.7, 42.0, Eigen::Vector3d(5.0, -3.0, 0.1), {2.0 * kDeg, -1.0 * kDeg, 123.4 * kDeg},
                       mode);
}

std::string emit(NavSentence type, const NavSolution& s, const NavNmeaAux& aux = {},
                 std::optional<double> rot = std::nullopt) {
  const auto r = emit_nav_sentence(type, s, aux, rot);
  EXPECT_TRUE(r.has_value()) << to_string(type);
  return r.value_or("");
}

/// Parser options for the extremes: exactly 100 kn is the parser's plausibility limit, which the knots -> m/s
/// conversion can round just above it (100 * (1852/3600) vs 100 * 1852 / 3600); 101 kn keeps the test on our
/// emitter.
NmeaParseOptions parse_options() {
  NmeaParseOptions o;
  o.max_speed_mps = 101.0 * kKn;
  return o;
}

/// The sentence up to (without) the checksum.
std::string body(const std::string& sentence) { return sentence.substr(0, sentence.find('*')); }

template <class T>
T parse_as(const std::string& sentence) {
  const auto m = parse_nmea(sentence, parse_options());
  EXPECT_TRUE(m.ok()) << sentence << ": " << to_string(m.reason());
  if (!m.ok()) return T{};
  const T* v = std::get_if<T>(&m->data);
  EXPECT_NE(v, nullptr) << sentence;
  return v ? *v : T{};
}

double wrap180(double deg) { return std::remainder(deg, 360.0); }

/// True when a data field of the sentence is a negative zero ("-0", "-0.00").
bool has_negative_zero(const std::string& sentence) {
  const std::string data = body(sentence);
  std::size_t start = 0;
  while (start <= data.size()) {
    const std::size_t end = std::min(data.find(',', start), data.size());
    const std::string f = data.substr(start, end - start);
    if (!f.empty() && f[0] == '-' && f.find_first_of("123456789") == std::string::npos) return true;
    start = end + 1;
  }
  return false;
}

TEST(NavNmea, RoundTripThroughOurParserWithinThePrintedResolution) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u(rng); };
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d v(uni(-30.0, 30.0), uni(-30.0, 30.0), uni(-1.0, 1.0));
    const rot::Euler e{uni(-40.0, 40.0) * kDeg, uni(-20.0, 20.0) * kDeg, uni(-180.0, 180.0) * kDeg};
    const TimeNs t = kT0 + static_cast<TimeNs>(uni(0.0, 3.0e6) * 1e9);
    NavSolution s = make_solution(uni(-89.0, 89.0), uni(-180.0, 180.0), uni(-100.0, 3000.0), v, e,
                                  FilterMode::kGnssAided, t);
    s.sigma_rpy_rad = Eigen::Vector3d(uni(0.0, 1.0), uni(0.0, 1.0), uni(0.0, 5.0)) * kDeg;
    NavNmeaAux aux;
    aux.geoid_separation_m = uni(-100.0, 100.0);
    aux.num_satellites = static_cast<int>(uni(4.0, 40.0));
    aux.hdop = uni(0.5, 3.0);
    aux.heave_up_m = uni(-5.0, 5.0);
    const double rot_radps = uni(-0.1, 0.1);
    const auto& p = s.state.kin.pos;
    const double sog_kn = std::hypot(v.x(), v.y()) / kKn;
    const double cog_deg = std::atan2(v.y(), v.x()) * kR2D;

    const auto gga = parse_as<ParsedGga>(emit(NavSentence::kGga, s, aux));
    ASSERT_TRUE(gga.has_position);
    EXPECT_NEAR(gga.lat_rad * kR2D, p.lat_rad * kR2D, kLatLonTolDeg);
    EXPECT_NEAR(wrap180(gga.lon_rad * kR2D - p.lon_rad * kR2D), 0.0, kLatLonTolDeg);
    ASSERT_TRUE(gga.height_ellipsoid_m().has_value());
    EXPECT_NEAR(*gga.height_ellipsoid_m(), p.h_m, 1e-3 + 1e-9);  // altitude and separation each +-0.5 mm
    EXPECT_EQ(gga.quality, 1);
    EXPECT_EQ(gga.num_satellites, *aux.num_satellites);
    EXPECT_NEAR(*gga.hdop, *aux.hdop, 0.05 + 1e-9);
    EXPECT_NEAR(static_cast<double>(gga.time_of_day_ns), static_cast<double>(floor_mod(t, kNsPerDay)), 5e6);

    const auto rmc = parse_as<ParsedRmc>(emit(NavSentence::kRmc, s, aux));
    EXPECT_TRUE(rmc.valid);
    EXPECT_NEAR(rmc.lat_rad * kR2D, p.lat_rad * kR2D, kLatLonTolDeg);
    EXPECT_NEAR(*rmc.sog_mps / kKn, sog_kn, kKnTol);
    EXPECT_NEAR(wrap180(*rmc.cog_rad * kR2D - cog_deg), 0.0, kAngleTolDeg);
    const UtcDateTime d = utc_from_time(t + 5'000'000);  // the 10-ms rounding may carry into the next day
    const UtcDateTime d0 = utc_from_time(t);
    EXPECT_TRUE((rmc.date->day == d.day && rmc.date->month == d.month) ||
                (rmc.date->day == d0.day && rmc.date->month == d0.month));

    const auto vtg = parse_as<ParsedVtg>(emit(NavSentence::kVtg, s, aux));
    EXPECT_NEAR(*vtg.sog_mps / kKn, sog_kn, kKnTol);
    EXPECT_NEAR(wrap180(*vtg.cog_true_rad * kR2D - cog_deg), 0.0, kAngleTolDeg);
    EXPECT_FALSE(vtg.cog_magnetic_rad.has_value());

    const auto hdt = parse_as<ParsedHdt>(emit(NavSentence::kHdt, s, aux));
    EXPECT_NEAR(wrap180(*hdt.heading_rad * kR2D - e.yaw_rad * kR2D), 0.0, kAngleTolDeg);
    const auto ths = parse_as<ParsedThs>(emit(NavSentence::kThs, s, aux));
    EXPECT_NEAR(wrap180(*ths.heading_rad * kR2D - e.yaw_rad * kR2D), 0.0, kAngleTolDeg);
    EXPECT_EQ(ths.mode, 'A');

    const auto rot = parse_as<ParsedRot>(emit(NavSentence::kRot, s, aux, rot_radps));
    EXPECT_TRUE(rot.valid);
    EXPECT_NEAR(*rot.rate_radps * kR2D * 60.0, rot_radps * kR2D * 60.0, kDpmTol);

    const auto ash = parse_as<ParsedPashr>(emit(NavSentence::kPashr, s, aux));
    EXPECT_NEAR(wrap180(ash.heading_rad * kR2D - e.yaw_rad * kR2D), 0.0, kAngleTolDeg);
    EXPECT_TRUE(ash.heading_true);
    EXPECT_NEAR(ash.roll_rad * kR2D, e.roll_rad * kR2D, kAngleTolDeg);
    EXPECT_NEAR(ash.pitch_rad * kR2D, e.pitch_rad * kR2D, kAngleTolDeg);
    EXPECT_NEAR(*ash.heave_m, *aux.heave_up_m, 0.005 + 1e-9);
    EXPECT_NEAR(*ash.sigma_roll_rad * kR2D, s.sigma_rpy_rad.x() * kR2D, kSigmaTolDeg);
    EXPECT_NEAR(*ash.sigma_pitch_rad * kR2D, s.sigma_rpy_rad.y() * kR2D, kSigmaTolDeg);
    EXPECT_NEAR(*ash.sigma_heading_rad * kR2D, s.sigma_rpy_rad.z() * kR2D, kSigmaTolDeg);
    EXPECT_NEAR(static_cast<double>(ash.time_of_day_ns), static_cast<double>(floor_mod(t, kNsPerDay)), 5e5);

    const auto zda = parse_as<ParsedZda>(emit(NavSentence::kZda, s, aux));
    EXPECT_NEAR(static_cast<double>(zda.time_of_day_ns), static_cast<double>(floor_mod(t, kNsPerDay)), 5e6);
  }
}

TEST(NavNmea, GnssAidedReportsTheQualityOfTheLastFusedFix) {
  const NavSolution s = typical(FilterMode::kGnssAided);
  NavNmeaAux aux;
  aux.last_fix_quality = GnssQuality::kRtkFixed;
  aux.num_satellites = 17;
  aux.hdop = 0.8;
  const std::string gga = emit(NavSentence::kGga, s, aux);
  EXPECT_EQ(parse_as<ParsedGga>(gga).quality, 4) << gga;
  const auto rmc = parse_as<ParsedRmc>(emit(NavSentence::kRmc, s, aux));
  EXPECT_EQ(rmc.status, 'A');
  EXPECT_EQ(*rmc.mode, 'D');
  EXPECT_EQ(*parse_as<ParsedVtg>(emit(NavSentence::kVtg, s, aux)).mode, 'D');
  EXPECT_EQ(parse_as<ParsedThs>(emit(NavSentence::kThs, s, aux)).mode, 'A');
  auto ash = parse_as<ParsedPashr>(emit(NavSentence::kPashr, s, aux));
  EXPECT_EQ(*ash.gnss_quality, 2);  // Applanix: RTK fixed
  EXPECT_EQ(*ash.ins_status, 1);    // GNSS aiding, no recent heading fusion
  NavSolution with_heading = s;
  with_heading.health.heading.last_fused_ns = s.t_ns - kNsPerSecond;
  ash = parse_as<ParsedPashr>(emit(NavSentence::kPashr, with_heading, aux));
  EXPECT_EQ(*ash.ins_status, 2);  // GNSS + heading aiding

  aux.last_fix_quality = GnssQuality::kAutonomous;
  EXPECT_EQ(parse_as<ParsedGga>(emit(NavSentence::kGga, s, aux)).quality, 1);
  EXPECT_EQ(*parse_as<ParsedRmc>(emit(NavSentence::kRmc, s, aux)).mode, 'A');
  EXPECT_EQ(*parse_as<ParsedPashr>(emit(NavSentence::kPashr, s, aux)).gnss_quality, 1);
  // Without a quality from the caller: autonomous.
  EXPECT_EQ(parse_as<ParsedGga>(emit(NavSentence::kGga, s)).quality, 1);
}

TEST(NavNmea, CoastingIsEstimatedQuality6AndModeE) {
  for (FilterMode mode : {FilterMode::kHeadingCoasting, FilterMode::kFreeInertial}) {
    const NavSolution s = typical(mode);
    NavNmeaAux aux;
    aux.last_fix_quality = GnssQuality::kRtkFixed;  // the last fix is old news once coasting
    aux.num_satellites = 12;
    aux.hdop = 0.9;
    const std::string gga_text = emit(NavSentence::kGga, s, aux);
    const auto gga = parse_as<ParsedGga>(gga_text);
    EXPECT_EQ(gga.quality, 6) << gga_text;
    EXPECT_TRUE(gga.has_position);
    EXPECT_FALSE(gga.num_satellites.has_value()) << "no satellites are used while coasting: " << gga_text;
    EXPECT_FALSE(gga.hdop.has_value()) << gga_text;
    const auto rmc = parse_as<ParsedRmc>(emit(NavSentence::kRmc, s, aux));
    EXPECT_EQ(rmc.status, 'V');  // NMEA 2.3: status V for mode E
    EXPECT_EQ(*rmc.mode, 'E');
    EXPECT_TRUE(rmc.has_position);
    EXPECT_TRUE(rmc.sog_mps.has_value());
    EXPECT_EQ(*parse_as<ParsedVtg>(emit(NavSentence::kVtg, s, aux)).mode, 'E');
    const auto ths = parse_as<ParsedThs>(emit(NavSentence::kThs, s, aux));
    EXPECT_EQ(ths.mode, 'E');
    EXPECT_TRUE(ths.heading_rad.has_value());
    EXPECT_TRUE(parse_as<ParsedHdt>(emit(NavSentence::kHdt, s, aux)).heading_rad.has_value());
    const auto ash = parse_as<ParsedPashr>(emit(NavSentence::kPashr, s, aux));
    EXPECT_EQ(*ash.gnss_quality, 0);
    EXPECT_EQ(*ash.ins_status, 0);
  }
}

TEST(NavNmea, InvalidSolutionGivesEmptyFields) {
  for (int variant = 0; variant < 3; ++variant) {
    NavSolution s = typical();
    if (variant == 0) s.valid = false;
    if (variant == 1) s.mode = FilterMode::kUninitialized;
    if (variant == 2) s.state.kin.pos.lat_rad = std::nan("");
    const std::string gga_text = emit(NavSentence::kGga, s);
    const auto gga = parse_as<ParsedGga>(gga_text);
    EXPECT_EQ(gga.quality, 0) << gga_text;
    EXPECT_FALSE(gga.has_position);
    EXPECT_FALSE(gga.altitude_msl_m.has_value());
    const auto rmc = parse_as<ParsedRmc>(emit(NavSentence::kRmc, s));
    EXPECT_EQ(rmc.status, 'V');
    EXPECT_EQ(*rmc.mode, 'N');
    EXPECT_FALSE(rmc.has_position);
    EXPECT_FALSE(rmc.sog_mps.has_value());
    const auto vtg = parse_as<ParsedVtg>(emit(NavSentence::kVtg, s));
    EXPECT_EQ(*vtg.mode, 'N');
    EXPECT_FALSE(vtg.sog_mps.has_value());
    EXPECT_FALSE(parse_as<ParsedHdt>(emit(NavSentence::kHdt, s)).heading_rad.has_value());
    const auto ths = parse_as<ParsedThs>(emit(NavSentence::kThs, s));
    EXPECT_EQ(ths.mode, 'V');
    EXPECT_FALSE(ths.heading_rad.has_value());
    const auto rot = parse_as<ParsedRot>(emit(NavSentence::kRot, s, {}, 0.01));
    EXPECT_FALSE(rot.valid);
    EXPECT_FALSE(rot.rate_radps.has_value());
    EXPECT_FALSE(emit_nav_sentence(NavSentence::kPashr, s, {}, std::nullopt).has_value());
    // Time is still known.
    EXPECT_TRUE(parse_nmea(emit(NavSentence::kZda, s)).ok());
  }
}

TEST(NavNmea, CourseIsEmptyAtAStandstillAndNonFiniteValuesGiveEmptyFields) {
  NavSolution s = typical();
  s.state.kin.v_n = Eigen::Vector3d(0.01, -0.01, 0.0);  // 0.014 m/s: below the 0.05 m/s course threshold
  const auto rmc = parse_as<ParsedRmc>(emit(NavSentence::kRmc, s));
  EXPECT_NEAR(*rmc.sog_mps, std::hypot(0.01, 0.01), 0.0005 * kKn + 1e-12);
  EXPECT_FALSE(rmc.cog_rad.has_value());
  EXPECT_FALSE(parse_as<ParsedVtg>(emit(NavSentence::kVtg, s)).cog_true_rad.has_value());
  s.state.kin.v_n.x() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(parse_as<ParsedRmc>(emit(NavSentence::kRmc, s)).sog_mps.has_value());
  s = typical();
  s.sigma_rpy_rad.z() = std::nan("");
  s.sigma_rpy_rad.x() = 1.0;  // 57 deg
  s.sigma_rpy_rad.y() = 10.0;  // 573 deg: clamped to the field width
  const auto ash = parse_as<ParsedPashr>(emit(NavSentence::kPashr, s));
  EXPECT_FALSE(ash.sigma_heading_rad.has_value());
  EXPECT_NEAR(*ash.sigma_roll_rad * kR2D, 57.296, kSigmaTolDeg);
  EXPECT_NEAR(*ash.sigma_pitch_rad * kR2D, 99.999, kSigmaTolDeg);
  EXPECT_FALSE(ash.heave_m.has_value());  // no heave given
  NavNmeaAux aux;
  aux.geoid_separation_m = std::nan("");
  const auto gga = parse_as<ParsedGga>(emit(NavSentence::kGga, typical(), aux));
  EXPECT_NEAR(*gga.altitude_msl_m, 42.0, 5e-4);  // ellipsoidal height in the altitude field
  EXPECT_FALSE(gga.geoid_separation_m.has_value());
}

TEST(NavNmea, EverySentenceFitsIn82CharactersAtExtremeValues) {
  const double lats[] = {-90.0, 90.0, -89.999999999, 0.0, -0.0, 45.999999999};
  const double lons[] = {-180.0, 180.0, 179.99999999, -0.0, -179.999999999};
  const double heights[] = {-1000.0, 20000.0, -0.0, 19999.9999};
  const double speeds_kn[] = {0.0, -0.0, 100.0, 99.9999};
  const double dirs_deg[] = {-0.0, 359.999, 180.0, -90.0};
  const rot::Euler attitudes[] = {{-180.0 * kDeg, -89.999 * kDeg, 359.999 * kDeg},
                                  {180.0 * kDeg, 89.999 * kDeg, -180.0 * kDeg},
                                  {-0.0, -0.0, -0.0},
                                  {-0.0001 * kDeg, -0.004 * kDeg, -0.001 * kDeg}};
  const FilterMode modes[] = {FilterMode::kGnssAided, FilterMode::kHeadingCoasting, FilterMode::kFreeInertial};
  NavNmeaAux aux;
  aux.num_satellites = 99;
  aux.hdop = 150.0;  // clamped to 99.9
  aux.heave_up_m = -99.99;
  aux.last_fix_quality = GnssQuality::kRtkFloat;
  std::size_t checked = 0;
  std::size_t longest = 0;
  std::string longest_text;
  for (double lat : lats) {
    for (double lon : lons) {
      for (double h : heights) {
        for (double sp : speeds_kn) {
          for (double dir : dirs_deg) {
            for (const auto& e : attitudes) {
              for (FilterMode mode : modes) {
                const Eigen::Vector3d v(sp * kKn * std::cos(dir * kDeg), sp * kKn * std::sin(dir * kDeg), -0.0);
                NavSolution s = make_solution(lat, lon, h, v, e, mode, kT0 + 86399'999'999'999LL);
                s.sigma_rpy_rad = Eigen::Vector3d(180.0, 90.0, 360.0) * kDeg;
                aux.geoid_separation_m = (checked % 2) ? -199.999 : 199.999;
                for (std::size_t k = 0; k < kNavSentenceCount; ++k) {
                  const auto type = static_cast<NavSentence>(k);
                  // -59.99 deg/s: within our parser's plausibility limit (60 deg/s)
                  const auto text = emit_nav_sentence(type, s, aux, -59.99 * kDeg);
                  ASSERT_TRUE(text.has_value()) << to_string(type);
                  ASSERT_LE(text->size(), kNmeaMaxSentenceLength) << *text;
                  ASSERT_FALSE(has_negative_zero(*text)) << "negative zero: " << *text;
                  const auto parsed = parse_nmea(*text, parse_options());
                  ASSERT_TRUE(parsed.ok()) << *text << ": " << to_string(parsed.reason());
                  if (text->size() > longest) {
                    longest = text->size();
                    longest_text = *text;
                  }
                  ++checked;
                }
              }
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(checked, 6u * 5 * 4 * 4 * 4 * 4 * 3 * kNavSentenceCount);
  // The widest rate of turn the field holds (-9999.9 deg/min) still fits; beyond it the field is empty.
  const NavSolution s = typical();
  EXPECT_LE(emit(NavSentence::kRot, s, {}, -9999.9 / 60.0 * kDeg).size(), kNmeaMaxSentenceLength);
  EXPECT_EQ(body(emit(NavSentence::kRot, s, {}, -9999.9 / 60.0 * kDeg)), "$INROT,-9999.9,A");
  EXPECT_EQ(body(emit(NavSentence::kRot, s, {}, 200.0 * kDeg)), "$INROT,,V");
  std::cout << "longest sentence (" << longest << " chars): " << longest_text;
}

TEST(NavNmea, ExtremeValuesKeepTheirValue) {
  NavNmeaAux aux;
  aux.geoid_separation_m = 199.999;
  aux.num_satellites = 99;
  aux.hdop = 99.9;
  const Eigen::Vector3d v(100.0 * kKn, 0.0, 0.0);
  const NavSolution s = make_solution(-90.0, -180.0, 20000.0, v, {0.0, 0.0, 0.0}, FilterMode::kGnssAided);
  const std::string text = emit(NavSentence::kGga, s, aux);
  const auto gga = parse_as<ParsedGga>(text);
  EXPECT_NEAR(gga.lat_rad * kR2D, -90.0, 1e-12) << text;
  EXPECT_NEAR(std::fabs(gga.lon_rad * kR2D), 180.0, 1e-12);
  // The altitude may have fallen back to fewer decimals to fit: 0.05 m (1 decimal) at worst.
  EXPECT_NEAR(*gga.height_ellipsoid_m(), 20000.0, 0.1);
  EXPECT_NEAR(*parse_as<ParsedRmc>(emit(NavSentence::kRmc, s, aux)).sog_mps / kKn, 100.0, kKnTol);
  const NavSolution low = make_solution(90.0, 180.0, -1000.0, v, {0.0, 0.0, 0.0}, FilterMode::kFreeInertial);
  const auto gga_low = parse_as<ParsedGga>(emit(NavSentence::kGga, low, aux));
  EXPECT_NEAR(*gga_low.height_ellipsoid_m(), -1000.0, 0.1);
  EXPECT_EQ(gga_low.quality, 6);
}

/// Heading rate by propagating the attitude with omega_nb_b for a short time and differencing the yaw: an
/// independent check of the Euler-rate formula, including its roll / pitch coupling.
TEST(NavNmea, HeadingRateFromBodyRatesMatchesPropagatedAttitude) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const rot::Euler e{30.0 * kDeg * u(rng), 20.0 * kDeg * u(rng), 180.0 * kDeg * u(rng)};
    NavSolution s = make_solution(60.0 * u(rng), 100.0 * u(rng), 10.0, Eigen::Vector3d(8.0 * u(rng), 8.0 * u(rng), 0.0),
                                  e, FilterMode::kGnssAided);
    s.state.gyro_bias_b = Eigen::Vector3d(1e-4, -2e-4, 3e-4);
    const Eigen::Vector3d omega_nb_b(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng));
    const auto& kin = s.state.kin;
    const Eigen::Vector3d omega_in_n =
        wgs84::earth_rate_n(kin.pos.lat_rad) + wgs84::transport_rate_n(kin.pos.lat_rad, kin.pos.h_m, kin.v_n);
    const Eigen::Matrix3d C_bn = kin.q_nb.toRotationMatrix().transpose();
    const Eigen::Vector3d omega_ib_b = omega_nb_b + s.state.gyro_bias_b + C_bn * omega_in_n;
    const auto rate = heading_rate_from_body_rates(s, omega_ib_b);
    ASSERT_TRUE(rate.has_value());
    // C_nb(t + dt) = C_nb(t) exp([omega_nb_b dt x]); central difference of the yaw over +-dt.
    const double dt = 1e-4;
    auto yaw_after = [&](double tau) {
      const Eigen::Quaterniond dq(Eigen::AngleAxisd(omega_nb_b.norm() * tau, omega_nb_b.normalized()));
      return rot::dcm_to_euler((kin.q_nb * dq).toRotationMatrix()).yaw_rad;
    };
    const double numeric = rot::wrap_pi(yaw_after(dt) - yaw_after(-dt)) / (2.0 * dt);
    // Central difference error O(dt^2 * psi''') ~ 1e-8 * 0.05^3: far below 1e-8 rad/s.
    EXPECT_NEAR(*rate, numeric, 1e-8) << "roll " << e.roll_rad * kR2D << " pitch " << e.pitch_rad * kR2D;
  }
}

TEST(NavNmea, RateOfTurnSignIsPositiveForBowToStarboard) {
  // Level ship heading north, gyro z (down) positive = turning clockwise seen from above = bow to starboard.
  NavSolution s = make_solution(0.0, 0.0, 0.0, Eigen::Vector3d::Zero(), {0.0, 0.0, 0.0}, FilterMode::kGnssAided);
  // At the equator the Earth rate has no vertical (down) component, so omega_ib_b.z is the turn rate itself.
  const double r = 0.5 * kDeg;  // 0.5 deg/s = 30 deg/min
  const auto rate = heading_rate_from_body_rates(s, Eigen::Vector3d(0.0, 0.0, r) + wgs84::earth_rate_n(0.0));
  ASSERT_TRUE(rate.has_value());
  EXPECT_NEAR(*rate, r, 1e-12);
  const std::string text = emit(NavSentence::kRot, s, {}, rate);
  EXPECT_EQ(body(text), "$INROT,30.0,A") << text;
  EXPECT_NEAR(*parse_as<ParsedRot>(text).rate_radps, r, 1e-12);
  EXPECT_EQ(body(emit(NavSentence::kRot, s, {}, -r)), "$INROT,-30.0,A");
  // At rest the gyro measures only the Earth rate: zero rate of turn (at 60 deg N the vertical Earth rate is
  // 13 deg/h = 0.22 deg/min, which would show if it were not removed).
  NavSolution north = make_solution(60.0, 10.0, 0.0, Eigen::Vector3d::Zero(), {0.1, -0.05, 1.0},
                                    FilterMode::kGnssAided);
  const Eigen::Vector3d omega_ie_b =
      north.state.kin.q_nb.toRotationMatrix().transpose() * wgs84::earth_rate_n(60.0 * kDeg);
  const auto rest = heading_rate_from_body_rates(north, omega_ie_b);
  ASSERT_TRUE(rest.has_value());
  EXPECT_NEAR(*rest * kR2D * 60.0, 0.0, 1e-9);
  EXPECT_EQ(body(emit(NavSentence::kRot, north, {}, rest)), "$INROT,0.0,A");
}

TEST(NavNmea, EncoderUsesBodyRatesOrDifferencesTheHeading) {
  NavNmeaEncoder enc;
  EXPECT_FALSE(enc.sentence(NavSentence::kGga).has_value());  // nothing yet
  NavSolution a = typical();
  a.rpy.yaw_rad = 359.5 * kDeg;
  enc.update(a);
  EXPECT_FALSE(enc.rate_of_turn_radps().has_value());  // one solution: no difference yet
  EXPECT_EQ(parse_as<ParsedRot>(*enc.sentence(NavSentence::kRot)).valid, false);
  NavSolution b = a;
  b.t_ns = a.t_ns + 100'000'000;  // 0.1 s later, heading 0.5 deg (through north): +1 deg in 0.1 s = +600 deg/min
  b.rpy.yaw_rad = 0.5 * kDeg;
  enc.update(b);
  ASSERT_TRUE(enc.rate_of_turn_radps().has_value());
  EXPECT_NEAR(*enc.rate_of_turn_radps() * kR2D * 60.0, 600.0, 1e-6);
  EXPECT_EQ(body(*enc.sentence(NavSentence::kRot)), "$INROT,600.0,A");
  // With a body rate it takes precedence.
  NavNmeaAux aux;
  NavSolution c = b;
  c.t_ns = b.t_ns + 100'000'000;
  c.state.kin.q_nb = rot::euler_to_quat(c.rpy);
  aux.omega_ib_b_radps = c.state.kin.q_nb.toRotationMatrix().transpose() *
                         wgs84::earth_rate_n(c.state.kin.pos.lat_rad);  // at rest apart from the Earth rate
  c.state.kin.v_n.setZero();
  enc.update(c, aux);
  ASSERT_TRUE(enc.rate_of_turn_radps().has_value());
  EXPECT_NEAR(*enc.rate_of_turn_radps(), 0.0, 1e-12);
  // A gap longer than max_heading_difference_gap_s (2 s): unknown.
  NavSolution d = c;
  d.t_ns = c.t_ns + 3 * kNsPerSecond;
  enc.update(d);
  EXPECT_FALSE(enc.rate_of_turn_radps().has_value());
  // An invalid solution resets the difference.
  NavSolution bad = d;
  bad.valid = false;
  bad.t_ns += 100'000'000;
  enc.update(bad);
  NavSolution e = d;
  e.t_ns = bad.t_ns + 100'000'000;
  enc.update(e);
  EXPECT_FALSE(enc.rate_of_turn_radps().has_value());
  EXPECT_THROW(NavNmeaEncoder(NavNmeaOptions{"ins", 0.05, 2.0}), NmeaError);
  EXPECT_THROW(NavNmeaEncoder(NavNmeaOptions{"IN", -1.0, 2.0}), std::invalid_argument);
}

TEST(NavNmea, TalkerIsConfigurable) {
  NavNmeaOptions o;
  o.talker = "GN";
  const auto s = emit_nav_sentence(NavSentence::kHdt, typical(), {}, std::nullopt, o);
  EXPECT_EQ(s->substr(0, 7), "$GNHDT,");
  EXPECT_EQ(emit_nav_sentence(NavSentence::kPashr, typical(), {}, std::nullopt, o)->substr(0, 7), "$PASHR,");
}

// ---- independent oracle ---------------------------------------------------------------------------------------

using nlohmann::json;

json opt_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

TEST(NavNmeaOracle, EmittedSentencesAgreeWithPynmea2AndTheSolution) {
  const auto python = shipnav::test::python_with_module("pynmea2");
  if (!python) GTEST_SKIP() << "no Python 3 with pynmea2 (Debian package python3-nmea2)";
  std::mt19937_64 rng(450);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u(rng); };
  std::vector<json> recs;
  const FilterMode modes[] = {FilterMode::kGnssAided, FilterMode::kHeadingCoasting, FilterMode::kFreeInertial,
                              FilterMode::kUninitialized};
  for (int k = 0; k < 200; ++k) {
    const FilterMode mode = modes[k % 4];
    // Times on the 1-ms grid: the 2- and 3-decimal time fields are exact or off by the printed resolution.
    const TimeNs t = kT0 + static_cast<TimeNs>(uni(0.0, 4.0e6)) * 1'000'000LL;
    const bool extreme = k % 10 == 9;
    const double lat = extreme ? (k % 20 == 9 ? -90.0 : 90.0) : uni(-89.0, 89.0);
    const double lon = extreme ? (k % 20 == 9 ? -180.0 : 180.0) : uni(-180.0, 180.0);
    const double h = extreme ? (k % 20 == 9 ? -1000.0 : 20000.0) : uni(-50.0, 500.0);
    const double sp = extreme ? 100.0 * kKn : uni(0.0, 25.0);
    const double dir = uni(-180.0, 180.0) * kDeg;
    const Eigen::Vector3d v(sp * std::cos(dir), sp * std::sin(dir), uni(-0.5, 0.5));
    const rot::Euler e{uni(-45.0, 45.0) * kDeg, uni(-30.0, 30.0) * kDeg, uni(-180.0, 180.0) * kDeg};
    NavSolution s = make_solution(lat, lon, h, v, e, mode, t);
    s.sigma_rpy_rad = Eigen::Vector3d(uni(0.0, 2.0), uni(0.0, 2.0), uni(0.0, 20.0)) * kDeg;
    NavNmeaAux aux;
    aux.last_fix_quality = k % 3 == 0 ? GnssQuality::kRtkFixed : GnssQuality::kDifferential;
    aux.num_satellites = static_cast<int>(uni(5.0, 30.0));
    aux.hdop = uni(0.5, 4.0);
    aux.geoid_separation_m = uni(-100.0, 100.0);
    aux.heave_up_m = uni(-3.0, 3.0);
    const double rot_radps = uni(-0.2, 0.2);
    const bool ok = mode != FilterMode::kUninitialized;
    const bool aided = mode == FilterMode::kGnssAided;
    const double tod_s = static_cast<double>(floor_mod(t, kNsPerDay)) * 1e-9;
    const UtcDateTime d = utc_from_time(t);
    const double sog_kn = std::hypot(v.x(), v.y()) / kKn;
    const double cog_deg = std::atan2(v.y(), v.x()) * kR2D;
    const double hdg_deg = e.yaw_rad * kR2D;
    const std::string mode_char = !ok ? "N" : !aided ? "E" : "D";  // RTK fixed and DGPS are both D
    json tol = {{"tod_s", 0.005}, {"latlon_deg", kLatLonTolDeg}, {"alt_m", 0.05 + 1e-9}, {"kn", kKnTol},
                {"kmh", 0.0005 + 1e-9}, {"deg", kAngleTolDeg}, {"dpm", kDpmTol}, {"sigma_deg", kSigmaTolDeg}};
    auto add = [&](NavSentence type, const json& expect, const json& tol_override = json()) {
      const auto text = emit_nav_sentence(type, s, aux, rot_radps);
      ASSERT_TRUE(text.has_value());
      recs.push_back(json{{"type", to_string(type)}, {"sentence", *text}, {"talker", "IN"}, {"expect", expect},
                          {"tol", tol_override.is_null() ? tol : tol_override}});
    };
    // GGA: quality from the mode, sats / HDOP only while aided, altitude = h - N (0.05 m covers the decimal
    // fall-back at 20 km; the altitude field is otherwise exact to 0.5 mm).
    add(NavSentence::kGga,
        {{"tod_s", tod_s},
         {"quality", !ok ? 0 : !aided ? 6 : (k % 3 == 0 ? 4 : 2)},
         {"lat_deg", ok ? json(lat) : json(nullptr)},
         {"lon_deg", ok ? json(lon) : json(nullptr)},
         {"alt_m", ok ? json(h - *aux.geoid_separation_m) : json(nullptr)},
         {"sep_m", ok ? json(*aux.geoid_separation_m) : json(nullptr)},
         {"sats", ok && aided ? json(*aux.num_satellites) : json(nullptr)},
         {"hdop", ok && aided ? json(*aux.hdop) : json(nullptr)}});
    add(NavSentence::kRmc, {{"tod_s", tod_s},
                            {"status", aided ? "A" : "V"},
                            {"mode", mode_char},
                            {"lat_deg", ok ? json(lat) : json(nullptr)},
                            {"lon_deg", ok ? json(lon) : json(nullptr)},
                            {"sog_kn", ok ? json(sog_kn) : json(nullptr)},
                            {"cog_deg", ok && sp >= 0.05 ? json(cog_deg) : json(nullptr)},
                            {"date", {d.year, d.month, d.day}}});
    add(NavSentence::kVtg, {{"sog_kn", ok ? json(sog_kn) : json(nullptr)},
                            {"cog_deg", ok && sp >= 0.05 ? json(cog_deg) : json(nullptr)},
                            {"mode", mode_char}});
    add(NavSentence::kZda, {{"tod_s", tod_s}, {"date", {d.year, d.month, d.day}}});
    add(NavSentence::kHdt, {{"heading_deg", ok ? json(hdg_deg) : json(nullptr)}});
    add(NavSentence::kThs, {{"heading_deg", ok ? json(hdg_deg) : json(nullptr)},
                            {"mode", !ok ? "V" : aided ? "A" : "E"}});
    add(NavSentence::kRot, {{"rot_dpm", ok ? json(rot_radps * kR2D * 60.0) : json(nullptr)},
                            {"status", ok ? "A" : "V"}});
    if (ok) {
      json ptol = tol;
      ptol["tod_s"] = 0.0005;
      add(NavSentence::kPashr,
          {{"tod_s", tod_s},
           {"heading_deg", hdg_deg},
           {"roll_deg", e.roll_rad * kR2D},
           {"pitch_deg", e.pitch_rad * kR2D},
           {"heave_m", opt_json(aux.heave_up_m)},
           {"sigma_roll_deg", s.sigma_rpy_rad.x() * kR2D},
           {"sigma_pitch_deg", s.sigma_rpy_rad.y() * kR2D},
           {"sigma_heading_deg", s.sigma_rpy_rad.z() * kR2D},
           {"gnss_quality", aided ? (k % 3 == 0 ? 2 : 1) : 0},
           {"aiding", aided ? 1 : 0}},
          ptol);
    } else {
      EXPECT_FALSE(emit_nav_sentence(NavSentence::kPashr, s, aux, rot_radps).has_value());
    }
  }
  const auto dir = std::filesystem::temp_directory_path() / ("shipnav_nav_nmea_oracle_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "sentences.jsonl";
  {
    std::ofstream out(file);
    for (const auto& r : recs) out << r.dump() << "\n";
  }
  const int rc = shipnav::test::run_python(*python, std::string(SHIPNAV_SOURCE_DIR) + "/tests/io/nav_nmea_oracle.py",
                                           "'" + file.string() + "'");
  EXPECT_EQ(rc, 0) << "pynmea2 disagrees with the solution (see the MISMATCH lines above)";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shipnav::io
