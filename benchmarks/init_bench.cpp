// The whole initialization (EKF pass, TG, IMU resampling, time alignment, all six paper estimators) on 30
// minutes of 100 Hz data; target < 2 s on this machine. Per-stage times are reported as counters (seconds of
// the last iteration), so `bench_init` prints the breakdown next to the total.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "filters/ekf_config.hpp"
#include "init/initializer.hpp"
#include "nav/simulator.hpp"
#include "plugins/register_builtin.hpp"

namespace {

using namespace shipnav;

constexpr double kD = 0.017453292519943295;

const SimulatedVoyage& voyage() {
  static const SimulatedVoyage v = [] {
    SimulatorConfig sc;
    sc.seed = 7;
    sc.duration_s = 1800.0;
    sc.voyage = default_voyage_profile(sc.duration_s);
    sc.imu.rate_hz = 100.0;
    ImuErrorModel& e = sc.imu.errors;  // METHOD.md T1 noise (Q6 reading), Sim A biases
    e.gyro_bias_radps = Eigen::Vector3d(-0.0913, 0.102, 0.003585) * kD;
    e.accel_bias_mps2 = Eigen::Vector3d(0.039, 0.016, -0.01033);
    e.gyro_arw_radps_rthz = Eigen::Vector3d(6.423e-3, 5.968e-3, 1.882e-4) * kD;
    e.accel_vrw_mps2_rthz = Eigen::Vector3d(2.063e-4, 2.958e-4, 3.013e-4);
    e.gyro_bias_instability_radps = Eigen::Vector3d(5.334e-3, 4.922e-3, 2.191e-5) * kD;
    e.accel_bias_instability_mps2 = Eigen::Vector3d(2.534e-5, 3.073e-5, 7.848e-5);
    sc.gnss.rate_hz = 5.0;
    sc.heading.rate_hz = 10.0;
    return simulate_voyage(sc);
  }();
  return v;
}

void BM_InitializationAllSixEstimators(benchmark::State& st) {
  const SimulatedVoyage& v = voyage();
  init::StrategyRegistry registry;
  plugins::register_builtin_strategies(registry);
  init::InitWindow data;
  data.imu = v.imu;
  data.gnss = v.gnss;
  data.heading = v.heading;
  init::InitConfig ic;
  ic.compare = {"mean", "median", "ncc", "least_squares", "fft", "butterworth"};
  filters::EkfConfig ekf;
  ekf.gnss.lever_arm_b_m = v.config.gnss.lever_arm_b_m;
  init::InitRunOptions ro;
  ro.compare_all = true;
  std::map<std::string, double> last;
  for (auto _ : st) {
    const init::InitResult r = init::run_initialization(ic, ekf, data, registry, ro);
    benchmark::DoNotOptimize(r.seed.gyro_bias_radps.data());
    last.clear();
    for (const init::StageTiming& t : r.timings) last[t.stage] += t.seconds;
  }
  for (const auto& [stage, s] : last) st.counters[stage] = s;
  st.counters["imu_samples"] = static_cast<double>(v.imu.size());
}
BENCHMARK(BM_InitializationAllSixEstimators)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
