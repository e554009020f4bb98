// Table-driven tests of the NMEA 0183 parser: real-world sentence shapes, framing errors, field counts, missing
// fields, NaN-like text, ranges, FAA mode, TAG blocks, and the emit -> parse round trip.
#include "io/nmea_parse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "io/nmea_emit.hpp"
#include "io/utc_time.hpp"
#include "nav/rotation.hpp"

namespace shipnav::io {
namespace {

constexpr double kDeg = 0.017453292519943295;
constexpr double kKn = 1852.0 / 3600.0;

std::string hex2(unsigned v) {
  char b[3];
  std::snprintf(b, sizeof b, "%02X", v & 0xFFu);
  return b;
}

/// "$" + payload + "*hh" with the correct checksum (payload may contain anything: used to build bad input).
std::string framed(const std::string& payload) {
  return "$" + payload + "*" + hex2(nmea_xor(payload));
}

/// Replaces comma-separated field `i` (0 = address) of a payload.
std::string with_field(const std::string& payload, int i, const std::string& value) {
  std::vector<std::string> f;
  std::size_t pos = 0;
  while (true) {
    const std::size_t c = payload.find(',', pos);
    f.push_back(payload.substr(pos, c == std::string::npos ? std::string::npos : c - pos));
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  f.at(static_cast<std::size_t>(i)) = value;
  std::string out = f[0];
  for (std::size_t k = 1; k < f.size(); ++k) out += "," + f[k];
  return out;
}

int count_fields(const std::string& payload) {
  int n = 0;
  for (char c : payload) n += c == ',';
  return n;
}

/// Payload with exactly n data fields: truncated, or padded with empty fields.
std::string with_field_count(const std::string& payload, int n) {
  std::string p = payload;
  while (count_fields(p) > n) p.erase(p.rfind(','));
  while (count_fields(p) < n) p += ",";
  return p;
}

// Valid base payloads (shapes from gpsd "NMEA Revealed", NovAtel / Trimble / JRC manuals, ECOSYSTEM.md 2c).
const std::string kGga = "GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,";
const std::string kRmc = "GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W,A";
const std::string kVtg = "GPVTG,054.7,T,034.4,M,005.5,N,010.2,K,A";
const std::string kGst = "GPGST,172814.0,0.006,0.023,0.020,273.6,0.023,0.020,0.031";
const std::string kZda = "GPZDA,201530.00,04,07,2002,00,00";
const std::string kHdt = "HEHDT,274.07,T";
const std::string kThs = "HETHS,316.70,E";
const std::string kRot = "HEROT,-2.3,A";
const std::string kVbw = "VDVBW,12.3,0.07,A,11.78,0.12,A";
const std::string kVhw = "VWVHW,,T,,M,5.5,N,10.2,K";
const std::string kPashr = "PASHR,163029.000,158.09,T,-0.30,+0.31,+0.01,0.029,0.029,0.059,1,1";

struct Base {
  const std::string* payload;
  int min_fields;
  int max_fields;
  std::vector<int> decimal_fields;  ///< fields holding plain decimals (NaN-like / bad-number families)
  std::vector<int> time_fields;
};

const std::vector<Base>& bases() {
  static const std::vector<Base> b = {
      {&kGga, 12, 14, {8, 9, 11}, {1}},
      {&kRmc, 11, 13, {7, 8, 10}, {1}},
      {&kVtg, 8, 9, {1, 3, 5, 7}, {}},
      {&kGst, 8, 8, {2, 3, 4, 5, 6, 7, 8}, {1}},
      {&kZda, 6, 6, {}, {1}},
      {&kHdt, 2, 2, {1}, {}},
      {&kThs, 2, 2, {1}, {}},
      {&kRot, 2, 2, {1}, {}},
      {&kVbw, 6, 6, {1, 2, 4, 5}, {}},
      {&kVhw, 8, 8, {5, 7}, {}},
      {&kPashr, 10, 11, {2, 4, 5, 6, 7, 8, 9}, {1}},
  };
  return b;
}

struct Case {
  std::string name;
  std::string line;
  NmeaReject reason;
  int field;
};

void expect_cases(const std::vector<Case>& cases, const NmeaParseOptions& o = {}) {
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name + ": " + c.line);
    const auto r = parse_nmea(c.line, o);
    EXPECT_EQ(to_string(r.reason()), std::string(to_string(c.reason)));
    if (c.reason != NmeaReject::kNone) {
      EXPECT_EQ(r.failure().field, c.field);
    }
  }
}

// ------------------------------------------------------------------------------------------------------------
// Real-world sentences, checksums as published.

TEST(NmeaParse, RealWorldGga) {
  const auto r = parse_nmea("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n");
  ASSERT_TRUE(r.ok()) << to_string(r.reason());
  EXPECT_EQ(r->type, NmeaSentenceType::kGga);
  EXPECT_EQ(r->talker, "GP");
  const auto& g = std::get<ParsedGga>(r->data);
  EXPECT_EQ(g.time_of_day_ns, (12 * 3600 + 35 * 60 + 19) * kNsPerSecond);
  EXPECT_TRUE(g.has_position);
  EXPECT_NEAR(g.lat_rad, (48.0 + 7.038 / 60.0) * kDeg, 1e-15);
  EXPECT_NEAR(g.lon_rad, (11.0 + 31.0 / 60.0) * kDeg, 1e-15);
  EXPECT_EQ(g.quality, 1);
  EXPECT_EQ(g.num_satellites, 8);
  EXPECT_DOUBLE_EQ(*g.hdop, 0.9);
  EXPECT_DOUBLE_EQ(*g.altitude_msl_m, 545.4);
  EXPECT_DOUBLE_EQ(*g.geoid_separation_m, 46.9);
  EXPECT_NEAR(*g.height_ellipsoid_m(), 592.3, 1e-12);  // MSL altitude + geoid separation
  EXPECT_FALSE(g.dgps_age_s);
  EXPECT_FALSE(g.dgps_station_id);
}

TEST(NmeaParse, RealWorldGgaSouthWestNegativeSeparation) {
  const auto r = parse_nmea("$GNGGA,001043.00,4404.14036,N,12118.85961,W,1,12,0.98,1113.0,M,-21.3,M,,*47");
  ASSERT_TRUE(r.ok()) << to_string(r.reason());
  const auto& g = std::get<ParsedGga>(r->data);
  EXPECT_NEAR(g.lon_rad, -(121.0 + 18.85961 / 60.0) * kDeg, 1e-15);
  EXPECT_NEAR(*g.height_ellipsoid_m(), 1113.0 - 21.3, 1e-9);
  EXPECT_EQ(g.time_of_day_ns, (43 + 10 * 60) * kNsPerSecond);

  const auto w = parse_nmea("$GPGGA,092750.000,5321.6802,N,00630.3372,W,1,8,1.03,61.7,M,55.2,M,,*76");
  ASSERT_TRUE(w.ok());
  EXPECT_NEAR(std::get<ParsedGga>(w->data).lon_rad, -(6.0 + 30.3372 / 60.0) * kDeg, 1e-15);
}

TEST(NmeaParse, RealWorldGgaNoFix) {
  // A receiver without a fix: empty time and position, quality 0.
  const auto r = parse_nmea("$GPGGA,,,,,,0,00,99.99,,,,,,*48");
  EXPECT_EQ(r.reason(), NmeaReject::kMissingField);
  EXPECT_EQ(r.failure().field, 1);
  const auto t = parse_nmea(framed("GPGGA,000001.00,,,,,0,00,99.99,,,,,,"));
  ASSERT_TRUE(t.ok());
  EXPECT_FALSE(std::get<ParsedGga>(t->data).has_position);
  EXPECT_EQ(std::get<ParsedGga>(t->data).quality, 0);
}

TEST(NmeaParse, RealWorldRmc) {
  const auto r = parse_nmea("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A");
  ASSERT_TRUE(r.ok()) << to_string(r.reason());
  const auto& m = std::get<ParsedRmc>(r->data);
  EXPECT_EQ(m.status, 'A');
  EXPECT_FALSE(m.mode);
  EXPECT_TRUE(m.valid);  // no mode field: the status decides
  EXPECT_NEAR(*m.sog_mps, 22.4 * kKn, 1e-12);
  EXPECT_NEAR(*m.cog_rad, 84.4 * kDeg, 1e-12);
  ASSERT_TRUE(m.date);
  EXPECT_EQ(*m.date, (NmeaDate{1994, 3, 23}));
  EXPECT_NEAR(*m.magnetic_variation_rad, -3.1 * kDeg, 1e-12);  // W is negative

  const auto g = parse_nmea("$GNRMC,001031.00,A,4404.13993,N,12118.86023,W,0.146,,100117,,,A*7B");
  ASSERT_TRUE(g.ok()) << to_string(g.reason());
  const auto& n = std::get<ParsedRmc>(g->data);
  EXPECT_EQ(*n.mode, 'A');
  EXPECT_FALSE(n.cog_rad);
  EXPECT_EQ(*n.date, (NmeaDate{2017, 1, 10}));
  EXPECT_FALSE(n.magnetic_variation_rad);

  const auto v = parse_nmea("$GPRMC,,V,,,,,,,,,,N*53");  // no fix, no time
  EXPECT_EQ(v.reason(), NmeaReject::kMissingField);
  const auto s = parse_nmea("$GPRMC,092750.000,A,5321.6802,N,00630.3372,W,0.02,31.66,280511,,,A*43");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(*std::get<ParsedRmc>(s->data).date, (NmeaDate{2011, 5, 28}));
}

TEST(NmeaParse, RealWorldVtgGstZda) {
  const auto v = parse_nmea("$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48");
  ASSERT_TRUE(v.ok());
  const auto& vtg = std::get<ParsedVtg>(v->data);
  EXPECT_NEAR(*vtg.cog_true_rad, 54.7 * kDeg, 1e-12);
  EXPECT_NEAR(*vtg.cog_magnetic_rad, 34.4 * kDeg, 1e-12);
  EXPECT_NEAR(*vtg.sog_mps, 5.5 * kKn, 1e-12);
  EXPECT_TRUE(vtg.valid);

  const auto g = parse_nmea("$GPGST,172814.0,0.006,0.023,0.020,273.6,0.023,0.020,0.031*6A");
  ASSERT_TRUE(g.ok());
  const auto& gst = std::get<ParsedGst>(g->data);
  EXPECT_EQ(gst.time_of_day_ns, (17 * 3600 + 28 * 60 + 14) * kNsPerSecond);
  EXPECT_DOUBLE_EQ(*gst.sigma_lat_m, 0.023);
  EXPECT_DOUBLE_EQ(*gst.sigma_lon_m, 0.020);
  EXPECT_DOUBLE_EQ(*gst.sigma_alt_m, 0.031);
  EXPECT_NEAR(*gst.orientation_rad, 273.6 * kDeg, 1e-12);

  const auto z = parse_nmea("$GPZDA,201530.00,04,07,2002,00,00*60");
  ASSERT_TRUE(z.ok());
  const auto& zda = std::get<ParsedZda>(z->data);
  EXPECT_EQ(zda.date, (NmeaDate{2002, 7, 4}));
  EXPECT_EQ(zda.time_of_day_ns, (20 * 3600 + 15 * 60 + 30) * kNsPerSecond);
  const auto z2 = parse_nmea("$GPZDA,160012.71,11,03,2004,-1,00*7D");
  ASSERT_TRUE(z2.ok());
  EXPECT_EQ(std::get<ParsedZda>(z2->data).zone_hours, -1);
  EXPECT_EQ(std::get<ParsedZda>(z2->data).time_of_day_ns, (16 * 3600 + 12) * kNsPerSecond + 710'000'000);
}

TEST(NmeaParse, RealWorldHeadingAndAttitude) {
  const auto t = parse_nmea("$HETHS,316.70,E*1A");  // ECOSYSTEM.md 2c (Navis / JRC manuals)
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->talker, "HE");
  EXPECT_NEAR(*std::get<ParsedThs>(t->data).heading_rad, 316.70 * kDeg, 1e-12);
  EXPECT_EQ(std::get<ParsedThs>(t->data).mode, 'E');

  const auto h = parse_nmea("$GPHDT,123.456,T*32");
  ASSERT_TRUE(h.ok());
  EXPECT_NEAR(*std::get<ParsedHdt>(h->data).heading_rad, 123.456 * kDeg, 1e-12);

  // NovAtel OEM7 PASHR log example (with the FW 7.03 INS status field).
  const auto p = parse_nmea("$PASHR,163029.000,158.09,T,-0.30,+0.31,+0.01,0.029,0.029,0.059,1,1*3B");
  ASSERT_TRUE(p.ok()) << to_string(p.reason());
  EXPECT_EQ(p->type, NmeaSentenceType::kPashr);
  EXPECT_EQ(p->talker, "P");
  const auto& a = std::get<ParsedPashr>(p->data);
  EXPECT_EQ(a.time_of_day_ns, (16 * 3600 + 30 * 60 + 29) * kNsPerSecond);
  EXPECT_NEAR(a.heading_rad, 158.09 * kDeg, 1e-12);
  EXPECT_TRUE(a.heading_true);
  EXPECT_NEAR(a.roll_rad, -0.30 * kDeg, 1e-12);
  EXPECT_NEAR(a.pitch_rad, 0.31 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(*a.heave_m, 0.01);
  EXPECT_NEAR(*a.sigma_heading_rad, 0.059 * kDeg, 1e-12);
  EXPECT_EQ(a.gnss_quality, 1);
  EXPECT_EQ(a.ins_status, 1);
  // Without the INS status (10 fields, firmware before 7.03).
  const auto p10 = parse_nmea(framed("PASHR,163029.000,158.09,T,-0.30,+0.31,+0.01,0.029,0.029,0.059,1"));
  ASSERT_TRUE(p10.ok());
  EXPECT_FALSE(std::get<ParsedPashr>(p10->data).ins_status);
}

TEST(NmeaParse, RotVbwVhwShapes) {
  const auto r = parse_nmea(framed(kRot));
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(*std::get<ParsedRot>(r->data).rate_radps, -2.3 * kDeg / 60.0, 1e-15);  // deg/min, port negative
  EXPECT_TRUE(std::get<ParsedRot>(r->data).valid);

  const auto b = parse_nmea(framed(kVbw));
  ASSERT_TRUE(b.ok());
  const auto& v = std::get<ParsedVbw>(b->data);
  EXPECT_NEAR(*v.water_longitudinal_mps, 12.3 * kKn, 1e-12);
  EXPECT_NEAR(*v.ground_transverse_mps, 0.12 * kKn, 1e-12);
  EXPECT_TRUE(v.water_valid && v.ground_valid);
  const auto b10 = parse_nmea(framed("VDVBW,-1.5,0.1,A,,,V,0.2,A,,"));
  ASSERT_TRUE(b10.ok()) << to_string(b10.reason());
  EXPECT_NEAR(*std::get<ParsedVbw>(b10->data).water_longitudinal_mps, -1.5 * kKn, 1e-12);  // astern
  EXPECT_FALSE(std::get<ParsedVbw>(b10->data).ground_valid);
  EXPECT_TRUE(*std::get<ParsedVbw>(b10->data).stern_water_valid);

  const auto h = parse_nmea(framed(kVhw));
  ASSERT_TRUE(h.ok());
  EXPECT_NEAR(*std::get<ParsedVhw>(h->data).water_speed_mps, 5.5 * kKn, 1e-12);
  const auto kmh = parse_nmea(framed("VWVHW,,T,,M,,N,10.0,K"));  // knots empty: from km/h
  ASSERT_TRUE(kmh.ok());
  EXPECT_NEAR(*std::get<ParsedVhw>(kmh->data).water_speed_mps, 10.0 / 3.6, 1e-12);
}

TEST(NmeaParse, AnyTalkerAndLegacyVtg) {
  for (const char* talker : {"GP", "GN", "GL", "GA", "GB", "IN", "HE", "HC", "TI", "VD", "VM", "VW", "U1"}) {
    SCOPED_TRACE(talker);
    const auto r = parse_nmea(framed(std::string(talker) + "HDT,10.0,T"));
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->talker, talker);
  }
  const auto v = parse_nmea(framed("GPVTG,054.7,034.4,005.5,010.2"));  // pre-2.0 form
  ASSERT_TRUE(v.ok());
  EXPECT_NEAR(*std::get<ParsedVtg>(v->data).sog_mps, 5.5 * kKn, 1e-12);
  EXPECT_NEAR(*std::get<ParsedVtg>(v->data).cog_magnetic_rad, 34.4 * kDeg, 1e-12);
}

// ------------------------------------------------------------------------------------------------------------
// Framing

TEST(NmeaParse, FramingTable) {
  const std::string gga = framed(kGga);
  std::string nul = gga;
  nul[10] = '\0';
  std::string high = framed(kHdt);
  high[3] = static_cast<char>(0xC3);
  // An 80-character sentence (82 with CR LF) is the longest allowed; pad the HDOP field with leading zeros.
  const std::string line80 = framed(with_field(kGga, 8, std::string(80 - 4 - kGga.size(), '0') + "0.9"));
  const std::string line81 = framed(with_field(kGga, 8, std::string(81 - 4 - kGga.size(), '0') + "0.9"));
  ASSERT_EQ(line80.size(), 80u);
  ASSERT_EQ(line81.size(), 81u);

  const std::vector<Case> cases = {
      {"valid", gga, NmeaReject::kNone, 0},
      {"valid_crlf", gga + "\r\n", NmeaReject::kNone, 0},
      {"valid_lf", gga + "\n", NmeaReject::kNone, 0},
      {"empty", "", NmeaReject::kEmptyLine, 0},
      {"only_crlf", "\r\n", NmeaReject::kEmptyLine, 0},
      {"no_dollar", gga.substr(1), NmeaReject::kNoStartDelimiter, 0},
      {"leading_space", " " + gga, NmeaReject::kNoStartDelimiter, 0},
      {"leading_garbage", "xx" + gga, NmeaReject::kNoStartDelimiter, 0},
      {"max_length_82", line80, NmeaReject::kNone, 0},
      {"too_long_83", line81, NmeaReject::kTooLong, 0},
      {"too_long_garbage", "$" + std::string(200, 'A'), NmeaReject::kTooLong, 0},
      {"nul_byte", nul, NmeaReject::kBadCharacter, 0},
      {"non_ascii", high, NmeaReject::kBadCharacter, 0},
      {"tab_inside", framed("HEHDT,27\t4.07,T"), NmeaReject::kBadCharacter, 0},
      {"tilde", framed("HEHDT,274.07~,T"), NmeaReject::kBadCharacter, 0},
      {"caret", framed("HEHDT,274^07,T"), NmeaReject::kBadCharacter, 0},
      {"backslash", framed("HEHDT,274\\07,T"), NmeaReject::kBadCharacter, 0},
      {"glued_sentences", "$GPGGA,123519,4807.0" + framed(kHdt), NmeaReject::kBadCharacter, 0},
      {"bang_inside", framed("HEHDT,274!07,T"), NmeaReject::kBadCharacter, 0},
      {"missing_checksum", "$" + kHdt, NmeaReject::kMissingChecksum, 0},
      {"truncated_mid_field", gga.substr(0, 20), NmeaReject::kMissingChecksum, 0},
      {"truncated_in_checksum", gga.substr(0, gga.size() - 1), NmeaReject::kBadChecksumFormat, 0},
      {"star_only", "$" + kHdt + "*", NmeaReject::kBadChecksumFormat, 0},
      {"three_hex", gga + "0", NmeaReject::kBadChecksumFormat, 0},
      {"non_hex", "$" + kHdt + "*G1", NmeaReject::kBadChecksumFormat, 0},
      {"two_stars", "$" + kHdt + "*1*03", NmeaReject::kBadChecksumFormat, 0},
      {"lowercase_hex", "$HETHS,316.70,E*1a", NmeaReject::kBadChecksumFormat, 0},
      {"wrong_checksum", "$GPHDT,123.456,T*33", NmeaReject::kChecksumMismatch, 0},
      {"flipped_digit", "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.5,M,46.9,M,,*47",
       NmeaReject::kChecksumMismatch, 0},
      {"lowercase_address", framed("gpgga" + kGga.substr(5)), NmeaReject::kBadAddress, 0},
      {"short_address", framed("GPGG" + kGga.substr(5)), NmeaReject::kBadAddress, 0},
      {"long_address", framed("GPGGAA" + kGga.substr(5)), NmeaReject::kBadAddress, 0},
      {"empty_address", framed(",1,2"), NmeaReject::kBadAddress, 0},
      {"symbol_address", framed("GP-GA,1"), NmeaReject::kBadAddress, 0},
      {"unsupported_gsv", framed("GPGSV,3,1,11,03,03,111,00,04,15,270,00,06,01,010,00,13,06,292,00"),
       NmeaReject::kUnsupportedSentence, 0},
      {"unsupported_proprietary", framed("PGRMZ,246,f,3"), NmeaReject::kUnsupportedSentence, 0},
      {"ais_clean", "!" + framed("AIVDM,1,1,,A,13aEOK?P00PD2wVMdLDRhgvL289?,0").substr(1),
       NmeaReject::kUnsupportedSentence, 0},
      {"ashtech_pashr_pos", framed("PASHR,POS,0,07,123519.00,4807.038,N,01131.000,E,00545.4,,,,,"),
       NmeaReject::kUnsupportedSentence, 1},
      {"address_only", framed("GPGGA"), NmeaReject::kWrongFieldCount, 0},
  };
  expect_cases(cases);
}

TEST(NmeaParse, ChecksumPolicies) {
  NmeaParseOptions lenient;
  lenient.checksum = ChecksumPolicy::kOptional;
  EXPECT_TRUE(parse_nmea("$" + kHdt, lenient).ok());
  EXPECT_TRUE(parse_nmea("$" + kHdt + "\r\n", lenient).ok());
  EXPECT_EQ(parse_nmea("$GPHDT,123.456,T*33", lenient).reason(), NmeaReject::kChecksumMismatch);
  EXPECT_EQ(parse_nmea("$HETHS,316.70,E*1a", lenient).reason(), NmeaReject::kBadChecksumFormat);
  lenient.accept_lowercase_checksum = true;
  EXPECT_TRUE(parse_nmea("$HETHS,316.70,E*1a", lenient).ok());
  EXPECT_EQ(parse_nmea("$HETHS,316.70,E*1b", lenient).reason(), NmeaReject::kChecksumMismatch);
  NmeaParseOptions ignore;
  ignore.checksum = ChecksumPolicy::kIgnoreMismatch;
  EXPECT_TRUE(parse_nmea("$GPHDT,123.456,T*33", ignore).ok());
  EXPECT_TRUE(parse_nmea("$" + kHdt, ignore).ok());
  // Still a malformed checksum field.
  EXPECT_EQ(parse_nmea("$GPHDT,123.456,T*3", ignore).reason(), NmeaReject::kBadChecksumFormat);
  // Length limit can be lifted (0) or changed.
  NmeaParseOptions nolimit;
  nolimit.max_sentence_length = 0;
  const std::string long_line = framed(with_field(kGga, 8, std::string(40, '0') + "0.9"));
  EXPECT_EQ(parse_nmea(long_line).reason(), NmeaReject::kTooLong);
  EXPECT_TRUE(parse_nmea(long_line, nolimit).ok());
}

TEST(NmeaParse, Tokenizer) {
  NmeaSentence s;
  const std::string gga = framed(kGga) + "\r\n";  // the sentence's views point into this string
  ASSERT_EQ(tokenize_nmea(gga, {}, &s).reason, NmeaReject::kNone);
  EXPECT_EQ(s.address, "GPGGA");
  EXPECT_EQ(s.talker, "GP");
  EXPECT_EQ(s.formatter, "GGA");
  EXPECT_EQ(s.field_count, 14);
  EXPECT_EQ(s.field(1), "123519");
  EXPECT_EQ(s.field(14), "");
  EXPECT_EQ(s.field(15), "");
  EXPECT_EQ(s.field(0), "");
  EXPECT_TRUE(s.checksum_present);
  const std::string pashr = framed(kPashr);
  ASSERT_EQ(tokenize_nmea(pashr, {}, &s).reason, NmeaReject::kNone);
  EXPECT_TRUE(s.proprietary);
  EXPECT_EQ(s.talker, "P");
  EXPECT_EQ(s.formatter, "ASHR");
  EXPECT_EQ(nmea_xor("GPHDT,123.456,T"), 0x32);
}

// ------------------------------------------------------------------------------------------------------------
// Field counts, missing fields, numbers, ranges (generated families over every sentence type).

TEST(NmeaParse, WrongFieldCountsEveryType) {
  std::vector<Case> cases;
  for (const Base& b : bases()) {
    const std::string name = b.payload->substr(0, 5);
    EXPECT_GE(count_fields(*b.payload), b.min_fields) << name;
    EXPECT_LE(count_fields(*b.payload), b.max_fields) << name;
    for (int n = b.min_fields; n <= b.max_fields; ++n) {
      if (name == "VDVBW" || name == "PASHR") continue;  // checked below (their optional fields are not null)
      cases.push_back({name + "_ok_" + std::to_string(n), framed(with_field_count(*b.payload, n)),
                       NmeaReject::kNone, 0});
    }
    cases.push_back({name + "_too_few", framed(with_field_count(*b.payload, b.min_fields - 1)),
                     NmeaReject::kWrongFieldCount, 0});
    cases.push_back({name + "_too_many", framed(with_field_count(*b.payload, b.max_fields + 1)),
                     NmeaReject::kWrongFieldCount, 0});
  }
  cases.push_back({"vbw_7", framed(kVbw + ","), NmeaReject::kWrongFieldCount, 0});
  cases.push_back({"vbw_10", framed(kVbw + ",,,,"), NmeaReject::kNone, 0});
  cases.push_back({"gga_decimal_comma", framed(with_field(kGga, 9, "545,4")), NmeaReject::kWrongFieldCount, 0});
  expect_cases(cases);
}

TEST(NmeaParse, MissingFieldsTable) {
  const std::vector<Case> cases = {
      {"gga_time", framed(with_field(kGga, 1, "")), NmeaReject::kMissingField, 1},
      {"gga_quality", framed(with_field(kGga, 6, "")), NmeaReject::kMissingField, 6},
      {"gga_lat_with_fix", framed(with_field(with_field(kGga, 2, ""), 3, "")), NmeaReject::kMissingField, 2},
      {"gga_position_with_fix",
       framed(with_field(with_field(with_field(with_field(kGga, 2, ""), 3, ""), 4, ""), 5, "")),
       NmeaReject::kMissingField, 2},
      {"gga_lat_only", framed(with_field(kGga, 2, "")), NmeaReject::kMissingField, 2},
      {"gga_lat_hemisphere", framed(with_field(kGga, 3, "")), NmeaReject::kMissingField, 3},
      {"gga_lon_hemisphere", framed(with_field(kGga, 5, "")), NmeaReject::kMissingField, 5},
      {"gga_lon", framed(with_field(kGga, 4, "")), NmeaReject::kMissingField, 4},
      {"gga_optional_sats", framed(with_field(kGga, 7, "")), NmeaReject::kNone, 0},
      {"gga_optional_alt", framed(with_field(kGga, 9, "")), NmeaReject::kNone, 0},
      {"rmc_time", framed(with_field(kRmc, 1, "")), NmeaReject::kMissingField, 1},
      {"rmc_status", framed(with_field(kRmc, 2, "")), NmeaReject::kMissingField, 2},
      {"rmc_valid_without_position",
       framed(with_field(with_field(with_field(with_field(kRmc, 3, ""), 4, ""), 5, ""), 6, "")),
       NmeaReject::kMissingField, 3},
      {"rmc_variation_direction", framed(with_field(kRmc, 11, "")), NmeaReject::kMissingField, 11},
      {"rmc_optional_date", framed(with_field(kRmc, 9, "")), NmeaReject::kNone, 0},
      {"gst_time", framed(with_field(kGst, 1, "")), NmeaReject::kMissingField, 1},
      {"zda_time", framed(with_field(kZda, 1, "")), NmeaReject::kMissingField, 1},
      {"zda_day", framed(with_field(kZda, 2, "")), NmeaReject::kMissingField, 2},
      {"zda_month", framed(with_field(kZda, 3, "")), NmeaReject::kMissingField, 3},
      {"zda_year", framed(with_field(kZda, 4, "")), NmeaReject::kMissingField, 4},
      {"ths_mode", framed(with_field(kThs, 2, "")), NmeaReject::kMissingField, 2},
      {"rot_status", framed(with_field(kRot, 2, "")), NmeaReject::kMissingField, 2},
      {"vbw_status_with_speed", framed(with_field(kVbw, 3, "")), NmeaReject::kMissingField, 3},
      {"pashr_time", framed(with_field(kPashr, 1, "")), NmeaReject::kMissingField, 1},
      {"pashr_heading", framed(with_field(kPashr, 2, "")), NmeaReject::kMissingField, 2},
      {"pashr_roll", framed(with_field(kPashr, 4, "")), NmeaReject::kMissingField, 4},
      {"pashr_pitch", framed(with_field(kPashr, 5, "")), NmeaReject::kMissingField, 5},
      {"pashr_heave_optional", framed(with_field(kPashr, 6, "")), NmeaReject::kNone, 0},
      // Fields that may be null: the parser keeps the sentence (the stream decides what it can use).
      {"hdt_empty_heading", framed("HEHDT,,T"), NmeaReject::kNone, 0},
      {"ths_invalid_no_heading", framed("HETHS,,V"), NmeaReject::kNone, 0},
      {"rot_empty", framed("HEROT,,V"), NmeaReject::kNone, 0},
      {"vbw_all_empty", framed("VDVBW,,,,,,"), NmeaReject::kNone, 0},
      {"gst_all_sigmas_empty", framed("GPGST,172814.0,,,,,,,"), NmeaReject::kNone, 0},
  };
  expect_cases(cases);
}

TEST(NmeaParse, NanLikeAndBadNumbersInEveryDecimalField) {
  const std::vector<std::string> non_finite = {"nan", "NaN", "NAN", "-nan", "inf", "-inf", "+inf", "INF",
                                               "infinity", "Infinity", "1e999", "-1e999", "1E400"};
  const std::vector<std::string> bad = {"1e5", "1E-3", "0x1A", "1.2.3", "12a", "a12", " 12", "12 ", "1 2",
                                        "+-1", "--1", "-+1", ".", "+", "-", "..", "1..2", "abc", "12\"",
                                        "1/2", "=1"};
  std::vector<Case> cases;
  for (const Base& b : bases()) {
    const std::string name = b.payload->substr(0, 5);
    for (int f : b.decimal_fields) {
      for (const auto& t : non_finite) {
        cases.push_back({name + "_f" + std::to_string(f) + "_" + t, framed(with_field(*b.payload, f, t)),
                         NmeaReject::kNonFinite, f});
      }
      for (const auto& t : bad) {
        cases.push_back({name + "_f" + std::to_string(f) + "_" + t, framed(with_field(*b.payload, f, t)),
                         NmeaReject::kBadNumber, f});
      }
    }
    for (int f : b.time_fields) {
      for (const std::string t : {"nan", "12a519", "1235", "123519.", "123519.1234567890", "12:35:19",
                                  "240000", "126000", "123560", "-12351", "1e5000"}) {
        const NmeaReject want = t == "123519." ? NmeaReject::kNone : NmeaReject::kBadTime;
        cases.push_back({name + "_time_" + t, framed(with_field(*b.payload, f, t)), want, want == NmeaReject::kNone ? 0 : f});
      }
    }
  }
  // Latitude / longitude fields.
  for (const auto& t : non_finite) {
    cases.push_back({"gga_lat_" + t, framed(with_field(kGga, 2, t)), NmeaReject::kNonFinite, 2});
    cases.push_back({"rmc_lon_" + t, framed(with_field(kRmc, 5, t)), NmeaReject::kNonFinite, 5});
  }
  for (const std::string t : {"-4807.038", "+4807.038", "4807,038", "48.1173", "1e3", "4807.03a", "48o7.0"}) {
    const NmeaReject want = t == "4807,038" ? NmeaReject::kWrongFieldCount : NmeaReject::kBadNumber;
    cases.push_back({"gga_lat_" + t, framed(with_field(kGga, 2, t)), want, want == NmeaReject::kBadNumber ? 2 : 0});
  }
  // Integer fields.
  for (const std::string t : {"1.5", "nan", "x", "1e1", "+-2"}) {
    cases.push_back({"gga_quality_" + t, framed(with_field(kGga, 6, t)), NmeaReject::kBadNumber, 6});
    cases.push_back({"gga_sats_" + t, framed(with_field(kGga, 7, t)), NmeaReject::kBadNumber, 7});
    cases.push_back({"pashr_ins_" + t, framed(with_field(kPashr, 11, t)), NmeaReject::kBadNumber, 11});
  }
  EXPECT_GT(cases.size(), 500u);
  // Long values (10 fraction digits) would otherwise trip the 82-character limit first.
  NmeaParseOptions nolimit;
  nolimit.max_sentence_length = 0;
  expect_cases(cases, nolimit);
}

TEST(NmeaParse, RangesTable) {
  const std::vector<Case> cases = {
      {"lat_90_ok", framed(with_field(kGga, 2, "9000.000")), NmeaReject::kNone, 0},
      {"lat_above_90", framed(with_field(kGga, 2, "9000.001")), NmeaReject::kOutOfRange, 2},
      {"lat_91", framed(with_field(kGga, 2, "9100.000")), NmeaReject::kOutOfRange, 2},
      {"lat_minutes_60", framed(with_field(kGga, 2, "4860.000")), NmeaReject::kOutOfRange, 2},
      {"lat_minutes_99", framed(with_field(kGga, 2, "4899.000")), NmeaReject::kOutOfRange, 2},
      {"lat_minutes_59_999", framed(with_field(kGga, 2, "4859.999")), NmeaReject::kNone, 0},
      {"lat_5_digits", framed(with_field(kGga, 2, "04807.038")), NmeaReject::kBadNumber, 2},
      {"lat_2_digits", framed(with_field(kGga, 2, "48")), NmeaReject::kBadNumber, 2},
      {"lat_3_digits", framed(with_field(kGga, 2, "807.038")), NmeaReject::kNone, 0},
      {"lon_180_ok", framed(with_field(kGga, 4, "18000.000")), NmeaReject::kNone, 0},
      {"lon_above_180", framed(with_field(kGga, 4, "18000.010")), NmeaReject::kOutOfRange, 4},
      {"lon_minutes_60", framed(with_field(kGga, 4, "01160.000")), NmeaReject::kOutOfRange, 4},
      {"lon_6_digits", framed(with_field(kGga, 4, "001131.000")), NmeaReject::kBadNumber, 4},
      {"hemisphere_X", framed(with_field(kGga, 3, "X")), NmeaReject::kBadIndicator, 3},
      {"hemisphere_E_for_lat", framed(with_field(kGga, 3, "E")), NmeaReject::kBadIndicator, 3},
      {"hemisphere_N_for_lon", framed(with_field(kGga, 5, "N")), NmeaReject::kBadIndicator, 5},
      {"hemisphere_lowercase", framed(with_field(kGga, 3, "n")), NmeaReject::kBadIndicator, 3},
      {"hemisphere_two_chars", framed(with_field(kGga, 3, "NN")), NmeaReject::kBadIndicator, 3},
      {"quality_9_ok", framed(with_field(kGga, 6, "9")), NmeaReject::kNone, 0},
      {"quality_10", framed(with_field(kGga, 6, "10")), NmeaReject::kOutOfRange, 6},
      {"quality_negative", framed(with_field(kGga, 6, "-1")), NmeaReject::kOutOfRange, 6},
      {"sats_100", framed(with_field(kGga, 7, "100")), NmeaReject::kOutOfRange, 7},
      {"sats_huge", framed(with_field(with_field(with_field(kGga, 7, "99999999999999999999"), 9, "5"), 11, "4")),
       NmeaReject::kOutOfRange, 7},
      {"hdop_negative", framed(with_field(kGga, 8, "-0.9")), NmeaReject::kOutOfRange, 8},
      {"hdop_101", framed(with_field(kGga, 8, "101")), NmeaReject::kOutOfRange, 8},
      {"alt_1e6", framed(with_field(kGga, 9, "1000000")), NmeaReject::kOutOfRange, 9},
      {"alt_unit_F", framed(with_field(kGga, 10, "F")), NmeaReject::kBadIndicator, 10},
      {"sep_300", framed(with_field(kGga, 11, "300")), NmeaReject::kOutOfRange, 11},
      {"dgps_age_negative", framed(with_field(kGga, 13, "-1")), NmeaReject::kOutOfRange, 13},
      {"station_1024", framed(with_field(kGga, 14, "1024")), NmeaReject::kOutOfRange, 14},
      {"station_1023", framed(with_field(kGga, 14, "1023")), NmeaReject::kNone, 0},
      {"time_leap_second", framed(with_field(kGga, 1, "235960")), NmeaReject::kBadTime, 1},
      {"time_235959_99", framed(with_field(kGga, 1, "235959.99")), NmeaReject::kNone, 0},
      {"rmc_status_X", framed(with_field(kRmc, 2, "X")), NmeaReject::kBadIndicator, 2},
      {"rmc_sog_negative", framed(with_field(kRmc, 7, "-1.0")), NmeaReject::kOutOfRange, 7},
      {"rmc_sog_150kn", framed(with_field(kRmc, 7, "150.0")), NmeaReject::kOutOfRange, 7},
      {"rmc_sog_99kn", framed(with_field(kRmc, 7, "99.0")), NmeaReject::kNone, 0},
      {"rmc_cog_360", framed(with_field(kRmc, 8, "360.0")), NmeaReject::kOutOfRange, 8},
      {"rmc_cog_359_99", framed(with_field(kRmc, 8, "359.99")), NmeaReject::kNone, 0},
      {"rmc_cog_negative", framed(with_field(kRmc, 8, "-0.1")), NmeaReject::kOutOfRange, 8},
      {"rmc_date_feb29_2023", framed(with_field(kRmc, 9, "290223")), NmeaReject::kBadDate, 9},
      {"rmc_date_feb29_2024", framed(with_field(kRmc, 9, "290224")), NmeaReject::kNone, 0},
      {"rmc_date_month13", framed(with_field(kRmc, 9, "011394")), NmeaReject::kBadDate, 9},
      {"rmc_date_day0", framed(with_field(kRmc, 9, "000394")), NmeaReject::kBadDate, 9},
      {"rmc_date_short", framed(with_field(kRmc, 9, "23039")), NmeaReject::kBadDate, 9},
      {"rmc_date_letters", framed(with_field(kRmc, 9, "23O394")), NmeaReject::kBadDate, 9},
      {"rmc_variation_181", framed(with_field(kRmc, 10, "181")), NmeaReject::kOutOfRange, 10},
      {"rmc_variation_dir_N", framed(with_field(kRmc, 11, "N")), NmeaReject::kBadIndicator, 11},
      {"rmc_mode_X", framed(with_field(kRmc, 12, "X")), NmeaReject::kBadIndicator, 12},
      {"rmc_mode_two_chars", framed(with_field(kRmc, 12, "AA")), NmeaReject::kBadIndicator, 12},
      {"vtg_unit_wrong", framed(with_field(kVtg, 2, "M")), NmeaReject::kBadIndicator, 2},
      {"vtg_kmh_unit", framed(with_field(kVtg, 8, "N")), NmeaReject::kBadIndicator, 8},
      {"vtg_cog_400", framed(with_field(kVtg, 1, "400")), NmeaReject::kOutOfRange, 1},
      {"gst_sigma_negative", framed(with_field(kGst, 6, "-0.02")), NmeaReject::kOutOfRange, 6},
      {"gst_orientation_360", framed(with_field(kGst, 5, "360")), NmeaReject::kOutOfRange, 5},
      {"zda_month_13", framed(with_field(kZda, 3, "13")), NmeaReject::kBadDate, 3},
      {"zda_month_0", framed(with_field(kZda, 3, "00")), NmeaReject::kBadDate, 3},
      {"zda_day_32", framed(with_field(kZda, 2, "32")), NmeaReject::kBadDate, 2},
      {"zda_feb30", framed(with_field(with_field(kZda, 2, "30"), 3, "02")), NmeaReject::kBadDate, 2},
      {"zda_feb29_2000", framed(with_field(with_field(with_field(kZda, 2, "29"), 3, "02"), 4, "2000")),
       NmeaReject::kNone, 0},
      {"zda_feb29_2100_is_not", framed(with_field(with_field(with_field(kZda, 2, "29"), 3, "02"), 4, "2100")),
       NmeaReject::kBadDate, 2},
      {"zda_year_2digit", framed(with_field(kZda, 4, "02")), NmeaReject::kBadDate, 4},
      {"zda_year_1970", framed(with_field(kZda, 4, "1970")), NmeaReject::kBadDate, 4},
      {"zda_year_2261_ok", framed(with_field(kZda, 4, "2261")), NmeaReject::kNone, 0},
      {"zda_year_2262", framed(with_field(kZda, 4, "2262")), NmeaReject::kBadDate, 4},  // beyond TimeNs
      {"zda_year_9929", framed(with_field(kZda, 4, "9929")), NmeaReject::kBadDate, 4},
      {"zda_day_nan", framed(with_field(kZda, 2, "nan")), NmeaReject::kBadDate, 2},
      {"zda_zone_14", framed(with_field(kZda, 5, "14")), NmeaReject::kOutOfRange, 5},
      {"zda_zone_minutes_60", framed(with_field(kZda, 6, "60")), NmeaReject::kOutOfRange, 6},
      {"hdt_360", framed("HEHDT,360.00,T"), NmeaReject::kOutOfRange, 1},
      {"hdt_359_99", framed("HEHDT,359.99,T"), NmeaReject::kNone, 0},
      {"hdt_0", framed("HEHDT,0.00,T"), NmeaReject::kNone, 0},
      {"hdt_negative", framed("HEHDT,-1.0,T"), NmeaReject::kOutOfRange, 1},
      {"hdt_720", framed("HEHDT,720,T"), NmeaReject::kOutOfRange, 1},
      {"hdt_magnetic_flag", framed("HEHDT,10.0,M"), NmeaReject::kBadIndicator, 2},
      {"ths_mode_X", framed("HETHS,10.0,X"), NmeaReject::kBadIndicator, 2},
      {"ths_mode_lowercase", framed("HETHS,10.0,a"), NmeaReject::kBadIndicator, 2},
      {"rot_3599dpm_ok", framed("HEROT,-3599.0,A"), NmeaReject::kNone, 0},
      {"rot_above_60dps", framed("HEROT,3601.0,A"), NmeaReject::kOutOfRange, 1},
      {"rot_status_X", framed("HEROT,1.0,X"), NmeaReject::kBadIndicator, 2},
      {"vbw_speed_150kn", framed(with_field(kVbw, 1, "150")), NmeaReject::kOutOfRange, 1},
      // The limit itself (100 kn) is accepted: knots -> m/s rounding must not put it outside.
      {"vbw_speed_100kn_ok", framed(with_field(kVbw, 1, "100.000")), NmeaReject::kNone, 0},
      {"vbw_speed_100_001kn", framed(with_field(kVbw, 1, "100.001")), NmeaReject::kOutOfRange, 1},
      {"vtg_speed_100kn_ok", framed(with_field(kVtg, 5, "100.000")), NmeaReject::kNone, 0},
      {"vbw_status_X", framed(with_field(kVbw, 6, "X")), NmeaReject::kBadIndicator, 6},
      {"vhw_unit", framed(with_field(kVhw, 6, "K")), NmeaReject::kBadIndicator, 6},
      {"pashr_roll_181", framed(with_field(kPashr, 4, "181.0")), NmeaReject::kOutOfRange, 4},
      {"pashr_pitch_91", framed(with_field(kPashr, 5, "+91.0")), NmeaReject::kOutOfRange, 5},
      {"pashr_sigma_negative", framed(with_field(kPashr, 7, "-0.1")), NmeaReject::kOutOfRange, 7},
      {"pashr_heading_360", framed(with_field(kPashr, 2, "360.00")), NmeaReject::kOutOfRange, 2},
      {"pashr_flag", framed(with_field(kPashr, 3, "M")), NmeaReject::kBadIndicator, 3},
      {"pashr_heave_1000", framed(with_field(kPashr, 6, "+1000")), NmeaReject::kOutOfRange, 6},
  };
  expect_cases(cases);
}

TEST(NmeaParse, FaaModeDominatesStatus) {
  struct M {
    const char* status;
    const char* mode;
    bool valid;
  };
  for (const M m : {M{"A", "A", true}, M{"A", "D", true}, M{"V", "A", true}, M{"A", "N", false},
                    M{"A", "E", false}, M{"V", "E", false}, M{"A", "M", false}, M{"A", "S", false},
                    M{"V", "R", true}, M{"V", "F", true}, M{"V", "P", true}, M{"A", "", true}, M{"V", "", false}}) {
    SCOPED_TRACE(std::string(m.status) + "/" + m.mode);
    const auto r = parse_nmea(framed(with_field(with_field(kRmc, 2, m.status), 12, m.mode)));
    ASSERT_TRUE(r.ok()) << to_string(r.reason());
    EXPECT_EQ(std::get<ParsedRmc>(r->data).valid, m.valid);
  }
  const auto v = parse_nmea(framed(with_field(kVtg, 9, "N")));
  ASSERT_TRUE(v.ok());
  EXPECT_FALSE(std::get<ParsedVtg>(v->data).valid);
  EXPECT_TRUE(std::get<ParsedVtg>(v->data).sog_mps.has_value());  // the value is kept, flagged invalid
  // RMC 4.1 navigational status.
  const auto n = parse_nmea(framed(kRmc + ",S"));
  ASSERT_TRUE(n.ok());
  EXPECT_EQ(*std::get<ParsedRmc>(n->data).nav_status, 'S');
  EXPECT_EQ(parse_nmea(framed(kRmc + ",X")).reason(), NmeaReject::kBadIndicator);
}

TEST(NmeaParse, TagBlocks) {
  auto tag = [](const std::string& body) { return "\\" + body + "*" + hex2(nmea_xor(body)) + "\\"; };
  const std::string hdt = framed(kHdt);
  {
    const auto r = parse_nmea(tag("c:1767225600123,s:GY0001,n:42") + hdt);
    ASSERT_TRUE(r.ok()) << to_string(r.reason());
    EXPECT_EQ(*r->tag_unix_time_ns, 1767225600123LL * 1'000'000);  // 13 digits: milliseconds
    EXPECT_EQ(r->tag_source, "GY0001");
    NmeaSentence s;
    ASSERT_EQ(tokenize_nmea(tag("c:1767225600123,s:GY0001,n:42") + hdt, {}, &s).reason, NmeaReject::kNone);
    EXPECT_EQ(*s.tag.line_count, 42);
  }
  {
    const auto r = parse_nmea(tag("c:1767225600") + hdt);  // 10 digits: seconds
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(*r->tag_unix_time_ns, 1767225600LL * kNsPerSecond);
    NmeaParseOptions ms;
    ms.tag_time_unit = TagTimeUnit::kMilliseconds;
    EXPECT_EQ(*parse_nmea(tag("c:1767225600") + hdt, ms)->tag_unix_time_ns, 1767225600LL * 1'000'000);
    const auto f = parse_nmea(tag("c:1767225600.25") + hdt);
    ASSERT_TRUE(f.ok());
    EXPECT_EQ(*f->tag_unix_time_ns, 1767225600LL * kNsPerSecond + 250'000'000);
  }
  const std::vector<Case> cases = {
      {"tag_ok_unknown_key", tag("r:123,x:abc") + hdt, NmeaReject::kNone, 0},
      {"tag_wrong_checksum", "\\c:1767225600*00\\" + hdt, NmeaReject::kTagBlockChecksum, 0},
      {"tag_no_checksum", "\\c:1767225600\\" + hdt, NmeaReject::kTagBlockChecksum, 0},
      {"tag_not_closed", "\\c:1767225600*12" + hdt, NmeaReject::kBadTagBlock, 0},
      {"tag_bad_key", tag("cc:1") + hdt, NmeaReject::kBadTagBlock, 0},
      {"tag_uppercase_key", tag("C:1") + hdt, NmeaReject::kBadTagBlock, 0},
      {"tag_bad_time", tag("c:17672x5600") + hdt, NmeaReject::kBadTagBlock, 0},
      {"tag_negative_time", tag("c:-1") + hdt, NmeaReject::kBadTagBlock, 0},
      {"tag_time_overflow", tag("c:999999999999999") + hdt, NmeaReject::kBadTagBlock, 0},
      {"tag_time_beyond_2262", tag("c:9223372036000") + hdt, NmeaReject::kBadTagBlock, 0},
      {"tag_time_seconds_beyond_2262", tag("c:9223372036") + hdt, NmeaReject::kBadTagBlock, 0},
      {"tag_empty", tag("") + hdt, NmeaReject::kBadTagBlock, 0},
      {"tag_empty_param", tag("c:1,,s:x") + hdt, NmeaReject::kBadTagBlock, 0},
      {"tag_bad_count", tag("n:1.5") + hdt, NmeaReject::kBadTagBlock, 0},
      {"tag_without_sentence", tag("c:1767225600"), NmeaReject::kNoStartDelimiter, 0},
      {"tag_then_bad_sentence", tag("c:1767225600") + "$GPHDT,123.456,T*33", NmeaReject::kChecksumMismatch, 0},
  };
  expect_cases(cases);
  NmeaParseOptions lenient;
  lenient.checksum = ChecksumPolicy::kOptional;
  EXPECT_TRUE(parse_nmea("\\c:1767225600\\" + hdt, lenient).ok());
  // Consecutive TAG blocks are merged (a 61162-450 source / line count block before a logger's time block).
  const auto m = parse_nmea(tag("s:HE0001,n:3") + tag("c:1767225600000") + hdt);
  ASSERT_TRUE(m.ok()) << to_string(m.reason());
  EXPECT_EQ(m->tag_source, "HE0001");
  EXPECT_EQ(*m->tag_unix_time_ns, 1767225600LL * kNsPerSecond);
  const std::string five = tag("n:1") + tag("n:2") + tag("n:3") + tag("n:4") + tag("n:5") + hdt;
  EXPECT_EQ(parse_nmea(five).reason(), NmeaReject::kBadTagBlock);
  EXPECT_EQ(parse_nmea(tag("n:1") + tag("n:2") + tag("n:3") + tag("n:4") + hdt).reason(), NmeaReject::kNone);
}

TEST(NmeaParse, NumberHelpers) {
  double v = 0.0;
  EXPECT_EQ(parse_nmea_decimal("123.456", &v), NmeaReject::kNone);
  EXPECT_EQ(v, 123.456);
  EXPECT_EQ(parse_nmea_decimal("+0.5", &v), NmeaReject::kNone);
  EXPECT_EQ(v, 0.5);
  EXPECT_EQ(parse_nmea_decimal("-.5", &v), NmeaReject::kNone);
  EXPECT_EQ(v, -0.5);
  EXPECT_EQ(parse_nmea_decimal("5.", &v), NmeaReject::kNone);
  EXPECT_EQ(v, 5.0);
  EXPECT_EQ(parse_nmea_decimal("007", &v), NmeaReject::kNone);
  EXPECT_EQ(v, 7.0);
  EXPECT_EQ(parse_nmea_decimal("", &v), NmeaReject::kMissingField);
  EXPECT_EQ(parse_nmea_decimal("1" + std::string(400, '0'), &v), NmeaReject::kNonFinite);
  std::int64_t i = 0;
  EXPECT_EQ(parse_nmea_integer("-13", &i), NmeaReject::kNone);
  EXPECT_EQ(i, -13);
  EXPECT_EQ(parse_nmea_integer("+7", &i), NmeaReject::kNone);
  EXPECT_EQ(i, 7);
  EXPECT_EQ(parse_nmea_integer("9223372036854775808", &i), NmeaReject::kOutOfRange);
  TimeNs t = 0;
  EXPECT_EQ(parse_nmea_time_of_day("000000.000000001", &t), NmeaReject::kNone);
  EXPECT_EQ(t, 1);
  EXPECT_EQ(parse_nmea_time_of_day("235959.999999999", &t), NmeaReject::kNone);
  EXPECT_EQ(t, 86400 * kNsPerSecond - 1);
  EXPECT_EQ(parse_nmea_time_of_day("120000.5", &t), NmeaReject::kNone);
  EXPECT_EQ(t, 12 * 3600 * kNsPerSecond + 500'000'000);
  for (NmeaReject r = NmeaReject::kNone; r != NmeaReject::kCount; r = static_cast<NmeaReject>(static_cast<int>(r) + 1)) {
    EXPECT_STRNE(to_string(r), "unknown");
  }
}

TEST(NmeaParse, ValueOnFailedResultThrows) {
  const auto r = parse_nmea("garbage");
  ASSERT_FALSE(r.ok());
  EXPECT_THROW((void)r.value(), std::logic_error);
}

// ------------------------------------------------------------------------------------------------------------
// Round trip: io/nmea_emit -> parse gives the same values (to the emitted resolution).

TEST(NmeaParse, RoundTripEmitThenParse) {
  std::mt19937_64 rng(20260101);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u01(rng); };
  const TimeNs t0 = 1767225600LL * kNsPerSecond;  // 2026-01-01T00:00:00Z
  for (int k = 0; k < 2000; ++k) {
    SCOPED_TRACE(k);
    const TimeNs t = t0 + static_cast<TimeNs>(uni(0.0, 3.0 * 86400.0) * 1e9);
    // The emitter rounds the time to 10 ms (the carry may move the date).
    const TimeNs t_r = round_div(t, 10'000'000) * 10'000'000;
    const TimeNs tod_r = floor_mod(t_r, kNsPerDay);
    const UtcDateTime utc = utc_from_time(t_r);

    GgaData g;
    g.t_ns = t;
    g.lat_rad = uni(-90.0, 90.0) * kDeg;
    g.lon_rad = uni(-180.0, 180.0) * kDeg;
    g.quality = static_cast<int>(uni(1.0, 5.99));
    g.num_satellites = static_cast<int>(uni(0.0, 99.99));
    g.hdop = uni(0.0, 20.0);
    g.altitude_msl_m = uni(-100.0, 9000.0);
    g.geoid_separation_m = uni(-105.0, 85.0);
    if (k % 3 == 0) {
      g.dgps_age_s = uni(0.0, 99.0);
      g.dgps_station_id = static_cast<int>(uni(0.0, 1023.99));
    }
    std::string gga_line;
    try {
      gga_line = emit_gga("GN", g);
    } catch (const NmeaError&) {
      // NOTE: the emitter refuses a GGA with DGPS fields that would exceed 82 characters; emit it without them.
      g.dgps_age_s.reset();
      g.dgps_station_id.reset();
      gga_line = emit_gga("GN", g);
    }
    const auto pg = parse_nmea(gga_line);
    ASSERT_TRUE(pg.ok()) << gga_line << " " << to_string(pg.reason());
    const auto& gg = std::get<ParsedGga>(pg->data);
    EXPECT_EQ(gg.time_of_day_ns, tod_r);
    // 5 decimals of arc minutes: half a unit is 0.5e-5 / 60 deg.
    EXPECT_NEAR(gg.lat_rad, g.lat_rad, 0.5e-5 / 60.0 * kDeg * 1.0001);
    EXPECT_NEAR(gg.lon_rad, g.lon_rad, 0.5e-5 / 60.0 * kDeg * 1.0001);
    EXPECT_EQ(gg.quality, g.quality);
    EXPECT_EQ(*gg.num_satellites, g.num_satellites);
    EXPECT_NEAR(*gg.hdop, g.hdop, 0.05 + 1e-9);                   // 1 decimal
    // 3 decimals, fewer when the DGPS fields need the room: half a unit of the last digit written.
    NmeaSentence tok;
    ASSERT_EQ(tokenize_nmea(gga_line, {}, &tok).reason, NmeaReject::kNone);
    const std::string_view alt_text = tok.field(9);
    const int alt_decimals = static_cast<int>(alt_text.size() - alt_text.find('.') - 1);
    EXPECT_GE(alt_decimals, 1);
    const double half_unit = 0.5 * std::pow(10.0, -alt_decimals) + 1e-9;
    EXPECT_NEAR(*gg.altitude_msl_m, g.altitude_msl_m, half_unit);
    EXPECT_NEAR(*gg.height_ellipsoid_m(), g.altitude_msl_m + g.geoid_separation_m, 2.0 * half_unit);
    if (g.dgps_station_id) {
      EXPECT_NEAR(*gg.dgps_age_s, *g.dgps_age_s, 0.05 + 1e-9);
      EXPECT_EQ(*gg.dgps_station_id, *g.dgps_station_id);
    }

    RmcData r;
    r.t_ns = t;
    r.lat_rad = g.lat_rad;
    r.lon_rad = g.lon_rad;
    r.sog_mps = uni(0.0, 40.0);
    r.cog_rad = uni(0.0, 359.99) * kDeg;
    if (k % 2 == 0) r.magnetic_variation_rad = uni(-30.0, 30.0) * kDeg;
    r.mode = k % 4 == 0 ? FaaMode::kDifferential : (k % 4 == 1 ? FaaMode::kEstimated : FaaMode::kAutonomous);
    const auto pr = parse_nmea(emit_rmc("GN", r));
    ASSERT_TRUE(pr.ok()) << emit_rmc("GN", r) << " " << to_string(pr.reason());
    const auto& rr = std::get<ParsedRmc>(pr->data);
    EXPECT_EQ(rr.time_of_day_ns, tod_r);
    EXPECT_EQ(*rr.date, (NmeaDate{static_cast<int>(utc.year), utc.month, utc.day}));
    EXPECT_NEAR(*rr.sog_mps, *r.sog_mps, 5e-4 * kKn + 1e-12);  // 3 decimals of knots
    EXPECT_NEAR(rot::wrap_pi(*rr.cog_rad - *r.cog_rad), 0.0, 0.005 * kDeg + 1e-12);
    EXPECT_EQ(*rr.mode, static_cast<char>(r.mode));
    EXPECT_EQ(rr.valid, r.mode != FaaMode::kEstimated);
    EXPECT_NEAR(rr.lat_rad, r.lat_rad, 0.5e-5 / 60.0 * kDeg * 1.0001);
    if (r.magnetic_variation_rad) {
      EXPECT_NEAR(*rr.magnetic_variation_rad, *r.magnetic_variation_rad, 0.05 * kDeg + 1e-12);
    }

    VtgData v;
    v.cog_true_rad = r.cog_rad;
    v.cog_magnetic_rad = uni(0.0, 359.0) * kDeg;
    v.sog_mps = r.sog_mps;
    v.mode = r.mode;
    const auto pv = parse_nmea(emit_vtg("GN", v));
    ASSERT_TRUE(pv.ok());
    EXPECT_NEAR(*std::get<ParsedVtg>(pv->data).sog_mps, *v.sog_mps, 5e-4 * kKn + 1e-12);
    EXPECT_NEAR(rot::wrap_pi(*std::get<ParsedVtg>(pv->data).cog_magnetic_rad - *v.cog_magnetic_rad), 0.0,
                0.005 * kDeg + 1e-12);

    GstData s;
    s.t_ns = t;
    s.sigma_lat_m = uni(0.0, 50.0);
    s.sigma_lon_m = uni(0.0, 50.0);
    s.sigma_alt_m = uni(0.0, 50.0);
    s.rms_m = uni(0.0, 5.0);
    const auto ps = parse_nmea(emit_gst("GN", s));
    ASSERT_TRUE(ps.ok());
    const auto& ss = std::get<ParsedGst>(ps->data);
    EXPECT_EQ(ss.time_of_day_ns, tod_r);
    EXPECT_NEAR(*ss.sigma_lat_m, *s.sigma_lat_m, 5e-4 + 1e-12);
    EXPECT_NEAR(*ss.sigma_alt_m, *s.sigma_alt_m, 5e-4 + 1e-12);
    EXPECT_FALSE(ss.sigma_major_m);

    const auto pz = parse_nmea(emit_zda("GN", t));
    ASSERT_TRUE(pz.ok());
    EXPECT_EQ(std::get<ParsedZda>(pz->data).time_of_day_ns, tod_r);
    EXPECT_EQ(std::get<ParsedZda>(pz->data).date, (NmeaDate{static_cast<int>(utc.year), utc.month, utc.day}));

    const double hdg = uni(0.0, 2.0 * 3.141592653589793);
    const auto ph = parse_nmea(emit_hdt("HE", hdg));
    ASSERT_TRUE(ph.ok());
    EXPECT_NEAR(rot::wrap_pi(*std::get<ParsedHdt>(ph->data).heading_rad - hdg), 0.0, 0.005 * kDeg + 1e-12);
    const auto pt = parse_nmea(emit_ths("HE", hdg, k % 2 ? ThsMode::kEstimated : ThsMode::kAutonomous));
    ASSERT_TRUE(pt.ok());
    EXPECT_EQ(std::get<ParsedThs>(pt->data).mode, k % 2 ? 'E' : 'A');
    EXPECT_EQ(parse_nmea(emit_ths("HE", std::nullopt, ThsMode::kInvalid)).ok(), true);

    VbwData w;
    w.water_longitudinal_mps = uni(-5.0, 20.0);
    w.water_transverse_mps = uni(-2.0, 2.0);
    w.water_valid = k % 2 == 0;
    w.ground_longitudinal_mps = uni(-5.0, 20.0);
    w.ground_transverse_mps = uni(-2.0, 2.0);
    w.ground_valid = k % 3 != 0;
    const auto pw = parse_nmea(emit_vbw("VD", w));
    ASSERT_TRUE(pw.ok());
    const auto& ww = std::get<ParsedVbw>(pw->data);
    EXPECT_NEAR(*ww.water_longitudinal_mps, *w.water_longitudinal_mps, 0.005 * kKn + 1e-12);  // 2 decimals
    EXPECT_NEAR(*ww.ground_transverse_mps, *w.ground_transverse_mps, 0.005 * kKn + 1e-12);
    EXPECT_EQ(ww.water_valid, w.water_valid);
    EXPECT_EQ(ww.ground_valid, w.ground_valid);

    // ROT and PASHR through the generic builder.
    const double rot_dpm = uni(-300.0, 300.0);
    const auto pro = parse_nmea(NmeaSentenceBuilder("TI", "ROT").fixed(rot_dpm, 1).character('A').finish());
    ASSERT_TRUE(pro.ok());
    EXPECT_NEAR(*std::get<ParsedRot>(pro->data).rate_radps, rot_dpm * kDeg / 60.0, 0.05 * kDeg / 60.0 + 1e-12);
    const double roll = uni(-30.0, 30.0);
    const double pitch = uni(-10.0, 10.0);
    const std::string pashr = NmeaSentenceBuilder("PASHR")
                                  .utc_time_of_day(t, 3)
                                  .angle_0_360(hdg / kDeg, 2)
                                  .character('T')
                                  .fixed(roll, 2)
                                  .fixed(pitch, 2)
                                  .fixed(uni(-3.0, 3.0), 2)
                                  .fixed(0.02, 3)
                                  .fixed(0.02, 3)
                                  .fixed(0.05, 3)
                                  .integer(1)
                                  .integer(1)
                                  .finish();
    const auto pp = parse_nmea(pashr);
    ASSERT_TRUE(pp.ok()) << pashr;
    EXPECT_NEAR(std::get<ParsedPashr>(pp->data).roll_rad, roll * kDeg, 0.005 * kDeg + 1e-12);
    EXPECT_NEAR(std::get<ParsedPashr>(pp->data).pitch_rad, pitch * kDeg, 0.005 * kDeg + 1e-12);
  }
}

}  // namespace
}  // namespace shipnav::io
