#pragma once
/// @file
/// @brief The run's optional DDS output: a io::dds::DdsSink when the config's `dds.enabled` is true, fed with
/// every solution (NavState, the ROS 2 topics and Health, each under its own rate limit); nothing otherwise.
/// The sink's publish calls never block the navigation loop (bounded queue, oldest dropped and counted; see
/// io/dds/dds_sink.hpp). Keeps Fast DDS (and the SHIPNAV_HAVE_DDS switch) out of the run pipeline.
#include <Eigen/Core>

#include <memory>
#include <string>

#include "filters/nav_solution.hpp"
#include "init/bias_initializer.hpp"
#include "io/dds_config.hpp"

namespace shipnav::app {

class DdsPublisher {
 public:
  /// Creates the sink when cfg.enabled. Throws std::runtime_error when DDS is enabled in a build without
  /// Fast DDS (SHIPNAV_WITH_DDS=OFF), and the sink's own errors (io::dds::DdsError, std::invalid_argument).
  explicit DdsPublisher(const io::DdsConfig& cfg);
  ~DdsPublisher();
  DdsPublisher(const DdsPublisher&) = delete;
  DdsPublisher& operator=(const DdsPublisher&) = delete;

  bool active() const { return impl_ != nullptr; }
  /// Publishes the solution with the IMU output at its time, corrected by the solution's bias estimates
  /// (`gyro_b_radps` / `accel_b_mps2` are the raw rate and specific force of the last IMU sample, body FRD).
  void publish(const filters::NavSolution& s, const Eigen::Vector3d& gyro_b_radps, const Eigen::Vector3d& accel_b_mps2);
  /// The same without the IMU output (NavState.imu_valid false).
  void publish(const filters::NavSolution& s);
  /// The initialization report (transient-local: a display that starts later still gets it).
  void publish_init_report(const std::string& strategy, const init::BiasEstimate& e, TimeNs t_ns);
  /// Flushes (up to timeout_s) and returns one line with what each topic published and dropped; "" when
  /// inactive.
  std::string finish(double timeout_s);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace shipnav::app
