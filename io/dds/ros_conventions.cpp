#include "io/dds/ros_conventions.hpp"

#include <cmath>

namespace shipnav::io::dds {

Eigen::Matrix3d C_enu_ned() {
  Eigen::Matrix3d C;
  C << 0.0, 1.0, 0.0,  //
      1.0, 0.0, 0.0,   //
      0.0, 0.0, -1.0;
  return C;
}

Eigen::Matrix3d C_flu_frd() { return Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal(); }

Eigen::Vector3d enu_from_ned(const Eigen::Vector3d& v_ned) { return Eigen::Vector3d(v_ned.y(), v_ned.x(), -v_ned.z()); }

Eigen::Vector3d flu_from_frd(const Eigen::Vector3d& v_frd) { return Eigen::Vector3d(v_frd.x(), -v_frd.y(), -v_frd.z()); }

Eigen::Quaterniond q_enu_flu_from_q_ned_frd(const Eigen::Quaterniond& q_ned_frd) {
  // q_enu_ned: 180 deg about (1, 1, 0)/sqrt(2) -> (w, x, y, z) = (0, 1/sqrt2, 1/sqrt2, 0).
  // q_frd_flu: 180 deg about x -> (0, 1, 0, 0). C_enu_flu = C_enu_ned C_ned_frd C_frd_flu (Groves eq. (2.17)).
  const double s = std::sqrt(0.5);
  const Eigen::Quaterniond q_enu_ned(0.0, s, s, 0.0);
  const Eigen::Quaterniond q_frd_flu(0.0, 1.0, 0.0, 0.0);
  Eigen::Quaterniond q = q_enu_ned * q_ned_frd.normalized() * q_frd_flu;
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

Eigen::Matrix3d cov_enu_from_ned(const Eigen::Matrix3d& P_ned) {
  const Eigen::Matrix3d C = C_enu_ned();
  return C * P_ned * C.transpose();
}

Eigen::Matrix3d cov_flu_from_frd(const Eigen::Matrix3d& P_frd) {
  const Eigen::Matrix3d C = C_flu_frd();
  return C * P_frd * C.transpose();
}

Eigen::Matrix3d cov_flu_from_ned(const Eigen::Matrix3d& P_ned, const Eigen::Quaterniond& q_ned_frd) {
  const Eigen::Matrix3d C = C_flu_frd() * q_ned_frd.normalized().toRotationMatrix().transpose();
  return C * P_ned * C.transpose();
}

Eigen::Matrix<double, 6, 6> pose_cov_enu_from_ned(const Eigen::Matrix3d& P_pos_ned, const Eigen::Matrix3d& P_att_ned,
                                                  const Eigen::Matrix3d& P_pos_att_ned) {
  // The attitude error is a small rotation vector resolved in NED; resolved in ENU it is C_enu_ned psi, the
  // same linear map as a position (both are vectors in the navigation frame).
  Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();
  T.topLeftCorner<3, 3>() = C_enu_ned();
  T.bottomRightCorner<3, 3>() = C_enu_ned();
  Eigen::Matrix<double, 6, 6> P = Eigen::Matrix<double, 6, 6>::Zero();
  P.topLeftCorner<3, 3>() = P_pos_ned;
  P.bottomRightCorner<3, 3>() = P_att_ned;
  P.topRightCorner<3, 3>() = P_pos_att_ned;
  P.bottomLeftCorner<3, 3>() = P_pos_att_ned.transpose();
  return T * P * T.transpose();
}

}  // namespace shipnav::io::dds
