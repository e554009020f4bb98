// Tests of the YAML configuration: defaults (the paper's values), unit conversions, broadcast, every
// validation error, the to_yaml round trip, --set overrides, the example configs, and a walk over the whole
// schema table (wrong type and out-of-range value for every key).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "io/config_schema.hpp"
#include "io/config_text.hpp"
#include "nav/rotation.hpp"
#include "nav/simulator.hpp"

namespace shipnav::io {
namespace {

using rot::kDegToRad;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kSourceDir = SHIPNAV_SOURCE_DIR;

// ---- helpers ----------------------------------------------------------------------------------------------------

/// Issues of loading `yaml` (with overrides); empty when it loads.
std::vector<ConfigIssue> issues_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    load_config_string(yaml, "test.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.issues();
  }
  return {};
}

std::string dump(const std::vector<ConfigIssue>& issues) {
  std::string out;
  for (const auto& i : issues) out += "  " + i.to_string() + "\n";
  return out;
}

bool has_issue(const std::vector<ConfigIssue>& issues, const std::string& path, const std::string& text) {
  for (const auto& i : issues) {
    if (i.path == path && i.message.find(text) != std::string::npos) return true;
  }
  return false;
}

/// Bit-exact double equality (also distinguishes nothing NaN-related: configs hold no NaN).
#define EXPECT_SAME(a, b) EXPECT_EQ((a), (b)) << #a

void expect_vec_same(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (Eigen::Index i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << what << "[" << i << "]";
}

void expect_outages_same(const std::vector<OutageWindow>& a, const std::vector<OutageWindow>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].start_s, b[i].start_s) << what;
    EXPECT_EQ(a[i].end_s, b[i].end_s) << what;
  }
}

void expect_errors_same(const ImuErrorModel& a, const ImuErrorModel& b) {
  expect_vec_same(a.gyro_bias_radps, b.gyro_bias_radps, "gyro_bias_radps");
  expect_vec_same(a.accel_bias_mps2, b.accel_bias_mps2, "accel_bias_mps2");
  expect_vec_same(a.gyro_arw_radps_rthz, b.gyro_arw_radps_rthz, "gyro_arw");
  expect_vec_same(a.accel_vrw_mps2_rthz, b.accel_vrw_mps2_rthz, "accel_vrw");
  expect_vec_same(a.gyro_bias_rw_radps_rts, b.gyro_bias_rw_radps_rts, "gyro_bias_rw");
  expect_vec_same(a.accel_bias_rw_mps2_rts, b.accel_bias_rw_mps2_rts, "accel_bias_rw");
  expect_vec_same(a.gyro_bias_instability_radps, b.gyro_bias_instability_radps, "gyro_bi");
  expect_vec_same(a.accel_bias_instability_mps2, b.accel_bias_instability_mps2, "accel_bi");
  EXPECT_SAME(a.bias_correlation_time_s, b.bias_correlation_time_s);
  EXPECT_SAME(a.gyro_quantization_rad, b.gyro_quantization_rad);
  EXPECT_SAME(a.accel_quantization_mps, b.accel_quantization_mps);
}

void expect_imu_same(const ImuSimConfig& a, const ImuSimConfig& b) {
  EXPECT_SAME(a.rate_hz, b.rate_hz);
  EXPECT_SAME(a.kind, b.kind);
  EXPECT_SAME(a.increment_substeps, b.increment_substeps);
  expect_errors_same(a.errors, b.errors);
}

void expect_gnss_same(const GnssSimConfig& a, const GnssSimConfig& b) {
  EXPECT_SAME(a.rate_hz, b.rate_hz);
  EXPECT_SAME(a.mode, b.mode);
  EXPECT_SAME(a.sigma_horizontal_m, b.sigma_horizontal_m);
  EXPECT_SAME(a.sigma_vertical_m, b.sigma_vertical_m);
  EXPECT_SAME(a.sigma_velocity_mps, b.sigma_velocity_mps);
  expect_vec_same(a.lever_arm_b_m, b.lever_arm_b_m, "lever_arm_b_m");
  EXPECT_SAME(a.geoid_separation_m, b.geoid_separation_m);
  expect_outages_same(a.outages, b.outages, "gnss.outages");
  EXPECT_SAME(a.ppp_correlated_sigma_horizontal_m, b.ppp_correlated_sigma_horizontal_m);
  EXPECT_SAME(a.ppp_correlated_sigma_vertical_m, b.ppp_correlated_sigma_vertical_m);
  EXPECT_SAME(a.ppp_correlation_time_s, b.ppp_correlation_time_s);
  EXPECT_SAME(a.ppp_quality, b.ppp_quality);
  EXPECT_SAME(a.provide_velocity, b.provide_velocity);
  EXPECT_SAME(a.nominal_satellites, b.nominal_satellites);
}

void expect_heading_same(const HeadingSimConfig& a, const HeadingSimConfig& b) {
  EXPECT_SAME(a.rate_hz, b.rate_hz);
  EXPECT_SAME(a.sigma_rad, b.sigma_rad);
  EXPECT_SAME(a.quantization_rad, b.quantization_rad);
  EXPECT_SAME(a.latency_s, b.latency_s);
  EXPECT_SAME(a.sentence, b.sentence);
  expect_outages_same(a.outages, b.outages, "heading.outages");
}

void expect_speed_log_same(const SpeedLogSimConfig& a, const SpeedLogSimConfig& b) {
  EXPECT_SAME(a.enabled, b.enabled);
  EXPECT_SAME(a.rate_hz, b.rate_hz);
  EXPECT_SAME(a.sigma_mps, b.sigma_mps);
  EXPECT_SAME(a.ground_referenced, b.ground_referenced);
  expect_vec_same(a.current_ne_mps, b.current_ne_mps, "current_ne_mps");
  expect_outages_same(a.outages, b.outages, "speed_log.outages");
}

/// Every field of two configs, bit-exact.
/// Every key of the schema reads back the same (the sections added after the simulator's, e.g. filter, are
/// compared only this way; the typed comparisons below also catch struct fields the schema does not map).
void expect_schema_values_same(const Config& a, const Config& b) {
  for (const KeyInfo& k : config_schema()) {
    if (!k.list_path.empty()) continue;
    const Value va = k.get(a, 0);
    const Value vb = k.get(b, 0);
    EXPECT_TRUE(va == vb) << k.path << ": " << format_value(k, va) << " vs " << format_value(k, vb);
    if (k.type != KeyType::kRecordList || !(va == vb)) continue;
    const auto n = static_cast<std::size_t>(std::get<std::int64_t>(va));
    for (const KeyInfo& f : config_schema()) {
      if (f.list_path != k.path) continue;
      for (std::size_t i = 0; i < n; ++i) EXPECT_TRUE(f.get(a, i) == f.get(b, i)) << f.path << "[" << i << "]";
    }
  }
}

void expect_config_same(const Config& a, const Config& b) {
  expect_schema_values_same(a, b);
  EXPECT_SAME(a.schema_version, b.schema_version);
  expect_imu_same(a.imu, b.imu);
  expect_gnss_same(a.gnss, b.gnss);
  expect_heading_same(a.gyrocompass, b.gyrocompass);
  expect_speed_log_same(a.speed_log, b.speed_log);
  const SimulatorConfig& s = a.simulation;
  const SimulatorConfig& t = b.simulation;
  EXPECT_SAME(s.seed, t.seed);
  EXPECT_SAME(s.duration_s, t.duration_s);
  EXPECT_SAME(s.start_time_ns, t.start_time_ns);
  EXPECT_SAME(s.truth_rate_hz, t.truth_rate_hz);
  EXPECT_SAME(s.tg.earth_rate, t.tg.earth_rate);
  EXPECT_SAME(s.tg.transport_rate, t.tg.transport_rate);
  EXPECT_SAME(s.voyage.start.lat_rad, t.voyage.start.lat_rad);
  EXPECT_SAME(s.voyage.start.lon_rad, t.voyage.start.lon_rad);
  EXPECT_SAME(s.voyage.start.h_m, t.voyage.start.h_m);
  EXPECT_SAME(s.voyage.start_heading_rad, t.voyage.start_heading_rad);
  EXPECT_SAME(s.voyage.start_speed_mps, t.voyage.start_speed_mps);
  EXPECT_SAME(s.voyage.max_accel_mps2, t.voyage.max_accel_mps2);
  EXPECT_SAME(s.voyage.max_turn_rate_radps, t.voyage.max_turn_rate_radps);
  EXPECT_SAME(s.voyage.accel_ramp_s, t.voyage.accel_ramp_s);
  EXPECT_SAME(s.voyage.turn_ramp_s, t.voyage.turn_ramp_s);
  ASSERT_EQ(s.voyage.legs.size(), t.voyage.legs.size());
  for (std::size_t i = 0; i < s.voyage.legs.size(); ++i) {
    EXPECT_SAME(s.voyage.legs[i].duration_s, t.voyage.legs[i].duration_s);
    EXPECT_SAME(s.voyage.legs[i].speed_mps, t.voyage.legs[i].speed_mps);
    EXPECT_SAME(s.voyage.legs[i].heading_change_rad, t.voyage.legs[i].heading_change_rad);
  }
  EXPECT_SAME(s.sea.components, t.sea.components);
  EXPECT_SAME(s.sea.period_min_s, t.sea.period_min_s);
  EXPECT_SAME(s.sea.period_max_s, t.sea.period_max_s);
  EXPECT_SAME(s.sea.roll_amplitude_rad, t.sea.roll_amplitude_rad);
  EXPECT_SAME(s.sea.pitch_amplitude_rad, t.sea.pitch_amplitude_rad);
  EXPECT_SAME(s.sea.yaw_amplitude_rad, t.sea.yaw_amplitude_rad);
  EXPECT_SAME(s.sea.heave_amplitude_m, t.sea.heave_amplitude_m);
  EXPECT_SAME(s.hull.turn_heel_factor, t.hull.turn_heel_factor);
  EXPECT_SAME(s.hull.speed_trim_rad_per_mps2, t.hull.speed_trim_rad_per_mps2);
  expect_imu_same(s.imu, t.imu);
  expect_gnss_same(s.gnss, t.gnss);
  expect_heading_same(s.heading, t.heading);
  expect_speed_log_same(s.speed_log, t.speed_log);
}

/// The YAML text that sets one schema path (record fields as "<list>[].<field>") to `value`, in flow style;
/// record elements get their required siblings so that only the key under test can be wrong.
std::string yaml_setting(const std::string& path, const std::string& value) {
  const auto br = path.find("[].");
  if (br != std::string::npos) {
    const std::string list = path.substr(0, br);
    const std::string field = path.substr(br + 3);
    std::string element = "{" + field + ": " + value;
    for (const KeyInfo& k : config_schema()) {
      if (k.list_path == list && k.name() != field && k.required) element += ", " + k.name() + ": 1";
    }
    return yaml_setting(list, "[" + element + "}]");
  }
  std::string out = value;
  std::string rest = path;
  while (true) {
    const auto dot = rest.rfind('.');
    const std::string name = dot == std::string::npos ? rest : rest.substr(dot + 1);
    out = "{" + name + ": " + out + "}";
    if (dot == std::string::npos) break;
    rest = rest.substr(0, dot);
  }
  return out;
}

/// The path an issue about key `k` carries (record fields of element 0).
std::string shown_path(const KeyInfo& k) {
  std::string p = k.path;
  const auto br = p.find("[]");
  if (br != std::string::npos) p.replace(br, 2, "[0]");
  return p;
}

bool names_key(const std::vector<ConfigIssue>& issues, const std::string& shown) {
  for (const auto& i : issues) {
    if (i.path == shown || i.path.rfind(shown + "[", 0) == 0) return true;
  }
  return false;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- defaults -------------------------------------------------------------------------------------------------

TEST(ConfigDefaults, MatchThePaperAndTheProductDefaults) {
  const Config c = default_config();
  EXPECT_EQ(c.schema_version, 1);
  // Injected biases: paper Sim A (METHOD.md section 8), deg/s and m/s^2.
  const SimulatorConfig& s = c.simulation;
  const double gyro_bias_dps[3] = {-0.0913, 0.102, 0.003585};
  const double accel_bias[3] = {0.039, 0.016, -0.01033};
  // T1: Random Walk read as white-noise density (deg/sqrt(s), m/s/sqrt(s)); Bias Instability as GM sigma.
  const double gyro_rw[3] = {6.423e-3, 5.968e-3, 1.882e-4};
  const double accel_rw[3] = {2.063e-4, 2.958e-4, 3.013e-4};
  const double gyro_bi[3] = {5.334e-3, 4.922e-3, 2.191e-5};
  const double accel_bi[3] = {2.534e-5, 3.073e-5, 7.848e-5};
  for (int i = 0; i < 3; ++i) {
    // DOUBLE_EQ (4 ulps): the keys hold the values in deg/sqrt(h) or deg/h, i.e. x60 / x3600, whose
    // conversion back rounds differently from the deg/s literal by at most an ulp or two.
    EXPECT_DOUBLE_EQ(s.imu.errors.gyro_bias_radps[i], gyro_bias_dps[i] * kDegToRad);
    EXPECT_DOUBLE_EQ(s.imu.errors.accel_bias_mps2[i], accel_bias[i]);
    EXPECT_DOUBLE_EQ(c.imu.errors.gyro_arw_radps_rthz[i], gyro_rw[i] * kDegToRad);
    EXPECT_DOUBLE_EQ(c.imu.errors.accel_vrw_mps2_rthz[i], accel_rw[i]);
    EXPECT_DOUBLE_EQ(c.imu.errors.gyro_bias_instability_radps[i], gyro_bi[i] * kDegToRad);
    EXPECT_DOUBLE_EQ(c.imu.errors.accel_bias_instability_mps2[i], accel_bi[i]);
    EXPECT_EQ(c.imu.errors.gyro_bias_rw_radps_rts[i], 0.0);
    EXPECT_EQ(c.imu.errors.accel_bias_rw_mps2_rts[i], 0.0);
    // A sensor spec has no known turn-on bias.
    EXPECT_EQ(c.imu.errors.gyro_bias_radps[i], 0.0);
    EXPECT_EQ(c.imu.errors.accel_bias_mps2[i], 0.0);
  }
  EXPECT_EQ(c.imu.errors.bias_correlation_time_s, 300.0);
  EXPECT_EQ(c.imu.rate_hz, 100.0);
  EXPECT_EQ(c.imu.kind, ImuKind::kRate);
  EXPECT_EQ(c.gnss.mode, GnssMode::kRtk);
  EXPECT_EQ(c.gnss.rate_hz, 1.0);
  EXPECT_EQ(c.gnss.sigma_horizontal_m, 0.02);
  EXPECT_EQ(c.gnss.sigma_vertical_m, 0.05);
  EXPECT_EQ(c.gnss.lever_arm_b_m, Eigen::Vector3d(0.0, 0.0, -10.0));
  EXPECT_EQ(c.gyrocompass.rate_hz, 10.0);
  EXPECT_EQ(c.gyrocompass.sentence, HeadingSource::kGyrocompassHdt);
  EXPECT_EQ(c.gyrocompass.sigma_rad, 0.1 * kDegToRad);
  EXPECT_FALSE(c.speed_log.enabled);
  EXPECT_EQ(s.duration_s, 1800.0);
  EXPECT_EQ(s.start_time_ns, 1767225600LL * kNsPerSecond);  // 2026-01-01T00:00:00Z
  EXPECT_EQ(s.voyage.start.lat_rad, 35.6 * kDegToRad);
  EXPECT_EQ(s.voyage.start.lon_rad, 139.9 * kDegToRad);
  EXPECT_EQ(s.voyage.start_heading_rad, 0.0);
  // No legs given: the default voyage profile sized to the duration, with the limits it sizes.
  const VoyageProfile p = default_voyage_profile(1800.0);
  ASSERT_EQ(s.voyage.legs.size(), p.legs.size());
  for (std::size_t i = 0; i < p.legs.size(); ++i) {
    EXPECT_EQ(s.voyage.legs[i].duration_s, p.legs[i].duration_s);
    EXPECT_EQ(s.voyage.legs[i].speed_mps, p.legs[i].speed_mps);
    EXPECT_EQ(s.voyage.legs[i].heading_change_rad, p.legs[i].heading_change_rad);
  }
  EXPECT_EQ(s.voyage.max_accel_mps2, p.max_accel_mps2);
  // 1 deg/s exactly (VoyageProfile writes it with 12 digits).
  EXPECT_EQ(s.voyage.max_turn_rate_radps, kDegToRad);
  EXPECT_NEAR(s.voyage.max_turn_rate_radps, p.max_turn_rate_radps, 1e-13);
  EXPECT_EQ(s.voyage.accel_ramp_s, p.accel_ramp_s);
  EXPECT_EQ(s.voyage.turn_ramp_s, p.turn_ramp_s);
  // The simulator config is assembled from the sensor blocks.
  expect_gnss_same(s.gnss, c.gnss);
  expect_heading_same(s.heading, c.gyrocompass);
  expect_vec_same(s.imu.errors.gyro_arw_radps_rthz, c.imu.errors.gyro_arw_radps_rthz, "arw");
  EXPECT_EQ(validate(s), "");
  // An empty document is the defaults.
  expect_config_same(load_config_string(""), c);
  expect_config_same(load_config_string("imu:\ngnss: {}\n"), c);
}

TEST(ConfigDefaults, ShortVoyageWithoutLegsTakesTheWholeDefaultProfile) {
  // default_voyage_profile raises the limits for voyages shorter than ~1170 s so that the manoeuvres fit.
  const Config c = load_config_string("simulation: {duration_s: 300}");
  const VoyageProfile p = default_voyage_profile(300.0);
  EXPECT_EQ(c.simulation.voyage.max_accel_mps2, p.max_accel_mps2);
  EXPECT_EQ(c.simulation.voyage.accel_ramp_s, p.accel_ramp_s);
  EXPECT_EQ(c.simulation.voyage.legs.size(), p.legs.size());
  EXPECT_EQ(c.simulation.voyage.legs[0].duration_s, p.legs[0].duration_s);
  // An explicit limit is kept.
  const Config d = load_config_string("simulation: {duration_s: 3000, voyage: {max_accel_mps2: 0.08}}");
  EXPECT_EQ(d.simulation.voyage.max_accel_mps2, 0.08);
  // With explicit legs the plain VoyageProfile defaults apply to the limits.
  const Config e = load_config_string(
      "simulation: {duration_s: 300, voyage: {legs: [{duration_s: 300, speed_mps: 2}]}}");
  EXPECT_EQ(e.simulation.voyage.max_accel_mps2, VoyageProfile{}.max_accel_mps2);
  EXPECT_EQ(e.simulation.voyage.turn_ramp_s, VoyageProfile{}.turn_ramp_s);
  ASSERT_EQ(e.simulation.voyage.legs.size(), 1u);
  EXPECT_EQ(e.simulation.voyage.legs[0].heading_change_rad, 0.0);  // field default
}

// ---- conversions ---------------------------------------------------------------------------------------------

TEST(ConfigUnits, ConversionsAreExact) {
  const Config c = load_config_string(R"(
imu:
  rate_hz: 100
  noise:
    gyro_arw_dpsh: 0.6
    accel_vrw_mpsph: 0.6
    gyro_bias_instability_dph: 36
    accel_bias_instability_mps2: 1.0e-4
    gyro_bias_rw_dphpsh: 60
    accel_bias_rw_mps2psh: 0.06
    gyro_quantization_deg: 0.001
gyrocompass: {sigma_deg: 0.25, latency_ms: 50, quantization_deg: 0.1}
simulation:
  start: {lat_deg: -33.5, lon_deg: 151.25, heading_deg: 270}
  voyage: {max_turn_rate_dps: 2}
  sea_state: {roll_amplitude_deg: 5}
  injected_bias: {gyro_dps: [0.5, -0.25, 0.125]}
)");
  const ImuErrorModel& e = c.imu.errors;
  // deg -> rad: one multiplication by the constant.
  EXPECT_EQ(c.gyrocompass.sigma_rad, 0.25 * kDegToRad);
  EXPECT_EQ(c.gyrocompass.quantization_rad, 0.1 * kDegToRad);
  EXPECT_EQ(c.simulation.voyage.start.lat_rad, -33.5 * kDegToRad);
  EXPECT_EQ(c.simulation.voyage.start_heading_rad, 270.0 * kDegToRad);
  EXPECT_EQ(c.simulation.sea.roll_amplitude_rad, 5.0 * kDegToRad);
  EXPECT_EQ(e.gyro_quantization_rad, 0.001 * kDegToRad);
  // deg/s -> rad/s
  EXPECT_EQ(c.simulation.voyage.max_turn_rate_radps, 2.0 * kDegToRad);
  EXPECT_EQ(c.simulation.imu.errors.gyro_bias_radps, Eigen::Vector3d(0.5, -0.25, 0.125) * kDegToRad);
  // deg/h -> rad/s: 36 deg/h = 0.01 deg/s
  EXPECT_EQ(e.gyro_bias_instability_radps[0], 36.0 * kDegToRad / 3600.0);
  EXPECT_DOUBLE_EQ(e.gyro_bias_instability_radps[0], 0.01 * kDegToRad);
  // deg/sqrt(h) -> rad/sqrt(s): 0.6 deg/sqrt(h) = 0.01 deg/sqrt(s)
  EXPECT_EQ(e.gyro_arw_radps_rthz[1], 0.6 * kDegToRad / 60.0);
  EXPECT_DOUBLE_EQ(e.gyro_arw_radps_rthz[1], 0.01 * kDegToRad);
  // deg/h/sqrt(h) -> rad/s/sqrt(s): 60 deg/h/sqrt(h) = 1 deg/h/sqrt(s)
  EXPECT_DOUBLE_EQ(e.gyro_bias_rw_radps_rts[2], kDegToRad / 3600.0);
  // m/s/sqrt(h) -> m/s/sqrt(s), m/s^2/sqrt(h) -> m/s^2/sqrt(s): one correctly rounded division by 60.
  EXPECT_EQ(e.accel_vrw_mps2_rthz[0], 0.6 / 60.0);
  EXPECT_EQ(e.accel_bias_rw_mps2_rts[0], 0.06 / 60.0);
  EXPECT_EQ(e.accel_bias_instability_mps2[0], 1.0e-4);
  // ms -> s: one correctly rounded division, so 50 ms is the double nearest 0.05 s.
  EXPECT_EQ(c.gyrocompass.latency_s, 0.05);
}

TEST(ConfigUnits, PerSampleStdBecomesADensity) {
  // 0.1 deg/s per sample at 100 Hz -> 0.01 deg/sqrt(s) = 0.6 deg/sqrt(h); 0.02 m/s^2 at 400 Hz -> 0.001.
  const Config c = load_config_string(
      "imu: {rate_hz: 100, noise: {gyro_noise_std_dps: 0.1, accel_noise_std_mps2: [0.02, 0.04, 0.08]}}");
  EXPECT_DOUBLE_EQ(c.imu.errors.gyro_arw_radps_rthz[0], 0.01 * kDegToRad);
  EXPECT_DOUBLE_EQ(c.imu.errors.accel_vrw_mps2_rthz[2], 0.008);
  const Config d = load_config_string("imu: {rate_hz: 400, noise: {accel_noise_std_mps2: 0.02}}");
  EXPECT_DOUBLE_EQ(d.imu.errors.accel_vrw_mps2_rthz[1], 0.001);
  // The rate is the one configured, wherever the key appears in the document.
  const Config e = load_config_string("imu: {noise: {gyro_noise_std_dps: 0.2}, rate_hz: 400}");
  EXPECT_DOUBLE_EQ(e.imu.errors.gyro_arw_radps_rthz[0], 0.01 * kDegToRad);
  // The per-sample STD the simulator then draws is density * sqrt(rate) = the given STD.
  EXPECT_NEAR(e.imu.errors.gyro_arw_radps_rthz[0] * std::sqrt(400.0), 0.2 * kDegToRad, 1e-18);
}

TEST(ConfigUnits, ScalarBroadcastAndPerAxisLists) {
  const Config c = load_config_string(
      "imu: {noise: {gyro_arw_dpsh: 0.6, accel_bias_instability_mps2: [1.0e-5, 2.0e-5, 3.0e-5]}}\n"
      "simulation: {injected_bias: {accel_mps2: 0.01}}");
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(c.imu.errors.gyro_arw_radps_rthz[i], 0.6 * kDegToRad / 60.0);
    EXPECT_EQ(c.simulation.imu.errors.accel_bias_mps2[i], 0.01);
    const double expected_bi[3] = {1.0e-5, 2.0e-5, 3.0e-5};
    EXPECT_EQ(c.imu.errors.accel_bias_instability_mps2[i], expected_bi[i]);
  }
  // A lever arm is a vector, not per-axis: no broadcast.
  EXPECT_TRUE(has_issue(issues_of("gnss: {lever_arm_m: 5}"), "gnss.lever_arm_m", "expected a list of 3 numbers"));
  EXPECT_TRUE(has_issue(issues_of("speed_log: {current_ne_mps: 1}"), "speed_log.current_ne_mps",
                        "expected a list of 2 numbers"));
}

TEST(ConfigUnits, EnumsAreCaseInsensitiveAndCanonical) {
  const Config c = load_config_string("imu: {kind: INCREMENT}\ngyrocompass: {sentence: ths}\ngnss: {mode: PPP}");
  EXPECT_EQ(c.imu.kind, ImuKind::kIncrement);
  EXPECT_EQ(c.gyrocompass.sentence, HeadingSource::kGyrocompassThs);
  EXPECT_EQ(c.gnss.mode, GnssMode::kPpp);
  const std::string y = to_yaml(c);
  EXPECT_THAT(y, HasSubstr("kind: increment"));
  EXPECT_THAT(y, HasSubstr("sentence: THS"));
  EXPECT_THAT(y, HasSubstr("mode: ppp"));
}

TEST(ConfigUnits, TimestampsAreParsedExactlyAsUtc) {
  const Config c = load_config_string("simulation: {start_time_utc: \"2026-03-14T15:09:26.535897932Z\"}");
  EXPECT_EQ(c.simulation.start_time_ns, (1767225600LL + (31 + 28 + 13) * 86400LL + 15 * 3600 + 9 * 60 + 26) *
                                                kNsPerSecond +
                                            535897932);
  // Unquoted works too (yaml-cpp has no timestamp type: it is a plain scalar).
  const Config d = load_config_string("simulation: {start_time_utc: 2026-01-01T00:00:00Z}");
  EXPECT_EQ(d.simulation.start_time_ns, 1767225600LL * kNsPerSecond);
  EXPECT_THAT(to_yaml(c), HasSubstr("start_time_utc: \"2026-03-14T15:09:26.535897932Z\""));
}

TEST(ConfigUnits, NumbersIgnoreTheGlobalLocale) {
  // A decimal-comma locale must not change parsing or printing (std::from_chars / to_chars).
  const char* old = std::setlocale(LC_ALL, nullptr);
  const std::string saved = old ? old : "C";
  if (std::setlocale(LC_ALL, "de_DE.UTF-8") == nullptr) std::setlocale(LC_ALL, "C.UTF-8");
  const Config c = load_config_string("gnss: {sigma_horizontal_m: 0.125}");
  const std::string y = to_yaml(c);
  std::setlocale(LC_ALL, saved.c_str());
  EXPECT_EQ(c.gnss.sigma_horizontal_m, 0.125);
  EXPECT_THAT(y, HasSubstr("sigma_horizontal_m: 0.125"));
}

// ---- validation ------------------------------------------------------------------------------------------------

struct ErrorCase {
  const char* name;
  const char* yaml;
  const char* path;
  const char* message;  // substring
};

class ConfigErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ConfigErrors, NamesTheKeyAndSaysWhatIsWrong) {
  const ErrorCase& c = GetParam();
  const auto issues = issues_of(c.yaml);
  ASSERT_FALSE(issues.empty()) << "loaded without error: " << c.yaml;
  EXPECT_TRUE(has_issue(issues, c.path, c.message))
      << "expected '" << c.path << ": ..." << c.message << "...' in:\n" << dump(issues);
  // The exception message lists the issues one per line, each starting with its key path.
  try {
    load_config_string(c.yaml, "test.yaml");
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()), StartsWith(issues.front().path.empty() ? "test.yaml" : issues.front().path));
    EXPECT_EQ(std::count(e.what(), e.what() + std::strlen(e.what()), '\n') + 1,
              static_cast<std::ptrdiff_t>(issues.size()));
  }
}

const ErrorCase kErrorCases[] = {
    {"UnknownKeySuggests", "simulation: {voyge: {}}", "simulation.voyge", "unknown key (did you mean 'voyage'?)"},
    {"UnknownSectionSuggests", "gnsss: {rate_hz: 1}", "gnsss", "did you mean 'gnss'?"},
    {"UnknownKeyListsKnownKeys", "simulation: {tg: {zzzzzzzz: 1}}", "simulation.tg.zzzzzzzz",
     "known here: earth_rate, transport_rate"},
    {"UnknownDeepKey", "imu: {noise: {gyro_arw_dph: 1}}", "imu.noise.gyro_arw_dph", "did you mean 'gyro_arw_dpsh'?"},
    {"WrongTypeSequence", "imu: {rate_hz: [1, 2]}", "imu.rate_hz", "expected a number, got a sequence"},
    {"WrongTypeMapping", "imu: {rate_hz: {a: 1}}", "imu.rate_hz", "expected a number, got a mapping"},
    {"WrongTypeString", "imu: {rate_hz: fast}", "imu.rate_hz", "expected a number, got 'fast'"},
    {"QuotedNumberIsAString", "imu: {rate_hz: \"100\"}", "imu.rate_hz", "got the quoted string \"100\""},
    {"NullLeaf", "imu:\n  rate_hz:\n", "imu.rate_hz", "expected a number, got null"},
    {"DecimalComma", "imu:\n  rate_hz: 0,5\n", "imu.rate_hz", "expected a number, got '0,5'"},
    {"HexNumber", "imu: {rate_hz: 0x10}", "imu.rate_hz", "expected a number"},
    {"OutOfRange", "gnss: {rate_hz: 0}", "gnss.rate_hz", "0 is out of range [0.1, 20] Hz"},
    {"OutOfRangeOpen", "simulation: {duration_s: 0}", "simulation.duration_s", "0 is out of range (0, 2592000] s"},
    {"OutOfRangeHalfOpen", "simulation: {start: {heading_deg: 360}}", "simulation.start.heading_deg",
     "360 is out of range [0, 360) deg"},
    {"NaN", "gnss: {sigma_vertical_m: .nan}", "gnss.sigma_vertical_m", "'.nan' is not a finite number"},
    {"Inf", "gnss: {sigma_vertical_m: -.inf}", "gnss.sigma_vertical_m", "is not a finite number"},
    {"Overflow", "gnss: {sigma_vertical_m: 1e999}", "gnss.sigma_vertical_m", "is not a finite number"},
    {"NaNInVector", "imu: {noise: {gyro_arw_dpsh: [0.1, .nan, 0.1]}}", "imu.noise.gyro_arw_dpsh[1]",
     "is not a finite number"},
    {"ListTooShort", "gnss: {lever_arm_m: [1, 2]}", "gnss.lever_arm_m", "expected 3 numbers, got 2"},
    {"ListTooLong", "gnss: {lever_arm_m: [1, 2, 3, 4]}", "gnss.lever_arm_m", "expected 3 numbers, got 4"},
    {"VectorElementType", "imu: {noise: {gyro_arw_dpsh: [1, x, 3]}}", "imu.noise.gyro_arw_dpsh[1]",
     "expected a number, got 'x'"},
    {"VectorElementRange", "imu: {noise: {gyro_arw_dpsh: [1, 2, -1]}}", "imu.noise.gyro_arw_dpsh[2]",
     "-1 is out of range [0, 100] deg/sqrt(h)"},
    {"VectorGivenMapping", "imu: {noise: {gyro_arw_dpsh: {x: 1}}}", "imu.noise.gyro_arw_dpsh",
     "expected a number or a list of 3 numbers, got a mapping"},
    {"BadEnum", "imu: {kind: rat}", "imu.kind", "'rat' is not one of: rate, increment (did you mean 'rate'?)"},
    {"BadEnumNoGuess", "gyrocompass: {sentence: VHW}", "gyrocompass.sentence", "is not one of: HDT, THS"},
    {"EnumGivenSequence", "gnss: {mode: [rtk]}", "gnss.mode", "expected one of: rtk, ppp, got a sequence"},
    {"BothOfAPair", "imu: {noise: {gyro_arw_dpsh: 0.1, gyro_noise_std_dps: 0.01}}", "imu.noise.gyro_noise_std_dps",
     "conflicts with imu.noise.gyro_arw_dpsh"},
    {"BothOfAccelPair", "imu: {noise: {accel_noise_std_mps2: 0.01, accel_vrw_mpsph: 0.1}}",
     "imu.noise.accel_noise_std_mps2", "conflicts with imu.noise.accel_vrw_mpsph"},
    {"SchemaVersion", "schema_version: 2", "schema_version", "2 is not supported"},
    {"SchemaVersionType", "schema_version: one", "schema_version", "expected an integer, got 'one'"},
    {"SectionNotAMapping", "imu: 5", "imu", "expected a mapping (a section), got '5'"},
    {"SubSectionNotAMapping", "simulation: {start: [1, 2]}", "simulation.start", "expected a mapping (a section)"},
    {"RootNotAMapping", "[1, 2]", "", "the document must be a mapping"},
    {"DuplicateKey", "imu:\n  rate_hz: 100\n  rate_hz: 200\n", "imu.rate_hz", "duplicate key (first at line 2)"},
    {"NonScalarKey", "? [1, 2]\n: 3\n", "", "mapping keys must be plain names"},
    {"BoolWrong", "speed_log: {enabled: yes}", "speed_log.enabled", "expected true or false, got 'yes'"},
    {"IntegerWrong", "simulation: {sea_state: {components: 2.5}}", "simulation.sea_state.components",
     "expected an integer, got '2.5'"},
    {"IntegerRange", "simulation: {sea_state: {components: 100}}", "simulation.sea_state.components",
     "100 is out of range [0, 64]"},
    {"UnsignedNegative", "simulation: {seed: -1}", "simulation.seed", "expected a non-negative integer"},
    {"UnsignedOverflow", "simulation: {seed: 18446744073709551616}", "simulation.seed",
     "expected a non-negative integer"},
    {"TimestampBadMonth", "simulation: {start_time_utc: 2026-13-01T00:00:00Z}", "simulation.start_time_utc",
     "expected an ISO-8601 UTC time"},
    {"TimestampLocalTime", "simulation: {start_time_utc: \"2026-01-01T00:00:00\"}", "simulation.start_time_utc",
     "expected an ISO-8601 UTC time"},
    {"TimestampFeb29", "simulation: {start_time_utc: 2027-02-29T00:00:00Z}", "simulation.start_time_utc",
     "expected an ISO-8601 UTC time"},
    {"TimestampRange", "simulation: {start_time_utc: 1970-01-01T00:00:00Z}", "simulation.start_time_utc",
     "is out of range [1980-01-06T00:00:00Z"},
    {"OutagesNotAList", "gnss: {outages: 5}", "gnss.outages", "expected a list of mappings {start_s, end_s}"},
    {"OutageNotAMapping", "gnss: {outages: [5]}", "gnss.outages[0]", "expected a mapping {start_s, end_s}"},
    {"OutageMissingField", "gnss: {outages: [{start_s: 10}]}", "gnss.outages[0].end_s", "required key missing"},
    {"OutageEndBeforeStart", "gnss: {outages: [{start_s: 10, end_s: 5}]}", "gnss.outages[0]",
     "end_s (5) must be greater than start_s (10)"},
    {"OutagesOverlap", "gyrocompass: {outages: [{start_s: 10, end_s: 50}, {start_s: 40, end_s: 60}]}",
     "gyrocompass.outages[1]", "before the previous outage ends"},
    {"OutageUnknownField", "gnss: {outages: [{start_s: 1, end_s: 2, strat_s: 3}]}", "gnss.outages[0].strat_s",
     "unknown key (did you mean 'start_s'?)"},
    {"OutageUnknownFieldNoGuess", "gnss: {outages: [{start_s: 1, end_s: 2, stop_s: 3}]}", "gnss.outages[0].stop_s",
     "unknown key (known here: start_s, end_s)"},
    {"OutageFieldRange", "speed_log: {outages: [{start_s: -1, end_s: 2}]}", "speed_log.outages[0].start_s",
     "-1 is out of range [0, 10000000] s"},
    {"LegMissingSpeed", "simulation: {voyage: {legs: [{duration_s: 100}]}}", "simulation.voyage.legs[0].speed_mps",
     "required key missing"},
    {"PeriodMaxBelowMin", "simulation: {sea_state: {period_min_s: 10, period_max_s: 5}}",
     "simulation.sea_state.period_max_s", "must be >= period_min_s (10 s)"},
    {"SimulatorTruthRate", "simulation: {truth_rate_hz: 30}", "simulation.truth_rate_hz",
     "rejected by the simulator: truth_rate_hz = 30 must divide imu.rate_hz"},
    {"SimulatorLegTooShort", "simulation: {voyage: {legs: [{duration_s: 10, speed_mps: 10}]}}",
     "simulation.voyage.legs[0].duration_s", "rejected by the simulator"},
    {"SimulatorOutagePastEnd", "simulation: {duration_s: 600}\ngnss: {outages: [{start_s: 10, end_s: 700}]}",
     "gnss.outages[0].end_s", "must be <= duration_s"},
    {"MalformedYaml", "imu: [1, 2\nb: 3", "", "malformed YAML"},
    {"MalformedIndent", "imu:\n  rate_hz: 1\n   kind: rate\n", "", "malformed YAML"},
    {"TwoDocuments", "imu: {}\n---\ngnss: {}\n", "", "contains 2 YAML documents"},
};

INSTANTIATE_TEST_SUITE_P(Table, ConfigErrors, ::testing::ValuesIn(kErrorCases),
                         [](const ::testing::TestParamInfo<ErrorCase>& param_info) { return param_info.param.name; });

TEST(ConfigErrorsMore, NulByteIsRejected) {
  const std::string text("imu: {rate_hz: 1\0}", 18);
  const auto issues = issues_of(text);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_THAT(issues[0].message, HasSubstr("NUL byte"));
}

TEST(ConfigErrorsMore, MalformedYamlReportsLineAndColumn) {
  const auto issues = issues_of("imu:\n  rate_hz: 1\ngnss: [1, 2\nb: 3\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_THAT(issues[0].where, ::testing::MatchesRegex("test\\.yaml:[0-9]+:[0-9]+"));
  EXPECT_THAT(issues[0].to_string(), StartsWith("test.yaml:"));
}

TEST(ConfigErrorsMore, IssuesCarryFileLineAndColumn) {
  const auto issues = issues_of("imu:\n  rate_hz: 100\n  kind: rat\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].where, "test.yaml:3:3");
  EXPECT_EQ(issues[0].to_string(),
            "imu.kind: 'rat' is not one of: rate, increment (did you mean 'rate'?) (test.yaml:3:3)");
}

TEST(ConfigErrorsMore, AllErrorsOfAFileAreCollected) {
  const std::string yaml = R"(
imu:
  rate_hz: [1]
  kind: sideways
gnss:
  lever_arm_m: [0, 0]
  rate_hz: 100
simulation:
  voyge: {}
  seed: -3
)";
  try {
    load_config_string(yaml, "many.yaml");
    FAIL() << "loaded";
  } catch (const ConfigError& e) {
    const auto& issues = e.issues();
    ASSERT_EQ(issues.size(), 6u) << dump(issues);
    for (const char* p : {"imu.rate_hz", "imu.kind", "gnss.lever_arm_m", "gnss.rate_hz", "simulation.voyge",
                          "simulation.seed"}) {
      EXPECT_TRUE(has_issue(issues, p, "")) << p << "\n" << dump(issues);
    }
    // One line per issue, each starting with its key path.
    std::istringstream lines(e.what());
    std::string line;
    std::size_t n = 0;
    while (std::getline(lines, line)) {
      EXPECT_THAT(line, StartsWith(issues[n].path + ": ")) << line;
      ++n;
    }
    EXPECT_EQ(n, issues.size());
    EXPECT_NE(dynamic_cast<const std::runtime_error*>(&e), nullptr);
  }
}

TEST(ConfigErrorsMore, SimulatorValidationRunsOnlyOnOtherwiseValidConfigs) {
  // truth_rate_hz 30 does not divide 100 Hz, but the file has an error of its own: only that one is reported
  // (the simulator would judge a config with defaults in place of the bad values).
  const auto issues = issues_of("simulation: {truth_rate_hz: 30}\nimu: {kind: x}");
  ASSERT_EQ(issues.size(), 1u) << dump(issues);
  EXPECT_EQ(issues[0].path, "imu.kind");
}

TEST(ConfigErrorsMore, MissingFileAndDirectory) {
  try {
    load_config_file("/nonexistent/dir/shipnav.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()), StartsWith("/nonexistent/dir/shipnav.yaml: config file not found"));
  }
  try {
    load_config_file(kSourceDir);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("not a regular file"));
  }
}

TEST(ConfigErrorsMore, FileErrorsNameTheFile) {
  const std::string path = std::string(SHIPNAV_BINARY_DIR) + "/config_test_bad.yaml";
  {
    std::ofstream out(path);
    out << "gnss:\n  rate_hz: 0\n";
  }
  try {
    load_config_file(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "gnss.rate_hz: 0 is out of range [0.1, 20] Hz (" + path + ":2:3)");
  }
  std::filesystem::remove(path);
}

// ---- overrides --------------------------------------------------------------------------------------------------

TEST(ConfigOverrides, ValidOverridesApplyOnTopOfTheFile) {
  const Config c = load_config_string("imu: {rate_hz: 50}\ngnss: {rate_hz: 2}", "f.yaml",
                                      {"imu.rate_hz=200", "gnss.lever_arm_m=[1, 2, -3]", "gyrocompass.sentence=THS",
                                       "gnss.outages=[{start_s: 10, end_s: 20}]", "simulation.seed=42",
                                       "speed_log.enabled=true", "simulation.tg={earth_rate: false}",
                                       " imu.noise.gyro_arw_dpsh = 0.3"});
  EXPECT_EQ(c.imu.rate_hz, 200.0);
  EXPECT_EQ(c.simulation.imu.rate_hz, 200.0);  // assembled after the overrides
  EXPECT_EQ(c.gnss.rate_hz, 2.0);              // file value kept
  EXPECT_EQ(c.gnss.lever_arm_b_m, Eigen::Vector3d(1.0, 2.0, -3.0));
  EXPECT_EQ(c.gyrocompass.sentence, HeadingSource::kGyrocompassThs);
  ASSERT_EQ(c.gnss.outages.size(), 1u);
  EXPECT_EQ(c.gnss.outages[0].end_s, 20.0);
  EXPECT_EQ(c.simulation.seed, 42u);
  EXPECT_TRUE(c.speed_log.enabled);
  EXPECT_FALSE(c.simulation.tg.earth_rate);
  EXPECT_TRUE(c.simulation.tg.transport_rate);
  EXPECT_EQ(c.imu.errors.gyro_arw_radps_rthz[2], 0.3 * kDegToRad / 60.0);
  // The last override of a key wins; overrides also work without a file.
  const Config d = load_config_string("", "<none>", {"simulation.seed=1", "simulation.seed=9"});
  EXPECT_EQ(d.simulation.seed, 9u);
}

TEST(ConfigOverrides, OverridesOnAFile) {
  const Config c =
      load_config_file(kSourceDir + "/configs/sim_short.yaml", {"simulation.duration_s=240", "imu.kind=increment"});
  EXPECT_EQ(c.simulation.duration_s, 240.0);
  EXPECT_EQ(c.simulation.imu.kind, ImuKind::kIncrement);
}

struct OverrideCase {
  const char* name;
  const char* override_text;
  const char* path;
  const char* message;
};

class ConfigOverrideErrors : public ::testing::TestWithParam<OverrideCase> {};

TEST_P(ConfigOverrideErrors, AreValidatedLikeFileKeys) {
  const OverrideCase& c = GetParam();
  const auto issues = issues_of("imu: {rate_hz: 100}", {c.override_text});
  ASSERT_FALSE(issues.empty());
  EXPECT_TRUE(has_issue(issues, c.path, c.message)) << dump(issues);
  for (const auto& i : issues) {
    if (i.path == c.path) {
      EXPECT_EQ(i.where, std::string("--set ") + c.override_text);
    }
  }
}

const OverrideCase kOverrideCases[] = {
    {"NoEquals", "imu.rate_hz", "imu.rate_hz", "an override must be key=value"},
    {"EmptyKey", "=5", "=5", "an override must be key=value"},
    {"UnknownKey", "imu.rat_hz=5", "imu.rat_hz", "unknown key (did you mean 'rate_hz'?)"},
    {"UnknownSection", "imx.rate_hz=5", "imx.rate_hz", "unknown key"},
    {"WrongType", "imu.rate_hz=abc", "imu.rate_hz", "expected a number, got 'abc'"},
    {"OutOfRange", "imu.rate_hz=0", "imu.rate_hz", "0 is out of range [1, 1000] Hz"},
    {"Empty", "imu.rate_hz=", "imu.rate_hz", "expected a number, got null"},
    {"MalformedValue", "gnss.lever_arm_m=[1, 2", "gnss.lever_arm_m", "malformed value"},
    {"ListLength", "gnss.lever_arm_m=[1, 2]", "gnss.lever_arm_m", "expected 3 numbers, got 2"},
    {"ListElement", "gnss.outages[0].start_s=5", "gnss.outages[0].start_s", "set the whole list"},
    {"SectionWithBadKey", "imu={rat_hz: 5}", "imu.rat_hz", "did you mean 'rate_hz'?"},
    {"BadEnum", "gnss.mode=rkt", "gnss.mode", "did you mean 'rtk'?"},
};

INSTANTIATE_TEST_SUITE_P(Table, ConfigOverrideErrors, ::testing::ValuesIn(kOverrideCases),
                         [](const ::testing::TestParamInfo<OverrideCase>& param_info) { return param_info.param.name; });

TEST(ConfigOverrides, ConflictIsDetectedAcrossFileAndOverride) {
  // The file sets the density, the override the per-sample STD of the same pair.
  const auto issues = issues_of("imu: {noise: {gyro_arw_dpsh: 0.1}}", {"imu.noise.gyro_noise_std_dps=0.1"});
  EXPECT_TRUE(has_issue(issues, "imu.noise.gyro_noise_std_dps", "conflicts with imu.noise.gyro_arw_dpsh"))
      << dump(issues);
}

TEST(ConfigOverrides, OverrideIntoANonMappingIsAnError) {
  const auto issues = issues_of("imu: 5", {"imu.rate_hz=10"});
  EXPECT_TRUE(has_issue(issues, "imu.rate_hz", "cannot apply: 'imu' is '5', not a mapping")) << dump(issues);
}

// ---- round trip ------------------------------------------------------------------------------------------------

TEST(ConfigRoundTrip, DefaultsReloadExactly) {
  const Config c = default_config();
  const std::string y = to_yaml(c);
  const Config d = load_config_string(y, "to_yaml");
  expect_config_same(c, d);
  EXPECT_EQ(to_yaml(d), y);
  // With comments it is the same document.
  expect_config_same(load_config_string(to_yaml(c, YamlOptions{true}), "to_yaml+comments"), c);
}

TEST(ConfigRoundTrip, EveryKeyIsPrintedInHumanUnits) {
  const std::string y = to_yaml(default_config());
  for (const KeyInfo& k : config_schema()) {
    if (!k.emit) continue;
    if (!k.list_path.empty() && k.list_path != "simulation.voyage.legs") continue;  // empty outage lists
    EXPECT_THAT(y, HasSubstr(k.name() + ":")) << k.path;
  }
  EXPECT_THAT(y, HasSubstr("gyro_arw_dpsh: [0.38538, 0.35808, 0.011292]"));
  EXPECT_THAT(y, HasSubstr("gyro_dps: [-0.0913, 0.102, 0.003585]"));
  EXPECT_THAT(y, HasSubstr("lat_deg: 35.6"));
  EXPECT_THAT(y, HasSubstr("sigma_deg: 0.1\n"));
  EXPECT_THAT(y, HasSubstr("accel_bias_instability_mps2: [2.534e-05, 3.073e-05, 7.848e-05]"));
  EXPECT_THAT(y, HasSubstr("start_time_utc: \"2026-01-01T00:00:00Z\""));
}

TEST(ConfigRoundTrip, UnusualValuesReloadExactly) {
  const Config c = load_config_string(R"(
imu:
  rate_hz: 200
  kind: increment
  increment_substeps: 3
  noise: {gyro_noise_std_dps: [0.0448, 0.04, 0.00137], accel_noise_std_mps2: 0.0019,
          gyro_bias_rw_dphpsh: 0.1, accel_bias_rw_mps2psh: [1.0e-6, 2.0e-6, 3.0e-6],
          bias_correlation_time_s: 123.456, gyro_quantization_deg: 1.0e-5, accel_quantization_mps: 1.0e-4}
gnss:
  mode: ppp
  rate_hz: 5
  lever_arm_m: [1.2345678901234567, -0.3, -12.7]
  outages: [{start_s: 100.5, end_s: 160.25}, {start_s: 300, end_s: 301}]
  ppp: {quality: differential, correlated_sigma_horizontal_m: 0.3}
  provide_velocity: false
  nominal_satellites: 9
gyrocompass: {sentence: THS, latency_ms: 33.3, quantization_deg: 0.01, outages: [{start_s: 5, end_s: 6}]}
speed_log: {enabled: true, ground_referenced: false, current_ne_mps: [0.3, -0.7], rate_hz: 2}
simulation:
  seed: 18446744073709551615
  duration_s: 1234.5
  start_time_utc: 2030-06-30T23:59:59.000000001Z
  truth_rate_hz: 20
  start: {lat_deg: 35.123456789012345, lon_deg: -179.99999, h_m: -3.25, heading_deg: 359.999, speed_mps: 4.4}
  voyage:
    max_accel_mps2: 0.07
    legs: [{duration_s: 400, speed_mps: 5.5, heading_change_deg: 33.3}, {duration_s: 800, speed_mps: 0.1}]
  sea_state: {components: 0, roll_amplitude_deg: 0.7}
  tg: {earth_rate: false, transport_rate: false}
  injected_bias: {gyro_dps: 0.0001, accel_mps2: [-0.5, 0.25, 1.0e-7]}
)",
                                      "unusual");
  const std::string y = to_yaml(c);
  const Config d = load_config_string(y, "to_yaml");
  expect_config_same(c, d);
  EXPECT_EQ(to_yaml(d), y);
  EXPECT_THAT(y, HasSubstr("seed: 18446744073709551615"));
  EXPECT_THAT(y, HasSubstr("latency_ms: 33.3\n"));
}

/// A random human value of a ranged number / vector key: uniform in its range, random decimal length.
std::string random_value_text(const KeyInfo& k, std::mt19937_64& rng) {
  double lo = k.range->min;
  double hi = k.range->max;
  std::uniform_real_distribution<double> u(lo, hi);
  std::uniform_int_distribution<int> digits(1, 17);
  auto draw = [&]() {
    double v = u(rng);
    if (!k.range->contains(v)) v = 0.5 * (lo + hi);
    std::ostringstream s;
    s.precision(digits(rng));
    s << v;
    double parsed = 0.0;
    // keep only drawn texts that still lie inside the range after rounding to the chosen digits
    if (config_text::parse_number(s.str(), parsed) != config_text::NumberParse::kOk ||
        !k.range->contains(parsed)) {
      return config_text::format_number(0.5 * (lo + hi));
    }
    return s.str();
  };
  std::string value;
  if (k.type == KeyType::kNumber) {
    value = draw();
  } else {
    value = "[";
    for (std::size_t i = 0; i < k.size; ++i) value += (i ? ", " : "") + draw();
    value += "]";
  }
  return value;
}

/// The sections whose keys the all-keys-at-once property test draws together (their cross-key rules are
/// skipped by name there); the later sections have validate() rules across keys and get one key at a time.
bool in_sensor_or_simulation_section(const std::string& path) {
  for (const char* s : {"imu.", "gnss.", "gyrocompass.", "speed_log.", "simulation."}) {
    if (path.rfind(s, 0) == 0) return true;
  }
  return path.find('.') == std::string::npos;
}

TEST(ConfigRoundTrip, RandomValuesOfEveryNumericKeyReloadExactly) {
  // Property test over the schema: random human values (uniform in each key's range, random decimal
  // length) -> load -> to_yaml -> load gives bit-identical SI values for every key.
  std::mt19937_64 rng(20260101);
  for (int trial = 0; trial < 20; ++trial) {
    std::string overrides_yaml;
    std::vector<std::string> overrides;
    for (const KeyInfo& k : config_schema()) {
      if (!k.list_path.empty() || !k.emit || !k.range) continue;
      if (k.type != KeyType::kNumber && k.type != KeyType::kVector) continue;
      if (k.path.rfind("simulation.voyage.", 0) == 0 || k.path == "simulation.start.speed_mps") {
        continue;  // manoeuvre feasibility (legs vs limits and start speed) is the simulator's
      }
      if (k.path == "simulation.truth_rate_hz" || k.path == "imu.rate_hz" || k.path == "simulation.duration_s" ||
          k.path.rfind("simulation.sea_state.period", 0) == 0) {
        continue;  // cross-key constraints
      }
      if (!in_sensor_or_simulation_section(k.path)) continue;
      const std::string value = random_value_text(k, rng);
      overrides.push_back(k.path + "=" + value);
    }
    Config c;
    try {
      c = load_config_string("", "random", overrides);
    } catch (const ConfigError& e) {
      FAIL() << "trial " << trial << ": " << e.what();
    }
    const Config d = load_config_string(to_yaml(c), "to_yaml");
    expect_config_same(c, d);
    if (::testing::Test::HasFailure()) {
      ADD_FAILURE() << "trial " << trial;
      return;
    }
  }
}


TEST(ConfigRoundTrip, RandomValueOfEachKeyOfTheLaterSectionsReloadsExactly) {
  // One key at a time (the others at their defaults): a draw that breaks a cross-field rule of the section
  // (reported at the section, not at the key) is skipped; what loads must reload bit-identically.
  std::mt19937_64 rng(20261213);
  int tested = 0;
  for (const KeyInfo& k : config_schema()) {
    if (!k.list_path.empty() || !k.emit || !k.range || in_sensor_or_simulation_section(k.path)) continue;
    if (k.type != KeyType::kNumber && k.type != KeyType::kVector) continue;
    for (int trial = 0; trial < 3; ++trial) {
      const std::string value = random_value_text(k, rng);
      Config c;
      try {
        c = load_config_string("", "random", {k.path + "=" + value});
      } catch (const ConfigError& e) {
        for (const ConfigIssue& i : e.issues()) {
          ASSERT_NE(i.path, k.path) << "an in-range value was refused: " << k.path << "=" << value << ": " << e.what();
        }
        continue;
      }
      const Config d = load_config_string(to_yaml(c), "to_yaml");
      expect_config_same(c, d);
      ASSERT_FALSE(::testing::Test::HasFailure()) << k.path << "=" << value;
      ++tested;
    }
  }
  EXPECT_GT(tested, 100);
}

// ---- example configs -------------------------------------------------------------------------------------------

TEST(ConfigExamples, DefaultYamlIsTheDefaults) {
  const Config c = load_config_file(kSourceDir + "/configs/default.yaml");
  expect_config_same(c, default_config());
  // It shows every key (the commented-out legs included).
  const std::string text = read_file(kSourceDir + "/configs/default.yaml");
  for (const KeyInfo& k : config_schema()) {
    EXPECT_THAT(text, HasSubstr(k.name() + ":")) << k.path;
  }
}

TEST(ConfigExamples, ShortAndPaperConfigsLoadAndValidate) {
  const Config s = load_config_file(kSourceDir + "/configs/sim_short.yaml");
  EXPECT_EQ(s.simulation.duration_s, 300.0);
  EXPECT_EQ(validate(s.simulation), "");
  const Config p = load_config_file(kSourceDir + "/configs/sim_paper.yaml");
  EXPECT_EQ(p.simulation.duration_s, 1800.0);
  EXPECT_DOUBLE_EQ(p.simulation.imu.errors.gyro_bias_radps[1], 0.102 * kDegToRad);
  EXPECT_DOUBLE_EQ(p.simulation.imu.errors.accel_bias_mps2[2], -0.01033);
  EXPECT_EQ(validate(p.simulation), "");
}

TEST(ConfigExamples, CalibrationZigZagIsTheVoyageOfTheXyTests) {
  // configs/xy_calibration.yaml spells out the reference voyage of tests/init/xy_refine_test.cpp
  // (testing::xy_voyage_config(..., Manoeuvre::kCalibration, 1800, small_ship_hull())) for shipnav init.
  const Config c = load_config_file(kSourceDir + "/configs/xy_calibration.yaml");
  const SimulatorConfig& s = c.simulation;
  EXPECT_EQ(validate(s), "");
  EXPECT_EQ(s.duration_s, 1800.0);
  EXPECT_EQ(s.voyage.max_accel_mps2, 0.1);
  ASSERT_EQ(s.voyage.legs.size(), 18u);
  for (std::size_t i = 0; i < s.voyage.legs.size(); ++i) {
    EXPECT_EQ(s.voyage.legs[i].duration_s, 100.0) << i;
    EXPECT_EQ(s.voyage.legs[i].speed_mps, i % 2 ? 3.0 : 7.0) << i;
    EXPECT_NEAR(s.voyage.legs[i].heading_change_rad, (i % 2 ? -40.0 : 40.0) * kDegToRad, 1e-15) << i;
  }
  EXPECT_EQ(s.hull.turn_heel_factor, 3.0);
  EXPECT_NEAR(s.hull.speed_trim_rad_per_mps2, 1.9e-4, 1e-8);  // 0.010886 deg/(m/s)^2
  EXPECT_EQ(s.gnss.rate_hz, 5.0);
  EXPECT_EQ(s.gnss.sigma_vertical_m, 0.05);
}

TEST(ConfigExamples, EveryConfigInTheFolderLoads) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSourceDir + "/configs")) {
    if (entry.path().extension() != ".yaml") continue;
    ++n;
    EXPECT_NO_THROW(load_config_file(entry.path().string())) << entry.path();
  }
  EXPECT_GE(n, 3);
}

TEST(ConfigExamples, ShortConfigSimulates) {
  // The loaded config is directly usable by the simulator (smoke run of the 5-minute example).
  const Config s = load_config_file(kSourceDir + "/configs/sim_short.yaml");
  const SimulatedVoyage v = simulate_voyage(s.simulation);
  EXPECT_EQ(v.imu.size(), static_cast<std::size_t>(s.simulation.duration_s * s.imu.rate_hz) + 1);
  EXPECT_FALSE(v.gnss.empty());
  EXPECT_EQ(v.injected.imu.gyro_bias_radps, s.simulation.imu.errors.gyro_bias_radps);
}

// ---- the schema ------------------------------------------------------------------------------------------------

TEST(ConfigSchema, EveryKeyRejectsAWrongTypeNamingTheKey) {
  int walked = 0, named = 0;
  for (const KeyInfo& k : config_schema()) {
    std::string wrong;
    switch (k.type) {
      case KeyType::kVector: wrong = "{x: 1}"; break;
      case KeyType::kRecordList: wrong = "5"; break;
      default: wrong = "[1, 2]"; break;
    }
    const std::string yaml = yaml_setting(k.path, wrong);
    const auto issues = issues_of(yaml);
    EXPECT_TRUE(names_key(issues, shown_path(k))) << k.path << " with " << yaml << "\n" << dump(issues);
    for (const auto& i : issues) EXPECT_THAT(i.message, ::testing::Not(HasSubstr("unknown key"))) << yaml;
    ++walked;
    named += names_key(issues, shown_path(k)) ? 1 : 0;
  }
  std::printf("[reliability] 9/config-wrong-type: injected=a value of the wrong YAML type for each of %d schema keys; "
              "engine=ConfigError naming the key for %d of them, no crash; figure=%d keys walked\n",
              walked, named, walked);
}

TEST(ConfigSchema, EveryRangedKeyRejectsAnOutOfRangeValueNamingTheKey) {
  int tested = 0, named = 0;
  for (const KeyInfo& k : config_schema()) {
    std::string bad;
    if (k.type == KeyType::kEnum) {
      bad = "not_a_choice";
    } else if (k.type == KeyType::kTimestamp) {
      bad = "1900-01-01T00:00:00Z";
    } else if (k.range) {
      const Range& r = *k.range;
      const double v = std::isfinite(r.min) ? (r.min_open ? r.min : r.min - 1.0) : (r.max_open ? r.max : r.max + 1.0);
      ASSERT_FALSE(r.contains(v)) << k.path;
      bad = config_text::format_number(v);
      if (k.type == KeyType::kVector) bad = "[" + bad + ", " + bad + ", " + bad + "]";
      if (k.type == KeyType::kVector && k.size == 2) bad = "[" + config_text::format_number(v) + ", 0]";
    } else {
      continue;
    }
    ++tested;
    const std::string yaml = yaml_setting(k.path, bad);
    const auto issues = issues_of(yaml);
    EXPECT_TRUE(names_key(issues, shown_path(k))) << k.path << " with " << yaml << "\n" << dump(issues);
    named += names_key(issues, shown_path(k)) ? 1 : 0;
  }
  EXPECT_GT(tested, 60);
  const int total = static_cast<int>(config_schema().size());
  std::printf("[reliability] 9/config-out-of-range: injected=an out-of-range value for each of %d keys with a range, "
              "a choice list or a timestamp; engine=ConfigError naming the key for %d of them, no crash; figure=%d "
              "keys walked, %d of %d keys have no out-of-range value (booleans, free strings, unbounded integers, "
              "record lists)\n",
              tested, named, tested, total - tested, total);
}

/// Leaf key paths of a YAML tree, as the schema spells them: record-list fields as "<list>[].<field>", vectors
/// and string maps (flow mappings of a kStringMap key) as one leaf.
void collect_leaves(const YAML::Node& n, const std::string& path, std::set<std::string>* out) {
  if (n.IsNull()) return;  // a section whose keys are all commented out ("voyage:" in configs/default.yaml)
  const KeyInfo* k = path.empty() ? nullptr : find_key(path);
  if (n.IsMap() && !(k && k->type == KeyType::kStringMap)) {
    for (const auto& kv : n) {
      const std::string name = kv.first.as<std::string>();
      collect_leaves(kv.second, path.empty() ? name : path + "." + name, out);
    }
    return;
  }
  if (n.IsSequence() && k && k->type == KeyType::kRecordList) {
    out->insert(path);
    for (const auto& e : n) collect_leaves(e, path + "[]", out);
    return;
  }
  out->insert(path);
}

TEST(ConfigSchema, TheWalksCoverEverySectionAndEveryKeyTheConfigsHave) {
  // The two walks above iterate config_schema(). Check that this table is the whole configuration: every
  // section (including init.*, init.xy.*, dds.*, filter.*, input.*, output.*) has keys in it, every mapping
  // of config_sections() holds keys, and every key that to_yaml prints or a shipped config sets is in it.
  std::map<std::string, int> per_section;
  for (const KeyInfo& k : config_schema()) {
    ++per_section[k.path.substr(0, k.path.find('.'))];
    if (k.path.rfind("init.xy.", 0) == 0) ++per_section["init.xy"];
  }
  for (const char* s : {"imu", "gnss", "gyrocompass", "speed_log", "simulation", "filter", "init", "init.xy",
                        "input", "output", "dds"}) {
    EXPECT_GT(per_section[s], 0) << s;
  }
  for (const SectionInfo& sec : config_sections()) {
    bool any = false;
    for (const KeyInfo& k : config_schema()) any = any || k.path.rfind(sec.path + ".", 0) == 0 || k.path.rfind(sec.path + "[].", 0) == 0;
    EXPECT_TRUE(any) << "section " << sec.path << " has no key in the schema";
  }
  std::set<std::string> leaves;
  collect_leaves(YAML::Load(to_yaml(default_config())), "", &leaves);
  const std::size_t printed = leaves.size();
  for (const char* f : {"configs/default.yaml", "configs/sim_paper.yaml", "configs/sim_short.yaml", "configs/xy_calibration.yaml"}) {
    collect_leaves(YAML::LoadFile(kSourceDir + "/" + f), "", &leaves);
  }
  for (const std::string& p : leaves) EXPECT_NE(find_key(p), nullptr) << p << " is set in a config but not in the schema";
  // And the other way: every printed key of the schema appears in to_yaml (record fields only with elements).
  std::set<std::string> printed_leaves;
  collect_leaves(YAML::Load(to_yaml(default_config())), "", &printed_leaves);
  for (const KeyInfo& k : config_schema()) {
    if (k.emit && k.list_path.empty()) {
      EXPECT_EQ(printed_leaves.count(k.path), 1u) << k.path << " not printed";
    }
  }
  std::string sections;
  for (const auto& [name, n] : per_section) sections += (sections.empty() ? "" : ", ") + name + " " + std::to_string(n);
  std::printf("[reliability] 9/config-schema-coverage: injected=none (coverage check of the walked table); "
              "engine=schema of %zu keys, every section has keys, every key of to_yaml(defaults) (%zu) and of "
              "configs/*.yaml (%zu distinct in all) is in it; figure=%zu keys walked (%s)\n",
              config_schema().size(), printed, leaves.size(), config_schema().size(), sections.c_str());
}

TEST(ConfigSchema, EveryKeyHasADocAndADefaultRule) {
  std::set<std::string> paths;
  for (const KeyInfo& k : config_schema()) {
    EXPECT_TRUE(paths.insert(k.path).second) << "duplicate " << k.path;
    EXPECT_FALSE(k.doc.empty()) << k.path;
    EXPECT_TRUE(k.set && k.get) << k.path;
    const bool has_rule = k.default_value || k.default_action || k.required || (!k.one_of.empty() && !k.emit);
    EXPECT_TRUE(has_rule) << k.path << " has no default";
    if (k.type == KeyType::kNumber || k.type == KeyType::kVector) {
      EXPECT_TRUE(k.range) << k.path;
    }
    if (k.default_value && k.range && (k.type == KeyType::kNumber)) {
      EXPECT_TRUE(k.range->contains(std::get<double>(*k.default_value))) << k.path;
    }
    EXPECT_EQ(find_key(k.path), &k);
  }
  EXPECT_EQ(find_key("imu.nope"), nullptr);
}

TEST(ConfigSchema, CoversEveryFieldOfTheSimulatorStructs) {
  // Tripwire for drift: a field added to a nav/simulator.hpp struct changes its size (x86-64, this build).
  // Map the new field in io/config_schema.cpp, compare it in expect_config_same() above, then update the size
  // here. (A small field landing in padding would not change the size; reviewers still check the header.)
  EXPECT_EQ(sizeof(VoyageLeg), 24u);
  EXPECT_EQ(sizeof(VoyageProfile), 96u);
  EXPECT_EQ(sizeof(SeaState), 56u);
  EXPECT_EQ(sizeof(ImuErrorModel), 216u);
  EXPECT_EQ(sizeof(ImuSimConfig), 240u);
  EXPECT_EQ(sizeof(OutageWindow), 16u);
  EXPECT_EQ(sizeof(GnssSimConfig), 128u);
  EXPECT_EQ(sizeof(HeadingSimConfig), 64u);
  EXPECT_EQ(sizeof(SpeedLogSimConfig), 80u);
  EXPECT_EQ(sizeof(HullResponse), 16u);
  EXPECT_EQ(sizeof(SimulatorConfig), 720u);
}

TEST(ConfigSchema, ValueFormattingRoundTrips) {
  for (double v : {0.1, 1.0 / 3.0, 1e-5, 2.534e-5, 1e21, -0.0913, 123456789.125, 5e-324}) {
    double back = 0.0;
    ASSERT_EQ(config_text::parse_number(config_text::format_number(v), back), config_text::NumberParse::kOk);
    EXPECT_EQ(back, v) << config_text::format_number(v);
  }
  EXPECT_EQ(config_text::format_number(1e-5), "1.0e-05");  // a float for YAML 1.1 readers too
  EXPECT_EQ(config_text::format_number(1e7), "10000000");
  EXPECT_EQ(config_text::format_number(-0.0), "-0");
  EXPECT_EQ(config_text::format_number(0.38538), "0.38538");
  const Unit deg{"deg", kDegToRad, 1.0};
  EXPECT_EQ(deg.from_si(35.6 * kDegToRad), 35.6);  // the shortest decimal, not 35.600000000000001
}

TEST(ConfigDocs, ReferenceTablesAreUpToDate) {
  // docs/CONFIG.md embeds schema_markdown() between markers; regenerate it from the file written here.
  const std::string doc = read_file(kSourceDir + "/docs/CONFIG.md");
  const std::string begin = "<!-- BEGIN GENERATED: schema_markdown() -->\n";
  const std::string end = "<!-- END GENERATED -->";
  const std::string expected = schema_markdown();
  const auto b = doc.find(begin);
  const auto e = doc.find(end);
  const bool ok = b != std::string::npos && e != std::string::npos && doc.substr(b + begin.size(), e - b - begin.size()) == expected;
  if (!ok) {
    const std::string out = std::string(SHIPNAV_BINARY_DIR) + "/CONFIG.generated.md";
    std::ofstream(out) << expected;
    ADD_FAILURE() << "docs/CONFIG.md is out of date with the schema; the expected tables are in " << out;
  }
}

}  // namespace
}  // namespace shipnav::io
