#include "app/dds_publisher.hpp"

#include <fmt/format.h>

#include <stdexcept>

#ifdef SHIPNAV_HAVE_DDS
#include "io/dds/dds_sink.hpp"
#endif

namespace shipnav::app {

#ifdef SHIPNAV_HAVE_DDS

struct DdsPublisher::Impl {
  explicit Impl(const io::DdsConfig& cfg) : sink(cfg) {}
  io::dds::DdsSink sink;
};

DdsPublisher::DdsPublisher(const io::DdsConfig& cfg) {
  if (cfg.enabled) impl_ = std::make_unique<Impl>(cfg);
}

void DdsPublisher::publish(const filters::NavSolution& s, const Eigen::Vector3d& gyro_b_radps,
                           const Eigen::Vector3d& accel_b_mps2) {
  if (!impl_) return;
  io::dds::ImuKinematics k;
  // NOTE: bias only; the 21-state filter's scale factors are small (ppm) next to the bias at ship rates.
  k.omega_ib_b_radps = gyro_b_radps - s.state.gyro_bias_b;
  k.f_b_mps2 = accel_b_mps2 - s.state.accel_bias_b;
  impl_->sink.publish(s, k);
  impl_->sink.publish_health(s.health, s.t_ns);
}

void DdsPublisher::publish(const filters::NavSolution& s) {
  if (!impl_) return;
  impl_->sink.publish(s);
  impl_->sink.publish_health(s.health, s.t_ns);
}

void DdsPublisher::publish_init_report(const std::string& strategy, const init::BiasEstimate& e, TimeNs t_ns) {
  if (impl_) impl_->sink.publish_init_report(strategy, e, t_ns);
}

std::string DdsPublisher::finish(double timeout_s) {
  if (!impl_) return "";
  const bool flushed = impl_->sink.flush(timeout_s);
  const io::dds::DdsSinkStats st = impl_->sink.stats();
  std::string line;
  for (io::dds::DdsTopic t : io::dds::kAllDdsTopics) {
    const io::dds::DdsTopicStats& x = st[t];
    if (x.offered == 0) continue;
    line += fmt::format("{}{} {}", line.empty() ? "" : ", ", io::dds::topic_key(t), x.published);
    if (x.dropped + x.write_failures > 0) line += fmt::format(" (dropped {}, failed {})", x.dropped, x.write_failures);
  }
  return fmt::format("DDS published: {}; queue high-water {}{}", line.empty() ? "nothing" : line, st.queue_high_water,
                     flushed ? "" : "; not all acknowledged at exit");
}

#else  // built without Fast DDS

struct DdsPublisher::Impl {};

DdsPublisher::DdsPublisher(const io::DdsConfig& cfg) {
  if (cfg.enabled) {
    throw std::runtime_error("dds.enabled: this build has no Fast DDS (configured with SHIPNAV_WITH_DDS=OFF)");
  }
}

void DdsPublisher::publish(const filters::NavSolution&, const Eigen::Vector3d&, const Eigen::Vector3d&) {}

void DdsPublisher::publish(const filters::NavSolution&) {}

void DdsPublisher::publish_init_report(const std::string&, const init::BiasEstimate&, TimeNs) {}

std::string DdsPublisher::finish(double) { return ""; }

#endif

DdsPublisher::~DdsPublisher() = default;

}  // namespace shipnav::app
