#pragma once
/// @file
/// @brief `shipnav demo`: simulate a voyage in memory with the configured (default: the paper's) IMU errors,
/// run the bias initialization on its GNSS-aided part, navigate a GNSS outage after it from three ways of
/// starting (app/outage_demo.hpp), and print the report; with runs > 1, a Monte Carlo over seeds.
#include <cstddef>
#include <iosfwd>
#include <string>

#include "io/config.hpp"

namespace shipnav::app {

struct DemoOptions {
  io::Config config;  ///< resolved config (defaults + file + overrides); simulation.duration_s = aided part
  /// GNSS outage after the aided part [s]; 0: none (the demo initializes, when the aided part is long
  /// enough for init.window.min_length_s, and navigates the aided part only).
  double outage_s = 3600.0;
  /// Pace the navigation at this many times real time; 0: as fast as possible. With dds.enabled every solution
  /// is published either way (a fast run drops what the sink's queue cannot hold, and counts it).
  double speed = 0.0;
  /// Monte Carlo: this many voyages with seeds simulation.seed, +1, ...; 1: one voyage and the full report.
  std::size_t runs = 1;
  /// Draw a progress bar on `err` (the CLI sets it when stderr is a terminal).
  bool progress = false;
  /// Also write the results into this directory (app/demo_output.hpp; plot them with tools/plot_demo.py).
  std::string out_dir;
  /// > 0: also run the other X/Y refiner (xy_grid beside xy_ceres, or the reverse) and evaluate the objective
  /// landscape on this many points per axis (as many squared EKF re-runs), for the report's landscape plot.
  int xy_landscape_points = 0;
};

/// Returns the process exit code (0, or 1 when the filter could not align). Throws std::invalid_argument for
/// an unusable demo configuration (e.g. an outage with an aided part too short for the initialization).
int run_demo(const DemoOptions& opt, std::ostream& out, std::ostream& err);

}  // namespace shipnav::app
