#pragma once
/// @file
/// @brief From shipnav's frames (navigation frame NED, body frame FRD) to the ROS conventions (REP-103: ENU
/// world, FLU body "x forward, y left, z up"; REP-105: map / base_link). Pure math on Eigen types, no DDS.
///
/// The two frame changes are the fixed rotations
///   C_enu_ned = [[0 1 0], [1 0 0], [0 0 -1]]  (E = e_E, N = e_N, U = -e_D: 180 deg about (N + E) / sqrt 2)
///   C_frd_flu = diag(1, -1, -1)                (180 deg about x)
/// so a vector changes as v_enu = C_enu_ned v_ned, v_flu = C_flu_frd v_frd (C_flu_frd = C_frd_flu), the body
/// attitude as C_enu_flu = C_enu_ned C_ned_frd C_frd_flu (Groves eq. (2.17) chaining), and a covariance as
/// P' = C P C^T (Groves eq. (3.18) for a linear map).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace shipnav::io::dds {

/// C_enu_ned (equal to its inverse C_ned_enu).
Eigen::Matrix3d C_enu_ned();
/// C_flu_frd (equal to its inverse C_frd_flu).
Eigen::Matrix3d C_flu_frd();

/// A vector resolved in NED, resolved in ENU: (E, N, -D).
Eigen::Vector3d enu_from_ned(const Eigen::Vector3d& v_ned);
/// A body vector resolved in FRD, resolved in FLU: (x, -y, -z).
Eigen::Vector3d flu_from_frd(const Eigen::Vector3d& v_frd);

/// Attitude of the FLU body in ENU from the attitude of the FRD body in NED: q_enu_flu = q_enu_ned * q_nb *
/// q_frd_flu. The result has w >= 0 (the sign is free for a rotation; fixing it makes the output
/// deterministic) and unit norm.
Eigen::Quaterniond q_enu_flu_from_q_ned_frd(const Eigen::Quaterniond& q_ned_frd);

/// 3x3 covariance of an NED vector, for the same vector in ENU: C P C^T (swaps N/E rows and columns; the
/// sign of D only flips the off-diagonal N-D and E-D terms).
Eigen::Matrix3d cov_enu_from_ned(const Eigen::Matrix3d& P_ned);
/// 3x3 covariance of an FRD vector, for the same vector in FLU.
Eigen::Matrix3d cov_flu_from_frd(const Eigen::Matrix3d& P_frd);
/// Covariance of a NED velocity resolved in the FLU body: C_flu_frd C_bn P C_nb C_frd_flu.
Eigen::Matrix3d cov_flu_from_ned(const Eigen::Matrix3d& P_ned, const Eigen::Quaterniond& q_ned_frd);

/// ROS pose covariance (6x6, row-major in the message: x, y, z in ENU, then rotation about the ENU X, Y, Z
/// axes) from the NED position covariance and the covariance of the attitude error psi resolved about N, E, D
/// (small-angle error of C_nb, Groves eq. (5.109) convention). Cross terms between position and attitude
/// are kept when given.
Eigen::Matrix<double, 6, 6> pose_cov_enu_from_ned(const Eigen::Matrix3d& P_pos_ned, const Eigen::Matrix3d& P_att_ned,
                                                  const Eigen::Matrix3d& P_pos_att_ned = Eigen::Matrix3d::Zero());

/// Row-major copy of a fixed-size matrix into an array (the layout of ROS covariance fields).
template <int R, int C, class Array>
void to_row_major(const Eigen::Matrix<double, R, C>& m, Array& out) {
  for (int r = 0; r < R; ++r) {
    for (int c = 0; c < C; ++c) out[static_cast<std::size_t>(r * C + c)] = m(r, c);
  }
}

}  // namespace shipnav::io::dds
