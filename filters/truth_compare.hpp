#pragma once
/// @file
/// @brief Scoring a navigation solution against a truth trajectory (simulated voyage or reference system):
/// per-axis RMS and max of the position (NED metres), velocity, roll / pitch / heading errors, and the
/// fraction of epochs whose error lies inside the reported 3-sigma. Errors are estimate minus truth, position
/// through filters::position_difference_ned (curvilinear, metres at the truth position).
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "filters/nav_solution.hpp"
#include "nav/trajectory_generator.hpp"

namespace shipnav::filters {

/// RMS / max of one error triad.
struct AxisStats {
  Eigen::Vector3d rms = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_abs = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d inside_3sigma = Eigen::Vector3d::Zero();  ///< fraction of epochs with |e| <= 3 sigma
};

struct TruthErrorStats {
  std::size_t epochs = 0;
  AxisStats position_ned_m;
  AxisStats velocity_ned_mps;
  AxisStats rpy_rad;                  ///< roll, pitch, heading (wrapped)
  double horizontal_rms_m = 0.0;
  double horizontal_max_m = 0.0;
  double position_3d_rms_m = 0.0;
};

/// Estimate-minus-truth errors of one solution: [dN dE dD dvN dvE dvD droll dpitch dyaw].
Eigen::Matrix<double, 9, 1> solution_error(const NavSolution& s, const TrajectoryPoint& truth);

/// The truth between two samples a.t_ns <= t_ns <= b.t_ns: linear in position, velocity, acceleration and
/// body rate, SLERP in attitude. (Between 10 Hz truth samples a ship moves metres, where treating latitude /
/// longitude linearly errs by far less than a micrometre.)
TrajectoryPoint interpolate_truth(const TrajectoryPoint& a, const TrajectoryPoint& b, TimeNs t_ns);

/// The truth at t_ns from a time-ordered trajectory, or nullopt outside its span.
std::optional<TrajectoryPoint> truth_at(const std::vector<TrajectoryPoint>& truth, TimeNs t_ns);

/// Accumulates epochs (a solution and the truth at the same instant).
class TruthComparator {
 public:
  void add(const NavSolution& s, const TrajectoryPoint& truth);
  TruthErrorStats stats() const;

 private:
  std::size_t n_ = 0;
  Eigen::Matrix<double, 9, 1> sum_ = Eigen::Matrix<double, 9, 1>::Zero();
  Eigen::Matrix<double, 9, 1> sum2_ = Eigen::Matrix<double, 9, 1>::Zero();
  Eigen::Matrix<double, 9, 1> max_ = Eigen::Matrix<double, 9, 1>::Zero();
  Eigen::Matrix<double, 9, 1> inside_ = Eigen::Matrix<double, 9, 1>::Zero();
  double sum_h2_ = 0.0;
  double max_h_ = 0.0;
};

}  // namespace shipnav::filters
