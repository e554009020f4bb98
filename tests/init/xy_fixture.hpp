#pragma once
// Shared set-up of the X/Y refinement tests and benchmark: a simulated voyage with the paper's IMU
// (METHOD.md T1 noise, Sim A gyro / accel z biases) and chosen horizontal accel biases, and the refinement
// context with a strategy estimate at the accuracy the TG-difference strategies reach (METHOD.md T7 / T8).
#include <cmath>
#include <cstdint>

#include "init/bias_initializer.hpp"
#include "init/xy_config.hpp"
#include "nav/simulator.hpp"
#include "tests/filters/voyage_fixture.hpp"

namespace shipnav::init::testing {

enum class Manoeuvre { kDefault, kZigZag, kStraight, kCalibration };

/// The hull of a small ship (HullResponse): (KG - T/2) / GM = 3 (1.8 deg of outward heel in a 1 deg/s turn at
/// 6 m/s) and 0.4 deg of running trim at 6 m/s. The rigid hull (HullResponse{}) has neither.
inline HullResponse small_ship_hull() {
  HullResponse h;
  h.turn_heel_factor = 3.0;
  h.speed_trim_rad_per_mps2 = 1.9e-4;
  return h;
}

/// NOTE(rates): IMU 20 Hz (ship motion: wave periods >= 5 s, manoeuvres >= 10 s ramps, so 100 samples per
/// shortest period), RTK GNSS 5 Hz and a 10 Hz gyrocompass (as in the EKF tests). The re-runs' cost is
/// dominated by the covariance propagation and the updates, not the IMU rate (measured: 30 min at 100 / 20 Hz
/// 0.37 / 0.28 s with 50 ms propagation, 0.08-0.10 s at 20 Hz with 200 ms), and GNSS at 1 Hz loses the
/// observability (the guard fires on the zig-zag voyage), so the rates of the sensors that carry the signal
/// are kept and only the IMU rate is lowered.
inline SimulatorConfig xy_voyage_config(std::uint64_t seed, double accel_x, double accel_y, Manoeuvre m,
                                        double duration_s = 1800.0, const HullResponse& hull = HullResponse{}) {
  SimulatorConfig sc = filters::testing::voyage_config(duration_s, 20.0, seed);
  sc.imu.errors.accel_bias_mps2.x() = accel_x;
  sc.imu.errors.accel_bias_mps2.y() = accel_y;
  sc.hull = hull;
  if (m == Manoeuvre::kCalibration) {
    // The calibration zig-zag: +-40 deg course changes every 100 s with the engine ordered 7 <-> 3 m/s at up to
    // 0.1 m/s^2. What limits x is the longitudinal acceleration (x couples into the altitude through the pitch
    // tilt the filter builds to absorb it, and through the running trim), so the legs are shorter and the
    // speed changes larger than the zig-zag's; the turns do the same for y.
    sc.voyage.legs.clear();
    sc.voyage.start_speed_mps = 0.0;
    sc.voyage.max_accel_mps2 = 0.1;
    const int n = static_cast<int>(duration_s / 100.0);
    for (int i = 0; i < n; ++i) {
      sc.voyage.legs.push_back({100.0, i % 2 ? 3.0 : 7.0, (i % 2 ? -1.0 : 1.0) * 40.0 * filters::testing::kD});
    }
  } else if (m == Manoeuvre::kZigZag) {
    // A zig-zag: +-40 deg heading changes every 150 s with speed changes 6 <-> 4 m/s (turns give the
    // centripetal acceleration that makes y visible, speed changes the longitudinal one for x).
    sc.voyage.legs.clear();
    sc.voyage.start_speed_mps = 0.0;
    const int n = static_cast<int>(duration_s / 150.0);
    for (int i = 0; i < n; ++i) {
      sc.voyage.legs.push_back({150.0, i % 2 ? 4.0 : 6.0, (i % 2 ? -1.0 : 1.0) * 40.0 * filters::testing::kD});
    }
  } else if (m == Manoeuvre::kStraight) {
    // Calm, straight, constant speed: no turn, no speed change.
    sc.voyage.legs = {{duration_s, 6.0, 0.0}};
    sc.voyage.start_speed_mps = 6.0;
    sc.sea.roll_amplitude_rad = 0.5 * filters::testing::kD;
    sc.sea.pitch_amplitude_rad = 0.2 * filters::testing::kD;
    sc.sea.yaw_amplitude_rad = 0.1 * filters::testing::kD;
    sc.sea.heave_amplitude_m = 0.1;
  }
  return sc;
}

/// The strategy estimate a refiner starts from: gyro biases at the realised truth, accel z off by the TG
/// difference's error (1.45e-4 m/s^2, METHOD.md T8), accel x / y at what every TG-difference estimator
/// returned in the paper's simulation (-0.0058, -0.0025 m/s^2: the bias absorbed as tilt, METHOD.md section 3).
inline BiasEstimate strategy_estimate_for(const SimulatedVoyage& v) {
  BiasEstimate e;
  e.bias.head<3>() = v.injected.gyro_bias_mean_radps;
  e.bias.tail<3>() = Eigen::Vector3d(-0.0058, -0.0025, v.injected.accel_bias_mean_mps2.z() + 1.45e-4);
  e.observable[3] = e.observable[4] = false;
  return e;
}

/// Window + context over a whole simulated voyage (storage owned by the voyage).
struct XyCase {
  SimulatedVoyage voyage;
  filters::EkfConfig ekf;
  InitWindow window;
  RefineContext context;
  explicit XyCase(const SimulatorConfig& sc) : voyage(simulate_voyage(sc)), ekf(filters::testing::ekf_config_for(sc)) {
    window.imu = voyage.imu;
    window.gnss = voyage.gnss;
    window.heading = voyage.heading;
    window.speed_log = voyage.speed_log;
    context.window = &window;
    context.ekf = &ekf;
    context.strategy_estimate = strategy_estimate_for(voyage);
  }
  XyCase(const XyCase&) = delete;
  XyCase& operator=(const XyCase&) = delete;
  Eigen::Vector3d truth() const { return voyage.injected.accel_bias_mean_mps2; }
};

/// A 10-minute zig-zag with the simulation pair (seed 7): cheap re-runs (~0.03 s), enough for the objective's
/// and the paths' properties. Built once per process.
inline XyCase& short_zigzag_case() {
  static XyCase c(xy_voyage_config(7, 0.039, 0.016, Manoeuvre::kZigZag, 600.0));
  return c;
}

/// The refiner options of the tests: defaults, re-runs with 200 ms covariance propagation (see
/// XyRefineConfig::rerun_covariance_interval_s).
inline XyRefineConfig test_xy_config() {
  XyRefineConfig c;
  c.rerun_covariance_interval_s = 0.2;
  return c;
}

}  // namespace shipnav::init::testing
