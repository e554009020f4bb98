#include "init/attitude_source.hpp"

#include <cmath>
#include <stdexcept>

#include "filters/replay.hpp"

namespace shipnav::init {

namespace {

AttitudeSeries from_ekf(const InitConfig& config, const filters::EkfConfig& ekf,
                        const filters::NavigatorOptions& navigator, const InitWindow& w,
                        const filters::BiasSeed& prior) {
  filters::EkfConfig cfg = ekf;
  cfg.freeze_gyro_bias = config.ekf_pass.freeze_gyro_bias;  // the IGG with biases held at the prior (Q15)
  cfg.freeze_accel_bias = config.ekf_pass.freeze_accel_bias;
  filters::ReplayOptions ro;
  static_cast<filters::NavigatorOptions&>(ro) = navigator;
  ro.output_interval_s = config.ekf_pass.output_interval_s;
  ro.bias_seed = prior;
  ro.alignment.gyro_bias_b = prior.gyro_bias_radps;
  ro.alignment.accel_bias_b = prior.accel_bias_mps2;
  ro.collect_solutions = false;
  ro.start_ns = w.start_ns;
  ro.end_ns = w.end_ns;
  filters::ReplayInputs in;
  in.imu = w.imu;
  in.gnss = w.gnss;
  in.heading = w.heading;
  in.speed_log = w.speed_log;
  AttitudeSeries out;
  out.source = AttitudeSource::kEkfFrozenBias;
  out.samples.reserve(static_cast<std::size_t>(to_seconds(w.end_ns - w.start_ns) / ro.output_interval_s) + 16);
  const filters::ReplayResult r = filters::run_replay(cfg, in, ro, [&out](const filters::NavSolution& s) {
    if (!s.valid || !std::isfinite(s.rpy.roll_rad) || !std::isfinite(s.rpy.pitch_rad)) {
      ++out.rejected;
      return;
    }
    if (!out.samples.empty() && s.t_ns <= out.samples.back().t_ns) {
      ++out.rejected;
      return;
    }
    out.samples.push_back(RollPitchSample{s.t_ns, s.rpy.roll_rad, s.rpy.pitch_rad});
  });
  if (!r.initialized) {
    throw std::invalid_argument("init.attitude_source = ekf_frozen_bias: the EKF pass never completed its "
                                "alignment in the window");
  }
  out.ekf_init_time_ns = r.init_time_ns;
  out.ekf_gnss_rejected = static_cast<std::size_t>(r.health.gnss_position.rejected_gate);
  return out;
}

}  // namespace

AttitudeSeries attitude_for_tg(const InitConfig& config, const filters::EkfConfig& ekf,
                               const filters::NavigatorOptions& navigator, const InitWindow& w,
                               const filters::BiasSeed& prior) {
  AttitudeSeries out;
  switch (config.attitude_source) {
    case AttitudeSource::kEkfFrozenBias:
      out = from_ekf(config, ekf, navigator, w, prior);
      break;
    case AttitudeSource::kExternal: {
      out.source = AttitudeSource::kExternal;
      const TimeNs offset = from_seconds(config.time_alignment.external_attitude_offset_s);
      for (std::size_t i = 0; i < w.external_attitude.size; ++i) {
        RollPitchSample s = w.external_attitude[i];
        if (!std::isfinite(s.roll_rad) || !std::isfinite(s.pitch_rad)) {
          ++out.rejected;
          continue;
        }
        s.t_ns += offset;
        out.samples.push_back(s);
      }
      break;
    }
    case AttitudeSource::kLevelling: {
      out.source = AttitudeSource::kLevelling;
      const std::vector<ImuSample> imu(w.imu.data, w.imu.data + w.imu.size);
      out.samples = accelerometer_levelling(imu, config.levelling.window_s, config.tg.output_rate_hz, &out.rejected);
      break;
    }
  }
  if (out.samples.size() < 4) {
    throw std::invalid_argument(std::string("init.attitude_source = ") + to_string(config.attitude_source) + ": " +
                                std::to_string(out.samples.size()) +
                                " roll/pitch samples in the window, at least 4 needed" +
                                (config.attitude_source == AttitudeSource::kExternal
                                     ? " (no external attitude stream, e.g. PASHR, in the input?)"
                                     : ""));
  }
  return out;
}

}  // namespace shipnav::init
