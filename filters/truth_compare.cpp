#include "filters/truth_compare.hpp"

#include <algorithm>
#include <cmath>

#include "filters/error_state.hpp"
#include "nav/rotation.hpp"
#include "nav/signal.hpp"

namespace shipnav::filters {

TrajectoryPoint interpolate_truth(const TrajectoryPoint& a, const TrajectoryPoint& b, TimeNs t_ns) {
  if (b.t_ns == a.t_ns) return a;
  const double u = static_cast<double>(t_ns - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
  TrajectoryPoint p;
  p.t_ns = t_ns;
  p.pos = Geodetic{a.pos.lat_rad + u * (b.pos.lat_rad - a.pos.lat_rad), a.pos.lon_rad + u * (b.pos.lon_rad - a.pos.lon_rad),
                   a.pos.h_m + u * (b.pos.h_m - a.pos.h_m)};
  p.v_n = a.v_n + u * (b.v_n - a.v_n);
  p.a_n = a.a_n + u * (b.a_n - a.a_n);
  p.omega_nb_b = a.omega_nb_b + u * (b.omega_nb_b - a.omega_nb_b);
  p.q_nb = dsp::slerp(a.q_nb, b.q_nb, u);
  return p;
}

std::optional<TrajectoryPoint> truth_at(const std::vector<TrajectoryPoint>& truth, TimeNs t_ns) {
  if (truth.empty() || t_ns < truth.front().t_ns || t_ns > truth.back().t_ns) return std::nullopt;
  const auto it = std::lower_bound(truth.begin(), truth.end(), t_ns,
                                   [](const TrajectoryPoint& p, TimeNs t) { return p.t_ns < t; });
  if (it->t_ns == t_ns) return *it;
  return interpolate_truth(*(it - 1), *it, t_ns);
}

Eigen::Matrix<double, 9, 1> solution_error(const NavSolution& s, const TrajectoryPoint& truth) {
  Eigen::Matrix<double, 9, 1> e;
  e.head<3>() = position_difference_ned(s.state.kin.pos, truth.pos);
  e.segment<3>(3) = s.state.kin.v_n - truth.v_n;
  const rot::Euler t = rot::quat_to_euler(truth.q_nb);
  e[6] = rot::wrap_pi(s.rpy.roll_rad - t.roll_rad);
  e[7] = s.rpy.pitch_rad - t.pitch_rad;
  e[8] = rot::wrap_pi(s.rpy.yaw_rad - t.yaw_rad);
  return e;
}

void TruthComparator::add(const NavSolution& s, const TrajectoryPoint& truth) {
  const Eigen::Matrix<double, 9, 1> e = solution_error(s, truth);
  Eigen::Matrix<double, 9, 1> sigma;
  sigma << s.sigma_pos_ned_m, s.sigma_vel_ned_mps, s.sigma_rpy_rad;
  ++n_;
  sum_ += e;
  sum2_ += e.cwiseAbs2();
  max_ = max_.cwiseMax(e.cwiseAbs());
  for (int i = 0; i < 9; ++i) inside_[i] += std::fabs(e[i]) <= 3.0 * sigma[i] ? 1.0 : 0.0;
  const double h2 = e.head<2>().squaredNorm();
  sum_h2_ += h2;
  max_h_ = std::max(max_h_, std::sqrt(h2));
}

TruthErrorStats TruthComparator::stats() const {
  TruthErrorStats r;
  r.epochs = n_;
  if (n_ == 0) return r;
  const double n = static_cast<double>(n_);
  const Eigen::Matrix<double, 9, 1> rms = (sum2_ / n).cwiseSqrt();
  const Eigen::Matrix<double, 9, 1> mean = sum_ / n;
  const Eigen::Matrix<double, 9, 1> inside = inside_ / n;
  AxisStats* axes[3] = {&r.position_ned_m, &r.velocity_ned_mps, &r.rpy_rad};
  for (int b = 0; b < 3; ++b) {
    axes[b]->rms = rms.segment<3>(3 * b);
    axes[b]->max_abs = max_.segment<3>(3 * b);
    axes[b]->mean = mean.segment<3>(3 * b);
    axes[b]->inside_3sigma = inside.segment<3>(3 * b);
  }
  r.horizontal_rms_m = std::sqrt(sum_h2_ / n);
  r.horizontal_max_m = max_h_;
  r.position_3d_rms_m = std::sqrt(sum2_.head<3>().sum() / n);
  return r;
}

}  // namespace shipnav::filters
