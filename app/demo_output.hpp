#pragma once
/// @file
/// @brief `shipnav demo --out DIR`: the outage demo's results as files, for tools/plot_demo.py and for a
/// reader: demo_tracks.csv (every case at 1 Hz: position, truth, horizontal error, reported sigma),
/// demo_summary.json (the drift table, the biases at the outage, the truth) and the initialization report
/// (init_report.txt / .md / .json, with the X/Y paths and landscape when computed) and the window's IMU - TG
/// difference series (init_difference.csv, for the residual histograms). Each file is written atomically (io::AtomicFileWriter).
#include <string>
#include <vector>

#include "app/outage_demo.hpp"

namespace shipnav::app {

/// Writes the files into `dir` (created when missing); returns their paths. Throws io::IoError.
std::vector<std::string> write_demo_outputs(const OutageDemoResult& result, const std::string& dir);

}  // namespace shipnav::app
