#include "app/demo.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <ostream>
#include <string>
#include <thread>

#include "app/dds_publisher.hpp"
#include "app/run.hpp"
#include "app/voyage_summary.hpp"
#include "filters/replay.hpp"
#include "filters/truth_compare.hpp"
#include "nav/rotation.hpp"
#include "nav/simulator.hpp"

namespace shipnav::app {

int run_demo(const DemoOptions& opt, std::ostream& out, std::ostream& /*err*/) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const SimulatedVoyage voyage = simulate_voyage(opt.config.simulation);
  const double sim_wall_s = std::chrono::duration<double>(Clock::now() - t0).count();

  fmt::print(out, "shipnav demo\n============\n\n");
  print_summary(out, voyage, summarize(voyage));
  fmt::print(out, "\n  simulated in {:.2f} s wall ({:.0f}x real time)\n", sim_wall_s,
             opt.config.simulation.duration_s / sim_wall_s);

  // Navigate the voyage with the configured filter (biases start at zero and are estimated) and score it.
  filters::ReplayInputs in;
  in.imu = voyage.imu;
  in.gnss = voyage.gnss;
  in.heading = voyage.heading;
  in.speed_log = voyage.speed_log;
  filters::ReplayOptions ro;
  static_cast<filters::NavigatorOptions&>(ro) = navigator_options(opt.config);
  ro.collect_solutions = false;
  filters::TruthComparator cmp;
  DdsPublisher dds(opt.config.dds);  // dds.enabled: publish the solutions as they come
  const auto t1 = Clock::now();
  const TimeNs t_first = voyage.imu.empty() ? 0 : voyage.imu.front().t_ns;
  const filters::ReplayResult r = filters::run_replay(opt.config.filter.ekf, in, ro, [&](const filters::NavSolution& s) {
    if (opt.speed > 0.0) {
      std::this_thread::sleep_until(t1 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                             to_seconds(s.t_ns - t_first) / opt.speed)));
    }
    dds.publish(s);
    if (!s.valid) return;
    if (const auto truth = filters::truth_at(voyage.truth, s.t_ns)) cmp.add(s, *truth);
  });
  const double nav_wall_s = std::chrono::duration<double>(Clock::now() - t1).count();
  const std::string dds_line = dds.finish(2.0);
  constexpr double kR2D = rot::kRadToDeg;
  fmt::print(out, "\nNavigation (INS/GNSS/gyrocompass EKF, {} states)\n", opt.config.filter.ekf.estimate_scale_factors ? 21 : 15);
  if (!r.initialized) {
    fmt::print(out, "  the filter could not align on this voyage\n");
    return 1;
  }
  if (!dds_line.empty()) fmt::print(out, "  {}\n", dds_line);
  const filters::TruthErrorStats st = cmp.stats();
  const filters::NavSolution& f = r.final_solution;
  fmt::print(out, "  navigated in {:.2f} s wall ({:.0f}x real time); aligned at +{:.1f} s; final mode {}\n", nav_wall_s,
             opt.config.simulation.duration_s / nav_wall_s,
             1e-9 * static_cast<double>(r.init_time_ns - voyage.imu.front().t_ns), filters::to_string(f.mode));
  fmt::print(out, "  accuracy against truth over {} epochs (RMS / max):\n", st.epochs);
  fmt::print(out, "    horizontal position  {:8.3f} / {:8.3f} m\n", st.horizontal_rms_m, st.horizontal_max_m);
  fmt::print(out, "    height               {:8.3f} / {:8.3f} m\n", st.position_ned_m.rms.z(), st.position_ned_m.max_abs.z());
  fmt::print(out, "    velocity N, E        {:8.4f}, {:.4f} m/s\n", st.velocity_ned_mps.rms.x(), st.velocity_ned_mps.rms.y());
  fmt::print(out, "    roll, pitch          {:8.4f}, {:.4f} deg\n", st.rpy_rad.rms.x() * kR2D, st.rpy_rad.rms.y() * kR2D);
  fmt::print(out, "    heading              {:8.4f} / {:8.4f} deg\n", st.rpy_rad.rms.z() * kR2D, st.rpy_rad.max_abs.z() * kR2D);
  fmt::print(out, "    inside 3 sigma (N E D position): {:.1f}% {:.1f}% {:.1f}%\n", 100 * st.position_ned_m.inside_3sigma.x(),
             100 * st.position_ned_m.inside_3sigma.y(), 100 * st.position_ned_m.inside_3sigma.z());
  // Against the realised mean of the simulated bias (constant + random walk + Gauss-Markov over the voyage):
  // with the paper's bias instability the mean moves ~3e-3 deg/s away from the configured constant in 30 min.
  const Eigen::Vector3d gb = voyage.injected.gyro_bias_mean_radps;
  const Eigen::Vector3d ab = voyage.injected.accel_bias_mean_mps2;
  fmt::print(out, "  bias estimates after {:.0f} s vs the realised mean of the injected bias:\n",
             opt.config.simulation.duration_s);
  fmt::print(out, "    {:<8} {:>12} {:>12} {:>12} {:>10}\n", "axis", "estimate", "realised", "error", "1-sigma");
  static const char* const kAxis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    fmt::print(out, "    gyro {}   {:>12.6f} {:>12.6f} {:>12.6f} {:>10.6f}  deg/s\n", kAxis[i], f.state.gyro_bias_b[i] * kR2D,
               gb[i] * kR2D, (f.state.gyro_bias_b[i] - gb[i]) * kR2D, f.sigma_gyro_bias_radps[i] * kR2D);
  }
  for (int i = 0; i < 3; ++i) {
    fmt::print(out, "    accel {}  {:>12.6f} {:>12.6f} {:>12.6f} {:>10.6f}  m/s^2\n", kAxis[i], f.state.accel_bias_b[i], ab[i],
               f.state.accel_bias_b[i] - ab[i], f.sigma_accel_bias_mps2[i]);
  }
  return 0;
}

}  // namespace shipnav::app
