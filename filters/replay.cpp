#include "filters/replay.hpp"

namespace shipnav::filters {

ReplayResult run_replay(const EkfConfig& cfg, const ReplayInputs& in, const ReplayOptions& opt,
                        const SolutionCallback& on_solution, const FilterObserver& observer) {
  ReplayResult res;
  SolutionCallback cb;
  if (on_solution || opt.collect_solutions) {
    cb = [&](const NavSolution& s) {
      if (on_solution) on_solution(s);
      if (opt.collect_solutions) res.solutions.push_back(s);
    };
  }
  Navigator nav(cfg, opt, cb, observer);

  std::size_t i_imu = 0, i_gnss = 0, i_head = 0, i_log = 0;
  constexpr TimeNs kEnd = std::numeric_limits<TimeNs>::max();
  auto t_of = [&](auto span, std::size_t i) { return i < span.size ? span[i].t_ns : kEnd; };
  auto in_window = [&](TimeNs t) { return t >= opt.start_ns && t <= opt.end_ns; };
  bool reseed_pending = opt.reseed.has_value();
  while (true) {
    const TimeNs ti = t_of(in.imu, i_imu);
    const TimeNs tg = t_of(in.gnss, i_gnss);
    const TimeNs th = t_of(in.heading, i_head);
    const TimeNs tl = t_of(in.speed_log, i_log);
    const TimeNs t = std::min(std::min(ti, tg), std::min(th, tl));
    if (t == kEnd) break;
    if (reseed_pending && t >= opt.reseed->t_ns) {
      nav.reseed_biases(opt.reseed->seed, opt.reseed->axes);
      reseed_pending = false;
    }
    // At equal timestamps: IMU, then GNSS, heading, speed log.
    if (ti == t) {
      const ImuSample& s = in.imu[i_imu++];
      if (in_window(s.t_ns)) nav.push(s);
    } else if (tg == t) {
      const GnssFix& f = in.gnss[i_gnss++];
      if (in_window(f.t_ns)) nav.push(f);
    } else if (th == t) {
      const HeadingSample& h = in.heading[i_head++];
      if (in_window(h.t_ns)) nav.push(h);
    } else {
      const SpeedLogSample& l = in.speed_log[i_log++];
      if (in_window(l.t_ns)) nav.push(l);
    }
  }
  nav.finish();
  res.initialized = nav.initialized();
  res.init_time_ns = nav.init_time_ns();
  res.initial_state = nav.initial_state();
  res.imu_used_for_alignment = nav.imu_used_for_alignment();
  res.final_solution = nav.solution();
  res.health = res.final_solution.health;
  return res;
}

}  // namespace shipnav::filters
