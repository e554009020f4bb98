// The YAML `init` section, the kStringMap key type (init.params) and InitConfig::validate().
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "init/init_config.hpp"
#include "io/config.hpp"
#include "io/config_schema.hpp"

namespace shipnav::init {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    io::load_config_string(yaml, "<t>", overrides);
  } catch (const io::ConfigError& e) {
    return e.what();
  }
  return {};
}

TEST(InitConfigSection, DefaultsAreTheRecommendedOnes) {
  const io::Config c = io::default_config();
  const InitConfig& i = c.init;
  EXPECT_EQ(i.strategy, "butterworth");
  EXPECT_TRUE(i.params.empty());
  EXPECT_TRUE(i.plugin_paths.empty());
  EXPECT_DOUBLE_EQ(i.window.length_s, 1800.0);
  EXPECT_DOUBLE_EQ(i.window.min_length_s, 400.0);
  EXPECT_EQ(i.attitude_source, AttitudeSource::kEkfFrozenBias);
  EXPECT_EQ(i.imu_resampling, ImuResampling::kMatchTg);
  EXPECT_EQ(i.time_alignment.mode, TimeAlignmentMode::kEstimate);
  EXPECT_DOUBLE_EQ(i.tg.output_rate_hz, 10.0);
  EXPECT_TRUE(i.tg.physics.earth_rate);
  EXPECT_TRUE(i.tg.physics.transport_rate);
  EXPECT_EQ(i.motion.policy, MotionCheckPolicy::kError);
  EXPECT_NO_THROW(i.validate());
}

TEST(InitConfigSection, LoadsEveryKindOfKey) {
  const io::Config c = io::load_config_string(R"(
init:
  strategy: mean
  params: {cutoff_hz: 0.2, mode: trimmed, enabled: true}
  plugin_paths: [{path: /opt/x/libfoo.so}, {path: "lib bar.so"}]
  compare: "mean, median ,butterworth"
  window: {start_s: 60, length_s: 900, min_length_s: 450, clip_to_data: false}
  motion: {policy: warn, min_mean_speed_mps: 1.5, min_rate_rms_dps: 0.1}
  attitude_source: levelling
  tg:
    output_rate_hz: 20
    earth_rate: false
    attitude_smoothing: {method: savitzky_golay, savgol_window_s: 3}
  imu_resampling: cell_average
  time_alignment: {mode: given, gnss_offset_ms: -200, heading_offset_ms: 150}
  seed: {prior_gyro_dps: [0.1, 0, 0], min_accel_sigma_mps2: 0.001}
)");
  const InitConfig& i = c.init;
  EXPECT_EQ(i.strategy, "mean");
  ASSERT_EQ(i.params.size(), 3u);
  EXPECT_EQ(i.params.at("cutoff_hz"), "0.2");
  EXPECT_EQ(i.params.at("mode"), "trimmed");
  EXPECT_EQ(i.params.at("enabled"), "true");
  ASSERT_EQ(i.plugin_paths.size(), 2u);
  EXPECT_EQ(i.plugin_paths[1], "lib bar.so");
  EXPECT_EQ(i.compare, (std::vector<std::string>{"mean", "median", "butterworth"}));
  EXPECT_DOUBLE_EQ(i.window.start_s, 60.0);
  EXPECT_DOUBLE_EQ(i.window.length_s, 900.0);
  EXPECT_FALSE(i.window.clip_to_data);
  EXPECT_EQ(i.motion.policy, MotionCheckPolicy::kWarn);
  EXPECT_NEAR(i.motion.min_rate_rms_radps, 0.1 * M_PI / 180.0, 1e-15);
  EXPECT_EQ(i.attitude_source, AttitudeSource::kLevelling);
  EXPECT_DOUBLE_EQ(i.tg.output_rate_hz, 20.0);
  EXPECT_FALSE(i.tg.physics.earth_rate);
  EXPECT_EQ(i.tg.attitude_smoothing.method, TgSmoothingMethod::kSavitzkyGolay);
  EXPECT_EQ(i.tg.position_smoothing.method, TgSmoothingMethod::kButterworth);
  EXPECT_EQ(i.imu_resampling, ImuResampling::kCellAverage);
  EXPECT_EQ(i.time_alignment.mode, TimeAlignmentMode::kGiven);
  EXPECT_DOUBLE_EQ(i.time_alignment.gnss_offset_s, -0.2);
  EXPECT_DOUBLE_EQ(i.time_alignment.heading_offset_s, 0.15);
  EXPECT_NEAR(i.seed.prior_gyro_bias_radps.x(), 0.1 * M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(i.seed.min_accel_sigma_mps2, 1e-3);
  EXPECT_NO_THROW(i.validate());
}

TEST(InitConfigSection, ParamsRoundTripThroughToYaml) {
  const io::Config c = io::load_config_string("init:\n  params: {cutoff_hz: 0.2, note: \"a \\\"quoted\\\" text\"}\n");
  const std::string y = io::to_yaml(c);
  EXPECT_THAT(y, HasSubstr("params: {cutoff_hz: \"0.2\", note: \"a \\\"quoted\\\" text\"}"));
  const io::Config back = io::load_config_string(y);
  EXPECT_EQ(back.init.params, c.init.params);
  EXPECT_THAT(io::to_yaml(io::default_config()), HasSubstr("params: {}"));
}

TEST(InitConfigSection, ParamsEntriesCanBeSetOneByOne) {
  const io::Config c =
      io::load_config_string("init:\n  params: {order: 2}\n", "<t>", {"init.params.cutoff_hz=0.3", "init.params.order=4"});
  EXPECT_EQ(c.init.params.at("cutoff_hz"), "0.3");
  EXPECT_EQ(c.init.params.at("order"), "4");
  const io::Config fresh = io::load_config_string("", "<t>", {"init.params.k=v"});
  EXPECT_EQ(fresh.init.params.at("k"), "v");
}

TEST(InitConfigSection, BadParamsNameTheKey) {
  EXPECT_THAT(error_of("init:\n  params: {a: [1, 2]}\n"), HasSubstr("init.params.a: expected a scalar"));
  EXPECT_THAT(error_of("init:\n  params: {a: {b: 1}}\n"), HasSubstr("init.params.a"));
  EXPECT_THAT(error_of("init:\n  params: [1, 2]\n"), HasSubstr("init.params: expected a mapping"));
  EXPECT_THAT(error_of("init:\n  params: {\"9x\": 1}\n"), HasSubstr("entry names must match"));
  EXPECT_THAT(error_of("init:\n  params: {a: 1, a: 2}\n"), HasSubstr("init.params.a: duplicate"));
  EXPECT_THAT(error_of("", {"init.params.a={x: 1}"}), HasSubstr("init.params.a"));
  const io::KeyInfo* k = io::find_key("init.params");
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(k->type, io::KeyType::kStringMap);
  EXPECT_EQ(k->type_text(), "mapping of scalars");
}

TEST(InitConfigSection, BadValuesNameTheKey) {
  EXPECT_THAT(error_of("init:\n  window: {length_s: 10}\n"), HasSubstr("init.window.length_s"));
  EXPECT_THAT(error_of("init:\n  attitude_source: mru\n"), HasSubstr("init.attitude_source"));
  EXPECT_THAT(error_of("init:\n  time_alignment: {max_lag_s: 0}\n"), HasSubstr("init.time_alignment.max_lag_s"));
  EXPECT_THAT(error_of("init:\n  plugin_paths: [{file: x}]\n"), HasSubstr("init.plugin_paths[0]"));
  EXPECT_THAT(error_of("init:\n  strategy: [a]\n"), HasSubstr("init.strategy"));
}

TEST(InitConfigValidate, NamesTheField) {
  auto msg = [](const InitConfig& c) {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  InitConfig c;
  c.window.length_s = 300.0;  // below the 400 s minimum
  EXPECT_THAT(msg(c), HasSubstr("init.window.length_s"));
  EXPECT_THAT(msg(c), HasSubstr("400"));
  c = InitConfig{};
  c.window.min_length_s = 10.0;
  EXPECT_THAT(msg(c), HasSubstr("init.window.min_length_s"));
  c = InitConfig{};
  c.strategy.clear();
  EXPECT_THAT(msg(c), HasSubstr("init.strategy"));
  c = InitConfig{};
  c.tg.attitude_smoothing.cutoff_hz = 7.0;  // above the 5 Hz Nyquist rate of the 10 Hz grid
  EXPECT_THAT(msg(c), HasSubstr("init.tg"));
  c = InitConfig{};
  c.time_alignment.min_correlation = 1.5;
  EXPECT_THAT(msg(c), HasSubstr("init.time_alignment.min_correlation"));
  c = InitConfig{};
  c.seed.prior_accel_sigma_mps2.y() = 0.0;
  EXPECT_THAT(msg(c), HasSubstr("init.seed.prior_sigma"));
}

}  // namespace
}  // namespace shipnav::init
