// NED / FRD -> ENU / FLU (REP-103): vectors, attitude, rates, covariances. No DDS traffic.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/dds/ros_conventions.hpp"
#include "nav/rotation.hpp"

namespace shipnav::io::dds {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Double-precision rotation products of a handful of terms: a few ulps of 1.
constexpr double kTol = 1e-14;

Eigen::Quaterniond q_from_rpy(double roll, double pitch, double yaw) {
  // C_nb for z-y-x Euler angles (Groves eq. (2.22) transposed).
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

/// z-y-x Euler angles of a rotation matrix (roll, pitch, yaw).
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& C) {
  return Eigen::Vector3d(std::atan2(C(2, 1), C(2, 2)), -std::asin(C(2, 0)), std::atan2(C(1, 0), C(0, 0)));
}

TEST(RosConventions, VectorsNedToEnuAndFrdToFlu) {
  const Eigen::Vector3d v_ned(1.0, 2.0, 3.0);  // north 1, east 2, down 3
  EXPECT_EQ(enu_from_ned(v_ned), Eigen::Vector3d(2.0, 1.0, -3.0));
  EXPECT_EQ(C_enu_ned() * v_ned, enu_from_ned(v_ned));
  const Eigen::Vector3d v_frd(1.0, 2.0, 3.0);  // forward 1, starboard 2, down 3
  EXPECT_EQ(flu_from_frd(v_frd), Eigen::Vector3d(1.0, -2.0, -3.0));
  EXPECT_EQ(C_flu_frd() * v_frd, flu_from_frd(v_frd));
  // Both are proper rotations (det +1), their own inverses.
  EXPECT_NEAR(C_enu_ned().determinant(), 1.0, kTol);
  EXPECT_NEAR(C_flu_frd().determinant(), 1.0, kTol);
  EXPECT_TRUE((C_enu_ned() * C_enu_ned()).isApprox(Eigen::Matrix3d::Identity()));
}

TEST(RosConventions, HeadingNorthIsRosYawPlus90AndHeadingEastIsYaw0) {
  // Level ship heading north: body x = north. ROS yaw is counter-clockwise from east: +90 deg.
  const Eigen::Quaterniond q_n = q_enu_flu_from_q_ned_frd(Eigen::Quaterniond::Identity());
  EXPECT_NEAR(q_n.w(), std::cos(kPi / 4), kTol);
  EXPECT_NEAR(q_n.x(), 0.0, kTol);
  EXPECT_NEAR(q_n.y(), 0.0, kTol);
  EXPECT_NEAR(q_n.z(), std::sin(kPi / 4), kTol);
  // Heading east (090): ROS yaw 0 -> identity.
  const Eigen::Quaterniond q_e = q_enu_flu_from_q_ned_frd(q_from_rpy(0, 0, 90 * kDeg));
  EXPECT_NEAR(q_e.w(), 1.0, kTol);
  EXPECT_NEAR(q_e.vec().norm(), 0.0, kTol);
}

TEST(RosConventions, EulerAnglesMapRollSamePitchNegatedYawNinetyMinusHeading) {
  // FRD roll (starboard down) = FLU roll (left up); FRD pitch (nose up) = -FLU pitch (about y-left, nose down
  // positive); ROS yaw = 90 deg - heading.
  const double roll = 10 * kDeg, pitch = 5 * kDeg, heading = 30 * kDeg;
  const Eigen::Quaterniond q = q_enu_flu_from_q_ned_frd(q_from_rpy(roll, pitch, heading));
  const Eigen::Vector3d rpy = rpy_of(q.toRotationMatrix());
  EXPECT_NEAR(rpy[0], roll, 1e-12);
  EXPECT_NEAR(rpy[1], -pitch, 1e-12);
  EXPECT_NEAR(rpy[2], 90 * kDeg - heading, 1e-12);
  EXPECT_GE(q.w(), 0.0);
  EXPECT_NEAR(q.norm(), 1.0, kTol);
}

TEST(RosConventions, QuaternionAgreesWithTheVectorMapsForRandomAttitudes) {
  // C_enu_flu v_flu must equal the ENU form of C_nb v_frd for every body vector: this ties the quaternion to
  // the (independently checked) vector maps.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Quaterniond q_nb = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d v_frd(u(rng), u(rng), u(rng));
    const Eigen::Quaterniond q = q_enu_flu_from_q_ned_frd(q_nb);
    const Eigen::Vector3d lhs = q * flu_from_frd(v_frd);
    const Eigen::Vector3d rhs = enu_from_ned(q_nb * v_frd);
    EXPECT_NEAR((lhs - rhs).norm(), 0.0, 1e-14 * 10) << i;
    EXPECT_GE(q.w(), 0.0);
  }
}

TEST(RosConventions, AngularRatesStarboardTurnIsNegativeRosYawRate) {
  // A turn to starboard (clockwise seen from above) is +r about FRD z (down), so -r about FLU z (up).
  const Eigen::Vector3d w_frd(0.01, 0.02, 0.05);
  const Eigen::Vector3d w_flu = flu_from_frd(w_frd);
  EXPECT_EQ(w_flu, Eigen::Vector3d(0.01, -0.02, -0.05));
  // Specific force at rest: FRD z ~ -g (up), FLU z ~ +g as sensor_msgs/Imu expects (REP-145).
  EXPECT_GT(flu_from_frd(Eigen::Vector3d(0, 0, -9.8)).z(), 9.7);
}

TEST(RosConventions, CovarianceReorderingNedToEnu) {
  Eigen::Matrix3d P;
  P << 1.0, 0.1, 0.2,  //
      0.1, 2.0, 0.3,   //
      0.2, 0.3, 3.0;
  const Eigen::Matrix3d Q = cov_enu_from_ned(P);
  // E,E = N-row E-col of NED: var(E); N,N = var(N); U,U = var(D); EN = NE; EU = -ED; NU = -ND.
  EXPECT_EQ(Q(0, 0), 2.0);
  EXPECT_EQ(Q(1, 1), 1.0);
  EXPECT_EQ(Q(2, 2), 3.0);
  EXPECT_EQ(Q(0, 1), 0.1);
  EXPECT_EQ(Q(0, 2), -0.3);
  EXPECT_EQ(Q(1, 2), -0.2);
  EXPECT_TRUE(Q.isApprox(Q.transpose()));
  const Eigen::Matrix3d R = cov_flu_from_frd(P);
  EXPECT_EQ(R(0, 0), 1.0);
  EXPECT_EQ(R(1, 1), 2.0);
  EXPECT_EQ(R(0, 1), -0.1);
  EXPECT_EQ(R(0, 2), -0.2);
  EXPECT_EQ(R(1, 2), 0.3);
}

TEST(RosConventions, VelocityCovarianceInTheBodyFollowsTheHeading) {
  const Eigen::Matrix3d P = Eigen::Vector3d(0.01, 0.04, 0.09).asDiagonal();  // sigma N 0.1, E 0.2, D 0.3
  // Heading north: forward = north, left = west.
  Eigen::Matrix3d B = cov_flu_from_ned(P, Eigen::Quaterniond::Identity());
  EXPECT_NEAR(B(0, 0), 0.01, kTol);
  EXPECT_NEAR(B(1, 1), 0.04, kTol);
  EXPECT_NEAR(B(2, 2), 0.09, kTol);
  // Heading east: forward = east, left = north.
  B = cov_flu_from_ned(P, q_from_rpy(0, 0, 90 * kDeg));
  EXPECT_NEAR(B(0, 0), 0.04, kTol);
  EXPECT_NEAR(B(1, 1), 0.01, kTol);
  EXPECT_NEAR(B(2, 2), 0.09, kTol);
  EXPECT_NEAR(B(0, 1), 0.0, kTol);
}

TEST(RosConventions, PoseCovarianceBlocksAndCrossTerms) {
  const Eigen::Matrix3d Pp = Eigen::Vector3d(1.0, 4.0, 9.0).asDiagonal();
  const Eigen::Matrix3d Pa = Eigen::Vector3d(1e-6, 4e-6, 9e-6).asDiagonal();
  Eigen::Matrix3d X = Eigen::Matrix3d::Zero();
  X(0, 2) = 0.5;  // cov(north position, attitude about down)
  const Eigen::Matrix<double, 6, 6> P = pose_cov_enu_from_ned(Pp, Pa, X);
  EXPECT_EQ(P(0, 0), 4.0);   // east
  EXPECT_EQ(P(1, 1), 1.0);   // north
  EXPECT_EQ(P(2, 2), 9.0);   // up
  EXPECT_EQ(P(3, 3), 4e-6);  // rotation about east
  EXPECT_EQ(P(4, 4), 1e-6);  // about north
  EXPECT_EQ(P(5, 5), 9e-6);  // about up
  // cov(north, rot about up) = cov(N, -psi_D) = -0.5, at (y, rotZ) = (1, 5), symmetric.
  EXPECT_EQ(P(1, 5), -0.5);
  EXPECT_EQ(P(5, 1), -0.5);
  std::array<double, 36> rm{};
  to_row_major(P, rm);
  EXPECT_EQ(rm[1 * 6 + 5], -0.5);
  EXPECT_EQ(rm[0], 4.0);
}

}  // namespace
}  // namespace shipnav::io::dds
