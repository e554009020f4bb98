#include "filters/error_state_ekf.hpp"

#include <algorithm>

#include "nav/rotation.hpp"

namespace shipnav::filters {

// -------------------------------------------------------------------------------------------------------------
// YawHistory
// -------------------------------------------------------------------------------------------------------------

void YawHistory::clear() {
  head_ = 0;
  size_ = 0;
  offset_ = 0.0;
}

void YawHistory::push(TimeNs t_ns, double yaw_rad) {
  buf_[head_] = Entry{t_ns, yaw_rad - offset_};
  head_ = (head_ + 1) % kCapacity;
  size_ = std::min(size_ + 1, kCapacity);
}

bool YawHistory::at(TimeNs t_ns, double& yaw_rad) const {
  if (size_ == 0) return false;
  const int oldest = (head_ - size_ + kCapacity) % kCapacity;
  auto entry = [&](int i) -> const Entry& { return buf_[(oldest + i) % kCapacity]; };
  if (t_ns < entry(0).t_ns || t_ns > entry(size_ - 1).t_ns) return false;
  // Binary search for the last entry with t <= t_ns.
  int lo = 0;
  int hi = size_ - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (entry(mid).t_ns <= t_ns) {
      lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  const Entry& a = entry(lo);
  double yaw = a.yaw_rad;
  if (lo + 1 < size_ && entry(lo + 1).t_ns > a.t_ns) {
    const Entry& b = entry(lo + 1);
    const double alpha = static_cast<double>(t_ns - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
    yaw += alpha * rot::wrap_pi(b.yaw_rad - a.yaw_rad);
  }
  yaw_rad = rot::wrap_pi(yaw + offset_);
  return true;
}

// -------------------------------------------------------------------------------------------------------------
// Factory (the member definitions are in error_state_ekf_impl.hpp, instantiated in error_state_ekf_15/21.cpp)
// -------------------------------------------------------------------------------------------------------------

std::unique_ptr<NavFilter> make_nav_filter(const EkfConfig& cfg) {
  if (cfg.estimate_scale_factors) return std::make_unique<ErrorStateEkf<kNumScaleStates>>(cfg);
  return std::make_unique<ErrorStateEkf<kNumBaseStates>>(cfg);
}

}  // namespace shipnav::filters
