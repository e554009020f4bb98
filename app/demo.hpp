#pragma once
/// @file
/// @brief `shipnav demo`: simulate a voyage in memory with the configured (default: the paper's) IMU errors
/// and report. Grows with the engine: the EKF, initialization and outage comparison plug in here.
#include <iosfwd>

#include "io/config.hpp"

namespace shipnav::app {

struct DemoOptions {
  io::Config config;  ///< resolved config (defaults + file + overrides)
  /// Pace the navigation at this many times real time; 0: as fast as possible. With dds.enabled every solution
  /// is published either way (a fast run drops what the sink's queue cannot hold, and counts it).
  double speed = 0.0;
};

int run_demo(const DemoOptions& opt, std::ostream& out, std::ostream& err);

}  // namespace shipnav::app
