#pragma once
/// @file
/// @brief The IMU - TG difference pipeline shared by the paper's estimators (METHOD.md sections 3-5):
///   1. the given time offsets applied to the GNSS and heading streams (every consumer sees the same times);
///   2. roll / pitch for the TG from the configured source (attitude_source.hpp);
///   3. the sampled TG (nav/tg_sampled.hpp: lever-arm transfer, smoothing, derivatives, common grid);
///   4. the IMU on the same grid, smoothed like the TG (imu_resample.hpp);
///   5. time alignment: GNSS and heading lags by cross-correlation (time_alignment.hpp); when a trusted lag
///      is found the TG is re-run with the corrected offsets (the attitude source is not re-run: it is on the
///      IMU time base, and the EKF pass tolerates a lag of a few grid periods);
///   6. d = x - y per axis -> DifferenceSeries; the motion check (motion_check.hpp).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "filters/ekf_config.hpp"
#include "filters/navigator.hpp"
#include "init/attitude_source.hpp"
#include "init/bias_initializer.hpp"
#include "init/init_config.hpp"
#include "init/motion_check.hpp"
#include "init/time_alignment.hpp"
#include "nav/tg_sampled.hpp"

namespace shipnav::init {

/// Wall-clock seconds of one stage.
struct StageTiming {
  std::string stage;
  double seconds = 0.0;
};

/// The window's GNSS and heading streams with the time offsets applied (owned; InitWindow views them).
struct AlignedStreams {
  std::vector<GnssFix> gnss;
  std::vector<HeadingSample> heading;
};

struct DifferencePipelineResult {
  DifferenceSeries series;
  /// The window as the strategies see it: IMU, speed log and external attitude as given, GNSS and heading
  /// with the time offsets applied (views into `streams`, which is heap-held so moves keep them valid).
  InitWindow window;
  std::unique_ptr<AlignedStreams> streams;
  TgSampledResult tg;
  AttitudeSeries attitude;
  LagEstimate gnss_lag;
  LagEstimate heading_lag;
  MotionReport motion;
  std::size_t imu_rejected = 0;
  double imu_rate_hz = 0.0;
  std::vector<std::string> warnings;
  std::vector<StageTiming> timings;
};

/// Runs the pipeline over the selected window (init/window_select.hpp). `navigator` configures the EKF pass
/// (alignment / initial state); `prior` is the bias prior it is frozen at. Throws std::invalid_argument with a
/// message naming the stage / option on bad data or a failed motion check (policy error).
DifferencePipelineResult run_difference_pipeline(const InitConfig& config, const filters::EkfConfig& ekf,
                                                 const filters::NavigatorOptions& navigator,
                                                 const InitWindow& window, const filters::BiasSeed& prior);

/// The TG options the pipeline uses: config.tg with the lever arm from the filter's GNSS antenna and the
/// given time offsets zeroed (the streams are already shifted).
TgSampledOptions pipeline_tg_options(const InitConfig& config, const filters::EkfConfig& ekf);

/// Builds d = x - y from the TG output and the IMU on the same grid (sizes must match).
DifferenceSeries make_difference(const std::vector<TimeNs>& t_ns, double rate_hz,
                                 const std::array<std::vector<double>, kAxes>& imu, const std::vector<IdealImu>& tg);

}  // namespace shipnav::init
